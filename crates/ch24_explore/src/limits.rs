//! Every range, default and vocabulary a widget offers, described once per widget
//! from the same constants the core's checks use, so the widgets' attribute
//! schemas are built from the core and never keep a copy of their own.
//!
//! A [`Range`] is closed (`min ≤ x ≤ max` is what the core accepts) unless its
//! field says the core accepts more than the slider offers (the σ sliders start
//! above 0, the core accepts any σ in `(0, max]`; ε has no upper bound in the
//! core, the slider stops at its `max`).

use serde::Serialize;

use crate::detour::{self, DEFAULT_BASE_SEED, DEFAULT_NOISE, MAX_NOISE, MAX_TRIALS};
use crate::digest::REFERENCE_WALK_MAX_STEPS;
use crate::dopt::{
    BranchKind, ScenarioConfig, APARTMENT_HEIGHT, APARTMENT_WIDTH, BRANCH_STEPS, CHAIN_STEPS,
    LOOP_SIGMA_THETA_MAX, LOOP_SIGMA_XY_MAX, ODOMETRY_SIGMA_THETA_MAX, ODOMETRY_SIGMA_XY_MAX,
};
use crate::explore::{self, DEFAULT_SEEDS, MAX_SEEDS, W_C_DEFAULT, W_C_MAX, W_C_MIN, W_C_STEP};
use crate::explore::{D_MIN_MAX, HYSTERESIS_MAX, INFLATION_MAX, SPLIT_CELLS_MAX};
use crate::rng::SEED_MAX;

/// The Frontier Chaser's first seed (and the stopping curve's, and the reference run's).
pub const CHASER_DEFAULT_SEED: u64 = 1;
/// The stopping curve's floor ε (bits per metre) as the chapter's figure opens.
pub const EPSILON_DEFAULT: f64 = 4.0;
/// The top of the ε slider: at 30 b/m the floor stops every run at its first decision.
pub const EPSILON_SLIDER_MAX: f64 = 30.0;
/// The ε slider's step.
pub const EPSILON_STEP: f64 = 0.5;
/// Steps of the determinism harness's reference walk on the page.
pub const REFERENCE_STEPS_DEFAULT: usize = 100;
/// The `d_min` slider's step, metres (exercise 6's 0.5 and 1.5 sit on it).
pub const D_MIN_STEP: f64 = 0.1;
/// The hysteresis slider's step, bits.
pub const HYSTERESIS_STEP: f64 = 0.5;
/// The detector noise slider's step.
pub const NOISE_STEP: f64 = 0.005;
/// The sensor sliders' steps: range in metres, field of view in degrees.
pub const SENSOR_RANGE_STEP: f64 = 0.5;
pub const SENSOR_FOV_STEP: f64 = 10.0;
/// Trials in one batch as the widget opens (the golden batch's size).
pub const DEFAULT_TRIALS: usize = 200;
/// The σ sliders' smallest values and steps: `(min, step)` for odometry σxy,
/// odometry σθ, loop closure σxy, loop closure σθ. The odometry steps are
/// 1 mm and 1 mrad so that the scenario's defaults (0.029 m, 0.025 rad) sit on
/// the slider.
pub const ODOMETRY_SIGMA_XY_SLIDER: (f64, f64) = (0.005, 0.001);
pub const ODOMETRY_SIGMA_THETA_SLIDER: (f64, f64) = (0.002, 0.001);
pub const LOOP_SIGMA_XY_SLIDER: (f64, f64) = (0.01, 0.01);
pub const LOOP_SIGMA_THETA_SLIDER: (f64, f64) = (0.005, 0.005);

/// A numeric attribute: the keys the widgets' attribute parser reads, plus the
/// slider's step. `type` is `"int"` for whole numbers, `"number"` otherwise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Range {
    #[serde(rename = "type")]
    pub kind: &'static str,
    pub min: f64,
    pub max: f64,
    pub default: f64,
    pub step: f64,
}

impl Range {
    fn number(min: f64, max: f64, default: f64, step: f64) -> Self {
        Self {
            kind: "number",
            min,
            max,
            default,
            step,
        }
    }

    /// Whole numbers; the bounds are exact as JavaScript numbers (≤ 2^53 − 1).
    fn int(min: u64, max: u64, default: u64) -> Self {
        Self {
            kind: "int",
            min: min as f64,
            max: max as f64,
            default: default as f64,
            step: 1.0,
        }
    }

    fn seed(default: u64) -> Self {
        Self::int(0, SEED_MAX, default)
    }
}

/// An attribute with a fixed vocabulary (`type` is `"enum"`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Choice {
    #[serde(rename = "type")]
    pub kind: &'static str,
    pub values: Vec<&'static str>,
    pub default: &'static str,
}

impl Choice {
    fn new(values: Vec<&'static str>, default: &'static str) -> Self {
        Self {
            kind: "enum",
            values,
            default,
        }
    }
}

/// An on/off attribute (`type` is `"bool"`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Flag {
    #[serde(rename = "type")]
    pub kind: &'static str,
    pub default: bool,
}

impl Flag {
    fn new(default: bool) -> Self {
        Self {
            kind: "bool",
            default,
        }
    }
}

/// A stop reason's value (as in the summary's `stop_reason`) and its words.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StopWords {
    pub value: &'static str,
    pub words: &'static str,
}

/// The robustness panel: [`explore::Robustness`]'s fields, with the
/// blacklist's rule so that the widget can say why a target was listed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RobustnessLimits {
    pub windows: Flag,
    /// Obstacle inflation, cells.
    pub inflation: Range,
    pub blacklist: Flag,
    pub blacklist_rule: explore::BlacklistRule,
    /// Minimum target distance, metres.
    pub d_min: Range,
    /// Hysteresis margin, bits.
    pub hysteresis: Range,
    /// Centroid splitting's region size, cells (0 = off).
    pub split_cells: Range,
    /// [`explore::Localization::ALL`]: ideal, or SLAM with drift and a pose graph.
    pub localization: Choice,
    /// The graph term's weight `w_G` (SLAM only).
    pub w_g: Range,
    /// The sensor's range, metres.
    pub range: Range,
    /// The sensor's field of view, degrees.
    pub fov: Range,
    /// The sensor's beam count.
    pub beams: Range,
}

/// `<frontier-chaser>`, `<ablation-table>`, `<stopping-curve>`, `<reference-run>`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ChaserLimits {
    pub seed: Range,
    /// [`explore::Policy::ALL`], in the ablation table's row order.
    pub policy: Choice,
    pub w_c: Range,
    /// The stopping curve's floor ε, bits per metre.
    pub epsilon: Range,
    /// The ablation table's seed count.
    pub seeds: Range,
    /// Steps of the reference walk.
    pub reference_steps: Range,
    pub robustness: RobustnessLimits,
    /// Every stop reason, in [`explore::StopReason::ALL`]'s order.
    pub stop_reasons: Vec<StopWords>,
}

/// `<disambiguation-detour>`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DetourLimits {
    pub seed: Range,
    pub policy: Choice,
    /// The corridor: the chapter's, or the two-away one of exercise 7.
    pub layout: Choice,
    /// The detector's flip probability.
    pub noise: Range,
    /// Episodes in one trial batch.
    pub trials: Range,
}

/// `<d-optimality>`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DOptLimits {
    pub seed: Range,
    pub odometry_sigma_xy: Range,
    pub odometry_sigma_theta: Range,
    pub loop_sigma_xy: Range,
    pub loop_sigma_theta: Range,
    /// `"none"` (the decision point), then the two branches.
    pub branch: Choice,
    pub branch_steps: usize,
    /// The chain table's lengths; the last carries the loop closure.
    pub chain_steps: [usize; 3],
    pub apartment_width: f64,
    pub apartment_height: f64,
}

/// What `widgetLimits()` returns: one description per widget.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WidgetLimits {
    pub chaser: ChaserLimits,
    pub detour: DetourLimits,
    pub dopt: DOptLimits,
}

pub fn chaser_limits() -> ChaserLimits {
    ChaserLimits {
        seed: Range::seed(CHASER_DEFAULT_SEED),
        policy: Choice::new(
            explore::Policy::ALL.iter().map(|p| p.as_str()).collect(),
            explore::Policy::Utility.as_str(),
        ),
        w_c: Range::number(W_C_MIN, W_C_MAX, W_C_DEFAULT, W_C_STEP),
        epsilon: Range::number(0.0, EPSILON_SLIDER_MAX, EPSILON_DEFAULT, EPSILON_STEP),
        seeds: Range::int(1, MAX_SEEDS, DEFAULT_SEEDS),
        reference_steps: Range::int(
            1,
            REFERENCE_WALK_MAX_STEPS as u64,
            REFERENCE_STEPS_DEFAULT as u64,
        ),
        robustness: robustness_limits(),
        stop_reasons: explore::StopReason::ALL
            .iter()
            .map(|r| StopWords {
                value: r.as_str(),
                words: r.words(),
            })
            .collect(),
    }
}

fn robustness_limits() -> RobustnessLimits {
    let d = explore::Robustness::default();
    RobustnessLimits {
        windows: Flag::new(d.windows),
        inflation: Range::int(0, INFLATION_MAX as u64, d.inflation as u64),
        blacklist: Flag::new(d.blacklist),
        blacklist_rule: explore::BlacklistRule::default(),
        d_min: Range::number(0.0, D_MIN_MAX, d.d_min_m, D_MIN_STEP),
        hysteresis: Range::number(0.0, HYSTERESIS_MAX, d.hysteresis_bits, HYSTERESIS_STEP),
        split_cells: Range::int(0, SPLIT_CELLS_MAX as u64, d.split_cells as u64),
        localization: Choice::new(
            explore::Localization::ALL
                .iter()
                .map(|l| l.as_str())
                .collect(),
            d.localization.as_str(),
        ),
        w_g: Range::number(
            explore::W_G_MIN,
            explore::W_G_MAX,
            explore::W_G_DEFAULT,
            explore::W_G_STEP,
        ),
        range: Range::number(
            explore::SENSOR_RANGE_MIN,
            explore::SENSOR_RANGE_MAX,
            d.range_m,
            SENSOR_RANGE_STEP,
        ),
        fov: Range::number(
            explore::SENSOR_FOV_DEG_MIN,
            explore::SENSOR_FOV_DEG_MAX,
            d.fov_deg,
            SENSOR_FOV_STEP,
        ),
        beams: Range::int(
            explore::SENSOR_BEAMS_MIN as u64,
            explore::SENSOR_BEAMS_MAX as u64,
            d.beams as u64,
        ),
    }
}

pub fn detour_limits() -> DetourLimits {
    DetourLimits {
        seed: Range::seed(DEFAULT_BASE_SEED),
        policy: Choice::new(
            detour::Policy::ALL.iter().map(|p| p.name()).collect(),
            detour::Policy::EntropyGreedy.name(),
        ),
        layout: Choice::new(
            detour::LayoutName::ALL.iter().map(|l| l.name()).collect(),
            detour::LayoutName::Chapter.name(),
        ),
        noise: Range::number(0.0, MAX_NOISE, DEFAULT_NOISE, NOISE_STEP),
        trials: Range::int(1, MAX_TRIALS as u64, DEFAULT_TRIALS as u64),
    }
}

pub fn dopt_limits() -> DOptLimits {
    let d = ScenarioConfig::default();
    let sigma =
        |(min, step): (f64, f64), max: f64, default: f64| Range::number(min, max, default, step);
    let mut branch = vec!["none"];
    branch.extend([BranchKind::PushOn.name(), BranchKind::CloseLoop.name()]);
    DOptLimits {
        seed: Range::seed(d.seed),
        odometry_sigma_xy: sigma(
            ODOMETRY_SIGMA_XY_SLIDER,
            ODOMETRY_SIGMA_XY_MAX,
            d.odometry.x,
        ),
        odometry_sigma_theta: sigma(
            ODOMETRY_SIGMA_THETA_SLIDER,
            ODOMETRY_SIGMA_THETA_MAX,
            d.odometry.theta,
        ),
        loop_sigma_xy: sigma(LOOP_SIGMA_XY_SLIDER, LOOP_SIGMA_XY_MAX, d.loop_closure.x),
        loop_sigma_theta: sigma(
            LOOP_SIGMA_THETA_SLIDER,
            LOOP_SIGMA_THETA_MAX,
            d.loop_closure.theta,
        ),
        branch: Choice::new(branch, "none"),
        branch_steps: BRANCH_STEPS,
        chain_steps: CHAIN_STEPS,
        apartment_width: APARTMENT_WIDTH,
        apartment_height: APARTMENT_HEIGHT,
    }
}

pub fn widget_limits() -> WidgetLimits {
    WidgetLimits {
        chaser: chaser_limits(),
        detour: detour_limits(),
        dopt: dopt_limits(),
    }
}

#[cfg(test)]
#[path = "limits_tests.rs"]
mod tests;
