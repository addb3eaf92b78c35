//! The calibration: scores model parameter sets against the chapter's
//! figures (`ch24_explore::fidelity`). Not part of CI; it takes minutes.
//!
//! ```text
//! cargo run --release -p ch24_explore --example calibrate                  # one factor at a time from the defaults
//! cargo run --release -p ch24_explore --example calibrate -- --base pbeams=24,lfree=-1 --only pbeams,q
//! cargo run --release -p ch24_explore --example calibrate -- --eval pbeams=24,lfree=-1   # one set, every row
//! cargo run --release -p ch24_explore --example calibrate -- --eval pbeams=24 --held-out # … beside seeds 11–30
//! cargo run --release -p ch24_explore --example calibrate -- --eval pbeams=24 --full     # the fidelity table's own rows
//! cargo run --release -p ch24_explore --example calibrate -- --search 20000 --seed 1    # the joint search
//! ```
//!
//! A set is `key=value,…` over the keys of [`set::KEYS`] (and `map`, an
//! ASCII floorplan file at 0.15 m). The score of a set ([`set::Score`]) ranks
//! the chapter's sentences first, then every row by how far it is outside its
//! band, in band widths. The crossover's row is scored from the shares at
//! w_C = 0.7, 0.9 and 1.1.
//!
//! `--search N` draws N sets at random over [`search::SPACE`], refines the
//! best `--refine K` (default 4) and the defaults by a pattern search of
//! `--rounds R` rounds each (default 4; a round moves to the best neighbour
//! along one axis, or halves the step), and prints what it scored, how long it
//! took, the front ([`front`]) and its knees, and the rows that pull against
//! each other. Every set scored is appended to `--log FILE` (default
//! `target/calibrate-search.jsonl`) as one JSON line.

mod floorplan;
mod front;
mod search;
mod set;

use std::sync::Mutex;

use ch24_explore::fidelity::{
    crossover, figures_of, Figure, Groups, Model, CROSSOVER_BAND, CROSSOVER_STEP, HELD_OUT_SEEDS,
};
use ch24_explore::rng::SeededRng;

use crate::search::{neighbours, point_of, random_points, score_all, set_of, Scored};
use crate::set::{
    apply, evaluate, keeps_sentences, parse_set, rank, ranks_above, Score, GROUP_NAMES,
};

fn line(label: &str, figs: &[Figure], base: Option<&[Figure]>) {
    let s = Score::of(figs);
    print!(
        "{label:<28} score {:>6.2}  held {:>2}/{}  sentences {}/{}  ",
        s.weighted, s.held, s.rows, s.sentences_held, s.sentences
    );
    for (n, m) in GROUP_NAMES.iter().zip(s.by_group) {
        print!("{n} {m:>5.2}  ");
    }
    println!();
    if let Some(base) = base {
        let (mut better, mut worse) = (Vec::new(), Vec::new());
        for (f, b) in figs.iter().zip(base) {
            let (m, mb) = (f.miss(), b.miss());
            if m + 1e-9 < mb {
                better.push(format!("{} ({:.1})", f.figure, f.ours));
            } else if m > mb + 1e-9 {
                worse.push(format!("{} ({:.1})", f.figure, f.ours));
            }
        }
        if !better.is_empty() {
            println!("    better: {}", better.join("; "));
        }
        if !worse.is_empty() {
            println!("    worse:  {}", worse.join("; "));
        }
    }
}

/// The one-factor-at-a-time axes of the default sweep.
const AXES: [(&str, &[&str]); 12] = [
    ("pbeams", &["24", "36", "61"]),
    ("q", &["0.8", "0.95"]),
    ("lfree", &["-0.85", "-1.0", "-2.197"]),
    ("locc", &["2.197"]),
    ("beams", &["31", "121"]),
    ("range", &["3.5", "6"]),
    ("fov", &["180", "360"]),
    ("sigma", &["0.01", "0.06"]),
    ("stall", &["15", "60"]),
    ("eps", &["0.25", "1"]),
    ("slip", &["0.3", "0.35", "0.4"]),
    ("dnoise", &["0.12", "0.15"]),
];

/// Every group the sweep and `--eval` score (the crossover by its shares).
const SWEEP_GROUPS: Groups = Groups {
    ablation: true,
    crossover: false,
    stopping: true,
    completeness: true,
    detour: true,
    d_opt: true,
};

struct Args {
    base: String,
    only: Option<Vec<String>>,
    eval: Option<String>,
    held_out: bool,
    full: bool,
    search: Option<usize>,
    seed: u64,
    threads: usize,
    refine: usize,
    rounds: usize,
    log: String,
    from: Vec<String>,
}

fn args() -> Result<Args, String> {
    let mut a = Args {
        base: String::new(),
        only: None,
        eval: None,
        held_out: false,
        full: false,
        search: None,
        seed: 1,
        threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        refine: 4,
        rounds: 4,
        log: "target/calibrate-search.jsonl".into(),
        from: Vec::new(),
    };
    let mut it = std::env::args().skip(1);
    let num = |v: Option<String>, flag: &str| -> Result<u64, String> {
        v.as_deref()
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| format!("{flag} needs a whole number"))
    };
    while let Some(flag) = it.next() {
        match flag.as_str() {
            "--base" => a.base = it.next().unwrap_or_default(),
            "--only" => {
                a.only = Some(
                    it.next()
                        .unwrap_or_default()
                        .split(',')
                        .map(String::from)
                        .collect(),
                )
            }
            "--eval" => a.eval = it.next(),
            "--held-out" => a.held_out = true,
            "--full" => a.full = true,
            "--search" => a.search = Some(num(it.next(), "--search")? as usize),
            "--seed" => a.seed = num(it.next(), "--seed")?,
            "--threads" => a.threads = num(it.next(), "--threads")?.max(1) as usize,
            "--refine" => a.refine = num(it.next(), "--refine")? as usize,
            "--rounds" => a.rounds = num(it.next(), "--rounds")? as usize,
            "--log" => a.log = it.next().ok_or("--log needs a file")?,
            "--from" => a.from.push(it.next().ok_or("--from needs a file")?),
            other => {
                return Err(format!(
                    "unknown flag {other:?} (use --base SET, --only KEYS, --eval SET [--held-out] [--full], \
                     --search N [--seed S] [--threads T] [--refine K] [--rounds R] [--log FILE] [--from LOG]…)"
                ))
            }
        }
    }
    Ok(a)
}

fn main() {
    let fail = |e: String| -> ! {
        eprintln!("calibrate: {e}");
        std::process::exit(2)
    };
    let a = args().unwrap_or_else(|e| fail(e));
    let mut base = Model::default();
    parse_set(&mut base, &a.base).unwrap_or_else(|e| fail(e));
    if let Some(set) = &a.eval {
        let mut m = base.clone();
        parse_set(&mut m, set).unwrap_or_else(|e| fail(e));
        // --full: the fidelity table's own rows (the crossover read on the
        // whole 0.05 grid), as adopting the set would make them.
        let rows = |m: &Model| {
            if a.full {
                figures_of(m, Groups::ALL)
            } else {
                evaluate(m, SWEEP_GROUPS)
            }
        };
        let figs = rows(&m).unwrap_or_else(|e| fail(e));
        let held = a.held_out.then(|| {
            let mut h = m.clone();
            h.seeds = HELD_OUT_SEEDS;
            rows(&h).unwrap_or_else(|e| fail(e))
        });
        if held.is_some() {
            println!(
                "{:<66} {:>9} {:>9} {:>9}  band",
                "figure", "chapter", "1–10", "11–30"
            );
        }
        for (i, f) in figs.iter().enumerate() {
            let other = held
                .as_ref()
                .map(|h| {
                    format!(
                        " {:>9.3} {}",
                        h[i].ours,
                        if h[i].holds { "yes" } else { "NO " }
                    )
                })
                .unwrap_or_default();
            println!(
                "{:<66} {:>9.3} {:>9.3} {}{other} [{:.3}, {:.3}]{}",
                f.figure,
                f.chapter,
                f.ours,
                if f.holds { "yes" } else { "NO " },
                f.low,
                f.high,
                if f.sentence { " sentence" } else { "" }
            );
        }
        line(set, &figs, None);
        if let Some(h) = &held {
            line("seeds 11–30", h, None);
        }
        return;
    }
    if let Some(n) = a.search {
        run_search(&base, &a, n).unwrap_or_else(|e| fail(e));
        return;
    }
    let started = std::time::Instant::now();
    let base_figs = evaluate(&base, SWEEP_GROUPS).unwrap_or_else(|e| fail(e));
    line(&format!("base {{{}}}", a.base), &base_figs, None);
    for (key, values) in AXES {
        if a.only.as_ref().is_some_and(|o| !o.iter().any(|k| k == key)) {
            continue;
        }
        for v in values {
            let mut m = base.clone();
            if let Err(e) = apply(&mut m, key, v) {
                fail(e)
            }
            match evaluate(&m, SWEEP_GROUPS) {
                Ok(figs) => line(&format!("{key}={v}"), &figs, Some(&base_figs)),
                Err(e) => println!("{key}={v}: {e}"),
            }
        }
    }
    eprintln!("sweep took {:.0} s", started.elapsed().as_secs_f64());
}

/// Whether the crossover's row holds for `set`: the first `w_C` of the 0.05
/// grid at which the share of cheapest choices reaches ½ lies in the band.
fn crossover_holds(base: &Model, set: &str) -> Result<bool, String> {
    let mut m = base.clone();
    parse_set(&mut m, set)?;
    let w = crossover(&m, m.seeds.clone(), CROSSOVER_STEP)?;
    Ok(w.is_some_and(|w| (CROSSOVER_BAND.0..=CROSSOVER_BAND.1).contains(&w)))
}

fn run_search(base: &Model, a: &Args, n: usize) -> Result<(), String> {
    let started = std::time::Instant::now();
    let log = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&a.log)
        .map_err(|e| format!("{}: {e}", a.log))?;
    let log = Mutex::new(log);
    // The defaults, as a point of the space: the reference every set is
    // measured against ("loses no sentence").
    let defaults = Scored::new(
        set_of(&search::DEFAULTS),
        evaluate(base, crate::set::EXPLORE_GROUPS)?,
    );
    let mut all: Vec<Scored> = Vec::new();
    for file in &a.from {
        let text = std::fs::read_to_string(file).map_err(|e| format!("{file}: {e}"))?;
        for (i, l) in text.lines().enumerate() {
            all.push(
                search::read_record(l, &defaults.figures)
                    .map_err(|e| format!("{file}:{}: {e}", i + 1))?,
            );
        }
    }
    let earlier = all.len();
    let sets = search::sets_of(&random_points(a.seed, n));
    all.extend(
        score_all(base, &sets, a.threads, &log)
            .into_iter()
            .flatten(),
    );
    let sampled = all.len() - earlier;
    eprintln!(
        "sampled {sampled} of {n} sets in {:.0} s",
        started.elapsed().as_secs_f64()
    );
    // Refinement: from the defaults and the best K, a pattern search: each
    // round scores the neighbours along every axis and moves to the best one
    // that ranks above the current set, or halves the step when none does.
    // A set that keeps the defaults' sentences ranks above one that does not.
    let better = |x: &Scored, y: &Scored| ranks_above(&x.figures, &y.figures, &defaults.figures);
    // Best first.
    let by_rank = |x: &Scored, y: &Scored| {
        rank(&y.figures, &defaults.figures)
            .partial_cmp(&rank(&x.figures, &defaults.figures))
            .unwrap_or(std::cmp::Ordering::Equal)
    };
    let mut order: Vec<usize> = (0..all.len()).collect();
    order.sort_by(|&x, &y| by_rank(&all[x], &all[y]));
    let mut rng = SeededRng::new(a.seed ^ 0x5eed);
    let mut starts = vec![defaults.clone()];
    // Earlier logs may hold sets off the grid: their starts are put on it
    // and scored again.
    let picked: Vec<search::Point> = order
        .iter()
        .take(a.refine)
        .filter_map(|&i| point_of(&all[i].set))
        .collect();
    starts.extend(
        score_all(base, &search::sets_of(&picked), a.threads, &log)
            .into_iter()
            .flatten(),
    );
    let mut refined = Vec::new();
    for start in starts {
        let mut best = start;
        let mut point = point_of(&best.set).ok_or("a search set parses back")?;
        let mut scale = 0.08;
        for _ in 0..a.rounds {
            let cands = search::sets_of(&neighbours(&point, scale, &mut rng));
            let mut improving: Vec<Scored> = Vec::new();
            for s in score_all(base, &cands, a.threads, &log)
                .into_iter()
                .flatten()
            {
                if better(&s, &best) {
                    improving.push(s.clone());
                }
                all.push(s);
            }
            // The shares stand in for the crossover's row while sampling; a
            // move is taken only when the row itself (the whole 0.05 grid)
            // holds, as it does for the defaults.
            improving.sort_by(by_rank);
            let mut moved = false;
            for s in improving {
                if crossover_holds(base, &s.set)? {
                    best = s;
                    moved = true;
                    break;
                }
            }
            // Move to the best neighbour; where none is better, look closer.
            if moved {
                point = point_of(&best.set).ok_or("a search set parses back")?;
            } else {
                scale /= 2.0;
            }
        }
        refined.push(best);
    }
    let secs = started.elapsed().as_secs_f64();
    println!(
        "scored {} sets ({earlier} from earlier logs, {sampled} random, {} in refinement) in {secs:.0} s on {} threads",
        all.len(),
        all.len() - sampled - earlier,
        a.threads
    );
    let brief = |s: &Scored| {
        format!(
            "held {}/{}  sentences {}/{}  score {:.2}  keeps the defaults' sentences: {}",
            s.score.held,
            s.score.rows,
            s.score.sentences_held,
            s.score.sentences,
            s.score.weighted,
            keeps_sentences(&s.figures, &defaults.figures)
        )
    };
    println!("defaults: {}", brief(&defaults));
    for r in &refined {
        println!("refined:  {}\n          {}", brief(r), r.set);
    }
    let keeping: Vec<&Scored> = all
        .iter()
        .filter(|s| keeps_sentences(&s.figures, &defaults.figures))
        .collect();
    println!(
        "{} sets keep every sentence the defaults hold",
        keeping.len()
    );
    if let Some(best) = keeping.iter().copied().reduce(|b, s| {
        if (s.score.held, -s.score.weighted) > (b.score.held, -b.score.weighted) {
            s
        } else {
            b
        }
    }) {
        println!(
            "most rows among them: {}\n          {}",
            brief(best),
            best.set
        );
    }
    let held_hist = {
        let mut h = std::collections::BTreeMap::new();
        for s in &all {
            *h.entry(s.score.held).or_insert(0usize) += 1;
        }
        h
    };
    println!("rows held → sets: {held_hist:?}");
    let f = front::front(&all);
    println!("\nthe front: {} sets\n", f.len());
    println!("{}", front::markdown(&front::knees(&f)));
    println!("rows that pull against each other (correlation of their misses):");
    for (x, y, r) in front::pulls(&all, 12) {
        println!("  {r:+.2}  {x}  ↔  {y}");
    }
    Ok(())
}
