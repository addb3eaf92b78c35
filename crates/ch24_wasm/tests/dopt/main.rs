//! The D-optimality widget's bindings in wasm32 inside a browser (headless
//! Chromium, Firefox, WebKit).

use wasm_bindgen_test::wasm_bindgen_test_configure;

wasm_bindgen_test_configure!(run_in_browser);

/// The scenario's golden branches, the worked example, g2o files and bad input.
mod bindings;
