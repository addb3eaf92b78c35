//! Times one Frontier Chaser decision (frontiers + nav field + scoring every
//! candidate) mid-run, natively, so that `scripts/budgets.mjs` can compare it
//! with the same decision in wasm measured in the same run.
//!
//! ```text
//! cargo run --release -p ch24_explore --example decision_timing -- [REPEATS]
//! ```
//! Prints the median time of one decision in milliseconds. The state is the
//! one the page measures: seed 1, utility policy, w_C = 0.35, after 150 steps.

use ch24_explore::explore::Policy;
use ch24_explore::explore::World;
use ch24_explore::explore::{Config, Explorer};
use std::time::Instant;

fn main() {
    let repeats: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(200);
    let config = Config::new(Policy::Utility).with_w_c(0.35);
    let mut explorer =
        Explorer::new(World::apartment(), config, 1).expect("the default run is valid");
    for _ in 0..150 {
        explorer.step();
    }
    // Rounds of 10 decisions, as the page measures them (its clock is coarse).
    let mut times: Vec<f64> = (0..(repeats / 10).max(1))
        .map(|_| {
            let started = Instant::now();
            for _ in 0..10 {
                std::hint::black_box(explorer.decide());
            }
            started.elapsed().as_secs_f64() * 1e3 / 10.0
        })
        .collect();
    times.sort_by(f64::total_cmp);
    println!("{}", times[times.len() / 2]);
}
