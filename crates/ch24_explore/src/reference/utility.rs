//! Scoring candidates with the chapter's utility `U = w_I·I + w_G·G − w_C·C`,
//! over the reference pieces.
//!
//! One candidate per frontier region, in the order of
//! [`crate::explore::score_candidates`]: the target is the cheapest reachable
//! cell within `radius` of the region's representative (or, when none is, of
//! the reachable member nearest the representative); the sensing pose stands
//! at the target's centre facing the region's centroid (heading 0 when it
//! stands on it); `I` is the reference [`expected_gain`] of that pose, `C` the
//! reference [`dijkstra`] field's cost, and `G` the graph term, absent for a
//! run without a pose graph (then `w_G·G` reads as 0). Candidates are sorted
//! by `U` descending, then `C` ascending, then by frontier: the sort is stable
//! and the candidates are made in frontier order.
//!
//! [`expected_gain`]: crate::reference::info_gain::expected_gain
//! [`dijkstra`]: crate::reference::nav_field::dijkstra

use crate::explore::{Candidate, Frontier, OccGrid, Pose, SensingParams, UtilityWeights};
use crate::reference::info_gain::expected_gain;
use crate::reference::nav_field::NavField;

/// The graph term `G` of a candidate: for the sensing pose at the end of a
/// path of so many metres.
pub type GraphGain<'a> = &'a dyn Fn(&Pose, f64) -> f64;

/// Where the robot goes to look at region `f`, and the path cost there: the
/// cheapest reachable cell within `radius` cells of the representative; if
/// there is none, the same rule round the reachable member nearest the
/// representative (ties to the cheaper, then the earlier member).
///
/// The oracle of [`crate::explore::region_target`].
pub fn region_target(
    grid: &OccGrid,
    f: &Frontier,
    nav: &NavField,
    radius: usize,
) -> Option<(usize, f64)> {
    let rep = (f.representative[0], f.representative[1]);
    nav.cheapest_reachable(rep, radius).or_else(|| {
        let d2 = |c: &[usize; 2]| c[0].abs_diff(rep.0).pow(2) + c[1].abs_diff(rep.1).pow(2);
        let cost = |c: &[usize; 2]| nav.cost(grid.index(c[0], c[1]));
        let member = f
            .cells
            .iter()
            .filter(|c| cost(c).is_finite())
            .min_by(|a, b| d2(a).cmp(&d2(b)).then(cost(a).total_cmp(&cost(b))))?;
        nav.cheapest_reachable((member[0], member[1]), radius)
    })
}

/// One scored candidate per reachable frontier region, best first;
/// `graph_gain` is `None` for a run that keeps no pose graph.
///
/// The oracle of [`crate::explore::score_candidates`].
pub fn score_candidates(
    grid: &OccGrid,
    frontiers: &[Frontier],
    nav: &NavField,
    sensor: &SensingParams,
    w: &UtilityWeights,
    radius: usize,
    graph_gain: Option<GraphGain<'_>>,
) -> Vec<Candidate> {
    let mut out: Vec<Candidate> = frontiers
        .iter()
        .enumerate()
        .filter_map(|(k, f)| {
            // Unreachable through known-free space: no candidate, no failure.
            let (target, cost) = region_target(grid, f, nav, radius)?;
            let (tx, ty) = grid.xy(target);
            let (dx, dy) = (f.centroid[0] - tx as f64, f.centroid[1] - ty as f64);
            let heading = if dx == 0.0 && dy == 0.0 {
                0.0
            } else {
                libm::atan2(dy, dx)
            };
            let pose = Pose::at_cell(grid, (tx, ty), heading);
            let i = expected_gain(grid, &pose, sensor);
            let g = graph_gain.map(|g| g(&pose, cost));
            let utility = w.w_i * i + g.map_or(0.0, |g| w.w_g * g) - w.w_c * cost;
            Some(Candidate {
                frontier: Some(k),
                close_loop: None,
                target: [tx, ty],
                heading,
                info_bits: i,
                cost_m: cost,
                graph_gain: g,
                utility,
            })
        })
        .collect();
    out.sort_by(|a, b| {
        b.utility
            .total_cmp(&a.utility)
            .then(a.cost_m.total_cmp(&b.cost_m))
    });
    out
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::explore::{self, ClassThresholds, InfoGainEstimator};
    use crate::reference::{frontier, maps, nav_field};

    /// The fast pipeline (frontiers, field, estimator, scoring) and the
    /// reference one give the same candidates in the same order, bit for bit.
    fn agree(
        g: &OccGrid,
        source: usize,
        inflate: usize,
        w: &UtilityWeights,
        radius: usize,
        graph: bool,
    ) -> Result<usize, TestCaseError> {
        let th = ClassThresholds::default();
        let s = SensingParams::default();
        // A graph term that depends on the pose and the path, as Δ does.
        let delta = |p: &Pose, c: f64| 0.01 * p.x - 0.02 * p.heading + 0.003 * c;
        let graph_gain = graph.then_some(&delta as GraphGain<'_>);
        let regions = frontier::detect_frontiers(g, &th, 1);
        let (plain_nav, fast_nav) = (
            nav_field::dijkstra(g, source, &th, inflate),
            explore::NavField::new(g, source, &th, inflate),
        );
        for f in &regions {
            prop_assert_eq!(
                region_target(g, f, &plain_nav, radius),
                explore::region_target(g, f, &fast_nav, radius)
            );
        }
        let plain = score_candidates(g, &regions, &plain_nav, &s, w, radius, graph_gain);
        let mut estimator = InfoGainEstimator::new();
        let fast = explore::score_candidates(
            g,
            &regions,
            &fast_nav,
            &s,
            w,
            radius,
            &mut estimator,
            graph_gain,
        );
        prop_assert_eq!(&plain, &fast);
        let bits = |c: &[Candidate]| -> Vec<[u64; 4]> {
            c.iter()
                .map(|c| [c.heading, c.info_bits, c.cost_m, c.utility].map(f64::to_bits))
                .collect()
        };
        prop_assert_eq!(bits(&plain), bits(&fast));
        Ok(plain.len())
    }

    proptest! {
        #![proptest_config(maps::cases(128))]

        /// Random partial maps, weights on the chapter's grid of values (so
        /// that utilities tie, as the nearest-frontier policy's `w_I = 0`
        /// makes them), radii from the robot's own cell to the chapter's 4.
        #[test]
        fn candidates_on_partly_scanned_worlds_are_the_chapters(
            w in 6usize..40, h in 6usize..30, density in 0.0f64..0.25, seed in any::<u64>(),
            scans in 1usize..5, inflate in 0usize..2, radius in 0usize..6,
            w_i in 0u32..2, w_c in 0u32..41, graph in any::<bool>(),
        ) {
            let Some(world) = maps::random_world(w, h, density, seed) else {
                return Ok(());
            };
            let g = maps::scanned(&world, scans, seed ^ 8);
            let weights = UtilityWeights { w_i: f64::from(w_i), w_g: if graph { 0.5 } else { 0.0 }, w_c: 0.05 * f64::from(w_c) };
            let (sx, sy) = world.start();
            agree(&g, g.index(sx, sy), inflate, &weights, radius, graph)?;
        }
    }

    #[test]
    fn the_apartment_mid_run_ranks_its_candidates_as_the_chapter_does() {
        let e = maps::apartment_mid_run(40);
        let [x, y] = e.robot_cell();
        let c = e.config();
        let here = e.grid().index(x, y);
        let n = agree(
            e.grid(),
            here,
            c.inflation,
            &c.weights,
            c.target_radius,
            false,
        )
        .unwrap();
        assert!(n >= 2, "{n} candidates");
        // Yamauchi's weights: every gain priced at 0, so ties go by cost.
        let nearest = UtilityWeights {
            w_i: 0.0,
            ..c.weights
        };
        agree(e.grid(), here, c.inflation, &nearest, c.target_radius, true).unwrap();
    }
}
