//! Active Markov localization: choosing a motion for what it will let the robot see.
//!
//! The robot stands in a [`Corridor`] whose doors repeat every 2.5 m, unsure
//! which of the start hypotheses it occupies. Each decision scores a small set
//! of candidate motions by exact enumeration of the door detector's answers:
//!
//! * `H(bel)` — entropy of the current belief;
//! * `H(bel_bar)` — entropy after pushing it through the motion model;
//! * `E_z[H(bel')]` — the detector's answers averaged over their forecast
//!   probabilities `p(z | a) = Σ_x p(z | x) bel_bar(x)`;
//! * `info_bits = H(bel_bar) − E_z[H(bel')]`, the mutual information between the
//!   pose and the reading, never negative;
//! * `net_bits = H(bel) − E_z[H(bel')]`, which is negative whenever the motion
//!   smears the belief more than the reading sharpens it. The two are reported
//!   separately on purpose: they answer different questions.
//!
//! The utility is `U = w_i·info_bits − w_c·C − w_t·T`, with `C` the metres
//! driven and `T` the metres still owed to the goal, measured from where the
//! most probable (MAP) hypothesis says the move ends. The entropy-greedy policy
//! takes the argmax of `U`; the goal-greedy policy always drives straight to the
//! goal under the MAP hypothesis.
//!
//! [`Detour`] is one seeded episode that a widget can step; [`run_trials`]
//! runs a seeded batch and folds it into a [`Digest`].

use std::fmt;

use serde::Serialize;

use crate::belief::{Belief, MotionKernel};
use crate::corridor::{Corridor, CorridorLayout, Feature};
use crate::digest::{Digest, NanInDigest};
use crate::rng::SeededRng;

/// The detector noise the chapter's figures use.
pub const DEFAULT_NOISE: f64 = 0.1;
/// The largest detector noise: beyond 0.5 the right answer would no longer be
/// the most likely one, and the slider stops there.
pub const MAX_NOISE: f64 = 0.5;
/// Seed of the first trial in the chapter's batches (trial `i` uses `base + i`).
pub const DEFAULT_BASE_SEED: u64 = 24;
/// The largest trial batch: enough for any success rate to a tenth of a percent, small
/// enough that a batch ends in well under a second in the browser.
pub const MAX_TRIALS: usize = 10_000;
/// Information below zero by less than this is floating-point roundoff in a
/// difference of two equal entropies (the whole-spacing moves); it is reported
/// as exactly 0. Anything more negative is left alone, so a real bug shows.
pub const ROUNDOFF_BITS: f64 = 1e-12;
/// How many times [`flip_noise`] halves its bracket: 0.5 / 2^20 ≈ 5e-7.
const FLIP_BISECTIONS: usize = 20;

/// Why a configuration or a request was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum DetourError {
    NoiseOutOfRange(f64),
    SlipOutOfRange(f64),
    BadWeight { name: &'static str, value: f64 },
    BadTolerance(f64),
    ZeroStepCap,
    ZeroTrials,
    TooManyTrials(usize),
    StartOutOfRange { index: usize, hypotheses: usize },
    Corridor(String),
    Nan(NanInDigest),
}

impl fmt::Display for DetourError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoiseOutOfRange(v) => {
                write!(f, "detector noise must be a number in 0..=0.5, got {v}")
            }
            Self::SlipOutOfRange(v) => {
                write!(f, "motion slip must be a number in 0..=0.5, got {v}")
            }
            Self::BadWeight { name, value } => {
                write!(
                    f,
                    "weight {name} must be finite and non-negative, got {value}"
                )
            }
            Self::BadTolerance(v) => {
                write!(
                    f,
                    "success tolerance must be finite and non-negative, got {v}"
                )
            }
            Self::ZeroStepCap => write!(f, "the step cap must be at least one decision"),
            Self::ZeroTrials => write!(f, "a trial batch needs at least one trial"),
            Self::TooManyTrials(n) => {
                write!(f, "a trial batch runs at most {MAX_TRIALS} trials, got {n}")
            }
            Self::StartOutOfRange { index, hypotheses } => write!(
                f,
                "start hypothesis {index} does not exist (there are {hypotheses})"
            ),
            Self::Corridor(why) => write!(f, "invalid corridor: {why}"),
            Self::Nan(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for DetourError {}

/// The door detector: one of three answers, right with probability `1 − noise`,
/// each wrong answer with probability `noise / 2`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DoorDetector {
    noise: f64,
}

impl DoorDetector {
    pub fn new(noise: f64) -> Result<Self, DetourError> {
        // `contains` is false for NaN, so NaN is refused here too.
        if !(0.0..=MAX_NOISE).contains(&noise) {
            return Err(DetourError::NoiseOutOfRange(noise));
        }
        Ok(Self { noise })
    }

    pub fn noise(&self) -> f64 {
        self.noise
    }

    /// `p(z | feature)`.
    pub fn likelihood(&self, reading: Feature, truth: Feature) -> f64 {
        if reading == truth {
            1.0 - self.noise
        } else {
            self.noise / 2.0
        }
    }

    /// A seeded reading of the feature beside the robot: one uniform draw per call.
    pub fn sample(&self, truth: Feature, rng: &mut SeededRng) -> Feature {
        let u = rng.uniform();
        let mut acc = 0.0;
        for z in Feature::ALL {
            acc += self.likelihood(z, truth);
            if u < acc {
                return z;
            }
        }
        truth
    }
}

/// The prices in `U = w_i·I − w_c·C − w_t·T`.
///
/// Defaults: `w_i` = 25 m/bit, `w_c` = 0.8 per metre driven, `w_t` = 1 per metre
/// still owed. `w_c < w_t` so that a metre driven toward the goal is worth
/// something (otherwise holding, creeping and driving straight all tie), and
/// `w_i` is set so that at the default noise the alcove's bits pay for what the
/// detour adds over the direct route at the start,
/// `3.75·(w_c + w_t) + (w_t − w_c)·10 = 8.75`, i.e. 0.35 bits at 25 m/bit; above
/// noise ≈ 0.254 the alcove is worth less than that (exercise 4).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct UtilityWeights {
    pub w_i: f64,
    pub w_c: f64,
    pub w_t: f64,
}

impl Default for UtilityWeights {
    fn default() -> Self {
        Self {
            w_i: 25.0,
            w_c: 0.8,
            w_t: 1.0,
        }
    }
}

/// Everything an episode depends on besides its seed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DetourConfig {
    /// Detector noise in 0..=0.5.
    pub noise: f64,
    /// Probability that a move ends one cell short, and again one cell long
    /// (0..=0.5). The filter's motion model and the simulated truth share it.
    /// 0.33 (a quarter-metre cell either way a third of the time each) is the
    /// wheel slip at which the detour's success over 200 trials is the chapter's.
    pub slip: f64,
    pub weights: UtilityWeights,
    pub layout: CorridorLayout,
    /// Decisions before an episode is stopped, arrived or not.
    pub step_cap: usize,
    /// A trial succeeds when the true position ends within this many metres of
    /// the goal. 1.0 m is under half a door spacing: ending at the wrong door fails.
    pub success_tolerance_m: f64,
}

impl Default for DetourConfig {
    fn default() -> Self {
        Self {
            noise: DEFAULT_NOISE,
            slip: 0.33,
            weights: UtilityWeights::default(),
            layout: CorridorLayout::default(),
            step_cap: 30,
            success_tolerance_m: 1.0,
        }
    }
}

impl DetourConfig {
    pub fn with_noise(noise: f64) -> Self {
        Self {
            noise,
            ..Self::default()
        }
    }

    pub fn validate(&self) -> Result<(), DetourError> {
        DoorDetector::new(self.noise)?;
        if !(0.0..=0.5).contains(&self.slip) {
            return Err(DetourError::SlipOutOfRange(self.slip));
        }
        let w = self.weights;
        for (name, value) in [("w_i", w.w_i), ("w_c", w.w_c), ("w_t", w.w_t)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(DetourError::BadWeight { name, value });
            }
        }
        if !(self.success_tolerance_m.is_finite() && self.success_tolerance_m >= 0.0) {
            return Err(DetourError::BadTolerance(self.success_tolerance_m));
        }
        if self.step_cap == 0 {
            return Err(DetourError::ZeroStepCap);
        }
        Corridor::from_layout(&self.layout)
            .map(|_| ())
            .map_err(DetourError::Corridor)
    }
}

/// What the scorer needs: the world, the sensor, the motion model, the prices.
#[derive(Clone, Debug)]
pub struct Model {
    pub corridor: Corridor,
    pub detector: DoorDetector,
    pub slip: MotionKernel,
    pub weights: UtilityWeights,
}

impl Model {
    pub fn new(config: &DetourConfig) -> Result<Self, DetourError> {
        config.validate()?;
        Ok(Self {
            corridor: Corridor::from_layout(&config.layout).map_err(DetourError::Corridor)?,
            detector: DoorDetector::new(config.noise)?,
            slip: MotionKernel::slip(config.slip),
            weights: config.weights,
        })
    }

    /// Holding still adds no motion noise; any real move slips.
    pub fn kernel_for(&self, shift: i64) -> MotionKernel {
        if shift == 0 {
            MotionKernel::exact()
        } else {
            self.slip.clone()
        }
    }

    /// The belief the robot has before its first decision: equal mass on every
    /// start hypothesis (each one a door, so the first scan told it nothing else).
    pub fn start_belief(&self) -> Belief {
        Belief::over_cells(self.corridor.len(), &self.corridor.start_cells)
            .expect("Corridor::from_layout checked the start cells")
    }
}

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

    /// The commanded displacement in cells, from the robot's MAP cell.
    pub fn shift(self, corridor: &Corridor, map_cell: usize) -> i64 {
        let spacing = corridor.door_spacing_cells as i64;
        match self {
            Self::HoldAndScan => 0,
            Self::Forward(k) => k as i64 * spacing,
            Self::Back(k) => -(k as i64) * spacing,
            Self::AlcoveDetour => corridor.alcove_cell as i64 - map_cell as i64,
            Self::DirectToGoal => corridor.goal_cell as i64 - map_cell as i64,
        }
    }
}

/// One scored candidate, as the widget's bars and the example's JSON show it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CandidateScore {
    pub name: String,
    pub kind: CandidateKind,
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

/// Scores every candidate whose MAP end point lies inside the corridor.
pub fn score_candidates(belief: &Belief, model: &Model) -> Vec<CandidateScore> {
    let corridor = &model.corridor;
    let map_cell = belief.map_cell();
    CandidateKind::ALL
        .iter()
        .filter_map(|&kind| {
            let shift = kind.shift(corridor, map_cell);
            corridor
                .reachable(map_cell, shift)
                .then(|| score_one(belief, model, kind, shift, map_cell))
        })
        .collect()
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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Policy {
    /// Argmax of the utility `U`.
    EntropyGreedy,
    /// Straight to the goal under the MAP hypothesis, ignoring information.
    GoalGreedy,
}

impl Policy {
    pub const ALL: [Policy; 2] = [Policy::EntropyGreedy, Policy::GoalGreedy];

    pub fn name(self) -> &'static str {
        match self {
            Policy::EntropyGreedy => "entropy_greedy",
            Policy::GoalGreedy => "goal_greedy",
        }
    }

    /// Index of the chosen candidate. `candidates` always holds hold-and-scan
    /// and direct-to-goal (both end inside the corridor), so this never fails
    /// on a list from [`score_candidates`]; an empty list gives 0.
    pub fn choose(self, candidates: &[CandidateScore]) -> usize {
        match self {
            Policy::EntropyGreedy => argmax_utility(candidates),
            Policy::GoalGreedy => candidates
                .iter()
                .position(|c| c.kind == CandidateKind::DirectToGoal)
                .unwrap_or(0),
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

/// What happened in one decision.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepRecord {
    pub step: usize,
    pub candidate: String,
    pub displacement_m: f64,
    pub true_position_m: f64,
    pub reading: Feature,
    pub map_position_m: f64,
    pub entropy_bits: f64,
}

/// How an episode ended.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrialOutcome {
    pub seed: u64,
    pub start_index: usize,
    pub steps: usize,
    /// The MAP hypothesis put the robot on the goal cell (rather than the step cap ending it).
    pub arrived: bool,
    pub success: bool,
    pub true_position_m: f64,
    pub map_position_m: f64,
}

/// One seeded episode, stepped one decision at a time.
#[derive(Clone, Debug)]
pub struct Detour {
    config: DetourConfig,
    model: Model,
    rng: SeededRng,
    seed: u64,
    start_index: usize,
    true_cell: usize,
    belief: Belief,
    steps: usize,
    arrived: bool,
    done: bool,
    history: Vec<StepRecord>,
    digest: Digest,
}

impl Detour {
    /// Validates `config` and draws the true start among the hypotheses from `seed`.
    pub fn new(config: DetourConfig, seed: u64) -> Result<Self, DetourError> {
        let model = Model::new(&config)?;
        let mut rng = SeededRng::new(seed);
        let start_index = rng.below(model.corridor.start_cells.len() as u64) as usize;
        Ok(Self::from_parts(config, model, rng, seed, start_index))
    }

    /// Like [`Detour::new`] but with the true start chosen by the caller (the
    /// widget's "put the robot at hypothesis k"); no draw is spent on the start.
    pub fn with_start(
        config: DetourConfig,
        seed: u64,
        start_index: usize,
    ) -> Result<Self, DetourError> {
        let model = Model::new(&config)?;
        let hypotheses = model.corridor.start_cells.len();
        if start_index >= hypotheses {
            return Err(DetourError::StartOutOfRange {
                index: start_index,
                hypotheses,
            });
        }
        let rng = SeededRng::new(seed);
        Ok(Self::from_parts(config, model, rng, seed, start_index))
    }

    fn from_parts(
        config: DetourConfig,
        model: Model,
        rng: SeededRng,
        seed: u64,
        start_index: usize,
    ) -> Self {
        let true_cell = model.corridor.start_cells[start_index];
        let belief = model.start_belief();
        let mut digest = Digest::new();
        digest.u64(seed).usize(start_index);
        Self {
            config,
            model,
            rng,
            seed,
            start_index,
            true_cell,
            belief,
            steps: 0,
            arrived: false,
            done: false,
            history: Vec::new(),
            digest,
        }
    }

    pub fn config(&self) -> &DetourConfig {
        &self.config
    }

    pub fn corridor(&self) -> &Corridor {
        &self.model.corridor
    }

    /// Moves the noise slider: later scores and readings use the new level.
    pub fn set_noise(&mut self, noise: f64) -> Result<(), DetourError> {
        self.model.detector = DoorDetector::new(noise)?;
        self.config.noise = noise;
        Ok(())
    }

    /// The candidates scored at the current belief.
    pub fn candidates(&self) -> Vec<CandidateScore> {
        score_candidates(&self.belief, &self.model)
    }

    pub fn belief(&self) -> &[f64] {
        self.belief.as_slice()
    }

    pub fn entropy_bits(&self) -> f64 {
        self.belief.entropy_bits()
    }

    pub fn true_position_m(&self) -> f64 {
        self.model.corridor.position_m(self.true_cell)
    }

    pub fn map_position_m(&self) -> f64 {
        self.model.corridor.position_m(self.belief.map_cell())
    }

    pub fn start_index(&self) -> usize {
        self.start_index
    }

    pub fn steps(&self) -> usize {
        self.steps
    }

    pub fn done(&self) -> bool {
        self.done
    }

    pub fn history(&self) -> &[StepRecord] {
        &self.history
    }

    /// One decision: score, choose by `policy`, move the true robot (seeded
    /// slip), predict, read the detector (seeded), correct. `None` once done.
    pub fn step(&mut self, policy: Policy) -> Option<StepRecord> {
        if self.done {
            return None;
        }
        let candidates = self.candidates();
        let chosen = candidates.get(policy.choose(&candidates))?.clone();
        let shift = chosen.displacement_cells;
        self.move_truth(shift);
        let reading = self.sense_and_update(shift);
        self.steps += 1;
        self.arrived = self.belief.map_cell() == self.model.corridor.goal_cell;
        self.done = self.arrived || self.steps >= self.config.step_cap;

        let record = StepRecord {
            step: self.steps,
            candidate: chosen.name,
            displacement_m: chosen.displacement_m,
            true_position_m: self.true_position_m(),
            reading,
            map_position_m: self.map_position_m(),
            entropy_bits: self.entropy_bits(),
        };
        self.fold_step(&record);
        self.history.push(record.clone());
        Some(record)
    }

    fn move_truth(&mut self, shift: i64) {
        // Holding still draws nothing, so the stream depends only on the moves made.
        let slip = if shift == 0 {
            0
        } else {
            self.model.slip.offset_for(self.rng.uniform())
        };
        self.true_cell = self.model.corridor.shifted(self.true_cell, shift + slip);
    }

    fn sense_and_update(&mut self, shift: i64) -> Feature {
        let predicted = self.belief.predict(shift, &self.model.kernel_for(shift));
        let features = &self.model.corridor.features;
        let reading = self
            .model
            .detector
            .sample(features[self.true_cell], &mut self.rng);
        // The truth always lies in the predicted support (same kernel, same
        // clamping), so a zero-evidence reading cannot occur; if it ever did,
        // keeping the prediction is the safe fallback.
        self.belief =
            match predicted.correct(|i| self.model.detector.likelihood(reading, features[i])) {
                Some((posterior, _)) => posterior,
                None => predicted,
            };
        reading
    }

    fn fold_step(&mut self, r: &StepRecord) {
        self.digest
            .usize(r.step)
            .str(&r.candidate)
            .f64(r.true_position_m)
            .usize(r.reading.index())
            .f64(r.map_position_m)
            .f64s(self.belief.as_slice());
    }

    /// Runs to the end with `policy` and reports the outcome.
    pub fn run(&mut self, policy: Policy) -> TrialOutcome {
        while self.step(policy).is_some() {}
        self.outcome()
    }

    /// The outcome so far (final once [`Detour::done`]).
    pub fn outcome(&self) -> TrialOutcome {
        let goal = self
            .model
            .corridor
            .position_m(self.model.corridor.goal_cell);
        let true_position_m = self.true_position_m();
        TrialOutcome {
            seed: self.seed,
            start_index: self.start_index,
            steps: self.steps,
            arrived: self.arrived,
            success: (true_position_m - goal).abs() <= self.config.success_tolerance_m,
            true_position_m,
            map_position_m: self.map_position_m(),
        }
    }

    /// The digest of this episode's trajectory and beliefs so far.
    pub fn digest(&self) -> Result<u64, DetourError> {
        self.digest.finish().map_err(DetourError::Nan)
    }
}

/// A seeded batch, summarised.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrialSummary {
    pub policy: Policy,
    pub noise: f64,
    pub trials: usize,
    pub successes: usize,
    pub success_rate: f64,
    pub mean_steps: f64,
    /// FNV-1a over every trial's trajectory and outcome, 16 hex digits.
    pub digest: String,
}

/// Runs `n` episodes with seeds `base_seed, base_seed + 1, …` (wrapping).
pub fn run_trials(
    config: &DetourConfig,
    n: usize,
    policy: Policy,
    base_seed: u64,
) -> Result<TrialSummary, DetourError> {
    if n == 0 {
        return Err(DetourError::ZeroTrials);
    }
    if n > MAX_TRIALS {
        return Err(DetourError::TooManyTrials(n));
    }
    config.validate()?;
    let mut digest = Digest::new();
    digest.str(policy.name()).usize(n).f64(config.noise);
    let (mut successes, mut steps) = (0usize, 0usize);
    for i in 0..n {
        let seed = base_seed.wrapping_add(i as u64);
        let mut episode = Detour::new(config.clone(), seed)?;
        let outcome = episode.run(policy);
        successes += usize::from(outcome.success);
        steps += outcome.steps;
        digest
            .u64(episode.digest()?)
            .usize(outcome.steps)
            .bool(outcome.arrived)
            .bool(outcome.success);
    }
    Ok(TrialSummary {
        policy,
        noise: config.noise,
        trials: n,
        successes,
        success_rate: successes as f64 / n as f64,
        mean_steps: steps as f64 / n as f64,
        digest: digest.hex().map_err(DetourError::Nan)?,
    })
}
