//! Gauss–Newton on the pose graph, and the trajectory error it is judged by.
//!
//! The residual of a factor is `e = t2v(Z⁻¹ ∘ X_i⁻¹ ∘ X_j)` (θ wrapped), and
//! poses are updated on the right, `X ← X ∘ (δx, δy, δθ)`. Its exact Jacobians
//! reduce to the chapter's `(−Ad(Z⁻¹), I)` when the residual is zero, so the
//! Hessian at the solution is the Ω the criteria score. Each step solves with
//! the factor `optimality` would choose for the graph (the envelope while it is
//! narrow, else the sparse Cholesky in approximate-minimum-degree order), in a fixed
//! order: the result is deterministic to the bit.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::dopt::information::push_factor_blocks;
use crate::dopt::information::sparse_factor_of;
use crate::dopt::Pose2;
use crate::dopt::{factor_envelope, prefers_envelope, Envelope};
use crate::dopt::{GraphError, PoseGraph};

/// Stopping rules for [`optimize`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GaussNewton {
    pub max_iterations: usize,
    /// Stop once the largest component of a step is below this.
    pub step_tolerance: f64,
}

impl Default for GaussNewton {
    fn default() -> Self {
        Self {
            max_iterations: 30,
            step_tolerance: 1e-9,
        }
    }
}

/// What an optimisation did.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OptimizationReport {
    pub estimates: Vec<Pose2>,
    pub iterations: usize,
    pub initial_chi2: f64,
    pub final_chi2: f64,
    pub converged: bool,
}

/// The residual `t2v(Z⁻¹ ∘ X_i⁻¹ ∘ X_j)`.
pub fn factor_error(xi: &Pose2, xj: &Pose2, z: &Pose2) -> Vector3<f64> {
    let e = z.inverse().compose(&xi.between(xj));
    Vector3::new(e.x, e.y, e.theta)
}

/// Exact Jacobians of [`factor_error`] for right perturbations of X_i, X_j.
/// With E = Z⁻¹X_i⁻¹X_j: ∂e/∂δ_j = diag(R(E), 1), and
/// ∂e/∂δ_i = −[[1, 0, −E_y], [0, 1, E_x], [0, 0, 1]] · Ad(Z⁻¹).
pub fn error_jacobians(xi: &Pose2, xj: &Pose2, z: &Pose2) -> (Matrix3<f64>, Matrix3<f64>) {
    let e = z.inverse().compose(&xi.between(xj));
    let (c, s) = (libm::cos(e.theta), libm::sin(e.theta));
    let jj = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
    let lift = Matrix3::new(1.0, 0.0, -e.y, 0.0, 1.0, e.x, 0.0, 0.0, 1.0);
    let ji = -(lift * z.inverse().adjoint());
    (ji, jj)
}

/// Σ eᵀ Ω_e e over all factors, at the given estimates.
pub fn chi2(graph: &PoseGraph, estimates: &[Pose2]) -> f64 {
    graph
        .factors()
        .iter()
        .map(|f| {
            let e = factor_error(&estimates[f.from], &estimates[f.to], &f.measurement);
            (e.transpose() * f.information() * e)[(0, 0)]
        })
        .sum()
}

/// Minimises χ² over the free nodes (the gauge stays where it is), starting
/// from the graph's estimates. Errors name the node for a disconnected graph
/// or a singular system.
pub fn optimize(
    graph: &PoseGraph,
    options: &GaussNewton,
) -> Result<OptimizationReport, GraphError> {
    graph.check_connected()?;
    let mut x = graph.estimates();
    let initial_chi2 = chi2(graph, &x);
    let mut iterations = 0;
    let mut converged = graph.free_node_count() == 0;
    while !converged && iterations < options.max_iterations {
        let step = gauss_newton_step(graph, &x)?;
        iterations += 1;
        apply_step(graph, &mut x, &step);
        let largest = step.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        converged = largest < options.step_tolerance;
    }
    Ok(OptimizationReport {
        final_chi2: chi2(graph, &x),
        estimates: x,
        iterations,
        initial_chi2,
        converged,
    })
}

/// Solves H δ = −b with H = Σ JᵀΩJ, b = Σ JᵀΩe at the estimates `x`.
fn gauss_newton_step(graph: &PoseGraph, x: &[Pose2]) -> Result<Vec<f64>, GraphError> {
    let mut blocks = Vec::with_capacity(3 * graph.factors().len());
    let mut rhs = vec![0.0; graph.dim()];
    for f in graph.factors() {
        let (xi, xj) = (&x[f.from], &x[f.to]);
        let e = factor_error(xi, xj, &f.measurement);
        let (ji, jj) = error_jacobians(xi, xj, &f.measurement);
        let omega = f.information();
        let (a, b) = (graph.free_index(f.from), graph.free_index(f.to));
        push_factor_blocks(&mut blocks, a, b, &ji, &jj, &omega);
        for (block, j) in [(a, &ji), (b, &jj)] {
            if let Some(k) = block {
                let g = j.transpose() * omega * e;
                for r in 0..3 {
                    rhs[3 * k + r] -= g[r];
                }
            }
        }
    }
    if prefers_envelope(graph) {
        let mut env = Envelope::for_blocks(&graph.envelope_first_blocks());
        for (r, c, b) in &blocks {
            env.add_block(*r, *c, b);
        }
        factor_envelope(graph, env)?.solve(&mut rhs);
    } else {
        sparse_factor_of(graph, &blocks)?.solve(&mut rhs);
    }
    Ok(rhs)
}

fn apply_step(graph: &PoseGraph, x: &mut [Pose2], step: &[f64]) {
    for (node, pose) in x.iter_mut().enumerate() {
        if let Some(k) = graph.free_index(node) {
            let d = Pose2::new(step[3 * k], step[3 * k + 1], step[3 * k + 2]);
            *pose = pose.compose(&d);
        }
    }
}

/// Trajectory error: the root-mean-square position error, in metres, over
/// every node (the gauge included, where it is zero). No alignment is done:
/// the gauge node is pinned at its true pose, so the frames already agree.
pub fn rms_position_error(estimates: &[Pose2], truth: &[Pose2]) -> Result<f64, GraphError> {
    if estimates.len() != truth.len() {
        return Err(GraphError::LengthMismatch {
            expected: truth.len(),
            got: estimates.len(),
        });
    }
    if truth.is_empty() {
        return Ok(0.0);
    }
    let sum: f64 = estimates
        .iter()
        .zip(truth)
        .map(|(e, t)| {
            let (dx, dy) = (e.x - t.x, e.y - t.y);
            dx * dx + dy * dy
        })
        .sum();
    Ok(f64::sqrt(sum / truth.len() as f64))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_jacobians_match_finite_differences() {
        let xi = Pose2::new(0.3, -0.2, 0.7);
        let xj = Pose2::new(1.4, 0.5, 1.9);
        let z = Pose2::new(1.0, 0.4, 1.1);
        let (ji, jj) = error_jacobians(&xi, &xj, &z);
        let h = 1e-7;
        for k in 0..3 {
            let mut d = [0.0; 3];
            d[k] = h;
            let dp = Pose2::new(d[0], d[1], d[2]);
            let base = factor_error(&xi, &xj, &z);
            let ni = (factor_error(&xi.compose(&dp), &xj, &z) - base) / h;
            let nj = (factor_error(&xi, &xj.compose(&dp), &z) - base) / h;
            for r in 0..3 {
                assert!((ni[r] - ji[(r, k)]).abs() < 1e-5, "J_i[{r},{k}]");
                assert!((nj[r] - jj[(r, k)]).abs() < 1e-5, "J_j[{r},{k}]");
            }
        }
    }

    #[test]
    fn jacobians_reduce_to_the_chapters_at_zero_residual() {
        let xi = Pose2::new(0.3, -0.2, 0.7);
        let z = Pose2::new(1.0, 0.4, 1.1);
        let xj = xi.compose(&z);
        let (ji, jj) = error_jacobians(&xi, &xj, &z);
        assert!((ji + z.inverse().adjoint()).abs().max() < 1e-12);
        assert!((jj - Matrix3::identity()).abs().max() < 1e-12);
    }
}
