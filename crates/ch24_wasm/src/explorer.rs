//! `ExplorationRun`: one Frontier Chaser run in the apartment, for
//! `<frontier-chaser>`.
//!
//! A thin handle over [`ch24_explore::explore::Explorer`]: it parses the
//! widget's inputs, forwards calls and converts results. The map crosses
//! without copying: JS builds a `Float64Array` over wasm memory at
//! [`ExplorationRun::log_odds_ptr`] (and rebuilds it when memory grows).
//! Decisions, traces and summaries cross as plain objects.

use ch24_explore::dopt::FactorKind;
use ch24_explore::explore::Candidate;
use ch24_explore::explore::Policy;
use ch24_explore::explore::{Explorer, Summary};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::convert::{robustness_from_js, seed_from_js, to_js, to_js_error};

/// The wasm module's memory, so that JS can view the map in place.
#[wasm_bindgen(js_name = wasmMemory)]
pub fn wasm_memory() -> JsValue {
    wasm_bindgen::memory()
}

/// Like [`to_js`], but `None` becomes `null` as in the native `--json` rows
/// (serde-wasm-bindgen would otherwise drop it to `undefined`).
fn to_js_nullable<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    let serializer = serde_wasm_bindgen::Serializer::new()
        .serialize_maps_as_objects(true)
        .serialize_missing_as_null(true);
    value.serialize(&serializer).map_err(to_js_error)
}

/// The core's candidate, borrowed; it serialises as the candidate itself (its
/// own type so that the declarations can name the core's, see `core_types`).
#[derive(Serialize)]
#[serde(transparent)]
pub(crate) struct CoreCandidate<'a>(&'a Candidate);

/// A candidate as the widget lists it: the core's fields plus whether it won.
#[derive(Serialize)]
#[cfg_attr(
    all(test, not(target_arch = "wasm32")),
    derive(ts_rs::TS),
    ts(export, rename = "FrontierCandidate")
)]
struct CandidateView<'a> {
    #[serde(flatten)]
    candidate: CoreCandidate<'a>,
    chosen: bool,
}

/// The current decision: the core's, with its candidates marked and its ordinal.
#[derive(Serialize)]
#[cfg_attr(
    all(test, not(target_arch = "wasm32")),
    derive(ts_rs::TS),
    ts(export, rename = "FrontierDecision")
)]
struct DecisionView<'a> {
    candidates: Vec<CandidateView<'a>>,
    chosen: Option<usize>,
    target: Option<[usize; 2]>,
    path: &'a [[usize; 2]],
    best_rate: Option<f64>,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "Option<crate::core_types::StopReason>")
    )]
    stop: Option<&'static str>,
    /// The chapter's `CloseLoop { node }`: the node the chosen candidate revisits.
    close_loop: Option<usize>,
    /// How many decisions the run has made, this one included.
    number: usize,
}

/// The pose graph under the chaser's map (`ExplorationRun.graph()`), in
/// metres, flat for drawing.
#[derive(Serialize)]
#[cfg_attr(
    all(test, not(target_arch = "wasm32")),
    derive(ts_rs::TS),
    ts(export, rename = "ChaserGraph")
)]
struct GraphView {
    /// `[x, y, θ]` of each node's estimate, flat.
    nodes: Vec<f64>,
    /// `[x, y, θ]` of each node's true pose, flat.
    truth: Vec<f64>,
    /// `[from, to, kind]` per factor, flat; kind 0 odometry, 1 loop closure.
    factors: Vec<u32>,
    /// `[x, y]` of the true pose at every scan, flat (the faint true trajectory).
    true_path: Vec<f64>,
    /// The robot's true pose `[x, y, θ]`.
    true_pose: [f64; 3],
}

fn build(seed: f64, policy: &str, w_c: f64, options: JsValue) -> Result<Explorer, JsError> {
    let seed = seed_from_js(seed)?;
    let policy = Policy::parse(policy).map_err(to_js_error)?;
    let robustness = robustness_from_js(options)?;
    let config = robustness.config(policy, w_c).map_err(to_js_error)?;
    Explorer::new(robustness.world(), config, seed).map_err(to_js_error)
}

/// Cells `[x, y]` as a flat `[x0, y0, x1, y1, …]` array.
fn flat_cells(cells: &[[usize; 2]]) -> Vec<u32> {
    cells
        .iter()
        .flat_map(|c| [c[0] as u32, c[1] as u32])
        .collect()
}

#[wasm_bindgen]
pub struct ExplorationRun {
    explorer: Explorer,
}

#[wasm_bindgen]
impl ExplorationRun {
    /// A fresh run: the robot at the corridor midpoint after its first scan.
    /// `options` are the robustness settings, `{ windows, inflation,
    /// blacklist, d_min_m, hysteresis_bits, split_cells }` (any subset;
    /// omitted, the chapter's run). Bad seed, policy, `w_C` or option → an
    /// `Error` with the core's message.
    #[wasm_bindgen(constructor)]
    pub fn new(
        seed: f64,
        policy: &str,
        w_c: f64,
        options: JsValue,
    ) -> Result<ExplorationRun, JsError> {
        Ok(Self {
            explorer: build(seed, policy, w_c, options)?,
        })
    }

    /// Starts over; on bad input the current run is kept.
    pub fn reset(
        &mut self,
        seed: f64,
        policy: &str,
        w_c: f64,
        options: JsValue,
    ) -> Result<(), JsError> {
        self.explorer = build(seed, policy, w_c, options)?;
        Ok(())
    }

    /// Targets the blacklist listed, `[{ target: [x, y], decision, choices,
    /// grew_cells }]` in the order listed (empty when it is off).
    pub fn blacklisted(&self) -> Result<JsValue, JsError> {
        to_js(&self.explorer.blacklisted())
    }

    /// One move (or in-place rescan) and a scan; `false` once stopped.
    pub fn step(&mut self) -> bool {
        self.explorer.step()
    }

    /// Up to `n` steps; returns how many were taken (the widget's fast speeds).
    #[wasm_bindgen(js_name = stepMany)]
    pub fn step_many(&mut self, n: u32) -> u32 {
        let mut taken = 0;
        while taken < n && self.explorer.step() {
            taken += 1;
        }
        taken
    }

    /// Makes a decision from the current map now (and adopts its path).
    pub fn decide(&mut self) -> Result<JsValue, JsError> {
        self.explorer.decide();
        self.last_decision()
    }

    /// Like [`Self::decide`] without building the JS object; returns the
    /// number of candidates (for timing one decision against native).
    #[wasm_bindgen(js_name = decideCount)]
    pub fn decide_count(&mut self) -> usize {
        self.explorer.decide().candidates.len()
    }

    /// The last decision, or `null` before the first one.
    #[wasm_bindgen(js_name = lastDecision)]
    pub fn last_decision(&self) -> Result<JsValue, JsError> {
        let Some(d) = self.explorer.last_decision() else {
            return Ok(JsValue::NULL);
        };
        let view = DecisionView {
            candidates: d
                .candidates
                .iter()
                .enumerate()
                .map(|(k, candidate)| CandidateView {
                    candidate: CoreCandidate(candidate),
                    chosen: d.chosen == Some(k),
                })
                .collect(),
            chosen: d.chosen,
            target: d.target,
            path: &d.path,
            best_rate: d.best_rate,
            stop: d.stop.map(|r| r.as_str()),
            close_loop: d.close_loop,
            number: self.explorer.decisions(),
        };
        to_js_nullable(&view)
    }

    /// Steps to a stop rule; the summary is the native `--json` row.
    #[wasm_bindgen(js_name = runToEnd)]
    pub fn run_to_end(&mut self) -> Result<JsValue, JsError> {
        let summary: Summary = self.explorer.run_to_end();
        to_js_nullable(&summary)
    }

    /// The summary of the run so far.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        to_js_nullable(&self.explorer.summary())
    }

    pub fn digest(&self) -> String {
        self.explorer.digest()
    }

    /// `{ w_g, trajectory_error_m, map_error_cells, ln_d_opt, loop_closures,
    /// nodes }` now, or `null` with ideal localization.
    #[wasm_bindgen(js_name = slamReadouts)]
    pub fn slam_readouts(&self) -> Result<JsValue, JsError> {
        to_js_nullable(&self.explorer.slam_summary())
    }

    /// The pose graph `{ nodes, truth, factors, true_path, true_pose }` (see
    /// the fields' units above), or `null` with ideal localization.
    pub fn graph(&self) -> Result<JsValue, JsError> {
        let Some(s) = self.explorer.slam() else {
            return Ok(JsValue::NULL);
        };
        let g = s.graph();
        let view = GraphView {
            nodes: g
                .nodes()
                .iter()
                .flat_map(|n| n.estimate.to_array())
                .collect(),
            truth: s.node_truth().iter().flat_map(|p| p.to_array()).collect(),
            factors: g
                .factors()
                .iter()
                .flat_map(|f| {
                    [
                        f.from as u32,
                        f.to as u32,
                        u32::from(f.kind == FactorKind::LoopClosure),
                    ]
                })
                .collect(),
            true_path: s.true_path().iter().flat_map(|p| [p.x, p.y]).collect(),
            true_pose: s.truth().to_array(),
        };
        to_js(&view)
    }

    // ---- the map ---------------------------------------------------------

    /// Address of the log odds (`f64`, row-major `y * width + x`) in wasm memory.
    #[wasm_bindgen(js_name = logOddsPtr)]
    pub fn log_odds_ptr(&self) -> *const f64 {
        self.explorer.grid().log_odds().as_ptr()
    }

    #[wasm_bindgen(js_name = cellCount)]
    pub fn cell_count(&self) -> usize {
        self.explorer.grid().len()
    }

    #[wasm_bindgen(getter)]
    pub fn width(&self) -> usize {
        self.explorer.grid().width()
    }

    #[wasm_bindgen(getter)]
    pub fn height(&self) -> usize {
        self.explorer.grid().height()
    }

    /// Cell edge, metres.
    #[wasm_bindgen(getter)]
    pub fn resolution(&self) -> f64 {
        self.explorer.grid().resolution()
    }

    /// The classification thresholds `[free_below, occupied_above]` on p.
    pub fn thresholds(&self) -> Vec<f64> {
        let th = self.explorer.config().thresholds;
        vec![th.free_below, th.occupied_above]
    }

    // ---- the robot -------------------------------------------------------

    /// `{ x, y, heading }` in metres and radians.
    pub fn pose(&self) -> Result<JsValue, JsError> {
        to_js(&self.explorer.pose())
    }

    /// `[x, y]` of the robot's cell.
    #[wasm_bindgen(js_name = robotCell)]
    pub fn robot_cell(&self) -> Vec<u32> {
        flat_cells(&[self.explorer.robot_cell()])
    }

    /// Remaining path, next cell first, flat `[x0, y0, x1, y1, …]`.
    pub fn path(&self) -> Vec<u32> {
        flat_cells(&self.explorer.path())
    }

    // ---- frontiers ---------------------------------------------------------

    /// Cell indices (`y * width + x`) of the last decision's frontier regions.
    #[wasm_bindgen(js_name = frontierCells)]
    pub fn frontier_cells(&self) -> Vec<u32> {
        let w = self.width();
        self.explorer
            .frontiers()
            .iter()
            .flat_map(|f| f.cells.iter().map(move |c| (c[1] * w + c[0]) as u32))
            .collect()
    }

    /// Region of each entry of [`Self::frontier_cells`] (the candidates'
    /// `frontier` field refers to the same numbering).
    #[wasm_bindgen(js_name = frontierRegions)]
    pub fn frontier_regions(&self) -> Vec<u32> {
        self.explorer
            .frontiers()
            .iter()
            .enumerate()
            .flat_map(|(k, f)| std::iter::repeat_n(k as u32, f.cells.len()))
            .collect()
    }

    // ---- trace and state -------------------------------------------------

    /// Trace points from index `start` on (the sparkline appends).
    #[wasm_bindgen(js_name = traceFrom)]
    pub fn trace_from(&self, start: usize) -> Result<JsValue, JsError> {
        let t = self.explorer.trace();
        to_js(&&t[start.min(t.len())..])
    }

    /// The decision log so far: one `DecisionRow` per decision.
    #[wasm_bindgen(js_name = decisionLog)]
    pub fn decision_log(&self) -> Result<JsValue, JsError> {
        to_js(&self.explorer.decision_log())
    }

    /// The decision log as CSV, the bytes `autonomous_explore --csv` prints.
    #[wasm_bindgen(js_name = decisionsCsv)]
    pub fn decisions_csv(&self) -> String {
        ch24_explore::explore::decisions_csv(self.explorer.decision_log())
    }

    #[wasm_bindgen(js_name = traceLength)]
    pub fn trace_length(&self) -> usize {
        self.explorer.trace().len()
    }

    /// `null` while running.
    #[wasm_bindgen(js_name = stopReason)]
    pub fn stop_reason(&self) -> Option<String> {
        self.explorer.stop_reason().map(|r| r.as_str().to_string())
    }

    #[wasm_bindgen(js_name = isDone)]
    pub fn is_done(&self) -> bool {
        self.explorer.is_done()
    }

    #[wasm_bindgen(js_name = distanceM)]
    pub fn distance_m(&self) -> f64 {
        self.explorer.distance_m()
    }

    pub fn steps(&self) -> usize {
        self.explorer.steps()
    }

    pub fn decisions(&self) -> usize {
        self.explorer.decisions()
    }

    #[wasm_bindgen(js_name = stallSteps)]
    pub fn stall_steps(&self) -> usize {
        self.explorer.stall_steps()
    }

    #[wasm_bindgen(js_name = initialEntropyBits)]
    pub fn initial_entropy_bits(&self) -> f64 {
        self.explorer.initial_entropy_bits()
    }

    /// The seed as a JS number (seeds are below 2^53).
    #[wasm_bindgen(getter)]
    pub fn seed(&self) -> f64 {
        self.explorer.seed() as f64
    }

    #[wasm_bindgen(getter)]
    pub fn policy(&self) -> String {
        self.explorer.config().policy.as_str().to_string()
    }

    #[wasm_bindgen(getter, js_name = wC)]
    pub fn w_c(&self) -> f64 {
        self.explorer.config().weights.w_c
    }
}
