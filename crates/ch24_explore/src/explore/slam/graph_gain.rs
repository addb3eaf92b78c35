//! `Δ_a`, the graph term of the utility: the predicted change in ln Dopt of
//! the pose graph if the robot drives candidate `a`'s path.
//!
//! Driving the path adds one odometry node per keyframe (`m` of them) and, if
//! the path ends within the scan matcher's radius of an old node, a loop
//! closure between that node and the path's last node. With `n = dim Ω`:
//!
//! `Δ_a = (log det Ω + Σ_k log det Ω_k + δ_lc) / (n + 3m) − log det Ω / n`.
//!
//! * Each new odometry factor is scored at the mean `log det Ω_k` of the
//!   graph's odometry factors so far: by the chapter's tree identity a chain of
//!   such factors leaves Dopt where it is, so the term only dilutes the
//!   information loops have already added (negative, small).
//! * `δ_lc` comes from the determinant lemma, without refactoring:
//!   `log det(I + Lᵀ S L)` with `Ω_lc = L Lᵀ` and `S` the covariance of the
//!   relative pose the closure would measure. `S` needs the old node's
//!   marginal `Σ_jj` (the selected inverse) and its cross-covariance with the
//!   newest node `Σ_jl` (three solves with the factor), both computed once per
//!   decision; the path then carries the newest node's uncertainty forward,
//!   `Σ_pp = Ad(M⁻¹) Σ_ll Ad(M⁻¹)ᵀ + Q`, with `Q` the odometry noise of the
//!   path's metres (straight-line steps of one cell). Each candidate then costs
//!   a few 3×3 products per old node in range.
//!
//! The prediction places the closure at the path's end only, and takes "within
//! the radius" for "would overlap": it does not ray-cast the scan.

use nalgebra::Matrix3;

use crate::dopt::{information_factor_with, FactorKind, FactorMethod, Pose2};
use crate::explore::{Candidate, InfoGainEstimator, NavField, OccGrid, Pose, SensingParams};
use crate::explore::{Slam, UtilityWeights};

/// What driving one path would do to the graph.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prediction {
    /// `Δ_a`, nats per degree of freedom.
    pub graph_gain: f64,
    /// The old node the path's end would close a loop with.
    pub closes: Option<usize>,
}

/// The graph's factor, read once per decision: everything a prediction needs.
#[derive(Clone, Debug)]
pub struct GraphGainModel {
    log_det: f64,
    dim: usize,
    estimates: Vec<Pose2>,
    /// Marginal covariance of each node (zero for the gauge).
    marginal: Vec<Matrix3<f64>>,
    /// Cross-covariance `Σ_{j,l}` of each node with the newest node `l`.
    cross: Vec<Matrix3<f64>>,
    /// Mean log det of the odometry factors.
    odometry_log_det: f64,
    since_m: f64,
    /// Variance per metre of straight driving, per axis.
    rate: [f64; 3],
    keyframe_m: f64,
    radius_m: f64,
    gap: usize,
    every: usize,
    /// The newest node of the last loop closure.
    last_closure: Option<usize>,
    closure_information: Matrix3<f64>,
}

impl GraphGainModel {
    /// Factors the graph once; `None` before its first free node (no Ω yet).
    pub fn new(slam: &Slam, resolution: f64) -> Option<Self> {
        let graph = slam.graph();
        if graph.free_node_count() == 0 {
            return None;
        }
        // The graph is a chain with loops: its envelope fills in behind the
        // first loop, while the sparse factor stays near the chain's size.
        let factor = information_factor_with(graph, FactorMethod::Sparse).ok()?;
        let marginal = crate::dopt::marginals_from(graph, &factor);
        let last = graph.node_count() - 1;
        let lb = graph.free_index(last)?;
        let n = factor.dim();
        let mut cols = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        for (q, col) in cols.iter_mut().enumerate() {
            col[3 * lb + q] = 1.0;
            factor.solve(col);
        }
        let cross = (0..graph.node_count())
            .map(|j| match graph.free_index(j) {
                Some(b) => Matrix3::from_fn(|p, q| cols[q][3 * b + p]),
                None => Matrix3::zeros(),
            })
            .collect();
        let odometry: Vec<f64> = graph
            .factors()
            .iter()
            .filter(|f| f.kind == FactorKind::Odometry)
            .filter_map(|f| crate::dopt::factor_log_det(&f.information()))
            .collect();
        let odometry_log_det = odometry.iter().sum::<f64>() / odometry.len().max(1) as f64;
        let p = slam.params();
        let o = p.odometry;
        let rate = [
            o.sigma_xy_per_m * o.sigma_xy_per_m * resolution,
            o.sigma_xy_per_m * o.sigma_xy_per_m * resolution,
            o.sigma_theta_per_m * o.sigma_theta_per_m * resolution,
        ];
        Some(Self {
            log_det: factor.log_det(),
            dim: n,
            estimates: graph.estimates(),
            marginal,
            cross,
            odometry_log_det,
            since_m: slam.since_node_m(),
            rate,
            keyframe_m: p.keyframe_m,
            radius_m: p.closure_radius_m,
            gap: p.closure_gap,
            every: p.closure_every,
            last_closure: slam.closures().last().map(|c| c.to),
            closure_information: p.closure_sigmas.information().ok()?,
        })
    }

    /// The newest node's index.
    fn last(&self) -> usize {
        self.estimates.len() - 1
    }

    /// Keyframes a path of `path_m` metres would add, by the back-end's rule:
    /// one per `keyframe_m`, and one at the end if a third of that is left over.
    pub fn new_nodes(&self, path_m: f64) -> usize {
        let total = self.since_m + path_m;
        let whole = f64::floor(total / self.keyframe_m);
        let tail = total - whole * self.keyframe_m;
        let arrival = path_m > 0.0 && tail >= self.keyframe_m / 3.0;
        whole as usize + usize::from(arrival)
    }

    /// Whether the path's last node would look for a loop closure at all.
    fn may_close(&self, m: usize) -> bool {
        let newest = self.last() + m;
        m > 0 && self.last_closure.is_none_or(|c| c + self.every <= newest)
    }

    /// `Δ_a` for a path of `path_m` metres ending at the sensing pose `target`.
    pub fn predict(&self, target: Pose2, path_m: f64) -> Prediction {
        let m = self.new_nodes(path_m);
        let mut closes = None;
        let mut lc = 0.0;
        if self.may_close(m) {
            let newest = self.last() + m;
            for j in 0..self.estimates.len() {
                if j + self.gap > newest || self.estimates[j].distance(&target) > self.radius_m {
                    continue;
                }
                if let Some(g) = self.closure_increment(j, target, path_m) {
                    if g > lc {
                        lc = g;
                        closes = Some(j);
                    }
                }
            }
        }
        let n = self.dim as f64;
        let grown = n + 3.0 * m as f64;
        let graph_gain =
            (self.log_det + m as f64 * self.odometry_log_det + lc) / grown - self.log_det / n;
        Prediction { graph_gain, closes }
    }

    /// `log det(I + Lᵀ S L)` for a closure between old node `j` and the end of
    /// a path of `path_m` metres at `target`.
    fn closure_increment(&self, j: usize, target: Pose2, path_m: f64) -> Option<f64> {
        let l = self.last();
        let motion = self.estimates[l].between(&target);
        let a = motion.inverse().adjoint();
        let metres = self.since_m + path_m;
        let q = Matrix3::from_diagonal(&nalgebra::Vector3::new(
            self.rate[0] * metres,
            self.rate[1] * metres,
            self.rate[2] * metres,
        ));
        let sigma_pp = a * self.marginal[l] * a.transpose() + q;
        let sigma_jp = self.cross[j] * a.transpose();
        let z = self.estimates[j].between(&target);
        let jj = -z.inverse().adjoint();
        let t = jj * sigma_jp;
        let s = jj * self.marginal[j] * jj.transpose() + sigma_pp + t + t.transpose();
        let lo = self.closure_information.cholesky()?.l();
        let m = Matrix3::identity() + lo.transpose() * s * lo;
        let m = (m + m.transpose()) * 0.5;
        let lm = m.cholesky()?;
        Some(2.0 * lm.l().diagonal().iter().map(|v| libm::log(*v)).sum::<f64>())
    }

    /// Node estimates, for loop-closure candidates.
    pub fn estimates(&self) -> &[Pose2] {
        &self.estimates
    }

    /// Whether node `j` is old enough to close a loop with a path of `path_m` metres.
    pub fn closable(&self, j: usize, path_m: f64) -> bool {
        let m = self.new_nodes(path_m);
        self.may_close(m) && j + self.gap <= self.last() + m
    }
}

/// How many loop-closing candidates a decision scores in full.
pub const LOOP_CANDIDATES: usize = 3;

/// The chapter's `CloseLoop` candidates: drive back to an old node's cell and
/// scan at its heading. Every node old enough whose cell is reachable, and
/// farther than `radius` cells from the robot, is ranked by the closure with
/// itself alone; the best [`LOOP_CANDIDATES`] are scored like frontiers
/// (`I` at the node's pose, `C` its path cost, `Δ` by [`GraphGainModel::predict`]).
#[allow(clippy::too_many_arguments)]
pub fn loop_candidates(
    model: &GraphGainModel,
    grid: &OccGrid,
    nav: &NavField,
    robot: usize,
    radius: usize,
    sensor: &SensingParams,
    weights: &UtilityWeights,
    gain: &mut InfoGainEstimator,
) -> Vec<Candidate> {
    let (rx, ry) = grid.xy(robot);
    let mut ranked: Vec<(f64, usize, usize, f64)> = Vec::new();
    for (j, e) in model.estimates().iter().enumerate() {
        let (cx, cy) = grid.world_to_cell([e.x, e.y]);
        let Some(cell) = grid.index_checked(cx, cy) else {
            continue;
        };
        let cost = nav.cost(cell);
        let far = (cx - rx as i64)
            .unsigned_abs()
            .max((cy - ry as i64).unsigned_abs()) as usize;
        if !cost.is_finite() || far <= radius || !model.closable(j, cost) {
            continue;
        }
        if let Some(g) = model.closure_increment(j, *e, cost) {
            ranked.push((g, j, cell, cost));
        }
    }
    ranked.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    ranked
        .into_iter()
        .take(LOOP_CANDIDATES)
        .map(|(_, j, cell, cost)| {
            let (tx, ty) = grid.xy(cell);
            let heading = model.estimates()[j].theta;
            let pose = Pose::at_cell(grid, (tx, ty), heading);
            let info = gain.expected_gain(grid, &pose, sensor);
            let g = model
                .predict(Pose2::new(pose.x, pose.y, heading), cost)
                .graph_gain;
            Candidate {
                frontier: None,
                close_loop: Some(j),
                target: [tx, ty],
                heading,
                info_bits: info,
                cost_m: cost,
                graph_gain: Some(g),
                utility: weights.w_i * info + weights.w_g * g - weights.w_c * cost,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dopt::{log_det_with_factor, loop_closure_increment};
    use crate::explore::SlamParams;

    /// A slam back-end driven round a square by hand, without a map.
    fn square() -> Slam {
        let p = SlamParams::default();
        let world = crate::explore::World::apartment();
        let grid = world.blank_grid();
        let (sx, sy) = world.start();
        let [x, y] = grid.cell_center(sx, sy);
        let mut s = Slam::new(Pose2::new(x, y, 0.0), p, 1);
        let step = 0.15;
        for leg in 0..4 {
            for _ in 0..12 {
                let e = s.estimate();
                let (c, sn) = (libm::cos(e.theta), libm::sin(e.theta));
                s.drive(Pose2::new(e.x + step * c, e.y + step * sn, e.theta));
                s.keyframe(false);
            }
            let e = s.estimate();
            let turn = if leg == 3 {
                0.0
            } else {
                core::f64::consts::FRAC_PI_2
            };
            s.drive(Pose2::new(e.x, e.y, e.theta + turn));
        }
        s.keyframe(true);
        s
    }

    #[test]
    fn the_closure_increment_equals_the_determinant_lemma_on_the_graph() {
        let s = square();
        let g = s.graph();
        let model = GraphGainModel::new(&s, 0.15).unwrap();
        let l = g.node_count() - 1;
        // A zero-metre "path" at the newest node's estimate: the prediction is
        // then a closure between node 1 and l, which the graph can compute directly.
        let target = g.nodes()[l].estimate;
        let mut m = model.clone();
        m.since_m = 0.0;
        m.rate = [0.0; 3];
        let ours = m.closure_increment(1, target, 0.0).unwrap();
        let omega = s.params().closure_sigmas.information().unwrap();
        let lemma = loop_closure_increment(g, 1, l, &omega).unwrap();
        let direct = log_det_with_factor(g, 1, l, &omega).unwrap() - model.log_det;
        assert!((ours - lemma).abs() < 1e-9, "{ours} vs {lemma}");
        assert!((ours - direct).abs() < 1e-6, "{ours} vs {direct}");
        assert!(ours > 1.0);
    }

    #[test]
    fn a_path_back_to_the_start_gains_and_one_away_from_it_does_not() {
        let s = square();
        let model = GraphGainModel::new(&s, 0.15).unwrap();
        let start = s.graph().nodes()[0].estimate;
        let back = model.predict(start, 0.9);
        assert_eq!(back.closes, Some(0));
        assert!(back.graph_gain > 0.0, "{back:?}");
        let far = Pose2::new(start.x + 20.0, start.y, 0.0);
        let away = model.predict(far, 0.9);
        assert_eq!(away.closes, None);
        // A tree: odometry at the mean factor leaves ln Dopt unchanged, up to the
        // spread of the factors' log dets.
        assert!(away.graph_gain.abs() < 0.5, "{away:?}");
        assert!(back.graph_gain > away.graph_gain + 0.01);
    }

    #[test]
    fn nothing_is_predicted_before_the_first_keyframe() {
        let world = crate::explore::World::apartment();
        let s = Slam::new(Pose2::new(1.0, 1.0, 0.0), SlamParams::default(), 1);
        assert!(GraphGainModel::new(&s, world.resolution()).is_none());
    }
}
