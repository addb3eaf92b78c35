//! Fidelity: every run-dependent figure the chapter prints beside a widget,
//! recomputed by the engine the widget runs, with the chapter's value and
//! its tolerance.
//!
//! Each [`Figure`] is one number (a count, metres, bits, a percentage, or 1/0
//! for a sentence that holds or not) and the closed band `[low, high]` the
//! chapter's value allows. The figures come from the same calls the widgets
//! make: the ablation's runs and [`aggregate`](crate::explore::aggregate), the stopping curve, the
//! utility policy's decisions, [`run_trials`](crate::detour::run_trials) and [`Scenario::run`](crate::dopt::Scenario::run).
//!
//! [`Model`] gathers the model's inputs (the floorplan, the explorer's
//! configuration, the detour's configuration, the D-optimality scenario's
//! noise); [`Model::default`] is the engine's defaults, so
//! [`figures`]`(&Model::default())` is what the page shows. The calibration
//! sweep (`examples/calibrate.rs`) varies a `Model` and scores it.

use serde::Serialize;

use crate::detour::DetourConfig;
use crate::dopt::ScenarioConfig;
use crate::explore::{Config, Policy, World};

mod detour;
mod dopt;
mod explore;

use self::detour::detour_figures;
use self::dopt::d_opt_figures;
use self::explore::{ablation_figures, completeness_figures, crossover_figures, stopping_figures};
pub use self::explore::{cheapest_share, crossover};

/// Seeds of the ablation and the crossover (the chapter's "ten seeded runs").
pub const SEEDS: std::ops::RangeInclusive<u64> = 1..=10;
/// The seeds the calibration never sees: the adopted model's rows on them
/// show it is not fitted to [`SEEDS`].
pub const HELD_OUT_SEEDS: std::ops::RangeInclusive<u64> = 11..=30;
/// The widget's default cost weight.
pub const W_C: f64 = 0.35;
/// The stopping-curve widget's default seed.
pub const STOPPING_SEED: u64 = 1;
/// Trials of the detour batch (the chapter's "two hundred seeded trials").
pub const DETOUR_TRIALS: usize = 200;
/// The `w_C` grid on which the crossover is read.
pub const CROSSOVER_STEP: f64 = 0.05;
/// The band of "push `w_C` above about 0.9": where on that grid the share of
/// cheapest choices must first reach ½.
pub const CROSSOVER_BAND: (f64, f64) = (0.8, 1.0);
/// Doorway width in cells (0.9 m at 0.15 m).
pub const DOORWAY_CELLS: usize = 6;

/// The fidelity table's header and rule, above [`Figure::markdown_row`]'s rows.
pub const MARKDOWN_HEADER: &str =
    "| figure | kind | chapter | ours | band | holds |\n| --- | --- | --- | --- | --- | --- |";

/// One figure: the chapter's value, ours, and the band ours must fall in.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Figure {
    pub figure: String,
    pub chapter: f64,
    pub ours: f64,
    pub low: f64,
    pub high: f64,
    pub holds: bool,
    /// One of the chapter's sentences (a count, an order or a claim the text
    /// states in words): the calibration weighs these first.
    pub sentence: bool,
}

impl Figure {
    fn new(figure: impl Into<String>, chapter: f64, ours: f64, low: f64, high: f64) -> Self {
        Self {
            figure: figure.into(),
            chapter,
            ours,
            low,
            high,
            holds: ours.is_finite() && low <= ours && ours <= high,
            sentence: false,
        }
    }

    /// Marks the figure as one of the chapter's sentences.
    fn sentence(mut self) -> Self {
        self.sentence = true;
        self
    }

    /// `chapter ± rel` (a fraction of the chapter's value).
    fn rel(figure: impl Into<String>, chapter: f64, ours: f64, rel: f64) -> Self {
        let d = chapter * rel;
        Self::new(figure, chapter, ours, chapter - d, chapter + d)
    }

    /// `chapter ± abs`.
    fn abs(figure: impl Into<String>, chapter: f64, ours: f64, abs: f64) -> Self {
        Self::new(figure, chapter, ours, chapter - abs, chapter + abs)
    }

    /// A sentence of the chapter: 1 when it holds of our runs, 0 when not.
    fn claim(figure: impl Into<String>, holds: bool) -> Self {
        Self::new(figure, 1.0, if holds { 1.0 } else { 0.0 }, 1.0, 1.0).sentence()
    }

    /// The figure as a row of the fidelity table (`docs/fidelity.md`; the
    /// header is [`MARKDOWN_HEADER`]).
    pub fn markdown_row(&self) -> String {
        format!(
            "| {} | {} | {} | {} | {} – {} | {} |",
            self.figure,
            if self.sentence { "sentence" } else { "number" },
            number(self.chapter),
            number(self.ours),
            number(self.low),
            number(self.high),
            if self.holds { "yes" } else { "**no**" }
        )
    }

    /// How far outside its band the figure is, in band widths (0 when it holds).
    pub fn miss(&self) -> f64 {
        if self.holds {
            return 0.0;
        }
        let width = (self.high - self.low)
            .max(1e-9 * self.chapter.abs())
            .max(1e-9);
        if !self.ours.is_finite() {
            return 10.0;
        }
        let out = if self.ours < self.low {
            self.low - self.ours
        } else {
            self.ours - self.high
        };
        (out / width).min(10.0)
    }
}

/// A figure's number as the table prints it: whole numbers bare, small
/// fractions to three decimals, the rest to one.
pub fn number(x: f64) -> String {
    if !x.is_finite() {
        format!("{x}")
    } else if x.fract() == 0.0 {
        format!("{x:.0}")
    } else if x.abs() < 10.0 {
        format!("{x:.3}")
    } else {
        format!("{x:.1}")
    }
}

/// The model's inputs, everything the figures depend on besides the seeds.
#[derive(Clone, Debug)]
pub struct Model {
    pub world: World,
    /// The explorer's configuration; policy, `w_I` and `w_C` are set per run.
    pub explore: Config,
    pub detour: DetourConfig,
    pub scenario: ScenarioConfig,
    /// The seeds of the ablation and the crossover ([`SEEDS`] by default).
    pub seeds: std::ops::RangeInclusive<u64>,
}

impl Default for Model {
    /// The engine's defaults: what the examples and widgets run.
    fn default() -> Self {
        Self {
            world: World::apartment(),
            explore: Config::new(Policy::Utility),
            detour: DetourConfig::default(),
            scenario: ScenarioConfig::default(),
            seeds: SEEDS,
        }
    }
}

impl Model {
    /// The configuration of one run: [`Config::new`]`(policy).with_w_c(w_c)`
    /// for the default model.
    pub fn config(&self, policy: Policy, w_c: f64) -> Config {
        let mut c = self.explore.clone();
        c.policy = policy;
        c.weights.w_i = policy.w_i();
        c.weights.w_c = w_c;
        c
    }
}

/// Which groups of figures to compute (the sweep skips the slow ones).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Groups {
    pub ablation: bool,
    pub crossover: bool,
    pub stopping: bool,
    pub completeness: bool,
    pub detour: bool,
    pub d_opt: bool,
}

impl Groups {
    pub const ALL: Groups = Groups {
        ablation: true,
        crossover: true,
        stopping: true,
        completeness: true,
        detour: true,
        d_opt: true,
    };
}

/// Every figure, in the order the fidelity table lists them.
pub fn figures(model: &Model) -> Result<Vec<Figure>, String> {
    figures_of(model, Groups::ALL)
}

/// The figures of some groups.
pub fn figures_of(model: &Model, groups: Groups) -> Result<Vec<Figure>, String> {
    type Part = fn(&Model, &mut Vec<Figure>) -> Result<(), String>;
    let parts: [(bool, Part); 6] = [
        (groups.ablation, ablation_figures),
        (groups.crossover, crossover_figures),
        (groups.stopping, stopping_figures),
        (groups.completeness, completeness_figures),
        (groups.detour, detour_figures),
        (groups.d_opt, d_opt_figures),
    ];
    let mut f = Vec::new();
    for (on, part) in parts {
        if on {
            part(model, &mut f)?;
        }
    }
    Ok(f)
}
