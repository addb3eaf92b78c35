//! How the robot knows where it is, as one value: ideally (the cell it stands
//! on, exactly), or by a pose graph (the SLAM estimate, which drifts between
//! loop closures). The explorer moves, turns, scans and closes loops through
//! it, and never asks which of the two it is.

use crate::dopt::Pose2;
use crate::explore::{integrate_scan, simulate_scan, InverseModel, RangeSensor};
use crate::explore::{Localization, OccGrid, Pose, ScanScratch, Slam, SlamParams, World};
use crate::rng::SeededRng;

/// The robot's localization during a run.
#[derive(Clone, Debug)]
pub(crate) enum Localizer {
    /// The robot is where the map says it is: the centre of its cell.
    Ideal,
    /// The robot believes the pose graph's estimate; the truth drifts from it.
    Slam(Box<Slam>),
}

impl Localizer {
    /// The localization `mode` asks for, starting at the centre of cell
    /// `(x, y)` facing +x.
    pub(crate) fn new(
        mode: Localization,
        grid: &OccGrid,
        (x, y): (usize, usize),
        params: SlamParams,
        seed: u64,
    ) -> Self {
        match mode {
            Localization::Ideal => Self::Ideal,
            Localization::Slam => {
                let [x, y] = grid.cell_center(x, y);
                Self::Slam(Box::new(Slam::new(Pose2::new(x, y, 0.0), params, seed)))
            }
        }
    }

    /// The pose graph, with SLAM.
    pub(crate) fn slam(&self) -> Option<&Slam> {
        match self {
            Self::Ideal => None,
            Self::Slam(s) => Some(s),
        }
    }

    /// The pose the robot believes, standing on `cell` facing `heading`.
    pub(crate) fn pose(&self, grid: &OccGrid, cell: usize, heading: f64) -> Pose {
        match self {
            Self::Ideal => Pose::at_cell(grid, grid.xy(cell), heading),
            Self::Slam(s) => to_pose(s.estimate()),
        }
    }

    /// One move from cell `from` to its neighbour `to`: the metres it adds to
    /// the run and the heading the robot then has. Ideally the move is the
    /// grid's step (one resolution, or √2 on a diagonal); with SLAM it is a
    /// commanded move from the estimate to `to`'s centre, driven with noise.
    pub(crate) fn drive(&mut self, grid: &OccGrid, from: usize, to: usize) -> (f64, f64) {
        let (x1, y1) = grid.xy(to);
        match self {
            Self::Ideal => {
                let (x0, y0) = grid.xy(from);
                let (dx, dy) = (x1 as f64 - x0 as f64, y1 as f64 - y0 as f64);
                let res = grid.resolution();
                let metres = if dx != 0.0 && dy != 0.0 {
                    res * core::f64::consts::SQRT_2
                } else {
                    res
                };
                (metres, libm::atan2(dy, dx))
            }
            Self::Slam(s) => {
                let [cx, cy] = grid.cell_center(x1, y1);
                let e = s.estimate();
                let heading = libm::atan2(cy - e.y, cx - e.x);
                (s.drive(Pose2::new(cx, cy, heading)), heading)
            }
        }
    }

    /// Turns in place to `heading` and returns the heading the robot then has
    /// (with SLAM, the estimate's after a commanded rotation with noise).
    pub(crate) fn turn(&mut self, heading: f64) -> f64 {
        match self {
            Self::Ideal => heading,
            Self::Slam(s) => {
                let e = s.estimate();
                s.drive(Pose2::new(e.x, e.y, heading));
                s.estimate().theta
            }
        }
    }

    /// With SLAM, the new pose-graph node a step ends on, if it makes one.
    pub(crate) fn keyframe(&mut self, arrived: bool) -> Option<usize> {
        match self {
            Self::Ideal => None,
            Self::Slam(s) => s.keyframe(arrived),
        }
    }

    /// One scan, cast through the true world from the true pose and painted
    /// into the belief at the believed one (`believed`; the two are the same
    /// ideally).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn scan(
        &mut self,
        world: &World,
        grid: &mut OccGrid,
        believed: Pose,
        sensor: &RangeSensor,
        inverse: &InverseModel,
        rng: &mut SeededRng,
        scratch: &mut ScanScratch,
    ) {
        match self {
            Self::Ideal => {
                let scan = simulate_scan(world, grid, &believed, sensor, rng, scratch);
                integrate_scan(grid, &scan, inverse, scratch);
            }
            Self::Slam(s) => {
                let truth = to_pose(s.truth());
                let scan = simulate_scan(world, grid, &truth, sensor, rng, scratch);
                s.integrate(grid, &scan, inverse, scratch);
            }
        }
    }

    /// With SLAM, looks for a loop closure at `node`. On one that moves the
    /// graph by a quarter of a cell or more the map is rebuilt from the
    /// optimized poses, and the new estimate is returned: the robot is now
    /// somewhere else on the map. (A smaller correction would repaint the same
    /// map.)
    pub(crate) fn close_loop(
        &mut self,
        grid: &mut OccGrid,
        node: usize,
        inverse: &InverseModel,
        scratch: &mut ScanScratch,
    ) -> Option<Pose2> {
        let Self::Slam(s) = self else {
            return None;
        };
        let closure = s.close_loop(grid, node)?;
        if closure.correction_m < 0.25 * grid.resolution() {
            return None;
        }
        s.rebuild(grid, inverse, scratch);
        Some(s.estimate())
    }
}

fn to_pose(p: Pose2) -> Pose {
    Pose {
        x: p.x,
        y: p.y,
        heading: p.theta,
    }
}
