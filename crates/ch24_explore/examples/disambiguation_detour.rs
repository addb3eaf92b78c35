//! The Disambiguation Detour at the command line: the candidate table at the
//! start, both policies over a seeded batch, and the noise at which the argmax flips.
//!
//! ```text
//! cargo run --release -p ch24_explore --example disambiguation_detour -- --trials 200 --noise 0.1 --json
//! cargo run --release -p ch24_explore --example disambiguation_detour -- --golden > tests/golden/detour.txt
//! ```
//!
//! Flags: `--trials N` (default 200), `--noise X` (default 0.1, in 0..=0.5),
//! `--seed S` (first trial's seed, default 24), `--json`, `--golden`.

use ch24_explore::detour::{
    flip_noise, run_trials, start_candidates, CandidateScore, DetourConfig, Policy, TrialSummary,
    DEFAULT_BASE_SEED, DEFAULT_NOISE,
};
use serde::Serialize;

/// The noises whose digests the golden file pins: the default and a noisier one where the detour still wins.
const GOLDEN_NOISES: [f64; 2] = [DEFAULT_NOISE, 0.2];
const GOLDEN_TRIALS: usize = 200;

struct Args {
    trials: usize,
    noise: f64,
    seed: u64,
    json: bool,
    golden: bool,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args {
        trials: 200,
        noise: DEFAULT_NOISE,
        seed: DEFAULT_BASE_SEED,
        json: false,
        golden: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = |name: &str| it.next().ok_or(format!("{name} needs a value"));
        match flag.as_str() {
            "--trials" => args.trials = parse(&value("--trials")?, "--trials")?,
            "--noise" => args.noise = parse(&value("--noise")?, "--noise")?,
            "--seed" => args.seed = parse(&value("--seed")?, "--seed")?,
            "--json" => args.json = true,
            "--golden" => args.golden = true,
            other => return Err(format!("unknown flag {other}")),
        }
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
    config: DetourConfig,
    candidates: Vec<CandidateScore>,
    policies: Vec<TrialSummary>,
    flip_noise: Option<f64>,
}

fn report(args: &Args) -> Result<Report, String> {
    let config = DetourConfig::with_noise(args.noise);
    let err = |e: ch24_explore::detour::DetourError| e.to_string();
    let candidates = start_candidates(&config).map_err(err)?;
    let policies = Policy::ALL
        .iter()
        .map(|&p| run_trials(&config, args.trials, p, args.seed))
        .collect::<Result<Vec<_>, _>>()
        .map_err(err)?;
    Ok(Report {
        noise: args.noise,
        base_seed: args.seed,
        flip_noise: flip_noise(&config).map_err(err)?,
        config,
        candidates,
        policies,
    })
}

fn print_table(r: &Report) {
    println!("Disambiguation Detour, detector noise {}", r.noise);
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
    for p in &r.policies {
        println!(
            "{:<15} {} trials from seed {}: success {:5.1} %, {:.2} decisions, digest {}",
            p.policy.name(),
            p.trials,
            r.base_seed,
            100.0 * p.success_rate,
            p.mean_steps,
            p.digest
        );
    }
    match r.flip_noise {
        Some(x) => println!("argmax flips from the detour to the direct route at noise {x:.4}"),
        None => println!("the argmax does not flip between noise 0 and 0.5"),
    }
}

fn print_golden(seed: u64) -> Result<(), String> {
    println!("# Disambiguation Detour trial batches (active_localization::run_trials), base seed {seed}.");
    println!("# Regenerate: cargo run --release -p ch24_explore --example disambiguation_detour -- --golden > tests/golden/detour.txt");
    for noise in GOLDEN_NOISES {
        let config = DetourConfig::with_noise(noise);
        for policy in Policy::ALL {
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
    Ok(())
}

fn run() -> Result<(), String> {
    let args = parse_args()?;
    if args.golden {
        return print_golden(args.seed);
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
