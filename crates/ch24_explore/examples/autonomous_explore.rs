//! The Frontier Chaser ablation: every policy over seeded runs in the apartment.
//!
//! ```text
//! cargo run --release -p ch24_explore --example autonomous_explore            # the table
//! cargo run --release -p ch24_explore --example autonomous_explore -- --json  # one Summary per line
//! cargo run --release -p ch24_explore --example autonomous_explore -- --golden > tests/golden/explore.txt
//! ```
//!
//! Flags: `--seeds N` (runs per policy, seeds 1..=N, default 10), `--w-c X`
//! (cost weight of the utility and nearest policies, default 0.35), `--json`,
//! `--golden` (digests for seeds 1–3 at w_C = 0.35, golden-file format).
//!
//! The ways exploration fails, and the remedies (each prints the table with
//! every run's stop reason): `--window` (the apartment with two windows),
//! `--inflate N` (obstacle inflation, cells; 3 closes the 0.9 m doorways),
//! `--blacklist` (targets that fail to grow the map are listed), `--d-min X`
//! (minimum target distance, metres), `--hysteresis B` (bits a candidate must
//! beat the current target by), `--split-centroids N` (regions of more than N
//! cells split along their principal axis); the sensor: `--range M` (metres,
//! default 4.5), `--fov DEG` (default 240), `--beams N` (default 61), for the
//! range finder and the planner's model alike; `--exercise-6` prints the table
//! for `d_min` ∈ {0, 0.5, 1.5} m, then with centroid splitting (12 cells).
//! `--log-csv` prints the decision log of one run (`--policy P`, default
//! utility; `--seed S`, default 1; with the flags above), one row per
//! decision: the file the widget saves for the same settings; `--log-json`,
//! the same log as a JSON array. `--csv` prints the table's rows as CSV and
//! `--table-json` the whole table (rows and runs) as JSON: what
//! `<ablation-table>` saves. `--stopping-csv` and `--stopping-json` print the
//! stopping curve of one run (`--seed`, `--policy`, `--w-c`), as
//! `<stopping-curve>` saves it.
//! `--exercise-5` lists every seed (1..=N) and `w_C` of the slider's grid at
//! which nearest frontier has resolved more cells than utility at the same
//! distance travelled (`--json`: one line each), as the widget's finder does.
//!
//! Active SLAM: `--localization slam [--w-g X]` runs the utility policy with
//! odometry drift and a pose graph, at `w_G = 0` and at `X` (default
//! `W_G_DEFAULT`), and prints the two rows side by side; with `--json`, every
//! run's summary with `w_g`, `trajectory_error_m`, `map_error_cells`,
//! `ln_d_opt` and `loop_closures`. `--golden-slam` prints the digests of
//! `tests/golden/slam.txt`. `--decision-at STEP` prints, as JSON, the last
//! decision of the utility run (seed 1, the chosen localization and `w_G`)
//! after that many steps: the page's `decision()` must equal it.

use ch24_explore::explore::Policy;
use ch24_explore::explore::StoppingCurve;
use ch24_explore::explore::World;
use ch24_explore::explore::{
    ablation, ablation_csv, ablation_under, median, run_configured, Ablation,
};
use ch24_explore::explore::{decisions_csv, greed_wins, w_c_grid, GREED_MARGIN};
use ch24_explore::explore::{slam_comparison, Localization, W_G_DEFAULT};
use ch24_explore::explore::{stopping_chart, stopping_csv};
use ch24_explore::explore::{Config, Explorer, Robustness, Summary};
use ch24_explore::explore::{SENSOR_BEAMS_DEFAULT, SENSOR_FOV_DEG_DEFAULT, SENSOR_RANGE_DEFAULT};

struct Args {
    seeds: u64,
    w_c: f64,
    json: bool,
    golden: bool,
    golden_robustness: bool,
    golden_slam: bool,
    /// The failure modes and remedies the flags ask for.
    robustness: Robustness,
    exercise_6: bool,
    exercise_5: bool,
    /// `--log-csv`, `--log-json`: the decision log of one run of `policy` and `seed`.
    log_csv: bool,
    log_json: bool,
    /// `--csv`, `--table-json`: the table as `<ablation-table>` saves it.
    csv: bool,
    table_json: bool,
    /// `--stopping-csv`, `--stopping-json`: the stopping curve of one run.
    stopping_csv: bool,
    stopping_json: bool,
    policy: Policy,
    seed: u64,
    localization: Localization,
    w_g: Option<f64>,
    /// `--decision-at STEP`: print the last decision after that many steps (slam, seed 1).
    decision_at: Option<usize>,
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        seeds: 10,
        w_c: 0.35,
        json: false,
        robustness: Robustness::default(),
        exercise_6: false,
        exercise_5: false,
        log_csv: false,
        log_json: false,
        csv: false,
        table_json: false,
        stopping_csv: false,
        stopping_json: false,
        policy: Policy::Utility,
        seed: 1,
        golden: false,
        golden_robustness: false,
        golden_slam: false,
        localization: Localization::Ideal,
        w_g: None,
        decision_at: None,
    };
    let r = &mut a.robustness;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        match flag.as_str() {
            "--seeds" => {
                let v = it.next().ok_or("--seeds needs a number")?;
                a.seeds = v
                    .parse()
                    .map_err(|_| format!("--seeds {v:?} is not a whole number"))?;
                if a.seeds == 0 {
                    return Err("--seeds must be at least 1".into());
                }
            }
            "--w-c" => {
                let v = it.next().ok_or("--w-c needs a number")?;
                a.w_c = v
                    .parse()
                    .map_err(|_| format!("--w-c {v:?} is not a number"))?;
            }
            "--json" => a.json = true,
            "--decision-at" => {
                let v = it.next().ok_or("--decision-at needs a number of steps")?;
                a.decision_at = Some(
                    v.parse()
                        .map_err(|_| format!("--decision-at {v:?} is not a whole number"))?,
                );
            }
            "--localization" => {
                let v = it.next().ok_or("--localization needs ideal or slam")?;
                a.localization = Localization::parse(&v)?;
            }
            "--w-g" => {
                let v = it.next().ok_or("--w-g needs a number")?;
                a.w_g = Some(
                    v.parse()
                        .map_err(|_| format!("--w-g {v:?} is not a number"))?,
                );
            }
            "--golden" => a.golden = true,
            "--golden-robustness" => a.golden_robustness = true,
            "--golden-slam" => a.golden_slam = true,
            "--window" => r.windows = true,
            "--blacklist" => r.blacklist = true,
            "--exercise-6" => a.exercise_6 = true,
            "--exercise-5" => a.exercise_5 = true,
            "--log-csv" => a.log_csv = true,
            "--log-json" => a.log_json = true,
            "--csv" => a.csv = true,
            "--table-json" => a.table_json = true,
            "--stopping-csv" => a.stopping_csv = true,
            "--stopping-json" => a.stopping_json = true,
            "--policy" => a.policy = Policy::parse(&it.next().ok_or("--policy needs a name")?)?,
            "--seed" => {
                let v = it.next().ok_or("--seed needs a number")?;
                a.seed = v
                    .parse()
                    .map_err(|_| format!("--seed {v:?} is not a whole number"))?;
            }
            "--inflate" => {
                let v = it.next().ok_or("--inflate needs a number of cells")?;
                r.inflation = v
                    .parse()
                    .map_err(|_| format!("--inflate {v:?} is not a whole number"))?;
            }
            "--hysteresis" => {
                let v = it.next().ok_or("--hysteresis needs a number of bits")?;
                r.hysteresis_bits = v
                    .parse()
                    .map_err(|_| format!("--hysteresis {v:?} is not a number"))?;
            }
            "--split-centroids" => {
                let v = it.next().ok_or("--split-centroids needs a number of cells")?;
                r.split_cells = v
                    .parse()
                    .map_err(|_| format!("--split-centroids {v:?} is not a whole number"))?;
            }
            "--d-min" => {
                let v = it.next().ok_or("--d-min needs a number of metres")?;
                r.d_min_m = v
                    .parse()
                    .map_err(|_| format!("--d-min {v:?} is not a number"))?;
            }
            "--range" => {
                let v = it.next().ok_or("--range needs a number of metres")?;
                r.range_m = v
                    .parse()
                    .map_err(|_| format!("--range {v:?} is not a number"))?;
            }
            "--fov" => {
                let v = it.next().ok_or("--fov needs a number of degrees")?;
                r.fov_deg = v
                    .parse()
                    .map_err(|_| format!("--fov {v:?} is not a number"))?;
            }
            "--beams" => {
                let v = it.next().ok_or("--beams needs a number of beams")?;
                r.beams = v
                    .parse()
                    .map_err(|_| format!("--beams {v:?} is not a whole number"))?;
            }
            other => {
                return Err(format!(
                    "unknown flag {other:?} (use --seeds N, --w-c X, --json, --localization ideal|slam, --w-g X, --golden, --golden-robustness, --window, --inflate N, --blacklist, --d-min X, --hysteresis B, --split-centroids N, --range M, --fov DEG, --beams N, --exercise-6)"
                ))
            }
        }
    }
    a.robustness.validate()?;
    if a.w_g.is_some() && a.localization != Localization::Slam {
        return Err(
            "--w-g needs --localization slam: ideal localization keeps no pose graph".into(),
        );
    }
    Ok(a)
}

/// Exercise 5: where greed wins, over seeds 1..=N and the w_C grid.
fn exercise_5(args: &Args) {
    let wins = or_exit(greed_wins(&World::apartment(), 1..=args.seeds, &w_c_grid()));
    if args.json {
        for w in &wins {
            println!("{}", serde_json::to_string(w).expect("a win serialises"));
        }
        return;
    }
    println!(
        "Exercise 5: nearest frontier ahead of utility by at least {:.0} % of the cells at equal distance, seeds 1–{}, w_C on the slider's grid",
        100.0 * GREED_MARGIN,
        args.seeds
    );
    println!(
        "{:>4} {:>5} {:>8} {:>10} {:>8} {:>8} {:>9} {:>9}",
        "seed", "w_C", "from", "largest at", "nearest", "utility", "leading", "compared"
    );
    for w in &wins {
        let l = &w.lead;
        println!(
            "{:>4} {:>5.2} {:>6.1} m {:>8.1} m {:>7.1}% {:>7.1}% {:>7.1} m {:>7.1} m",
            w.seed,
            w.w_c,
            l.from_m,
            l.largest_at_m,
            100.0 * l.leader_resolved,
            100.0 * l.other_resolved,
            l.leading_m,
            l.common_m
        );
    }
    println!(
        "{} of {} pairs",
        wins.len(),
        args.seeds as usize * w_c_grid().len()
    );
}

fn metres(x: Option<f64>) -> String {
    x.map_or("—".to_string(), |d| format!("{d:.1} m"))
}

fn main() {
    let args = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("autonomous_explore: {e}");
            std::process::exit(2);
        }
    };
    if args.golden {
        println!(
            "# Frontier Chaser run digests (explorer::Explorer::digest: trace + final log odds)."
        );
        println!("# Regenerate: cargo run --release -p ch24_explore --example autonomous_explore -- --golden > tests/golden/explore.txt");
        for p in Policy::ALL {
            for seed in 1..=3 {
                match run_configured(&World::apartment(), Config::new(p).with_w_c(0.35), seed) {
                    Ok(r) => println!(
                        "explore/policy={p}/seed={seed}/w_c=0.35 {}",
                        r.summary.digest
                    ),
                    Err(e) => {
                        eprintln!("{p} seed {seed}: {e}");
                        std::process::exit(1);
                    }
                }
            }
        }
        return;
    }
    if args.golden_robustness {
        golden_robustness();
        return;
    }
    if args.golden_slam {
        golden_slam();
        return;
    }
    if let Some(steps) = args.decision_at {
        decision_at(&args, steps);
        return;
    }
    if args.stopping_csv || args.stopping_json {
        let chart = or_exit(stopping_chart(
            &World::apartment(),
            args.policy,
            args.seed,
            args.w_c,
        ));
        if args.stopping_csv {
            print!("{}", stopping_csv(&chart));
        } else {
            println!(
                "{}",
                serde_json::to_string(&chart).expect("a chart serialises")
            );
        }
        return;
    }
    if args.log_csv || args.log_json {
        let r = Robustness {
            localization: args.localization,
            w_g: args.w_g.unwrap_or(W_G_DEFAULT),
            ..args.robustness
        };
        let config = or_exit(r.config(args.policy, args.w_c));
        let mut e = or_exit(Explorer::new(r.world(), config, args.seed));
        e.decide(); // as the widget does before its first step
        e.run_to_end();
        if args.log_csv {
            print!("{}", decisions_csv(e.decision_log()));
        } else {
            let json = serde_json::to_string(e.decision_log()).expect("a log serialises");
            println!("{json}");
        }
        return;
    }
    if args.localization == Localization::Slam {
        slam_table(&args);
        return;
    }
    if args.exercise_5 {
        exercise_5(&args);
        return;
    }
    if args.exercise_6 || args.robustness != Robustness::default() {
        failure_modes(&args);
        return;
    }
    let started = std::time::Instant::now();
    // The table's numbers come from the core, as the page's live table does.
    let table = or_exit(ablation(&World::apartment(), args.w_c, args.seeds));
    let elapsed = started.elapsed();
    if args.json {
        print_json(&table.runs);
        return;
    }
    if args.csv {
        print!("{}", ablation_csv(&table));
        return;
    }
    if args.table_json {
        println!(
            "{}",
            serde_json::to_string(&table).expect("a table serialises")
        );
        return;
    }
    let n = args.seeds;
    println!(
        "Frontier Chaser ablation: apartment 80 × 60 at 0.15 m, seeds 1–{n}, w_C = {}",
        args.w_c
    );
    print_rows(&table);
    println!("(median d: median distance to 4000 bits cleared over the runs that got there; total, H(m), cells, b/m: means; d 90 %/99 %: median distance to that share of cells resolved)");
    println!("chapter:    lawnmower 10/10 46.0 m 92.6 m 586 b 96.0% 45.5 | nearest 2/10 75.2 m 42.5 m 1722 b 72.7% 83.2 | utility 9/10 33.6 m 71.3 m 370 b 94.9% 76.8");
    println!(
        "{} runs in {:.3} s",
        table.runs.len(),
        elapsed.as_secs_f64()
    );

    // How often the utility policy picks what nearest-frontier would pick.
    println!();
    println!(
        "w_C sweep (utility, seeds 1–{n}): share of decisions that chose the cheapest candidate"
    );
    for w_c in [0.0, 0.35, 0.6, 0.9, 1.2, 1.5, 2.0] {
        let (mut agree, mut total, mut reach) = (0usize, 0usize, Vec::new());
        for seed in 1..=n {
            let (a, t, s) = nearest_agreement(seed, w_c);
            agree += a;
            total += t;
            if let Some(d) = s.distance_to_target_m {
                reach.push(d);
            }
        }
        println!(
            "  w_C = {w_c:<4}  {:>5.1} % of {total:>4} decisions   reached {}/{n}, median {}",
            100.0 * agree as f64 / total.max(1) as f64,
            reach.len(),
            metres(median(reach.clone()))
        );
    }

    // Diminishing returns: where the gain-per-cost floor would stop one run,
    // read off the full run (ε = 0) by the core's stopping analysis.
    println!();
    println!("Stopping by gain-per-cost floor (utility, seed 1): distance and share of the bits the full run (ε = 0) clears");
    let curve = StoppingCurve::new(&World::apartment(), Policy::Utility, 1, args.w_c)
        .expect("valid config");
    for eps in [15.0, 8.0, 6.0, 4.0, 2.0, 1.0, 0.5] {
        let s = curve.stop_at(eps).expect("valid ε");
        println!(
            "  ε = {eps:>4} b/m: stops after {:>5.1} m ({}) holding {:>5.1} %; the remaining {:>5.1} m buy {:>4.1} %",
            s.distance_m,
            s.reason.as_str(),
            100.0 * s.share,
            s.remaining_m,
            100.0 * s.remaining_share
        );
    }
    println!(
        "  full run: {:.1} m, {:.0} bits cleared ({})",
        curve.total_distance_m,
        curve.full_cleared_bits,
        curve.stop_reason.as_str()
    );
}

/// The table's header and rows.
fn print_rows(table: &Ablation) {
    println!(
        "{:<11} {:>9} {:>10} {:>9} {:>8} {:>7} {:>6} {:>9} {:>9} {:>11}",
        "policy",
        "≥4000 b",
        "median d",
        "total",
        "H(m)",
        "cells",
        "b/m",
        "d 90 %",
        "d 99 %",
        "stall steps"
    );
    for row in &table.rows {
        println!(
            "{:<11} {:>9} {:>10} {:>7.1} m {:>6.0} b {:>6.1}% {:>6.1} {:>9} {:>9} {:>5}/{:<5}",
            row.policy.as_str(),
            format!("{}/{}", row.reached, row.runs),
            metres(row.median_distance_to_target_m),
            row.mean_total_distance_m,
            row.mean_final_entropy_bits,
            100.0 * row.mean_cells_resolved,
            row.mean_bits_per_metre,
            metres(row.median_distance_to_90_m),
            metres(row.median_distance_to_99_m),
            row.stall_steps,
            row.steps,
        );
    }
}

/// Every run's stop reason, counted per policy.
fn print_stops(table: &Ablation) {
    for row in &table.rows {
        let mut counts: Vec<(&str, usize)> = Vec::new();
        for r in table.runs.iter().filter(|r| r.summary.policy == row.policy) {
            let reason = r.summary.stop_reason.as_str();
            match counts.iter_mut().find(|(k, _)| *k == reason) {
                Some((_, n)) => *n += 1,
                None => counts.push((reason, 1)),
            }
        }
        let list: Vec<String> = counts.iter().map(|(k, n)| format!("{k} {n}")).collect();
        println!("  {:<11} stops: {}", row.policy.as_str(), list.join(", "));
    }
}

/// The region size over which exercise 6's centroid splitting cuts, cells.
const EXERCISE_6_SPLIT: usize = 12;

/// The failure-mode and remedy tables (with `--json`, every run's summary).
fn failure_modes(args: &Args) {
    let base = args.robustness;
    let settings: Vec<Robustness> = if args.exercise_6 {
        let with = |d_min_m, split_cells| Robustness {
            d_min_m,
            split_cells,
            ..base
        };
        vec![
            with(0.0, 0),
            with(0.5, 0),
            with(1.5, 0),
            with(0.0, EXERCISE_6_SPLIT),
        ]
    } else {
        vec![base]
    };
    for r in settings {
        let table = match ablation_under(&r, &Policy::ALL, args.w_c, args.seeds) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("autonomous_explore: {e}");
                std::process::exit(2);
            }
        };
        if args.json {
            for run in &table.runs {
                println!(
                    "{}",
                    serde_json::to_string(&run.summary).expect("a summary serialises")
                );
            }
            continue;
        }
        println!(
"Frontier Chaser, seeds 1–{}, w_C = {}: {}, inflation {} cells, blacklist {}, d_min = {} m, hysteresis {} b, split regions over {} cells; sensor {} m, {}°, {} beams",
            args.seeds,
            args.w_c,
            if r.windows { "apartment with windows" } else { "apartment" },
            r.inflation,
            if r.blacklist { "on" } else { "off" },
            r.d_min_m,
            r.hysteresis_bits,
            if r.split_cells == 0 { "no".to_string() } else { r.split_cells.to_string() },
            r.range_m,
            r.fov_deg,
            r.beams,
        );
        print_rows(&table);
        print_stops(&table);
        println!();
    }
}

/// The golden runs of the failure modes and their remedies: each mode
/// without and with the remedy the chapter pairs it with.
const GOLDEN_ROBUSTNESS: [(Policy, u64, Robustness); 7] = {
    const fn with(windows: bool, inflation: usize, blacklist: bool) -> Robustness {
        Robustness {
            windows,
            inflation,
            blacklist,
            d_min_m: 0.0,
            hysteresis_bits: 0.0,
            split_cells: 0,
            localization: Localization::Ideal,
            w_g: 0.0,
            range_m: SENSOR_RANGE_DEFAULT,
            fov_deg: SENSOR_FOV_DEG_DEFAULT,
            beams: SENSOR_BEAMS_DEFAULT,
        }
    }
    let chapter = with(false, 1, false);
    [
        // Seed 2: utility stalls at a pane without the blacklist.
        (Policy::Utility, 2, with(true, 1, false)),
        (Policy::Utility, 2, with(true, 1, true)),
        (Policy::Nearest, 2, with(false, 3, false)),
        // Seed 1: nearest stalls rescanning in place.
        (Policy::Nearest, 1, with(false, 1, true)),
        (
            Policy::Nearest,
            1,
            Robustness {
                d_min_m: 0.5,
                ..chapter
            },
        ),
        (
            Policy::Nearest,
            1,
            Robustness {
                split_cells: EXERCISE_6_SPLIT,
                ..chapter
            },
        ),
        (
            Policy::Utility,
            1,
            Robustness {
                hysteresis_bits: 2.0,
                ..chapter
            },
        ),
    ]
};

fn golden_robustness() {
    println!("# Frontier Chaser runs under the failure modes and their remedies (w_C = 0.35).");
    println!("# Regenerate: cargo run --release -p ch24_explore --example autonomous_explore -- --golden-robustness > tests/golden/robustness.txt");
    for (policy, seed, r) in GOLDEN_ROBUSTNESS {
        let name = format!(
            "robustness/policy={policy}/seed={seed}/w_c=0.35/{}",
            r.describe().join("/")
        );
        let run = r
            .config(policy, 0.35)
            .and_then(|c| run_configured(&r.world(), c, seed));
        match run {
            Ok(run) => println!("{name} {}", run.summary.digest),
            Err(e) => {
                eprintln!("{name}: {e}");
                std::process::exit(1);
            }
        }
    }
}

/// Runs the utility policy and counts decisions whose choice is also the
/// minimum-cost candidate (what nearest-frontier would have chosen).
fn nearest_agreement(seed: u64, w_c: f64) -> (usize, usize, Summary) {
    let mut e = Explorer::new(
        World::apartment(),
        Config::new(Policy::Utility).with_w_c(w_c),
        seed,
    )
    .expect("valid config");
    let (mut agree, mut total, mut seen) = (0, 0, 0);
    while e.step() {
        if e.decisions() != seen {
            seen = e.decisions();
            if let Some(d) = e.last_decision() {
                if d.candidates.len() > 1 && d.chosen.is_some() {
                    total += 1;
                    let cheapest = d
                        .candidates
                        .iter()
                        .min_by(|a, b| a.cost_m.total_cmp(&b.cost_m))
                        .expect("non-empty");
                    if cheapest.target == d.candidates[0].target {
                        agree += 1;
                    }
                }
            }
        }
    }
    (agree, total, e.summary())
}

/// `--localization slam`: the utility policy at w_G = 0 and w_G > 0, side by side.
fn slam_table(args: &Args) {
    let w_g = args.w_g.unwrap_or(W_G_DEFAULT);
    let started = std::time::Instant::now();
    let table = or_exit(slam_comparison(
        &World::apartment(),
        args.w_c,
        w_g,
        args.seeds,
    ));
    let elapsed = started.elapsed();
    if args.json {
        print_json(&table.runs);
        return;
    }
    println!(
        "Active SLAM: utility (w_C = {}) with odometry drift, seeds 1–{}",
        args.w_c, args.seeds
    );
    println!(
        "{:<12} {:>14} {:>18} {:>16} {:>14} {:>10} {:>8}",
        "w_G",
        "loop closures",
        "median traj err",
        "median map err",
        "mean distance",
        "mean H(m)",
        "reached"
    );
    for r in &table.rows {
        println!(
            "{:<12} {:>14} {:>16.3} m {:>11.0} cells {:>12.1} m {:>8.0} b {:>5}/{}",
            r.w_g,
            r.loop_closures,
            r.median_trajectory_error_m,
            r.median_map_error_cells,
            r.mean_total_distance_m,
            r.mean_final_entropy_bits,
            r.reached,
            r.runs
        );
    }
    let [a, b] = &table.rows;
    println!(
        "w_G = {}: {:+} loop closures, trajectory error {:+.3} m, map error {:+.0} cells, distance {:+.1} m against w_G = 0",
        b.w_g,
        b.loop_closures as i64 - a.loop_closures as i64,
        b.median_trajectory_error_m - a.median_trajectory_error_m,
        b.median_map_error_cells - a.median_map_error_cells,
        b.mean_total_distance_m - a.mean_total_distance_m
    );
    println!(
        "{} runs in {:.3} s",
        table.runs.len(),
        elapsed.as_secs_f64()
    );
}

/// Digests of `slam` runs: seeds 1–2 at w_G = 0 and at the default.
fn golden_slam() {
    println!("# Frontier Chaser runs with SLAM localization (utility, w_C = 0.35).");
    println!("# Regenerate: cargo run --release -p ch24_explore --example autonomous_explore -- --golden-slam > tests/golden/slam.txt");
    for w_g in [0.0, W_G_DEFAULT] {
        for seed in 1..=2 {
            let config = Config::new(Policy::Utility).with_slam(w_g);
            match run_configured(&World::apartment(), config, seed) {
                Ok(r) => println!(
                    "slam/policy=utility/seed={seed}/w_c=0.35/localization=slam/w_g={w_g} {}",
                    r.summary.digest
                ),
                Err(e) => {
                    eprintln!("slam seed {seed}: {e}");
                    std::process::exit(1);
                }
            }
        }
    }
}

/// The value, or the error on stderr and exit status 2.
fn or_exit<T>(r: Result<T, String>) -> T {
    r.unwrap_or_else(|e| {
        eprintln!("autonomous_explore: {e}");
        std::process::exit(2);
    })
}

/// One summary per line, as `--json` prints them.
fn print_json(runs: &[ch24_explore::explore::AblationRun]) {
    for r in runs {
        println!(
            "{}",
            serde_json::to_string(&r.summary).expect("a summary serialises")
        );
    }
}

/// `--decision-at STEP`: the utility run's last decision after STEP steps, as JSON.
fn decision_at(args: &Args, steps: usize) {
    let mut config = Config::new(Policy::Utility).with_w_c(args.w_c);
    if args.localization == Localization::Slam {
        config = config.with_slam(args.w_g.unwrap_or(W_G_DEFAULT));
    }
    let mut e = or_exit(Explorer::new(World::apartment(), config, 1));
    e.decide(); // as the widget does before its first step
    for _ in 0..steps {
        if !e.step() {
            break;
        }
    }
    println!(
        "{}",
        serde_json::to_string(&e.last_decision()).expect("a decision serialises")
    );
}
