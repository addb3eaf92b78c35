//! The ablation's qualitative claims, as they hold on our apartment (seeds
//! 1–10, w_C = 0.35). Exact figures are printed by the `autonomous_explore`
//! example; these tests pin only the orderings.

use ch24_explore::explorer::{Config, Explorer, Summary};
use ch24_explore::info_gain::expected_gain;
use ch24_explore::policy::Policy;
use ch24_explore::world::World;

fn runs(policy: Policy, w_c: f64, seeds: u64) -> Vec<(Summary, usize)> {
    (1..=seeds)
        .map(|seed| {
            let mut e =
                Explorer::new(World::apartment(), Config::new(policy).with_w_c(w_c), seed).unwrap();
            let s = e.run_to_end();
            (s, e.stall_steps())
        })
        .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    assert!(!v.is_empty());
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = v.collect();
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn ablation_orderings_hold_on_our_floorplan() {
    let lawn = runs(Policy::Lawnmower, 0.35, 10);
    let near = runs(Policy::Nearest, 0.35, 10);
    let util = runs(Policy::Utility, 0.35, 10);
    let reached = |r: &[(Summary, usize)]| r.iter().filter(|x| x.0.reached_target).count();
    let med = |r: &[(Summary, usize)]| {
        median(r.iter().filter_map(|x| x.0.distance_to_target_m).collect())
    };

    // The lawnmower is reliable: every run clears 4000 of 4800 bits ...
    assert_eq!(reached(&lawn), 10);
    // ... yet it leaves a few per cent of the apartment unresolved.
    let lawn_cells = mean(lawn.iter().map(|x| x.0.cells_resolved));
    assert!(
        lawn_cells > 0.90 && lawn_cells < 0.97,
        "lawnmower resolves {lawn_cells}"
    );

    // Utility reaches the information target in clearly less distance.
    assert!(reached(&util) >= 9);
    let (m_util, m_lawn) = (med(&util), med(&lawn));
    assert!(
        m_util < 0.8 * m_lawn,
        "utility {m_util} m vs lawnmower {m_lawn} m"
    );
    // In most seeds, not only in the median.
    let wins = util
        .iter()
        .zip(&lawn)
        .filter(
            |(u, l)| match (u.0.distance_to_target_m, l.0.distance_to_target_m) {
                (Some(a), Some(b)) => a < b,
                (Some(_), None) => true,
                _ => false,
            },
        )
        .count();
    assert!(wins >= 8, "utility beat the lawnmower in {wins}/10 seeds");

    // Nearest frontier is the most efficient per metre travelled.
    let bpm = |r: &[(Summary, usize)]| mean(r.iter().map(|x| x.0.bits_per_metre));
    assert!(
        bpm(&near) > bpm(&util),
        "nearest {} vs utility {}",
        bpm(&near),
        bpm(&util)
    );
    assert!(bpm(&near) > bpm(&lawn));
    // It does stall with its target under the wheels (C = 0), and the runs
    // still end.
    assert!(near.iter().map(|x| x.1).sum::<usize>() > 0);
}

#[test]
fn high_cost_weight_makes_utility_choose_like_nearest() {
    // Share of decisions whose choice is also the cheapest candidate.
    let agreement = |w_c: f64| {
        let (mut agree, mut total) = (0usize, 0usize);
        for seed in 1..=4 {
            let mut e = Explorer::new(
                World::apartment(),
                Config::new(Policy::Utility).with_w_c(w_c),
                seed,
            )
            .unwrap();
            let mut seen = 0;
            while e.step() {
                if e.decisions() == seen {
                    continue;
                }
                seen = e.decisions();
                let Some(d) = e.last_decision() else { continue };
                if d.candidates.len() < 2 || d.chosen.is_none() {
                    continue;
                }
                total += 1;
                let cheapest = d
                    .candidates
                    .iter()
                    .min_by(|a, b| a.cost_m.total_cmp(&b.cost_m))
                    .unwrap();
                agree += usize::from(cheapest.target == d.candidates[0].target);
            }
        }
        agree as f64 / total as f64
    };
    let (low, high) = (agreement(0.35), agreement(2.0));
    assert!(
        high > low + 0.2,
        "agreement {low} at w_C 0.35, {high} at w_C 2"
    );
}

#[test]
fn trace_shows_diminishing_returns_and_the_gain_rate_floor_trades_bits_for_metres() {
    let mut e = Explorer::new(World::apartment(), Config::new(Policy::Utility), 1).unwrap();
    let full = e.run_to_end();
    let trace = e.trace();
    let cleared = |t: &ch24_explore::explorer::TracePoint| 4800.0 - t.entropy_bits;
    let half = full.total_distance_m / 2.0;
    let mid = trace.iter().find(|t| t.distance_m >= half).unwrap();
    let first_half = cleared(mid);
    let second_half = cleared(trace.last().unwrap()) - first_half;
    assert!(
        first_half > 3.0 * second_half,
        "{first_half} bits then {second_half} bits"
    );

    // A higher floor stops sooner, holding less of the information.
    let stop_at = |eps: f64| {
        let cfg = Config::new(Policy::Utility).with_epsilon(eps);
        Explorer::new(World::apartment(), cfg, 1)
            .unwrap()
            .run_to_end()
    };
    let (strict, lax) = (stop_at(4.0), stop_at(1.0));
    assert!(strict.total_distance_m < lax.total_distance_m);
    assert!(strict.final_entropy_bits > lax.final_entropy_bits);
    assert!(lax.total_distance_m < full.total_distance_m);
}

#[test]
fn rescanning_mapped_space_still_scores_above_zero() {
    // After a full run the robot stands in mapped space; the clamp keeps every
    // cell uncertain, so a scan from here is still worth a little.
    let mut e = Explorer::new(World::apartment(), Config::new(Policy::Nearest), 2).unwrap();
    e.run_to_end();
    let g = expected_gain(e.grid(), &e.pose(), &e.config().planner);
    assert!(g > 0.0 && g < 5.0, "{g}");
}

#[test]
fn candidate_gains_are_never_negative_along_a_run() {
    let mut e = Explorer::new(World::apartment(), Config::new(Policy::Utility), 3).unwrap();
    while e.step() {
        for c in e.candidates() {
            assert!(c.info_bits >= 0.0 && c.cost_m >= 0.0);
        }
    }
}
