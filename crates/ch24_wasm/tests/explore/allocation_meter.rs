//! The heap meter the soak tests read: it sees an allocation, its growth and its
//! release, byte for byte, and a handle that is dropped gives its bytes back.

use ch24_wasm::{live_heap_bytes, ExplorationRun};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

#[wasm_bindgen_test]
fn counts_allocations_reallocations_and_frees() {
    let start = live_heap_bytes();
    let mut bytes = vec![0u8; 1000];
    assert_eq!(live_heap_bytes() - start, 1000.0);
    bytes.resize(5000, 1);
    assert_eq!(live_heap_bytes() - start, bytes.capacity() as f64);
    drop(bytes);
    assert_eq!(live_heap_bytes(), start);
}

#[wasm_bindgen_test]
fn a_finished_run_gives_back_all_it_held() {
    let start = live_heap_bytes();
    let mut run =
        ExplorationRun::new(3.0, "utility", 0.35, JsValue::UNDEFINED).expect("valid settings");
    run.step_many(200);
    assert!(live_heap_bytes() > start, "a run holds its map");
    run.reset(4.0, "nearest", 0.0, JsValue::UNDEFINED)
        .expect("valid settings");
    run.step_many(50);
    drop(run);
    assert_eq!(live_heap_bytes(), start);
}
