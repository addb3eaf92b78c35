//! What the graph term buys: the utility policy in `slam` mode with `w_G = 0`
//! and with `w_G > 0`, over the same seeds, side by side.
//!
//! The example `autonomous_explore --localization slam` prints this table and
//! a test holds its claims, so the sentence in `docs/frontier-chaser.md` and the numbers cannot drift apart.

use serde::Serialize;

use crate::explore::experiments::{run_all, seed_jobs};
use crate::explore::{median, AblationRun, Config, Policy, World};

/// One `w_G`'s aggregates over the seeds.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SlamRow {
    pub w_g: f64,
    pub runs: usize,
    /// Loop closures over all runs.
    pub loop_closures: usize,
    pub median_trajectory_error_m: f64,
    pub median_map_error_cells: f64,
    pub mean_total_distance_m: f64,
    pub mean_final_entropy_bits: f64,
    /// Runs that cleared 4000 of 4800 bits.
    pub reached: usize,
}

/// The two rows and every run (the first row's runs, then the second's).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SlamComparison {
    pub rows: [SlamRow; 2],
    pub runs: Vec<AblationRun>,
}

fn row(w_g: f64, runs: &[AblationRun]) -> SlamRow {
    let slam = |r: &AblationRun| r.summary.slam.clone().expect("a slam run");
    let n = runs.len().max(1) as f64;
    SlamRow {
        w_g,
        runs: runs.len(),
        loop_closures: runs.iter().map(|r| slam(r).loop_closures).sum(),
        median_trajectory_error_m: median(
            runs.iter().map(|r| slam(r).trajectory_error_m).collect(),
        )
        .unwrap_or(f64::NAN),
        median_map_error_cells: median(
            runs.iter()
                .map(|r| slam(r).map_error_cells as f64)
                .collect(),
        )
        .unwrap_or(f64::NAN),
        mean_total_distance_m: runs.iter().map(|r| r.summary.total_distance_m).sum::<f64>() / n,
        mean_final_entropy_bits: runs
            .iter()
            .map(|r| r.summary.final_entropy_bits)
            .sum::<f64>()
            / n,
        reached: runs.iter().filter(|r| r.summary.reached_target).count(),
    }
}

/// The utility policy at `w_C` in `slam` mode over seeds `1..=seeds`, at
/// `w_G = 0` and at `w_g`.
pub fn slam_comparison(
    world: &World,
    w_c: f64,
    w_g: f64,
    seeds: u64,
) -> Result<SlamComparison, String> {
    if seeds == 0 {
        return Err("the comparison needs at least one seed (got 0)".into());
    }
    let configs = [0.0, w_g].map(|w| Config::new(Policy::Utility).with_w_c(w_c).with_slam(w));
    for config in &configs {
        config.validate()?;
    }
    // Both rows' runs in one batch, so that no thread waits for the first row's last run.
    let runs = run_all(world, &seed_jobs(&configs, 1..=seeds))?;
    let (first, second) = runs.split_at(seeds as usize);
    Ok(SlamComparison {
        rows: [row(0.0, first), row(w_g, second)],
        runs,
    })
}
