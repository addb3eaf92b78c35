//! Times one Frontier Chaser decision (frontiers + nav field + scoring every
//! candidate) mid-run, natively, so that `scripts/budgets.mjs` can compare it
//! with the same decision in wasm measured in the same run.
//!
//! ```text
//! cargo run --release -p ch24_explore --example decision_timing -- [REPEATS] [--every-option]
//! ```
//! Prints the median time of one decision in milliseconds. The state is the
//! one the page measures: seed 1, utility policy, w_C = 0.35, after 150 steps,
//! decided again and again as the page decides it. With `--every-option` it
//! times the chapter's run and then the same run with every failure mode and
//! remedy on (windows, blacklist, `d_min` 0.5 m, hysteresis 2 bits, regions
//! split over 12 cells), both on copies of the state, in the same run of the
//! program, and prints both and their ratio; the last line is still one
//! decision's median, the one with every option on.

use ch24_explore::explore::Policy;
use ch24_explore::explore::{Explorer, Robustness};
use std::time::Instant;

/// Seconds of untimed decisions before the timed ones (see below).
const WARM_UP_S: f64 = 0.3;

/// How the decisions are repeated.
#[derive(Clone, Copy)]
enum Repeat {
    /// Again and again on the one state, as the page's timing and criterion's
    /// `decision mid-run` decide: the chapter's run, where deciding changes
    /// nothing the next decision reads.
    OneState,
    /// Each on its own copy of the state, ten copies made before each round
    /// of ten: with the blacklist on, deciding again and again on one state
    /// would list its target. Ten copies outgrow the caches a state fits, so
    /// these decisions read colder memory (53–56 µs against 46–48 µs on one
    /// state for the chapter's run, in one session).
    Copies,
}

/// The median of one decision at step 150 of seed 1 under `r`, in ms.
fn median_decision_ms(r: &Robustness, repeats: usize, how: Repeat) -> f64 {
    let config = r.config(Policy::Utility, 0.35).expect("valid settings");
    let mut explorer = Explorer::new(r.world(), config, 1).expect("the run is valid");
    for _ in 0..150 {
        explorer.step();
    }
    // A round of 10 decisions, as the page measures them (its clock is
    // coarse): the time of one, in ms.
    let mut round = || {
        let started;
        match how {
            Repeat::OneState => {
                started = Instant::now();
                for _ in 0..10 {
                    std::hint::black_box(explorer.decide());
                }
            }
            Repeat::Copies => {
                let mut copies = vec![explorer.clone(); 10];
                started = Instant::now();
                for e in &mut copies {
                    std::hint::black_box(e.decide());
                }
            }
        }
        started.elapsed().as_secs_f64() * 1e3 / 10.0
    };
    // This machine's cores run at about two thirds of their speed for the
    // first 50–70 ms of work after an idle spell (the clock ramps up), and a
    // whole timing takes less than that: untimed rounds for 0.3 s first.
    let warm = Instant::now();
    while warm.elapsed().as_secs_f64() < WARM_UP_S {
        round();
    }
    let mut times: Vec<f64> = (0..(repeats / 10).max(1)).map(|_| round()).collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let every_option = args.iter().any(|a| a == "--every-option");
    let repeats: usize = args.iter().find_map(|a| a.parse().ok()).unwrap_or(200);
    if !every_option {
        let chapter = median_decision_ms(&Robustness::default(), repeats, Repeat::OneState);
        println!("{chapter}");
        return;
    }
    // Both runs on copies, so that their ratio compares like with like.
    let chapter = median_decision_ms(&Robustness::default(), repeats, Repeat::Copies);
    let all = Robustness {
        windows: true,
        blacklist: true,
        d_min_m: 0.5,
        hysteresis_bits: 2.0,
        split_cells: 12,
        ..Robustness::default()
    };
    let on = median_decision_ms(&all, repeats, Repeat::Copies);
    println!("chapter's run: {chapter:.3} ms a decision");
    println!(
        "every option on: {on:.3} ms a decision ({:.2} × the chapter's run)",
        on / chapter
    );
    println!("{on}");
}
