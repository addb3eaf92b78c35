//! A seeded run to its end, and many of them shared among the machine's
//! threads: the runs every experiment (the ablation table, SLAM against ideal
//! localization) is made of.

use core::ops::RangeInclusive;
use core::sync::atomic::{AtomicUsize, Ordering};

use serde::{Deserialize, Serialize};

use crate::explore::{resolved_at, Config, Explorer, Summary, World};

/// One run of the ablation: its summary (the `--json` line) and the two
/// step counts the table's stall column needs. It reads back from its JSON
/// (the page's workers send their shares of a table's runs to [`table_of`](crate::explore::table_of)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct AblationRun {
    #[serde(flatten)]
    pub summary: Summary,
    /// Steps spent rescanning in place (the target under the wheels).
    pub stall_steps: usize,
    /// All steps, moves and rescans.
    pub steps: usize,
    /// Cells resolved after 0, 1, 2, … whole metres driven, to the run's end:
    /// what the table's figure takes the quartiles of.
    pub resolved_by_metre: Vec<f64>,
}
impl AblationRun {
    /// A finished run's row: its summary, step counts and curve.
    pub fn of(e: &Explorer, summary: Summary) -> Self {
        let metres = libm::floor(e.distance_m()) as usize;
        Self {
            summary,
            stall_steps: e.stall_steps(),
            steps: e.steps(),
            resolved_by_metre: (0..=metres)
                .map(|k| resolved_at(e.trace(), k as f64))
                .collect(),
        }
    }
}

/// One seeded run of any configuration, to its end.
pub fn run_configured(world: &World, config: Config, seed: u64) -> Result<AblationRun, String> {
    let mut e = Explorer::new(world.clone(), config, seed)?;
    let summary = e.run_to_end();
    Ok(AblationRun::of(&e, summary))
}

/// Every job's run (a configuration and a seed), in the jobs' order.
///
/// Natively the runs are shared among the machine's threads, as the page's
/// workers share a table's runs, but a run at a time: each thread takes the
/// next job not yet taken. A run reads only the world, its configuration and
/// its seed, so the result is the one the runs give one after another, bit for
/// bit, and so is the error (the first job's, in order, that fails; the jobs
/// after it still run). Where the standard library knows of no threads
/// (wasm32), one thread runs them all.
pub(crate) fn run_all(world: &World, jobs: &[(Config, u64)]) -> Result<Vec<AblationRun>, String> {
    let threads = if jobs.len() > 1 {
        std::thread::available_parallelism().map_or(1, usize::from)
    } else {
        1
    };
    run_on(world, jobs, threads)
}

/// The jobs of [`run_all`] for every seed in `seeds` under each configuration,
/// configuration by configuration.
pub(crate) fn seed_jobs<'a>(
    configs: impl IntoIterator<Item = &'a Config>,
    seeds: RangeInclusive<u64>,
) -> Vec<(Config, u64)> {
    configs
        .into_iter()
        .flat_map(|c| seeds.clone().map(move |seed| (c.clone(), seed)))
        .collect()
}

/// [`run_all`] on at most `threads` threads.
pub(super) fn run_on(
    world: &World,
    jobs: &[(Config, u64)],
    threads: usize,
) -> Result<Vec<AblationRun>, String> {
    let threads = threads.min(jobs.len());
    if threads <= 1 {
        return jobs
            .iter()
            .map(|(config, seed)| run_configured(world, config.clone(), *seed))
            .collect();
    }
    let next = AtomicUsize::new(0);
    let mut done: Vec<(usize, Result<AblationRun, String>)> = std::thread::scope(|s| {
        let worker = || {
            let mut mine = Vec::new();
            loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some((config, seed)) = jobs.get(k) else {
                    return mine;
                };
                mine.push((k, run_configured(world, config.clone(), *seed)));
            }
        };
        let handles: Vec<_> = (0..threads).map(|_| s.spawn(worker)).collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
            .collect()
    });
    done.sort_by_key(|(k, _)| *k);
    done.into_iter().map(|(_, run)| run).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::explore::{runs_under, Policy, Robustness};

    /// One seeded run with the default configuration but `w_C`.
    fn run_one(world: &World, policy: Policy, seed: u64, w_c: f64) -> AblationRun {
        run_configured(world, Config::new(policy).with_w_c(w_c), seed).unwrap()
    }

    #[test]
    fn runs_shared_among_threads_are_the_runs_one_after_another() {
        let world = World::apartment();
        let one_by_one = |jobs: &[(Config, u64)]| -> Result<Vec<AblationRun>, String> {
            jobs.iter()
                .map(|(c, seed)| run_configured(&world, c.clone(), *seed))
                .collect()
        };
        // Policies and seeds out of order, and one seed twice.
        let jobs: Vec<(Config, u64)> = [
            (Policy::Utility, 3),
            (Policy::Nearest, 1),
            (Policy::Lawnmower, 2),
            (Policy::Utility, 1),
            (Policy::Utility, 3),
        ]
        .map(|(p, seed)| (Config::new(p).with_w_c(0.5), seed))
        .into();
        let runs = one_by_one(&jobs).unwrap();
        assert_eq!(runs[0], runs[4]);
        // Two bad jobs: the error is the first one's, as one after another.
        let mut bad = jobs.clone();
        bad[2].0.weights.w_c = f64::NAN;
        bad[4].0.weights.w_c = -1.0;
        let first = one_by_one(&bad).unwrap_err();
        assert!(first.contains("NaN"), "{first}");
        // Whatever this machine has, and more threads than jobs.
        for threads in [2, 3, 8] {
            assert_eq!(run_on(&world, &jobs, threads).unwrap(), runs);
            assert_eq!(run_on(&world, &jobs[1..2], threads).unwrap(), runs[1..2]);
            assert_eq!(run_on(&world, &[], threads).unwrap(), Vec::new());
            assert_eq!(run_on(&world, &bad, threads).unwrap_err(), first);
        }
        assert_eq!(run_all(&world, &jobs).unwrap(), runs);
    }

    /// As the page's values carry it: numbers as numbers (parsing JSON text
    /// would be another matter, and is not what the workers do).
    #[test]
    fn a_run_reads_back_from_its_json() {
        let world = World::apartment();
        let run = run_one(&world, Policy::Utility, 2, 0.35);
        let json = serde_json::to_value(&run).unwrap();
        assert_eq!(serde_json::from_value::<AblationRun>(json).unwrap(), run);
        let slam = Robustness {
            localization: crate::explore::Localization::Slam,
            ..Robustness::default()
        };
        let run = runs_under(&slam, Policy::Utility, 0.35, 1..=1)
            .unwrap()
            .remove(0);
        assert!(run.summary.slam.is_some());
        let json = serde_json::to_value(&run).unwrap();
        assert_eq!(serde_json::from_value::<AblationRun>(json).unwrap(), run);
    }

    #[test]
    fn a_run_is_the_explorers_own_run() {
        let world = World::apartment();
        let r = run_one(&world, Policy::Nearest, 3, 0.35);
        let mut e = Explorer::new(world, Config::new(Policy::Nearest), 3).unwrap();
        assert_eq!(r.summary, e.run_to_end());
        assert_eq!(r.steps, e.steps());
    }
}
