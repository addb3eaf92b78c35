//! D-optimality: the pose graph's information matrix Ω as a decision variable in
//! active SLAM. The pose graph lists factors; `information` owns Ω (assembly,
//! envelope or sparse factor); `optimality` computes the criteria from it.

mod envelope;
mod g2o;
mod graph_optimizer;
mod information;
mod lanczos;
mod optimality;
mod ordering;
mod pose_graph;
mod scenario;
mod se2;
mod selected_inverse;
mod simulate;
mod sparse_cholesky;
mod trajectory;
mod worked_example;

pub use self::envelope::{envelope_entries, Envelope, EnvelopeFactor, MAX_ENVELOPE_ENTRIES};
pub use self::g2o::{read_g2o, write_g2o, G2oError};
pub use self::graph_optimizer::{
    chi2, error_jacobians, factor_error, optimize, rms_position_error, GaussNewton,
    OptimizationReport,
};
pub use self::information::{
    envelope_information_factor, factor_entries, factor_envelope, information_factor,
    information_factor_with, prefers_envelope, sparse_information_factor, FactorMethod,
    InformationFactor, ENVELOPE_ROW_AVERAGE, MAX_FACTOR_ENTRIES,
};
pub use self::lanczos::{
    smallest_eigenvalue, SmallestEigenvalue, LANCZOS_MAX_STEPS, LANCZOS_TOLERANCE,
};
pub(crate) use self::optimality::marginals_from;
pub use self::optimality::{
    a_opt_from, a_optimality, covariance_ellipses, criteria, d_opt_from_log_det, d_optimality,
    e_opt_from, e_optimality, ellipse_from_covariance, factor_log_det, graph_log_det,
    log_det_with_factor, loop_closure_increment, marginal_covariances, CovarianceEllipse, Criteria,
};
pub use self::ordering::approximate_minimum_degree;
pub use self::pose_graph::{
    information_from_sigmas, is_spd, Factor, FactorKind, GraphError, Information, Node, PoseGraph,
    Sigmas,
};
pub use self::scenario::{
    edge_views, scenario_csv, Branch, BranchKind, BranchSummary, EdgeView, LoopClosure, Scenario,
    ScenarioConfig, ScenarioRow, APARTMENT_HEIGHT, APARTMENT_WIDTH, BRANCH_STEPS,
    LOOP_SIGMA_THETA_MAX, LOOP_SIGMA_XY_MAX, ODOMETRY_SIGMA_THETA_MAX, ODOMETRY_SIGMA_XY_MAX,
};
pub use self::se2::{wrap_angle, Pose2};
pub use self::selected_inverse::SelectedInverse;
pub use self::simulate::{
    manhattan_world, noisy_measurement, random_odometry_chain, random_tree, simulate_odometry,
};
pub use self::sparse_cholesky::{factor_blocks, sparse_entries, SparseFactor, SparseFailure};
pub use self::worked_example::{
    worked_example, ChainRow, LoopClosureCheck, WorkedExample, CHAIN_SEED, CHAIN_STEPS,
};
