//! The Frontier Chaser's seeded runs reproduce the digests in
//! `tests/golden/explore.txt` (the wasm build checks the same file).

use crate::common::{field, golden};
use ch24_explore::explore::Policy;
use ch24_explore::explore::World;
use ch24_explore::explore::{Config, Explorer, Robustness};

#[test]
fn explore_runs_match_golden_digests() {
    let entries = golden("explore");
    assert_eq!(entries.len(), 9, "three policies × seeds 1–3");
    for (name, expected) in entries {
        let policy = Policy::parse(field(&name, "policy=")).unwrap();
        let seed: u64 = field(&name, "seed=").parse().unwrap();
        let w_c: f64 = field(&name, "w_c=").parse().unwrap();
        let mut e =
            Explorer::new(World::apartment(), Config::new(policy).with_w_c(w_c), seed).unwrap();
        let s = e.run_to_end();
        assert_eq!(s.digest, expected, "{name}");
    }
}

#[test]
fn failure_mode_and_remedy_runs_match_golden_digests() {
    let entries = golden("robustness");
    assert_eq!(
        entries.len(),
        7,
        "each failure mode with and without its remedy"
    );
    let mut digests: Vec<&str> = entries.iter().map(|(_, d)| d.as_str()).collect();
    digests.sort_unstable();
    digests.dedup();
    assert_eq!(digests.len(), entries.len(), "every option changes its run");
    for (name, expected) in &entries {
        let policy = Policy::parse(field(name, "policy=")).unwrap();
        let seed: u64 = field(name, "seed=").parse().unwrap();
        let w_c: f64 = field(name, "w_c=").parse().unwrap();
        let r = Robustness::from_description(name).unwrap();
        assert_ne!(r, Robustness::default(), "{name}");
        let config = r.config(policy, w_c).unwrap();
        let mut e = Explorer::new(r.world(), config, seed).unwrap();
        assert_eq!(&e.run_to_end().digest, expected, "{name}");
    }
}

#[test]
fn same_seed_same_run_different_seed_different_run() {
    let run = |seed| {
        Explorer::new(World::apartment(), Config::new(Policy::Utility), seed)
            .unwrap()
            .run_to_end()
    };
    assert_eq!(run(4), run(4));
    assert_ne!(run(4).digest, run(5).digest);
}
