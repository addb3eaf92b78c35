//! The Disambiguation Detour's golden digests, recomputed through the bindings
//! in wasm32 inside headless Chromium, and the bindings' refusals of bad input.
//!
//! Run with `wasm-pack test --headless --chrome --mode no-install crates/ch24_wasm`.

use ch24_explore::digest::{parse_golden, Digest};
use ch24_wasm::{detour_flip_noise, detour_start_candidates, detour_trials, DetourSession};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

const GOLDEN: &str = include_str!("../../../../tests/golden/detour.txt");
const BASE_SEED: f64 = 24.0;

/// The value of `key=` in a golden name such as `detour/policy=goal_greedy/trials=200/noise=0.1`.
fn field<'a>(name: &'a str, key: &str) -> &'a str {
    maybe_field(name, key).unwrap_or_else(|| panic!("{name} has no {key}="))
}

fn maybe_field<'a>(name: &'a str, key: &str) -> Option<&'a str> {
    name.split('/')
        .find_map(|part| part.strip_prefix(key).and_then(|r| r.strip_prefix('=')))
}

fn get(object: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(object, &JsValue::from_str(key)).unwrap_or_else(|_| panic!("no {key}"))
}

fn message(err: JsError) -> String {
    let value: JsValue = err.into();
    js_sys::Error::from(value).message().into()
}

fn golden() -> Vec<(String, String)> {
    let entries = parse_golden(GOLDEN);
    assert_eq!(
        entries.len(),
        7,
        "two policies at two noise levels; POMCP on both layouts; entropy-greedy on two_away"
    );
    entries
}

#[wasm_bindgen_test]
fn trial_batches_match_the_native_golden_digests() {
    for (name, expected) in golden() {
        let policy = field(&name, "policy");
        let trials: f64 = field(&name, "trials").parse().unwrap();
        let noise: f64 = field(&name, "noise").parse().unwrap();
        // Entries without a layout are the chapter's corridor.
        let layout = maybe_field(&name, "layout").map(str::to_string);
        let summary = detour_trials(noise, trials, policy, BASE_SEED, layout)
            .unwrap_or_else(|e| panic!("{name}: {}", message(e)));
        assert_eq!(
            get(&summary, "digest").as_string().unwrap(),
            expected,
            "{name}"
        );
        assert_eq!(get(&summary, "policy").as_string().unwrap(), policy);
    }
}

/// Stepping sessions one decision at a time, as the widget does, and folding
/// them the way `run_trials` does, gives the batch digest too: the widget's
/// episodes are the batch's episodes.
#[wasm_bindgen_test]
fn stepped_sessions_fold_to_the_batch_digest() {
    let (name, expected) = golden().swap_remove(1);
    let policy = field(&name, "policy");
    let trials: usize = field(&name, "trials").parse().unwrap();
    let noise: f64 = field(&name, "noise").parse().unwrap();
    let mut digest = Digest::new();
    digest.str(policy).usize(trials).f64(noise);
    for i in 0..trials {
        let mut session = DetourSession::new(noise, BASE_SEED + i as f64, policy, None).unwrap();
        while !session.step().unwrap().is_undefined() {}
        assert!(session.done());
        let outcome = session.outcome().unwrap();
        let episode = u64::from_str_radix(&session.digest().unwrap(), 16).unwrap();
        digest
            .u64(episode)
            .usize(get(&outcome, "steps").as_f64().unwrap() as usize)
            .bool(get(&outcome, "arrived").as_bool().unwrap())
            .bool(get(&outcome, "success").as_bool().unwrap());
    }
    assert_eq!(digest.hex().unwrap(), expected, "{name}");
}

#[wasm_bindgen_test]
fn whole_spacing_candidates_score_zero_and_the_alcove_does_not() {
    let list = js_sys::Array::from(&detour_start_candidates(0.1, None).unwrap());
    assert!(list.length() >= 3);
    for c in list.iter() {
        let name = get(&c, "name").as_string().unwrap();
        let info = get(&c, "info_bits").as_f64().unwrap();
        if get(&c, "whole_spacings").as_bool().unwrap() {
            assert!(info.abs() < 1e-12, "{name}: {info}");
        }
        if name == "alcove_detour" {
            assert!(info > 0.0, "alcove: {info}");
        }
    }
    let flip = detour_flip_noise().unwrap().expect("a flip point in 0–0.5");
    assert!((0.0..=0.5).contains(&flip));
}

#[wasm_bindgen_test]
fn the_session_reports_its_state() {
    let mut s = DetourSession::new(0.1, BASE_SEED, "entropy_greedy", None).unwrap();
    assert_eq!(s.belief().len(), 100);
    assert!(
        (s.entropy_bits() - 1.0).abs() < 1e-12,
        "two equal hypotheses"
    );
    assert!(!s.done());
    let corridor = s.corridor().unwrap();
    assert_eq!(get(&corridor, "cells").as_f64(), Some(100.0));
    let record = s.step().unwrap();
    assert_eq!(get(&record, "step").as_f64(), Some(1.0));
    s.set_noise(0.3).unwrap();
    assert_eq!(s.noise(), 0.3);
    assert!(s.set_noise(0.7).is_err());
    assert_eq!(
        s.noise(),
        0.3,
        "a refused noise leaves the session as it was"
    );
}

#[wasm_bindgen_test]
fn bad_input_is_refused_with_the_core_message() {
    for noise in [f64::NAN, -0.1, 0.51, f64::INFINITY] {
        let err = DetourSession::new(noise, 1.0, "entropy_greedy", None)
            .err()
            .unwrap();
        assert!(message(err).contains("detector noise must be a number in 0..=0.5"));
        let err = detour_trials(noise, 10.0, "goal_greedy", BASE_SEED, None).unwrap_err();
        assert!(message(err).contains("detector noise"));
        assert!(detour_start_candidates(noise, None).is_err());
    }
    let err = detour_trials(0.1, 0.0, "entropy_greedy", BASE_SEED, None).unwrap_err();
    assert_eq!(message(err), "a trial batch needs at least one trial");
    assert!(detour_trials(0.1, -1.0, "entropy_greedy", BASE_SEED, None).is_err());
    assert!(detour_trials(0.1, 2.5, "entropy_greedy", BASE_SEED, None).is_err());
    let err = detour_trials(0.1, 10.0, "random", BASE_SEED, None).unwrap_err();
    assert!(message(err).contains("policy must be one of entropy_greedy, goal_greedy"));
    let err = DetourSession::new(0.1, 1.0, "random", None).err().unwrap();
    assert!(message(err).contains("\"random\""));
    let err = detour_trials(0.1, 10.0, "pomcp", BASE_SEED, Some("maze".into())).unwrap_err();
    assert!(message(err).contains("layout must be one of chapter, two_away"));
    assert!(DetourSession::new(0.1, 1.0, "pomcp", Some("maze".into())).is_err());
    assert!(DetourSession::new(0.1, -1.0, "goal_greedy", None).is_err());
    assert!(DetourSession::new(0.1, 1.0, "goal_greedy", None)
        .unwrap()
        .set_policy("nope")
        .is_err());
}

/// On the two-away corridor the POMCP session previews the decision its step
/// takes, and the root values come back for the widget's bars.
#[wasm_bindgen_test]
fn a_pomcp_session_steps_as_its_lookahead_says() {
    let mut s = DetourSession::new(0.1, BASE_SEED, "pomcp", Some("two_away".into())).unwrap();
    assert_eq!(s.layout(), "two_away");
    assert!(s.last_search().unwrap().is_undefined());
    let preview = s.lookahead().unwrap();
    assert_eq!(get(&preview, "action").as_string().unwrap(), "detour");
    let values = js_sys::Array::from(&get(&preview, "values"));
    assert_eq!(values.length(), 3);
    let chosen = s.choice_index();
    let list = js_sys::Array::from(&s.candidates().unwrap());
    let name = get(&list.get(chosen as u32), "name").as_string().unwrap();
    let record = s.step().unwrap();
    assert_eq!(get(&record, "candidate").as_string().unwrap(), name);
    let last = s.last_search().unwrap();
    assert_eq!(
        get(&last, "nodes").as_f64(),
        get(&preview, "nodes").as_f64()
    );
}
