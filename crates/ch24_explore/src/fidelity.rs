//! Fidelity: every run-dependent figure the chapter prints beside a widget,
//! recomputed by the engine the widget runs, with the chapter's value and
//! its tolerance.
//!
//! Each [`Figure`] is one number (a count, metres, bits, a percentage, or 1/0
//! for a sentence that holds or not) and the closed band `[low, high]` the
//! chapter's value allows. The figures come from the same calls the widgets
//! make: the ablation's runs and [`aggregate`], the stopping curve, the
//! utility policy's decisions, [`run_trials`] and [`Scenario::run`].
//!
//! [`Model`] gathers the model's inputs (the floorplan, the explorer's
//! configuration, the detour's configuration, the D-optimality scenario's
//! noise); [`Model::default`] is the engine's defaults, so
//! [`figures`]`(&Model::default())` is what the page shows. The calibration
//! sweep (`examples/calibrate.rs`) varies a `Model` and scores it.

use serde::Serialize;

use crate::ablation::{aggregate, AblationRow, AblationRun};
use crate::active_localization::{
    run_trials, start_candidates, CandidateKind, DetourConfig, Policy as DetourPolicy,
    DEFAULT_BASE_SEED,
};
use crate::active_slam::{Scenario, ScenarioConfig};
use crate::explorer::{Config, Explorer, StopReason};
use crate::policy::Policy;
use crate::stopping::StoppingCurve;
use crate::world::World;

/// Seeds of the ablation and the crossover (the chapter's "ten seeded runs").
pub const SEEDS: u64 = 10;
/// The widget's default cost weight.
pub const W_C: f64 = 0.35;
/// The stopping-curve widget's default seed.
pub const STOPPING_SEED: u64 = 1;
/// Trials of the detour batch (the chapter's "two hundred seeded trials").
pub const DETOUR_TRIALS: usize = 200;
/// The `w_C` grid on which the crossover is read.
pub const CROSSOVER_STEP: f64 = 0.05;
/// Doorway width in cells (0.9 m at 0.15 m).
pub const DOORWAY_CELLS: usize = 6;

/// One figure: the chapter's value, ours, and the band ours must fall in.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Figure {
    pub figure: String,
    pub chapter: f64,
    pub ours: f64,
    pub low: f64,
    pub high: f64,
    pub holds: bool,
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
        }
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
        Self::new(figure, 1.0, if holds { 1.0 } else { 0.0 }, 1.0, 1.0)
    }

    /// The figure as a row of the README's fidelity table.
    pub fn markdown_row(&self) -> String {
        format!(
            "| {} | {} | {} | {} – {} | {} |",
            self.figure,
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
}

impl Default for Model {
    /// The engine's defaults: what the examples and widgets run.
    fn default() -> Self {
        Self {
            world: World::apartment(),
            explore: Config::new(Policy::Utility),
            detour: DetourConfig::default(),
            scenario: ScenarioConfig::default(),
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

/// A run of the ablation, and whether frontiers were left on the map.
struct Run {
    run: AblationRun,
    frontiers_left: bool,
}

fn run(model: &Model, policy: Policy, seed: u64, w_c: f64) -> Result<Run, String> {
    let mut e = Explorer::new(model.world.clone(), model.config(policy, w_c), seed)?;
    let summary = e.run_to_end();
    Ok(Run {
        run: AblationRun {
            summary,
            stall_steps: e.stall_steps(),
            steps: e.steps(),
        },
        frontiers_left: !e.current_frontiers().is_empty(),
    })
}

/// Share of the utility policy's decisions (with more than one candidate)
/// whose choice is the least-cost candidate, over seeds `1..=seeds`.
pub fn cheapest_share(model: &Model, w_c: f64, seeds: u64) -> Result<f64, String> {
    let (mut agree, mut total) = (0usize, 0usize);
    for seed in 1..=seeds {
        let mut e = Explorer::new(
            model.world.clone(),
            model.config(Policy::Utility, w_c),
            seed,
        )?;
        let mut seen = 0;
        while e.step() {
            if e.decisions() == seen {
                continue;
            }
            seen = e.decisions();
            let Some(d) = e.last_decision() else { continue };
            if d.candidates.len() < 2 || d.chosen.is_none() {
                continue;
            }
            total += 1;
            let cheapest = d
                .candidates
                .iter()
                .min_by(|a, b| a.cost_m.total_cmp(&b.cost_m))
                .expect("two candidates or more");
            if cheapest.target == d.candidates[0].target {
                agree += 1;
            }
        }
    }
    Ok(agree as f64 / total.max(1) as f64)
}

/// The first `w_C` of the grid `0, step, 2·step, …, 2` at which the share of
/// cheapest choices reaches ½ (`None`: not below 2).
pub fn crossover(model: &Model, seeds: u64, step: f64) -> Result<Option<f64>, String> {
    let n = libm::round(2.0 / step) as usize;
    for k in 0..=n {
        let w_c = k as f64 * step;
        if cheapest_share(model, w_c, seeds)? >= 0.5 {
            return Ok(Some(w_c));
        }
    }
    Ok(None)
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

/// The chapter's ablation table, seeds 1–10 at w_C = 0.35:
/// (runs reaching 4000 b, median distance to 4000 b, total distance, final
/// H(m), cells resolved %, bits per metre).
const CHAPTER_TABLE: [(Policy, [f64; 6]); 3] = [
    (Policy::Lawnmower, [10.0, 46.0, 92.6, 586.0, 96.0, 45.5]),
    (Policy::Nearest, [2.0, 75.2, 42.5, 1722.0, 72.7, 83.2]),
    (Policy::Utility, [9.0, 33.6, 71.3, 370.0, 94.9, 76.8]),
];

/// Tolerances per policy: (runs ±, median ×, total ×, H ×, cells ± points, b/m ×).
const TOLERANCES: [[f64; 6]; 3] = [
    [0.0, 0.10, 0.10, 0.20, 2.0, 0.10],
    [1.0, 0.20, 0.15, 0.15, 5.0, 0.15],
    [1.0, 0.10, 0.10, 0.20, 2.0, 0.10],
];

fn ablation_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let mut rows: Vec<AblationRow> = Vec::new();
    let mut nearest_failures = (0usize, 0usize);
    for (i, (policy, chapter)) in CHAPTER_TABLE.iter().enumerate() {
        let mut runs = Vec::new();
        for seed in 1..=SEEDS {
            let r = run(model, *policy, seed, W_C)?;
            if *policy == Policy::Nearest && !r.run.summary.reached_target {
                nearest_failures.0 += 1;
                nearest_failures.1 += usize::from(r.frontiers_left);
            }
            runs.push(r.run);
        }
        let row = aggregate(*policy, &runs);
        let t = TOLERANCES[i];
        let p = policy.as_str();
        f.push(Figure::abs(
            format!("{p}: runs reaching 4000 b"),
            chapter[0],
            row.reached as f64,
            t[0],
        ));
        f.push(Figure::rel(
            format!("{p}: median distance to 4000 b (m)"),
            chapter[1],
            row.median_distance_to_target_m.unwrap_or(f64::NAN),
            t[1],
        ));
        f.push(Figure::rel(
            format!("{p}: total distance (m)"),
            chapter[2],
            row.mean_total_distance_m,
            t[2],
        ));
        f.push(Figure::rel(
            format!("{p}: final H(m) (b)"),
            chapter[3],
            row.mean_final_entropy_bits,
            t[3],
        ));
        f.push(Figure::abs(
            format!("{p}: cells resolved (%)"),
            chapter[4],
            100.0 * row.mean_cells_resolved,
            t[4],
        ));
        f.push(Figure::rel(
            format!("{p}: bits per metre"),
            chapter[5],
            row.mean_bits_per_metre,
            t[5],
        ));
        rows.push(row);
    }
    let (lawn, near, util) = (&rows[0], &rows[1], &rows[2]);
    let less = match (
        lawn.median_distance_to_target_m,
        util.median_distance_to_target_m,
    ) {
        (Some(l), Some(u)) if l > 0.0 => 100.0 * (1.0 - u / l),
        _ => f64::NAN,
    };
    f.push(Figure::new(
        "utility's median to 4000 b below the lawnmower's (%)",
        27.0,
        less,
        22.0,
        32.0,
    ));
    f.push(Figure::claim(
        "bits per metre: nearest > utility > lawnmower",
        near.mean_bits_per_metre > util.mean_bits_per_metre
            && util.mean_bits_per_metre > lawn.mean_bits_per_metre,
    ));
    f.push(Figure::claim(
        "utility ends with the lowest final H(m)",
        util.mean_final_entropy_bits < lawn.mean_final_entropy_bits
            && util.mean_final_entropy_bits < near.mean_final_entropy_bits,
    ));
    f.push(Figure::claim(
        "most of nearest's failing runs end with frontiers on the map",
        2 * nearest_failures.1 > nearest_failures.0,
    ));
    Ok(())
}

fn crossover_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let low = cheapest_share(model, 0.7, SEEDS)?;
    let high = cheapest_share(model, 1.1, SEEDS)?;
    f.push(Figure::new(
        "share of cheapest choices at w_C = 0.7 (%)",
        50.0,
        100.0 * low,
        0.0,
        50.0,
    ));
    f.push(Figure::new(
        "share of cheapest choices at w_C = 1.1 (%)",
        75.0,
        100.0 * high,
        75.0,
        100.0,
    ));
    let w = crossover(model, SEEDS, CROSSOVER_STEP)?;
    f.push(Figure::new(
        "w_C at which the share crosses 1/2",
        0.9,
        w.unwrap_or(f64::INFINITY),
        0.8,
        1.0,
    ));
    Ok(())
}

fn stopping_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let config = model.config(Policy::Utility, W_C).with_epsilon(0.0);
    let curve = StoppingCurve::from_config(&model.world, config, STOPPING_SEED)?;
    let (at15, at4) = (curve.stop_at(15.0)?, curve.stop_at(4.0)?);
    let rest = at4.remaining_m;
    // (figure, chapter, ours, low, high); "57 m ± 15 %" for the rest of the run.
    let rows = [
        ("ε = 15: stops after (m)", 15.0, at15.distance_m, 12.0, 18.0),
        ("ε = 15: holds (%)", 50.0, 100.0 * at15.share, 40.0, 60.0),
        ("ε = 4: stops after (m)", 42.0, at4.distance_m, 36.0, 48.0),
        ("ε = 4: holds (%)", 93.0, 100.0 * at4.share, 90.0, 96.0),
        (
            "ε = 4: the rest of the run (m)",
            57.0,
            rest,
            57.0 * 0.85,
            57.0 * 1.15,
        ),
        (
            "ε = 4: the rest buys (%)",
            7.0,
            100.0 * at4.remaining_share,
            4.0,
            10.0,
        ),
    ];
    f.extend(rows.map(|(n, c, o, l, h)| Figure::new(n, c, o, l, h)));
    Ok(())
}

/// Inflation that just closes a doorway: half its width, rounded up.
fn closing_inflation() -> usize {
    DOORWAY_CELLS.div_ceil(2)
}

fn completeness_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let mut config = model.config(Policy::Utility, W_C);
    config.inflation = closing_inflation();
    let mut e = Explorer::new(model.world.clone(), config, STOPPING_SEED)?;
    let s = e.run_to_end();
    f.push(Figure::new(
        "doorways closed by inflation: completion reported at (% of cells)",
        60.0,
        100.0 * s.cells_resolved,
        50.0,
        70.0,
    ));
    f.push(Figure::claim(
        "doorways closed by inflation: the run reports completion",
        s.stop_reason == StopReason::NoFrontiers,
    ));
    Ok(())
}

fn detour_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let e = |e: crate::active_localization::DetourError| e.to_string();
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

fn d_opt_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let s = Scenario::run(&model.scenario).map_err(|e| e.to_string())?;
    let (push, close) = (&s.push_on, &s.close_loop);
    let (a, b) = (push.after.log_det, close.after.log_det);
    // (figure, chapter, ours, tolerance, relative?)
    let rows = [
        (
            "push on: Δ log det (nats)",
            646.0,
            push.delta_log_det,
            0.03,
            true,
        ),
        (
            "push on: Dopt moves by",
            0.0,
            push.after.d_opt - push.before.d_opt,
            0.5,
            false,
        ),
        (
            "close the loop: Δ log det (nats)",
            659.0,
            close.delta_log_det,
            0.03,
            true,
        ),
        (
            "Dopt at the decision",
            1314.0,
            close.before.d_opt,
            0.02,
            true,
        ),
        (
            "close the loop: Dopt after",
            1423.0,
            close.after.d_opt,
            0.02,
            true,
        ),
        (
            "close the loop: error before (m)",
            0.84,
            close.error_before_m,
            0.05,
            false,
        ),
        (
            "close the loop: error after (m)",
            0.34,
            close.error_after_m,
            0.05,
            false,
        ),
    ];
    f.extend(rows.map(|(n, c, o, t, rel)| {
        if rel {
            Figure::rel(n, c, o, t)
        } else {
            Figure::abs(n, c, o, t)
        }
    }));
    f.push(Figure::new(
        "log det after the branches differ by (%)",
        2.0,
        100.0 * (a - b).abs() / a.abs().max(b.abs()),
        0.0,
        2.0,
    ));
    Ok(())
}
