//! The Frontier Chaser ablation: every policy over seeds `1..=N` in one world,
//! aggregated into the chapter's table ("Putting it together").
//!
//! The native example `autonomous_explore` and the page's live table both call
//! [`ablation`], so the two cannot disagree about what a column means.
//!
//! Columns, per policy:
//! * runs reaching the target (4000 of 4800 bits: 5/6 of the initial entropy);
//! * median distance to the target over the runs that reached it;
//! * means over all runs of total distance, final `H(m)`, cells resolved and
//!   bits per metre;
//! * median distance to 90 % and 99 % of cells resolved (over the runs that
//!   got there), and the steps spent rescanning in place.

use core::ops::RangeInclusive;

use serde::Serialize;

use crate::explore::experiments::runs::{run_all, seed_jobs};
use crate::explore::Policy;
use crate::explore::Robustness;
use crate::explore::World;
use crate::explore::{AblationRun, Config, Summary};
use crate::table::Csv;

/// More seeds than this would keep a worker busy for minutes: the bindings refuse them.
pub const MAX_SEEDS: u64 = 1000;
/// The chapter's table runs ten seeds.
pub const DEFAULT_SEEDS: u64 = 10;

/// One row of the table: a policy's aggregates over the seeds.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct AblationRow {
    pub policy: Policy,
    pub runs: usize,
    /// Runs that cleared the target bits.
    pub reached: usize,
    pub median_distance_to_target_m: Option<f64>,
    pub mean_total_distance_m: f64,
    pub mean_final_entropy_bits: f64,
    /// Mean fraction of cells resolved, 0–1.
    pub mean_cells_resolved: f64,
    pub mean_bits_per_metre: f64,
    pub median_distance_to_90_m: Option<f64>,
    pub median_distance_to_99_m: Option<f64>,
    pub stall_steps: usize,
    pub steps: usize,
    /// Cells resolved against metres driven over the policy's runs: the
    /// table's figure.
    pub band: ResolvedBand,
}

/// Cells resolved after 0, 1, 2, … whole metres driven, over a policy's runs:
/// the median and, around it, the medians of the lower and the upper half
/// (the quartiles). A run that has stopped keeps its final share, so the band
/// runs to the longest run's end.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct ResolvedBand {
    pub lower_quartile: Vec<f64>,
    pub median: Vec<f64>,
    pub upper_quartile: Vec<f64>,
}

impl ResolvedBand {
    pub fn of(runs: &[AblationRun]) -> Self {
        let metres = runs
            .iter()
            .map(|r| r.resolved_by_metre.len())
            .max()
            .unwrap_or(0);
        let mut band = Self {
            lower_quartile: Vec::with_capacity(metres),
            median: Vec::with_capacity(metres),
            upper_quartile: Vec::with_capacity(metres),
        };
        for k in 0..metres {
            let mut at: Vec<f64> = runs
                .iter()
                .map(|r| {
                    r.resolved_by_metre
                        .get(k)
                        .copied()
                        .unwrap_or(r.summary.cells_resolved)
                })
                .collect();
            at.sort_by(f64::total_cmp);
            let half = at.len() / 2;
            let upper = at.split_off(at.len() - half);
            let middle = median(at.iter().chain(&upper).copied().collect());
            at.truncate(half);
            band.lower_quartile
                .push(median(at).or(middle).unwrap_or(0.0));
            band.median.push(middle.unwrap_or(0.0));
            band.upper_quartile
                .push(median(upper).or(middle).unwrap_or(0.0));
        }
        band
    }
}

/// The whole table: rows in the order of its policies ([`Policy::ALL`] for
/// [`ablation`]), and every run, policy by policy, seed by seed.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Ablation {
    pub w_c: f64,
    #[cfg_attr(test, ts(type = "number"))]
    pub seeds: u64,
    pub rows: Vec<AblationRow>,
    pub runs: Vec<AblationRun>,
}

/// Every policy over seeds `1..=seeds` at `w_C`, aggregated.
///
/// Errors (never panics): no seeds, or a `w_C` the explorer refuses (NaN,
/// negative, above 2).
pub fn ablation(world: &World, w_c: f64, seeds: u64) -> Result<Ablation, String> {
    ablation_configured(world, &Policy::ALL, seeds, |p| Config::new(p).with_w_c(w_c))
}

/// The table of `policies` (in the order given) in the world and
/// configuration `robustness` gives: the live table follows the chaser's
/// robustness panel with this.
pub fn ablation_under(
    robustness: &Robustness,
    policies: &[Policy],
    w_c: f64,
    seeds: u64,
) -> Result<Ablation, String> {
    robustness.validate()?;
    ablation_configured(&robustness.world(), policies, seeds, |p| {
        robustness.configure(Config::new(p).with_w_c(w_c))
    })
}

/// The table of `policies` (in the order given; a row depends only on its
/// own policy's runs), each policy's configuration made by `config` (the
/// failure modes and their remedies change more than `w_C`). The table's
/// `w_C` is the first policy's.
pub fn ablation_configured(
    world: &World,
    policies: &[Policy],
    seeds: u64,
    config: impl Fn(Policy) -> Config,
) -> Result<Ablation, String> {
    if seeds == 0 {
        return Err("the ablation needs at least one seed (got 0)".into());
    }
    // Refuse a bad configuration before any run, with the explorer's own message.
    let configs: Vec<Config> = policies.iter().map(|&p| config(p)).collect();
    for c in &configs {
        c.validate()?;
    }
    let w_c = configs
        .first()
        .map_or(crate::explore::W_C_DEFAULT, |c| c.weights.w_c);
    let runs = run_all(world, &seed_jobs(&configs, 1..=seeds))?;
    let rows = policies
        .iter()
        .zip(runs.chunks(seeds as usize))
        .map(|(&policy, share)| aggregate(policy, share))
        .collect();
    Ok(Ablation {
        w_c,
        seeds,
        rows,
        runs,
    })
}

/// The runs of [`ablation_under`] for one policy and only the seeds in `seeds`
/// (within `1..=MAX_SEEDS`), in seed order: a share of a table, so that the
/// page's workers can split a policy's seeds among them. [`table_of`] puts the
/// shares back together.
pub fn runs_under(
    robustness: &Robustness,
    policy: Policy,
    w_c: f64,
    seeds: RangeInclusive<u64>,
) -> Result<Vec<AblationRun>, String> {
    let (first, last) = (*seeds.start(), *seeds.end());
    if first == 0 || first > last || last > MAX_SEEDS {
        return Err(format!(
            "a share of the seeds runs from one seed to a later one, within 1 to {MAX_SEEDS} (got {first} to {last})"
        ));
    }
    robustness.validate()?;
    let config = robustness.configure(Config::new(policy).with_w_c(w_c));
    config.validate()?;
    run_all(&robustness.world(), &seed_jobs([&config], seeds))
}

/// The table whose runs are `runs`: the policies one after another, each
/// with the same seeds `1..=N` in order and all at one `w_C` — which is what
/// [`runs_under`]'s shares give, laid end to end. Rows follow the policies'
/// order. Anything else is refused: a row of unrelated runs would mean nothing.
pub fn table_of(runs: Vec<AblationRun>) -> Result<Ablation, String> {
    let Some(first) = runs.first() else {
        return Err("a table needs at least one run".into());
    };
    let (policy, w_c) = (first.summary.policy, first.summary.w_c);
    let seeds = runs
        .iter()
        .take_while(|r| r.summary.policy == policy)
        .count();
    if seeds as u64 > MAX_SEEDS {
        return Err(format!(
            "a table has at most {MAX_SEEDS} seeds per policy (got {seeds})"
        ));
    }
    let mut rows: Vec<AblationRow> = Vec::new();
    for share in runs.chunks(seeds) {
        let policy = share[0].summary.policy;
        if rows.iter().any(|row| row.policy == policy) {
            return Err(format!(
                "a table lists each policy's runs once, together ({} comes again)",
                policy.as_str()
            ));
        }
        for (k, r) in share.iter().enumerate() {
            let (p, seed) = (r.summary.policy, r.summary.seed);
            if p != policy || seed != k as u64 + 1 {
                return Err(format!(
                    "a table's runs are each policy's seeds 1 to {seeds} in order: {} run {} is {} seed {seed}",
                    policy.as_str(),
                    k + 1,
                    p.as_str()
                ));
            }
            if r.summary.w_c.to_bits() != w_c.to_bits() {
                return Err(format!(
                    "a table is at one w_C: {} seed {seed} is at {}, the first run at {w_c}",
                    p.as_str(),
                    r.summary.w_c
                ));
            }
        }
        if share.len() != seeds {
            return Err(format!(
                "a table has as many seeds for each policy: {} has {}, {} has {seeds}",
                policy.as_str(),
                share.len(),
                first.summary.policy.as_str()
            ));
        }
        rows.push(aggregate(policy, share));
    }
    Ok(Ablation {
        w_c,
        seeds: seeds as u64,
        rows,
        runs,
    })
}

/// A policy's row from its runs (at least one).
pub fn aggregate(policy: Policy, runs: &[AblationRun]) -> AblationRow {
    let reached: Vec<f64> = runs
        .iter()
        .filter_map(|r| r.summary.distance_to_target_m)
        .collect();
    let mean_of = |f: fn(&Summary) -> f64| mean(runs.iter().map(|r| f(&r.summary)));
    let median_of = |f: fn(&Summary) -> Option<f64>| {
        median(runs.iter().filter_map(|r| f(&r.summary)).collect())
    };
    AblationRow {
        policy,
        runs: runs.len(),
        reached: reached.len(),
        median_distance_to_target_m: median(reached),
        mean_total_distance_m: mean_of(|s| s.total_distance_m),
        mean_final_entropy_bits: mean_of(|s| s.final_entropy_bits),
        mean_cells_resolved: mean_of(|s| s.cells_resolved),
        mean_bits_per_metre: mean_of(|s| s.bits_per_metre),
        median_distance_to_90_m: median_of(|s| s.distance_to_90_m),
        median_distance_to_99_m: median_of(|s| s.distance_to_99_m),
        stall_steps: runs.iter().map(|r| r.stall_steps).sum(),
        steps: runs.iter().map(|r| r.steps).sum(),
        band: ResolvedBand::of(runs),
    }
}

/// The middle value (the mean of the middle two for an even count); `None`
/// for no values. Sorting by `total_cmp` keeps it deterministic.
pub fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}

/// Summed in seed order, so that native and wasm add in the same order.
fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 {
        0.0
    } else {
        sum / n as f64
    }
}

/// The table's rows as CSV, one per policy, the columns named as the row's
/// fields (after the policy, the table's `w_C`): what `<ablation-table>` saves
/// and `autonomous_explore --csv` prints.
pub fn ablation_csv(table: &Ablation) -> String {
    let mut t = Csv::new(&[
        "policy",
        "w_c",
        "runs",
        "reached",
        "median_distance_to_target_m",
        "mean_total_distance_m",
        "mean_final_entropy_bits",
        "mean_cells_resolved",
        "mean_bits_per_metre",
        "median_distance_to_90_m",
        "median_distance_to_99_m",
        "stall_steps",
        "steps",
    ]);
    for r in &table.rows {
        t.row(vec![
            r.policy.as_str().into(),
            table.w_c.into(),
            r.runs.into(),
            r.reached.into(),
            r.median_distance_to_target_m.into(),
            r.mean_total_distance_m.into(),
            r.mean_final_entropy_bits.into(),
            r.mean_cells_resolved.into(),
            r.mean_bits_per_metre.into(),
            r.median_distance_to_90_m.into(),
            r.median_distance_to_99_m.into(),
            r.stall_steps.into(),
            r.steps.into(),
        ]);
    }
    t.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_is_the_runs_quartiles_metre_by_metre() {
        let world = World::apartment();
        let runs: Vec<AblationRun> = (1..=5)
            .map(|seed| {
                crate::explore::run_configured(&world, Config::new(Policy::Nearest), seed).unwrap()
            })
            .collect();
        let band = ResolvedBand::of(&runs);
        let longest = runs
            .iter()
            .map(|r| r.summary.total_distance_m)
            .fold(0.0, f64::max);
        assert_eq!(band.median.len(), libm::floor(longest) as usize + 1);
        for k in 0..band.median.len() {
            // Five runs: the third value, and the middle of the two below and above it.
            let mut at: Vec<f64> = runs
                .iter()
                .map(|r| {
                    *r.resolved_by_metre
                        .get(k)
                        .unwrap_or(&r.summary.cells_resolved)
                })
                .collect();
            at.sort_by(f64::total_cmp);
            assert_eq!(band.median[k], at[2], "metre {k}");
            assert_eq!(band.lower_quartile[k], 0.5 * (at[0] + at[1]), "metre {k}");
            assert_eq!(band.upper_quartile[k], 0.5 * (at[3] + at[4]), "metre {k}");
        }
        // A stopped run keeps its map: the band ends at the runs' final shares.
        let mut last: Vec<f64> = runs.iter().map(|r| r.summary.cells_resolved).collect();
        last.sort_by(f64::total_cmp);
        assert_eq!(*band.median.last().unwrap(), last[2]);
    }

    #[test]
    fn median_of_odd_even_and_empty() {
        assert_eq!(median(vec![3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(vec![4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(vec![]), None);
    }

    #[test]
    fn zero_seeds_and_bad_w_c_are_refused() {
        let world = World::apartment();
        assert!(ablation(&world, 0.35, 0).unwrap_err().contains("seed"));
        for w_c in [f64::NAN, -0.1, 2.5] {
            assert!(ablation(&world, w_c, 1).unwrap_err().contains("w_C"));
        }
    }

    #[test]
    fn rows_aggregate_the_runs_in_policy_order() {
        let t = ablation(&World::apartment(), 0.35, 2).unwrap();
        assert_eq!(t.runs.len(), 6);
        let policies: Vec<Policy> = t.rows.iter().map(|r| r.policy).collect();
        assert_eq!(policies, Policy::ALL);
        for (row, runs) in t.rows.iter().zip(t.runs.chunks(2)) {
            assert!(runs.iter().all(|r| r.summary.policy == row.policy));
            assert_eq!(runs[0].summary.seed, 1);
            assert_eq!(runs[1].summary.seed, 2);
            let total = 0.5 * (runs[0].summary.total_distance_m + runs[1].summary.total_distance_m);
            assert_eq!(row.mean_total_distance_m, total);
            assert_eq!(
                row.reached,
                runs.iter().filter(|r| r.summary.reached_target).count()
            );
        }
    }

    #[test]
    fn one_policy_is_its_row_of_the_whole_table() {
        let world = World::apartment();
        let whole = ablation(&world, 0.6, 2).unwrap();
        let part = ablation_configured(&world, &[Policy::Utility], 2, |p| {
            Config::new(p).with_w_c(0.6)
        })
        .unwrap();
        assert_eq!(part.rows, whole.rows[2..]);
        assert_eq!(part.runs, whole.runs[4..]);
    }

    #[test]
    fn shares_of_the_seeds_put_back_together_are_the_whole_table() {
        let r = Robustness::default();
        let whole = ablation_under(&r, &Policy::ALL, 0.6, 3).unwrap();
        let shares: Vec<AblationRun> = Policy::ALL
            .iter()
            .flat_map(|&p| [1..=2, 3..=3].map(|s| runs_under(&r, p, 0.6, s).unwrap()))
            .flatten()
            .collect();
        assert_eq!(table_of(shares).unwrap(), whole);
        // One policy alone, and the policies in another order.
        let one = ablation_under(&r, &[Policy::Nearest], 0.6, 3).unwrap();
        assert_eq!(table_of(one.runs.clone()).unwrap(), one);
        let mut swapped = whole.runs[3..6].to_vec();
        swapped.extend_from_slice(&whole.runs[..3]);
        let t = table_of(swapped).unwrap();
        assert_eq!(t.rows[0], whole.rows[1]);
        assert_eq!(t.rows[1], whole.rows[0]);
    }

    #[test]
    fn runs_that_are_not_a_table_are_refused() {
        let r = Robustness::default();
        let whole = ablation_under(&r, &Policy::ALL, 0.6, 2).unwrap();
        let refused = |runs: Vec<AblationRun>| table_of(runs).unwrap_err();
        assert!(refused(Vec::new()).contains("at least one run"));
        // A seed missing, seeds out of order, a policy twice, a policy short of seeds.
        let mut v = whole.runs.clone();
        v.remove(3);
        assert!(refused(v).contains("nearest run 2 is utility seed 1"));
        let mut v = whole.runs.clone();
        v.swap(0, 1);
        assert!(refused(v).contains("lawnmower run 1 is lawnmower seed 2"));
        let mut v = whole.runs.clone();
        v.extend_from_slice(&whole.runs[..2]);
        assert!(refused(v).contains("lawnmower comes again"));
        let mut v = whole.runs.clone();
        v.pop();
        assert!(refused(v).contains("utility has 1, lawnmower has 2"));
        // Two w_C in one table.
        let other = ablation_under(&r, &[Policy::Utility], 0.7, 2).unwrap();
        let mut v = whole.runs[..4].to_vec();
        v.extend(other.runs);
        assert!(refused(v).contains("utility seed 1 is at 0.7, the first run at 0.6"));
        // Shares out of range.
        for s in [0..=2, RangeInclusive::new(3, 2), 1..=MAX_SEEDS + 1] {
            let e = runs_under(&r, Policy::Nearest, 0.6, s).unwrap_err();
            assert!(e.contains("within 1 to"), "{e}");
        }
        assert!(runs_under(&r, Policy::Nearest, f64::NAN, 1..=1)
            .unwrap_err()
            .contains("w_C"));
    }
}
