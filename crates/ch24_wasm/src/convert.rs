//! The conversions every binding shares: seeds from JavaScript numbers, core
//! errors to JavaScript `Error`s, plain data to plain objects.

use ch24_explore::explore::Robustness;
use ch24_explore::rng::SEED_MAX;
use wasm_bindgen::prelude::*;

/// Seeds cross from JavaScript as numbers; only whole numbers in 0..2^53 are exact.
pub(crate) fn seed_from_js(seed: f64) -> Result<u64, JsError> {
    const MAX: f64 = SEED_MAX as f64; // exact: 2^53 − 1 is a JavaScript number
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

/// The robustness panel's settings: `undefined` or `null` is the chapter's
/// run, an object gives [`Robustness`]'s fields (missing ones default;
/// unknown ones and wrong types are refused with serde's message).
pub(crate) fn robustness_from_js(options: JsValue) -> Result<Robustness, JsError> {
    if options.is_undefined() || options.is_null() {
        return Ok(Robustness::default());
    }
    let r: Robustness = serde_wasm_bindgen::from_value(options)
        .map_err(|e| JsError::new(&format!("robustness options: {e}")))?;
    r.validate().map_err(to_js_error)?;
    Ok(r)
}
