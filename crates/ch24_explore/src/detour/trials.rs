//! Seeded batches of episodes, summarised and folded into a digest.

use crate::detour::candidates::Policy;
use crate::detour::config::{DetourConfig, MAX_TRIALS};
use crate::detour::episode::Detour;
use crate::detour::errors::DetourError;
use crate::digest::Digest;
use serde::Serialize;

/// A seeded batch, summarised.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct TrialSummary {
    pub policy: Policy,
    pub noise: f64,
    pub trials: usize,
    pub successes: usize,
    pub success_rate: f64,
    pub mean_steps: f64,
    /// FNV-1a over every trial's trajectory and outcome, 16 hex digits.
    pub digest: String,
}

/// Runs `n` episodes with seeds `base_seed, base_seed + 1, …` (wrapping).
pub fn run_trials(
    config: &DetourConfig,
    n: usize,
    policy: Policy,
    base_seed: u64,
) -> Result<TrialSummary, DetourError> {
    if n == 0 {
        return Err(DetourError::ZeroTrials);
    }
    if n > MAX_TRIALS {
        return Err(DetourError::TooManyTrials(n));
    }
    config.validate()?;
    let mut digest = Digest::new();
    digest.str(policy.name()).usize(n).f64(config.noise);
    let (mut successes, mut steps) = (0usize, 0usize);
    for i in 0..n {
        let seed = base_seed.wrapping_add(i as u64);
        let mut episode = Detour::new(config.clone(), seed)?;
        let outcome = episode.run(policy);
        successes += usize::from(outcome.success);
        steps += outcome.steps;
        digest
            .u64(episode.digest()?)
            .usize(outcome.steps)
            .bool(outcome.arrived)
            .bool(outcome.success);
    }
    Ok(TrialSummary {
        policy,
        noise: config.noise,
        trials: n,
        successes,
        success_rate: successes as f64 / n as f64,
        mean_steps: steps as f64 / n as f64,
        digest: digest.hex().map_err(DetourError::Nan)?,
    })
}
