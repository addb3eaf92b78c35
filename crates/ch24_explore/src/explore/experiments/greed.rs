//! The chapter's fifth exercise, "make greed win": runs in which nearest
//! frontier has resolved more of the map than the utility policy at the same
//! distance travelled, found by scanning seeds and the `w_C` grid.
//!
//! Two runs are compared as the widget's compare mode draws them: cells
//! resolved against distance, each a step function of its trace (a run has
//! resolved, at `d` metres, what its last trace point at or before `d` had).

use core::ops::RangeInclusive;

use serde::Serialize;

use crate::explore::{resolved_at, Config, Explorer, Policy, TracePoint, World};
use crate::explore::{W_C_MAX, W_C_MIN, W_C_STEP};

/// How far ahead nearest frontier must be to count as leading: five
/// percentage points of the map's cells (240 of the apartment's 4,800, 5.4 m²
/// of floor). At one point, three in four of the (seed, `w_C`) pairs of seeds
/// 1–10 qualify, many by under two points; five keeps the leads a reader can
/// see on the map.
pub const GREED_MARGIN: f64 = 0.05;

/// The distances two runs are compared at: every one either trace has a
/// point at, in order, up to the shorter run's end (returned too).
fn compared_at(a: &[TracePoint], b: &[TracePoint]) -> (Vec<f64>, f64) {
    let end = |t: &[TracePoint]| t.last().map_or(0.0, |p| p.distance_m);
    let common_m = end(a).min(end(b));
    let mut at: Vec<f64> = a
        .iter()
        .chain(b)
        .map(|t| t.distance_m)
        .filter(|&d| d <= common_m)
        .collect();
    at.sort_by(f64::total_cmp);
    at.dedup();
    (at, common_m)
}

/// Where one run leads another, compared at every distance either trace has
/// a point at, up to the shorter run's end.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Lead {
    /// The first distance at which the leader is ahead by [`GREED_MARGIN`].
    pub from_m: f64,
    /// The distance of its largest lead.
    pub largest_at_m: f64,
    /// Cells resolved there by the leader and by the other run.
    pub leader_resolved: f64,
    pub other_resolved: f64,
    /// The compared distances at which it leads by the margin, in metres of
    /// the common path (each distance counts until the next one compared).
    pub leading_m: f64,
    /// Where the comparison ends: the shorter run's total distance.
    pub common_m: f64,
}

/// Where `leader` is ahead of `other` by at least [`GREED_MARGIN`] at equal
/// distance, or `None` if it never is.
pub fn lead(leader: &[TracePoint], other: &[TracePoint]) -> Option<Lead> {
    let (at, common_m) = compared_at(leader, other);
    let mut found: Option<Lead> = None;
    for (k, &d) in at.iter().enumerate() {
        let (a, b) = (resolved_at(leader, d), resolved_at(other, d));
        if a - b < GREED_MARGIN {
            continue;
        }
        let span = at.get(k + 1).map_or(0.0, |&next| next - d);
        let l = found.get_or_insert(Lead {
            from_m: d,
            largest_at_m: d,
            leader_resolved: a,
            other_resolved: b,
            leading_m: 0.0,
            common_m,
        });
        l.leading_m += span;
        if a - b > l.leader_resolved - l.other_resolved {
            (l.largest_at_m, l.leader_resolved, l.other_resolved) = (d, a, b);
        }
    }
    found
}

/// One (seed, `w_C`) at which greed wins: nearest frontier's lead over the
/// utility policy.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct GreedWin {
    #[cfg_attr(test, ts(type = "number"))]
    pub seed: u64,
    pub w_c: f64,
    #[serde(flatten)]
    pub lead: Lead,
}

/// The `w_C` slider's grid: every step from its least to its greatest value.
pub fn w_c_grid() -> Vec<f64> {
    let steps = libm::round((W_C_MAX - W_C_MIN) / W_C_STEP) as usize;
    (0..=steps)
        .map(|k| libm::round((W_C_MIN + k as f64 * W_C_STEP) * 100.0) / 100.0)
        .collect()
}

fn trace_of(world: &World, config: Config, seed: u64) -> Result<Vec<TracePoint>, String> {
    let mut e = Explorer::new(world.clone(), config, seed)?;
    e.run_to_end();
    Ok(e.trace().to_vec())
}

/// Every (seed, `w_C`) of `seeds` × `w_cs` at which nearest frontier leads
/// the utility policy, seed by seed, `w_C` in the order given. Nearest
/// frontier ignores `w_C`, so it runs once per seed.
pub fn greed_wins(
    world: &World,
    seeds: RangeInclusive<u64>,
    w_cs: &[f64],
) -> Result<Vec<GreedWin>, String> {
    let mut wins = Vec::new();
    for seed in seeds {
        let nearest = trace_of(world, Config::new(Policy::Nearest), seed)?;
        for &w_c in w_cs {
            let utility = trace_of(world, Config::new(Policy::Utility).with_w_c(w_c), seed)?;
            if let Some(lead) = lead(&nearest, &utility) {
                wins.push(GreedWin { seed, w_c, lead });
            }
        }
    }
    Ok(wins)
}

/// Where two runs' curves of cells resolved against distance cross: from
/// `distance_m` on, `leader` has resolved more than `other`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Crossing {
    pub distance_m: f64,
    pub leader: Policy,
    pub other: Policy,
}

/// Every crossing of two runs, compared at every distance either trace has a
/// point at, up to the shorter run's end: the distances at which the one
/// ahead changes (an equal share is no change).
pub fn crossings(a: (Policy, &[TracePoint]), b: (Policy, &[TracePoint])) -> Vec<Crossing> {
    let (at, _) = compared_at(a.1, b.1);
    let mut ahead: Option<bool> = None;
    let mut out = Vec::new();
    for d in at {
        let diff = resolved_at(a.1, d) - resolved_at(b.1, d);
        if diff == 0.0 {
            continue;
        }
        let a_ahead = diff > 0.0;
        if ahead.is_some_and(|was| was != a_ahead) {
            let (leader, other) = if a_ahead { (a.0, b.0) } else { (b.0, a.0) };
            out.push(Crossing {
                distance_m: d,
                leader,
                other,
            });
        }
        ahead = Some(a_ahead);
    }
    out
}

/// One run of a comparison: its trace.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct ComparedRun {
    pub policy: Policy,
    pub trace: Vec<TracePoint>,
}

/// Policies run on the same world, seed and `w_C`, as the widget's compare
/// mode draws them, and where each pair's curves cross.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Comparison {
    #[cfg_attr(test, ts(type = "number"))]
    pub seed: u64,
    pub w_c: f64,
    pub runs: Vec<ComparedRun>,
    pub crossings: Vec<Crossing>,
}

/// Runs each of `policies` (the default configuration, with `w_C`) on the
/// apartment with `seed` to its end, and finds where their curves cross.
pub fn compare(
    world: &World,
    policies: &[Policy],
    seed: u64,
    w_c: f64,
) -> Result<Comparison, String> {
    let runs = policies
        .iter()
        .map(|&policy| {
            let config = Config::new(policy).with_w_c(w_c);
            Ok(ComparedRun {
                policy,
                trace: trace_of(world, config, seed)?,
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let mut found = Vec::new();
    for (i, a) in runs.iter().enumerate() {
        for b in &runs[i + 1..] {
            found.extend(crossings((a.policy, &a.trace), (b.policy, &b.trace)));
        }
    }
    found.sort_by(|x, y| x.distance_m.total_cmp(&y.distance_m));
    Ok(Comparison {
        seed,
        w_c,
        runs,
        crossings: found,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(points: &[(f64, f64)]) -> Vec<TracePoint> {
        points
            .iter()
            .enumerate()
            .map(|(step, &(distance_m, cells_resolved))| TracePoint {
                step,
                distance_m,
                entropy_bits: 0.0,
                cells_resolved,
                bits_per_metre: 0.0,
                recent_bits_per_metre: 0.0,
                stalled: false,
            })
            .collect()
    }

    #[test]
    fn a_run_has_resolved_what_its_last_point_at_or_before_the_distance_had() {
        let t = run(&[(0.0, 0.1), (1.0, 0.2), (1.0, 0.25), (2.5, 0.4)]);
        assert_eq!(resolved_at(&t, 0.0), 0.1);
        assert_eq!(resolved_at(&t, 0.99), 0.1);
        // A rescan in place at 1 m: the later point counts.
        assert_eq!(resolved_at(&t, 1.0), 0.25);
        assert_eq!(resolved_at(&t, 2.49), 0.25);
        assert_eq!(resolved_at(&t, 9.0), 0.4);
    }

    #[test]
    fn a_lead_is_measured_at_equal_distance_up_to_the_shorter_run() {
        let greedy = run(&[(0.0, 0.1), (1.0, 0.3), (2.0, 0.33)]);
        let planner = run(&[(0.0, 0.1), (0.5, 0.12), (1.5, 0.36), (4.0, 0.9)]);
        let l = lead(&greedy, &planner).unwrap();
        // Compared at 0, 0.5, 1, 1.5 and 2 m: ahead by the margin at 1 m only
        // (0.30 against 0.12).
        assert_eq!(l.from_m, 1.0);
        assert_eq!(l.largest_at_m, 1.0);
        assert_eq!((l.leader_resolved, l.other_resolved), (0.3, 0.12));
        assert_eq!(l.leading_m, 0.5);
        assert_eq!(l.common_m, 2.0);
        // The other way round the planner is ahead at 0.5 m by 0.02 and at 2 m
        // by 0.03, under the margin, and at 1.5 m by 0.06.
        let back = lead(&planner, &greedy).unwrap();
        assert_eq!((back.from_m, back.largest_at_m), (1.5, 1.5));
        assert_eq!(back.leading_m, 0.5);
        // Equal runs: no lead.
        assert_eq!(lead(&greedy, &greedy), None);
    }

    #[test]
    fn curves_cross_where_the_one_ahead_changes() {
        let a = run(&[(0.0, 0.1), (1.0, 0.3), (2.0, 0.4), (3.0, 0.5)]);
        let b = run(&[(0.0, 0.1), (1.5, 0.35), (2.5, 0.6), (4.0, 0.9)]);
        // 0: equal; 1: a ahead; 1.5: b ahead (0.35 > 0.3); 2: a (0.4 > 0.35);
        // 2.5: b (0.6 > 0.4); 3: b. Past 3 m (a's end) nothing is compared.
        let c = crossings((Policy::Nearest, &a), (Policy::Utility, &b));
        let at: Vec<_> = c.iter().map(|x| (x.distance_m, x.leader)).collect();
        assert_eq!(
            at,
            [
                (1.5, Policy::Utility),
                (2.0, Policy::Nearest),
                (2.5, Policy::Utility)
            ]
        );
        assert!(c.iter().all(|x| x.leader != x.other));
        assert!(crossings((Policy::Nearest, &a), (Policy::Utility, &a)).is_empty());
    }

    #[test]
    fn the_w_c_grid_is_the_sliders() {
        let g = w_c_grid();
        assert_eq!(g.len(), 41);
        assert_eq!((g[0], g[7], g[40]), (0.0, 0.35, 2.0));
        assert!(g.windows(2).all(|w| w[1] > w[0]));
    }
}
