//! The conversions every binding shares: seeds from JavaScript numbers, core
//! errors to JavaScript `Error`s, plain data to plain objects.

use ch24_explore::explore::Robustness;
use ch24_explore::rng::SEED_MAX;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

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
    let fields = Robustness::FIELDS.join(", ");
    if !options.is_object() {
        return Err(JsError::new(&format!(
            "robustness options: expected an object with some of {fields}"
        )));
    }
    // serde-wasm-bindgen reads only the fields it knows and truncates numbers
    // into integers, so an unknown key or a fractional count is refused here.
    let object: &js_sys::Object = options.unchecked_ref();
    for key in js_sys::Object::keys(object).iter() {
        let name = key.as_string().unwrap_or_default();
        if !Robustness::FIELDS.contains(&name.as_str()) {
            return Err(JsError::new(&format!(
                "robustness options: unknown field `{name}`, expected one of {fields}"
            )));
        }
        let value = js_sys::Reflect::get(object, &key).unwrap_or(JsValue::UNDEFINED);
        if Robustness::WHOLE_FIELDS.contains(&name.as_str())
            && value.as_f64().is_some()
            && !js_sys::Number::is_integer(&value)
        {
            return Err(JsError::new(&format!(
                "robustness options: {name} must be a whole number (got {value:?})"
            )));
        }
    }
    let r: Robustness = serde_wasm_bindgen::from_value(options)
        .map_err(|e| JsError::new(&format!("robustness options: {e}")))?;
    r.validate().map_err(to_js_error)?;
    Ok(r)
}
