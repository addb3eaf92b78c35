//! The calibration sweep: scores model parameter sets against the chapter's
//! figures (`ch24_explore::fidelity`). Not part of CI; it takes minutes.
//!
//! ```text
//! cargo run --release -p ch24_explore --example calibrate                  # one factor at a time from the defaults
//! cargo run --release -p ch24_explore --example calibrate -- --base pbeams=24,lfree=-1 --only pbeams,q
//! cargo run --release -p ch24_explore --example calibrate -- --eval pbeams=24,lfree=-1   # one set, every row
//! ```
//!
//! A set is `key=value,…` over the model's physical parameters: `beams`,
//! `fov` (degrees), `range` (m, sensor and planner), `sigma` (range noise, m),
//! `pbeams` (planner's modelled beams), `q` (planner's reliability), `lfree`,
//! `locc` (inverse model), `stall` (stall rule, steps), `eps` (default floor
//! ε, b/m), `slip` and `dnoise` (corridor motion and detector noise),
//! `map` (an ASCII floorplan file at 0.15 m).
//!
//! The score of a set is the sum over figures of how far each is outside its
//! band, in band widths (0 when it holds). The crossover's row is scored from
//! the shares at w_C = 0.7, 0.9 and 1.1 (the full 0.05 grid is the fidelity
//! example's); a share at 0.9 of ½ ± 0.1 stands for "crosses near 0.9".

use ch24_explore::explore::World;
use ch24_explore::fidelity::{cheapest_share, figures_of, Figure, Groups, Model, SEEDS};

fn apply(model: &mut Model, key: &str, value: &str) -> Result<(), String> {
    let num = || {
        value
            .parse::<f64>()
            .map_err(|_| format!("{key}={value}: not a number"))
    };
    let c = &mut model.explore;
    match key {
        "beams" => c.sensor.n_beams = num()? as usize,
        "fov" => {
            c.sensor.fov = num()?.to_radians();
            c.planner.fov = c.sensor.fov;
        }
        "range" => {
            c.sensor.max_range = num()?;
            c.planner.max_range = c.sensor.max_range;
        }
        "sigma" => c.sensor.noise_sigma = num()?,
        "pbeams" => c.planner.n_beams = num()? as usize,
        "q" => c.planner.q = num()?,
        "lfree" => c.inverse.l_free = num()?,
        "locc" => c.inverse.l_occ = num()?,
        "stall" => c.max_stall = num()? as usize,
        "eps" => c.epsilon = num()?,
        "slip" => model.detour.slip = num()?,
        "dnoise" => model.detour.noise = num()?,
        "map" => {
            let text = std::fs::read_to_string(value).map_err(|e| format!("{value}: {e}"))?;
            model.world = World::from_ascii(&text, 0.15).map_err(|e| e.to_string())?;
        }
        other => return Err(format!("unknown parameter {other:?}")),
    }
    Ok(())
}

fn parse_set(model: &mut Model, set: &str) -> Result<(), String> {
    for kv in set.split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| format!("{kv:?} is not key=value"))?;
        apply(model, k, v)?;
    }
    Ok(())
}

const GROUPS: Groups = Groups {
    ablation: true,
    crossover: false,
    stopping: true,
    completeness: false,
    detour: true,
    d_opt: true,
};

/// The figures of a set, the crossover's shares standing in for its rows.
fn evaluate(model: &Model) -> Result<Vec<Figure>, String> {
    let mut figs = figures_of(model, GROUPS)?;
    let band = |name: &str, ours: f64, low: f64, high: f64, chapter: f64| Figure {
        figure: name.into(),
        chapter,
        ours,
        low,
        high,
        holds: low <= ours && ours <= high,
    };
    let at = |w| cheapest_share(model, w, SEEDS).map(|s| 100.0 * s);
    figs.push(band(
        "share of cheapest at 0.7 (%)",
        at(0.7)?,
        0.0,
        50.0,
        50.0,
    ));
    figs.push(band(
        "share of cheapest at 0.9 (%)",
        at(0.9)?,
        40.0,
        60.0,
        50.0,
    ));
    figs.push(band(
        "share of cheapest at 1.1 (%)",
        at(1.1)?,
        75.0,
        100.0,
        75.0,
    ));
    Ok(figs)
}

fn group_of(figure: &str) -> &'static str {
    if figure.starts_with("lawnmower")
        || figure.starts_with("nearest")
        || figure.starts_with("utility")
        || figure.starts_with("bits per")
        || figure.starts_with("most of")
    {
        "ablation"
    } else if figure.starts_with("share") {
        "crossover"
    } else if figure.starts_with('ε') {
        "stopping"
    } else if figure.starts_with("detour") {
        "detour"
    } else {
        "d_opt"
    }
}

const GROUP_NAMES: [&str; 5] = ["ablation", "crossover", "stopping", "detour", "d_opt"];

fn scores(figs: &[Figure]) -> (f64, [f64; 5], usize) {
    let mut by = [0.0; 5];
    for f in figs {
        let g = GROUP_NAMES
            .iter()
            .position(|n| *n == group_of(&f.figure))
            .expect("a known group");
        by[g] += f.miss();
    }
    let held = figs.iter().filter(|f| f.holds).count();
    (by.iter().sum(), by, held)
}

fn line(label: &str, figs: &[Figure], base: Option<&[Figure]>) {
    let (total, by, held) = scores(figs);
    print!(
        "{label:<28} score {total:>6.2}  held {held:>2}/{}  ",
        figs.len()
    );
    for (n, s) in GROUP_NAMES.iter().zip(by) {
        print!("{n} {s:>5.2}  ");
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

fn main() {
    let mut base_set = String::new();
    let mut only: Option<Vec<String>> = None;
    let mut eval: Option<String> = None;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        match flag.as_str() {
            "--base" => base_set = it.next().unwrap_or_default(),
            "--only" => {
                only = Some(
                    it.next()
                        .unwrap_or_default()
                        .split(',')
                        .map(String::from)
                        .collect(),
                )
            }
            "--eval" => eval = it.next(),
            other => {
                eprintln!(
                    "calibrate: unknown flag {other:?} (use --base SET, --only KEYS, --eval SET)"
                );
                std::process::exit(2);
            }
        }
    }
    let fail = |e: String| -> ! {
        eprintln!("calibrate: {e}");
        std::process::exit(2)
    };
    let mut base = Model::default();
    parse_set(&mut base, &base_set).unwrap_or_else(|e| fail(e));
    if let Some(set) = eval {
        let mut m = base.clone();
        parse_set(&mut m, &set).unwrap_or_else(|e| fail(e));
        let figs = evaluate(&m).unwrap_or_else(|e| fail(e));
        for f in &figs {
            println!(
                "{:<66} {:>9.3} {:>9.3} [{:.3}, {:.3}] {}",
                f.figure,
                f.chapter,
                f.ours,
                f.low,
                f.high,
                if f.holds { "yes" } else { "NO" }
            );
        }
        line(&set, &figs, None);
        return;
    }
    let started = std::time::Instant::now();
    let base_figs = evaluate(&base).unwrap_or_else(|e| fail(e));
    line(&format!("base {{{base_set}}}"), &base_figs, None);
    for (key, values) in AXES {
        if only.as_ref().is_some_and(|o| !o.iter().any(|k| k == key)) {
            continue;
        }
        for v in values {
            let mut m = base.clone();
            if let Err(e) = apply(&mut m, key, v) {
                fail(e)
            }
            match evaluate(&m) {
                Ok(figs) => line(&format!("{key}={v}"), &figs, Some(&base_figs)),
                Err(e) => println!("{key}={v}: {e}"),
            }
        }
    }
    eprintln!("sweep took {:.0} s", started.elapsed().as_secs_f64());
}
