//! The public entry points that take user input, fed arbitrary input: each must
//! answer with a value or an error, never a panic. (The Frontier Chaser's parsers
//! and explorer configuration have their own property tests beside the engine.)

use ch24_explore::detour::{run_trials, DetourConfig, Policy};
use ch24_explore::detour::{Corridor, CorridorLayout};
use ch24_explore::dopt::criteria;
use ch24_explore::dopt::read_g2o;
use ch24_explore::dopt::Sigmas;
use ch24_explore::dopt::{Scenario, ScenarioConfig};
use proptest::prelude::*;

/// Floats that include the awkward ones: NaN, infinities, negatives, zero, huge.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        -1e6f64..1e6,
        -2.0f64..2.0,
    ]
}

/// g2o-looking text: real keywords, numbers and junk, in any order.
fn g2o_text() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        Just("VERTEX_SE2".to_string()),
        Just("EDGE_SE2".to_string()),
        Just("FIX".to_string()),
        Just("\n".to_string()),
        (0u8..6).prop_map(|i| i.to_string()),
        (-5.0f64..5.0).prop_map(|x| format!("{x}")),
        Just("nan".to_string()),
        Just("1e400".to_string()),
        "[a-z#]{1,4}",
    ];
    prop::collection::vec(token, 0..80).prop_map(|t| t.join(" "))
}

proptest! {
    #![proptest_config(crate::common::cases(200))]

    #[test]
    fn g2o_reader_never_panics(text in g2o_text()) {
        if let Ok(graph) = read_g2o(&text) {
            // A graph that parsed may still be unsolvable; that too must be an error.
            let _ = criteria(&graph);
        }
    }

    #[test]
    fn scenario_rejects_bad_sigmas_without_panicking(
        seed in any::<u64>(), a in any_f64(), b in any_f64(), c in any_f64(), d in any_f64()
    ) {
        let config = ScenarioConfig {
            seed,
            odometry: Sigmas { x: a, y: a, theta: b },
            loop_closure: Sigmas { x: c, y: c, theta: d },
        };
        let _ = Scenario::run(&config);
    }

    #[test]
    fn detour_trials_reject_bad_noise_without_panicking(noise in any_f64(), n in 0usize..3) {
        let config = DetourConfig::with_noise(noise);
        let _ = run_trials(&config, n, Policy::EntropyGreedy, 1);
    }

    #[test]
    fn corridor_layouts_are_validated(
        cell in any_f64(), length in any_f64(), spacing in any_f64(), goal in any_f64(), start in any_f64()
    ) {
        let layout = CorridorLayout {
            cell_m: cell,
            length_m: length,
            door_spacing_m: spacing,
            goal_m: goal,
            start_hypotheses_m: vec![start],
            ..CorridorLayout::default()
        };
        let _ = Corridor::from_layout(&layout);
    }
}

#[test]
fn a_g2o_graph_too_large_to_factor_is_refused_with_a_message() {
    // 4000 poses in a chain, each also tied to four poses drawn at random: an expander,
    // whose factor has a dense core in any ordering (in approximate-minimum-degree order,
    // 7.6 M entries at 2500 poses; at 4000, past the limit of 16.8 M).
    let n = 4000u64;
    let mut text = String::new();
    for i in 0..n {
        text.push_str(&format!("VERTEX_SE2 {i} {} 0 0\n", i as f64 * 0.1));
    }
    let mut state = 24u64;
    for i in 1..n {
        text.push_str(&format!(
            "EDGE_SE2 {} {i} 0.1 0 0 400 0 0 400 0 1111\n",
            i - 1
        ));
        for _ in 0..4 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let j = (state >> 33) % i;
            text.push_str(&format!(
                "EDGE_SE2 {j} {i} {} 0 0 400 0 0 400 0 1111\n",
                (i - j) as f64 * 0.1
            ));
        }
    }
    let err = read_g2o(&text).unwrap_err();
    assert!(err.to_string().contains("too large"), "{err}");
}

#[test]
fn a_star_g2o_graph_with_a_dense_envelope_loads_and_factors_sparsely() {
    // 2000 poses, every one tied back to the second (the first is the gauge): its
    // envelope has ~18 M entries, but eliminating the leaves first leaves no fill.
    let mut text = String::new();
    for i in 0..2000 {
        text.push_str(&format!("VERTEX_SE2 {i} {} 0 0\n", i as f64 * 0.1));
    }
    text.push_str("EDGE_SE2 0 1 0.1 0 0 400 0 0 400 0 1111\n");
    for i in 2..2000 {
        text.push_str(&format!(
            "EDGE_SE2 1 {i} {} 0 0 400 0 0 400 0 1111\n",
            (i - 1) as f64 * 0.1
        ));
    }
    let graph = read_g2o(&text).unwrap();
    let c = criteria(&graph).unwrap();
    assert!(c.log_det.is_finite() && c.e_opt > 0.0 && c.e_opt <= c.a_opt);
}
