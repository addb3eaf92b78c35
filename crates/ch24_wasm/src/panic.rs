//! A panic in wasm surfaces as an opaque `RuntimeError: unreachable`. The hook
//! keeps the message so that the widget can show what went wrong, and logs it.

use std::cell::RefCell;
use wasm_bindgen::prelude::*;

thread_local! {
    static LAST: RefCell<Option<String>> = const { RefCell::new(None) };
}

pub(crate) fn install() {
    std::panic::set_hook(Box::new(|info| {
        let message = info.to_string();
        web_sys::console::error_1(&JsValue::from_str(&format!(
            "ch24_wasm panicked: {message}"
        )));
        LAST.with(|m| *m.borrow_mut() = Some(message));
    }));
}

/// The message of the last panic, once; `undefined` if there was none.
#[wasm_bindgen(js_name = takePanicMessage)]
pub fn take_panic_message() -> Option<String> {
    LAST.with(|m| m.borrow_mut().take())
}
