//! A parameter set (`key=value,…`), the model it makes, and its score.

use ch24_explore::explore::World;
use ch24_explore::fidelity::{cheapest_share, figures_of, Figure, Groups, Model};

use crate::floorplan::apartment_with_doors;

/// Every key a set may name, with what it sets.
pub const KEYS: [(&str, &str); 17] = [
    ("beams", "the sensor's beams"),
    ("fov", "field of view, degrees (sensor and planner)"),
    ("range", "reach, metres (sensor and planner)"),
    ("sigma", "range noise, metres"),
    ("pbeams", "the planner's modelled beams"),
    ("q", "the planner's reliability"),
    ("lfree", "inverse model: log-odds of a pass-through"),
    ("locc", "inverse model: log-odds of a hit"),
    ("stall", "stall rule, steps"),
    ("eps", "default floor ε, b/m"),
    ("radius", "target radius, cells"),
    ("lanes", "lawnmower lane spacing, cells"),
    ("margin", "lawnmower margin from the border, cells"),
    ("minsize", "smallest frontier region, cells"),
    (
        "doors",
        "corridor doorways placed by this seed (0: as shipped)",
    ),
    ("slip", "corridor slip (detour)"),
    ("dnoise", "detector noise (detour)"),
];

pub fn apply(model: &mut Model, key: &str, value: &str) -> Result<(), String> {
    let num = || {
        value
            .parse::<f64>()
            .map_err(|_| format!("{key}={value}: not a number"))
    };
    let whole = || {
        value
            .parse::<u64>()
            .map_err(|_| format!("{key}={value}: not a whole number"))
    };
    let c = &mut model.explore;
    match key {
        "beams" => c.sensor.n_beams = whole()? as usize,
        "fov" => {
            c.sensor.fov = num()?.to_radians();
            c.planner.fov = c.sensor.fov;
        }
        "range" => {
            c.sensor.max_range = num()?;
            c.planner.max_range = c.sensor.max_range;
        }
        "sigma" => c.sensor.noise_sigma = num()?,
        "pbeams" => c.planner.n_beams = whole()? as usize,
        "q" => c.planner.q = num()?,
        "lfree" => c.inverse.l_free = num()?,
        "locc" => c.inverse.l_occ = num()?,
        "stall" => c.max_stall = whole()? as usize,
        "eps" => c.epsilon = num()?,
        "radius" => c.target_radius = whole()? as usize,
        "lanes" => c.lane_spacing = whole()? as usize,
        "margin" => c.lane_margin = whole()? as usize,
        "minsize" => c.min_frontier_size = whole()? as usize,
        "doors" => {
            model.world = World::from_ascii(&apartment_with_doors(whole()?), 0.15)
                .map_err(|e| e.to_string())?
        }
        "slip" => model.detour.slip = num()?,
        "dnoise" => model.detour.noise = num()?,
        "map" => {
            let text = std::fs::read_to_string(value).map_err(|e| format!("{value}: {e}"))?;
            model.world = World::from_ascii(&text, 0.15).map_err(|e| e.to_string())?;
        }
        other => {
            let keys: Vec<&str> = KEYS.iter().map(|(k, _)| *k).collect();
            return Err(format!(
                "unknown parameter {other:?} (keys: {}, map)",
                keys.join(", ")
            ));
        }
    }
    Ok(())
}

pub fn parse_set(model: &mut Model, set: &str) -> Result<(), String> {
    for kv in set.split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| format!("{kv:?} is not key=value"))?;
        apply(model, k, v)?;
    }
    Ok(())
}

/// The Frontier Chaser's groups: the detour's and the scenario's figures
/// depend on no key but `slip` and `dnoise`, and `--detour` adds them.
pub const EXPLORE_GROUPS: Groups = Groups {
    ablation: true,
    crossover: false,
    stopping: true,
    completeness: true,
    detour: false,
    d_opt: false,
};

/// The figures of a set, the crossover's shares standing in for its rows:
/// a share at 0.9 of ½ ± 0.1 stands for "crosses near 0.9" (the full 0.05
/// grid is the fidelity example's).
pub fn evaluate(model: &Model, groups: Groups) -> Result<Vec<Figure>, String> {
    let mut figs = figures_of(model, groups)?;
    let at = |w| cheapest_share(model, w, model.seeds.clone()).map(|s| 100.0 * s);
    let share = |name: &str, ours: f64, low: f64, high: f64, chapter: f64, sentence: bool| Figure {
        figure: name.into(),
        chapter,
        ours,
        low,
        high,
        holds: low <= ours && ours <= high,
        sentence,
    };
    figs.push(share(
        "share of cheapest at 0.7 (%)",
        at(0.7)?,
        0.0,
        50.0,
        50.0,
        false,
    ));
    figs.push(share(
        "share of cheapest at 0.9 (%)",
        at(0.9)?,
        40.0,
        60.0,
        50.0,
        true,
    ));
    figs.push(share(
        "share of cheapest at 1.1 (%)",
        at(1.1)?,
        75.0,
        100.0,
        75.0,
        false,
    ));
    Ok(figs)
}

/// The groups a figure is scored in.
pub const GROUP_NAMES: [&str; 6] = [
    "ablation",
    "crossover",
    "stopping",
    "completeness",
    "detour",
    "d_opt",
];

pub fn group_of(figure: &str) -> usize {
    let name = if figure.starts_with("lawnmower")
        || figure.starts_with("nearest")
        || figure.starts_with("utility")
        || figure.starts_with("bits per")
        || figure.starts_with("most of")
    {
        "ablation"
    } else if figure.starts_with("share") || figure.starts_with("w_C") {
        "crossover"
    } else if figure.starts_with('ε') {
        "stopping"
    } else if figure.starts_with("doorways") {
        "completeness"
    } else if figure.starts_with("detour") {
        "detour"
    } else {
        "d_opt"
    };
    GROUP_NAMES
        .iter()
        .position(|n| *n == name)
        .expect("a known group")
}

/// A sentence row weighs this many number rows in the score.
pub const SENTENCE_WEIGHT: f64 = 10.0;

/// A set's score: sentences first, then every row by its distance outside
/// its band (in band widths), a sentence's distance weighed
/// [`SENTENCE_WEIGHT`] times.
#[derive(Clone, Debug, PartialEq)]
pub struct Score {
    pub held: usize,
    pub rows: usize,
    pub sentences_held: usize,
    pub sentences: usize,
    /// Σ weight × miss.
    pub weighted: f64,
    /// Σ miss per group of [`GROUP_NAMES`].
    pub by_group: [f64; 6],
}

impl Score {
    pub fn of(figs: &[Figure]) -> Self {
        let mut by_group = [0.0; 6];
        let mut weighted = 0.0;
        for f in figs {
            by_group[group_of(&f.figure)] += f.miss();
            weighted += f.miss() * if f.sentence { SENTENCE_WEIGHT } else { 1.0 };
        }
        Self {
            held: figs.iter().filter(|f| f.holds).count(),
            rows: figs.len(),
            sentences_held: figs.iter().filter(|f| f.sentence && f.holds).count(),
            sentences: figs.iter().filter(|f| f.sentence).count(),
            weighted,
            by_group,
        }
    }
}

/// The search's order of sets (larger is better): keeping every sentence
/// that `base` holds, then more sentences, then more rows, then a smaller
/// weighted distance.
pub fn rank(figs: &[Figure], base: &[Figure]) -> (bool, usize, usize, f64) {
    let s = Score::of(figs);
    (
        keeps_sentences(figs, base),
        s.sentences_held,
        s.held,
        -s.weighted,
    )
}

/// Whether `figs` ranks above `other` ([`rank`]).
pub fn ranks_above(figs: &[Figure], other: &[Figure], base: &[Figure]) -> bool {
    rank(figs, base).partial_cmp(&rank(other, base)) == Some(std::cmp::Ordering::Greater)
}

/// Whether `figs` holds every sentence row that `base` holds.
pub fn keeps_sentences(figs: &[Figure], base: &[Figure]) -> bool {
    figs.iter()
        .zip(base)
        .all(|(f, b)| !(b.sentence && b.holds) || f.holds)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fig(name: &str, ours: f64, sentence: bool) -> Figure {
        Figure {
            figure: name.into(),
            chapter: 1.0,
            ours,
            low: 0.0,
            high: 1.0,
            holds: (0.0..=1.0).contains(&ours),
            sentence,
        }
    }

    #[test]
    fn sentences_count_first_then_rows_then_distance() {
        let base = [fig("a", 9.0, true), fig("b", 9.0, false)];
        let a = [fig("a", 0.5, true), fig("b", 3.0, false)];
        let b = [fig("a", 2.0, true), fig("b", 0.5, false)];
        assert!(
            ranks_above(&a, &b, &base) && !ranks_above(&b, &a, &base),
            "a sentence beats a row"
        );
        let c = [fig("a", 0.5, true), fig("b", 1.5, false)];
        assert!(ranks_above(&c, &a, &base), "nearer the band is better");
        assert!(!ranks_above(&a, &a, &base));
        assert_eq!(Score::of(&b).weighted, SENTENCE_WEIGHT * 1.0);
        // Losing a sentence the base holds ranks below everything that keeps them.
        let held = [fig("a", 0.5, true), fig("b", 9.0, false)];
        assert!(ranks_above(
            &[fig("a", 1.0, true), fig("b", 9.0, false)],
            &[fig("a", 2.0, true), fig("b", 0.5, false)],
            &held
        ));
    }

    #[test]
    fn a_set_keeps_sentences_only_if_every_held_sentence_still_holds() {
        let base = [
            fig("a", 0.5, true),
            fig("b", 3.0, true),
            fig("c", 0.5, false),
        ];
        assert!(keeps_sentences(
            &[
                fig("a", 1.0, true),
                fig("b", 9.0, true),
                fig("c", 7.0, false)
            ],
            &base
        ));
        assert!(!keeps_sentences(
            &[
                fig("a", 2.0, true),
                fig("b", 0.5, true),
                fig("c", 0.5, false)
            ],
            &base
        ));
    }

    #[test]
    fn unknown_keys_and_bad_values_are_refused() {
        let mut m = Model::default();
        assert!(parse_set(&mut m, "warp=9")
            .unwrap_err()
            .contains("keys: beams"));
        assert!(parse_set(&mut m, "beams=x").is_err());
        assert!(parse_set(&mut m, "beams").is_err());
        parse_set(&mut m, "radius=6,doors=3").unwrap();
        assert_eq!(m.explore.target_radius, 6);
        assert_ne!(m.world, Model::default().world);
    }
}
