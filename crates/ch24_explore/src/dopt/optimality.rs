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
//! Ω is factored by an *envelope* (skyline) Cholesky over the node ordering:
//! row i of L is stored from its first non-zero column to the diagonal. An
//! odometry chain has a band of width 6, and each loop closure adds only one
//! long block row, so a chain with a few closures factors in time linear in its
//! length. No step depends on a runtime-dispatched kernel: the loops are plain
//! Rust and give the same bits on every target.

use nalgebra::{DMatrix, Matrix2, Matrix3, SymmetricEigen};
use serde::{Deserialize, Serialize};

use crate::dopt::{GraphError, Information, PoseGraph};

const COMPONENT: [&str; 3] = ["x", "y", "theta"];

/// The largest envelope a loaded graph may have (16 M entries, 128 MB of `f64`): chains with
/// loop closures stay far below it; only graphs with many long-range factors reach it.
pub const MAX_ENVELOPE_ENTRIES: usize = 1 << 24;

/// How many entries [`Envelope::for_blocks`] would store for this block profile.
pub fn envelope_entries(first_blocks: &[usize]) -> usize {
    // Block row b spans columns 3·first ..= 3b + r for its rows r = 0, 1, 2.
    first_blocks
        .iter()
        .enumerate()
        .map(|(b, &f)| 3 * 3 * (b - f) + 6)
        .sum()
}

/// A symmetric matrix stored by its lower envelope: row i holds columns
/// `first[i] ..= i`.
#[derive(Clone, Debug)]
pub struct Envelope {
    first: Vec<usize>,
    start: Vec<usize>,
    values: Vec<f64>,
}

impl Envelope {
    /// An all-zero envelope for 3×3 blocks whose block rows start at
    /// `first_blocks[b]` (≤ b).
    pub fn for_blocks(first_blocks: &[usize]) -> Self {
        let n = 3 * first_blocks.len();
        let mut first = Vec::with_capacity(n);
        let mut start = Vec::with_capacity(n + 1);
        let mut len = 0;
        for i in 0..n {
            let f = 3 * first_blocks[i / 3];
            first.push(f);
            start.push(len);
            len += i - f + 1;
        }
        start.push(len);
        Self {
            first,
            start,
            values: vec![0.0; len],
        }
    }

    pub fn dim(&self) -> usize {
        self.first.len()
    }

    /// Stored entries: the memory, and roughly the work, of the factorisation.
    pub fn stored(&self) -> usize {
        self.values.len()
    }

    fn row(&self, i: usize) -> &[f64] {
        &self.values[self.start[i]..self.start[i + 1]]
    }

    /// Adds a lower-triangle block (`row ≥ col`); on the diagonal only the
    /// lower half of `m` is used, since the matrix is symmetric.
    pub fn add_block(&mut self, row: usize, col: usize, m: &Matrix3<f64>) {
        for r in 0..3 {
            for c in 0..3 {
                let (i, j) = (3 * row + r, 3 * col + c);
                if j <= i {
                    let k = self.start[i] + (j - self.first[i]);
                    self.values[k] += m[(r, c)];
                }
            }
        }
    }

    /// Entry (i, j) of the symmetric matrix (zero outside the envelope).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if j > i { (j, i) } else { (i, j) };
        if j < self.first[i] {
            0.0
        } else {
            self.row(i)[j - self.first[i]]
        }
    }

    /// Whether entry (i, j) of the symmetric matrix lies inside the envelope.
    pub fn contains(&self, i: usize, j: usize) -> bool {
        let (i, j) = if j > i { (j, i) } else { (i, j) };
        j >= self.first[i]
    }

    /// Sets entry (i, j), j ≤ i, which must lie inside the envelope.
    fn set(&mut self, i: usize, j: usize, v: f64) {
        let k = self.start[i] + (j - self.first[i]);
        self.values[k] = v;
    }

    /// In-place row-oriented Cholesky; fill-in stays inside the envelope.
    /// A pivot that is not clearly positive returns its row.
    pub fn cholesky(mut self) -> Result<EnvelopeFactor, usize> {
        for i in 0..self.dim() {
            let fi = self.first[i];
            let (before, rest) = self.values.split_at_mut(self.start[i]);
            let row_i = &mut rest[..i - fi + 1];
            for j in fi..i {
                let fj = self.first[j];
                let row_j = &before[self.start[j]..self.start[j + 1]];
                let k0 = fi.max(fj);
                let dot = dot(&row_i[k0 - fi..j - fi], &row_j[k0 - fj..j - fj]);
                row_i[j - fi] = (row_i[j - fi] - dot) / row_j[j - fj];
            }
            let original = row_i[i - fi];
            let d = original - dot(&row_i[..i - fi], &row_i[..i - fi]);
            // Relative test: a pivot lost to cancellation is singularity, not information.
            if !(d.is_finite() && d > original.abs() * 1e-13 && d > 0.0) {
                return Err(i);
            }
            row_i[i - fi] = libm::sqrt(d);
        }
        Ok(EnvelopeFactor { l: self })
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |s, (x, y)| s + x * y)
}

/// The factor L of Ω = L Lᵀ, in the envelope of Ω.
#[derive(Clone, Debug)]
pub struct EnvelopeFactor {
    l: Envelope,
}

impl EnvelopeFactor {
    pub fn dim(&self) -> usize {
        self.l.dim()
    }

    fn diag(&self, i: usize) -> f64 {
        let row = self.l.row(i);
        row[row.len() - 1]
    }

    /// log det Ω = 2 Σ ln L_kk, in nats.
    pub fn log_det(&self) -> f64 {
        2.0 * (0..self.dim())
            .map(|i| libm::log(self.diag(i)))
            .sum::<f64>()
    }

    /// Solves L y = b in place, starting at row `from` (rows before it are zero).
    fn forward(&self, b: &mut [f64], from: usize) {
        for i in from..self.dim() {
            let fi = self.l.first[i].max(from);
            let row = self.l.row(i);
            let off = self.l.first[i];
            let s = dot(&row[fi - off..i - off], &b[fi..i]);
            b[i] = (b[i] - s) / self.diag(i);
        }
    }

    /// Solves Lᵀ x = y in place.
    fn backward(&self, y: &mut [f64]) {
        for i in (0..self.dim()).rev() {
            y[i] /= self.diag(i);
            let xi = y[i];
            let off = self.l.first[i];
            let row = self.l.row(i);
            for (k, l) in (off..i).zip(row) {
                y[k] -= l * xi;
            }
        }
    }

    /// Solves Ω x = b in place.
    pub fn solve(&self, b: &mut [f64]) {
        self.forward(b, 0);
        self.backward(b);
    }

    /// Ω⁻¹ at every position of Ω's envelope — every marginal block, and its
    /// trace — by Takahashi's recurrence on `Lᵀ Ω⁻¹ = L⁻¹`: for i ≤ j,
    /// `Z_ij = (δ_ij / L_ii − Σ_{k>i} L_ki Z_kj) / L_ii`, taken for i from the
    /// last row up. The sum only reaches rows k with `L_ki ≠ 0`, and the `Z_kj` it
    /// needs lie in the envelope again, so the work is that of the factorisation
    /// itself rather than one triangular solve per column.
    pub fn selected_inverse(&self) -> Envelope {
        let l = &self.l;
        let n = self.dim();
        // below[b]: the block rows B > b whose envelope reaches block column b.
        let mut below: Vec<Vec<usize>> = vec![Vec::new(); n / 3];
        for block in 0..n / 3 {
            for column in &mut below[l.first[3 * block] / 3..block] {
                column.push(block);
            }
        }
        let mut z = Envelope {
            first: l.first.clone(),
            start: l.start.clone(),
            values: vec![0.0; l.values.len()],
        };
        let mut reach = Vec::new();
        for i in (0..n).rev() {
            // The rows k > i of L's column i: the rest of i's own block, then the blocks below.
            let b = i / 3;
            reach.clear();
            reach.extend(i + 1..3 * b + 3);
            reach.extend(below[b].iter().flat_map(|&block| 3 * block..3 * block + 3));
            let lii = self.diag(i);
            let weighted = |z: &Envelope, j: usize| -> f64 {
                reach.iter().map(|&k| l.get(k, i) * z.get(k, j)).sum()
            };
            for &j in &reach {
                let v = -weighted(&z, j) / lii;
                z.set(j, i, v);
            }
            let v = (1.0 / lii - weighted(&z, i)) / lii;
            z.set(i, i, v);
        }
        z
    }
}

fn envelope_of(graph: &PoseGraph, blocks: &[(usize, usize, Matrix3<f64>)]) -> Envelope {
    let mut env = Envelope::for_blocks(&graph.envelope_first_blocks());
    for (r, c, b) in blocks {
        env.add_block(*r, *c, b);
    }
    env
}

/// Factors an envelope assembled for `graph`, turning a failed pivot into an
/// error that names the node and the component.
pub fn factor_envelope(graph: &PoseGraph, env: Envelope) -> Result<EnvelopeFactor, GraphError> {
    env.cholesky()
        .map_err(|row| GraphError::NotPositiveDefinite {
            node: graph.nodes()[graph.node_of_free(row / 3)].id,
            component: COMPONENT[row % 3],
        })
}

/// Checks connectivity, assembles Ω in its envelope and factors it.
pub fn information_factor(graph: &PoseGraph) -> Result<EnvelopeFactor, GraphError> {
    graph.check_connected()?;
    if graph.free_node_count() == 0 {
        return Err(GraphError::NoFreeNodes);
    }
    factor_envelope(graph, envelope_of(graph, &graph.information_blocks()))
}

/// log det Ω in nats (the chapter's `graph_log_det`).
pub fn log_det(graph: &PoseGraph) -> Result<f64, GraphError> {
    Ok(information_factor(graph)?.log_det())
}

/// Dopt = exp(log det / n) for an n-dimensional Ω.
pub fn d_opt_from_log_det(log_det: f64, n: usize) -> f64 {
    libm::exp(log_det / n as f64)
}

/// D-optimality: the geometric mean of Ω's eigenvalues.
pub fn d_optimality(graph: &PoseGraph) -> Result<f64, GraphError> {
    Ok(d_opt_from_log_det(log_det(graph)?, graph.dim()))
}

/// The 3×3 marginal covariance of every node (zero for the gauge, which is
/// held fixed), in node order.
pub fn marginal_covariances(graph: &PoseGraph) -> Result<Vec<Matrix3<f64>>, GraphError> {
    let factor = information_factor(graph)?;
    Ok(marginals_from(graph, &factor))
}

fn marginals_from(graph: &PoseGraph, factor: &EnvelopeFactor) -> Vec<Matrix3<f64>> {
    let z = factor.selected_inverse();
    (0..graph.node_count())
        .map(|node| match graph.free_index(node) {
            Some(b) => Matrix3::from_fn(|p, q| z.get(3 * b + p, 3 * b + q)),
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

fn a_opt_from(factor: &EnvelopeFactor) -> f64 {
    let z = factor.selected_inverse();
    let trace: f64 = (0..factor.dim()).map(|i| z.get(i, i)).sum();
    factor.dim() as f64 / trace
}

/// E-optimality, λ_min(Ω).
pub fn e_optimality(graph: &PoseGraph) -> Result<f64, GraphError> {
    let factor = information_factor(graph)?;
    Ok(e_opt_from(graph, &factor))
}

/// Below this dimension the dense symmetric eigen-solver is cheap and exact.
const DENSE_EIGEN_MAX_DIM: usize = 60;

fn e_opt_from(graph: &PoseGraph, factor: &EnvelopeFactor) -> f64 {
    if factor.dim() <= DENSE_EIGEN_MAX_DIM {
        if let Ok(omega) = graph.information_dense() {
            return SymmetricEigen::new(omega).eigenvalues.min();
        }
    }
    smallest_eigenvalue(factor)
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
        let norm = libm::sqrt(x.column(j).dot(&x.column(j)));
        if norm > 0.0 {
            x.column_mut(j).scale_mut(1.0 / norm);
        }
    }
    x
}

/// The four criteria of one graph, side by side.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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
    factor: &EnvelopeFactor,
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
    log_det(&g)
}

/// A 1-σ covariance ellipse of a node's position: semi-axes in metres and
/// the major axis' angle in radians, for drawing.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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
        semi_major: libm::sqrt(major),
        semi_minor: libm::sqrt(minor),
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
mod envelope_size_tests {
    use super::*;

    #[test]
    fn envelope_entries_counts_what_for_blocks_stores() {
        for first in [vec![0, 0, 1, 0], vec![0, 1, 2], vec![0, 0, 0, 0, 2]] {
            assert_eq!(
                envelope_entries(&first),
                Envelope::for_blocks(&first).stored()
            );
        }
    }
}
