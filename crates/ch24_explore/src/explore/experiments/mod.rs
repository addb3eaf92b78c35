//! The chapter's experiments over many runs: the ablation table of the three
//! policies, the stopping curve and its ε bands, and SLAM against ideal
//! localization.

mod ablation;
mod slam_comparison;
mod stopping;

pub(crate) use self::ablation::seed_jobs;
pub use self::ablation::{
    ablation, ablation_configured, ablation_of, ablation_under, aggregate, median, run_all,
    run_configured, run_one, runs_under, table_of, Ablation, AblationRow, AblationRun,
    DEFAULT_SEEDS, MAX_SEEDS,
};
pub use self::slam_comparison::{slam_comparison, SlamComparison, SlamRow};
pub use self::stopping::{
    stopping_chart, validate_epsilon, CurvePoint, DecisionRate, StopBand, StopPoint, StoppingChart,
    StoppingCurve,
};
