//! Seeded batches of episodes, summarised and folded into a digest.

use crate::detour::candidates::Policy;
use crate::detour::config::{DetourConfig, MAX_TRIALS};
use crate::detour::episode::Detour;
use crate::detour::errors::DetourError;
use crate::detour::LayoutName;
use crate::digest::Digest;
use crate::table::Csv;
use serde::{Deserialize, Serialize};

/// A seeded batch, summarised.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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

/// Batches of one setting (each policy's, say) as CSV, one row per batch:
/// what the widget's trial panel saves and `disambiguation_detour --csv`
/// prints.
pub fn trials_csv(layout: LayoutName, base_seed: u64, batches: &[TrialSummary]) -> String {
    let mut t = Csv::new(&[
        "policy",
        "layout",
        "noise",
        "base_seed",
        "trials",
        "successes",
        "success_rate",
        "mean_steps",
        "digest",
    ]);
    for b in batches {
        t.row(vec![
            b.policy.name().into(),
            layout.name().into(),
            b.noise.into(),
            base_seed.into(),
            b.trials.into(),
            b.successes.into(),
            b.success_rate.into(),
            b.mean_steps.into(),
            b.digest.as_str().into(),
        ]);
    }
    t.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_batch_is_one_csv_row_with_its_setting() {
        let config = DetourConfig::default();
        let b = run_trials(&config, 4, Policy::GoalGreedy, 24).unwrap();
        let csv = trials_csv(LayoutName::Chapter, 24, std::slice::from_ref(&b));
        let row = csv.lines().nth(1).unwrap();
        assert_eq!(
            row,
            format!(
                "goal_greedy,chapter,{},24,4,{},{},{},{}",
                config.noise, b.successes, b.success_rate, b.mean_steps, b.digest
            )
        );
    }
}
