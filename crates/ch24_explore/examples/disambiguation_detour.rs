//! The Disambiguation Detour at the command line: the candidate table at the
//! start, each policy over a seeded batch, and the noise at which the argmax flips.
//!
//! ```text
//! cargo run --release -p ch24_explore --example disambiguation_detour -- --trials 200 --noise 0.1 --json
//! cargo run --release -p ch24_explore --example disambiguation_detour -- --policy pomcp --layout two_away --trials 50 --json
//! cargo run --release -p ch24_explore --example disambiguation_detour -- --exercise-7
//! cargo run --release -p ch24_explore --example disambiguation_detour -- --golden > tests/golden/detour.txt
//! ```
//!
//! Flags: `--trials N` (default 200), `--noise X` (default 0.1, in 0..=0.5),
//! `--seed S` (first trial's seed, default 24), `--policy NAME` (one of
//! entropy_greedy, goal_greedy, pomcp; default: the two depth-1 policies),
//! `--layout chapter|two_away` (default chapter), `--json`, `--golden`,
//! `--exercise-7` (entropy-greedy and POMCP on both layouts, 50 trials, as
//! the table in docs/disambiguation-detour.md). Each policy row carries its
//! success rate, mean decisions per trial (`mean_steps`) and wall-clock
//! milliseconds per decision. `--csv` and `--trials-json` print the batches
//! (every policy unless `--policy` names one) as the widget's trial panel
//! saves them: no timings, so the same bytes on every machine.

use ch24_explore::detour::{
    flip_noise, run_trials, start_candidates, trials_csv, CandidateScore, DetourConfig, LayoutName,
    Policy, TrialSummary, DEFAULT_BASE_SEED, DEFAULT_NOISE,
};
use serde::Serialize;
use std::time::Instant;

/// The noises whose digests the golden file pins: the default and a noisier one where the detour still wins.
const GOLDEN_NOISES: [f64; 2] = [DEFAULT_NOISE, 0.2];
const GOLDEN_TRIALS: usize = 200;
/// Exercise 7's batch size, and the size of the lookahead's golden batches.
const EXERCISE_7_TRIALS: usize = 50;
/// The policies the exercise compares.
const EXERCISE_7_POLICIES: [Policy; 2] = [Policy::EntropyGreedy, Policy::Pomcp];
/// Without `--policy`: the two depth-1 policies, as before the lookahead existed.
const DEFAULT_POLICIES: [Policy; 2] = [Policy::EntropyGreedy, Policy::GoalGreedy];

struct Args {
    trials: usize,
    noise: f64,
    seed: u64,
    policies: Vec<Policy>,
    layout: LayoutName,
    json: bool,
    csv: bool,
    trials_json: bool,
    golden: bool,
    exercise_7: bool,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args {
        trials: 200,
        noise: DEFAULT_NOISE,
        seed: DEFAULT_BASE_SEED,
        policies: Vec::new(),
        layout: LayoutName::Chapter,
        json: false,
        csv: false,
        trials_json: false,
        golden: false,
        exercise_7: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = |name: &str| it.next().ok_or(format!("{name} needs a value"));
        match flag.as_str() {
            "--trials" => args.trials = parse(&value("--trials")?, "--trials")?,
            "--noise" => args.noise = parse(&value("--noise")?, "--noise")?,
            "--seed" => args.seed = parse(&value("--seed")?, "--seed")?,
            "--policy" => {
                let p = Policy::parse(&value("--policy")?).map_err(|e| format!("--policy: {e}"))?;
                args.policies.push(p);
            }
            "--layout" => {
                args.layout =
                    LayoutName::parse(&value("--layout")?).map_err(|e| format!("--layout: {e}"))?
            }
            "--json" => args.json = true,
            "--csv" => args.csv = true,
            "--trials-json" => args.trials_json = true,
            "--golden" => args.golden = true,
            "--exercise-7" => args.exercise_7 = true,
            other => return Err(format!("unknown flag {other}")),
        }
    }
    if args.policies.is_empty() {
        args.policies = if args.csv || args.trials_json {
            Policy::ALL.to_vec()
        } else {
            DEFAULT_POLICIES.to_vec()
        };
    }
    Ok(args)
}

fn parse<T: std::str::FromStr>(text: &str, name: &str) -> Result<T, String> {
    text.parse()
        .map_err(|_| format!("{name}: cannot read {text:?}"))
}

#[derive(Serialize)]
struct Report {
    noise: f64,
    base_seed: u64,
    layout: LayoutName,
    config: DetourConfig,
    candidates: Vec<CandidateScore>,
    policies: Vec<PolicyRow>,
    flip_noise: Option<f64>,
}

/// The trial panel's data as the widget saves it.
#[derive(Serialize)]
struct TrialsFile {
    noise: f64,
    base_seed: u64,
    layout: LayoutName,
    policies: Vec<TrialSummary>,
}

/// A batch's summary and what it cost on this machine.
#[derive(Serialize)]
struct PolicyRow {
    #[serde(flatten)]
    summary: TrialSummary,
    /// Wall-clock time of the batch over its decisions (this machine, not a digest input).
    ms_per_decision: f64,
}

fn timed_batch(
    config: &DetourConfig,
    trials: usize,
    policy: Policy,
    seed: u64,
) -> Result<PolicyRow, String> {
    let start = Instant::now();
    let summary = run_trials(config, trials, policy, seed).map_err(|e| e.to_string())?;
    let decisions = summary.mean_steps * summary.trials as f64;
    Ok(PolicyRow {
        ms_per_decision: 1e3 * start.elapsed().as_secs_f64() / decisions,
        summary,
    })
}

fn report(args: &Args) -> Result<Report, String> {
    let config = DetourConfig::with_layout(args.layout, args.noise);
    let err = |e: ch24_explore::detour::DetourError| e.to_string();
    let candidates = start_candidates(&config).map_err(err)?;
    let policies = args
        .policies
        .iter()
        .map(|&p| timed_batch(&config, args.trials, p, args.seed))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Report {
        noise: args.noise,
        base_seed: args.seed,
        layout: args.layout,
        flip_noise: flip_noise(&config).map_err(err)?,
        config,
        candidates,
        policies,
    })
}

fn print_table(r: &Report) {
    println!(
        "Disambiguation Detour, {} layout, detector noise {}",
        r.layout.name(),
        r.noise
    );
    println!(
        "{:<16} {:>7} {:>8} {:>8} {:>7} {:>7} {:>9}",
        "candidate", "move m", "I bits", "net bits", "C m", "T m", "U"
    );
    for c in &r.candidates {
        println!(
            "{:<16} {:>7.2} {:>8.3} {:>8.3} {:>7.2} {:>7.2} {:>9.3}",
            c.name, c.displacement_m, c.info_bits, c.net_bits, c.cost_m, c.task_cost_m, c.utility
        );
    }
    println!();
    for row in &r.policies {
        print_row(&row.summary, row.ms_per_decision, r.base_seed);
    }
    match r.flip_noise {
        Some(x) => println!("argmax flips from the detour to the direct route at noise {x:.4}"),
        None => println!("the argmax does not flip between noise 0 and 0.5"),
    }
}

fn print_row(p: &TrialSummary, ms_per_decision: f64, seed: u64) {
    println!(
        "{:<15} {} trials from seed {}: success {:5.1} %, {:.2} decisions, {:.3} ms/decision, digest {}",
        p.policy.name(),
        p.trials,
        seed,
        100.0 * p.success_rate,
        p.mean_steps,
        ms_per_decision,
        p.digest
    );
}

/// Exercise 7: entropy-greedy and POMCP on both layouts.
fn print_exercise_7(args: &Args) -> Result<(), String> {
    let mut rows = Vec::new();
    for layout in LayoutName::ALL {
        let config = DetourConfig::with_layout(layout, args.noise);
        for policy in EXERCISE_7_POLICIES {
            let row = timed_batch(&config, EXERCISE_7_TRIALS, policy, args.seed)?;
            rows.push((layout, row));
        }
    }
    if args.json {
        #[derive(Serialize)]
        struct Row<'a> {
            layout: LayoutName,
            #[serde(flatten)]
            row: &'a PolicyRow,
        }
        let rows: Vec<Row> = rows
            .iter()
            .map(|(layout, row)| Row {
                layout: *layout,
                row,
            })
            .collect();
        println!(
            "{}",
            serde_json::to_string_pretty(&rows).map_err(|e| e.to_string())?
        );
        return Ok(());
    }
    for (layout, row) in &rows {
        print!("{:<9} ", layout.name());
        print_row(&row.summary, row.ms_per_decision, args.seed);
    }
    Ok(())
}

fn print_golden(seed: u64) -> Result<(), String> {
    println!("# Disambiguation Detour trial batches (active_localization::run_trials), base seed {seed}.");
    println!("# Regenerate: cargo run --release -p ch24_explore --example disambiguation_detour -- --golden > tests/golden/detour.txt");
    for noise in GOLDEN_NOISES {
        let config = DetourConfig::with_noise(noise);
        for policy in DEFAULT_POLICIES {
            let s = run_trials(&config, GOLDEN_TRIALS, policy, seed).map_err(|e| e.to_string())?;
            println!(
                "detour/policy={}/trials={}/noise={} {}",
                policy.name(),
                GOLDEN_TRIALS,
                noise,
                s.digest
            );
        }
    }
    // The lookahead on both layouts, and the depth-1 rule where it fails.
    let lookahead = [
        (Policy::Pomcp, LayoutName::Chapter),
        (Policy::Pomcp, LayoutName::TwoAway),
        (Policy::EntropyGreedy, LayoutName::TwoAway),
    ];
    for (policy, layout) in lookahead {
        let config = DetourConfig::with_layout(layout, DEFAULT_NOISE);
        let s = run_trials(&config, EXERCISE_7_TRIALS, policy, seed).map_err(|e| e.to_string())?;
        println!(
            "detour/policy={}/layout={}/trials={}/noise={} {}",
            policy.name(),
            layout.name(),
            EXERCISE_7_TRIALS,
            DEFAULT_NOISE,
            s.digest
        );
    }
    Ok(())
}

fn run() -> Result<(), String> {
    let args = parse_args()?;
    if args.golden {
        return print_golden(args.seed);
    }
    if args.exercise_7 {
        return print_exercise_7(&args);
    }
    if args.csv || args.trials_json {
        let config = DetourConfig::with_layout(args.layout, args.noise);
        let batches = args
            .policies
            .iter()
            .map(|&p| run_trials(&config, args.trials, p, args.seed).map_err(|e| e.to_string()))
            .collect::<Result<Vec<_>, _>>()?;
        if args.csv {
            print!("{}", trials_csv(args.layout, args.seed, &batches));
        } else {
            let file = TrialsFile {
                noise: args.noise,
                base_seed: args.seed,
                layout: args.layout,
                policies: batches,
            };
            println!(
                "{}",
                serde_json::to_string(&file).map_err(|e| e.to_string())?
            );
        }
        return Ok(());
    }
    let r = report(&args)?;
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&r).map_err(|e| e.to_string())?
        );
    } else {
        print_table(&r);
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("disambiguation_detour: {e}");
        std::process::exit(2);
    }
}
