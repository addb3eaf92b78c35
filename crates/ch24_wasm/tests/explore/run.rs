//! The Frontier Chaser's golden digests, recomputed through `ExplorationRun`
//! in wasm32 inside headless Chromium.
//!
//! Run with `wasm-pack test --headless --chrome --mode no-install crates/ch24_wasm`.
//! `tests/golden/explore.txt` is the file `cargo test` checks natively, so a
//! pass means the widget's handle reproduces the native runs bit for bit.

use ch24_explore::explore::Robustness;
use ch24_wasm::ExplorationRun;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

fn field<'a>(name: &'a str, key: &str) -> &'a str {
    name.split('/')
        .find_map(|p| p.strip_prefix(key).and_then(|r| r.strip_prefix('=')))
        .unwrap_or_else(|| panic!("{name} has no {key}="))
}

fn golden() -> Vec<(String, String)> {
    let entries =
        ch24_explore::digest::parse_golden(include_str!("../../../../tests/golden/explore.txt"));
    assert_eq!(entries.len(), 9, "three policies × seeds 1–3");
    entries
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(obj, &JsValue::from_str(key)).unwrap()
}

#[wasm_bindgen_test]
fn run_to_end_reproduces_every_native_golden_digest() {
    for (name, expected) in golden() {
        let seed: f64 = field(&name, "seed").parse().unwrap();
        let w_c: f64 = field(&name, "w_c").parse().unwrap();
        let mut run =
            ExplorationRun::new(seed, field(&name, "policy"), w_c, JsValue::UNDEFINED).unwrap();
        let summary = run.run_to_end().unwrap();
        assert_eq!(
            get(&summary, "digest").as_string().unwrap(),
            expected,
            "{name}"
        );
        assert_eq!(run.digest(), expected, "{name}");
    }
}

#[wasm_bindgen_test]
fn deciding_before_the_first_step_leaves_the_run_unchanged() {
    // The widget shows the first decision before it moves; that must not
    // make its run differ from the native one.
    for (name, expected) in golden() {
        let seed: f64 = field(&name, "seed").parse().unwrap();
        let mut run =
            ExplorationRun::new(seed, field(&name, "policy"), 0.35, JsValue::UNDEFINED).unwrap();
        run.decide().unwrap();
        run.run_to_end().unwrap();
        assert_eq!(run.digest(), expected, "{name}");
    }
}

#[wasm_bindgen_test]
fn summary_has_the_fields_of_the_native_json_row() {
    let mut run = ExplorationRun::new(1.0, "nearest", 0.35, JsValue::UNDEFINED).unwrap();
    let s = run.run_to_end().unwrap();
    for key in [
        "policy",
        "seed",
        "w_c",
        "reached_target",
        "distance_to_target_m",
        "total_distance_m",
        "final_entropy_bits",
        "cells_resolved",
        "bits_per_metre",
        "stop_reason",
        "digest",
        "distance_to_90_m",
        "distance_to_99_m",
    ] {
        assert!(
            js_sys::Reflect::has(&s, &JsValue::from_str(key)).unwrap(),
            "{key}"
        );
    }
    assert_eq!(get(&s, "policy").as_string().unwrap(), "nearest");
    assert_eq!(get(&s, "seed").as_f64(), Some(1.0));
    // Missing distances are null, as serde_json writes them, not undefined.
    let d = get(&s, "distance_to_target_m");
    assert!(d.is_null() || d.as_f64().is_some());
}

#[wasm_bindgen_test]
fn the_map_view_covers_every_cell_and_decisions_carry_candidates() {
    let mut run = ExplorationRun::new(2.0, "utility", 0.35, JsValue::UNDEFINED).unwrap();
    assert_eq!(run.cell_count(), run.width() * run.height());
    assert_eq!((run.width(), run.height()), (80, 60));
    assert!(!run.log_odds_ptr().is_null());
    let d = run.decide().unwrap();
    let candidates: js_sys::Array = get(&d, "candidates").into();
    assert!(candidates.length() > 0);
    let first = candidates.get(0);
    for key in [
        "target",
        "heading",
        "info_bits",
        "cost_m",
        "utility",
        "chosen",
    ] {
        assert!(
            js_sys::Reflect::has(&first, &JsValue::from_str(key)).unwrap(),
            "{key}"
        );
    }
    assert_eq!(get(&first, "chosen").as_bool(), Some(true));
    assert_eq!(run.frontier_cells().len(), run.frontier_regions().len());
    assert!(run.step());
    assert_eq!(run.trace_length(), 2);
    assert_eq!(run.robot_cell().len(), 2);
}

#[wasm_bindgen_test]
fn bad_seed_policy_and_w_c_are_refused_with_the_cores_message() {
    let message = |r: Result<ExplorationRun, wasm_bindgen::JsError>| -> String {
        let e: JsValue = r.err().expect("refused").into();
        get(&e, "message").as_string().unwrap()
    };
    assert!(
        message(ExplorationRun::new(1.0, "random", 0.35, JsValue::UNDEFINED))
            .contains("unknown policy")
    );
    assert!(message(ExplorationRun::new(
        1.0,
        "utility",
        -3.0,
        JsValue::UNDEFINED
    ))
    .contains("w_C"));
    assert!(message(ExplorationRun::new(
        1.0,
        "utility",
        f64::NAN,
        JsValue::UNDEFINED
    ))
    .contains("w_C"));
    assert!(message(ExplorationRun::new(1.0, "utility", 2.5, JsValue::UNDEFINED)).contains("w_C"));
    assert!(message(ExplorationRun::new(
        1e99,
        "utility",
        0.35,
        JsValue::UNDEFINED
    ))
    .contains("seed"));
    assert!(message(ExplorationRun::new(
        1.5,
        "utility",
        0.35,
        JsValue::UNDEFINED
    ))
    .contains("seed"));
    // A refused reset keeps the current run.
    let mut run = ExplorationRun::new(3.0, "utility", 0.35, JsValue::UNDEFINED).unwrap();
    assert!(run.reset(1.0, "utility", 9.0, JsValue::UNDEFINED).is_err());
    assert_eq!(run.seed(), 3.0);
}

/// The options object the widget builds from its attributes.
fn options_of(r: &Robustness) -> JsValue {
    let o = js_sys::Object::new();
    let set = |k: &str, v: JsValue| js_sys::Reflect::set(&o, &JsValue::from_str(k), &v).unwrap();
    set("windows", r.windows.into());
    set("inflation", (r.inflation as f64).into());
    set("blacklist", r.blacklist.into());
    set("d_min_m", r.d_min_m.into());
    set("hysteresis_bits", r.hysteresis_bits.into());
    set("split_cells", (r.split_cells as f64).into());
    set("localization", r.localization.as_str().into());
    set("w_g", r.w_g.into());
    o.into()
}

#[wasm_bindgen_test]
fn slam_runs_reproduce_their_native_golden_digests() {
    let entries =
        ch24_explore::digest::parse_golden(include_str!("../../../../tests/golden/slam.txt"));
    assert_eq!(entries.len(), 4);
    for (name, expected) in entries {
        let r = Robustness::from_description(&name).unwrap();
        let seed: f64 = field(&name, "seed").parse().unwrap();
        let mut run = ExplorationRun::new(seed, "utility", 0.35, options_of(&r)).unwrap();
        run.run_to_end().unwrap();
        assert_eq!(run.digest(), expected, "{name}");
    }
}

/// The graph gains of the SLAM decision the native test
/// `the_native_graph_gains_of_a_slam_decision_are_the_file_the_wasm_build_checks`
/// computes (utility, w_C = 0.35, seed 1, after 150 steps), as `f64` bits.
fn native_graph_gains() -> Vec<u64> {
    include_str!("../../../ch24_explore/tests/explore/slam_graph_gains.txt")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .enumerate()
        .map(|(k, l)| {
            let mut cells = l.split(' ');
            assert_eq!(cells.next(), Some(k.to_string().as_str()), "{l}");
            u64::from_str_radix(cells.next().unwrap(), 16).unwrap()
        })
        .collect()
}

#[wasm_bindgen_test]
fn a_slam_decision_carries_graph_gains_equal_to_the_native_ones() {
    let r = Robustness {
        localization: ch24_explore::explore::Localization::Slam,
        ..Robustness::default()
    };
    let mut run = ExplorationRun::new(1.0, "utility", 0.35, options_of(&r)).unwrap();
    run.step_many(150);
    let d = run.decide().unwrap();
    let expected = native_graph_gains();
    let candidates: js_sys::Array = get(&d, "candidates").into();
    assert_eq!(candidates.length() as usize, expected.len());
    let mut nonzero = 0;
    for (k, bits) in expected.iter().enumerate() {
        let g = get(&candidates.get(k as u32), "graph_gain")
            .as_f64()
            .unwrap();
        assert_eq!(g.to_bits(), *bits, "candidate {k}");
        nonzero += usize::from(g != 0.0);
    }
    assert!(nonzero > 0);
    let readouts = run.slam_readouts().unwrap();
    assert!(get(&readouts, "loop_closures").as_f64().is_some());
    let graph = run.graph().unwrap();
    let nodes: js_sys::Array = get(&graph, "nodes").into();
    assert_eq!(nodes.length() % 3, 0);
    assert!(nodes.length() > 3);
}

#[wasm_bindgen_test]
fn failure_mode_and_remedy_runs_reproduce_their_native_golden_digests() {
    let entries =
        ch24_explore::digest::parse_golden(include_str!("../../../../tests/golden/robustness.txt"));
    assert_eq!(entries.len(), 7);
    for (name, expected) in entries {
        let r = Robustness::from_description(&name).unwrap();
        let seed: f64 = field(&name, "seed").parse().unwrap();
        let w_c: f64 = field(&name, "w_c").parse().unwrap();
        let mut run =
            ExplorationRun::new(seed, field(&name, "policy"), w_c, options_of(&r)).unwrap();
        run.run_to_end().unwrap();
        assert_eq!(run.digest(), expected, "{name}");
        let listed: js_sys::Array = run.blacklisted().unwrap().into();
        // Every golden run with the blacklist on lists a target; off, none.
        assert_eq!(listed.length() > 0, r.blacklist, "{name}");
    }
}

#[wasm_bindgen_test]
fn bad_robustness_options_are_refused_with_a_message() {
    let message = |options: JsValue| -> String {
        let e: JsValue = ExplorationRun::new(1.0, "utility", 0.35, options)
            .err()
            .expect("refused")
            .into();
        get(&e, "message").as_string().unwrap()
    };
    let with = |k: &str, v: JsValue| {
        let o = js_sys::Object::new();
        js_sys::Reflect::set(&o, &JsValue::from_str(k), &v).unwrap();
        JsValue::from(o)
    };
    assert!(message(with("inflation", 9.0.into())).contains("inflation"));
    assert!(message(with("inflation", 1.5.into())).contains("robustness options"));
    assert!(message(with("d_min_m", f64::NAN.into())).contains("d_min"));
    assert!(message(with("hysteresis_bits", (-1.0).into())).contains("hysteresis"));
    assert!(message(with("split_cells", 61.0.into())).contains("60"));
    assert!(message(with("window", true.into())).contains("unknown field"));
    assert!(message(JsValue::from_str("windows")).contains("robustness options"));
    // An empty object and null are the chapter's run.
    for options in [js_sys::Object::new().into(), JsValue::NULL] {
        let mut run = ExplorationRun::new(2.0, "nearest", 0.35, options).unwrap();
        run.run_to_end().unwrap();
        let (_, expected) = golden()
            .into_iter()
            .find(|(n, _)| n == "explore/policy=nearest/seed=2/w_c=0.35")
            .unwrap();
        assert_eq!(run.digest(), expected);
    }
}

/// The recent rate of the default run that the native test
/// `the_native_recent_rate_is_the_file_the_wasm_build_checks` computes, as
/// `(step, f64 bits)`.
fn native_recent_rate() -> Vec<(usize, u64)> {
    include_str!("../../../ch24_explore/tests/explore/recent_rate.txt")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let mut cells = l.split(' ');
            let step = cells.next().unwrap().parse().unwrap();
            (
                step,
                u64::from_str_radix(cells.next().unwrap(), 16).unwrap(),
            )
        })
        .collect()
}

#[wasm_bindgen_test]
fn the_sparklines_recent_rate_equals_the_native_one() {
    use ch24_explore::explore::W_C_DEFAULT;
    use ch24_explore::limits::CHASER_DEFAULT_SEED;
    let mut run = ExplorationRun::new(
        CHASER_DEFAULT_SEED as f64,
        "utility",
        W_C_DEFAULT,
        JsValue::UNDEFINED,
    )
    .unwrap();
    run.run_to_end().unwrap();
    let trace: js_sys::Array = run.trace_from(0).unwrap().into();
    let expected = native_recent_rate();
    assert_eq!(trace.length() as usize, expected.len());
    for (k, (step, bits)) in expected.into_iter().enumerate() {
        let p = trace.get(k as u32);
        assert_eq!(get(&p, "step").as_f64(), Some(step as f64));
        let r = get(&p, "recent_bits_per_metre").as_f64().unwrap();
        assert_eq!(r.to_bits(), bits, "step {step}");
    }
}
