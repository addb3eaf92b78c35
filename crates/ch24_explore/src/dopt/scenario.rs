//! Active SLAM's decision: push on, or go back and close the loop.
//!
//! A robot has driven an odometry-only (tree-shaped) trajectory through a
//! 12 m × 9 m apartment — from room A along the south wall through B and C,
//! then north into D — and stands at the door of room E. Two branches of the
//! same number of odometry steps are on offer:
//!
//! * **push on** into room E: more odometry factors, nothing else;
//! * **close the loop**: drive back down through C towards B and add one
//!   loop-closure factor against the early node the robot passed there.
//!
//! For each branch the scenario reports how log det Ω and the three criteria
//! move and what the trajectory error does once the graph is optimised. The
//! tree identity predicts the first: pushing on leaves Dopt where it was (every
//! odometry factor has the same Ω_e), while the closure raises it — and only
//! the closure pulls the dead-reckoning drift back.
//!
//! Everything is seeded: one [`SeededRng`] stream drawn in a fixed order
//! (decision path, push-on branch, close-loop branch, closure), so moving a
//! noise slider rescales the same standard-normal draws instead of new ones.

use serde::{Deserialize, Serialize};

use crate::digest::Digest;
use crate::dopt::Pose2;
use crate::dopt::{
    covariance_ellipses, criteria, loop_closure_increment, CovarianceEllipse, Criteria,
};
use crate::dopt::{noisy_measurement, FactorKind, GraphError, PoseGraph, Sigmas};
use crate::dopt::{optimize, rms_position_error, GaussNewton};
use crate::rng::SeededRng;
use crate::table::Csv;

use super::trajectory::{continue_from, drive, drive_from, resample, steps_for};

/// Slider limits the core accepts (the widget should use the same).
pub const ODOMETRY_SIGMA_XY_MAX: f64 = 0.5;
pub const ODOMETRY_SIGMA_THETA_MAX: f64 = 0.2;
pub const LOOP_SIGMA_XY_MAX: f64 = 1.0;
pub const LOOP_SIGMA_THETA_MAX: f64 = 0.5;

/// Apartment footprint, metres.
pub const APARTMENT_WIDTH: f64 = 12.0;
pub const APARTMENT_HEIGHT: f64 = 9.0;

/// Distance the robot covers per odometry step on the way to the decision:
/// 0.65 m makes the 14.5 m route 22 steps (23 nodes), the size of graph the
/// chapter's close-the-loop figures imply.
pub(super) const STEP_M: f64 = 0.65;
/// Odometry steps in each branch (the same for both, so raw log det mostly
/// counts them and only the normalised criterion tells the branches apart):
/// the chapter's 646 nats of pushing on are 30 factors of 21.54 nats.
pub const BRANCH_STEPS: usize = 30;

/// A → B → C along the south wall, then north into D, to the door of E.
const DECISION_PATH: [(f64, f64); 4] = [(1.0, 1.5), (6.0, 1.5), (10.5, 1.5), (10.5, 6.5)];
/// Into room E (x 4–8 m, y 4.5–9 m) and around it.
const PUSH_ON_PATH: [(f64, f64); 4] = [(10.5, 6.5), (7.2, 6.5), (6.0, 7.8), (4.8, 6.2)];
/// Back south through D and C, then west through B to the edge of room A.
const CLOSE_LOOP_PATH: [(f64, f64); 3] = [(10.5, 6.5), (10.5, 1.5), (2.5, 1.5)];

/// The scenario's inputs: a seed and the two noise sliders.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ScenarioConfig {
    pub seed: u64,
    /// Per-step odometry noise.
    pub odometry: Sigmas,
    /// Noise of the loop-closure measurement (a scan match against the old node).
    pub loop_closure: Sigmas,
}

impl Default for ScenarioConfig {
    fn default() -> Self {
        Self {
            seed: 24,
            // σx²σy²σθ² gives 21.54 nats per factor (the chapter's Dopt of 1314);
            // heading noise is the larger share, as it is for a wheeled base.
            odometry: Sigmas::new(0.029, 0.029, 0.025),
            loop_closure: Sigmas::new(0.05, 0.05, 0.02),
        }
    }
}

fn check_range(name: &'static str, value: f64, max: f64) -> Result<(), GraphError> {
    if value.is_finite() && value > 0.0 && value <= max {
        Ok(())
    } else {
        Err(GraphError::InvalidSigma { name, value })
    }
}

impl ScenarioConfig {
    /// Every σ must be finite, positive and within the slider's range.
    pub fn validate(&self) -> Result<(), GraphError> {
        let (o, l) = (&self.odometry, &self.loop_closure);
        check_range("odometry.sigma_x", o.x, ODOMETRY_SIGMA_XY_MAX)?;
        check_range("odometry.sigma_y", o.y, ODOMETRY_SIGMA_XY_MAX)?;
        check_range("odometry.sigma_theta", o.theta, ODOMETRY_SIGMA_THETA_MAX)?;
        check_range("loop_closure.sigma_x", l.x, LOOP_SIGMA_XY_MAX)?;
        check_range("loop_closure.sigma_y", l.y, LOOP_SIGMA_XY_MAX)?;
        check_range("loop_closure.sigma_theta", l.theta, LOOP_SIGMA_THETA_MAX)
    }
}

/// Which way the robot goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(test, derive(ts_rs::TS), ts(export, rename = "Branch"))]
pub enum BranchKind {
    PushOn,
    CloseLoop,
}

impl BranchKind {
    pub fn name(self) -> &'static str {
        match self {
            Self::PushOn => "push_on",
            Self::CloseLoop => "close_loop",
        }
    }
}

/// An edge for drawing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct EdgeView {
    pub from: usize,
    pub to: usize,
    pub kind: FactorKind,
}

/// The loop-closure factor a branch added, and what the determinant lemma
/// predicted for it before it was added.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct LoopClosure {
    pub from: usize,
    pub to: usize,
    /// log det(I + Ω_c A_c Ω⁻¹ A_cᵀ) on the branch's odometry-only graph.
    pub predicted_increment: f64,
}

/// The figures the example's JSON and the widget's bars show for one branch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct BranchSummary {
    pub delta_log_det: f64,
    pub d_opt_before: f64,
    pub d_opt_after: f64,
    pub a_opt_after: f64,
    pub e_opt_after: f64,
    pub error_before_m: f64,
    pub error_after_m: f64,
    pub digest: String,
}

/// One branch, taken: the graph it leads to, optimised, and its figures.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Branch {
    pub kind: BranchKind,
    /// The branch's graph, with the optimised estimates.
    pub graph: PoseGraph,
    pub truth: Vec<Pose2>,
    /// Estimates before optimisation (dead reckoning through the branch).
    pub dead_reckoning: Vec<Pose2>,
    pub loop_closure: Option<LoopClosure>,
    /// Criteria at the decision point (the same for both branches).
    pub before: Criteria,
    /// Criteria of the branch's graph, linearised at its optimised estimates.
    pub after: Criteria,
    pub delta_log_det: f64,
    /// RMS position error (m) of the dead-reckoned estimates.
    pub error_before_m: f64,
    /// RMS position error (m) after Gauss–Newton.
    pub error_after_m: f64,
    pub optimizer_iterations: usize,
    /// 1-σ position ellipses of the branch's optimised graph, per node.
    pub ellipses: Vec<CovarianceEllipse>,
    pub digest: String,
}

impl Branch {
    pub fn estimates(&self) -> Vec<Pose2> {
        self.graph.estimates()
    }

    pub fn edges(&self) -> Vec<EdgeView> {
        edge_views(&self.graph)
    }

    pub fn summary(&self) -> BranchSummary {
        BranchSummary {
            delta_log_det: self.delta_log_det,
            d_opt_before: self.before.d_opt,
            d_opt_after: self.after.d_opt,
            a_opt_after: self.after.a_opt,
            e_opt_after: self.after.e_opt,
            error_before_m: self.error_before_m,
            error_after_m: self.error_after_m,
            digest: self.digest.clone(),
        }
    }
}

/// The decision point and both branches, ready to preview or take.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    pub config: ScenarioConfig,
    /// The odometry-only graph at the decision (dead-reckoned estimates).
    pub decision: PoseGraph,
    pub truth: Vec<Pose2>,
    pub criteria: Criteria,
    /// RMS position error (m) at the decision.
    pub error_m: f64,
    /// 1-σ position ellipses at the decision, per node.
    pub ellipses: Vec<CovarianceEllipse>,
    pub push_on: Branch,
    pub close_loop: Branch,
}

pub fn edge_views(graph: &PoseGraph) -> Vec<EdgeView> {
    graph
        .factors()
        .iter()
        .map(|f| EdgeView {
            from: f.from,
            to: f.to,
            kind: f.kind,
        })
        .collect()
}

impl Scenario {
    /// Runs the decision path and both branches for `config`.
    pub fn run(config: &ScenarioConfig) -> Result<Self, GraphError> {
        config.validate()?;
        let odo = config.odometry.information()?;
        let mut rng = SeededRng::new(config.seed);
        let truth = resample(&DECISION_PATH, steps_for(&DECISION_PATH));
        let mut decision = PoseGraph::new(truth[0]);
        drive(&mut decision, &truth, &config.odometry, &odo, &mut rng)?;
        let criteria = criteria(&decision)?;
        let error_m = rms_position_error(&decision.estimates(), &truth)?;
        let ellipses = covariance_ellipses(&decision)?;
        let start = DecisionState {
            graph: &decision,
            truth: &truth,
            criteria,
        };
        let push_on = start.branch(BranchKind::PushOn, config, &mut rng)?;
        let close_loop = start.branch(BranchKind::CloseLoop, config, &mut rng)?;
        Ok(Self {
            config: *config,
            decision,
            truth,
            criteria,
            error_m,
            ellipses,
            push_on,
            close_loop,
        })
    }

    /// Preview a branch without committing to it.
    pub fn branch(&self, kind: BranchKind) -> &Branch {
        match kind {
            BranchKind::PushOn => &self.push_on,
            BranchKind::CloseLoop => &self.close_loop,
        }
    }

    /// Take a branch: its graph becomes the robot's.
    pub fn take(self, kind: BranchKind) -> Branch {
        match kind {
            BranchKind::PushOn => self.push_on,
            BranchKind::CloseLoop => self.close_loop,
        }
    }

    pub fn estimates(&self) -> Vec<Pose2> {
        self.decision.estimates()
    }

    pub fn edges(&self) -> Vec<EdgeView> {
        edge_views(&self.decision)
    }
}

struct DecisionState<'a> {
    graph: &'a PoseGraph,
    truth: &'a [Pose2],
    criteria: Criteria,
}

impl DecisionState<'_> {
    fn branch(
        &self,
        kind: BranchKind,
        config: &ScenarioConfig,
        rng: &mut SeededRng,
    ) -> Result<Branch, GraphError> {
        let path: &[(f64, f64)] = match kind {
            BranchKind::PushOn => &PUSH_ON_PATH,
            BranchKind::CloseLoop => &CLOSE_LOOP_PATH,
        };
        let mut truth = self.truth.to_vec();
        let tail = continue_from(self.truth[self.truth.len() - 1], path, BRANCH_STEPS);
        truth.extend_from_slice(&tail[1..]);
        let mut graph = self.graph.clone();
        let odo = config.odometry.information()?;
        drive_from(
            &mut graph,
            &truth,
            self.truth.len() - 1,
            &config.odometry,
            &odo,
            rng,
        )?;
        let loop_closure = match kind {
            BranchKind::PushOn => None,
            BranchKind::CloseLoop => Some(close_loop(&mut graph, &truth, config, rng)?),
        };
        finish_branch(kind, graph, truth, loop_closure, self.criteria)
    }
}

fn finish_branch(
    kind: BranchKind,
    mut graph: PoseGraph,
    truth: Vec<Pose2>,
    loop_closure: Option<LoopClosure>,
    before: Criteria,
) -> Result<Branch, GraphError> {
    let dead_reckoning = graph.estimates();
    let error_before_m = rms_position_error(&dead_reckoning, &truth)?;
    let report = optimize(&graph, &GaussNewton::default())?;
    graph.set_estimates(&report.estimates)?;
    let error_after_m = rms_position_error(&report.estimates, &truth)?;
    let after = criteria(&graph)?;
    let ellipses = covariance_ellipses(&graph)?;
    let mut branch = Branch {
        kind,
        graph,
        truth,
        dead_reckoning,
        loop_closure,
        before,
        after,
        delta_log_det: after.log_det - before.log_det,
        error_before_m,
        error_after_m,
        optimizer_iterations: report.iterations,
        ellipses,
        digest: String::new(),
    };
    branch.digest = branch_digest(&branch);
    Ok(branch)
}

/// The branch's resulting estimates and criteria, folded in a fixed order.
fn branch_digest(b: &Branch) -> String {
    let mut d = Digest::new();
    d.str(b.kind.name()).usize(b.graph.node_count());
    for p in b.graph.estimates() {
        d.f64(p.x).f64(p.y).f64(p.theta);
    }
    for c in [&b.before, &b.after] {
        d.usize(c.dim)
            .f64(c.log_det)
            .f64(c.d_opt)
            .f64(c.a_opt)
            .f64(c.e_opt);
    }
    d.f64(b.delta_log_det)
        .f64(b.error_before_m)
        .f64(b.error_after_m);
    d.hex().unwrap_or_else(|e| format!("nan:{}", e.position))
}

/// Adds the loop closure: between the branch's last node and the early node
/// (first half of the decision path) nearest to it in truth, measured with
/// the loop-closure noise. Returns it with the lemma's prediction.
fn close_loop(
    graph: &mut PoseGraph,
    truth: &[Pose2],
    config: &ScenarioConfig,
    rng: &mut SeededRng,
) -> Result<LoopClosure, GraphError> {
    let last = truth.len() - 1;
    let early = nearest_early_node(truth, last);
    let omega_c = config.loop_closure.information()?;
    let predicted_increment = loop_closure_increment(graph, early, last, &omega_c)?;
    let z = noisy_measurement(
        &truth[early].between(&truth[last]),
        &config.loop_closure,
        rng,
    );
    graph.add_factor(early, last, z, omega_c, FactorKind::LoopClosure)?;
    Ok(LoopClosure {
        from: early,
        to: last,
        predicted_increment,
    })
}

fn nearest_early_node(truth: &[Pose2], last: usize) -> usize {
    let candidates = last / 2;
    (0..candidates.max(1))
        .min_by(|&a, &b| {
            let (da, db) = (
                truth[a].distance(&truth[last]),
                truth[b].distance(&truth[last]),
            );
            da.total_cmp(&db)
        })
        .unwrap_or(0)
}

/// One state of the scenario as the widget's bars show it: the decision, or a
/// branch. The three trajectory errors are the widget's: at the decision (the
/// same on every row), the branch dead-reckoned, the branch optimised.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct ScenarioRow {
    /// `decision`, `push_on` or `close_loop`.
    pub state: &'static str,
    pub nodes: usize,
    pub factors: usize,
    pub log_det: f64,
    pub d_opt: f64,
    pub a_opt: f64,
    pub e_opt: f64,
    pub error_at_decision_m: f64,
    /// Branches only.
    pub error_dead_reckoned_m: Option<f64>,
    pub error_optimised_m: Option<f64>,
    /// The branch's digest (branches only).
    pub digest: Option<String>,
}

impl Scenario {
    /// The decision and both branches, one row each.
    pub fn rows(&self) -> Vec<ScenarioRow> {
        let c = &self.criteria;
        let mut rows = vec![ScenarioRow {
            state: "decision",
            nodes: self.decision.nodes().len(),
            factors: self.decision.factors().len(),
            log_det: c.log_det,
            d_opt: c.d_opt,
            a_opt: c.a_opt,
            e_opt: c.e_opt,
            error_at_decision_m: self.error_m,
            error_dead_reckoned_m: None,
            error_optimised_m: None,
            digest: None,
        }];
        for b in [&self.push_on, &self.close_loop] {
            rows.push(ScenarioRow {
                state: b.kind.name(),
                nodes: b.graph.nodes().len(),
                factors: b.graph.factors().len(),
                log_det: b.after.log_det,
                d_opt: b.after.d_opt,
                a_opt: b.after.a_opt,
                e_opt: b.after.e_opt,
                error_at_decision_m: self.error_m,
                error_dead_reckoned_m: Some(b.error_before_m),
                error_optimised_m: Some(b.error_after_m),
                digest: Some(b.digest.clone()),
            });
        }
        rows
    }
}

/// [`Scenario::rows`] as CSV: what `<d-optimality>` saves and
/// `d_optimality --csv` prints.
pub fn scenario_csv(rows: &[ScenarioRow]) -> String {
    let mut t = Csv::new(&[
        "state",
        "nodes",
        "factors",
        "log_det",
        "d_opt",
        "a_opt",
        "e_opt",
        "error_at_decision_m",
        "error_dead_reckoned_m",
        "error_optimised_m",
        "digest",
    ]);
    for r in rows {
        t.row(vec![
            r.state.into(),
            r.nodes.into(),
            r.factors.into(),
            r.log_det.into(),
            r.d_opt.into(),
            r.a_opt.into(),
            r.e_opt.into(),
            r.error_at_decision_m.into(),
            r.error_dead_reckoned_m.into(),
            r.error_optimised_m.into(),
            r.digest.as_deref().into(),
        ]);
    }
    t.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_saved_rows_are_the_decision_and_each_branch_as_the_widget_names_them() {
        let s = Scenario::run(&ScenarioConfig::default()).unwrap();
        let rows = s.rows();
        let states: Vec<_> = rows.iter().map(|r| r.state).collect();
        assert_eq!(states, ["decision", "push_on", "close_loop"]);
        assert_eq!((rows[0].d_opt, rows[0].nodes), (s.criteria.d_opt, 23));
        assert_eq!(rows[0].error_dead_reckoned_m, None);
        for (row, b) in rows[1..].iter().zip([&s.push_on, &s.close_loop]) {
            assert_eq!(row.error_at_decision_m, s.error_m);
            assert_eq!(row.error_dead_reckoned_m, Some(b.error_before_m));
            assert_eq!(row.error_optimised_m, Some(b.error_after_m));
            assert_eq!(
                (row.d_opt, row.digest.as_deref()),
                (b.after.d_opt, Some(b.digest.as_str()))
            );
        }
        // The loop closure is the one factor the closing branch has more.
        assert_eq!(rows[2].factors, rows[1].factors + 1);
        let csv = scenario_csv(&rows);
        assert_eq!(csv.lines().count(), 4);
        assert!(csv.lines().nth(1).unwrap().ends_with(",,,"), "{csv}");
    }

    #[test]
    fn paths_stay_inside_the_apartment() {
        for path in [&DECISION_PATH[..], &PUSH_ON_PATH, &CLOSE_LOOP_PATH] {
            for &(x, y) in path {
                assert!((0.0..=APARTMENT_WIDTH).contains(&x));
                assert!((0.0..=APARTMENT_HEIGHT).contains(&y));
            }
        }
    }

    #[test]
    fn resample_keeps_equal_spacing() {
        let p = resample(&DECISION_PATH, 20);
        assert_eq!(p.len(), 21);
        assert_eq!(p[0].x, 1.0);
        assert!((p[20].x - 10.5).abs() < 1e-12 && (p[20].y - 6.5).abs() < 1e-12);
    }
}
