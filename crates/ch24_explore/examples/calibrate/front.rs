//! The front of a search: the sets no other set beats in every group of
//! rows, the sets at its knees, and the rows that pull against each other.

use crate::search::Scored;
use crate::set::GROUP_NAMES;

/// The objectives, all to be made small: each Frontier Chaser group's miss,
/// and the sentences not held.
fn objectives(s: &Scored) -> [f64; 5] {
    let g = &s.score.by_group;
    [
        g[0],
        g[1],
        g[2],
        g[3],
        (s.score.sentences - s.score.sentences_held) as f64,
    ]
}

pub const OBJECTIVES: [&str; 5] = [
    "ablation",
    "crossover",
    "stopping",
    "completeness",
    "sentences lost",
];

fn dominates(a: &[f64; 5], b: &[f64; 5]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

/// The non-dominated sets, in the order given (duplicates of an objective
/// vector kept once).
pub fn front(all: &[Scored]) -> Vec<&Scored> {
    let objs: Vec<[f64; 5]> = all.iter().map(objectives).collect();
    let mut out: Vec<&Scored> = Vec::new();
    let mut kept: Vec<[f64; 5]> = Vec::new();
    for (i, s) in all.iter().enumerate() {
        let o = &objs[i];
        if objs.iter().any(|p| dominates(p, o)) || kept.contains(o) {
            continue;
        }
        kept.push(*o);
        out.push(s);
    }
    out
}

/// The knees: the front's best set in each objective, and the one with the
/// smallest sum of objectives scaled to the front's range.
pub fn knees<'a>(front: &[&'a Scored]) -> Vec<(String, &'a Scored)> {
    let mut out = Vec::new();
    if front.is_empty() {
        return out;
    }
    let objs: Vec<[f64; 5]> = front.iter().map(|s| objectives(s)).collect();
    for (k, name) in OBJECTIVES.iter().enumerate() {
        let best = (0..front.len())
            .min_by(|&a, &b| {
                objs[a][k]
                    .total_cmp(&objs[b][k])
                    .then(front[a].score.weighted.total_cmp(&front[b].score.weighted))
            })
            .expect("a front");
        out.push((format!("best {name}"), front[best]));
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 5], [f64::NEG_INFINITY; 5]);
    for o in &objs {
        for k in 0..5 {
            lo[k] = lo[k].min(o[k]);
            hi[k] = hi[k].max(o[k]);
        }
    }
    let scaled = |o: &[f64; 5]| -> f64 {
        (0..5)
            .map(|k| (o[k] - lo[k]) / (hi[k] - lo[k]).max(1e-9))
            .sum()
    };
    let balanced = (0..front.len())
        .min_by(|&a, &b| scaled(&objs[a]).total_cmp(&scaled(&objs[b])))
        .expect("a front");
    out.push(("balanced".into(), front[balanced]));
    out
}

/// Pairs of rows whose misses move against each other across the sets
/// scored (Pearson correlation of the misses), most opposed first; only rows
/// that miss in at least a twentieth of the sets.
pub fn pulls(all: &[Scored], top: usize) -> Vec<(String, String, f64)> {
    let Some(first) = all.first() else {
        return Vec::new();
    };
    let n = first.figures.len();
    let misses: Vec<Vec<f64>> = (0..n)
        .map(|r| all.iter().map(|s| s.figures[r].miss()).collect())
        .collect();
    let live: Vec<usize> = (0..n)
        .filter(|&r| misses[r].iter().filter(|&&m| m > 0.0).count() * 20 >= all.len())
        .filter(|&r| misses[r].contains(&0.0))
        .collect();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let mut out = Vec::new();
    for (i, &a) in live.iter().enumerate() {
        for &b in &live[i + 1..] {
            let (x, y) = (&misses[a], &misses[b]);
            let (mx, my) = (mean(x), mean(y));
            let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
            for (p, q) in x.iter().zip(y) {
                sxy += (p - mx) * (q - my);
                sxx += (p - mx) * (p - mx);
                syy += (q - my) * (q - my);
            }
            let r = sxy / libm::sqrt(sxx * syy).max(1e-12);
            out.push((
                first.figures[a].figure.clone(),
                first.figures[b].figure.clone(),
                r,
            ));
        }
    }
    out.sort_by(|a, b| a.2.total_cmp(&b.2));
    out.truncate(top);
    out
}

/// The front as a Markdown table: each set's group misses, rows and
/// sentences held.
pub fn markdown(knees: &[(String, &Scored)]) -> String {
    let mut s = String::from("| knee | rows held | sentences held |");
    for g in &GROUP_NAMES[..4] {
        s.push_str(&format!(" {g} |"));
    }
    s.push_str(" set |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (name, k) in knees {
        s.push_str(&format!(
            "| {name} | {}/{} | {}/{} |",
            k.score.held, k.score.rows, k.score.sentences_held, k.score.sentences
        ));
        for g in &k.score.by_group[..4] {
            s.push_str(&format!(" {g:.2} |"));
        }
        s.push_str(&format!(" `{}` |\n", k.set));
    }
    s
}
