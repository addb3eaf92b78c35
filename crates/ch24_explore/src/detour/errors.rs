//! Why the Disambiguation Detour refuses a configuration or a request.

use crate::detour::config::MAX_TRIALS;
use crate::detour::corridor::LayoutName;
use crate::detour::pomcp::{MAX_DEPTH, MAX_SIMULATIONS};
use crate::detour::Policy;
use crate::digest::NanInDigest;
use std::fmt;

/// Why a configuration or a request was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum DetourError {
    NoiseOutOfRange(f64),
    SlipOutOfRange(f64),
    BadWeight { name: &'static str, value: f64 },
    BadTolerance(f64),
    ZeroStepCap,
    ZeroTrials,
    TooManyTrials(usize),
    StartOutOfRange { index: usize, hypotheses: usize },
    Corridor(String),
    UnknownLayout(String),
    UnknownPolicy(String),
    PomcpSimulations(usize),
    PomcpDepth(usize),
    PomcpExploration(f64),
    Nan(NanInDigest),
}

fn names(all: impl IntoIterator<Item = &'static str>) -> String {
    all.into_iter().collect::<Vec<_>>().join(", ")
}

impl fmt::Display for DetourError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoiseOutOfRange(v) => {
                write!(f, "detector noise must be a number in 0..=0.5, got {v}")
            }
            Self::SlipOutOfRange(v) => {
                write!(f, "motion slip must be a number in 0..=0.5, got {v}")
            }
            Self::BadWeight { name, value } => {
                write!(
                    f,
                    "weight {name} must be finite and non-negative, got {value}"
                )
            }
            Self::BadTolerance(v) => {
                write!(
                    f,
                    "success tolerance must be finite and non-negative, got {v}"
                )
            }
            Self::ZeroStepCap => write!(f, "the step cap must be at least one decision"),
            Self::ZeroTrials => write!(f, "a trial batch needs at least one trial"),
            Self::TooManyTrials(n) => {
                write!(f, "a trial batch runs at most {MAX_TRIALS} trials, got {n}")
            }
            Self::StartOutOfRange { index, hypotheses } => write!(
                f,
                "start hypothesis {index} does not exist (there are {hypotheses})"
            ),
            Self::Corridor(why) => write!(f, "invalid corridor: {why}"),
            Self::UnknownLayout(name) => write!(
                f,
                "layout must be one of {}, got {name:?}",
                names(LayoutName::ALL.map(LayoutName::name))
            ),
            Self::UnknownPolicy(name) => write!(
                f,
                "policy must be one of {}, got {name:?}",
                names(Policy::ALL.map(Policy::name))
            ),
            Self::PomcpSimulations(n) => write!(
                f,
                "POMCP simulations per decision must be in 1..={MAX_SIMULATIONS}, got {n}"
            ),
            Self::PomcpDepth(d) => {
                write!(f, "POMCP search depth must be in 1..={MAX_DEPTH}, got {d}")
            }
            Self::PomcpExploration(c) => write!(
                f,
                "POMCP exploration constant must be finite and non-negative, got {c}"
            ),
            Self::Nan(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for DetourError {}
