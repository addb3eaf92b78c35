//! The scenario's branch digests against tests/golden/dopt.txt (the wasm
//! build checks the same file).

use crate::common::{field, golden};
use ch24_explore::dopt::{BranchKind, Scenario, ScenarioConfig};

#[test]
fn scenario_digests_match_golden_file() {
    for (name, expected) in golden("dopt") {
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
