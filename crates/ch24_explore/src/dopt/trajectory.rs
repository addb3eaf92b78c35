//! The D-optimality scenario's trajectories: waypoints resampled into steps of
//! about `STEP_M`, and driven by dead reckoning with seeded odometry noise.

use super::scenario::STEP_M;
use crate::dopt::{noisy_measurement, GraphError, Pose2, PoseGraph, Sigmas};
use crate::rng::SeededRng;

/// Number of steps so that each is close to `STEP_M`.
pub(super) fn steps_for(path: &[(f64, f64)]) -> usize {
    let length: f64 = path
        .windows(2)
        .map(|w| libm::hypot(w[1].0 - w[0].0, w[1].1 - w[0].1))
        .sum();
    (f64::round(length / STEP_M) as usize).max(1)
}

/// `steps + 1` poses at equal arc length along a polyline, each heading along
/// the segment it lies on (the next segment at a corner).
pub(super) fn resample(path: &[(f64, f64)], steps: usize) -> Vec<Pose2> {
    let segs: Vec<(f64, f64, f64, f64)> = path
        .windows(2)
        .map(|w| {
            let (dx, dy) = (w[1].0 - w[0].0, w[1].1 - w[0].1);
            (w[0].0, w[0].1, libm::hypot(dx, dy), libm::atan2(dy, dx))
        })
        .collect();
    let total: f64 = segs.iter().map(|s| s.2).sum();
    (0..=steps)
        .map(|k| {
            let mut s = total * k as f64 / steps as f64;
            for (i, &(x, y, len, heading)) in segs.iter().enumerate() {
                if s < len || i == segs.len() - 1 {
                    let (c, sn) = (libm::cos(heading), libm::sin(heading));
                    return Pose2::new(x + s * c, y + s * sn, heading);
                }
                s -= len;
            }
            unreachable!("a path has at least one segment")
        })
        .collect()
}

/// The branch's true poses, starting at the decision pose (its heading kept).
pub(super) fn continue_from(start: Pose2, path: &[(f64, f64)], steps: usize) -> Vec<Pose2> {
    let mut poses = resample(path, steps);
    poses[0] = start;
    poses
}

/// Dead reckoning along `truth` from its first pose.
pub(super) fn drive(
    graph: &mut PoseGraph,
    truth: &[Pose2],
    sigmas: &Sigmas,
    omega: &nalgebra::Matrix3<f64>,
    rng: &mut SeededRng,
) -> Result<(), GraphError> {
    drive_from(graph, truth, 0, sigmas, omega, rng)
}

/// Adds one noisy odometry factor per true step after index `from`.
pub(super) fn drive_from(
    graph: &mut PoseGraph,
    truth: &[Pose2],
    from: usize,
    sigmas: &Sigmas,
    omega: &nalgebra::Matrix3<f64>,
    rng: &mut SeededRng,
) -> Result<(), GraphError> {
    for w in truth[from..].windows(2) {
        let z = noisy_measurement(&w[0].between(&w[1]), sigmas, rng);
        graph.add_odometry(z, *omega)?;
    }
    Ok(())
}
