//! The native golden digests, recomputed in wasm32 inside headless Chromium.
//!
//! Run with `wasm-pack test --headless --chrome crates/ch24_wasm`. The golden
//! files are the ones `cargo test` checks natively, so a pass here means the
//! browser build reproduces the native runs bit for bit.

use wasm_bindgen_test::*;

fn golden(text: &str) -> Vec<(String, String)> {
    let entries = ch24_explore::digest::parse_golden(text);
    assert!(!entries.is_empty(), "golden file has no digests");
    entries
}

/// The value of `key=` in a golden name such as `reference_walk/seed=1/steps=100`.
fn field<'a>(name: &'a str, key: &str) -> &'a str {
    name.split('/')
        .find_map(|part| {
            part.strip_prefix(key)
                .and_then(|rest| rest.strip_prefix('='))
        })
        .unwrap_or_else(|| panic!("{name} has no {key}="))
}

/// The core takes square roots, `floor` and `round` from std. In wasm32 a square
/// root or `floor` is one instruction, where `libm`'s are software (std's `round`
/// is a software routine of its own). IEEE 754 allows a square root one result and
/// the others are exact, so the two agree bit for bit; here they are compared in
/// the browser's engine on seeded values: every exponent, odd and even,
/// subnormals, zeros of both signs and Box–Muller's arguments.
#[wasm_bindgen_test]
fn the_square_root_instruction_is_libms_bit_for_bit() {
    let mut rng = ch24_explore::rng::SeededRng::new(24);
    let same = |x: f64| {
        assert_eq!(
            f64::sqrt(x).to_bits(),
            libm::sqrt(x).to_bits(),
            "sqrt({x:e})"
        );
    };
    for x in [0.0, -0.0, f64::MIN_POSITIVE, f64::MAX, f64::INFINITY] {
        same(x);
    }
    for k in 0..200_000 {
        let u = rng.uniform();
        match k % 3 {
            // Box–Muller's argument.
            0 => same(-2.0 * libm::log(u.max(f64::MIN_POSITIVE))),
            // A mantissa at each normal exponent in turn, odd ones included.
            1 => same(libm::ldexp(1.0 + u, (k / 3) % 2046 - 1022)),
            // A subnormal: a random mantissa below 2^-1022.
            _ => same(u * f64::MIN_POSITIVE),
        }
        let y = (u - 0.5) * libm::ldexp(1.0, k % 60);
        for v in [y, y.trunc() + 0.5, -(y.trunc() + 0.5), -0.0] {
            assert_eq!(
                f64::floor(v).to_bits(),
                libm::floor(v).to_bits(),
                "floor({v})"
            );
            assert_eq!(
                f64::round(v).to_bits(),
                libm::round(v).to_bits(),
                "round({v})"
            );
        }
    }
}

#[wasm_bindgen_test]
fn reference_walk_digests_match_native() {
    for (name, expected) in golden(include_str!("../../../../tests/golden/foundation.txt")) {
        let seed: f64 = field(&name, "seed").parse().unwrap();
        let steps: u32 = field(&name, "steps").parse().unwrap();
        let walk =
            |steps| ch24_wasm::reference_digest(seed, steps).unwrap_or_else(|_| panic!("{name}"));
        let got = walk(steps);
        if got != expected {
            // The walk is a pure function of its seed, so a mismatch comes from the target:
            // the engine, or code that compiles differently for wasm32. What it prints tells a
            // wrong result every time from one the engine gave only once (the same walk again,
            // in the same instance, now that its code has tiered up), and the shorter walks
            // bracket the step where the two first part; each is checked with
            // `cargo run --release -p ch24_explore --example reference_walk -- SEED STEPS`.
            let again: Vec<String> = (0..3).map(|_| walk(steps)).collect();
            let shorter: Vec<String> = [1, 2, 5, 10, 20, 50, 100, 200, 500]
                .into_iter()
                .filter(|&k| k < steps)
                .map(|k| format!("steps={k} {}", walk(k)))
                .collect();
            panic!(
                "{name}: got {got}, want {expected}; the same walk again: {again:?}; shorter walks: {shorter:?}"
            );
        }
    }
}

#[wasm_bindgen_test]
fn seeds_that_javascript_cannot_carry_exactly_are_refused() {
    assert!(ch24_wasm::reference_digest(1e99, 10).is_err());
    assert!(ch24_wasm::reference_digest(-1.0, 10).is_err());
    assert!(ch24_wasm::reference_digest(1.5, 10).is_err());
    assert!(ch24_wasm::reference_digest(f64::NAN, 10).is_err());
}
