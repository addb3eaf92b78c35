//! Bindings for the `<d-optimality>` widget: active SLAM's decision between
//! pushing on and closing the loop (`ch24_explore::dopt`).
//!
//! Conversion only. Every figure comes from the core's `Scenario`, `Branch`,
//! `worked_example`, `read_g2o` and `criteria`; this module reshapes them into
//! plain JavaScript objects with the same field names as the native
//! `d_optimality --json` example, so a page can compare them key for key.

use ch24_explore::dopt::read_g2o;
use ch24_explore::dopt::Pose2;
use ch24_explore::dopt::{criteria, CovarianceEllipse, Criteria};
use ch24_explore::dopt::{
    edge_views, worked_example, Branch, BranchKind, EdgeView, LoopClosure, Scenario,
    ScenarioConfig, APARTMENT_HEIGHT, APARTMENT_WIDTH, BRANCH_STEPS, CHAIN_SEED,
    LOOP_SIGMA_THETA_MAX, LOOP_SIGMA_XY_MAX, ODOMETRY_SIGMA_THETA_MAX, ODOMETRY_SIGMA_XY_MAX,
};
use ch24_explore::dopt::{PoseGraph, Sigmas};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::convert::{seed_from_js, to_js, to_js_error};

/// One node for drawing: where the graph puts it and where it really was.
#[derive(Serialize)]
#[cfg_attr(
    all(test, not(target_arch = "wasm32")),
    derive(ts_rs::TS),
    ts(export, rename = "DOptNode")
)]
struct NodeView {
    #[cfg_attr(all(test, not(target_arch = "wasm32")), ts(type = "number"))]
    id: u64,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::Pose2")
    )]
    estimate: Pose2,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::Pose2")
    )]
    truth: Pose2,
    /// Before optimisation (branches only; at the decision it equals `estimate`).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "Option<crate::core_types::Pose2>", optional)
    )]
    dead_reckoning: Option<Pose2>,
}

/// A graph ready to draw: nodes, edges by kind, 1-σ position ellipses (the
/// gauge's unused).
#[derive(Serialize)]
#[cfg_attr(
    all(test, not(target_arch = "wasm32")),
    derive(ts_rs::TS),
    ts(export, rename = "DOptGraph")
)]
struct GraphView<'a> {
    gauge: usize,
    nodes: Vec<NodeView>,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "Vec<crate::core_types::EdgeView>")
    )]
    edges: Vec<EdgeView>,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "Vec<crate::core_types::CovarianceEllipse>")
    )]
    ellipses: &'a [CovarianceEllipse],
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::Criteria")
    )]
    criteria: Criteria,
    /// RMS position error (m) of `estimate` against `truth`.
    error_m: f64,
}

fn graph_view<'a>(
    graph: &PoseGraph,
    truth: &[Pose2],
    dead_reckoning: Option<&[Pose2]>,
    edges: Vec<EdgeView>,
    ellipses: &'a [CovarianceEllipse],
    criteria: Criteria,
    error_m: f64,
) -> GraphView<'a> {
    let nodes = graph
        .nodes()
        .iter()
        .zip(truth)
        .enumerate()
        .map(|(i, (n, t))| NodeView {
            id: n.id,
            estimate: n.estimate,
            truth: *t,
            dead_reckoning: dead_reckoning.and_then(|d| d.get(i).copied()),
        })
        .collect();
    GraphView {
        gauge: graph.gauge(),
        nodes,
        edges,
        ellipses,
        criteria,
        error_m,
    }
}

/// A branch as the widget previews or takes it: the example's summary fields
/// (flattened, same names), both criteria and the graph to draw.
#[derive(Serialize)]
#[cfg_attr(
    all(test, not(target_arch = "wasm32")),
    derive(ts_rs::TS),
    ts(export, rename = "DOptBranchView")
)]
struct BranchView<'a> {
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::Branch")
    )]
    branch: &'static str,
    delta_log_det: f64,
    d_opt_before: f64,
    d_opt_after: f64,
    a_opt_after: f64,
    e_opt_after: f64,
    error_before_m: f64,
    error_after_m: f64,
    digest: String,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::Criteria")
    )]
    before: Criteria,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::Criteria")
    )]
    after: Criteria,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "Option<crate::core_types::LoopClosure>")
    )]
    loop_closure: Option<LoopClosure>,
    optimizer_iterations: usize,
    graph: GraphView<'a>,
}

fn branch_view(b: &Branch) -> BranchView<'_> {
    let s = b.summary();
    BranchView {
        branch: b.kind.name(),
        delta_log_det: s.delta_log_det,
        d_opt_before: s.d_opt_before,
        d_opt_after: s.d_opt_after,
        a_opt_after: s.a_opt_after,
        e_opt_after: s.e_opt_after,
        error_before_m: s.error_before_m,
        error_after_m: s.error_after_m,
        digest: s.digest,
        before: b.before,
        after: b.after,
        loop_closure: b.loop_closure,
        optimizer_iterations: b.optimizer_iterations,
        graph: graph_view(
            &b.graph,
            &b.truth,
            Some(&b.dead_reckoning),
            b.edges(),
            &b.ellipses,
            b.after,
            b.error_after_m,
        ),
    }
}

fn branch_kind(name: &str) -> Result<BranchKind, JsError> {
    match name {
        "push_on" => Ok(BranchKind::PushOn),
        "close_loop" => Ok(BranchKind::CloseLoop),
        other => Err(JsError::new(&format!(
            "branch must be \"push_on\" or \"close_loop\", got {other:?}"
        ))),
    }
}

/// The scenario at its decision point, with both branches computed.
#[wasm_bindgen(js_name = DOptScenario)]
pub struct DOptScenario {
    scenario: Scenario,
    /// The branch the robot took, if any; previews stay those of the decision.
    taken: Option<BranchKind>,
}

#[wasm_bindgen(js_class = DOptScenario)]
impl DOptScenario {
    /// Runs the scenario. Each σ must be positive and within the core's
    /// slider limits (see `dOptLimits`); the error names the offending one.
    #[wasm_bindgen(constructor)]
    pub fn new(
        seed: f64,
        odometry_sigma_xy: f64,
        odometry_sigma_theta: f64,
        loop_sigma_xy: f64,
        loop_sigma_theta: f64,
    ) -> Result<DOptScenario, JsError> {
        let config = ScenarioConfig {
            seed: seed_from_js(seed)?,
            odometry: Sigmas::new(odometry_sigma_xy, odometry_sigma_xy, odometry_sigma_theta),
            loop_closure: Sigmas::new(loop_sigma_xy, loop_sigma_xy, loop_sigma_theta),
        };
        let scenario = Scenario::run(&config).map_err(to_js_error)?;
        Ok(Self {
            scenario,
            taken: None,
        })
    }

    /// The decision and both branches, one `ScenarioRow` each (what the widget saves).
    pub fn rows(&self) -> Result<JsValue, JsError> {
        to_js(&self.scenario.rows())
    }

    /// The same rows as CSV, the bytes `d_optimality --csv` prints.
    pub fn csv(&self) -> String {
        ch24_explore::dopt::scenario_csv(&self.scenario.rows())
    }

    /// The odometry-only graph at the decision, for drawing.
    pub fn decision(&self) -> Result<JsValue, JsError> {
        let s = &self.scenario;
        to_js(&graph_view(
            &s.decision,
            &s.truth,
            None,
            s.edges(),
            &s.ellipses,
            s.criteria,
            s.error_m,
        ))
    }

    /// What a branch would do, without taking it.
    pub fn preview(&self, branch: &str) -> Result<JsValue, JsError> {
        let kind = branch_kind(branch)?;
        to_js(&branch_view(self.scenario.branch(kind)))
    }

    /// Takes a branch (recorded in `taken`, so a page can ask which one is in force).
    pub fn take(&mut self, branch: &str) -> Result<JsValue, JsError> {
        let kind = branch_kind(branch)?;
        self.taken = Some(kind);
        to_js(&branch_view(self.scenario.branch(kind)))
    }

    /// Returns to the decision point (undoes `take`).
    #[wasm_bindgen(js_name = backToDecision)]
    pub fn back_to_decision(&mut self) {
        self.taken = None;
    }

    /// The branch taken, or `undefined` at the decision.
    #[wasm_bindgen(getter)]
    pub fn taken(&self) -> Option<String> {
        self.taken.map(|k| k.name().to_string())
    }

    /// The scenario object of `d_optimality --json`: seed, both σ and the two
    /// branch summaries.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        let s = &self.scenario;
        to_js(&ScenarioSummary {
            seed: s.config.seed,
            odometry_sigma: s.config.odometry,
            loop_closure_sigma: s.config.loop_closure,
            push_on: s.push_on.summary(),
            close_loop: s.close_loop.summary(),
        })
    }
}

/// The scenario object of `d_optimality --json`.
#[derive(Serialize)]
#[cfg_attr(
    all(test, not(target_arch = "wasm32")),
    derive(ts_rs::TS),
    ts(export, rename = "DOptScenarioSummary")
)]
struct ScenarioSummary {
    #[cfg_attr(all(test, not(target_arch = "wasm32")), ts(type = "number"))]
    seed: u64,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::Sigmas")
    )]
    odometry_sigma: Sigmas,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::Sigmas")
    )]
    loop_closure_sigma: Sigmas,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::BranchSummary")
    )]
    push_on: ch24_explore::dopt::BranchSummary,
    #[cfg_attr(
        all(test, not(target_arch = "wasm32")),
        ts(as = "crate::core_types::BranchSummary")
    )]
    close_loop: ch24_explore::dopt::BranchSummary,
}

#[derive(Serialize)]
struct Limits {
    odometry_sigma_xy_max: f64,
    odometry_sigma_theta_max: f64,
    loop_sigma_xy_max: f64,
    loop_sigma_theta_max: f64,
    apartment_width: f64,
    apartment_height: f64,
    branch_steps: usize,
}

/// The core's slider limits and the apartment's size, so the widget never
/// keeps its own copy of them.
#[wasm_bindgen(js_name = dOptLimits)]
pub fn d_opt_limits() -> Result<JsValue, JsError> {
    to_js(&Limits {
        odometry_sigma_xy_max: ODOMETRY_SIGMA_XY_MAX,
        odometry_sigma_theta_max: ODOMETRY_SIGMA_THETA_MAX,
        loop_sigma_xy_max: LOOP_SIGMA_XY_MAX,
        loop_sigma_theta_max: LOOP_SIGMA_THETA_MAX,
        apartment_width: APARTMENT_WIDTH,
        apartment_height: APARTMENT_HEIGHT,
        branch_steps: BRANCH_STEPS,
    })
}

/// The chapter's chain table and loop-closure check on our seeded chains
/// (`per_edge_log_det`, `chains`, `loop_closure`).
#[wasm_bindgen(js_name = dOptWorkedExample)]
pub fn d_opt_worked_example() -> Result<JsValue, JsError> {
    to_js(&worked_example(CHAIN_SEED).map_err(to_js_error)?)
}

/// The criteria of a g2o graph, gauge = its first vertex, with its vertex and
/// edge counts (`d_optimality --g2o FILE --json`).
#[derive(Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS), ts(export))]
struct G2oCriteria {
    nodes: usize,
    edges: usize,
    log_det: f64,
    d_opt: f64,
    a_opt: f64,
    e_opt: f64,
}

/// Criteria of a user's g2o file, gauge = its first vertex, linearised at its
/// vertex estimates: the fields of `d_optimality --g2o FILE --json`. A bad file
/// is a `JsError` naming the line (or the node, for a disconnected graph).
#[wasm_bindgen(js_name = g2oCriteria)]
pub fn g2o_criteria(text: &str) -> Result<JsValue, JsError> {
    let graph = read_g2o(text).map_err(to_js_error)?;
    let c = criteria(&graph).map_err(to_js_error)?;
    to_js(&G2oCriteria {
        nodes: graph.node_count(),
        edges: graph.factors().len(),
        log_det: c.log_det,
        d_opt: c.d_opt,
        a_opt: c.a_opt,
        e_opt: c.e_opt,
    })
}

/// A user's g2o graph for drawing: each vertex's estimate, in file order, and each
/// edge by kind.
#[derive(Serialize)]
struct G2oGraph {
    nodes: Vec<Pose2>,
    edges: Vec<EdgeView>,
}

/// Reads a g2o file for drawing. Reading is linear in the file, so the page draws
/// at once and leaves [`g2o_criteria`], which factors Ω, to a worker. A bad line
/// is a `JsError` naming it, as there.
#[wasm_bindgen(js_name = g2oGraph)]
pub fn g2o_graph(text: &str) -> Result<JsValue, JsError> {
    let graph = read_g2o(text).map_err(to_js_error)?;
    to_js(&G2oGraph {
        nodes: graph.estimates(),
        edges: edge_views(&graph),
    })
}
