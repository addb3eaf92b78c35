//! Active SLAM in the Frontier Chaser: drift, the pose graph under the map,
//! the graph term `w_G·Δ`, and what it buys over seeds 1–10.

use crate::common::{docs_row, field, golden};
use ch24_explore::explore::Robustness;
use ch24_explore::explore::{
    map_error_cells, slam_comparison, Config, Explorer, Localization, Policy, World, W_G_DEFAULT,
};

fn slam_run(seed: u64, w_g: f64) -> Explorer {
    Explorer::new(
        World::apartment(),
        Config::new(Policy::Utility).with_slam(w_g),
        seed,
    )
    .unwrap()
}

#[test]
fn the_true_pose_drifts_from_the_estimate_and_loop_closures_pull_it_back() {
    let mut e = slam_run(1, 0.0);
    let mut worst_drift: f64 = 0.0;
    let mut closures_seen = 0;
    while e.step() {
        let s = e.slam().unwrap();
        worst_drift = worst_drift.max(s.truth().distance(&s.estimate()));
        closures_seen = s.closures().len();
    }
    let s = e.slam().unwrap();
    assert!(
        worst_drift > 0.05,
        "odometry noise moved the truth by {worst_drift} m at most"
    );
    assert!(closures_seen > 0);
    let summary = e.summary();
    let readouts = summary.slam.clone().unwrap();
    assert_eq!(readouts.loop_closures, s.closures().len());
    assert!(readouts.trajectory_error_m > 0.0 && readouts.trajectory_error_m < worst_drift);
    assert!(readouts.ln_d_opt.is_some_and(f64::is_finite));
    assert_eq!(
        readouts.map_error_cells,
        map_error_cells(e.grid(), e.world(), &e.config().thresholds)
    );
    // Every closure joins an old node to a newer one at least the gap apart.
    let gap = e.config().slam.closure_gap;
    assert!(s.closures().iter().all(|c| c.from + gap <= c.to));
    // The JSON row carries the readouts; an ideal run's does not.
    let v: serde_json::Value = serde_json::to_value(&summary).unwrap();
    for key in [
        "w_g",
        "trajectory_error_m",
        "map_error_cells",
        "ln_d_opt",
        "loop_closures",
    ] {
        assert!(v.get(key).is_some(), "{key} missing from {v}");
    }
    let ideal = Explorer::new(World::apartment(), Config::new(Policy::Utility), 1)
        .unwrap()
        .summary();
    let v: serde_json::Value = serde_json::to_value(&ideal).unwrap();
    assert!(v.get("trajectory_error_m").is_none());
}

#[test]
fn slam_candidates_carry_a_graph_gain_and_loop_candidates_a_node() {
    let mut e = slam_run(1, W_G_DEFAULT);
    let mut nonzero = 0;
    let mut loops = 0;
    for _ in 0..200 {
        if !e.step() {
            break;
        }
        if let Some(d) = e.last_decision() {
            assert!(d.candidates.iter().all(|c| c.graph_gain.is_some()));
            nonzero += d
                .candidates
                .iter()
                .filter(|c| c.graph_gain.is_some_and(|g| g != 0.0))
                .count();
            loops += d
                .candidates
                .iter()
                .filter(|c| c.close_loop.is_some())
                .count();
            for c in &d.candidates {
                assert_eq!(c.close_loop.is_some(), c.frontier.is_none());
                let expect = c.info_bits + W_G_DEFAULT * c.graph_gain.unwrap()
                    - e.config().weights.w_c * c.cost_m;
                assert!((c.utility - expect).abs() < 1e-9);
            }
        }
    }
    assert!(
        nonzero > 0 && loops > 0,
        "{nonzero} non-zero Δ, {loops} loop candidates"
    );
}

#[test]
fn a_graph_weight_closes_more_loops_with_lower_errors_over_ten_seeds() {
    let t = slam_comparison(&World::apartment(), 0.35, W_G_DEFAULT, 10).unwrap();
    let [zero, weighted] = &t.rows;
    println!("{zero:?}\n{weighted:?}");
    assert_eq!(zero.w_g, 0.0);
    assert_eq!(weighted.w_g, W_G_DEFAULT);
    assert!(weighted.loop_closures > zero.loop_closures);
    assert!(weighted.median_trajectory_error_m < zero.median_trajectory_error_m);
    assert!(weighted.median_map_error_cells < zero.median_map_error_cells);
    // What it costs: more driving, every run still mapping 4000 bits.
    assert!(weighted.mean_total_distance_m > zero.mean_total_distance_m);
    assert_eq!(weighted.reached, 10);
    // docs/frontier-chaser.md's table states these figures as the core computes them.
    for row in &t.rows {
        let expected = vec![
            row.loop_closures.to_string(),
            format!("{:.3} m", row.median_trajectory_error_m),
            format!("{:.0} cells", row.median_map_error_cells),
            format!("{:.1} m", row.mean_total_distance_m),
            format!("{}/{}", row.reached, row.runs),
        ];
        assert_eq!(
            docs_row(
                &format!("{} |", row.w_g),
                "## Active SLAM in the Frontier Chaser"
            ),
            expected,
            "docs row w_G = {}",
            row.w_g
        );
    }
}

#[test]
fn slam_runs_match_golden_digests() {
    let entries = golden("slam");
    assert_eq!(entries.len(), 4, "seeds 1–2 × w_G ∈ {{0, default}}");
    for (name, expected) in entries {
        assert_eq!(
            Localization::parse(field(&name, "localization=")),
            Ok(Localization::Slam)
        );
        let seed: u64 = field(&name, "seed=").parse().unwrap();
        let w_g: f64 = field(&name, "w_g=").parse().unwrap();
        assert_eq!(slam_run(seed, w_g).run_to_end().digest, expected, "{name}");
    }
}

/// Where the native graph gains of [`slam_decision_after_150_steps`] are kept
/// for the wasm build to check its own against (`crates/ch24_wasm/tests/explore/run.rs`).
const NATIVE_GRAPH_GAINS: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/explore/slam_graph_gains.txt"
);

/// The decision a SLAM run of the utility policy (seed 1, w_C = 0.35) takes
/// after 150 steps, as the widget's handle is driven in its wasm test.
fn slam_decision_after_150_steps() -> ch24_explore::explore::Decision {
    let r = Robustness {
        localization: Localization::Slam,
        ..Robustness::default()
    };
    let config = r.config(Policy::Utility, 0.35).unwrap();
    let mut e = Explorer::new(r.world(), config, 1).unwrap();
    for _ in 0..150 {
        e.step();
    }
    e.decide().clone()
}

#[test]
fn the_native_graph_gains_of_a_slam_decision_are_the_file_the_wasm_build_checks() {
    let d = slam_decision_after_150_steps();
    let mut text = String::from(
        "# The graph gains Δ of the decision a SLAM run of the utility policy (seed 1,\n\
         # w_C = 0.35) takes after 150 steps, computed natively by\n\
         # crates/ch24_explore/tests/explore/active_slam.rs (CH24_WRITE_NATIVE=1 rewrites\n\
         # this file); the wasm build checks its own against these bits.\n\
         # candidate, f64 bits, value\n",
    );
    for (k, c) in d.candidates.iter().enumerate() {
        let g = c.graph_gain.expect("a SLAM candidate has a graph gain");
        text.push_str(&format!("{k} {:016x} {g}\n", g.to_bits()));
    }
    assert!(d.candidates.iter().any(|c| c.graph_gain != Some(0.0)));
    if std::env::var_os("CH24_WRITE_NATIVE").is_some() {
        std::fs::write(NATIVE_GRAPH_GAINS, &text).unwrap();
    }
    let kept = std::fs::read_to_string(NATIVE_GRAPH_GAINS)
        .unwrap_or_else(|e| panic!("{NATIVE_GRAPH_GAINS}: {e} (CH24_WRITE_NATIVE=1 writes it)"));
    assert_eq!(kept, text, "{NATIVE_GRAPH_GAINS}");
}
