//! What an episode depends on: the prices of the utility, the detector noise and the
//! corridor (`DetourConfig`, checked by its `validate`), and the `Model` the scorer reads.

use crate::detour::detector::DoorDetector;
use crate::detour::errors::DetourError;
use crate::detour::pomcp::PomcpParams;
use crate::detour::{Belief, Corridor, CorridorLayout, LayoutName, MotionKernel};
use serde::Serialize;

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
    /// The lookahead policy's budget ([`crate::detour::Policy::Pomcp`]).
    pub pomcp: PomcpParams,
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
            pomcp: PomcpParams::default(),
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

    /// A named layout at a given noise, every other setting at its default.
    pub fn with_layout(layout: LayoutName, noise: f64) -> Self {
        Self {
            noise,
            layout: layout.layout(),
            ..Self::default()
        }
    }

    pub fn validate(&self) -> Result<(), DetourError> {
        DoorDetector::new(self.noise)?;
        self.pomcp.validate()?;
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
