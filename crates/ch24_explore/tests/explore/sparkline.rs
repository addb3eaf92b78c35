//! The sparkline as the chapter describes it: a sharp rise each time the robot
//! passes a doorway and a room becomes known in one go, and a slow fall while
//! that room is filled in. It draws the rate over the last stretch of path
//! (`TracePoint::recent_bits_per_metre`); the run's average
//! (`bits_per_metre`) only settles, and is the quieter line.

use ch24_explore::explore::{Config, Explorer, Policy, TracePoint, World, RATE_WINDOW_M};
use ch24_explore::limits::CHASER_DEFAULT_SEED;

/// The widget's first run: utility, the default w_C, seed 1, to its end.
fn default_run() -> Vec<TracePoint> {
    let config = Config::new(Policy::Utility);
    let mut e = Explorer::new(World::apartment(), config, CHASER_DEFAULT_SEED).unwrap();
    e.run_to_end();
    e.trace().to_vec()
}

/// Points whose recent rate is at least three times the median recent rate of
/// the 5 m of path before them (past the first metres, where every rate is the
/// first scan over almost no distance).
fn spikes(trace: &[TracePoint]) -> Vec<&TracePoint> {
    (0..trace.len())
        .filter(|&i| {
            let t = &trace[i];
            let mut before: Vec<f64> = trace[..i]
                .iter()
                .filter(|p| p.distance_m >= RATE_WINDOW_M && t.distance_m - p.distance_m <= 5.0)
                .map(|p| p.recent_bits_per_metre)
                .collect();
            before.sort_by(f64::total_cmp);
            t.distance_m >= 6.0 && t.recent_bits_per_metre >= 3.0 * before[before.len() / 2]
        })
        .map(|i| &trace[i])
        .collect()
}

#[test]
fn the_recent_rate_spikes_where_the_running_average_only_settles() {
    let trace = default_run();
    // The recent rate is the bits cleared over its stretch per metre of it,
    // recomputed here from the trace alone.
    for (i, t) in trace.iter().enumerate() {
        let from = (0..i)
            .rev()
            .find(|&j| t.distance_m - trace[j].distance_m >= RATE_WINDOW_M)
            .unwrap_or(0);
        let run = t.distance_m - trace[from].distance_m;
        let want = if run > 0.0 {
            (trace[from].entropy_bits - t.entropy_bits) / run
        } else {
            0.0
        };
        assert_eq!(
            t.recent_bits_per_metre.to_bits(),
            want.to_bits(),
            "step {}",
            t.step
        );
    }
    let spikes = spikes(&trace);
    assert!(
        spikes.len() >= 3,
        "rooms resolving at once: {} spikes",
        spikes.len()
    );
    // The average, past the first metres, never jumps by a tenth from one
    // step to the next: it hides the spikes.
    for w in trace.windows(2).filter(|w| w[0].distance_m >= 6.0) {
        assert!(
            w[1].bits_per_metre < 1.1 * w[0].bits_per_metre,
            "step {}",
            w[1].step
        );
    }
}

const NATIVE_RECENT_RATE: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/tests/explore/recent_rate.txt");

/// The recent rate of the default run, one line per trace point, as `f64` bits:
/// the wasm build checks its own run against this file in each browser.
#[test]
fn the_native_recent_rate_is_the_file_the_wasm_build_checks() {
    let mut text = String::from(
        "# The recent rate (bits per metre over the last metre of path) of the default\n\
         # Frontier Chaser run (utility, default w_C, seed 1), computed natively by\n\
         # crates/ch24_explore/tests/explore/sparkline.rs (CH24_WRITE_NATIVE=1 rewrites\n\
         # this file); the wasm build checks its own against these bits.\n\
         # step, f64 bits, value\n",
    );
    for t in default_run() {
        let r = t.recent_bits_per_metre;
        text.push_str(&format!("{} {:016x} {r}\n", t.step, r.to_bits()));
    }
    if std::env::var_os("CH24_WRITE_NATIVE").is_some() {
        std::fs::write(NATIVE_RECENT_RATE, &text).unwrap();
    }
    let kept = std::fs::read_to_string(NATIVE_RECENT_RATE)
        .unwrap_or_else(|e| panic!("{NATIVE_RECENT_RATE}: {e} (CH24_WRITE_NATIVE=1 writes it)"));
    assert_eq!(kept, text, "{NATIVE_RECENT_RATE}");
}
