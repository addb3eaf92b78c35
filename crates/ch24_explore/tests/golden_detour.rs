//! The seeded trial batches reproduce the digests in `tests/golden/detour.txt`
//! (the wasm build is checked against the same file).

use ch24_explore::detour::{run_trials, DetourConfig, Policy, DEFAULT_BASE_SEED};
use ch24_explore::digest::parse_golden;

/// Reads a `key=value` field out of a name like
/// `detour/policy=entropy_greedy/trials=200/noise=0.1`.
fn field<'a>(name: &'a str, key: &str) -> &'a str {
    name.split('/')
        .find_map(|part| part.strip_prefix(key))
        .unwrap_or_else(|| panic!("{name} has no {key}"))
}

fn policy_named(name: &str) -> Policy {
    Policy::ALL
        .into_iter()
        .find(|p| p.name() == name)
        .unwrap_or_else(|| panic!("unknown policy {name}"))
}

#[test]
fn detour_batches_match_the_golden_digests() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/golden/detour.txt");
    let text = std::fs::read_to_string(path).expect("tests/golden/detour.txt");
    let entries = parse_golden(&text);
    assert_eq!(entries.len(), 4, "two policies at two noise levels");
    for (name, expected) in entries {
        let policy = policy_named(field(&name, "policy="));
        let trials: usize = field(&name, "trials=").parse().expect("trials");
        let noise: f64 = field(&name, "noise=").parse().expect("noise");
        let summary = run_trials(
            &DetourConfig::with_noise(noise),
            trials,
            policy,
            DEFAULT_BASE_SEED,
        )
        .expect("valid batch");
        assert_eq!(summary.digest, expected, "{name}");
    }
}
