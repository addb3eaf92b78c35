//! Expected information gain as the chapter writes it: the mutual information
//! of one cell, and the sum over a scan's beams with a visited set.
//!
//! Conventions shared with [`crate::explore::InfoGainEstimator`]: beam `k` of
//! `n` points at `heading + beam_bearing(k, n, fov)`; its line runs by
//! Bresenham from the robot's cell to the cell at `max_range`, the robot's
//! cell included; a beam stops at the first cell off the grid, or before a
//! cell it reaches with a probability below [`MIN_REACH`]; a cell already
//! scored by an earlier beam of the same scan adds nothing but still stands
//! in the beam's way. The fast path keeps memos of `I(p, q)`, of the beams'
//! directions and of their lines; every memo returns what the computation
//! would, so the two agree bit for bit.

use crate::explore::{beam_bearing, binary_entropy, bresenham, probability};
use crate::explore::{OccGrid, Pose, SensingParams, MIN_REACH};

/// `I(mᵢ; zᵢ)` in bits, for one cell with prior `p` read through a binary
/// symmetric channel of reliability `q`: the prior entropy minus the expected
/// posterior entropy, floored at 0 (rounding can leave a few ulps below). 0
/// for a certain cell (`p ∈ {0, 1}`) and for any `p` or `q` outside [0, 1].
///
/// The oracle of [`crate::explore::cell_mutual_information`].
pub fn cell_mutual_information(p: f64, q: f64) -> f64 {
    if !(p > 0.0 && p < 1.0 && (0.0..=1.0).contains(&q)) {
        return 0.0;
    }
    // The two readings the channel can give, each as (how likely the reading
    // is, how likely "occupied and this reading" is): Bayes' rule divides the
    // second by the first.
    let reads_occupied = q * p + (1.0 - q) * (1.0 - p);
    let readings = [
        (reads_occupied, q * p),
        (1.0 - reads_occupied, (1.0 - q) * p),
    ];
    let after: f64 = readings
        .iter()
        .map(|&(likely, joint)| {
            let belief = if likely > 0.0 { joint / likely } else { 0.0 };
            likely * binary_entropy(belief)
        })
        .sum();
    (binary_entropy(p) - after).max(0.0)
}

/// Expected entropy reduction, bits, of one scan from `pose`: over the beams
/// in order, over each beam's cells in order, `Σ reach · I(p, q)`, where the
/// reach is the running product `Π (1 − p)` of the cells before, and each cell
/// is scored by the first beam that reaches it.
///
/// The oracle of [`crate::explore::InfoGainEstimator::expected_gain`].
pub fn expected_gain(grid: &OccGrid, pose: &Pose, sensor: &SensingParams) -> f64 {
    let from = grid.world_to_cell([pose.x, pose.y]);
    let mut counted = vec![false; grid.len()];
    let mut bits = 0.0;
    for k in 0..sensor.n_beams {
        let bearing = pose.heading + beam_bearing(k, sensor.n_beams, sensor.fov);
        let far = grid.world_to_cell([
            pose.x + sensor.max_range * libm::cos(bearing),
            pose.y + sensor.max_range * libm::sin(bearing),
        ]);
        // P(the beam gets this far): every cell it has crossed was empty.
        let mut unblocked = 1.0;
        for i in bresenham(from, far).map_while(|(x, y)| grid.index_checked(x, y)) {
            if unblocked < MIN_REACH {
                break;
            }
            let p = probability(grid.log_odds()[i]);
            if !std::mem::replace(&mut counted[i], true) {
                bits += unblocked * cell_mutual_information(p, sensor.q);
            }
            // A cell an earlier beam counted blocks this one all the same.
            unblocked *= 1.0 - p;
        }
    }
    bits
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::explore::{self, InfoGainEstimator};
    use crate::reference::maps;
    use crate::rng::SeededRng;

    /// A planner's sensor: the chapter's, or a random one.
    fn sensor(rng: &mut SeededRng, chapter: bool) -> SensingParams {
        if chapter {
            return SensingParams::default();
        }
        SensingParams {
            n_beams: 1 + rng.below(40) as usize,
            fov: rng.range(0.01, 2.0 * core::f64::consts::PI),
            max_range: rng.range(0.1, 8.0),
            q: rng.range(0.5, 1.0),
        }
    }

    /// Random poses (edges, walls, every heading) on `g`, each scored by the
    /// reference and by one estimator reused across poses (its memos warm).
    fn agree(g: &OccGrid, seed: u64, poses: usize, chapter: bool) -> Result<(), TestCaseError> {
        let mut rng = SeededRng::new(seed);
        let mut fast = InfoGainEstimator::new();
        for _ in 0..poses {
            let s = sensor(&mut rng, chapter);
            let pose = maps::random_pose(g, &mut rng);
            let (plain, quick) = (
                expected_gain(g, &pose, &s),
                fast.expected_gain(g, &pose, &s),
            );
            prop_assert_eq!(plain.to_bits(), quick.to_bits(), "{:?} {:?}", pose, s);
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(maps::cases(256))]

        /// Every prior, every reliability, and the edges: the same bits.
        #[test]
        fn the_plain_mutual_information_is_the_fast_ones(p in -0.1f64..1.1, q in -0.1f64..1.1) {
            for (p, q) in [(p, q), (p, 0.9), (0.5, q)] {
                prop_assert_eq!(
                    cell_mutual_information(p, q).to_bits(),
                    explore::cell_mutual_information(p, q).to_bits()
                );
            }
        }

        #[test]
        fn expected_gains_on_random_grids_are_the_chapters(
            w in 1usize..50, h in 1usize..40, seed in any::<u64>(), bias in 0u64..4,
            chapter in any::<bool>(),
        ) {
            let g = maps::random_grid(w, h, 0.15, seed, bias);
            agree(&g, seed ^ 3, 6, chapter)?;
        }

        #[test]
        fn expected_gains_on_partly_scanned_worlds_are_the_chapters(
            w in 6usize..60, h in 6usize..45, density in 0.0f64..0.3, seed in any::<u64>(),
            scans in 0usize..6,
        ) {
            let Some(world) = maps::random_world(w, h, density, seed) else {
                return Ok(());
            };
            let g = maps::scanned(&world, scans, seed ^ 4);
            agree(&g, seed ^ 5, 6, true)?;
        }
    }

    #[test]
    fn certain_cells_and_the_channels_edges() {
        for p in [0.0, 1.0, -0.0, f64::NAN, f64::INFINITY, 1e-300, 1.0 - 1e-16] {
            for q in [0.0, 0.5, 1.0, 0.9, f64::NAN, 1.5] {
                assert_eq!(
                    cell_mutual_information(p, q).to_bits(),
                    explore::cell_mutual_information(p, q).to_bits(),
                    "p {p} q {q}"
                );
            }
        }
        // The capacity of the chapter's channel at p = ½.
        let capacity = 1.0 - binary_entropy(0.9);
        assert!((cell_mutual_information(0.5, 0.9) - capacity).abs() < 1e-12);
    }

    #[test]
    fn the_apartment_mid_run_scores_the_robots_scan_as_the_estimator_does() {
        let e = maps::apartment_mid_run(40);
        let s = e.config().planner;
        let here = e.pose();
        let plain = expected_gain(e.grid(), &here, &s);
        assert!(plain > 1.0, "{plain} bits");
        assert_eq!(
            plain.to_bits(),
            explore::expected_gain(e.grid(), &here, &s).to_bits()
        );
        agree(e.grid(), 24, 200, true).unwrap();
    }
}
