//! Floorplans within the chapter's facts: the shipped apartment with its
//! corridor doorways moved along their rooms' walls.
//!
//! The chapter fixes the map (80 × 60 cells of 15 cm), the 0.9 m doorways and
//! the robot at the corridor's midpoint; where the doors sit is ours. A
//! variant keeps every wall but the two that face the corridor, and moves
//! each doorway in them to a place drawn from a seed, within the span of the
//! room it opens (so every room stays reachable and every doorway keeps its
//! six cells).

use ch24_explore::explore::APARTMENT;
use ch24_explore::rng::SeededRng;

/// The corridor's walls: (the wall's row, the row of the rooms behind it).
const CORRIDOR_WALLS: [(usize, usize); 2] = [(25, 24), (34, 35)];

/// The apartment with its corridor doorways placed by `seed` (0: as shipped).
pub fn apartment_with_doors(seed: u64) -> String {
    if seed == 0 {
        return APARTMENT.to_string();
    }
    let mut rows: Vec<Vec<u8>> = APARTMENT.lines().map(|l| l.as_bytes().to_vec()).collect();
    let mut rng = SeededRng::new(seed);
    for (wall, room) in CORRIDOR_WALLS {
        for (lo, hi) in runs(&rows[room], b'.') {
            let doors: Vec<(usize, usize)> = runs(&rows[wall][lo..=hi], b'.')
                .into_iter()
                .map(|(a, b)| (lo + a, lo + b))
                .collect();
            // Only a room with one doorway onto the corridor has it moved.
            let [(a, b)] = doors[..] else { continue };
            let width = b - a + 1;
            let span = hi - lo + 1;
            if span < width {
                continue;
            }
            let x0 = lo + (rng.uniform() * (span - width + 1) as f64) as usize;
            rows[wall][lo..=hi].fill(b'#');
            rows[wall][x0..x0 + width].fill(b'.');
        }
    }
    let mut out = String::new();
    for r in rows {
        out.push_str(std::str::from_utf8(&r).expect("ASCII in, ASCII out"));
        out.push('\n');
    }
    out
}

/// The maximal runs `(first, last)` of `cell` in a row.
fn runs(row: &[u8], cell: u8) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = None;
    for (x, &c) in row.iter().enumerate() {
        match (c == cell || c == b'R', start) {
            (true, None) => start = Some(x),
            (false, Some(s)) => {
                out.push((s, x - 1));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, row.len() - 1));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use ch24_explore::explore::World;

    #[test]
    fn seed_zero_is_the_shipped_apartment() {
        assert_eq!(apartment_with_doors(0), APARTMENT);
    }

    #[test]
    fn a_variant_moves_doors_and_keeps_their_width_and_every_other_wall() {
        let shipped: Vec<&str> = APARTMENT.lines().collect();
        let text = apartment_with_doors(7);
        let variant: Vec<&str> = text.lines().collect();
        assert_eq!(variant.len(), 60);
        for (y, (a, b)) in shipped.iter().zip(&variant).enumerate() {
            if y != 25 && y != 34 {
                assert_eq!(a, b, "row {y} changed");
            } else {
                let widths = |r: &str| {
                    runs(r.as_bytes(), b'.')
                        .iter()
                        .map(|(a, b)| b - a + 1)
                        .collect::<Vec<_>>()
                };
                assert_eq!(widths(a), widths(b), "row {y}'s doorways");
            }
        }
        assert_ne!(text, APARTMENT);
        World::from_ascii(&text, 0.15).expect("a variant parses");
    }
}
