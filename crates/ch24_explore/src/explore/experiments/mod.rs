//! The chapter's experiments over many runs: the ablation table of the three
//! policies, the stopping curve and its ε bands, SLAM against ideal
//! localization, and exercise 5's search for runs where greed wins.

mod ablation;
mod greed;
mod runs;
mod slam_comparison;
mod stopping;

pub use self::ablation::{
    ablation, ablation_configured, ablation_csv, ablation_under, aggregate, median, runs_under,
    table_of, Ablation, AblationRow, ResolvedBand, DEFAULT_SEEDS, MAX_SEEDS,
};
pub use self::greed::{compare, crossings, greed_wins, lead, w_c_grid};
pub use self::greed::{ComparedRun, Comparison, Crossing, GreedWin, Lead, GREED_MARGIN};
pub(crate) use self::runs::{run_all, seed_jobs};
pub use self::runs::{run_configured, AblationRun};
pub use self::slam_comparison::{slam_comparison, SlamComparison, SlamRow};
pub use self::stopping::{
    stopping_chart, stopping_csv, validate_epsilon, CurvePoint, DecisionRate, StopBand, StopPoint,
    StoppingChart, StoppingCurve,
};
