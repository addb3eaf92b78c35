//! The chapter's claims about the Disambiguation Detour, one test per claim.

use ch24_explore::detour::{
    flip_noise, run_trials, start_candidates, CandidateKind, CandidateScore, Detour, DetourConfig,
    DetourError, Policy, DEFAULT_BASE_SEED, DEFAULT_NOISE,
};

/// The slider's range in steps of 0.05, both ends included.
fn slider_noises() -> Vec<f64> {
    (0..=10).map(|k| k as f64 * 0.05).collect()
}

fn candidate(scores: &[CandidateScore], kind: CandidateKind) -> &CandidateScore {
    scores
        .iter()
        .find(|c| c.kind == kind)
        .unwrap_or_else(|| panic!("no {kind:?} candidate"))
}

#[test]
fn whole_door_spacings_score_zero_bits() {
    for noise in slider_noises() {
        let scores = start_candidates(&DetourConfig::with_noise(noise)).unwrap();
        let whole: Vec<_> = scores.iter().filter(|c| c.whole_spacings).collect();
        // Hold, two forward, two back and the direct route (four spacings).
        assert_eq!(whole.len(), 6, "noise {noise}");
        for c in whole {
            assert!(
                c.info_bits.abs() < 1e-12,
                "{} at noise {noise}: {}",
                c.name,
                c.info_bits
            );
            assert_eq!(format!("{:.3}", c.info_bits), "0.000", "{}", c.name);
        }
    }
}

#[test]
fn alcove_detour_is_the_only_informative_move() {
    for noise in slider_noises() {
        let scores = start_candidates(&DetourConfig::with_noise(noise)).unwrap();
        let detour = candidate(&scores, CandidateKind::AlcoveDetour);
        assert!(!detour.whole_spacings);
        assert!(
            detour.info_bits > 0.0,
            "noise {noise}: {}",
            detour.info_bits
        );
        // Every other move is a whole number of door spacings, worth nothing.
        for c in scores
            .iter()
            .filter(|c| c.kind != CandidateKind::AlcoveDetour)
        {
            assert!(c.whole_spacings, "{} at noise {noise}", c.name);
            assert!(c.info_bits.abs() < 1e-12, "{} at noise {noise}", c.name);
        }
    }
}

#[test]
fn perfect_detector_makes_the_detour_worth_one_bit() {
    let scores = start_candidates(&DetourConfig::with_noise(0.0)).unwrap();
    let detour = candidate(&scores, CandidateKind::AlcoveDetour);
    assert!((detour.info_bits - 1.0).abs() < 1e-12);
}

#[test]
fn detour_gains_information_yet_its_net_change_is_negative() {
    // The slip spreads each hypothesis over three cells (+1.5 bits); the reading
    // removes at most the one bit between hypotheses, so H(bel) − E[H(bel')] < 0.
    let scores = start_candidates(&DetourConfig::default()).unwrap();
    let detour = candidate(&scores, CandidateKind::AlcoveDetour);
    assert!(detour.info_bits > 0.5);
    assert!(detour.net_bits < 0.0, "net {}", detour.net_bits);
    assert!(detour.h_predicted_bits > detour.h_bel_bits);
}

#[test]
fn info_and_net_differ_by_the_entropy_the_motion_adds() {
    for c in start_candidates(&DetourConfig::default()).unwrap() {
        let added = c.h_predicted_bits - c.h_bel_bits;
        assert!(
            (c.info_bits - c.net_bits - added).abs() < 1e-12,
            "{}",
            c.name
        );
    }
}

#[test]
fn entropy_greedy_chooses_the_detour_at_default_noise() {
    let scores = start_candidates(&DetourConfig::default()).unwrap();
    let chosen = &scores[Policy::EntropyGreedy.choose(&scores).unwrap()];
    assert_eq!(chosen.kind, CandidateKind::AlcoveDetour);
    let goal = &scores[Policy::GoalGreedy.choose(&scores).unwrap()];
    assert_eq!(goal.kind, CandidateKind::DirectToGoal);
}

#[test]
fn entropy_greedy_succeeds_in_at_least_ninety_percent_of_trials() {
    let s = run_trials(
        &DetourConfig::default(),
        200,
        Policy::EntropyGreedy,
        DEFAULT_BASE_SEED,
    )
    .unwrap();
    assert!(s.success_rate >= 0.90, "success {}", s.success_rate);
}

#[test]
fn goal_greedy_is_right_about_half_the_time() {
    let s = run_trials(
        &DetourConfig::default(),
        200,
        Policy::GoalGreedy,
        DEFAULT_BASE_SEED,
    )
    .unwrap();
    assert!(
        (0.35..=0.65).contains(&s.success_rate),
        "success {}",
        s.success_rate
    );
}

#[test]
fn flip_noise_lies_in_the_slider_range() {
    let flip = flip_noise(&DetourConfig::default())
        .unwrap()
        .expect("a flip");
    assert!(flip > 0.0 && flip < 0.5, "flip {flip}");
    let argmax = |noise: f64| {
        let s = start_candidates(&DetourConfig::with_noise(noise)).unwrap();
        s[Policy::EntropyGreedy.choose(&s).unwrap()].kind
    };
    assert_eq!(argmax(flip - 1e-4), CandidateKind::AlcoveDetour);
    assert_eq!(argmax(flip + 1e-4), CandidateKind::DirectToGoal);
}

#[test]
fn there_is_no_flip_when_one_route_wins_at_every_noise() {
    // With no weight on information the direct route wins even at noise 0;
    // with a heavy one the detour still wins at 0.5.
    for (w_i, winner) in [
        (0.0, CandidateKind::DirectToGoal),
        (1e4, CandidateKind::AlcoveDetour),
    ] {
        let mut config = DetourConfig::default();
        config.weights.w_i = w_i;
        assert_eq!(flip_noise(&config).unwrap(), None, "w_i {w_i}");
        for noise in [0.0, 0.5] {
            let s = start_candidates(&DetourConfig {
                noise,
                ..config.clone()
            })
            .unwrap();
            assert_eq!(s[Policy::EntropyGreedy.choose(&s).unwrap()].kind, winner);
        }
    }
}

#[test]
fn flip_is_where_the_detours_bits_pay_for_its_detour() {
    // At the flip, w_i·I equals the detour's extra C + T over the direct route.
    let config = DetourConfig::default();
    let flip = flip_noise(&config).unwrap().unwrap();
    let s = start_candidates(&DetourConfig::with_noise(flip)).unwrap();
    let gap = candidate(&s, CandidateKind::AlcoveDetour).utility
        - candidate(&s, CandidateKind::DirectToGoal).utility;
    assert!(gap.abs() < 1e-3, "utility gap at the flip {gap}");
}

#[test]
fn same_seed_gives_the_same_digest() {
    let config = DetourConfig::default();
    let a = run_trials(&config, 20, Policy::EntropyGreedy, 7).unwrap();
    let b = run_trials(&config, 20, Policy::EntropyGreedy, 7).unwrap();
    let c = run_trials(&config, 20, Policy::EntropyGreedy, 8).unwrap();
    assert_eq!(a.digest, b.digest);
    assert_ne!(a.digest, c.digest);
    assert_eq!(a.digest.len(), 16);
}

#[test]
fn stepping_a_session_matches_running_it() {
    let config = DetourConfig::default();
    let mut stepped = Detour::new(config.clone(), 11).unwrap();
    let mut records = Vec::new();
    while let Some(r) = stepped.step(Policy::EntropyGreedy) {
        assert_eq!(stepped.belief().len(), stepped.corridor().len());
        records.push(r);
    }
    assert!(stepped.done());
    assert!(
        stepped.step(Policy::EntropyGreedy).is_none(),
        "no step after done"
    );
    let mut run = Detour::new(config, 11).unwrap();
    assert_eq!(run.run(Policy::EntropyGreedy), stepped.outcome());
    assert_eq!(run.digest(), stepped.digest());
    assert_eq!(records.first().unwrap().candidate, "alcove_detour");
    assert_eq!(records.last().unwrap().candidate, "direct_to_goal");
}

#[test]
fn out_of_range_noise_is_refused_with_a_message() {
    for noise in [-0.01, 0.51, f64::NAN, f64::INFINITY] {
        let err = Detour::new(DetourConfig::with_noise(noise), 1).unwrap_err();
        let same = |e: DetourError| matches!(e, DetourError::NoiseOutOfRange(v) if v.to_bits() == noise.to_bits());
        assert!(same(err.clone()), "{err:?}");
        assert!(err.to_string().contains("0..=0.5"));
        let config = DetourConfig::with_noise(noise);
        assert!(same(start_candidates(&config).unwrap_err()));
        assert!(same(
            run_trials(&config, 5, Policy::GoalGreedy, 1).unwrap_err()
        ));
    }
}

#[test]
fn zero_trials_is_refused() {
    let err = run_trials(&DetourConfig::default(), 0, Policy::EntropyGreedy, 1).unwrap_err();
    assert_eq!(err, DetourError::ZeroTrials);
}

#[test]
fn slider_refuses_nan_and_keeps_the_old_noise() {
    let mut d = Detour::new(DetourConfig::default(), 3).unwrap();
    let err = d.set_noise(f64::NAN).unwrap_err();
    assert!(
        matches!(err, DetourError::NoiseOutOfRange(v) if v.is_nan()),
        "{err:?}"
    );
    assert_eq!(d.config().noise, DEFAULT_NOISE);
    assert!(d.set_noise(0.5).is_ok());
    assert_eq!(d.config().noise, 0.5);
}

#[test]
fn chosen_start_is_honoured_and_a_missing_one_refused() {
    let d = Detour::with_start(DetourConfig::default(), 5, 1).unwrap();
    assert_eq!(d.true_position_m(), 10.0);
    assert_eq!(d.start_index(), 1);
    let err = Detour::with_start(DetourConfig::default(), 5, 2).unwrap_err();
    assert_eq!(
        err,
        DetourError::StartOutOfRange {
            index: 2,
            hypotheses: 2
        }
    );
}

#[test]
fn goal_greedy_from_the_other_door_arrives_confident_and_wrong() {
    // The tie between the hypotheses goes to the rear one (7.5 m), so a robot
    // truly at 10 m drives the direct route and stops 2.5 m past the goal.
    let mut d = Detour::with_start(DetourConfig::default(), 5, 1).unwrap();
    let outcome = d.run(Policy::GoalGreedy);
    assert!(outcome.arrived && !outcome.success);
    assert!((outcome.true_position_m - 20.0).abs() <= 0.5);
}

#[test]
fn a_batch_beyond_the_cap_is_refused_not_run() {
    use ch24_explore::detour::MAX_TRIALS;
    let err = run_trials(
        &DetourConfig::default(),
        MAX_TRIALS + 1,
        Policy::EntropyGreedy,
        1,
    )
    .unwrap_err();
    assert_eq!(err, DetourError::TooManyTrials(MAX_TRIALS + 1));
}
