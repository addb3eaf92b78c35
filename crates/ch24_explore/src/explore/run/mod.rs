//! A run: its configuration, the exploration loop (identify, select, execute),
//! and what it records (the trace, each decision and its log, the summary and
//! digest).

mod config;
mod decision;
mod explorer;
mod log;
mod trace;

pub use self::config::{
    Config, D_MIN_MAX, HYSTERESIS_MAX, W_C_DEFAULT, W_C_MAX, W_C_MIN, W_C_STEP,
};
pub use self::explorer::Explorer;
pub use self::log::{decisions_csv, DecisionRow};
pub use self::trace::RATE_WINDOW_M;
pub use self::trace::{
    recent_rate, resolved_at, Decision, SlamSummary, StopReason, Summary, TracePoint,
};
