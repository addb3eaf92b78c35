//! Exercise 7's claims: on the two-away corridor every first move is worth
//! 0.000 bits, so the depth-1 rule stays a coin flip while a POMCP search over
//! detour / direct / wait-and-scan finds the alcove; on the chapter's corridor
//! the lookahead does as well as depth 1. At depth 1 the search's values are
//! the depth-1 utilities.

use ch24_explore::detour::pomcp::{search, MAX_DEPTH, MAX_SIMULATIONS};
use ch24_explore::detour::{
    run_trials, score_candidates, start_candidates, CandidateKind, Detour, DetourConfig,
    DetourError, LayoutName, MacroAction, Model, Policy, PomcpParams, DEFAULT_BASE_SEED,
    DEFAULT_NOISE, ROUNDOFF_BITS,
};

const TRIALS: usize = 50;

fn config(layout: LayoutName) -> DetourConfig {
    DetourConfig::with_layout(layout, DEFAULT_NOISE)
}

fn success_rate(layout: LayoutName, policy: Policy) -> f64 {
    run_trials(&config(layout), TRIALS, policy, DEFAULT_BASE_SEED)
        .unwrap()
        .success_rate
}

#[test]
fn every_first_move_on_two_away_scores_zero_bits() {
    for k in 0..=10 {
        let noise = k as f64 * 0.05;
        let scores =
            start_candidates(&DetourConfig::with_layout(LayoutName::TwoAway, noise)).unwrap();
        for kind in [
            CandidateKind::HoldAndScan,
            CandidateKind::AlcoveDetour,
            CandidateKind::DirectToGoal,
        ] {
            assert!(scores.iter().any(|c| c.kind == kind), "{kind:?} offered");
        }
        for c in &scores {
            // The same test as the chapter corridor's whole-spacing moves: zero
            // up to the roundoff of a difference of two equal entropies.
            assert!(
                c.info_bits.abs() < ROUNDOFF_BITS,
                "{} at noise {noise}: {}",
                c.name,
                c.info_bits
            );
            assert_eq!(format!("{:.3}", c.info_bits), "0.000", "{}", c.name);
        }
    }
}

#[test]
fn the_second_leg_of_the_two_away_detour_is_informative() {
    let model = Model::new(&config(LayoutName::TwoAway)).unwrap();
    let mut episode = Detour::with_start(config(LayoutName::TwoAway), 1, 0).unwrap();
    let first = episode.step(Policy::Pomcp).unwrap();
    assert_eq!(first.candidate, "alcove_detour");
    // Whatever the door reading, the belief is still symmetric: the next
    // detour leg is the first move that can tell the hypotheses apart.
    let belief = ch24_explore::detour::Belief::from_weights(episode.belief().to_vec()).unwrap();
    let scores = score_candidates(&belief, &model);
    let detour = scores
        .iter()
        .find(|c| c.kind == CandidateKind::AlcoveDetour)
        .unwrap();
    assert!(detour.info_bits > 0.3, "{}", detour.info_bits);
}

#[test]
fn depth_one_search_values_are_the_depth_one_utilities() {
    for layout in LayoutName::ALL {
        let model = Model::new(&config(layout)).unwrap();
        let belief = model.start_belief();
        let scores = score_candidates(&belief, &model);
        let params = PomcpParams {
            simulations: 60,
            depth: 1,
            exploration: 10.0,
        };
        let decision = search(&belief, &model, &params, 7).unwrap();
        for v in &decision.values {
            let u = scores
                .iter()
                .find(|c| c.kind == v.candidate)
                .unwrap()
                .utility;
            assert!(v.visits > 0, "{:?}", v.action);
            assert!(
                (v.value - u).abs() <= 1e-12 * u.abs().max(1.0),
                "{} {:?}: {} vs U {}",
                layout.name(),
                v.action,
                v.value,
                u
            );
        }
    }
}

#[test]
fn on_two_away_depth_one_drives_on_and_the_lookahead_turns_back() {
    let model = Model::new(&config(LayoutName::TwoAway)).unwrap();
    let belief = model.start_belief();
    let scores = score_candidates(&belief, &model);
    let greedy = &scores[Policy::EntropyGreedy.choose(&scores).unwrap()];
    assert!(greedy.displacement_cells > 0, "{}", greedy.name);
    let decision = search(&belief, &model, &PomcpParams::default(), DEFAULT_BASE_SEED).unwrap();
    assert_eq!(decision.action, MacroAction::Detour);
    assert_eq!(decision.command, CandidateKind::AlcoveDetour);
}

#[test]
fn a_search_is_a_function_of_its_seed() {
    let model = Model::new(&config(LayoutName::TwoAway)).unwrap();
    let belief = model.start_belief();
    let params = PomcpParams::default();
    let a = search(&belief, &model, &params, 3).unwrap();
    assert_eq!(a, search(&belief, &model, &params, 3).unwrap());
    assert_ne!(
        a.values,
        search(&belief, &model, &params, 4).unwrap().values
    );
    let total: usize = a.values.iter().map(|v| v.visits).sum();
    assert_eq!(total, params.simulations);
}

#[test]
fn the_step_takes_the_decision_the_preview_shows() {
    let mut episode = Detour::new(config(LayoutName::TwoAway), 11).unwrap();
    while !episode.done() {
        let preview = episode.lookahead();
        let index = episode.choice_index(Policy::Pomcp);
        let expected = episode.candidates()[index].name.clone();
        let record = episode.step(Policy::Pomcp).unwrap();
        assert_eq!(record.candidate, expected);
        assert_eq!(episode.last_search(), Some(&preview));
    }
}

#[test]
fn on_two_away_depth_one_is_a_coin_flip_and_the_lookahead_wins() {
    let greedy = success_rate(LayoutName::TwoAway, Policy::EntropyGreedy);
    let pomcp = success_rate(LayoutName::TwoAway, Policy::Pomcp);
    assert!(greedy <= 0.60, "entropy-greedy {greedy}");
    assert!(pomcp >= 0.85, "POMCP {pomcp}");
}

#[test]
fn on_the_chapter_corridor_the_lookahead_is_as_good_as_depth_one() {
    let greedy = success_rate(LayoutName::Chapter, Policy::EntropyGreedy);
    let pomcp = success_rate(LayoutName::Chapter, Policy::Pomcp);
    assert!(
        pomcp >= greedy - 0.05,
        "POMCP {pomcp}, entropy-greedy {greedy}"
    );
}

#[test]
fn bad_search_parameters_are_refused_with_a_message() {
    let cases = [
        (
            PomcpParams {
                simulations: 0,
                ..PomcpParams::default()
            },
            DetourError::PomcpSimulations(0),
            "simulations per decision must be in 1..=",
        ),
        (
            PomcpParams {
                simulations: MAX_SIMULATIONS + 1,
                ..PomcpParams::default()
            },
            DetourError::PomcpSimulations(MAX_SIMULATIONS + 1),
            "simulations per decision must be in 1..=",
        ),
        (
            PomcpParams {
                depth: 0,
                ..PomcpParams::default()
            },
            DetourError::PomcpDepth(0),
            "search depth must be in 1..=",
        ),
        (
            PomcpParams {
                depth: MAX_DEPTH + 1,
                ..PomcpParams::default()
            },
            DetourError::PomcpDepth(MAX_DEPTH + 1),
            "search depth must be in 1..=",
        ),
        (
            PomcpParams {
                exploration: -1.0,
                ..PomcpParams::default()
            },
            DetourError::PomcpExploration(-1.0),
            "exploration constant must be finite and non-negative",
        ),
    ];
    for (params, expected, words) in cases {
        let config = DetourConfig {
            pomcp: params,
            ..DetourConfig::default()
        };
        assert_eq!(Detour::new(config.clone(), 1).unwrap_err(), expected);
        assert_eq!(
            run_trials(&config, 1, Policy::Pomcp, 1).unwrap_err(),
            expected
        );
        let message = expected.to_string();
        assert!(message.contains(words), "{message}");
    }
    let nan = DetourConfig {
        pomcp: PomcpParams {
            exploration: f64::NAN,
            ..PomcpParams::default()
        },
        ..DetourConfig::default()
    };
    let message = nan.validate().unwrap_err().to_string();
    assert!(message.contains("exploration"), "{message}");
    let model = Model::new(&DetourConfig::default()).unwrap();
    let zero = PomcpParams {
        simulations: 0,
        ..PomcpParams::default()
    };
    assert!(search(&model.start_belief(), &model, &zero, 1)
        .unwrap_err()
        .to_string()
        .contains("simulations"));
}

#[test]
fn unknown_names_are_refused_with_the_known_ones() {
    let e = Policy::parse("depth_two").unwrap_err().to_string();
    assert!(e.contains("entropy_greedy") && e.contains("pomcp"), "{e}");
    let e = LayoutName::parse("three_away").unwrap_err().to_string();
    assert!(e.contains("chapter") && e.contains("two_away"), "{e}");
    for p in Policy::ALL {
        assert_eq!(Policy::parse(p.name()), Ok(p));
    }
}
