//! The chapter's worked numbers for D-optimality, recomputed on our own seeded
//! chains: log det Ω grows by the same amount per odometry edge, and one loop
//! closure adds what the determinant lemma predicts.

use serde::{Deserialize, Serialize};

use crate::dopt::{
    d_opt_from_log_det, factor_log_det, graph_log_det, information_from_sigmas,
    loop_closure_increment, random_odometry_chain, FactorKind, GraphError, PoseGraph,
};
use crate::rng::SeededRng;

/// One row of the chapter's chain table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChainRow {
    pub steps: usize,
    pub free_nodes: usize,
    pub factors: usize,
    pub log_det: f64,
    pub d_opt: f64,
}

/// The table's last row: one loop closure on a 12-step chain, measured by
/// refactoring and by the determinant lemma.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LoopClosureCheck {
    /// Seed of the chain stream; the closure's chain is its fourth draw,
    /// after the 2-, 5- and 12-step chains of the table.
    pub chain_seed: u64,
    pub steps: usize,
    pub from: usize,
    pub to: usize,
    /// log det after − log det before, both by Cholesky.
    pub increment: f64,
    /// log det(I + Ω_c A_c Ω⁻¹ A_cᵀ).
    pub closed_form: f64,
    pub log_det_after: f64,
    pub d_opt_after: f64,
}

/// The chapter's worked numbers, recomputed on our own seeded chains.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorkedExample {
    /// log det Ω_e of one odometry factor, σ = (0.05 m, 0.05 m, 0.03 rad).
    pub per_edge_log_det: f64,
    pub chains: Vec<ChainRow>,
    pub loop_closure: LoopClosureCheck,
}

/// The chain lengths of the chapter's table.
pub const CHAIN_STEPS: [usize; 3] = [2, 5, 12];
/// The seed our documented chains are drawn from.
pub const CHAIN_SEED: u64 = 24;

fn chain_row(graph: &PoseGraph) -> Result<ChainRow, GraphError> {
    let c = graph_log_det(graph)?;
    Ok(ChainRow {
        steps: graph.factors().len(),
        free_nodes: graph.free_node_count(),
        factors: graph.factors().len(),
        log_det: c,
        d_opt: d_opt_from_log_det(c, graph.dim()),
    })
}

/// Random-shaped chains of odometry factors with σ = (0.05, 0.05, 0.03), and
/// a loop closure with σ = (0.05, 0.05, 0.02) from node 0 to node 12,
/// measured noise-free (so it adds information without moving the estimate).
pub fn worked_example(chain_seed: u64) -> Result<WorkedExample, GraphError> {
    let odometry_info = information_from_sigmas(0.05, 0.05, 0.03)?;
    let per_edge_log_det = factor_log_det(&odometry_info)
        .ok_or(GraphError::InformationNotPositiveDefinite { from: 0, to: 1 })?;
    let mut stream = SeededRng::new(chain_seed);
    let chains = CHAIN_STEPS
        .iter()
        .map(|&steps| chain_row(&random_odometry_chain(steps, &odometry_info, &mut stream)?))
        .collect::<Result<Vec<_>, _>>()?;
    let mut g = random_odometry_chain(12, &odometry_info, &mut stream)?;
    let omega_c = information_from_sigmas(0.05, 0.05, 0.02)?;
    let before = graph_log_det(&g)?;
    let closed_form = loop_closure_increment(&g, 0, 12, &omega_c)?;
    let z = g.relative_pose(0, 12);
    g.add_factor(0, 12, z, omega_c, FactorKind::LoopClosure)?;
    let after = graph_log_det(&g)?;
    Ok(WorkedExample {
        per_edge_log_det,
        chains,
        loop_closure: LoopClosureCheck {
            chain_seed,
            steps: 12,
            from: 0,
            to: 12,
            increment: after - before,
            closed_form,
            log_det_after: after,
            d_opt_after: d_opt_from_log_det(after, g.dim()),
        },
    })
}
