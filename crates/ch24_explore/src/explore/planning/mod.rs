//! Planning, the chapter's decision: frontier regions, the navigation field's
//! cost to reach them, the expected information gain of a scan from there,
//! and the utility `U = w_I·I + w_G·G − w_C·C` that ranks the candidates; the
//! policies, and the lawnmower's scripted sweep for comparison.

mod frontier;
mod info_gain;
mod lawnmower;
mod nav_field;
mod policy;
mod utility;

pub(crate) use self::frontier::frontier_near;
pub use self::frontier::{detect_frontiers, frontier_mask, split_frontier, Frontier};
pub use self::info_gain::{
    cell_mutual_information, expected_gain, observe, ray_info_gain, CellGain, InfoGainEstimator,
    Observation, RayGain, SensingParams, MIN_REACH,
};
pub use self::lawnmower::boustrophedon;
pub(crate) use self::lawnmower::Lawnmower;
pub use self::nav_field::NavField;
pub use self::policy::Policy;
pub use self::utility::{
    gain_rate, region_target, score_candidates, sort_candidates, Candidate, UtilityWeights,
};
