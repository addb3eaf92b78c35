//! The widgets' ranges, defaults and vocabularies (`ch24_explore::limits`).

use ch24_explore::limits;
use wasm_bindgen::prelude::*;

use crate::convert::to_js;

/// `{ chaser, detour, dopt }`: every range (`type`, `min`, `max`, `default`,
/// `step`), enum (`type`, `values`, `default`) and fixed figure the widgets'
/// attribute schemas are built from. The shape is `ch24_explore::limits::WidgetLimits`.
#[wasm_bindgen(js_name = widgetLimits)]
pub fn widget_limits() -> Result<JsValue, JsError> {
    to_js(&limits::widget_limits())
}
