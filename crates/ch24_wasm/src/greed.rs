//! Exercise 5 in the page: compare mode's runs and the finder's scan
//! (`explore::experiments::greed`).

use ch24_explore::explore::{compare, greed_wins, w_c_grid, Policy, World};
use wasm_bindgen::prelude::*;

use crate::ablation::seeds_from_js;
use crate::convert::{seed_from_js, to_js, to_js_error};

/// `policies` (names) run on the apartment with `seed` and `w_c` to their
/// end: `{ seed, w_c, runs: [{ policy, trace }], crossings }`.
#[wasm_bindgen(js_name = compareRuns)]
pub fn compare_runs(seed: f64, w_c: f64, policies: Vec<String>) -> Result<JsValue, JsError> {
    let seed = seed_from_js(seed)?;
    let policies = policies
        .iter()
        .map(|p| Policy::parse(p))
        .collect::<Result<Vec<_>, _>>()
        .map_err(to_js_error)?;
    to_js(&compare(&World::apartment(), &policies, seed, w_c).map_err(to_js_error)?)
}

/// The finder's share: every seed `first..=last` at every `w_C` of the
/// slider's grid where nearest frontier leads utility (`GreedWin`s, seed by
/// seed), as `autonomous_explore --exercise-5` lists them.
#[wasm_bindgen(js_name = greedWins)]
pub fn greed_wins_js(first: f64, last: f64) -> Result<JsValue, JsError> {
    let (first, last) = (seeds_from_js(first)?, seeds_from_js(last)?);
    let wins = greed_wins(&World::apartment(), first..=last, &w_c_grid()).map_err(to_js_error)?;
    to_js(&wins)
}
