//! Disambiguation Detour — active Markov localization: choosing a motion for what it will let the robot see.
//!
//! The robot stands in a [`Corridor`] whose doors repeat every 2.5 m, unsure
//! which of the start hypotheses it occupies. Each decision scores a small set
//! of candidate motions by exact enumeration of the door detector's answers:
//!
//! * `H(bel)` — entropy of the current belief;
//! * `H(bel_bar)` — entropy after pushing it through the motion model;
//! * `E_z[H(bel')]` — the detector's answers averaged over their forecast
//!   probabilities `p(z | a) = Σ_x p(z | x) bel_bar(x)`;
//! * `info_bits = H(bel_bar) − E_z[H(bel')]`, the mutual information between the
//!   pose and the reading, never negative;
//! * `net_bits = H(bel) − E_z[H(bel')]`, which is negative whenever the motion
//!   smears the belief more than the reading sharpens it. The two are reported
//!   separately on purpose: they answer different questions.
//!
//! The utility is `U = w_i·info_bits − w_c·C − w_t·T`, with `C` the metres
//! driven and `T` the metres still owed to the goal, measured from where the
//! most probable (MAP) hypothesis says the move ends. The entropy-greedy policy
//! takes the argmax of `U`; the goal-greedy policy always drives straight to the
//! goal under the MAP hypothesis. The lookahead policy ([`pomcp`], exercise 7)
//! searches over detour / direct / wait-and-scan with the same utility summed
//! over a horizon; the two-away layout ([`CorridorLayout::two_away`]) is the
//! corridor where depth 1 scores every first move at 0 bits.
//!
//! [`Detour`] is one seeded episode that a widget can step; [`run_trials`]
//! runs a seeded batch and folds it into a [`Digest`](crate::digest::Digest).

mod belief;
mod candidates;
mod config;
mod corridor;
mod detector;
mod episode;
mod errors;
pub mod pomcp;
mod trials;

pub use self::belief::{entropy_bits, Belief, MotionKernel};
pub use self::candidates::{
    argmax_utility, expected_gain, flip_noise, score_candidates, start_candidates, CandidateKind,
    CandidateScore, ExpectedGain, Policy, ROUNDOFF_BITS,
};
pub use self::config::{
    DetourConfig, Model, UtilityWeights, DEFAULT_BASE_SEED, DEFAULT_NOISE, MAX_NOISE, MAX_TRIALS,
};
pub use self::corridor::{Corridor, CorridorLayout, Feature, LayoutName};
pub use self::detector::DoorDetector;
pub use self::episode::{Detour, StepRecord, TrialOutcome};
pub use self::errors::DetourError;
pub use self::pomcp::{MacroAction, PomcpDecision, PomcpParams, RootValue};
pub use self::trials::{run_trials, trials_csv, TrialSummary};
