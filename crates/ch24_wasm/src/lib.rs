//! wasm-bindgen handles over `ch24_explore`, for the chapter's widgets.
//!
//! This crate converts types and owns handles; it contains no algorithm. Each
//! module is named for the core module it wraps; the conversions they share
//! (seeds, errors, plain data) are in `convert`.

use wasm_bindgen::prelude::*;

use crate::convert::{seed_from_js, to_js_error};

mod allocation_meter;
mod panic;

mod convert;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod core_types;

mod ablation;
mod detour;
mod dopt;
mod explorer;
mod greed;
mod limits;

pub use allocation_meter::live_heap_bytes;
pub use detour::{
    detour_flip_noise, detour_start_candidates, detour_trials, detour_trials_csv, DetourSession,
};
pub use dopt::{d_opt_limits, d_opt_worked_example, g2o_criteria, g2o_graph, DOptScenario};
pub use explorer::ExplorationRun;
pub use greed::{compare_runs, greed_wins_js};
pub use limits::widget_limits;

pub use ablation::{
    ablation_csv, ablation_row, ablation_runs, ablation_table, ablation_table_of, stop_at,
    stopping_csv, stopping_curve,
};
pub use panic::take_panic_message;

/// Installs the panic hook; the widgets call it once when the module loads.
#[wasm_bindgen(start)]
pub fn start() {
    panic::install();
}

/// A fresh random seed for the widgets' "new seed" button. Seeds are kept below
/// 2^53 so that JavaScript numbers carry them exactly (`ch24_explore::rng::SEED_MAX`).
#[wasm_bindgen(js_name = randomSeed)]
pub fn random_seed() -> Result<f64, JsError> {
    let mut bytes = [0u8; 8];
    getrandom::fill(&mut bytes).map_err(|e| JsError::new(&format!("no entropy source: {e}")))?;
    Ok((u64::from_le_bytes(bytes) >> 11) as f64)
}

/// The reference run of the determinism harness, as a hex digest.
#[wasm_bindgen(js_name = referenceDigest)]
pub fn reference_digest(seed: f64, steps: u32) -> Result<String, JsError> {
    let seed = seed_from_js(seed)?;
    ch24_explore::digest::reference_walk(seed, steps as usize).map_err(to_js_error)
}
