//! Batches over the Frontier Chaser engine for two figures: the live ablation
//! table (every policy over seeds 1..=N) and the stopping curve (one full run
//! cut by the gain-per-cost floor). Conversions only: the aggregation lives in
//! `ch24_explore::explore`, the stopping analysis in `ch24_explore::explore`.

use ch24_explore::explore::Policy;
use ch24_explore::explore::World;
use ch24_explore::explore::{
    ablation, ablation_under, runs_under, table_of, Ablation, AblationRun,
};
use ch24_explore::explore::{stopping_chart, StoppingCurve};
use wasm_bindgen::prelude::*;

use crate::convert::{robustness_from_js, seed_from_js, to_js, to_js_error};

pub(crate) fn seeds_from_js(seeds: f64) -> Result<u64, JsError> {
    const MAX_SEEDS: f64 = ch24_explore::explore::MAX_SEEDS as f64;
    if (1.0..=MAX_SEEDS).contains(&seeds) && seeds.fract() == 0.0 {
        Ok(seeds as u64)
    } else {
        Err(JsError::new(&format!(
            "seeds must be a whole number from 1 to {MAX_SEEDS}, got {seeds}"
        )))
    }
}

/// The chapter's table at `w_c`: `{ w_c, seeds, rows, runs }`, with `rows` one
/// per policy (lawnmower, nearest, utility) and `runs` every run's summary
/// (the fields and digest of `autonomous_explore --json`, plus step counts).
#[wasm_bindgen(js_name = ablationTable)]
pub fn ablation_table(w_c: f64, seeds: f64) -> Result<JsValue, JsError> {
    let seeds = seeds_from_js(seeds)?;
    let table = ablation(&World::apartment(), w_c, seeds).map_err(to_js_error)?;
    to_js(&table)
}

/// The table's row for one policy (`lawnmower`, `nearest` or `utility`), in the
/// same shape as `ablationTable`.
/// `options` are the chaser's robustness settings (as for `ExplorationRun`;
/// omitted, the chapter's run).
#[wasm_bindgen(js_name = ablationRow)]
pub fn ablation_row(
    policy: &str,
    w_c: f64,
    seeds: f64,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let seeds = seeds_from_js(seeds)?;
    let policy = Policy::parse(policy).map_err(to_js_error)?;
    let robustness = robustness_from_js(options)?;
    let table = ablation_under(&robustness, &[policy], w_c, seeds).map_err(to_js_error)?;
    to_js(&table)
}

/// One policy's runs over seeds `first..=last` (a share of a table, in the
/// shape of a table's `runs`): the page's workers split each policy's seeds
/// among them, and `ablationTableOf` puts the shares back together. `options`
/// as for `ablationRow`.
#[wasm_bindgen(js_name = ablationRuns)]
pub fn ablation_runs(
    policy: &str,
    w_c: f64,
    first: f64,
    last: f64,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let (first, last) = (seeds_from_js(first)?, seeds_from_js(last)?);
    let policy = Policy::parse(policy).map_err(to_js_error)?;
    let robustness = robustness_from_js(options)?;
    let runs = runs_under(&robustness, policy, w_c, first..=last).map_err(to_js_error)?;
    to_js(&runs)
}

/// The table, in the shape of `ablationTable`, from `ablationRuns` shares laid
/// end to end: each policy's seeds `1..=N` in order, policy after policy, at
/// one w_C. Anything else is refused with the core's message.
#[wasm_bindgen(js_name = ablationTableOf)]
pub fn ablation_table_of(runs: JsValue) -> Result<JsValue, JsError> {
    to_js(&table_from_js(runs)?)
}

fn table_from_js(runs: JsValue) -> Result<Ablation, JsError> {
    let runs: Vec<AblationRun> = serde_wasm_bindgen::from_value(runs)
        .map_err(|e| JsError::new(&format!("not a list of the table's runs: {e}")))?;
    table_of(runs).map_err(to_js_error)
}

/// The same table's rows as CSV, the bytes `autonomous_explore --csv` prints.
#[wasm_bindgen(js_name = ablationCsv)]
pub fn ablation_csv(runs: JsValue) -> Result<String, JsError> {
    Ok(ch24_explore::explore::ablation_csv(&table_from_js(runs)?))
}

/// The same run's curve as CSV, the bytes `autonomous_explore --stopping-csv` prints.
#[wasm_bindgen(js_name = stoppingCsv)]
pub fn stopping_csv(seed: f64, policy: &str, w_c: f64) -> Result<String, JsError> {
    let seed = seed_from_js(seed)?;
    let policy = Policy::parse(policy).map_err(to_js_error)?;
    let chart = stopping_chart(&World::apartment(), policy, seed, w_c).map_err(to_js_error)?;
    Ok(ch24_explore::explore::stopping_csv(&chart))
}

/// One full run (floor off) as the stopping figure draws it: the curve
/// (`points`: distance, bits cleared, share), every decision's best `I/C`
/// (`decisions`), and `bands`: for each range `above < ε ≤ up_to` of the
/// floor, where it stops (`stop`), so the widget only has to pick.
#[wasm_bindgen(js_name = stoppingCurve)]
pub fn stopping_curve(seed: f64, policy: &str, w_c: f64) -> Result<JsValue, JsError> {
    let seed = seed_from_js(seed)?;
    let policy = Policy::parse(policy).map_err(to_js_error)?;
    let chart = stopping_chart(&World::apartment(), policy, seed, w_c).map_err(to_js_error)?;
    to_js(&chart)
}

/// Where the floor `epsilon` (bits per metre) stops that run: one stop point.
/// Recomputes the run; the widget uses the bands of `stoppingCurve` instead.
#[wasm_bindgen(js_name = stopAt)]
pub fn stop_at(seed: f64, policy: &str, w_c: f64, epsilon: f64) -> Result<JsValue, JsError> {
    let seed = seed_from_js(seed)?;
    let policy = Policy::parse(policy).map_err(to_js_error)?;
    // Check ε before spending a run on it.
    ch24_explore::explore::validate_epsilon(epsilon).map_err(to_js_error)?;
    let curve = StoppingCurve::new(&World::apartment(), policy, seed, w_c).map_err(to_js_error)?;
    to_js(&curve.stop_at(epsilon).map_err(to_js_error)?)
}
