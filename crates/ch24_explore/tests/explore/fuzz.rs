//! Structured fuzzing of the Frontier Chaser's entry points that take user
//! input: ASCII floorplans, PGM maps and the explorer's settings. A generator
//! builds a *valid* input, which must be accepted (and, for a floorplan and
//! settings, explored for a few steps); then each mutation kind breaks one
//! thing in it, and the input must be refused with the error that names it:
//! the line and column of a floorplan, the pixel of a PGM, the setting and its
//! value. Each test counts the inputs that took each path and asserts that
//! both paths were reached.

/// PGM maps.
mod pgm;

use crate::common::{check, Tally};
use ch24_explore::explore::World;
use ch24_explore::explore::{Config, Explorer, Policy, D_MIN_MAX, HYSTERESIS_MAX, W_C_MAX};
use ch24_explore::rng::SeededRng;
use proptest::prelude::*;

/// A floorplan as rows of characters: walls round the border, walls, glass and
/// free cells inside, one `R` on a free cell.
fn valid_floorplan(seed: u64) -> Vec<Vec<char>> {
    let mut rng = SeededRng::new(seed);
    let (w, h) = (3 + rng.below(22) as usize, 3 + rng.below(22) as usize);
    let mut rows: Vec<Vec<char>> = (0..h)
        .map(|y| {
            (0..w)
                .map(|x| {
                    let border = x == 0 || y == 0 || x == w - 1 || y == h - 1;
                    match rng.below(10) {
                        _ if border => '#',
                        0 | 1 => '#',
                        2 => 'g',
                        _ => '.',
                    }
                })
                .collect()
        })
        .collect();
    let (x, y) = (
        1 + rng.below(w as u64 - 2) as usize,
        1 + rng.below(h as u64 - 2) as usize,
    );
    rows[y][x] = 'R';
    rows
}

fn render(rows: &[Vec<char>], crlf: bool) -> String {
    let end = if crlf { "\r\n" } else { "\n" };
    rows.iter()
        .map(|r| r.iter().collect::<String>() + end)
        .collect()
}

fn start_of(rows: &[Vec<char>]) -> (usize, usize) {
    for (y, row) in rows.iter().enumerate() {
        if let Some(x) = row.iter().position(|&c| c == 'R') {
            return (x, y);
        }
    }
    unreachable!("a valid floorplan has a start")
}

/// The floorplan mutation kinds, each with the error the parser must answer.
const FLOORPLAN_MUTATIONS: [&str; 6] = [
    "an unknown character",
    "a line of another length",
    "a second start",
    "no start",
    "nothing at all",
    "a resolution not positive",
];

/// Mutates `rows` (or the resolution); returns the text, the resolution, and
/// the error expected as (line, column, message).
fn mutate_floorplan(
    mut rows: Vec<Vec<char>>,
    kind: &str,
    rng: &mut SeededRng,
) -> (String, f64, (Option<usize>, Option<usize>, String)) {
    let (w, h) = (rows[0].len(), rows.len());
    let (sx, sy) = start_of(&rows);
    let cell = |rng: &mut SeededRng| (rng.below(w as u64) as usize, rng.below(h as u64) as usize);
    let mut resolution = 0.15;
    let expected = match kind {
        "an unknown character" => {
            let (x, y) = cell(rng);
            let c = ['?', 'r', ' ', 'G', '\t', 'é'][rng.below(6) as usize];
            rows[y][x] = c;
            let message = format!("unexpected character {c:?} (use '#', '.', 'g' or 'R')");
            (Some(y + 1), Some(x + 1), message)
        }
        "a line of another length" => {
            let y = rng.below(h as u64) as usize;
            if rng.below(2) == 0 {
                rows[y].push('#');
            } else {
                // Drop a cell that is not the start.
                let x = (0..w).rev().find(|&x| (x, y) != (sx, sy)).unwrap();
                rows[y].remove(x);
            }
            // Line 1 sets the width: when it is the one changed, line 2 differs.
            let (line, n, width) = if y == 0 {
                (2, w, rows[0].len())
            } else {
                (y + 1, rows[y].len(), w)
            };
            (
                Some(line),
                None,
                format!("has {n} characters where line 1 has {width}"),
            )
        }
        "a second start" => {
            let (x, y) = (0..).map(|_| cell(rng)).find(|&c| c != (sx, sy)).unwrap();
            rows[y][x] = 'R';
            // The later one in reading order is the second.
            let ((fx, fy), (lx, ly)) = if (y, x) > (sy, sx) {
                ((sx, sy), (x, y))
            } else {
                ((x, y), (sx, sy))
            };
            let message = format!(
                "a second start marker 'R' (the first is at line {}, column {})",
                fy + 1,
                fx + 1
            );
            (Some(ly + 1), Some(lx + 1), message)
        }
        "no start" => {
            rows[sy][sx] = '.';
            (None, None, "no start marker 'R' in the floorplan".into())
        }
        "nothing at all" => {
            let blank = ["", "\n", "\n\n\r\n", "   \n"][rng.below(4) as usize];
            return (
                blank.into(),
                resolution,
                (None, None, "the floorplan is empty".into()),
            );
        }
        "a resolution not positive" => {
            resolution = [0.0, -0.15, f64::NAN, f64::INFINITY][rng.below(4) as usize];
            let message =
                format!("resolution must be a positive number of metres (got {resolution})");
            (None, None, message)
        }
        other => unreachable!("no mutation {other}"),
    };
    (render(&rows, rng.below(2) == 0), resolution, expected)
}

#[test]
fn floorplans_are_read_when_valid_and_refused_at_the_broken_cell() {
    let tally = Tally::default();
    check(
        64,
        (any::<u64>(), any::<bool>(), any::<u64>()),
        |(seed, crlf, mutation_seed)| {
            let rows = valid_floorplan(seed);
            let text = render(&rows, crlf);
            let world = World::from_ascii(&text, 0.15);
            prop_assert!(
                tally.count("valid", world.is_ok()),
                "{:?}\n{text}",
                world.err()
            );
            let world = world.unwrap();
            prop_assert_eq!((world.width(), world.height()), (rows[0].len(), rows.len()));
            prop_assert_eq!(world.start(), start_of(&rows));
            for (y, row) in rows.iter().enumerate() {
                for (x, &c) in row.iter().enumerate() {
                    prop_assert_eq!(
                        world.is_wall(x as i64, y as i64),
                        c == '#' || c == 'g',
                        "({}, {})",
                        x,
                        y
                    );
                    prop_assert_eq!(
                        world.is_glass(x as i64, y as i64),
                        c == 'g',
                        "({}, {})",
                        x,
                        y
                    );
                }
            }
            // A few steps of exploring it: every candidate scored with finite figures.
            let policy = Policy::ALL[(seed % 3) as usize];
            let mut e = Explorer::new(world, Config::new(policy), seed).unwrap();
            for _ in 0..5 {
                if !e.step() {
                    break;
                }
                for c in e.candidates() {
                    prop_assert!(
                        c.info_bits.is_finite() && c.info_bits >= 0.0 && c.cost_m >= 0.0,
                        "{c:?}"
                    );
                }
            }
            let mut rng = SeededRng::new(mutation_seed);
            for kind in FLOORPLAN_MUTATIONS {
                let (text, resolution, (line, column, message)) =
                    mutate_floorplan(rows.clone(), kind, &mut rng);
                let e = tally.refused(kind, World::from_ascii(&text, resolution), &text)?;
                prop_assert_eq!(
                    (e.line, e.column, e.message.as_str()),
                    (line, column, message.as_str()),
                    "{}\n{}",
                    kind,
                    text
                );
            }
            Ok(())
        },
    );
    tally.assert_paths(&FLOORPLAN_MUTATIONS);
}

/// A setting a reader can type: the words its refusal starts with, how to set
/// it, and a value outside its range.
type Setting = (
    &'static str,
    fn(&mut Config, f64),
    fn(&mut SeededRng) -> f64,
);

fn bad_number(rng: &mut SeededRng) -> f64 {
    [f64::NAN, f64::NEG_INFINITY, -rng.range(1e-9, 10.0)][rng.below(3) as usize]
}

const SETTINGS: [Setting; 7] = [
    (
        "w_C",
        |c, v| c.weights.w_c = v,
        |rng| [bad_number(rng), W_C_MAX + rng.range(1e-9, 5.0)][rng.below(2) as usize],
    ),
    ("w_I", |c, v| c.weights.w_i = v, bad_number),
    (
        "ε (gain-per-cost floor)",
        |c, v| c.epsilon = v,
        |rng| [bad_number(rng), f64::INFINITY][rng.below(2) as usize],
    ),
    (
        "budget",
        |c, v| c.budget_m = v,
        |rng| [f64::NAN, 0.0, -rng.range(1e-9, 10.0)][rng.below(3) as usize],
    ),
    (
        "d_min",
        |c, v| c.d_min_m = v,
        |rng| [bad_number(rng), D_MIN_MAX + rng.range(1e-9, 5.0)][rng.below(2) as usize],
    ),
    (
        "the hysteresis",
        |c, v| c.hysteresis_bits = v,
        |rng| [bad_number(rng), HYSTERESIS_MAX + rng.range(1e-9, 5.0)][rng.below(2) as usize],
    ),
    (
        "log-odds clamp",
        |c, v| c.clamp = v,
        |rng| [f64::NAN, 0.0, -rng.range(1e-9, 10.0)][rng.below(3) as usize],
    ),
];

#[test]
fn explorer_settings_are_accepted_in_range_and_refused_by_name_outside_it() {
    let tally = Tally::default();
    check(48, (any::<u64>(), any::<u64>()), |(seed, mutation_seed)| {
        let mut rng = SeededRng::new(seed);
        let mut config = Config::new(Policy::ALL[rng.below(3) as usize]);
        config.weights.w_c = rng.range(0.0, W_C_MAX);
        config.weights.w_i = rng.range(0.0, 5.0);
        config.epsilon = rng.range(0.0, 20.0);
        config.d_min_m = rng.range(0.0, D_MIN_MAX);
        config.hysteresis_bits = rng.range(0.0, HYSTERESIS_MAX);
        config.max_steps = 1 + rng.below(400) as usize;
        let world = World::from_ascii(&render(&valid_floorplan(seed), false), 0.15).unwrap();
        let e = Explorer::new(world.clone(), config.clone(), seed);
        prop_assert!(tally.count("valid", e.is_ok()), "{:?}\n{config:?}", e.err());
        let mut e = e.unwrap();
        for _ in 0..3 {
            e.step();
        }
        let s = e.summary();
        prop_assert!(
            s.total_distance_m.is_finite() && s.final_entropy_bits.is_finite(),
            "{s:?}"
        );
        let mut rng = SeededRng::new(mutation_seed);
        for (name, set, bad) in SETTINGS {
            let value = bad(&mut rng);
            let mut broken = config.clone();
            set(&mut broken, value);
            let e = tally.refused(name, Explorer::new(world.clone(), broken, seed), &value)?;
            prop_assert!(e.starts_with(name), "{name} = {value}: {e}");
            prop_assert!(
                e.ends_with(&format!("(got {value})")),
                "{name} = {value}: {e}"
            );
        }
        Ok(())
    });
    tally.assert_paths(&SETTINGS.map(|(name, _, _)| name));
}
