//! Expected information gain: what a scan that has not been taken is worth.
//!
//! Each cell is read through a binary symmetric channel of reliability `q`;
//! its gain is the mutual information between the cell and that reading. A
//! beam reaches cell `k` only if every cell before it is empty, so cell `k`'s
//! gain is discounted by the running product `R_k = Π_{j<k} (1 − p_j)`. A
//! sensing pose is worth the sum over its beams, with two refinements:
//! a visited set scores each cell once per pose (neighbouring beams share
//! cells near the robot), and a cell that was already scored still blocks
//! the beam — occlusion belongs to the map, not to the bookkeeping. The walk
//! stops when the reach drops below `min_reach` (1e-3 by default).

use serde::Serialize;

pub use crate::explore::binary_entropy;
use crate::explore::kernels::{memo_slot, LineTable, Turns, MEMO_EMPTY, MEMO_SIZE};
use crate::explore::sensing::beam_end_memo;
use crate::explore::{beam_bearing, OccGrid, Pose, RangeSensor};

/// The sensor as the planner models it (the chapter's `SensingParams`). The
/// chapter calls the reliability `z_hit`; here it is `q`, the symbol of
/// [`cell_mutual_information`](crate::explore::cell_mutual_information)`(p, q)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SensingParams {
    /// Beams the planner casts from a candidate pose.
    pub n_beams: usize,
    /// Field of view they spread over, radians.
    pub fov: f64,
    /// Reach of each beam, metres.
    pub max_range: f64,
    /// Probability the inverse model calls one cell correctly.
    pub q: f64,
}

impl Default for SensingParams {
    /// The simulated sensor's geometry with only 12 beams: the planner's model
    /// is deliberately coarser than the estimator it feeds (and cheaper).
    fn default() -> Self {
        let s = RangeSensor::default();
        Self {
            n_beams: 12,
            fov: s.fov,
            max_range: s.max_range,
            q: 0.9,
        }
    }
}

impl SensingParams {
    pub fn validate(&self) -> Result<(), String> {
        RangeSensor {
            n_beams: self.n_beams,
            fov: self.fov,
            max_range: self.max_range,
            noise_sigma: 0.0,
        }
        .validate()?;
        if !(self.q > 0.5 && self.q <= 1.0) {
            return Err(format!("q must be in (0.5, 1] (got {})", self.q));
        }
        Ok(())
    }
}

/// Reach below which a beam's remaining cells are ignored.
pub const MIN_REACH: f64 = 1e-3;

/// What one reading of a cell with prior `p` through a channel of
/// reliability `q` can do to it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Observation {
    /// P(reading says occupied).
    pub p_reads_occupied: f64,
    /// Posterior after an "occupied" reading.
    pub posterior_if_occupied: f64,
    /// Posterior after a "free" reading.
    pub posterior_if_free: f64,
}

/// Bayes' rule for one cell and one binary reading.
pub fn observe(p: f64, q: f64) -> Observation {
    // The channel reports "occupied" when it is right about an occupied cell
    // or wrong about a free one.
    let right_occ = q * p;
    let wrong_free = (1.0 - q) * (1.0 - p);
    let says_occupied = right_occ + wrong_free;
    let says_free = 1.0 - says_occupied;
    let wrong_occ = (1.0 - q) * p;
    Observation {
        p_reads_occupied: says_occupied,
        posterior_if_occupied: if says_occupied > 0.0 {
            right_occ / says_occupied
        } else {
            0.0
        },
        posterior_if_free: if says_free > 0.0 {
            wrong_occ / says_free
        } else {
            0.0
        },
    }
}

/// I(mᵢ; zᵢ) in bits: prior entropy minus the expected posterior entropy.
///
/// Equals the channel capacity 1 − H_b(q) at p = ½ and 0 for a certain cell
/// (p ∈ {0, 1}) or anything outside [0, 1]. Never negative.
pub fn cell_mutual_information(p: f64, q: f64) -> f64 {
    if !(p > 0.0 && p < 1.0 && (0.0..=1.0).contains(&q)) {
        return 0.0;
    }
    // Gibbs' inequality makes the difference non-negative; the floor only
    // removes rounding below zero (a few ulps, tested below).
    entropy_drop(p, q).max(0.0)
}

/// H(mᵢ) − E_z[H(mᵢ | z)], as computed, before the floor at zero.
fn entropy_drop(p: f64, q: f64) -> f64 {
    let o = observe(p, q);
    let expected = o.p_reads_occupied * binary_entropy(o.posterior_if_occupied)
        + (1.0 - o.p_reads_occupied) * binary_entropy(o.posterior_if_free);
    binary_entropy(p) - expected
}

/// One cell's share of a beam.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CellGain {
    /// Probability the beam gets this far.
    pub reach: f64,
    /// The cell's own mutual information (before the reach discount).
    pub mutual_info: f64,
}

/// A beam's expected gain, cell by cell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RayGain {
    /// Cells actually walked (the walk stops once reach < `min_reach`).
    pub cells: Vec<CellGain>,
    /// Σ reach · mutual_info, bits.
    pub total: f64,
}

/// The gain of one beam through cells with occupancy probabilities `probs`.
pub fn ray_info_gain(probs: &[f64], q: f64, min_reach: f64) -> RayGain {
    let mut reach = 1.0;
    let mut cells = Vec::with_capacity(probs.len());
    let mut total = 0.0;
    for &p in probs {
        if reach < min_reach {
            break;
        }
        let mi = cell_mutual_information(p, q);
        cells.push(CellGain {
            reach,
            mutual_info: mi,
        });
        total += reach * mi;
        reach *= 1.0 - p.clamp(0.0, 1.0);
    }
    RayGain { cells, total }
}

/// Reusable state for [`InfoGainEstimator::expected_gain`]: the visited set as a
/// stamp per cell, a memo of I(p, q) keyed on the exact log-odds bits (so a
/// hit returns exactly what a recomputation would; direct-mapped, as the
/// grid's memo of p: evidence comes in steps, so a map holds few values), and
/// the table of the beams' lines and their directions' cosines and sines.
#[derive(Clone, Debug, Default)]
pub struct InfoGainEstimator {
    stamp: Vec<u32>,
    current: u32,
    memo: Vec<(u64, f64)>,
    memo_q: f64,
    lines: LineTable,
    turns: Turns,
}

impl InfoGainEstimator {
    pub fn new() -> Self {
        Self::default()
    }

    fn prepare(&mut self, n: usize, q: f64) {
        if self.stamp.len() != n {
            self.stamp = vec![0; n];
            self.current = 0;
        }
        if self.memo.is_empty() || self.memo_q.to_bits() != q.to_bits() {
            self.memo = vec![(MEMO_EMPTY, 0.0); MEMO_SIZE];
            self.memo_q = q;
        }
        self.current = self.current.wrapping_add(1);
        if self.current == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.current = 1;
        }
    }

    /// Expected entropy reduction (bits) of one scan from `pose`.
    pub fn expected_gain(&mut self, grid: &OccGrid, pose: &Pose, sensor: &SensingParams) -> f64 {
        self.prepare(grid.len(), sensor.q);
        let origin = grid.world_to_cell([pose.x, pose.y]);
        let mut total = 0.0;
        for k in 0..sensor.n_beams {
            let bearing = beam_bearing(k, sensor.n_beams, sensor.fov);
            let end = beam_end_memo(grid, pose, bearing, sensor.max_range, &mut self.turns);
            let mut reach = 1.0f64;
            let Self {
                stamp,
                current,
                memo,
                lines,
                ..
            } = self;
            lines.walk(grid, origin, end, 0, |_, i| {
                if reach < MIN_REACH {
                    return false;
                }
                if stamp[i] != *current {
                    stamp[i] = *current;
                    let bits = grid.log_odds()[i].to_bits();
                    let slot = &mut memo[memo_slot(bits)];
                    if slot.0 != bits {
                        *slot = (bits, cell_mutual_information(grid.prob(i), sensor.q));
                    }
                    total += reach * slot.1;
                }
                // Scored or not, the cell still stands in the beam's way.
                reach *= 1.0 - grid.prob(i);
                true
            });
        }
        total
    }
}

/// One-off convenience over [`InfoGainEstimator::expected_gain`].
pub fn expected_gain(grid: &OccGrid, pose: &Pose, sensor: &SensingParams) -> f64 {
    InfoGainEstimator::new().expected_gain(grid, pose, sensor)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, eps: f64) -> bool {
        (a - b).abs() <= eps
    }

    #[test]
    fn binary_entropy_of_0_9_is_0_4690() {
        assert!(close(binary_entropy(0.9), 0.4690, 5e-5));
        assert_eq!(binary_entropy(0.5), 1.0);
    }

    #[test]
    fn capacity_at_half_with_q_0_9_is_0_5310() {
        let i = cell_mutual_information(0.5, 0.9);
        assert!(close(i, 0.5310, 5e-5), "{i}");
        assert!(close(i, 1.0 - binary_entropy(0.9), 1e-12));
        // No cell is worth more than the capacity.
        for k in 1..100 {
            assert!(cell_mutual_information(k as f64 / 100.0, 0.9) <= i + 1e-12);
        }
    }

    #[test]
    fn counterexample_surprising_reading_raises_entropy_yet_gain_is_0_2111() {
        let o = observe(0.9, 0.9);
        let p_free = 1.0 - o.p_reads_occupied;
        assert!(close(p_free, 0.18, 1e-12));
        assert!(close(o.posterior_if_free, 0.5, 1e-12));
        assert!(close(o.posterior_if_occupied, 0.9878, 5e-5));
        // The free reading raises this cell's entropy by 0.531 bits, from 0.469 to 1 ...
        let rise = binary_entropy(o.posterior_if_free) - binary_entropy(0.9);
        assert!(close(rise, 0.531, 5e-4), "{rise}");
        // ... the occupied one lowers it to 0.0950, so E_z[H] = 0.18 · 1 + 0.82 · 0.0950 ...
        assert!(close(binary_entropy(o.posterior_if_occupied), 0.0950, 5e-5));
        let expected = p_free * 1.0 + o.p_reads_occupied * binary_entropy(o.posterior_if_occupied);
        assert!(close(expected, 0.2579, 5e-5), "{expected}");
        // ... and on average the reading is worth 0.4690 − 0.2579 = 0.2111 bits.
        let i = cell_mutual_information(0.9, 0.9);
        assert!(close(i, 0.2111, 5e-5), "{i}");
    }

    #[test]
    fn five_cell_ray_into_the_unknown_is_1_0288_bits() {
        let unknown = ray_info_gain(&[0.5; 5], 0.9, MIN_REACH);
        assert!(close(
            unknown.cells[0].mutual_info,
            1.0 - binary_entropy(0.9),
            1e-12
        ));
        assert!(close(unknown.cells[3].reach, 0.125, 1e-12));
        assert!(close(unknown.total, 1.0288, 1e-4), "{}", unknown.total);
    }

    #[test]
    fn mapped_ray_is_0_12183_bits_and_eight_times_less() {
        let unknown = ray_info_gain(&[0.5; 5], 0.9, MIN_REACH);
        let mapped = ray_info_gain(&[0.01; 5], 0.9, MIN_REACH);
        assert!(close(mapped.cells[0].mutual_info, 0.02486, 1e-5));
        assert!(close(mapped.total, 0.12183, 1e-4), "{}", mapped.total);
        assert!(unknown.total / mapped.total > 8.0);
    }

    #[test]
    fn worse_sensor_q_0_7_gives_0_2300_bits() {
        let r = ray_info_gain(&[0.5; 5], 0.7, MIN_REACH);
        assert!(close(r.total, 0.2300, 1e-4), "{}", r.total);
        // Exercise 2: a factor of 4.5 for a sensor only 22 % less reliable.
        let ratio = ray_info_gain(&[0.5; 5], 0.9, MIN_REACH).total / r.total;
        assert!(close(ratio, 4.5, 0.05), "{ratio}");
    }

    #[test]
    fn certain_cell_is_worth_nothing() {
        assert_eq!(cell_mutual_information(0.0, 0.99), 0.0);
        assert_eq!(cell_mutual_information(1.0, 0.99), 0.0);
        assert_eq!(cell_mutual_information(f64::NAN, 0.9), 0.0);
    }

    #[test]
    fn ray_truncates_once_reach_is_negligible() {
        let r = ray_info_gain(&[0.5; 40], 0.9, MIN_REACH);
        // Cell k is reached with 0.5^k; 0.5^10 < 1e-3, so ten cells are walked.
        assert_eq!(r.cells.len(), 10);
    }

    #[test]
    fn gains_are_non_negative_before_the_floor_and_zero_only_for_a_useless_sensor() {
        for a in 1..200 {
            for b in 0..=20 {
                let p = a as f64 / 200.0;
                let q = 0.5 + b as f64 / 40.0;
                let drop = entropy_drop(p, q);
                // The floor in cell_mutual_information hides rounding, not a sign error.
                assert!(drop >= -1e-15, "p {p} q {q}: {drop}");
                if b > 0 {
                    assert!(
                        drop > 0.0,
                        "an informative sensor teaches something: p {p} q {q}"
                    );
                } else {
                    assert!(drop.abs() < 1e-15, "q = 1/2 teaches nothing: p {p}");
                }
            }
        }
    }

    #[test]
    fn a_nearly_certain_cell_is_worth_nearly_nothing() {
        // The limit p → 0 (and 1), approached rather than fed to the guard.
        for p in [1e-3, 1e-6, 1e-9] {
            let near_free = cell_mutual_information(p, 0.9);
            let near_occupied = cell_mutual_information(1.0 - p, 0.9);
            assert!(
                near_free > 0.0 && near_free < 20.0 * p,
                "p {p}: {near_free}"
            );
            assert!(
                near_occupied > 0.0 && near_occupied < 20.0 * p,
                "1 − p {p}: {near_occupied}"
            );
        }
    }

    #[test]
    fn rescanning_fully_mapped_space_scores_above_zero_because_of_the_clamp() {
        let mut grid = OccGrid::new(30, 30, 0.15);
        for i in 0..grid.len() {
            grid.set_log_odds(i, -1e9); // clamped to −6.9: p = 0.001, not 0
        }
        let pose = Pose::at_cell(&grid, (15, 15), 0.0);
        let g = expected_gain(&grid, &pose, &SensingParams::default());
        assert!(g > 0.0 && g < 1.0, "{g}");
    }

    #[test]
    fn visited_set_scores_each_cell_once_but_occlusion_still_applies() {
        let grid = OccGrid::new(30, 30, 0.15);
        let pose = Pose::at_cell(&grid, (15, 15), 0.0);
        let one = SensingParams {
            n_beams: 1,
            fov: 0.01,
            max_range: 2.0,
            q: 0.9,
        };
        // Two identical beams: with the visited set the second adds nothing.
        let two = SensingParams {
            n_beams: 2,
            fov: 1e-9,
            max_range: 2.0,
            q: 0.9,
        };
        let g1 = expected_gain(&grid, &pose, &one);
        let g2 = expected_gain(&grid, &pose, &two);
        assert!(close(g1, g2, 1e-12), "{g1} vs {g2}");
        // A virgin beam is the geometric sum, truncated at the tenth cell.
        let ray = ray_info_gain(&[0.5; 14], 0.9, MIN_REACH);
        assert!(close(g1, ray.total, 1e-12));
    }

    #[test]
    fn the_planners_model_refuses_a_useless_or_impossible_sensor() {
        let ok = SensingParams::default();
        assert_eq!(ok.validate(), Ok(()));
        for q in [0.5, 0.2, 1.01, f64::NAN] {
            let e = SensingParams { q, ..ok }.validate().unwrap_err();
            assert!(e.contains("q must be in (0.5, 1]"), "{q}: {e}");
        }
        assert_eq!(SensingParams { q: 1.0, ..ok }.validate(), Ok(()));
        assert!(SensingParams { n_beams: 0, ..ok }.validate().is_err());
        assert!(SensingParams {
            max_range: f64::NAN,
            ..ok
        }
        .validate()
        .is_err());
        assert!(SensingParams { fov: -1.0, ..ok }.validate().is_err());
    }

    #[test]
    fn a_reading_that_cannot_happen_leaves_its_posterior_at_zero_not_nan() {
        // p = 0 through a perfect channel never reads occupied; p = 1 never reads free.
        let never_occupied = observe(0.0, 1.0);
        assert_eq!(never_occupied.p_reads_occupied, 0.0);
        assert_eq!(never_occupied.posterior_if_occupied, 0.0);
        let never_free = observe(1.0, 1.0);
        assert_eq!(never_free.p_reads_occupied, 1.0);
        assert_eq!(never_free.posterior_if_free, 0.0);
        // An inverted channel (q = 0) at p = 1 never reads occupied either.
        assert_eq!(observe(1.0, 0.0).posterior_if_occupied, 0.0);
    }

    #[test]
    fn a_ray_walks_the_cell_whose_reach_equals_the_floor_and_stops_after() {
        // Reach halves at each unknown cell: 1, ½, ¼, ⅛. With the floor at ¼
        // exactly, the third cell is still walked and the fourth is not.
        let ray = ray_info_gain(&[0.5; 5], 0.9, 0.25);
        let reaches: Vec<f64> = ray.cells.iter().map(|c| c.reach).collect();
        assert_eq!(reaches, [1.0, 0.5, 0.25]);
    }
}
