//! Small grids drawn in text, for the unit tests.

use crate::explore::map::OccGrid;

/// A small grid drawn in text, for tests: `f` free, `#` occupied, anything else unknown;
/// one string per row, 0.15 m cells.
pub(crate) fn sketch(rows: &[&str]) -> OccGrid {
    let mut g = OccGrid::new(rows[0].len(), rows.len(), 0.15);
    for (y, r) in rows.iter().enumerate() {
        for (x, c) in r.chars().enumerate() {
            let l = match c {
                'f' => -4.0,
                '#' => 4.0,
                _ => 0.0,
            };
            let i = g.index(x, y);
            g.set_log_odds(i, l);
        }
    }
    g
}

/// A seeded random [`sketch`] from one cell up to `max_w` × `max_h` (its
/// width and height drawn first, in that order), each cell drawn uniformly
/// from `palette` (repeat a character to weight it): its rows (for a failing
/// test's message) and its grid.
pub(crate) fn random_sketch(
    rng: &mut crate::rng::SeededRng,
    max_w: u64,
    max_h: u64,
    palette: &[char],
) -> (Vec<String>, OccGrid) {
    let (w, h) = (1 + rng.below(max_w) as usize, 1 + rng.below(max_h) as usize);
    let rows: Vec<String> = (0..h)
        .map(|_| {
            (0..w)
                .map(|_| palette[rng.below(palette.len() as u64) as usize])
                .collect()
        })
        .collect();
    let grid = sketch(&rows.iter().map(String::as_str).collect::<Vec<_>>());
    (rows, grid)
}
