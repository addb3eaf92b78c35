//! Optimality criteria of the pose graph's information matrix Ω.
//!
//! Conventions (all three are "information form": **higher is better**, and all
//! three have the units of an eigenvalue of Ω, so they can share one bar chart):
//!
//! * `log det Ω = 2 Σ_k ln L_kk`, in nats, from the Cholesky factor `Ω = L Lᵀ`;
//! * D-optimality `Dopt = exp(log det Ω / n)`, n = dim Ω: the geometric mean of
//!   Ω's eigenvalues;
//! * A-optimality `Aopt = n / trace(Ω⁻¹)`: the harmonic mean of the eigenvalues
//!   (the inverse of the mean marginal variance);
//! * E-optimality `Eopt = λ_min(Ω)`: the worst direction's information.
//!
//! By the AM–GM–HM chain, `Eopt ≤ Aopt ≤ Dopt` always.
//!
//! Ω itself and its factor (envelope or sparse) come from `information`; this
//! module only reads them.
use nalgebra::{DMatrix, Matrix2, Matrix3, SymmetricEigen};
use serde::{Deserialize, Serialize};

use crate::dopt::envelope::dot;
use crate::dopt::lanczos;
use crate::dopt::{
    information_factor, EnvelopeFactor, GraphError, Information, InformationFactor, PoseGraph,
};

/// `graph_log_det`: log det Ω in nats, the gauge deleted. Unlike the chapter's
/// listing it returns an error (disconnected graph, no free node, a failed
/// pivot) instead of panicking, because a g2o file from the page can be any graph.
pub fn graph_log_det(graph: &PoseGraph) -> Result<f64, GraphError> {
    Ok(information_factor(graph)?.log_det())
}

/// Dopt = exp(log det / n) for an n-dimensional Ω.
pub fn d_opt_from_log_det(log_det: f64, n: usize) -> f64 {
    libm::exp(log_det / n as f64)
}

/// D-optimality: the geometric mean of Ω's eigenvalues.
pub fn d_optimality(graph: &PoseGraph) -> Result<f64, GraphError> {
    Ok(d_opt_from_log_det(graph_log_det(graph)?, graph.dim()))
}

/// The 3×3 marginal covariance of every node (zero for the gauge, which is
/// held fixed), in node order.
pub fn marginal_covariances(graph: &PoseGraph) -> Result<Vec<Matrix3<f64>>, GraphError> {
    let factor = information_factor(graph)?;
    Ok(marginals_from(graph, &factor))
}

pub(crate) fn marginals_from(graph: &PoseGraph, factor: &InformationFactor) -> Vec<Matrix3<f64>> {
    let block: Box<dyn Fn(usize) -> Matrix3<f64>> = match factor {
        InformationFactor::Envelope(f) => {
            let z = f.selected_inverse();
            Box::new(move |b| Matrix3::from_fn(|p, q| z.get(3 * b + p, 3 * b + q)))
        }
        InformationFactor::Sparse(f) => {
            let z = f.selected_inverse();
            Box::new(move |b| z.marginal(b))
        }
    };
    (0..graph.node_count())
        .map(|node| match graph.free_index(node) {
            Some(b) => block(b),
            None => Matrix3::zeros(),
        })
        .collect()
}

/// A-optimality, n / trace(Ω⁻¹). The trace is the diagonal of the selected
/// inverse, which costs about as much as the factorisation.
pub fn a_optimality(graph: &PoseGraph) -> Result<f64, GraphError> {
    let factor = information_factor(graph)?;
    Ok(a_opt_from(&factor))
}

/// A-optimality from a factor already at hand.
pub fn a_opt_from(factor: &InformationFactor) -> f64 {
    let trace: f64 = match factor {
        InformationFactor::Envelope(f) => {
            let z = f.selected_inverse();
            (0..f.dim()).map(|i| z.get(i, i)).sum()
        }
        InformationFactor::Sparse(f) => f.selected_inverse().trace(),
    };
    factor.dim() as f64 / trace
}

/// E-optimality, λ_min(Ω).
pub fn e_optimality(graph: &PoseGraph) -> Result<f64, GraphError> {
    let factor = information_factor(graph)?;
    Ok(e_opt_from(graph, &factor))
}

/// Below this dimension the dense symmetric eigen-solver is cheap and exact.
pub const DENSE_EIGEN_MAX_DIM: usize = 60;

/// E-optimality from a factor already at hand: dense below
/// `DENSE_EIGEN_MAX_DIM`, else subspace iteration with the envelope factor or
/// Lanczos with the sparse one (the envelope path is the one the chapter's
/// digests were taken with).
pub fn e_opt_from(graph: &PoseGraph, factor: &InformationFactor) -> f64 {
    if factor.dim() <= DENSE_EIGEN_MAX_DIM {
        if let Ok(omega) = graph.information_dense() {
            return SymmetricEigen::new(omega).eigenvalues.min();
        }
    }
    match factor {
        InformationFactor::Envelope(f) => smallest_eigenvalue(f),
        InformationFactor::Sparse(f) => {
            lanczos::smallest_eigenvalue(f.dim(), |b| f.solve(b)).lambda
        }
    }
}

/// λ_min(Ω) by subspace iteration on Ω⁻¹ with the envelope factor: a block of
/// vectors converges at the rate λ₁/λ_{p+1}, so near-equal smallest
/// eigenvalues (x and y often have the same σ) do not stall it.
fn smallest_eigenvalue(factor: &EnvelopeFactor) -> f64 {
    let n = factor.dim();
    let p = n.min(6);
    // A fixed, seed-free start: a spread of deterministic values.
    let mut x = DMatrix::from_fn(n, p, |i, j| {
        let k = (i * 7919 + j * 104_729 + 1) as f64;
        libm::sin(k) + 1e-3
    });
    let mut previous = f64::INFINITY;
    for _ in 0..500 {
        x = orthonormal(x);
        let mut y = x.clone();
        for j in 0..p {
            let mut col: Vec<f64> = y.column(j).iter().copied().collect();
            factor.solve(&mut col);
            y.column_mut(j).copy_from_slice(&col);
        }
        // Rayleigh–Ritz on Ω⁻¹ restricted to span(X).
        let t = x.transpose() * &y;
        let t = (&t + t.transpose()) * 0.5;
        let mu = SymmetricEigen::new(t).eigenvalues.max();
        let lambda = 1.0 / mu;
        x = y;
        if (previous - lambda).abs() <= 1e-13 * lambda {
            return lambda;
        }
        previous = lambda;
    }
    previous
}

fn orthonormal(mut x: DMatrix<f64>) -> DMatrix<f64> {
    // Modified Gram–Schmidt, in a fixed order.
    for j in 0..x.ncols() {
        for k in 0..j {
            let d = x.column(k).dot(&x.column(j));
            let ck = x.column(k).clone_owned();
            x.column_mut(j).axpy(-d, &ck, 1.0);
        }
        let norm = f64::sqrt(x.column(j).dot(&x.column(j)));
        if norm > 0.0 {
            x.column_mut(j).scale_mut(1.0 / norm);
        }
    }
    x
}

/// The four criteria of one graph, side by side.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Criteria {
    /// n = dim Ω.
    pub dim: usize,
    /// log det Ω, nats.
    pub log_det: f64,
    pub d_opt: f64,
    pub a_opt: f64,
    pub e_opt: f64,
}

/// All criteria from one factorisation.
pub fn criteria(graph: &PoseGraph) -> Result<Criteria, GraphError> {
    let factor = information_factor(graph)?;
    let log_det = factor.log_det();
    Ok(Criteria {
        dim: graph.dim(),
        log_det,
        d_opt: d_opt_from_log_det(log_det, graph.dim()),
        a_opt: a_opt_from(&factor),
        e_opt: e_opt_from(graph, &factor),
    })
}

/// The gain in log det of adding one factor between `from` and `to` with
/// information Ω_c, without refactoring: by the matrix determinant lemma,
/// `log det(Ω + A_cᵀ Ω_c A_c) − log det Ω = log det(I + Ω_c A_c Ω⁻¹ A_cᵀ)`.
/// `A_c Ω⁻¹ A_cᵀ` is the prior covariance of the relative pose the factor
/// would measure, so the gain is large where that pose was least certain.
/// Evaluated as `log det(I + Lcᵀ S Lc)`, Ω_c = Lc Lcᵀ, which is the same
/// determinant (Sylvester) but symmetric positive definite.
pub fn loop_closure_increment(
    graph: &PoseGraph,
    from: usize,
    to: usize,
    information: &Information,
) -> Result<f64, GraphError> {
    let factor = information_factor(graph)?;
    let s = relative_covariance(graph, &factor, from, to)?;
    let lc = information
        .cholesky()
        .ok_or_else(|| GraphError::InformationNotPositiveDefinite {
            from: graph.nodes()[from].id,
            to: graph.nodes()[to].id,
        })?
        .l();
    let m = Matrix3::identity() + lc.transpose() * s * lc;
    let lm = m.cholesky().ok_or(GraphError::NotPositiveDefinite {
        node: graph.nodes()[to].id,
        component: "loop closure",
    })?;
    Ok(2.0 * lm.l().diagonal().iter().map(|v| libm::log(*v)).sum::<f64>())
}

/// S = A_c Ω⁻¹ A_cᵀ for a would-be factor from → to.
fn relative_covariance(
    graph: &PoseGraph,
    factor: &InformationFactor,
    from: usize,
    to: usize,
) -> Result<Matrix3<f64>, GraphError> {
    for index in [from, to] {
        if index >= graph.node_count() {
            return Err(GraphError::UnknownNode {
                index,
                nodes: graph.node_count(),
            });
        }
    }
    let z = graph.relative_pose(from, to);
    let jacobians = [
        (graph.free_index(from), -z.inverse().adjoint()),
        (graph.free_index(to), Matrix3::identity()),
    ];
    let n = factor.dim();
    // Columns of A_cᵀ, then Ω⁻¹ A_cᵀ.
    let mut cols = vec![vec![0.0; n]; 3];
    for (block, j) in &jacobians {
        if let Some(b) = block {
            for (r, col) in cols.iter_mut().enumerate() {
                for c in 0..3 {
                    col[3 * b + c] += j[(r, c)];
                }
            }
        }
    }
    let ac_t = cols.clone();
    for col in &mut cols {
        factor.solve(col);
    }
    Ok(Matrix3::from_fn(|p, q| dot(&ac_t[p], &cols[q])))
}

/// The information matrix with one more factor's blocks added, refactored:
/// the direct computation the determinant lemma must agree with.
pub fn log_det_with_factor(
    graph: &PoseGraph,
    from: usize,
    to: usize,
    information: &Information,
) -> Result<f64, GraphError> {
    let mut g = graph.clone();
    let z = g.relative_pose(from, to);
    g.add_factor(
        from,
        to,
        z,
        *information,
        crate::dopt::FactorKind::LoopClosure,
    )?;
    graph_log_det(&g)
}

/// A 1-σ covariance ellipse of a node's position: semi-axes in metres and
/// the major axis' angle in radians, for drawing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct CovarianceEllipse {
    pub x: f64,
    pub y: f64,
    pub semi_major: f64,
    pub semi_minor: f64,
    pub angle: f64,
}

/// The ellipse of a 2×2 position covariance centred at (x, y), by the closed
/// form of a symmetric 2×2 eigen-decomposition.
pub fn ellipse_from_covariance(x: f64, y: f64, cov: &Matrix2<f64>) -> CovarianceEllipse {
    let (a, b, c) = (cov[(0, 0)], 0.5 * (cov[(0, 1)] + cov[(1, 0)]), cov[(1, 1)]);
    let mean = 0.5 * (a + c);
    let radius = libm::hypot(0.5 * (a - c), b);
    let major = (mean + radius).max(0.0);
    let minor = (mean - radius).max(0.0);
    CovarianceEllipse {
        x,
        y,
        semi_major: f64::sqrt(major),
        semi_minor: f64::sqrt(minor),
        angle: 0.5 * libm::atan2(2.0 * b, a - c),
    }
}

/// One ellipse per node (the gauge's is a point), at the node's estimate.
pub fn covariance_ellipses(graph: &PoseGraph) -> Result<Vec<CovarianceEllipse>, GraphError> {
    let marginals = marginal_covariances(graph)?;
    Ok(graph
        .nodes()
        .iter()
        .zip(&marginals)
        .map(|(n, m)| {
            let xy = m.fixed_view::<2, 2>(0, 0).into_owned();
            ellipse_from_covariance(n.estimate.x, n.estimate.y, &xy)
        })
        .collect())
}

/// ln det of Ω_e itself: the per-factor term of the tree identity.
pub fn factor_log_det(information: &Information) -> Option<f64> {
    let l = information.cholesky()?.l();
    Some(2.0 * l.diagonal().iter().map(|v| libm::log(*v)).sum::<f64>())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dopt::{Scenario, ScenarioConfig};

    #[test]
    fn an_ellipse_follows_the_covariances_correlation() {
        // Eigenvalues 3 and 1, the major axis along the diagonal.
        let e = ellipse_from_covariance(1.0, 2.0, &Matrix2::new(2.0, 1.0, 1.0, 2.0));
        assert!((e.semi_major - 3f64.sqrt()).abs() < 1e-12, "{e:?}");
        assert!((e.semi_minor - 1.0).abs() < 1e-12, "{e:?}");
        assert!(
            (e.angle - core::f64::consts::FRAC_PI_4).abs() < 1e-12,
            "{e:?}"
        );
        assert_eq!((e.x, e.y), (1.0, 2.0));
        // Unequal variances, correlated: the closed form's every term.
        let e = ellipse_from_covariance(0.0, 0.0, &Matrix2::new(3.0, 0.5, 0.5, 1.0));
        let r = libm::hypot(1.0, 0.5);
        assert!((e.semi_major - f64::sqrt(2.0 + r)).abs() < 1e-12, "{e:?}");
        assert!((e.semi_minor - f64::sqrt(2.0 - r)).abs() < 1e-12, "{e:?}");
        assert!(
            (e.angle - 0.5 * libm::atan2(1.0, 2.0)).abs() < 1e-12,
            "{e:?}"
        );
        // Uncorrelated: the axes are the standard deviations.
        let e = ellipse_from_covariance(0.0, 0.0, &Matrix2::new(4.0, 0.0, 0.0, 1.0));
        assert_eq!((e.semi_major, e.semi_minor, e.angle), (2.0, 1.0, 0.0));
    }

    /// Each criterion on its own is the one `criteria` computes from one
    /// factorisation, bit for bit, on the scenario's three graphs.
    #[test]
    fn each_criterion_alone_is_the_one_criteria_gives() {
        let s = Scenario::run(&ScenarioConfig::default()).unwrap();
        for g in [&s.decision, &s.push_on.graph, &s.close_loop.graph] {
            let c = criteria(g).unwrap();
            assert_eq!(graph_log_det(g).unwrap().to_bits(), c.log_det.to_bits());
            assert_eq!(d_optimality(g).unwrap().to_bits(), c.d_opt.to_bits());
            assert_eq!(a_optimality(g).unwrap().to_bits(), c.a_opt.to_bits());
            assert_eq!(e_optimality(g).unwrap().to_bits(), c.e_opt.to_bits());
            assert!(c.d_opt > 1.0 && c.a_opt > 1.0 && c.e_opt > 0.0);
        }
    }
}
