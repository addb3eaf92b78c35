//! Structured fuzzing of the Disambiguation Detour's configuration: a
//! generator builds a *valid* corridor and settings, which must run (a batch of
//! trials, the start's candidates); then each mutation kind breaks one setting,
//! and the configuration must be refused with the error variant that names it
//! (for the corridor, the landmark). The test counts the inputs that took each
//! path and asserts that both paths were reached.

use crate::common::{check, Tally};
use ch24_explore::detour::pomcp::{MAX_DEPTH, MAX_SIMULATIONS};
use ch24_explore::detour::{run_trials, start_candidates, Detour, Policy};
use ch24_explore::detour::{CorridorLayout, DetourConfig, DetourError, PomcpParams, MAX_TRIALS};
use ch24_explore::rng::SeededRng;
use proptest::prelude::*;

/// A corridor of 8–80 whole cells of 0.1–0.5 m, every landmark on a cell
/// inside it, one to three start hypotheses; settings anywhere in their
/// ranges; a POMCP budget small enough to run quickly.
fn valid_config(seed: u64) -> DetourConfig {
    let mut rng = SeededRng::new(seed);
    let cell_m = [0.1, 0.2, 0.25, 0.5][rng.below(4) as usize];
    let n = 8 + rng.below(73);
    let cell = |rng: &mut SeededRng| rng.below(n) as f64 * cell_m;
    let layout = CorridorLayout {
        cell_m,
        length_m: n as f64 * cell_m,
        door_spacing_m: (1 + rng.below(n / 2)) as f64 * cell_m,
        first_door_m: cell(&mut rng),
        door_width_m: rng.range(0.0, 2.0),
        alcove_m: cell(&mut rng),
        alcove_width_m: rng.range(0.0, 1.5),
        start_hypotheses_m: (0..1 + rng.below(3)).map(|_| cell(&mut rng)).collect(),
        goal_m: cell(&mut rng),
        max_leg_m: (rng.below(2) == 0).then(|| (1 + rng.below(n)) as f64 * cell_m),
    };
    let mut config = DetourConfig {
        noise: rng.range(0.0, 0.5),
        slip: rng.range(0.0, 0.5),
        layout,
        step_cap: 1 + rng.below(30) as usize,
        success_tolerance_m: rng.range(0.0, 3.0),
        pomcp: PomcpParams {
            simulations: 1 + rng.below(40) as usize,
            depth: 1 + rng.below(MAX_DEPTH as u64) as usize,
            exploration: rng.range(0.0, 5.0),
        },
        ..DetourConfig::default()
    };
    config.weights.w_i = rng.range(0.0, 3.0);
    config.weights.w_c = rng.range(0.0, 3.0);
    config.weights.w_t = rng.range(0.0, 3.0);
    config
}

/// A value no setting that must be finite and non-negative accepts.
fn negative_or_not_finite(rng: &mut SeededRng) -> f64 {
    [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        -rng.range(1e-9, 10.0),
    ][rng.below(4) as usize]
}

/// Outside the detector's and the slip's 0..=0.5.
fn outside_half(rng: &mut SeededRng) -> f64 {
    [
        f64::NAN,
        f64::INFINITY,
        -rng.range(1e-9, 1.0),
        0.5 + rng.range(1e-9, 10.0),
    ][rng.below(4) as usize]
}

/// The mutation kinds: each breaks one thing and says what must be refused.
const MUTATIONS: [&str; 12] = [
    "noise out of range",
    "slip out of range",
    "a weight negative or not finite",
    "a tolerance negative or not finite",
    "no step allowed",
    "a cell size not positive",
    "a landmark beyond the corridor",
    "a landmark between cells",
    "the start hypotheses dropped",
    "a POMCP budget out of range",
    "no trials",
    "too many trials",
];

/// What a batch must be refused with: a whole error, or a corridor error
/// whose message starts so.
enum Refusal {
    Exactly(DetourError),
    Corridor(String),
}

/// Applies mutation `kind`; returns the configuration, the batch size and the
/// refusal expected.
fn mutate(
    config: &DetourConfig,
    kind: &str,
    rng: &mut SeededRng,
) -> (DetourConfig, usize, Refusal) {
    let mut c = config.clone();
    let mut trials = 1;
    let layout = &mut c.layout;
    let landmarks = ["first door", "alcove", "goal", "start hypothesis"];
    let which = rng.below(4) as usize;
    let place = |layout: &mut CorridorLayout, x: f64| match which {
        0 => layout.first_door_m = x,
        1 => layout.alcove_m = x,
        2 => layout.goal_m = x,
        _ => layout.start_hypotheses_m[0] = x,
    };
    let refusal = match kind {
        "noise out of range" => {
            c.noise = outside_half(rng);
            Refusal::Exactly(DetourError::NoiseOutOfRange(c.noise))
        }
        "slip out of range" => {
            c.slip = outside_half(rng);
            Refusal::Exactly(DetourError::SlipOutOfRange(c.slip))
        }
        "a weight negative or not finite" => {
            let value = negative_or_not_finite(rng);
            let name = ["w_i", "w_c", "w_t"][rng.below(3) as usize];
            match name {
                "w_i" => c.weights.w_i = value,
                "w_c" => c.weights.w_c = value,
                _ => c.weights.w_t = value,
            }
            Refusal::Exactly(DetourError::BadWeight { name, value })
        }
        "a tolerance negative or not finite" => {
            c.success_tolerance_m = negative_or_not_finite(rng);
            Refusal::Exactly(DetourError::BadTolerance(c.success_tolerance_m))
        }
        "no step allowed" => {
            c.step_cap = 0;
            Refusal::Exactly(DetourError::ZeroStepCap)
        }
        "a cell size not positive" => {
            layout.cell_m = [0.0, -0.25, f64::NAN, f64::INFINITY][rng.below(4) as usize];
            Refusal::Corridor(format!("cell size must be positive, got {}", layout.cell_m))
        }
        "a landmark beyond the corridor" => {
            let x = layout.length_m + (rng.below(5) as f64) * layout.cell_m;
            place(layout, x);
            Refusal::Corridor(format!("{} at {x} m lies outside", landmarks[which]))
        }
        "a landmark between cells" => {
            let x = (rng.below(4) as f64 + 0.5) * layout.cell_m;
            place(layout, x);
            Refusal::Corridor(format!(
                "{} ({x} m) must be a non-negative whole number",
                landmarks[which]
            ))
        }
        "the start hypotheses dropped" => {
            layout.start_hypotheses_m.clear();
            Refusal::Corridor("at least one start hypothesis is needed".into())
        }
        "a POMCP budget out of range" => match rng.below(3) {
            0 => {
                c.pomcp.simulations = [0, MAX_SIMULATIONS + 1][rng.below(2) as usize];
                Refusal::Exactly(DetourError::PomcpSimulations(c.pomcp.simulations))
            }
            1 => {
                c.pomcp.depth = [0, MAX_DEPTH + 1][rng.below(2) as usize];
                Refusal::Exactly(DetourError::PomcpDepth(c.pomcp.depth))
            }
            _ => {
                c.pomcp.exploration = negative_or_not_finite(rng);
                Refusal::Exactly(DetourError::PomcpExploration(c.pomcp.exploration))
            }
        },
        "no trials" => {
            trials = 0;
            Refusal::Exactly(DetourError::ZeroTrials)
        }
        "too many trials" => {
            trials = MAX_TRIALS + 1 + rng.below(1000) as usize;
            Refusal::Exactly(DetourError::TooManyTrials(trials))
        }
        other => unreachable!("no mutation {other}"),
    };
    (c, trials, refusal)
}

/// Errors equal as values, NaN payloads included (NaN ≠ NaN as an f64).
fn same(a: &DetourError, b: &DetourError) -> bool {
    format!("{a:?}") == format!("{b:?}")
}

#[test]
fn detour_configurations_run_when_valid_and_are_refused_by_what_breaks_them() {
    let tally = Tally::default();
    let policies = prop::sample::select(Policy::ALL.to_vec());
    check(
        64,
        (any::<u64>(), policies, 1usize..4, any::<u64>()),
        |(seed, policy, n, mutation_seed)| {
            let config = valid_config(seed);
            let batch = run_trials(&config, n, policy, seed);
            prop_assert!(
                tally.count("valid", batch.is_ok()),
                "{:?}\n{config:?}",
                batch.err()
            );
            let batch = batch.unwrap();
            prop_assert!((0.0..=1.0).contains(&batch.success_rate));
            prop_assert_eq!(batch.successes as f64 / n as f64, batch.success_rate);
            prop_assert!(
                batch.mean_steps <= config.step_cap as f64,
                "{}",
                batch.mean_steps
            );
            prop_assert_eq!(batch.digest.len(), 16);
            for c in start_candidates(&config).unwrap() {
                prop_assert!(c.info_bits.is_finite() && c.info_bits >= 0.0, "{c:?}");
                prop_assert!(c.utility.is_finite() && c.cost_m >= 0.0, "{c:?}");
            }
            let mut rng = SeededRng::new(mutation_seed);
            for kind in MUTATIONS {
                let (broken, trials, refusal) = mutate(&config, kind, &mut rng);
                let e = tally.refused(kind, run_trials(&broken, trials, policy, seed), &broken)?;
                match &refusal {
                    Refusal::Exactly(want) => {
                        prop_assert!(same(&e, want), "{kind}: {e:?}, not {want:?}")
                    }
                    Refusal::Corridor(start) => prop_assert!(
                        matches!(&e, DetourError::Corridor(why) if why.starts_with(start.as_str())),
                        "{kind}: {e:?}, not a corridor error starting {start:?}"
                    ),
                }
                // A session is refused the same way (a batch size is not its to refuse).
                if trials == 1 {
                    let session = Detour::new(broken, seed).err();
                    prop_assert!(
                        session.is_some_and(|s| same(&s, &e)),
                        "{kind}: session {e:?}"
                    );
                }
            }
            Ok(())
        },
    );
    tally.assert_paths(&MUTATIONS);
}
