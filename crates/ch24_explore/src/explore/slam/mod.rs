//! Active SLAM in the Frontier Chaser: the robot localised by a pose graph
//! that drifts between loop closures, and the graph term `w_G·G` of the
//! utility, which predicts how a candidate's path would change the graph's
//! D-optimality. (The D-optimality widget's own scenario, push on or close the
//! loop, is [`crate::dopt::Scenario`].)

mod back_end;
mod graph_gain;
mod localization;
mod localizer;
mod recast;

pub use self::back_end::{map_error_cells, Closure, Slam};
pub use self::graph_gain::{loop_candidates, GraphGainModel, Prediction, LOOP_CANDIDATES};
pub use self::localization::{
    validate_w_g, Localization, OdometryNoise, SlamParams, W_G_DEFAULT, W_G_MAX, W_G_MIN, W_G_STEP,
};
pub(crate) use self::localizer::Localizer;
