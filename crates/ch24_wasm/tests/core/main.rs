//! What every widget's bindings share, in wasm32 inside a browser (headless
//! Chromium, Firefox, WebKit): the foundation's golden walk and arithmetic, and
//! the limits the widgets build their attribute schemas from.

use wasm_bindgen_test::wasm_bindgen_test_configure;

wasm_bindgen_test_configure!(run_in_browser);

/// The reference walk's digests, libm against the engine's instructions, seeds.
mod golden;
/// `widgetLimits()` and its agreement with `dOptLimits()`.
mod limits;
