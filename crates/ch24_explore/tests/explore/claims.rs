//! The ablation's qualitative claims, as they hold on our apartment (seeds
//! 1–10, w_C = 0.35). Exact figures are printed by the `autonomous_explore`
//! example; these tests pin only the orderings: the lawnmower reliable but
//! incomplete; nearest frontier stalling at C = 0 (few runs reach the target,
//! best bits per metre); utility reaching 4000 bits in less median distance
//! than both; a high w_C pricing the information term out of the argmax.
//! And the completeness caveat: one cell too much inflation closes a 0.9 m
//! doorway, and the run reports completion with a wing unmapped.

use ch24_explore::explore::expected_gain;
use ch24_explore::explore::Policy;
use ch24_explore::explore::World;
use ch24_explore::explore::{Config, Explorer, StopReason, Summary};
use ch24_explore::fidelity::{cheapest_share, Model};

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

    // Nearest frontier stalls: its target is the cheapest reachable cell
    // within 4 cells of a representative, so once the robot stands that
    // close the target is the cell under the wheels (C = 0), and a rescan
    // from there need not see the region. It stands still re-scanning ...
    let stalls = |r: &[(Summary, usize)]| r.iter().map(|x| x.1).sum::<usize>();
    assert!(
        stalls(&near) > 200 && stalls(&near) > 5 * stalls(&util),
        "stall steps: nearest {}, utility {}",
        stalls(&near),
        stalls(&util)
    );
    let stalled = near
        .iter()
        .filter(|x| x.0.stop_reason == StopReason::Stalled)
        .count();
    assert!(stalled >= 7, "{stalled}/10 nearest runs ended stalled");
    // ... so it reaches the information target in few runs, fewer than utility,
    assert!(reached(&near) <= 5, "nearest reached {}", reached(&near));
    assert!(reached(&near) < reached(&util));
    // ... travels far less, and leaves much of the apartment unmapped.
    let total = |r: &[(Summary, usize)]| mean(r.iter().map(|x| x.0.total_distance_m));
    assert!(total(&near) < 0.6 * total(&util));
    assert!(mean(near.iter().map(|x| x.0.cells_resolved)) < 0.85);

    // Yet it is the most efficient per metre travelled: the metres stop.
    let bpm = |r: &[(Summary, usize)]| mean(r.iter().map(|x| x.0.bits_per_metre));
    assert!(
        bpm(&near) > bpm(&util),
        "nearest {} vs utility {}",
        bpm(&near),
        bpm(&util)
    );
    assert!(bpm(&near) > bpm(&lawn));

    // Utility reaches 4000 bits in less median distance than both.
    let m_near = med(&near);
    assert!(
        m_util < 0.9 * m_near,
        "utility {m_util} m vs nearest {m_near} m"
    );
}

#[test]
fn nearest_stalls_with_frontiers_still_on_the_map() {
    // Most nearest-frontier runs stall (the fidelity table counts them); take
    // the first of the ten seeds that does, and look at how it ended.
    let (e, s) = (1..=10)
        .map(|seed| {
            let mut e =
                Explorer::new(World::apartment(), Config::new(Policy::Nearest), seed).unwrap();
            let s = e.run_to_end();
            (e, s)
        })
        .find(|(_, s)| s.stop_reason == StopReason::Stalled)
        .expect("no nearest-frontier run of seeds 1-10 stalls");
    assert!(!e.current_frontiers().is_empty());
    // The last decision chose the cell under the wheels, at C = 0, although
    // the scan from there is worth almost nothing.
    let d = e.last_decision().unwrap();
    let best = &d.candidates[0];
    assert_eq!(best.target, e.robot_cell());
    assert_eq!(best.cost_m, 0.0);
    assert!(best.info_bits < 2.0, "{}", best.info_bits);
    // The trace ends in a long run of in-place rescans at constant distance.
    let tail: Vec<_> = e.trace().iter().rev().take(30).collect();
    assert!(tail.iter().all(|t| t.stalled));
    assert!(tail.iter().all(|t| t.distance_m == s.total_distance_m));
}

#[test]
fn high_cost_weight_makes_utility_choose_like_nearest() {
    // Share of decisions whose choice is also the cheapest candidate.
    let agreement = |w_c: f64| cheapest_share(&Model::default(), w_c, 1..=10).unwrap();
    let (low, high, top) = (agreement(0.35), agreement(1.5), agreement(2.0));
    // At w_C = 1.5 the cheapest candidate wins most decisions: the
    // information term has been priced out of the argmax.
    assert!(high > 0.5, "agreement {high} at w_C 1.5");
    assert!(
        high > low + 0.15 && top > high,
        "agreement {low} at w_C 0.35, {high} at 1.5, {top} at 2"
    );
}

#[test]
fn trace_shows_diminishing_returns_and_the_gain_rate_floor_trades_bits_for_metres() {
    let mut e = Explorer::new(World::apartment(), Config::new(Policy::Utility), 1).unwrap();
    let full = e.run_to_end();
    let trace = e.trace();
    let cleared = |t: &ch24_explore::explore::TracePoint| 4800.0 - t.entropy_bits;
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

/// Two rooms joined by a 0.9 m doorway (six cells at 15 cm), the robot in the west one.
fn two_rooms_and_a_doorway() -> World {
    let (w, h, wall_x) = (41, 22, 20);
    let mut text = String::new();
    for y in 0..h {
        for x in 0..w {
            let border = x == 0 || y == 0 || x == w - 1 || y == h - 1;
            let door = (8..14).contains(&y);
            text.push(match (x, y) {
                (5, 10) => 'R',
                _ if border || (x == wall_x && !door) => '#',
                _ => '.',
            });
        }
        text.push('\n');
    }
    World::from_ascii(&text, 0.15).unwrap()
}

#[test]
fn one_cell_too_much_inflation_closes_a_doorway_and_the_run_reports_completion_early() {
    let run = |inflation: usize| {
        let mut config = Config::new(Policy::Utility);
        config.inflation = inflation;
        let mut e = Explorer::new(two_rooms_and_a_doorway(), config, 1).unwrap();
        let summary = e.run_to_end();
        (summary, e.frontiers().len())
    };
    // Inflated by two cells the doorway keeps a two-cell lane and both rooms get mapped.
    let (open, _) = run(2);
    // By three it closes: the east room's frontiers are still on the map, but none is
    // reachable, so the explorer stops as if there were nothing left to explore, and
    // its stop reason says which: frontiers remain, none reachable.
    let (closed, frontiers_left) = run(3);
    assert!(
        open.cells_resolved > 0.9,
        "open doorway: {}",
        open.cells_resolved
    );
    assert_eq!(closed.stop_reason, StopReason::Unreachable);
    assert!(frontiers_left > 0, "the east room's frontiers stay drawn");
    assert!(
        closed.cells_resolved < 0.75 && closed.cells_resolved < open.cells_resolved - 0.2,
        "closed doorway resolved {} of the map (open: {})",
        closed.cells_resolved,
        open.cells_resolved
    );
}

/// Exercise 5, "make greed win": at the default w_C, nearest frontier is
/// ahead of utility on seed 4 by more than the margin, and the finder lists
/// exactly the seeds whose two runs, made here one by one, give a lead.
#[test]
fn exercise_5_finds_the_seeds_where_greed_wins() {
    use ch24_explore::explore::{greed_wins, lead, GREED_MARGIN, W_C_DEFAULT};
    let world = World::apartment();
    let trace = |policy, seed| {
        let mut e = Explorer::new(
            world.clone(),
            Config::new(policy).with_w_c(W_C_DEFAULT),
            seed,
        )
        .unwrap();
        e.run_to_end();
        e.trace().to_vec()
    };
    let wins = greed_wins(&world, 1..=4, &[W_C_DEFAULT]).unwrap();
    let expected: Vec<u64> = (1..=4)
        .filter(|&seed| {
            lead(&trace(Policy::Nearest, seed), &trace(Policy::Utility, seed)).is_some()
        })
        .collect();
    assert_eq!(wins.iter().map(|w| w.seed).collect::<Vec<_>>(), expected);
    let four = wins.iter().find(|w| w.seed == 4).expect("seed 4 is a win");
    assert_eq!(four.w_c, W_C_DEFAULT);
    assert!(four.lead.leader_resolved - four.lead.other_resolved >= GREED_MARGIN);
}
