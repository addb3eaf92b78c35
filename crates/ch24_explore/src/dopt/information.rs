//! The information matrix Ω of a pose graph, owned here: the pose graph lists its
//! factors, this module assembles `Ω = Σ A_eᵀ Ω_e A_e` over the free nodes (the
//! gauge's rows and columns deleted), lays it out in its envelope and factors it;
//! `optimality` computes the criteria from the factor.
//!
//! Two factorisations, one entry point ([`information_factor`]) choosing: the
//! envelope below, for the graphs whose envelope is narrow (chains with a few
//! closures, every graph of the chapter's figures), and the sparse Cholesky in
//! approximate-minimum-degree order (`sparse_cholesky`) for the rest, where long loop
//! closures make the envelope nearly dense.
//!
//! Ω is factored by an *envelope* (skyline) Cholesky over the node ordering:
//! row i of L is stored from its first non-zero column to the diagonal. An
//! odometry chain has a band of width 6, and each loop closure adds only one
//! long block row, so a chain with a few closures factors in time linear in its
//! length. No step depends on a runtime-dispatched kernel: the loops are plain
//! Rust and give the same bits on every target.

use nalgebra::{DMatrix, Matrix3};

use crate::dopt::sparse_cholesky::{
    blocks_within, factor_blocks, sparse_entries, SparseFactor, SparseFailure,
};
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
            row_i[i - fi] = f64::sqrt(d);
        }
        Ok(EnvelopeFactor { l: self })
    }
}

/// `Σ aᵢbᵢ`, folded left to right (the order the factor and the criteria both rely on).
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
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
pub fn envelope_information_factor(graph: &PoseGraph) -> Result<EnvelopeFactor, GraphError> {
    graph.check_connected()?;
    if graph.free_node_count() == 0 {
        return Err(GraphError::NoFreeNodes);
    }
    let entries = envelope_entries(&graph.envelope_first_blocks());
    if entries > MAX_ENVELOPE_ENTRIES {
        return Err(GraphError::FactorTooLarge {
            entries,
            limit: MAX_ENVELOPE_ENTRIES,
        });
    }
    factor_envelope(graph, envelope_of(graph, &graph.information_blocks()))
}

/// Which factorisation of Ω to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FactorMethod {
    /// The envelope when its rows average at most [`ENVELOPE_ROW_AVERAGE`] entries,
    /// else the sparse factor.
    Auto,
    Envelope,
    Sparse,
}

/// `Auto` keeps the envelope while its rows average at most this many entries (16
/// blocks): there its tight row loop beats ordering and symbolic analysis, and the
/// chapter's graphs, whose digests are fixed, all stay on it.
pub const ENVELOPE_ROW_AVERAGE: usize = 48;

/// Whether `Auto` factors this graph by its envelope.
pub fn prefers_envelope(graph: &PoseGraph) -> bool {
    let entries = envelope_entries(&graph.envelope_first_blocks());
    entries <= ENVELOPE_ROW_AVERAGE * graph.dim() && entries <= MAX_ENVELOPE_ENTRIES
}

/// The factor of Ω, by whichever method produced it.
#[derive(Clone, Debug)]
pub enum InformationFactor {
    Envelope(EnvelopeFactor),
    Sparse(SparseFactor),
}

impl InformationFactor {
    pub fn dim(&self) -> usize {
        match self {
            Self::Envelope(f) => f.dim(),
            Self::Sparse(f) => f.dim(),
        }
    }

    /// log det Ω, in nats.
    pub fn log_det(&self) -> f64 {
        match self {
            Self::Envelope(f) => f.log_det(),
            Self::Sparse(f) => f.log_det(),
        }
    }

    /// Solves Ω x = b in place.
    pub fn solve(&self, b: &mut [f64]) {
        match self {
            Self::Envelope(f) => f.solve(b),
            Self::Sparse(f) => f.solve(b),
        }
    }

    /// Scalar entries the factor stores.
    pub fn entries(&self) -> usize {
        match self {
            Self::Envelope(f) => f.l.stored(),
            Self::Sparse(f) => f.entries(),
        }
    }
}

/// Ω's factor by the method [`FactorMethod::Auto`] picks: the one entry point of
/// the criteria.
pub fn information_factor(graph: &PoseGraph) -> Result<InformationFactor, GraphError> {
    information_factor_with(graph, FactorMethod::Auto)
}

/// Ω's factor by the given method.
pub fn information_factor_with(
    graph: &PoseGraph,
    method: FactorMethod,
) -> Result<InformationFactor, GraphError> {
    let envelope = match method {
        FactorMethod::Auto => prefers_envelope(graph),
        FactorMethod::Envelope => true,
        FactorMethod::Sparse => false,
    };
    if envelope {
        envelope_information_factor(graph).map(InformationFactor::Envelope)
    } else {
        sparse_information_factor(graph).map(InformationFactor::Sparse)
    }
}

/// The scalar entries of the factor [`information_factor`] would build, from the
/// profile or the ordering alone (no numeric work); `FactorTooLarge` past the limit.
pub fn factor_entries(graph: &PoseGraph) -> Result<usize, GraphError> {
    if prefers_envelope(graph) {
        return Ok(envelope_entries(&graph.envelope_first_blocks()));
    }
    let n = graph.free_node_count();
    factor_blocks(
        &graph.free_adjacency(),
        blocks_within(n, MAX_FACTOR_ENTRIES),
    )
    .map(|blocks| sparse_entries(n, blocks))
    .map_err(|blocks| GraphError::FactorTooLarge {
        entries: sparse_entries(n, blocks),
        limit: MAX_FACTOR_ENTRIES,
    })
}

/// The largest sparse factor a graph may have, in scalar entries (128 MB of `f64`, as the
/// envelope's limit).
pub const MAX_FACTOR_ENTRIES: usize = 1 << 24;

/// Checks connectivity, assembles Ω's blocks and factors them by the sparse
/// Cholesky in approximate-minimum-degree order.
pub fn sparse_information_factor(graph: &PoseGraph) -> Result<SparseFactor, GraphError> {
    graph.check_connected()?;
    sparse_factor_of(graph, &graph.information_blocks())
}

/// The sparse factor of the matrix with these lower blocks over `graph`'s
/// free nodes (Ω itself, or Gauss–Newton's Hessian at other estimates).
pub(crate) fn sparse_factor_of(
    graph: &PoseGraph,
    blocks: &[(usize, usize, Matrix3<f64>)],
) -> Result<SparseFactor, GraphError> {
    if graph.free_node_count() == 0 {
        return Err(GraphError::NoFreeNodes);
    }
    SparseFactor::new(
        graph.free_node_count(),
        &graph.free_adjacency(),
        blocks,
        MAX_FACTOR_ENTRIES,
    )
    .map_err(|failure| match failure {
        SparseFailure::Pivot { block, component } => GraphError::NotPositiveDefinite {
            node: graph.nodes()[graph.node_of_free(block)].id,
            component: COMPONENT[component],
        },
        SparseFailure::TooLarge { entries } => GraphError::FactorTooLarge {
            entries,
            limit: MAX_FACTOR_ENTRIES,
        },
    })
}

/// Ω's blocks and profile, from the factors the graph lists.
impl PoseGraph {
    /// For each free block, the smallest free block it shares a factor with
    /// (itself if none is smaller): the envelope's row profile.
    pub fn envelope_first_blocks(&self) -> Vec<usize> {
        let mut first: Vec<usize> = (0..self.free_node_count()).collect();
        for f in self.factors() {
            if let (Some(a), Some(b)) = (self.free_index(f.from), self.free_index(f.to)) {
                let (hi, lo) = if a > b { (a, b) } else { (b, a) };
                first[hi] = first[hi].min(lo);
            }
        }
        first
    }

    /// For each free block, the free blocks it shares a factor with: the block
    /// graph the ordering works on.
    pub fn free_adjacency(&self) -> Vec<Vec<usize>> {
        let mut adj = vec![Vec::new(); self.free_node_count()];
        for f in self.factors() {
            if let (Some(a), Some(b)) = (self.free_index(f.from), self.free_index(f.to)) {
                adj[a].push(b);
                adj[b].push(a);
            }
        }
        adj
    }

    /// Lower-triangle block contributions `(row, col, block)`, row ≥ col, of
    /// Ω = Σ A_eᵀ Ω_e A_e over the free nodes, with the chapter's Jacobians.
    /// Blocks in the gauge's row or column are deleted.
    pub fn information_blocks(&self) -> Vec<(usize, usize, Matrix3<f64>)> {
        let mut out = Vec::with_capacity(3 * self.factors().len());
        for f in self.factors() {
            let (ji, jj) = self.factor_jacobians(f);
            push_factor_blocks(
                &mut out,
                self.free_index(f.from),
                self.free_index(f.to),
                &ji,
                &jj,
                &f.information(),
            );
        }
        out
    }

    /// Ω as a dense matrix, for small graphs, tests and the eigen-solver.
    pub fn information_dense(&self) -> Result<DMatrix<f64>, GraphError> {
        self.check_connected()?;
        let n = self.dim();
        let mut omega = DMatrix::zeros(n, n);
        for (r, c, b) in self.information_blocks() {
            for i in 0..3 {
                for j in 0..3 {
                    omega[(3 * r + i, 3 * c + j)] += b[(i, j)];
                    if r != c {
                        omega[(3 * c + j, 3 * r + i)] += b[(i, j)];
                    }
                }
            }
        }
        Ok(omega)
    }
}

/// Appends one factor's `JᵀΩJ` blocks (lower triangle only) for free indices
/// `a` (tail) and `b` (head); a `None` index is the gauge and is dropped.
pub(crate) fn push_factor_blocks(
    out: &mut Vec<(usize, usize, Matrix3<f64>)>,
    a: Option<usize>,
    b: Option<usize>,
    ja: &Matrix3<f64>,
    jb: &Matrix3<f64>,
    omega: &Information,
) {
    if let Some(a) = a {
        out.push((a, a, ja.transpose() * omega * ja));
    }
    if let Some(b) = b {
        out.push((b, b, jb.transpose() * omega * jb));
    }
    if let (Some(a), Some(b)) = (a, b) {
        if a > b {
            out.push((a, b, ja.transpose() * omega * jb));
        } else {
            out.push((b, a, jb.transpose() * omega * ja));
        }
    }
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
