//! Utility: pricing bits against metres.
//!
//! Each reachable frontier region yields one candidate action: drive to the
//! cheapest reachable cell within `radius` cells of the region's
//! representative (the chapter's `nearest_reachable(representative, 4)`) and
//! scan from there, facing the region's centroid. A robot already standing
//! within `radius` of the representative gets its own cell, at `C = 0`: the
//! candidate nearest-frontier (`w_I = 0`) can never turn down, whatever the
//! scan from there is worth. The candidate carries
//! * `I` — expected information gain of that scan, bits;
//! * `C` — navigation-field path cost to the target, metres;
//! * `Δ` — the graph-information term: the predicted change in ln Dopt of the
//!   pose graph (see [`crate::explore::GraphGainModel`]); absent with ideal
//!   localization, which keeps no graph;
//! * `U = w_I·I + w_G·Δ − w_C·C`.
//!
//! Candidates are sorted by `U` descending; equal utilities go to the cheaper
//! candidate, then to the lower frontier index, so the order is a pure
//! function of the map. Frontiers whose neighbourhood is unreachable are
//! skipped, never an error.

use serde::Serialize;

use crate::explore::Frontier;
use crate::explore::InfoGainEstimator;
use crate::explore::NavField;
use crate::explore::OccGrid;
use crate::explore::{Pose, SensingParams};

/// The three weights of the utility. Units: `w_I` per bit, `w_C` per metre,
/// `w_G` per nat of graph information.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct UtilityWeights {
    /// Price of one expected bit (1 for the utility policy, 0 for nearest).
    pub w_i: f64,
    /// Price of one nat of graph information per degree of freedom. Ideal
    /// localization keeps no pose graph, so [`Config::validate`] holds it at 0
    /// there.
    ///
    /// [`Config::validate`]: crate::explore::Config::validate
    pub w_g: f64,
    /// Price of one metre of path (0.35 by default, 0–2 accepted).
    pub w_c: f64,
}

impl Default for UtilityWeights {
    fn default() -> Self {
        Self {
            w_i: 1.0,
            w_g: 0.0,
            w_c: crate::explore::W_C_DEFAULT,
        }
    }
}

/// One scored sensing action.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Candidate {
    /// Index into the frontier list the candidate was built from; `None` for a
    /// loop-closing candidate.
    pub frontier: Option<usize>,
    /// The old pose-graph node a loop-closing candidate drives back to
    /// re-observe (the chapter's `CloseLoop { node }`); `None` for a frontier.
    pub close_loop: Option<usize>,
    /// Target cell `[x, y]`.
    pub target: [usize; 2],
    /// Heading of the sensing pose, radians (towards the region's centroid).
    pub heading: f64,
    /// `I(a)`, bits.
    pub info_bits: f64,
    /// `C(a)`, metres of path.
    pub cost_m: f64,
    /// `Δ_a`, the predicted change in ln Dopt of the pose graph the candidate's
    /// path would produce; absent (`None`, JSON `null`) for a run that keeps no
    /// pose graph, as the grid explorer with ideal localization does.
    pub graph_gain: Option<f64>,
    /// `U(a)`.
    pub utility: f64,
}

/// The graph term of a candidate: `Δ` for the sensing pose at the end of a
/// path of so many metres.
pub type GraphGainFn<'a> = &'a dyn Fn(&Pose, f64) -> f64;

/// Scores one candidate per reachable frontier region.
///
/// The target is given by [`region_target`]; a region none of whose cells is
/// reachable has no candidate. `graph_gain` is `None` for a run that keeps no
/// pose graph: its candidates' `graph_gain` is then absent.
#[allow(clippy::too_many_arguments)]
pub fn score_candidates(
    grid: &OccGrid,
    frontiers: &[Frontier],
    nav: &NavField,
    sensor: &SensingParams,
    weights: &UtilityWeights,
    radius: usize,
    gain: &mut InfoGainEstimator,
    graph_gain: Option<GraphGainFn<'_>>,
) -> Vec<Candidate> {
    let mut out = Vec::with_capacity(frontiers.len());
    for (k, f) in frontiers.iter().enumerate() {
        let Some((target, cost)) = region_target(grid, f, nav, radius) else {
            continue;
        };
        let (tx, ty) = grid.xy(target);
        let (dx, dy) = (f.centroid[0] - tx as f64, f.centroid[1] - ty as f64);
        let heading = if dx == 0.0 && dy == 0.0 {
            0.0
        } else {
            libm::atan2(dy, dx)
        };
        let pose = Pose::at_cell(grid, (tx, ty), heading);
        let info = gain.expected_gain(grid, &pose, sensor);
        // Without a pose graph there is no graph term (not a zero one).
        let graph_gain = graph_gain.map(|g| g(&pose, cost));
        let graph_term = graph_gain.map_or(0.0, |g| weights.w_g * g);
        let utility = weights.w_i * info + graph_term - weights.w_c * cost;
        out.push(Candidate {
            frontier: Some(k),
            close_loop: None,
            target: [tx, ty],
            heading,
            info_bits: info,
            cost_m: cost,
            graph_gain,
            utility,
        });
    }
    sort_candidates(&mut out);
    out
}

/// Where the robot goes to look at region `f`: the cheapest reachable cell
/// within `radius` cells of the representative
/// ([`NavField::cheapest_reachable`], the chapter's target rule, which also
/// covers a representative that inflation has made unreachable).
///
/// Regions are 8-connected but the robot never cuts a wall corner, so a
/// region can straddle a corner: its representative is then walled off from
/// the robot while other members are not. When nothing within `radius` of the
/// representative is reachable, the rule is applied to the reachable member
/// nearest the representative instead (ties to the cheaper, then the lower
/// index). A region is skipped only when none of its cells is reachable, so a
/// map is never declared finished while a reachable frontier cell is left.
pub fn region_target(
    grid: &OccGrid,
    f: &Frontier,
    nav: &NavField,
    radius: usize,
) -> Option<(usize, f64)> {
    let rep = (f.representative[0], f.representative[1]);
    if let Some(t) = nav.cheapest_reachable(rep, radius) {
        return Some(t);
    }
    let d2 = |c: &[usize; 2]| {
        let (dx, dy) = (c[0] as i64 - rep.0 as i64, c[1] as i64 - rep.1 as i64);
        dx * dx + dy * dy
    };
    let member = f
        .cells
        .iter()
        .map(|c| (d2(c), nav.cost(grid.index(c[0], c[1])), c))
        .filter(|m| m.1.is_finite())
        .min_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)))?
        .2;
    nav.cheapest_reachable((member[0], member[1]), radius)
}

/// Best first: utility descending, then cost ascending, then frontier index
/// (loop-closing candidates first), then the loop's node.
pub fn sort_candidates(c: &mut [Candidate]) {
    c.sort_by(|a, b| {
        b.utility
            .total_cmp(&a.utility)
            .then_with(|| a.cost_m.total_cmp(&b.cost_m))
            .then_with(|| a.frontier.cmp(&b.frontier))
            .then_with(|| a.close_loop.cmp(&b.close_loop))
    });
}

/// The gain-per-cost rate of a candidate, with the cost floored at `min_cost`
/// metres so that a frontier under the wheels (C ≈ 0) reads as "I bits for
/// one cell of travel" rather than an infinite rate.
pub fn gain_rate(c: &Candidate, min_cost: f64) -> f64 {
    c.info_bits / c.cost_m.max(min_cost)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::explore::detect_frontiers;
    use crate::explore::ClassThresholds;

    use crate::explore::map::sketch::sketch as grid_from;

    #[test]
    fn unreachable_frontiers_are_skipped_not_fatal() {
        // Two free pockets split by a wall; the robot is in the left one.
        let g = grid_from(&["ff?#ff?", "ff?#ff?", "ff?#ff?"]);
        let th = ClassThresholds::default();
        let fr = detect_frontiers(&g, &th, 1);
        assert_eq!(fr.len(), 2);
        let nav = crate::explore::NavField::new(&g, 0, &th, 0);
        let c = score_candidates(
            &g,
            &fr,
            &nav,
            &SensingParams::default(),
            &UtilityWeights::default(),
            1,
            &mut InfoGainEstimator::new(),
            None,
        );
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].frontier, Some(0));
        assert!(c[0].info_bits > 0.0);
    }

    #[test]
    fn sorted_best_first_with_deterministic_ties() {
        let mk = |frontier, utility, cost_m| Candidate {
            frontier: Some(frontier),
            close_loop: None,
            target: [0, 0],
            heading: 0.0,
            info_bits: 0.0,
            cost_m,
            graph_gain: None,
            utility,
        };
        let mut c = vec![
            mk(0, 1.0, 2.0),
            mk(1, 3.0, 1.0),
            mk(2, 1.0, 1.0),
            mk(3, 1.0, 1.0),
        ];
        sort_candidates(&mut c);
        let order: Vec<usize> = c.iter().filter_map(|c| c.frontier).collect();
        assert_eq!(order, vec![1, 2, 3, 0]);
    }

    #[test]
    fn candidate_serializes_for_javascript() {
        let c = Candidate {
            frontier: Some(2),
            close_loop: None,
            target: [3, 4],
            heading: 0.5,
            info_bits: 12.0,
            cost_m: 1.5,
            graph_gain: None,
            utility: 11.475,
        };
        let v = serde_json::to_value(&c).unwrap();
        assert_eq!(v["target"], serde_json::json!([3, 4]));
        assert_eq!(v["cost_m"], 1.5);
        // No pose graph, no graph term: absent, not zero.
        assert!(v["graph_gain"].is_null());
    }
}
