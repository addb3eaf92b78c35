//! Scoring the candidate motions by exact enumeration of the detector's answers, and the
//! two policies that choose among them.

use crate::detour::config::{DetourConfig, Model, MAX_NOISE};
use crate::detour::errors::DetourError;
use crate::detour::{Belief, Corridor, Feature};
use serde::{Deserialize, Serialize};

/// Information below zero by less than this is floating-point roundoff in a
/// difference of two equal entropies (the whole-spacing moves); it is reported
/// as exactly 0. Anything more negative is left alone, so a real bug shows.
pub const ROUNDOFF_BITS: f64 = 1e-12;
/// How many times [`flip_noise`] halves its bracket: 0.5 / 2^20 ≈ 5e-7.
const FLIP_BISECTIONS: usize = 20;

/// The entropy bookkeeping of one candidate motion.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ExpectedGain {
    pub h_bel_bits: f64,
    pub h_predicted_bits: f64,
    pub expected_posterior_bits: f64,
    /// `H(bel_bar) − E_z[H(bel')]`, ≥ 0 (roundoff clamped, see [`ROUNDOFF_BITS`]).
    pub info_bits: f64,
    /// `H(bel) − E_z[H(bel')]`, any sign.
    pub net_bits: f64,
}

/// Scores a move of `shift` cells from `belief` by enumerating every reading.
pub fn expected_gain(belief: &Belief, shift: i64, model: &Model) -> ExpectedGain {
    let predicted = belief.predict(shift, &model.kernel_for(shift));
    let h_bel_bits = belief.entropy_bits();
    let h_predicted_bits = predicted.entropy_bits();
    let expected_posterior_bits = expected_posterior_entropy(&predicted, model);
    let raw_info = h_predicted_bits - expected_posterior_bits;
    let info_bits = if raw_info < 0.0 && raw_info > -ROUNDOFF_BITS {
        0.0
    } else {
        raw_info
    };
    ExpectedGain {
        h_bel_bits,
        h_predicted_bits,
        expected_posterior_bits,
        info_bits,
        net_bits: h_bel_bits - expected_posterior_bits,
    }
}

/// `E_z[H(bel')] = Σ_z p(z | a) H(η p(z | ·) bel_bar(·))`; readings with zero
/// forecast probability contribute nothing (and are never divided by).
fn expected_posterior_entropy(predicted: &Belief, model: &Model) -> f64 {
    let features = &model.corridor.features;
    Feature::ALL
        .iter()
        .filter_map(|&z| {
            predicted
                .correct(|i| model.detector.likelihood(z, features[i]))
                .map(|(posterior, evidence)| evidence * posterior.entropy_bits())
        })
        .sum()
}

/// The motions on offer at each decision.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub enum CandidateKind {
    HoldAndScan,
    /// Whole door spacings toward the goal's end of the corridor.
    Forward(usize),
    /// Whole door spacings toward the rear wall.
    Back(usize),
    /// To the alcove, as located by the MAP hypothesis.
    AlcoveDetour,
    /// Straight to the goal, as located by the MAP hypothesis.
    DirectToGoal,
}

impl CandidateKind {
    /// The fixed order candidates are listed and tie-broken in (first wins).
    pub const ALL: [CandidateKind; 7] = [
        CandidateKind::HoldAndScan,
        CandidateKind::Forward(1),
        CandidateKind::Forward(2),
        CandidateKind::Back(1),
        CandidateKind::Back(2),
        CandidateKind::AlcoveDetour,
        CandidateKind::DirectToGoal,
    ];

    pub fn name(self) -> String {
        match self {
            Self::HoldAndScan => "hold_and_scan".into(),
            Self::Forward(k) => format!("forward_{k}"),
            Self::Back(k) => format!("back_{k}"),
            Self::AlcoveDetour => "alcove_detour".into(),
            Self::DirectToGoal => "direct_to_goal".into(),
        }
    }

    /// The commanded displacement in cells, from the robot's MAP cell. Moves
    /// toward the alcove or the goal are cut to the corridor's longest leg.
    pub fn shift(self, corridor: &Corridor, map_cell: usize) -> i64 {
        let spacing = corridor.door_spacing_cells as i64;
        match self {
            Self::HoldAndScan => 0,
            Self::Forward(k) => k as i64 * spacing,
            Self::Back(k) => -(k as i64) * spacing,
            Self::AlcoveDetour => {
                corridor.clip_to_leg(corridor.alcove_cell as i64 - map_cell as i64)
            }
            Self::DirectToGoal => corridor.clip_to_leg(corridor.goal_cell as i64 - map_cell as i64),
        }
    }
}

/// One scored candidate, as the widget's bars and the example's JSON show it.
/// Not named `Candidate`: that is the Frontier Chaser's (`explore::Candidate`),
/// the chapter's listing; this one is a motion with its entropy bookkeeping.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct CandidateScore {
    pub name: String,
    pub kind: CandidateKind,
    #[cfg_attr(test, ts(type = "number"))]
    pub displacement_cells: i64,
    pub displacement_m: f64,
    /// The displacement is a whole number of door spacings (hold counts: zero).
    pub whole_spacings: bool,
    pub h_bel_bits: f64,
    pub h_predicted_bits: f64,
    pub expected_posterior_bits: f64,
    pub info_bits: f64,
    pub net_bits: f64,
    /// `C`: metres driven.
    pub cost_m: f64,
    /// `T`: metres from the MAP hypothesis's end point to the goal.
    pub task_cost_m: f64,
    pub utility: f64,
}

/// Scores every candidate whose MAP end point lies inside the corridor and
/// whose move fits in one leg.
pub fn score_candidates(belief: &Belief, model: &Model) -> Vec<CandidateScore> {
    let corridor = &model.corridor;
    let map_cell = belief.map_cell();
    CandidateKind::ALL
        .iter()
        .filter_map(|&kind| {
            let shift = kind.shift(corridor, map_cell);
            (corridor.reachable(map_cell, shift) && corridor.within_leg(shift))
                .then(|| score_one(belief, model, kind, shift, map_cell))
        })
        .collect()
}

/// One candidate scored at `belief` (which must be reachable; the POMCP
/// search scores its macro-actions through this, so both share `U`).
pub(crate) fn score_kind(belief: &Belief, model: &Model, kind: CandidateKind) -> CandidateScore {
    let map_cell = belief.map_cell();
    let shift = kind.shift(&model.corridor, map_cell);
    score_one(belief, model, kind, shift, map_cell)
}

fn score_one(
    belief: &Belief,
    model: &Model,
    kind: CandidateKind,
    shift: i64,
    map_cell: usize,
) -> CandidateScore {
    let corridor = &model.corridor;
    let gain = expected_gain(belief, shift, model);
    let cost_m = corridor.cells_to_m(shift.abs());
    let end = map_cell as i64 + shift;
    let task_cost_m = corridor.cells_to_m((corridor.goal_cell as i64 - end).abs());
    let w = model.weights;
    CandidateScore {
        name: kind.name(),
        kind,
        displacement_cells: shift,
        displacement_m: corridor.cells_to_m(shift),
        whole_spacings: shift % corridor.door_spacing_cells as i64 == 0,
        h_bel_bits: gain.h_bel_bits,
        h_predicted_bits: gain.h_predicted_bits,
        expected_posterior_bits: gain.expected_posterior_bits,
        info_bits: gain.info_bits,
        net_bits: gain.net_bits,
        cost_m,
        task_cost_m,
        utility: w.w_i * gain.info_bits - w.w_c * cost_m - w.w_t * task_cost_m,
    }
}

/// How the robot picks among the candidates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(test, derive(ts_rs::TS), ts(export, rename = "DetourPolicy"))]
pub enum Policy {
    /// Argmax of the utility `U`.
    EntropyGreedy,
    /// Straight to the goal under the MAP hypothesis, ignoring information.
    GoalGreedy,
    /// A POMCP search over detour / direct / wait-and-scan with the same `U`
    /// summed over a horizon ([`crate::detour::pomcp`]; exercise 7).
    Pomcp,
}

impl Policy {
    pub const ALL: [Policy; 3] = [Policy::EntropyGreedy, Policy::GoalGreedy, Policy::Pomcp];

    pub fn name(self) -> &'static str {
        match self {
            Policy::EntropyGreedy => "entropy_greedy",
            Policy::GoalGreedy => "goal_greedy",
            Policy::Pomcp => "pomcp",
        }
    }

    /// The policy with this name, or an error listing the names.
    pub fn parse(name: &str) -> Result<Self, DetourError> {
        Self::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| DetourError::UnknownPolicy(name.to_string()))
    }

    /// Index of the chosen candidate for the policies that read only the
    /// scored list; `None` for [`Policy::Pomcp`], which needs a search
    /// ([`crate::detour::Detour::choice_index`] runs it). `candidates` always
    /// holds hold-and-scan and direct-to-goal, so a list from
    /// [`score_candidates`] always gets a choice; an empty list gives 0.
    pub fn choose(self, candidates: &[CandidateScore]) -> Option<usize> {
        match self {
            Policy::EntropyGreedy => Some(argmax_utility(candidates)),
            Policy::GoalGreedy => Some(
                candidates
                    .iter()
                    .position(|c| c.kind == CandidateKind::DirectToGoal)
                    .unwrap_or(0),
            ),
            Policy::Pomcp => None,
        }
    }
}

/// First candidate with the largest utility (ties go to the earlier one).
pub fn argmax_utility(candidates: &[CandidateScore]) -> usize {
    let mut best = 0;
    for (i, c) in candidates.iter().enumerate() {
        if c.utility > candidates[best].utility {
            best = i;
        }
    }
    best
}

/// The candidates scored at the start belief (both hypotheses, equal mass).
pub fn start_candidates(config: &DetourConfig) -> Result<Vec<CandidateScore>, DetourError> {
    let model = Model::new(config)?;
    Ok(score_candidates(&model.start_belief(), &model))
}

/// The detector noise at which the entropy-greedy argmax at the start stops
/// being the alcove detour and becomes the direct route (exercise 4), found by
/// bisection to within 5e-7. `None` when the detour does not win at noise 0 or
/// the direct route does not win at noise 0.5. The config's own noise is ignored.
pub fn flip_noise(config: &DetourConfig) -> Result<Option<f64>, DetourError> {
    let choice_at = |noise: f64| -> Result<CandidateKind, DetourError> {
        let scores = start_candidates(&DetourConfig {
            noise,
            ..config.clone()
        })?;
        Ok(scores[argmax_utility(&scores)].kind)
    };
    if choice_at(0.0)? != CandidateKind::AlcoveDetour
        || choice_at(MAX_NOISE)? != CandidateKind::DirectToGoal
    {
        return Ok(None);
    }
    let (mut lo, mut hi) = (0.0, MAX_NOISE);
    for _ in 0..FLIP_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if choice_at(mid)? == CandidateKind::AlcoveDetour {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(Some(0.5 * (lo + hi)))
}
