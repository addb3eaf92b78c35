//! The Frontier Chaser's bindings in wasm32 inside a browser (headless
//! Chromium, Firefox, WebKit), one module per handle.

use wasm_bindgen_test::wasm_bindgen_test_configure;

wasm_bindgen_test_configure!(run_in_browser);

/// The live ablation table and the stopping curve.
mod ablation;
/// The heap meter the soak tests read.
mod allocation_meter;
/// `ExplorationRun`: the golden runs, the map view, SLAM and the remedies.
mod run;
