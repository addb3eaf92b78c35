//! wasm-bindgen handles over `ch24_explore`, for the chapter's widgets.
//!
//! This crate converts types and owns handles; it contains no algorithm. Each
//! widget has one module here, named for the concept it exposes.

use wasm_bindgen::prelude::*;

mod allocation_meter;
mod panic;

mod active_localization;
mod d_optimality;
mod exploration;
mod exploration_batch;

pub use active_localization::{
    detour_flip_noise, detour_start_candidates, detour_trials, DetourSession,
};
pub use allocation_meter::live_heap_bytes;
pub use d_optimality::{d_opt_limits, d_opt_worked_example, g2o_criteria, g2o_graph, DOptScenario};
pub use exploration::ExplorationRun;

pub use exploration_batch::{ablation_row, ablation_table, stop_at, stopping_curve};
pub use panic::take_panic_message;

/// Installs the panic hook; the widgets call it once when the module loads.
#[wasm_bindgen(start)]
pub fn start() {
    panic::install();
}

/// A fresh random seed for the widgets' "new seed" button. Seeds are kept below
/// 2^53 so that JavaScript numbers carry them exactly.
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

/// Seeds cross from JavaScript as numbers; only whole numbers in 0..2^53 are exact.
pub(crate) fn seed_from_js(seed: f64) -> Result<u64, JsError> {
    const MAX: f64 = 9_007_199_254_740_991.0; // 2^53 − 1
    if (0.0..=MAX).contains(&seed) && seed.fract() == 0.0 {
        Ok(seed as u64)
    } else {
        Err(JsError::new(&format!(
            "seed must be a whole number from 0 to 2^53 - 1, got {seed}"
        )))
    }
}

/// Any core error becomes a JavaScript `Error` carrying the core's message.
pub(crate) fn to_js_error(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// Plain data (summaries, candidates) crosses as ordinary JS objects.
pub(crate) fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsError> {
    let serializer = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
    value.serialize(&serializer).map_err(to_js_error)
}
