//! Unit tests of `explorer`.

use super::*;

#[test]
fn bad_weights_and_epsilon_are_refused() {
    let world = World::apartment();
    for (w_c, eps) in [
        (-0.1, 1.0),
        (f64::NAN, 1.0),
        (2.5, 1.0),
        (0.35, -1.0),
        (0.35, f64::NAN),
    ] {
        let cfg = Config::new(Policy::Utility).with_w_c(w_c).with_epsilon(eps);
        let e = Explorer::new(world.clone(), cfg, 1).unwrap_err();
        assert!(e.contains("w_C") || e.contains('ε'), "{e}");
    }
}

/// The grid keeps its classes under the run's own thresholds: were they
/// to differ, every decision would classify the whole map afresh.
#[test]
fn the_grid_keeps_its_classes_under_the_runs_thresholds() {
    use crate::explore::{CellClass, ClassThresholds};
    let other = ClassThresholds {
        free_below: 0.2,
        occupied_above: 0.8,
    };
    for th in [ClassThresholds::default(), other] {
        let mut cfg = Config::new(Policy::Utility);
        cfg.thresholds = th;
        let mut e = Explorer::new(World::apartment(), cfg, 1).unwrap();
        for _ in 0..40 {
            e.step();
        }
        assert_eq!(e.grid().thresholds(), &th);
        let resolved = (0..e.grid().len())
            .filter(|&i| e.grid().classify(i, &th) != CellClass::Unknown)
            .count();
        assert_eq!(e.grid().resolved_count(&th), resolved);
        assert!(resolved > 100, "{resolved}");
    }
}

#[test]
fn a_graph_weight_is_refused_without_a_pose_graph_and_no_candidate_has_a_graph_gain() {
    for w_g in [0.5, -1.0, f64::NAN] {
        let mut cfg = Config::new(Policy::Utility);
        cfg.weights.w_g = w_g;
        let e = Explorer::new(World::apartment(), cfg, 1).unwrap_err();
        assert!(e.contains("w_G must be 0"), "{e}");
    }
    for w_g in [-1.0, f64::NAN, crate::explore::W_G_MAX * 2.0] {
        let cfg = Config::new(Policy::Utility).with_slam(w_g);
        let e = Explorer::new(World::apartment(), cfg, 1).unwrap_err();
        assert!(e.contains("w_G must be a number"), "{e}");
    }
    let mut e = Explorer::new(World::apartment(), Config::new(Policy::Utility), 1).unwrap();
    let d = e.decide();
    assert!(!d.candidates.is_empty());
    assert!(d.candidates.iter().all(|c| c.graph_gain.is_none()));
}

#[test]
fn first_scan_is_traced_at_zero_distance() {
    let e = Explorer::new(World::apartment(), Config::new(Policy::Utility), 1).unwrap();
    assert_eq!(e.trace().len(), 1);
    assert_eq!(e.trace()[0].distance_m, 0.0);
    assert!(e.trace()[0].entropy_bits < 4800.0);
}

#[test]
fn decide_returns_candidates_and_a_path_mid_run() {
    let mut e = Explorer::new(World::apartment(), Config::new(Policy::Utility), 2).unwrap();
    for _ in 0..20 {
        e.step();
    }
    let d = e.decide().clone();
    assert!(!d.candidates.is_empty());
    assert_eq!(d.chosen, Some(0));
    assert!(d
        .candidates
        .windows(2)
        .all(|w| w[0].utility >= w[1].utility));
    assert_eq!(d.path, e.path());
}

#[test]
fn the_floor_stops_a_run_only_strictly_below_epsilon() {
    // The best I/C of seed 1's first decision, with the floor off (no earlier
    // decision can stop the run before it).
    let config = Config::new(Policy::Utility).with_epsilon(0.0);
    let mut free = Explorer::new(World::apartment(), config.clone(), 1).unwrap();
    while free.decisions() < 1 && free.step() {}
    let rate = free.last_decision().and_then(|d| d.best_rate).unwrap();
    assert!(rate > 0.0);
    // With ε at exactly that rate the same decision goes on; a hair above, it stops.
    for (epsilon, stops) in [(rate, false), (rate + rate * 1e-9, true)] {
        let mut e =
            Explorer::new(World::apartment(), config.clone().with_epsilon(epsilon), 1).unwrap();
        while e.decisions() < 1 && e.step() {}
        let d = e.last_decision().unwrap();
        assert_eq!(d.best_rate, Some(rate));
        assert_eq!(d.stop == Some(StopReason::GainRate), stops, "ε = {epsilon}");
    }
}

#[test]
fn the_distance_budget_and_the_step_cap_end_a_run() {
    let mut config = Config::new(Policy::Utility);
    config.budget_m = 5.0;
    let mut e = Explorer::new(World::apartment(), config, 1).unwrap();
    let s = e.run_to_end();
    assert_eq!(s.stop_reason, StopReason::Budget);
    assert!(
        (5.0..5.5).contains(&s.total_distance_m),
        "{}",
        s.total_distance_m
    );

    let mut config = Config::new(Policy::Lawnmower);
    config.max_steps = 40;
    let mut e = Explorer::new(World::apartment(), config, 1).unwrap();
    let s = e.run_to_end();
    assert_eq!(s.stop_reason, StopReason::StepCap);
    assert_eq!(e.steps(), 40);
}

#[test]
fn a_listed_target_names_the_decision_that_listed_it() {
    // Nearest-frontier at a window pane: the blacklist lists the pane's target.
    let mut config = Config::new(Policy::Nearest);
    config.blacklist = Some(crate::explore::BlacklistRule::default());
    let mut e = Explorer::new(World::apartment_with_windows(), config, 1).unwrap();
    while e.blacklisted().is_empty() && e.step() {}
    let listed = e.blacklisted();
    assert_eq!(listed.len(), 1, "seed 1 lists a target");
    // Counted from 1: the decision just made is the one that listed it.
    assert_eq!(listed[0].decision, e.decisions());
}

/// The decision log has a row per decision, numbered from 1, each with the
/// chosen candidate's terms as the decision gave them; a run the stall rule
/// or a limit ends between decisions gets one more row, the stop's.
#[test]
fn the_decision_log_records_every_decision_as_it_was_made() {
    // Utility on seed 3 ends by a decision; nearest frontier by the stall rule.
    for (policy, seed, ends_stalled) in [(Policy::Utility, 3, false), (Policy::Nearest, 3, true)] {
        let mut e = Explorer::new(World::apartment(), Config::new(policy), seed).unwrap();
        let mut seen = Vec::new();
        while e.stop_reason().is_none() {
            let made = e.decisions();
            e.step();
            if e.decisions() > made {
                seen.push(e.last_decision().unwrap().clone());
            }
        }
        let log = e.decision_log();
        let stalled = e.stop_reason() == Some(StopReason::Stalled);
        assert_eq!(stalled, ends_stalled, "{policy}: {:?}", e.stop_reason());
        for (k, (row, d)) in log.iter().zip(&seen).enumerate() {
            assert_eq!(row.decision, k + 1);
            assert_eq!(row.target, d.target);
            let chosen = d.chosen.map(|c| &d.candidates[c]);
            assert_eq!(row.cost_m, chosen.map(|c| c.cost_m));
            assert_eq!(row.utility, chosen.map(|c| c.utility));
            assert_eq!(row.stop, d.stop);
        }
        assert!(log.windows(2).all(|w| w[0].step <= w[1].step));
        let last = log.last().unwrap();
        assert_eq!(last.stop, e.stop_reason());
        assert_eq!(last.decision, log.len());
        if stalled {
            assert_eq!(log.len(), seen.len() + 1, "seed {seed}");
            assert_eq!((last.target, last.step), (None, e.steps()));
        } else {
            assert_eq!(log.len(), seen.len(), "seed {seed}");
        }
        let csv = crate::explore::decisions_csv(log);
        assert_eq!(csv.lines().count(), log.len() + 1);
    }
}
