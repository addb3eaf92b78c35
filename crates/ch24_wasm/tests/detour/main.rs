//! The Disambiguation Detour's bindings in wasm32 inside a browser (headless
//! Chromium, Firefox, WebKit).

use wasm_bindgen_test::wasm_bindgen_test_configure;

wasm_bindgen_test_configure!(run_in_browser);

/// The golden batches, the session, the candidates and bad input.
mod bindings;
