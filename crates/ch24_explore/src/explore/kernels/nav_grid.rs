//! The navigation field's passes over a padded copy of the map: each cell's
//! state (free, open to the search), the inflated band round the walls, and
//! the moves a cell allows, made word-wide once per field; and the bucket
//! queue's edges. Each is checked against its definition cell by cell below.

use crate::explore::kernels::{bytewise, words_of, LOW_BITS};
use crate::explore::{CellClass, ClassThresholds, OccGrid};

/// The padded copy's state bits: open (may be entered, because free and not
/// inflated unless near the source) and classified free (which a diagonal
/// needs of both cells it squeezes between).
pub(crate) const OPEN: u8 = 1;
pub(crate) const FREE: u8 = 2;

/// The moves, in the order they are tried (which fixes the ties): the four
/// axis moves (right, left, down, up), then the diagonals (down-right,
/// down-left, up-right, up-left). Each names its cell in the 3 × 3 block
/// round the expanded cell (row-major, 4 is the centre) and whether it is
/// diagonal; [`squeezes`] knows which two axis neighbours each diagonal
/// passes between.
pub(crate) const MOVES: [(usize, bool); 8] = [
    (5, false),
    (3, false),
    (7, false),
    (1, false),
    (8, true),
    (6, true),
    (2, true),
    (0, true),
];

/// Each move's step in a padded grid `pw` cells wide.
pub(crate) fn steps(pw: usize) -> [isize; 8] {
    let pw = pw as isize;
    MOVES.map(|(q, ..)| (q / 3) as isize * pw - pw + (q % 3) as isize - 1)
}

/// The 3 × 3 block of `v` round entry `centre` of a grid `pw` entries wide,
/// read entry by entry from the one slice that spans it (its bounds tested
/// once; the entries' tests against its length the compiler drops): a slice
/// copy per row would be a `memory.copy` call where the wasm is not
/// optimised (the tests' builds), and those calls are the search's hot loop.
#[inline(always)]
pub(crate) fn block<T: Copy>(v: &[T], centre: usize, pw: u32) -> [T; 9] {
    // A width under 2³² lets the compiler see that no sum below wraps, so
    // that every entry lies inside the slice.
    let pw = pw as usize;
    let s = &v[centre - pw - 1..][..2 * pw + 3];
    let (b, c) = (pw, 2 * pw);
    [
        s[0],
        s[1],
        s[2],
        s[b],
        s[b + 1],
        s[b + 2],
        s[c],
        s[c + 1],
        s[c + 2],
    ]
}

/// Whether each cell of a `w`-wide grid of class bytes (`CellClass as u8`)
/// lies within `r` cells (Chebyshev) of an occupied one (1) or not (0). A
/// square's reach is a row's reach then a column's, each an OR of the grid
/// with itself shifted by up to `r` cells, whole rows at a time.
pub(crate) fn inflated(classes: &[u8], w: usize, r: usize) -> Vec<u8> {
    // Occupied is the one class with neither of the two low bits set.
    let mut occupied = vec![0u8; classes.len()];
    bytewise(&mut occupied, classes, |_, c| !(c | c >> 1) & LOW_BITS);
    if w == 0 || r == 0 {
        return occupied;
    }
    let h = classes.len() / w;
    let or = |a: u64, b: u64| a | b;
    let mut along = occupied.clone();
    for (near, row) in along.chunks_exact_mut(w).zip(occupied.chunks_exact(w)) {
        for d in 1..=r.min(w - 1) {
            bytewise(&mut near[..w - d], &row[d..], or);
            bytewise(&mut near[d..], &row[..w - d], or);
        }
    }
    let mut near = along.clone();
    for d in 1..=r.min(h.saturating_sub(1)) {
        let rows = (h - d) * w;
        bytewise(&mut near[..rows], &along[d * w..], or);
        bytewise(&mut near[d * w..], &along[..rows], or);
    }
    near
}

/// The state bits of every cell of `grid` on a copy padded with one ring of
/// closed cells: `FREE` for a free cell, `OPEN` too unless it is inflated and
/// farther than `inflate` cells (Chebyshev) from `source` (a flat index).
pub(crate) fn states(
    grid: &OccGrid,
    th: &ClassThresholds,
    source: usize,
    inflate: usize,
) -> Vec<u8> {
    // The word-wide arithmetic here and in `inflated` needs these codes exactly.
    const {
        assert!(CellClass::Occupied as u8 == 0 && CellClass::Free as u8 == 1);
        assert!(CellClass::Unknown as u8 == 2 && OPEN == 1 && FREE == 2);
    };
    let (w, h) = (grid.width(), grid.height());
    let pw = w + 2;
    let mut state = vec![0u8; pw * (h + 2)];
    let classes = grid.class_bytes(th);
    // Inflation: no cell within `inflate` (Chebyshev) of an occupied one
    // may be entered.
    let inflated = inflated(&classes, w, inflate);
    for y in 0..h {
        let row = &mut state[(y + 1) * pw + 1..][..w];
        row.copy_from_slice(&classes[y * w..][..w]);
        // Free is the class byte 1 (the low bit alone): FREE, and OPEN unless
        // inflated.
        bytewise(row, &inflated[y * w..][..w], |c, near_wall| {
            let free = c & LOW_BITS;
            (free * FREE as u64) | (free & !near_wall & LOW_BITS)
        });
    }
    // An inflated cell may be entered only near the source: the way out.
    if source < w * h {
        let (sx, sy) = (source % w + 1, source / w + 1);
        for y in sy.saturating_sub(inflate).max(1)..=sy.saturating_add(inflate).min(h) {
            for x in sx.saturating_sub(inflate).max(1)..=sx.saturating_add(inflate).min(w) {
                let s = &mut state[y * pw + x];
                *s |= (*s & FREE) / FREE * OPEN;
            }
        }
    }
    state
}

/// The moves each cell of a padded grid of states `pw` cells wide allows by
/// its neighbours' kinds alone (bit k for move k of [`MOVES`]): every axis
/// move, and a diagonal only between two free cells, the two axis neighbours
/// on its side (down-right passes between right and down, and so on). The
/// ring's cells are never expanded, so what this gives them goes unread.
/// Made once per field in one pass over the grid, so that the search reads
/// one byte per cell for it.
pub(crate) fn squeezes(state: &[u8], pw: usize) -> Vec<u8> {
    let mut out = vec![0u8; state.len()];
    // The cells off the ring's first and last rows: `inner` of them from
    // entry `pw + 1` on, each with its neighbours `pw` and 1 entries away.
    let Some(inner) = state.len().checked_sub(2 * pw + 2) else {
        return out;
    };
    // A byte's free bit, moved to its bit 0 and on to a move's bit, never
    // reaches the next byte.
    const { assert!(FREE == 2) };
    let free = |s: u64| (s >> 1) & LOW_BITS;
    // The span's up, down, left and right neighbours, entry for entry.
    let near = [1, 2 * pw + 1, pw, pw + 2].map(|d| &state[d..][..inner]);
    words_of(&mut out[pw + 1..][..inner], near, |n| {
        let [u, d, l, r] = n.map(free);
        // Bits 0–3 the axis moves, 4–7 the diagonals in `MOVES`'s order.
        (0x0f * LOW_BITS) | (r & d) << 4 | (l & d) << 5 | (r & u) << 6 | (l & u) << 7
    });
    out
}

/// The lowest cost in bucket `k` of buckets `res` wide: the least `c` whose
/// `(c / res) as u32` is `k` or more (the division is monotone in `c`, so
/// a step or two of one ulp from `k·res` finds it; `c` is never negative,
/// so a step is one in its bits). Infinite past the last bucket or the
/// largest cost.
pub(crate) fn lowest_in_bucket(k: usize, res: f64) -> f64 {
    let Ok(k) = u32::try_from(k) else {
        return f64::INFINITY;
    };
    let bucket_of = |c: f64| (c / res) as u32;
    let mut c = f64::from(k) * res;
    if !c.is_finite() {
        return f64::INFINITY;
    }
    while c > 0.0 && bucket_of(c) >= k {
        c = f64::from_bits(c.to_bits() - 1);
    }
    while bucket_of(c) < k {
        c = f64::from_bits(c.to_bits() + 1);
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_buckets_lowest_cost_is_the_first_the_division_puts_in_it() {
        let mut rng = crate::rng::SeededRng::new(5);
        let bucket_of = |c: f64, res: f64| (c / res) as u32 as usize;
        for _ in 0..2000 {
            // Resolutions from 1 mm to 10 m, buckets near zero and far out.
            let res = 1e-3 * libm::pow(10.0, 4.0 * rng.uniform());
            let k = if rng.below(2) == 0 {
                rng.below(64)
            } else {
                rng.below(1 << 24)
            } as usize;
            let c = lowest_in_bucket(k, res);
            assert!(bucket_of(c, res) >= k, "res {res}, bucket {k}");
            if c > 0.0 {
                let below = f64::from_bits(c.to_bits() - 1);
                assert!(bucket_of(below, res) < k, "res {res}, bucket {k}");
            }
        }
        assert_eq!(lowest_in_bucket(0, 0.15), 0.0);
        assert_eq!(lowest_in_bucket(usize::MAX, 0.15), f64::INFINITY);
        assert_eq!(lowest_in_bucket(1 << 20, f64::MAX / 4.0), f64::INFINITY);
    }

    #[test]
    fn the_inflated_band_is_every_cell_within_reach_of_an_occupied_one() {
        // Against the definition, cell by cell, on seeded random grids of
        // every shape from one cell up, for reaches from none to past the map.
        let mut rng = crate::rng::SeededRng::new(24);
        for _ in 0..300 {
            let (w, h) = (1 + rng.below(12) as usize, 1 + rng.below(12) as usize);
            let classes: Vec<CellClass> = (0..w * h)
                .map(|_| match rng.below(5) {
                    0 => CellClass::Occupied,
                    1 => CellClass::Unknown,
                    _ => CellClass::Free,
                })
                .collect();
            let bytes: Vec<u8> = classes.iter().map(|&c| c as u8).collect();
            for r in [0, 1, 2, 3, 5, 13, usize::MAX] {
                let band = inflated(&bytes, w, r);
                for (i, &b) in band.iter().enumerate() {
                    let (x, y) = (i % w, i / w);
                    let near = (0..w * h).any(|j| {
                        classes[j] == CellClass::Occupied
                            && (j % w).abs_diff(x) <= r
                            && (j / w).abs_diff(y) <= r
                    });
                    assert_eq!(b, u8::from(near), "{w}x{h}, r {r}, cell ({x}, {y})");
                }
            }
        }
    }
}
