//! Prints the determinism harness's reference digests in golden-file form:
//!
//! ```text
//! cargo run --release -p ch24_explore --example reference_walk > tests/golden/foundation.txt
//! ```
//!
//! Given `SEED STEPS`, it prints that one walk's digest instead: the wasm test names shorter
//! walks of a seed when a browser's digest differs, and this gives their native digests.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let walks: Vec<(u64, usize)> = match args.as_slice() {
        [] => {
            println!("# The determinism harness's reference run (digest::reference_walk).");
            println!("# Regenerate: cargo run --release -p ch24_explore --example reference_walk > tests/golden/foundation.txt");
            vec![(1, 100), (24, 1000), (2026, 10)]
        }
        [seed, steps] => match (seed.parse(), steps.parse()) {
            (Ok(seed), Ok(steps)) => vec![(seed, steps)],
            _ => fail(&format!(
                "SEED and STEPS are whole numbers, not {seed:?} and {steps:?}"
            )),
        },
        _ => fail("usage: reference_walk [SEED STEPS]"),
    };
    for (seed, steps) in walks {
        match ch24_explore::digest::reference_walk(seed, steps) {
            Ok(hex) => println!("reference_walk/seed={seed}/steps={steps} {hex}"),
            Err(e) => fail(&format!("seed {seed}: {e}")),
        }
    }
}

fn fail(message: &str) -> ! {
    eprintln!("{message}");
    std::process::exit(2);
}
