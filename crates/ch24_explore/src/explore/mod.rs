//! Frontier Chaser: a robot maps an unknown apartment by choosing where to look next
//! (frontiers, expected information gain, the utility `U = w_I·I − w_C·C`), with the
//! ablation table over the three policies and the stopping curve.

mod ablation;
mod blacklist;
mod config;
mod explorer;
mod frontier;
mod graph_gain;
mod grid;
mod info_gain;
mod lawnmower;
mod localization;
mod nav_field;
mod pgm;
mod policy;
mod robustness;
mod sensor;
mod slam;
mod slam_ablation;
mod stopping;
mod trace;
mod utility;
mod world;

pub use self::ablation::{
    ablation, ablation_configured, ablation_of, ablation_under, aggregate, median, run_all,
    run_configured, run_one, runs_under, table_of, Ablation, AblationRow, AblationRun,
    DEFAULT_SEEDS, MAX_SEEDS,
};
pub use self::blacklist::{apply_min_distance, Blacklist, BlacklistRule, Listed};
pub use self::config::{
    Config, D_MIN_MAX, HYSTERESIS_MAX, W_C_DEFAULT, W_C_MAX, W_C_MIN, W_C_STEP,
};
pub use self::explorer::Explorer;
pub use self::frontier::{detect_frontiers, frontier_mask, split_frontier, Frontier};
pub use self::graph_gain::{loop_candidates, GraphGainModel, Prediction, LOOP_CANDIDATES};
pub(crate) use self::grid::LineTable;
pub use self::grid::{
    binary_entropy, bresenham, log_odds_of, probability, Bresenham, CellClass, ClassThresholds,
    OccGrid, LOG_ODDS_CLAMP, NEIGHBOURS8, RESOLUTION,
};
pub use self::info_gain::{
    cell_mutual_information, expected_gain, observe, ray_info_gain, CellGain, InfoGainEstimator,
    Observation, RayGain, MIN_REACH,
};
pub use self::lawnmower::boustrophedon;
pub use self::localization::{
    validate_w_g, Localization, OdometryNoise, SlamParams, W_G_DEFAULT, W_G_MAX, W_G_MIN, W_G_STEP,
};
pub use self::nav_field::NavField;
pub use self::pgm::{belief_from_pgm, parse_pgm, trinary, Pgm, Trinary};
pub use self::policy::Policy;
pub use self::robustness::{Robustness, INFLATION_MAX, SPLIT_CELLS_MAX};
pub use self::sensor::{
    beam_bearing, beam_end, integrate_scan, integrate_scan_into, simulate_scan, Beam, InverseModel,
    Pose, RangeSensor, Scan, ScanScratch, SensingParams,
};
pub use self::slam::{map_error_cells, Closure, Slam};
pub use self::slam_ablation::{slam_comparison, SlamComparison, SlamRow};
pub use self::stopping::{
    stopping_chart, validate_epsilon, CurvePoint, DecisionRate, StopBand, StopPoint, StoppingChart,
    StoppingCurve,
};
pub use self::trace::{Decision, SlamSummary, StopReason, Summary, TracePoint};
pub use self::utility::{
    gain_rate, region_target, score_candidates, sort_candidates, Candidate, UtilityWeights,
};
pub use self::world::{MapError, World, APARTMENT, APARTMENT_WINDOWS, MAX_SIDE};
