//! `widgetLimits()` through the bindings in wasm32: the shape the widgets build
//! their attribute schemas from, the same as the native core's (the file the
//! JavaScript tests read), the chapter's values in it, and its agreement with
//! `dOptLimits()`.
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

/// What `cargo test` writes natively from the core's `widget_limits()`, and the
/// JavaScript tests read.
const NATIVE: &str = include_str!("../../../../tests/unit/generated/limits.json");

#[wasm_bindgen_test]
fn widget_limits_in_wasm_are_the_native_cores() {
    let wasm: serde_json::Value = serde_wasm_bindgen::from_value(widget_limits().unwrap()).unwrap();
    let native: serde_json::Value = serde_json::from_str(NATIVE).unwrap();
    let (wasm, native) = (numbers_as_f64(wasm), numbers_as_f64(native));
    assert_eq!(first_difference(&wasm, &native, "widgetLimits()"), None);
}

/// The path of the first entry where `a` and `b` differ, with both values.
fn first_difference(a: &serde_json::Value, b: &serde_json::Value, at: &str) -> Option<String> {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            keys.into_iter().find_map(|k| match (x.get(k), y.get(k)) {
                (Some(p), Some(q)) => first_difference(p, q, &format!("{at}.{k}")),
                (p, q) => Some(format!("{at}.{k}: {p:?} against {q:?}")),
            })
        }
        (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (p, q))| first_difference(p, q, &format!("{at}[{i}]"))),
        _ => (a != b).then(|| format!("{at}: {a} against {b}")),
    }
}

/// JavaScript has one number type: a JS `1` may read back as an integer where
/// the file says `1.0`, so both sides compare as f64s (every value is exact).
fn numbers_as_f64(v: serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    match v {
        Value::Number(n) => Value::from(n.as_f64().expect("a finite number")),
        Value::Array(a) => Value::Array(a.into_iter().map(numbers_as_f64).collect()),
        Value::Object(o) => {
            Value::Object(o.into_iter().map(|(k, v)| (k, numbers_as_f64(v))).collect())
        }
        other => other,
    }
}

#[wasm_bindgen_test]
fn widget_limits_carry_the_chapters_ranges_and_vocabularies() {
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
