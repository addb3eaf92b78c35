//! One seeded episode of the Disambiguation Detour, stepped one decision at a time.

use crate::detour::candidates::{score_candidates, CandidateScore, Policy};
use crate::detour::config::{DetourConfig, Model};
use crate::detour::detector::DoorDetector;
use crate::detour::errors::DetourError;
use crate::detour::pomcp::{self, PomcpDecision};
use crate::detour::{Belief, Corridor, Feature};
use crate::digest::Digest;
use crate::rng::SeededRng;
use serde::Serialize;

/// Where the search's chosen macro-action sits in the scored list. Hold,
/// direct and detour always end inside the corridor within one leg, so each
/// is always listed; 0 would be hold-and-scan.
fn index_of(candidates: &[CandidateScore], decision: &PomcpDecision) -> usize {
    let kind = decision.command;
    candidates.iter().position(|c| c.kind == kind).unwrap_or(0)
}

/// What happened in one decision.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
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
    last_search: Option<PomcpDecision>,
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
            last_search: None,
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

    /// The search the next [`Detour::step`] with [`Policy::Pomcp`] would run,
    /// run now on a copy of the stream: the same seed, so the same decision.
    pub fn lookahead(&self) -> PomcpDecision {
        let seed = self.rng.clone().next_u64();
        self.search(seed)
    }

    /// The search behind the last POMCP decision, if the last step made one.
    pub fn last_search(&self) -> Option<&PomcpDecision> {
        self.last_search.as_ref()
    }

    /// Index into [`Detour::candidates`] of what `policy` would choose next.
    pub fn choice_index(&self, policy: Policy) -> usize {
        let candidates = self.candidates();
        policy
            .choose(&candidates)
            .unwrap_or_else(|| index_of(&candidates, &self.lookahead()))
    }

    fn search(&self, seed: u64) -> PomcpDecision {
        pomcp::search(&self.belief, &self.model, &self.config.pomcp, seed)
            .expect("Model::new validated the POMCP parameters")
    }

    /// One decision: score, choose by `policy`, move the true robot (seeded
    /// slip), predict, read the detector (seeded), correct. `None` once done.
    /// A POMCP decision first draws its search's seed from the episode's stream.
    pub fn step(&mut self, policy: Policy) -> Option<StepRecord> {
        if self.done {
            return None;
        }
        let candidates = self.candidates();
        let index = match policy.choose(&candidates) {
            Some(i) => {
                self.last_search = None;
                i
            }
            None => {
                let seed = self.rng.next_u64();
                let decision = self.search(seed);
                let i = index_of(&candidates, &decision);
                self.last_search = Some(decision);
                i
            }
        };
        let chosen = candidates.get(index)?.clone();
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
