//! The Disambiguation Detour's figures.

use super::*;
use crate::detour::{
    run_trials, start_candidates, CandidateKind, DetourError, Policy as DetourPolicy,
    DEFAULT_BASE_SEED,
};

pub(super) fn detour_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let e = |e: DetourError| e.to_string();
    let greedy = run_trials(
        &model.detour,
        DETOUR_TRIALS,
        DetourPolicy::EntropyGreedy,
        DEFAULT_BASE_SEED,
    )
    .map_err(e)?;
    let goal = run_trials(
        &model.detour,
        DETOUR_TRIALS,
        DetourPolicy::GoalGreedy,
        DEFAULT_BASE_SEED,
    )
    .map_err(e)?;
    f.push(Figure::new(
        "detour: entropy-greedy success (%)",
        95.0,
        100.0 * greedy.success_rate,
        92.0,
        98.0,
    ));
    f.push(Figure::new(
        "detour: goal-greedy success (%)",
        48.0,
        100.0 * goal.success_rate,
        43.0,
        53.0,
    ));
    let start = start_candidates(&model.detour).map_err(e)?;
    f.push(Figure::claim(
        "detour: whole-spacing moves are worth 0.000 bits",
        start
            .iter()
            .filter(|c| c.whole_spacings)
            .all(|c| c.info_bits == 0.0),
    ));
    f.push(Figure::claim(
        "detour: the alcove is the only informative move",
        start
            .iter()
            .all(|c| (c.info_bits > 0.0) == (c.kind == CandidateKind::AlcoveDetour)),
    ));
    Ok(())
}
