//! Prints the determinism harness's reference digests in golden-file form:
//!
//! ```text
//! cargo run --release -p ch24_explore --example reference_walk > tests/golden/foundation.txt
//! ```

fn main() {
    println!("# The determinism harness's reference run (digest::reference_walk).");
    println!("# Regenerate: cargo run --release -p ch24_explore --example reference_walk > tests/golden/foundation.txt");
    for (seed, steps) in [(1u64, 100usize), (24, 1000), (2026, 10)] {
        match ch24_explore::digest::reference_walk(seed, steps) {
            Ok(hex) => println!("reference_walk/seed={seed}/steps={steps} {hex}"),
            Err(e) => {
                eprintln!("seed {seed}: {e}");
                std::process::exit(1);
            }
        }
    }
}
