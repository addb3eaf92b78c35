//! The scenario's branch digests against tests/golden/dopt.txt (the wasm
//! build checks the same file).

use ch24_explore::digest::parse_golden;
use ch24_explore::dopt::{BranchKind, Scenario, ScenarioConfig};

fn field<'a>(name: &'a str, key: &str) -> &'a str {
    name.split('/')
        .find_map(|p| p.strip_prefix(key))
        .unwrap_or_else(|| panic!("{name}: no {key}"))
}

#[test]
fn scenario_digests_match_golden_file() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/golden/dopt.txt");
    let text = std::fs::read_to_string(path).expect("tests/golden/dopt.txt");
    let entries = parse_golden(&text);
    assert!(!entries.is_empty(), "no digests in {path}");
    for (name, expected) in entries {
        let seed: u64 = field(&name, "seed=").parse().expect("a seed");
        let kind = match field(&name, "branch=") {
            "push_on" => BranchKind::PushOn,
            "close_loop" => BranchKind::CloseLoop,
            other => panic!("unknown branch {other}"),
        };
        let config = ScenarioConfig {
            seed,
            ..ScenarioConfig::default()
        };
        let scenario = Scenario::run(&config).unwrap();
        assert_eq!(scenario.branch(kind).digest, expected, "{name}");
    }
}
