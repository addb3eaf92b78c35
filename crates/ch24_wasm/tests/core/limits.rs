//! `widgetLimits()` through the bindings in wasm32: the shape the widgets build
//! their attribute schemas from, and its agreement with `dOptLimits()`.
//!
//! Run with `wasm-pack test --headless --chrome --mode no-install crates/ch24_wasm`.

use ch24_wasm::{d_opt_limits, widget_limits};
use serde::Deserialize;
use wasm_bindgen_test::*;

#[derive(Deserialize)]
struct Range {
    #[serde(rename = "type")]
    kind: String,
    min: f64,
    max: f64,
    default: f64,
}

#[derive(Deserialize)]
struct Choice {
    values: Vec<String>,
    default: String,
}

#[derive(Deserialize)]
struct Chaser {
    seed: Range,
    policy: Choice,
    w_c: Range,
    seeds: Range,
}

#[derive(Deserialize)]
struct Detour {
    policy: Choice,
    layout: Choice,
    noise: Range,
    trials: Range,
}

#[derive(Deserialize)]
struct DOpt {
    odometry_sigma_xy: Range,
    loop_sigma_theta: Range,
    branch: Choice,
    branch_steps: usize,
}

#[derive(Deserialize)]
struct Limits {
    chaser: Chaser,
    detour: Detour,
    dopt: DOpt,
}

#[derive(Deserialize)]
struct DOptLimits {
    odometry_sigma_xy_max: f64,
    loop_sigma_theta_max: f64,
    branch_steps: usize,
}

#[wasm_bindgen_test]
fn widget_limits_carry_the_core_ranges_and_vocabularies() {
    let l: Limits = serde_wasm_bindgen::from_value(widget_limits().unwrap()).unwrap();
    assert_eq!(l.chaser.seed.kind, "int");
    assert_eq!(
        (l.chaser.seed.min, l.chaser.seed.max),
        (0.0, 9_007_199_254_740_991.0)
    );
    assert_eq!(l.chaser.policy.values, ["lawnmower", "nearest", "utility"]);
    assert_eq!(l.chaser.policy.default, "utility");
    assert_eq!(
        (l.chaser.w_c.min, l.chaser.w_c.max, l.chaser.w_c.default),
        (0.0, 2.0, 0.35)
    );
    assert_eq!(l.chaser.seeds.max, 1000.0);
    assert_eq!(
        l.detour.policy.values,
        ["entropy_greedy", "goal_greedy", "pomcp"]
    );
    assert_eq!(l.detour.layout.values, ["chapter", "two_away"]);
    assert_eq!((l.detour.noise.max, l.detour.noise.default), (0.5, 0.1));
    assert_eq!(l.detour.trials.max, 10_000.0);
    assert_eq!(l.dopt.branch.values, ["none", "push_on", "close_loop"]);
    let d: DOptLimits = serde_wasm_bindgen::from_value(d_opt_limits().unwrap()).unwrap();
    assert_eq!(l.dopt.odometry_sigma_xy.max, d.odometry_sigma_xy_max);
    assert_eq!(l.dopt.loop_sigma_theta.max, d.loop_sigma_theta_max);
    assert_eq!(l.dopt.branch_steps, d.branch_steps);
}
