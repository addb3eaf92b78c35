//! What a Frontier Chaser run is parameterised by, apart from the world and the
//! seed, and the checks that refuse values the loop cannot give a meaning to.

use serde::Serialize;

use crate::explore::{
    validate_w_g, BlacklistRule, ClassThresholds, InverseModel, Localization, Policy, RangeSensor,
    SensingParams, SlamParams, UtilityWeights,
};

/// `w_C`, the price of one metre of path in bits: the least `validate` accepts.
pub const W_C_MIN: f64 = 0.0;
/// The most `validate` accepts: at 2 bits per metre no frontier in the apartment pays.
pub const W_C_MAX: f64 = 2.0;
/// The chapter's `w_C`.
pub const W_C_DEFAULT: f64 = 0.35;
/// The `w_C` slider's step.
pub const W_C_STEP: f64 = 0.05;
/// The largest minimum target distance `validate` accepts, metres.
pub const D_MIN_MAX: f64 = 5.0;
/// The largest hysteresis margin `validate` accepts, bits.
pub const HYSTERESIS_MAX: f64 = 50.0;

/// Everything a run is parameterised by, apart from the world and the seed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Config {
    pub policy: Policy,
    /// `w_I` (set from the policy by [`Config::new`]), `w_G`, `w_C` (0–2).
    pub weights: UtilityWeights,
    /// Gain-per-cost floor ε, bits per metre. With `budget_m`, `max_steps` and
    /// `max_stall` this is the chapter's `StopRule`, kept as plain fields so the
    /// stopping curve can rerun a configuration with only ε changed.
    pub epsilon: f64,
    /// Distance budget, metres.
    pub budget_m: f64,
    pub max_steps: usize,
    pub max_stall: usize,
    pub sensor: RangeSensor,
    pub planner: SensingParams,
    pub inverse: InverseModel,
    pub thresholds: ClassThresholds,
    pub min_frontier_size: usize,
    /// Obstacle inflation for the navigation field, cells.
    pub inflation: usize,
    /// Target rule: a frontier's target is the *cheapest* reachable cell
    /// within this many cells of its representative (the chapter's 4). When
    /// the robot already stands that close, the target is its own cell and
    /// `C = 0`.
    pub target_radius: usize,
    pub replan_every: usize,
    /// Lawnmower lane spacing, cells.
    pub lane_spacing: usize,
    /// Lawnmower margin from the map border, cells.
    pub lane_margin: usize,
    /// Log-odds clamp of the belief.
    pub clamp: f64,
    /// The blacklist of targets that failed to grow the known set (off when
    /// `None`; see [`crate::explore::Blacklist`]).
    pub blacklist: Option<BlacklistRule>,
    /// Minimum target distance `d_min`, metres of path (0 = off).
    pub d_min_m: f64,
    /// Hysteresis, bits of utility. Off (0), a target is pursued until its
    /// frontier clears. On, the robot re-scores every `replan_every` steps
    /// and keeps its target unless another candidate beats it by this much:
    /// it can turn to a better frontier seen on the way, and the margin stops
    /// it from dithering between two. Cost: a re-scoring every few steps.
    pub hysteresis_bits: f64,
    /// Centroid splitting: regions of more cells than this are split along
    /// their principal axis, one candidate per part (0 = off; see
    /// [`crate::explore::split_frontier`]). Cost: more candidates to score.
    pub split_cells: usize,
    /// Ideal localization (the default) or SLAM with odometry drift; `w_G`
    /// must be 0 unless this is `Slam`.
    pub localization: Localization,
    /// The SLAM back-end's noise and loop-closure rules (used in `Slam` only).
    pub slam: SlamParams,
}

impl Config {
    pub fn new(policy: Policy) -> Self {
        Self {
            policy,
            weights: UtilityWeights {
                w_i: policy.w_i(),
                w_g: 0.0,
                w_c: W_C_DEFAULT,
            },
            epsilon: 0.5,
            budget_m: 150.0,
            max_steps: 2500,
            max_stall: 30,
            sensor: RangeSensor::default(),
            planner: SensingParams::default(),
            inverse: InverseModel::default(),
            thresholds: ClassThresholds::default(),
            min_frontier_size: 3,
            inflation: 1,
            target_radius: 4,
            replan_every: 8,
            lane_spacing: 12,
            lane_margin: 3,
            clamp: crate::explore::LOG_ODDS_CLAMP,
            blacklist: None,
            d_min_m: 0.0,
            hysteresis_bits: 0.0,
            split_cells: 0,
            localization: Localization::Ideal,
            slam: SlamParams::default(),
        }
    }

    /// SLAM localization with graph weight `w_g`.
    pub fn with_slam(mut self, w_g: f64) -> Self {
        self.localization = Localization::Slam;
        self.weights.w_g = w_g;
        self
    }

    pub fn with_w_c(mut self, w_c: f64) -> Self {
        self.weights.w_c = w_c;
        self
    }

    pub fn with_epsilon(mut self, epsilon: f64) -> Self {
        self.epsilon = epsilon;
        self
    }

    /// Refuses values the loop cannot give a meaning to.
    pub fn validate(&self) -> Result<(), String> {
        let w = &self.weights;
        if !(w.w_c.is_finite() && (W_C_MIN..=W_C_MAX).contains(&w.w_c)) {
            return Err(format!(
                "w_C must be a number in [{W_C_MIN}, {W_C_MAX}] (got {})",
                w.w_c
            ));
        }
        if !(w.w_i.is_finite() && w.w_i >= 0.0) {
            return Err(format!("w_I must be a non-negative number (got {})", w.w_i));
        }
        validate_w_g(self.localization, w.w_g)?;
        if self.localization == Localization::Slam {
            self.slam.validate()?;
        }
        if !(self.epsilon.is_finite() && self.epsilon >= 0.0) {
            return Err(format!(
                "ε (gain-per-cost floor) must be a non-negative number (got {})",
                self.epsilon
            ));
        }
        if self.budget_m.is_nan() || self.budget_m <= 0.0 {
            return Err(format!(
                "budget must be positive metres (got {})",
                self.budget_m
            ));
        }
        if !(self.d_min_m.is_finite() && (0.0..=D_MIN_MAX).contains(&self.d_min_m)) {
            return Err(format!(
                "d_min must be a number of metres in [0, {D_MIN_MAX}] (got {})",
                self.d_min_m
            ));
        }
        if let Some(rule) = &self.blacklist {
            rule.validate()?;
        }
        if !(self.hysteresis_bits.is_finite()
            && (0.0..=HYSTERESIS_MAX).contains(&self.hysteresis_bits))
        {
            return Err(format!(
                "the hysteresis must be a number of bits in [0, {HYSTERESIS_MAX}] (got {})",
                self.hysteresis_bits
            ));
        }
        if self.max_steps == 0 {
            return Err("max_steps must be at least 1".into());
        }
        if !(self.clamp.is_finite() && self.clamp > 0.0) {
            return Err(format!(
                "log-odds clamp must be positive (got {})",
                self.clamp
            ));
        }
        self.sensor.validate()?;
        self.planner.validate()?;
        self.inverse.validate()?;
        self.thresholds.validate()?;
        Ok(())
    }
}
