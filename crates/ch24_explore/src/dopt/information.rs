//! The information matrix Ω of a pose graph, owned here: the pose graph lists its
//! factors, this module assembles `Ω = Σ A_eᵀ Ω_e A_e` over the free nodes (the
//! gauge's rows and columns deleted), lays it out in its envelope and factors it;
//! `optimality` computes the criteria from the factor.
//!
//! Two factorisations, one entry point ([`information_factor`]) choosing: the
//! envelope below, for the graphs whose envelope is narrow (chains with a few
//! closures, every graph of the chapter's figures), and the sparse Cholesky in
//! approximate-minimum-degree order (`sparse_cholesky`) for the rest, where long loop
//! closures make the envelope nearly dense. The envelope factor itself is in
//! `envelope`.
//!

use nalgebra::{DMatrix, Matrix3};

use crate::dopt::envelope::{envelope_entries, Envelope, EnvelopeFactor, MAX_ENVELOPE_ENTRIES};
use crate::dopt::sparse_cholesky::{
    blocks_within, factor_blocks, sparse_entries, SparseFactor, SparseFailure,
};
use crate::dopt::{GraphError, Information, PoseGraph};

const COMPONENT: [&str; 3] = ["x", "y", "theta"];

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
            Self::Envelope(f) => f.stored(),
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
mod tests {
    use super::*;
    use crate::dopt::{FactorKind, Pose2};

    /// A chain of `n` odometry steps; each node from `star_from` on is also
    /// joined to node 1 by a loop closure.
    fn chain(n: usize, star_from: usize) -> PoseGraph {
        let info = Information::identity() * 400.0;
        let mut g = PoseGraph::new(Pose2::new(0.0, 0.0, 0.0));
        for _ in 0..n {
            g.add_odometry(Pose2::new(0.5, 0.0, 0.1), info).unwrap();
        }
        for k in star_from.max(3)..=n {
            let z = g.nodes()[1].estimate.between(&g.nodes()[k].estimate);
            g.add_factor(1, k, z, info, FactorKind::LoopClosure)
                .unwrap();
        }
        g
    }

    #[test]
    fn a_factor_stores_the_entries_its_profile_or_ordering_predicts() {
        // A chain with a few closures stays on the envelope; a star goes sparse.
        for (g, envelope) in [(chain(40, 35), true), (chain(400, 1), false)] {
            assert_eq!(prefers_envelope(&g), envelope);
            let f = information_factor(&g).unwrap();
            assert_eq!(matches!(f, InformationFactor::Envelope(_)), envelope);
            assert_eq!(f.entries(), factor_entries(&g).unwrap());
            assert!(f.entries() > f.dim(), "more than the diagonal");
        }
    }

    #[test]
    fn an_envelope_past_its_limit_is_refused_before_it_is_built() {
        // Every node joined to node 1: each row of the envelope runs back to it,
        // about 9 n² / 2 entries, over 2^24 at n = 2000.
        let g = chain(2000, 1);
        let predicted = envelope_entries(&g.envelope_first_blocks());
        assert!(predicted > MAX_ENVELOPE_ENTRIES);
        match envelope_information_factor(&g) {
            Err(GraphError::FactorTooLarge { entries, limit }) => {
                assert_eq!((entries, limit), (predicted, MAX_ENVELOPE_ENTRIES));
            }
            other => panic!(
                "expected FactorTooLarge, got {:?}",
                other.map(|f| f.stored())
            ),
        }
        assert!(envelope_information_factor(&chain(40, 35)).is_ok());
    }
}
