//! The live ablation table and the stopping curve, through the bindings, in
//! wasm32 inside headless Chromium.
//!
//! Run with `wasm-pack test --headless --chrome --mode no-install crates/ch24_wasm`.
//! The ablation's runs for seeds 1–3 at w_C = 0.35 must carry the digests that
//! `tests/golden/explore.txt` holds for the native runs.

use js_sys::{Array, Reflect};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).unwrap_or_else(|_| panic!("no {key}"))
}

fn text(v: &JsValue, key: &str) -> String {
    get(v, key)
        .as_string()
        .unwrap_or_else(|| panic!("{key} is not a string"))
}

fn number(v: &JsValue, key: &str) -> f64 {
    get(v, key)
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number"))
}

fn message(err: wasm_bindgen::JsError) -> String {
    let value: JsValue = err.into();
    js_sys::Error::from(value).message().into()
}

fn items(v: &JsValue, key: &str) -> Vec<JsValue> {
    Array::from(&get(v, key)).iter().collect()
}

#[wasm_bindgen_test]
fn ablation_runs_match_the_native_golden_digests() {
    let golden =
        ch24_explore::digest::parse_golden(include_str!("../../../../tests/golden/explore.txt"));
    assert_eq!(golden.len(), 9, "three policies × seeds 1–3");
    let table = ch24_wasm::ablation_table(0.35, 3.0).expect("the table computes");
    let runs = items(&table, "runs");
    assert_eq!(runs.len(), 9);
    for run in &runs {
        let name = format!(
            "explore/policy={}/seed={}/w_c=0.35",
            text(run, "policy"),
            number(run, "seed")
        );
        let expected = golden
            .iter()
            .find(|(n, _)| *n == name)
            .unwrap_or_else(|| panic!("{name} is not in the golden file"));
        assert_eq!(text(run, "digest"), expected.1, "{name}");
    }
    let rows = items(&table, "rows");
    let policies: Vec<String> = rows.iter().map(|r| text(r, "policy")).collect();
    assert_eq!(policies, ["lawnmower", "nearest", "utility"]);
    assert!(rows.iter().all(|r| number(r, "runs") == 3.0));
}

#[wasm_bindgen_test]
fn one_policy_row_is_the_same_row_and_runs_as_the_whole_table() {
    let whole = ch24_wasm::ablation_table(0.35, 2.0).unwrap();
    let part = ch24_wasm::ablation_row("nearest", 0.35, 2.0, JsValue::UNDEFINED).unwrap();
    let (rows, runs) = (items(&whole, "rows"), items(&whole, "runs"));
    let (row, part_runs) = (items(&part, "rows"), items(&part, "runs"));
    assert_eq!(row.len(), 1);
    for key in [
        "reached",
        "mean_total_distance_m",
        "mean_final_entropy_bits",
        "mean_bits_per_metre",
    ] {
        assert_eq!(number(&row[0], key), number(&rows[1], key), "{key}");
    }
    let digests = |rs: &[JsValue]| rs.iter().map(|r| text(r, "digest")).collect::<Vec<_>>();
    assert_eq!(digests(&part_runs), digests(&runs[2..4]));
    assert!(ch24_wasm::ablation_row("spiral", 0.35, 2.0, JsValue::UNDEFINED).is_err());
    assert!(ch24_wasm::ablation_row("utility", 0.35, 0.0, JsValue::UNDEFINED).is_err());
}

#[wasm_bindgen_test]
fn shares_of_the_seeds_through_javascript_are_the_whole_table() {
    let whole = ch24_wasm::ablation_table(0.35, 3.0).unwrap();
    // The page's way: each policy's seeds in two shares, laid end to end as JS values.
    let shares = Array::new();
    for policy in ["lawnmower", "nearest", "utility"] {
        for (first, last) in [(1.0, 2.0), (3.0, 3.0)] {
            let part = ch24_wasm::ablation_runs(policy, 0.35, first, last, JsValue::UNDEFINED);
            for run in Array::from(&part.unwrap()).iter() {
                shares.push(&run);
            }
        }
    }
    let table = ch24_wasm::ablation_table_of(shares.into()).expect("the shares make a table");
    let (rows, want_rows) = (items(&table, "rows"), items(&whole, "rows"));
    assert_eq!(rows.len(), 3);
    for (row, want) in rows.iter().zip(&want_rows) {
        for key in [
            "policy",
            "reached",
            "median_distance_to_target_m",
            "mean_total_distance_m",
            "mean_final_entropy_bits",
            "mean_cells_resolved",
            "mean_bits_per_metre",
            "steps",
        ] {
            let (a, b) = (get(row, key), get(want, key));
            // `==` on JS values is `===`: the same number, string or absence.
            assert!(a == b, "{key}: {a:?} against {b:?}");
        }
    }
    let digests = |t: &JsValue| {
        items(t, "runs")
            .iter()
            .map(|r| text(r, "digest"))
            .collect::<Vec<_>>()
    };
    assert_eq!(digests(&table), digests(&whole));
    // Not a table: no runs, not a list of runs, seed 2 missing; and shares out of range.
    assert!(ch24_wasm::ablation_table_of(Array::new().into()).is_err());
    assert!(ch24_wasm::ablation_table_of(JsValue::from_str("runs")).is_err());
    let gap: Array = items(&whole, "runs")
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != 1)
        .map(|(_, r)| r.clone())
        .collect();
    let refused = ch24_wasm::ablation_table_of(gap.into())
        .map(|_| ())
        .unwrap_err();
    assert!(message(refused).contains("lawnmower run 2 is lawnmower seed 3"));

    for (first, last) in [
        (0.0, 1.0),
        (2.0, 1.0),
        (1.0, 1.5),
        (1.0, 1e9),
        (f64::NAN, 1.0),
    ] {
        assert!(
            ch24_wasm::ablation_runs("nearest", 0.35, first, last, JsValue::UNDEFINED).is_err(),
            "{first} to {last}"
        );
    }
}

#[wasm_bindgen_test]
fn a_slam_share_keeps_its_readouts_through_javascript() {
    let options = js_sys::JSON::parse(r#"{"localization": "slam"}"#).unwrap();
    let share = ch24_wasm::ablation_runs("utility", 0.35, 1.0, 2.0, options.clone()).unwrap();
    let table = ch24_wasm::ablation_table_of(share.clone()).expect("a table of one policy");
    let row = ch24_wasm::ablation_row("utility", 0.35, 2.0, options).unwrap();
    for (got, want) in items(&table, "runs").iter().zip(items(&row, "runs").iter()) {
        for key in [
            "digest",
            "trajectory_error_m",
            "map_error_cells",
            "ln_d_opt",
            "loop_closures",
            "w_g",
        ] {
            let (a, b) = (get(got, key), get(want, key));
            assert!(!a.is_undefined(), "{key} read back");
            assert!(a == b, "{key}: {a:?} against {b:?}");
        }
    }
}

#[wasm_bindgen_test]
fn ablation_refuses_bad_input() {
    for (w_c, seeds) in [
        (0.35, 0.0),
        (0.35, -1.0),
        (0.35, 1.5),
        (0.35, f64::NAN),
        (0.35, 1e9),
        (f64::NAN, 1.0),
        (-3.0, 1.0),
        (2.5, 1.0),
    ] {
        assert!(
            ch24_wasm::ablation_table(w_c, seeds).is_err(),
            "w_c {w_c}, seeds {seeds}"
        );
    }
}

#[wasm_bindgen_test]
fn stopping_curve_bands_pick_the_same_stop_as_stop_at() {
    let chart = ch24_wasm::stopping_curve(1.0, "utility", 0.35).expect("the curve computes");
    let points = items(&chart, "points");
    assert!(points.len() > 10);
    assert_eq!(number(&points[0], "distance_m"), 0.0);
    let bands = items(&chart, "bands");
    assert!(bands.len() >= 2);
    for eps in [0.0, 0.5, 2.0, 4.0, 15.0, 30.0] {
        let band = bands
            .iter()
            .find(|b| {
                let above = get(b, "above").as_f64();
                let up_to = get(b, "up_to").as_f64();
                above.is_none_or(|a| eps > a) && up_to.is_none_or(|u| eps <= u)
            })
            .expect("the bands cover every ε");
        let picked = get(band, "stop");
        let direct = ch24_wasm::stop_at(1.0, "utility", 0.35, eps).expect("stop computes");
        assert_eq!(number(&picked, "distance_m"), number(&direct, "distance_m"));
        assert_eq!(number(&picked, "share"), number(&direct, "share"));
    }
}

#[wasm_bindgen_test]
fn stopping_refuses_bad_input() {
    assert!(ch24_wasm::stopping_curve(1e99, "utility", 0.35).is_err());
    assert!(ch24_wasm::stopping_curve(1.0, "spiral", 0.35).is_err());
    assert!(ch24_wasm::stopping_curve(1.0, "utility", f64::NAN).is_err());
    assert!(ch24_wasm::stop_at(1.0, "utility", 0.35, -3.0).is_err());
    assert!(ch24_wasm::stop_at(1.0, "utility", 0.35, f64::NAN).is_err());
}
