//! The seeded trial batches reproduce the digests in `tests/golden/detour.txt`
//! (the wasm build is checked against the same file).

use crate::common::{field, golden, maybe_field};
use ch24_explore::detour::{run_trials, DetourConfig, LayoutName, Policy, DEFAULT_BASE_SEED};

#[test]
fn detour_batches_match_the_golden_digests() {
    let entries = golden("detour");
    assert_eq!(
        entries.len(),
        7,
        "two policies at two noise levels; POMCP on both layouts; entropy-greedy on two_away"
    );
    for (name, expected) in entries {
        let policy = Policy::parse(field(&name, "policy=")).expect("policy");
        // Entries without a layout are the chapter's corridor.
        let layout = maybe_field(&name, "layout=")
            .map_or(Ok(LayoutName::Chapter), LayoutName::parse)
            .expect("layout");
        let trials: usize = field(&name, "trials=").parse().expect("trials");
        let noise: f64 = field(&name, "noise=").parse().expect("noise");
        let summary = run_trials(
            &DetourConfig::with_layout(layout, noise),
            trials,
            policy,
            DEFAULT_BASE_SEED,
        )
        .expect("valid batch");
        assert_eq!(summary.digest, expected, "{name}");
    }
}
