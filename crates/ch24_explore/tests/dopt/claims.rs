//! The chapter's worked numbers and the scenario's phenomenon.

use ch24_explore::dopt::{criteria, factor_log_det, graph_log_det, loop_closure_increment};
use ch24_explore::dopt::{information_from_sigmas, random_odometry_chain, Sigmas};
use ch24_explore::dopt::{worked_example, BranchKind, Scenario, ScenarioConfig, CHAIN_SEED};
use ch24_explore::dopt::{FactorKind, PoseGraph};
use ch24_explore::rng::SeededRng;

#[test]
fn per_edge_log_det_is_18_996_nats() {
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let l = factor_log_det(&omega).unwrap();
    assert!((l - 18.996).abs() < 5e-4, "{l}");
    // 2 ln(1/0.05²) + ln(1/0.03²), on a calculator.
    let by_hand = 2.0 * libm::log(400.0) + libm::log(1.0 / 0.0009);
    assert!((l - by_hand).abs() < 1e-12);
}

#[test]
fn chains_of_2_5_12_steps_match_the_chapter_table() {
    let w = worked_example(CHAIN_SEED).unwrap();
    let expected = [(2, 37.99), (5, 94.98), (12, 227.95)];
    for (row, (steps, table)) in w.chains.iter().zip(expected) {
        assert_eq!(row.steps, steps);
        assert_eq!(row.free_nodes, steps);
        assert!(
            (row.log_det - table).abs() < 5e-3,
            "{steps}: {}",
            row.log_det
        );
        assert!((row.log_det - steps as f64 * w.per_edge_log_det).abs() < 1e-9);
        assert!((row.d_opt - 562.29).abs() < 5e-3, "{}", row.d_opt);
    }
}

#[test]
fn tree_log_det_is_geometry_free_for_other_seeds_too() {
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let per_edge = factor_log_det(&omega).unwrap();
    for seed in [1, 7, 2026] {
        let mut stream = SeededRng::new(seed);
        for steps in [2usize, 5, 12] {
            let chain = random_odometry_chain(steps, &omega, &mut stream).unwrap();
            assert!((graph_log_det(&chain).unwrap() - steps as f64 * per_edge).abs() < 1e-9);
        }
    }
}

#[test]
fn one_loop_closure_gain_is_positive_and_equals_the_determinant_lemma() {
    let lc = worked_example(CHAIN_SEED).unwrap().loop_closure;
    assert!(lc.increment > 0.0);
    assert!(
        (lc.increment - lc.closed_form).abs() < 1e-9,
        "{} vs {}",
        lc.increment,
        lc.closed_form
    );
    // Only the closure moves the normalised criterion.
    assert!(lc.d_opt_after > 562.29);
}

fn run(seed: u64) -> Scenario {
    Scenario::run(&ScenarioConfig {
        seed,
        ..ScenarioConfig::default()
    })
    .unwrap()
}

#[test]
fn pushing_on_leaves_d_opt_unchanged() {
    for seed in [1, 24, 2026] {
        let s = run(seed).push_on.summary();
        let rel = (s.d_opt_after - s.d_opt_before).abs() / s.d_opt_before;
        assert!(rel < 1e-12, "seed {seed}: {rel}");
        assert!(s.delta_log_det > 0.0);
        // Odometry alone cannot pull the drift back.
        assert!((s.error_after_m - s.error_before_m).abs() < 1e-6);
    }
}

#[test]
fn closing_the_loop_raises_d_opt_and_lowers_the_error() {
    // The golden seeds; see the next test for why not every seed.
    for seed in [1, 24, 2026] {
        let s = run(seed);
        let close = s.close_loop.summary();
        assert!(close.d_opt_after > close.d_opt_before * 1.01, "seed {seed}");
        assert!(close.error_after_m < close.error_before_m, "seed {seed}");
        // The raw determinant puts the branches within 2 % of each other (it mostly
        // counts nodes); Dopt separates them several times more clearly.
        let (push_after, close_after) = (&s.push_on.after, &s.close_loop.after);
        let raw = (close_after.log_det - push_after.log_det) / push_after.log_det;
        assert!(raw > 0.0 && raw < 0.02, "seed {seed}: log det {raw}");
        let normalised = close_after.d_opt / push_after.d_opt - 1.0;
        assert!(
            normalised > 5.0 * raw,
            "seed {seed}: Dopt {normalised} vs log det {raw}"
        );
    }
}

#[test]
fn closing_the_loop_lowers_the_error_on_average_and_always_raises_d_opt() {
    // One closure is a single noisy measurement: on an individual draw where
    // dead reckoning happened to be lucky, spreading its correction round the
    // loop can leave the RMS error higher. Over many seeds it wins clearly.
    let (mut before, mut after, mut better) = (0.0, 0.0, 0);
    let seeds = 0..30u64;
    for seed in seeds.clone() {
        let s = run(seed);
        let c = s.close_loop.summary();
        assert!(c.d_opt_after > c.d_opt_before, "seed {seed}");
        before += c.error_before_m;
        after += c.error_after_m;
        better += usize::from(c.error_after_m < c.error_before_m);
    }
    assert!(after < 0.85 * before, "mean {before} -> {after}");
    assert!(better * 2 > seeds.count(), "{better} improved");
}

#[test]
fn determinant_lemma_predicts_the_scenario_closure() {
    for seed in [1, 24, 2026] {
        let s = run(seed);
        let lc = s
            .close_loop
            .loop_closure
            .expect("the close-loop branch has a closure");
        assert!(lc.predicted_increment > 0.0);
        assert!(lc.from < lc.to);
        let factors = s.close_loop.graph.factors();
        let (closure, odometry) = factors.split_last().unwrap();
        assert_eq!(closure.kind, FactorKind::LoopClosure);
        assert_eq!((closure.from, closure.to), (lc.from, lc.to));
        // The prediction was made on the odometry-only graph at dead reckoning
        // (the branch's estimates have been optimised since): rebuild that graph
        // from the odometry factors, which compose into the same estimates.
        let mut before = PoseGraph::new(s.close_loop.graph.nodes()[0].estimate);
        for f in odometry {
            assert_eq!(f.kind, FactorKind::Odometry);
            before.add_odometry(f.measurement, f.information()).unwrap();
        }
        assert_eq!(before.node_count(), s.close_loop.graph.node_count());
        let omega_c = closure.information();
        let predicted = loop_closure_increment(&before, lc.from, lc.to, &omega_c).unwrap();
        assert_eq!(
            predicted.to_bits(),
            lc.predicted_increment.to_bits(),
            "seed {seed}"
        );
        let mut after = before.clone();
        after
            .add_factor(
                lc.from,
                lc.to,
                closure.measurement,
                omega_c,
                FactorKind::LoopClosure,
            )
            .unwrap();
        let actual = graph_log_det(&after).unwrap() - graph_log_det(&before).unwrap();
        // The actual rise is the difference of two log-determinants of about
        // 1 120 nats, each a sum of 3n pivot logarithms: rounding leaves it a
        // few 1e-12 nats from exact (under 2.3e-12 on these seeds), while the
        // lemma's 3×3 determinant is exact to a few ulps of its 12.7 nats.
        // 1e-9 nats is some 400 times that, and 1e-10 of the increment.
        assert!(
            (actual - lc.predicted_increment).abs() < 1e-9,
            "seed {seed}: log det rose by {actual}, the lemma predicted {}",
            lc.predicted_increment
        );
    }
}

#[test]
fn same_seed_gives_the_same_digests() {
    let (a, b) = (run(24), run(24));
    assert_eq!(a.push_on.digest, b.push_on.digest);
    assert_eq!(a.close_loop.digest, b.close_loop.digest);
    assert_ne!(a.push_on.digest, run(25).push_on.digest);
}

#[test]
fn criteria_are_ordered_e_below_a_below_d() {
    let s = run(1);
    for c in [s.criteria, s.push_on.after, s.close_loop.after] {
        assert!(
            c.e_opt <= c.a_opt * (1.0 + 1e-12) && c.a_opt <= c.d_opt,
            "{c:?}"
        );
        assert!(c.e_opt > 0.0);
    }
}

#[test]
fn widget_accessors_cover_every_node_and_edge() {
    let s = run(2026);
    assert_eq!(s.ellipses.len(), s.decision.node_count());
    assert_eq!(s.estimates().len(), s.truth.len());
    assert_eq!(s.edges().len(), s.decision.factors().len());
    let b = s.branch(BranchKind::CloseLoop);
    assert_eq!(b.ellipses.len(), b.graph.node_count());
    assert_eq!(b.estimates().len(), b.truth.len());
    assert_eq!(b.ellipses[0].semi_major, 0.0, "the gauge is certain");
    assert!(b
        .ellipses
        .iter()
        .skip(1)
        .all(|e| e.semi_major >= e.semi_minor && e.semi_minor > 0.0));
    let json = serde_json::to_string(&s).unwrap();
    assert!(json.contains("\"loop_closure\""));
    let taken = s.take(BranchKind::PushOn);
    assert_eq!(taken.kind, BranchKind::PushOn);
}

#[test]
fn odometry_slider_changes_drift_but_not_the_push_on_invariance() {
    let config = ScenarioConfig {
        odometry: Sigmas::new(0.1, 0.1, 0.05),
        loop_closure: Sigmas::new(0.2, 0.2, 0.1),
        ..ScenarioConfig::default()
    };
    let s = Scenario::run(&config).unwrap();
    let p = s.push_on.summary();
    assert!((p.d_opt_after - p.d_opt_before).abs() < 1e-9 * p.d_opt_before);
    assert!(s.close_loop.summary().d_opt_after > p.d_opt_after);
}

#[test]
fn invalid_sigmas_are_refused_with_their_name() {
    let cases = [
        (Sigmas::new(0.0, 0.03, 0.02), "odometry.sigma_x"),
        (Sigmas::new(0.03, f64::NAN, 0.02), "odometry.sigma_y"),
        (Sigmas::new(0.03, 0.03, -0.1), "odometry.sigma_theta"),
        (
            Sigmas::new(0.03, 0.03, f64::INFINITY),
            "odometry.sigma_theta",
        ),
    ];
    for (odometry, name) in cases {
        let config = ScenarioConfig {
            odometry,
            ..ScenarioConfig::default()
        };
        let err = Scenario::run(&config).unwrap_err().to_string();
        assert!(err.contains(name), "{err}");
    }
    let config = ScenarioConfig {
        loop_closure: Sigmas::new(0.05, 0.05, 0.0),
        ..ScenarioConfig::default()
    };
    let err = Scenario::run(&config).unwrap_err().to_string();
    assert!(err.contains("loop_closure.sigma_theta"), "{err}");
}

#[test]
fn criteria_of_a_chain_report_its_dimension() {
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let g = random_odometry_chain(5, &omega, &mut SeededRng::new(3)).unwrap();
    let c = criteria(&g).unwrap();
    assert_eq!(c.dim, 15);
}

#[test]
fn slider_extremes_still_give_finite_figures() {
    use ch24_explore::dopt::{
        LOOP_SIGMA_THETA_MAX, LOOP_SIGMA_XY_MAX, ODOMETRY_SIGMA_THETA_MAX, ODOMETRY_SIGMA_XY_MAX,
    };
    let corners = [
        (
            Sigmas::new(
                ODOMETRY_SIGMA_XY_MAX,
                ODOMETRY_SIGMA_XY_MAX,
                ODOMETRY_SIGMA_THETA_MAX,
            ),
            Sigmas::new(LOOP_SIGMA_XY_MAX, LOOP_SIGMA_XY_MAX, LOOP_SIGMA_THETA_MAX),
        ),
        (Sigmas::new(1e-3, 1e-3, 1e-4), Sigmas::new(1e-3, 1e-3, 1e-4)),
    ];
    for seed in [1, 24] {
        for (odometry, loop_closure) in corners {
            let s = Scenario::run(&ScenarioConfig {
                seed,
                odometry,
                loop_closure,
            })
            .unwrap();
            for b in [&s.push_on, &s.close_loop] {
                let sum = b.summary();
                assert!(!sum.digest.starts_with("nan"), "seed {seed}");
                assert!(sum.d_opt_after.is_finite() && sum.e_opt_after > 0.0);
                assert!(sum.error_after_m.is_finite());
            }
            assert!(s.push_on.graph.is_tree() && !s.close_loop.graph.is_tree());
        }
    }
}
