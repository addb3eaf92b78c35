//! The joint search: seeded random sampling over the whole space, then
//! coordinate refinement from the best sets, on every core.
//!
//! Set `i` of a search seeded `s` is drawn from its own generator (seeded
//! `s · 2³² + i`), so the sets and their scores do not depend on the number of
//! threads or the order they finish in.

use std::io::Write;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use ch24_explore::fidelity::{Figure, Model};
use ch24_explore::rng::SeededRng;

use crate::set::{evaluate, parse_set, Score, EXPLORE_GROUPS};

/// One axis of the space: a key of [`crate::set::KEYS`], its range and the
/// grid its values sit on.
pub struct Axis {
    pub key: &'static str,
    pub low: f64,
    pub high: f64,
    /// The spacing of the values searched (1 for whole numbers).
    pub grid: f64,
}

const fn axis(key: &'static str, low: f64, high: f64, grid: f64) -> Axis {
    Axis {
        key,
        low,
        high,
        grid,
    }
}

/// The space: the sensor and the planner's model of it, the inverse model,
/// the stall rule and the floor, and the structure the sensor cannot
/// decide (target radius, lawnmower lanes, frontier size, doorways).
///
/// Each axis moves on the grid a datasheet or a configuration file would
/// print (whole degrees, 5 cm of range, 5 mm of noise), so that an adopted
/// value is one a reader can believe; the inverse model's increments on
/// eighths, whose sums stay exact in binary (a map then holds few distinct
/// log-odds values, each with its own memo slot).
pub const SPACE: [Axis; 15] = [
    axis("beams", 11.0, 121.0, 1.0),
    axis("fov", 180.0, 360.0, 1.0),
    axis("range", 2.5, 6.0, 0.05),
    axis("sigma", 0.005, 0.08, 0.005),
    axis("pbeams", 8.0, 64.0, 1.0),
    axis("q", 0.75, 0.97, 0.01),
    axis("lfree", -2.4, -0.4, 0.125),
    axis("locc", 0.4, 2.6, 0.125),
    axis("stall", 10.0, 100.0, 1.0),
    axis("eps", 0.25, 1.5, 0.05),
    axis("radius", 2.0, 8.0, 1.0),
    axis("lanes", 8.0, 16.0, 1.0),
    axis("margin", 1.0, 6.0, 1.0),
    axis("minsize", 1.0, 6.0, 1.0),
    // 0 is the shipped floorplan; the rest are seeds of door placements.
    axis("doors", 0.0, 999.0, 1.0),
];

/// Puts every value of `p` on its axis's grid, within its range.
pub fn snap(mut p: Point) -> Point {
    for (v, a) in p.iter_mut().zip(&SPACE) {
        *v = a.snap(*v);
    }
    p
}

impl Axis {
    /// The value of the grid nearest `v`, within the range.
    fn snap(&self, v: f64) -> f64 {
        let lo = (self.low / self.grid).ceil();
        let hi = (self.high / self.grid).floor();
        (v / self.grid).round().clamp(lo, hi) * self.grid
    }
}

/// A point of the space, one value per axis of [`SPACE`].
pub type Point = [f64; 15];

/// The engine's defaults as a point of the space.
pub const DEFAULTS: Point = [
    61.0, 240.0, 4.5, 0.03, 12.0, 0.9, -0.5, 1.0, 30.0, 0.5, 4.0, 12.0, 3.0, 3.0, 0.0,
];

pub fn set_of(p: &Point) -> String {
    SPACE
        .iter()
        .zip(p)
        .map(|(a, v)| {
            if a.grid == 1.0 {
                format!("{}={}", a.key, *v as i64)
            } else {
                format!("{}={}", a.key, (v * 1e4).round() / 1e4)
            }
        })
        .collect::<Vec<_>>()
        .join(",")
}

fn draw(rng: &mut SeededRng) -> Point {
    let mut p = [0.0; 15];
    for (v, a) in p.iter_mut().zip(&SPACE) {
        *v = rng.range(a.low, a.high);
    }
    // Half the sets keep the shipped doorways.
    if rng.uniform() < 0.5 {
        p[14] = 0.0;
    }
    snap(p)
}

/// A scored set.
#[derive(Clone)]
pub struct Scored {
    pub set: String,
    pub score: Score,
    pub figures: Vec<Figure>,
}

impl Scored {
    pub fn new(set: String, figures: Vec<Figure>) -> Self {
        Self {
            set,
            score: Score::of(&figures),
            figures,
        }
    }
}

/// Scores `sets` (each on `base` with the set applied) on `threads` threads,
/// appending one JSON line per set to `log`; the result keeps `sets`' order.
pub fn score_all(
    base: &Model,
    sets: &[String],
    threads: usize,
    log: &Mutex<std::fs::File>,
) -> Vec<Option<Scored>> {
    let next = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<Scored>>> = Mutex::new(vec![None; sets.len()]);
    std::thread::scope(|s| {
        for _ in 0..threads.max(1) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(set) = sets.get(i) else { break };
                let mut m = base.clone();
                let scored = parse_set(&mut m, set)
                    .and_then(|()| evaluate(&m, EXPLORE_GROUPS))
                    .map(|figures| Scored::new(set.clone(), figures));
                if let Ok(sc) = &scored {
                    let line = serde_json::json!({
                        "set": sc.set,
                        "held": sc.score.held,
                        "sentences_held": sc.score.sentences_held,
                        "weighted": sc.score.weighted,
                        "by_group": sc.score.by_group,
                        "ours": sc.figures.iter().map(|f| f.ours).collect::<Vec<_>>(),
                        "holds": sc.figures.iter().map(|f| f.holds).collect::<Vec<_>>(),
                    });
                    let mut f = log.lock().expect("the log");
                    writeln!(f, "{line}").expect("the log is writable");
                }
                out.lock().expect("the results")[i] = scored.ok();
            });
        }
    });
    out.into_inner().expect("the results")
}

/// A set scored by an earlier search, from its line of the log: the rows'
/// names and bands are `template`'s (they do not depend on the set).
pub fn read_record(line: &str, template: &[Figure]) -> Result<Scored, String> {
    let v: serde_json::Value = serde_json::from_str(line).map_err(|e| e.to_string())?;
    let set = v["set"].as_str().ok_or("no set")?.to_string();
    let ours = v["ours"].as_array().ok_or("no ours")?;
    let holds = v["holds"].as_array().ok_or("no holds")?;
    if ours.len() != template.len() || holds.len() != template.len() {
        return Err(format!("{} rows, not {}", ours.len(), template.len()));
    }
    let figures: Vec<Figure> = template
        .iter()
        .zip(ours.iter().zip(holds))
        .map(|(t, (o, h))| Figure {
            // NaN and infinities are written as null.
            ours: o.as_f64().unwrap_or(f64::NAN),
            holds: h.as_bool().unwrap_or(false),
            ..t.clone()
        })
        .collect();
    Ok(Scored::new(set, figures))
}

/// `n` random sets of a search seeded `seed`.
pub fn random_points(seed: u64, n: usize) -> Vec<Point> {
    (0..n)
        .map(|i| draw(&mut SeededRng::new((seed << 32) + i as u64)))
        .collect()
}

/// The neighbours of `p` along each axis at `scale` (a fraction of the
/// axis's range, at least one step of its grid; the doorways draw afresh).
pub fn neighbours(p: &Point, scale: f64, rng: &mut SeededRng) -> Vec<Point> {
    let mut out = Vec::new();
    for (k, a) in SPACE.iter().enumerate() {
        if a.key == "doors" {
            let mut q = *p;
            q[k] = (rng.range(1.0, a.high)).round();
            out.push(q);
            continue;
        }
        let step = (scale * (a.high - a.low)).max(a.grid);
        for dir in [-1.0, 1.0] {
            let mut q = *p;
            q[k] = a.snap(p[k] + dir * step);
            if q[k] != p[k] {
                out.push(q);
            }
        }
    }
    out
}

/// Parses a set written by [`set_of`] back into a point.
pub fn point_of(set: &str) -> Option<Point> {
    let mut p = [0.0; 15];
    let mut seen = 0;
    for kv in set.split(',') {
        let (k, v) = kv.split_once('=')?;
        let i = SPACE.iter().position(|a| a.key == k)?;
        p[i] = v.parse().ok()?;
        seen += 1;
    }
    (seen == SPACE.len()).then_some(p)
}

/// The sets of `points` as [`set_of`] writes them, on the grid.
pub fn sets_of(points: &[Point]) -> Vec<String> {
    points.iter().map(|p| set_of(&snap(*p))).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_draws_the_same_sets_and_every_value_is_in_its_axis() {
        let (a, b) = (random_points(3, 50), random_points(3, 50));
        assert_eq!(a, b);
        assert_ne!(a, random_points(4, 50));
        for p in &a {
            for (v, axis) in p.iter().zip(&SPACE) {
                assert!((axis.low..=axis.high).contains(v), "{} = {v}", axis.key);
                assert!(axis.grid != 1.0 || v.fract() == 0.0, "{} = {v}", axis.key);
            }
        }
        assert!(a.iter().all(|p| snap(*p) == *p), "draws are on the grid");
        // Both floorplans are drawn: the shipped one and door placements.
        assert!(a.iter().any(|p| p[14] == 0.0) && a.iter().any(|p| p[14] > 0.0));
    }

    #[test]
    fn a_set_parses_back_to_its_point_and_neighbours_stay_in_the_space() {
        let mut rng = SeededRng::new(9);
        for p in random_points(5, 20) {
            let back = point_of(&set_of(&p)).expect("parses");
            let again = set_of(&back);
            assert_eq!(again, set_of(&p));
            let ns = neighbours(&back, 0.08, &mut rng);
            assert!(ns.len() >= SPACE.len(), "{} neighbours", ns.len());
            for q in ns {
                let moved = q.iter().zip(&back).filter(|(x, y)| x != y).count();
                assert_eq!(moved, 1, "a neighbour moves one axis");
                for (v, axis) in q.iter().zip(&SPACE) {
                    assert!((axis.low..=axis.high).contains(v), "{} = {v}", axis.key);
                }
                let k = (0..SPACE.len())
                    .find(|&k| q[k] != back[k])
                    .expect("one moved");
                assert_eq!(SPACE[k].snap(q[k]), q[k], "neighbours are on the grid");
            }
        }
        assert_eq!(point_of("beams=3"), None, "a set must name every axis");
    }

    #[test]
    fn the_defaults_point_is_the_engines_defaults() {
        let mut m = Model::default();
        crate::set::parse_set(&mut m, &set_of(&DEFAULTS)).unwrap();
        let d = Model::default();
        assert_eq!(m.explore, d.explore);
        assert_eq!(m.world, d.world);
    }
}
