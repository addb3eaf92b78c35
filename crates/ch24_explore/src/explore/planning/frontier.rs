//! Yamauchi's frontiers: where mapped free space meets the unknown.
//!
//! A frontier cell is a cell classified free with at least one 4-neighbour
//! classified unknown. Frontier cells are grouped into 8-connected regions by
//! a breadth-first flood started from each unvisited frontier cell in
//! row-major order, so regions come out ordered by their first cell and the
//! result never depends on anything but the grid. Regions smaller than
//! `min_size` are dropped.
//!
//! Coordinates: cells are `[x, y]` grid indices (`x` column, `y` row, row 0
//! first, see [`crate::explore`]); the centroid is the mean of the members'
//! indices, in the same units. The representative is the member nearest the
//! centroid (ties to the earliest member in row-major order): the centroid of
//! a C-shaped region may fall inside a wall, a member never does.

use serde::Serialize;

use crate::explore::kernels::{words_of, LOW_BITS};
use crate::explore::{CellClass, ClassThresholds, OccGrid};

/// One frontier region.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Frontier {
    pub size: usize,
    /// Mean `[x, y]` of the members, in cell units.
    pub centroid: [f64; 2],
    /// The member cell nearest the centroid.
    pub representative: [usize; 2],
    /// Member cells `[x, y]`, row-major order.
    pub cells: Vec<[usize; 2]>,
}

/// Marks frontier cells: free, with an unknown 4-neighbour.
pub fn frontier_mask(grid: &OccGrid, th: &ClassThresholds) -> Vec<bool> {
    let (w, h) = (grid.width(), grid.height());
    let mark = padded_mask(grid, th);
    (0..h)
        .flat_map(|y| mark[(y + 1) * (w + 2) + 1..][..w].iter().map(|&m| m != 0))
        .collect()
}

/// The frontier rule on a copy of the grid padded with one ring of cells that
/// are neither free nor unknown (so a cell on the grid's edge has only its
/// in-grid neighbours): entry `(y + 1)·(w + 2) + x + 1` is 1 for a frontier
/// cell, else 0. One branch-free pass over the flat padded array, a word of
/// eight cells at a time.
fn padded_mask(grid: &OccGrid, th: &ClassThresholds) -> Vec<u8> {
    const FREE: u8 = CellClass::Free as u8;
    const UNKNOWN: u8 = CellClass::Unknown as u8;
    // The arithmetic below (`& FREE`, `/ UNKNOWN`) needs these codes exactly.
    const _: () = assert!(
        CellClass::Occupied as u8 == 0 && FREE == 1 && UNKNOWN == 2,
        "CellClass's bytes are the frontier pass's codes"
    );
    let (w, h) = (grid.width(), grid.height());
    let pw = w + 2;
    // The classes as bytes (occupied 0, free 1, unknown 2), padded with
    // occupied cells.
    let mut class = vec![CellClass::Occupied as u8; pw * (h + 2)];
    let classes = grid.class_bytes(th);
    for y in 0..h {
        class[(y + 1) * pw + 1..][..w].copy_from_slice(&classes[y * w..][..w]);
    }
    // Cell i sees class[i ± 1] and class[i ± pw]. The padding is occupied,
    // so the rule holds on the padded rows end to end, the padding itself
    // included (never free, never marked): the flat array is worked eight
    // cells to a word (`words_of`).
    let mut mark = vec![0u8; class.len()];
    let rule = |mid: u64, near: u64| mid & LOW_BITS & (near >> 1);
    // The cells off the first and last padded rows, each with its four
    // neighbours: the span and its shifts by ∓1 and ∓pw, entry for entry.
    let Some(inner) = class.len().checked_sub(2 * pw) else {
        return mark;
    };
    let spans = [pw, pw - 1, pw + 1, 0, 2 * pw].map(|d| &class[d..][..inner]);
    words_of(&mut mark[pw..][..inner], spans, |[mid, l, r, u, d]| {
        rule(mid, l | r | u | d)
    });
    mark
}

/// The frontier regions of `belief` with `min_size` cells or more, in an order
/// fixed by the grid alone (no hash-map order).
pub fn detect_frontiers(belief: &OccGrid, th: &ClassThresholds, min_size: usize) -> Vec<Frontier> {
    let pw = belief.width() + 2;
    // Frontier cells not yet in a region; the padding ring is never one, so
    // the flood needs no bounds tests.
    let mut open = padded_mask(belief, th);
    let steps = crate::explore::NEIGHBOURS8.map(|(dx, dy)| dy as isize * pw as isize + dx as isize);
    let mut out = Vec::new();
    let mut stack: Vec<usize> = Vec::new();
    let mut members: Vec<usize> = Vec::new();
    let mut next = 0;
    while next < open.len() {
        let s = next;
        // Most cells are no frontier: pass eight at a time while none is.
        let eight = open
            .get(s..s + 8)
            .map(|c| u64::from_le_bytes(c.try_into().expect("eight bytes")));
        if eight == Some(0) {
            next += 8;
            continue;
        }
        next += 1;
        if open[s] == 0 {
            continue;
        }
        members.clear();
        open[s] = 0;
        stack.push(s);
        while let Some(i) = stack.pop() {
            members.push(i);
            for &d in &steps {
                let j = i.wrapping_add_signed(d);
                if open[j] != 0 {
                    open[j] = 0;
                    stack.push(j);
                }
            }
        }
        if members.len() < min_size.max(1) {
            continue;
        }
        // Padded indices sort as the grid's row-major order does.
        members.sort_unstable();
        out.push(region_of(members.iter().map(|&i| [i % pw - 1, i / pw - 1])));
    }
    out
}

/// A region from its member cells, in the order given (row-major by the
/// callers): centroid, and the member nearest it as representative.
fn region_of(cells: impl Iterator<Item = [usize; 2]>) -> Frontier {
    let cells: Vec<[usize; 2]> = cells.collect();
    let n = cells.len() as f64;
    let (sx, sy) = cells.iter().fold((0.0, 0.0), |(sx, sy), c| {
        (sx + c[0] as f64, sy + c[1] as f64)
    });
    let centroid = [sx / n, sy / n];
    let mut best = cells[0];
    let mut best_d = f64::INFINITY;
    for &c in &cells {
        let (dx, dy) = (c[0] as f64 - centroid[0], c[1] as f64 - centroid[1]);
        let d = dx * dx + dy * dy;
        if d < best_d {
            best_d = d;
            best = c;
        }
    }
    Frontier {
        size: cells.len(),
        centroid,
        representative: best,
        cells,
    }
}

/// Centroid splitting (the chapter's exercise 6): a region of more than
/// `max_cells` cells is cut across its principal axis into
/// `⌈size / max_cells⌉` runs of consecutive cells along that axis, one
/// candidate each, so that a long frontier along a wall offers a target near
/// each end rather than one at a centroid that may lie off the region. Each
/// part keeps row-major member order. `max_cells = 0` leaves every region whole.
pub fn split_frontier(f: &Frontier, max_cells: usize) -> Vec<Frontier> {
    if max_cells == 0 || f.size <= max_cells {
        return vec![f.clone()];
    }
    let [cx, cy] = f.centroid;
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for c in &f.cells {
        let (dx, dy) = (c[0] as f64 - cx, c[1] as f64 - cy);
        sxx += dx * dx;
        syy += dy * dy;
        sxy += dx * dy;
    }
    let theta = 0.5 * libm::atan2(2.0 * sxy, sxx - syy);
    let (ux, uy) = (libm::cos(theta), libm::sin(theta));
    let mut along: Vec<(f64, [usize; 2])> = f
        .cells
        .iter()
        .map(|&c| ((c[0] as f64 - cx) * ux + (c[1] as f64 - cy) * uy, c))
        .collect();
    // Ties along the axis go by row-major order, so the cut is fixed by the cells alone.
    along.sort_by(|a, b| {
        a.0.total_cmp(&b.0)
            .then((a.1[1], a.1[0]).cmp(&(b.1[1], b.1[0])))
    });
    let parts = f.size.div_ceil(max_cells);
    (0..parts)
        .map(|k| {
            let (lo, hi) = (k * f.size / parts, (k + 1) * f.size / parts);
            let mut cells: Vec<[usize; 2]> = along[lo..hi].iter().map(|a| a.1).collect();
            cells.sort_by_key(|c| (c[1], c[0]));
            region_of(cells.into_iter())
        })
        .collect()
}

/// Whether a free cell with an unknown 4-neighbour lies within `r` cells
/// (Chebyshev) of `goal`.
pub(crate) fn frontier_near(grid: &OccGrid, goal: usize, r: i64, th: &ClassThresholds) -> bool {
    let (gx, gy) = grid.xy(goal);
    let class = |x: i64, y: i64| grid.index_checked(x, y).map(|i| grid.classify(i, th));
    for y in gy as i64 - r..=gy as i64 + r {
        for x in gx as i64 - r..=gx as i64 + r {
            if class(x, y) != Some(CellClass::Free) {
                continue;
            }
            let unknown_next = [(1, 0), (-1, 0), (0, 1), (0, -1)]
                .iter()
                .any(|&(dx, dy)| class(x + dx, y + dy) == Some(CellClass::Unknown));
            if unknown_next {
                return true;
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::explore::map::sketch::{random_sketch, sketch as grid_from};

    #[test]
    fn a_long_region_is_split_across_its_principal_axis() {
        // A frontier of 12 cells along the top row of an open room.
        let g = grid_from(&["????????????", "ffffffffffff", "ffffffffffff"]);
        let f = detect_frontiers(&g, &ClassThresholds::default(), 1);
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].size, 12);
        let parts = split_frontier(&f[0], 5);
        assert_eq!(parts.len(), 3);
        assert_eq!(parts.iter().map(|p| p.size).sum::<usize>(), 12);
        // Consecutive runs along x: [0, 4), [4, 8), [8, 12).
        assert_eq!(parts[0].cells.first(), Some(&[0, 1]));
        assert_eq!(parts[1].cells.first(), Some(&[4, 1]));
        assert_eq!(parts[2].cells.last(), Some(&[11, 1]));
        assert_eq!(parts[1].representative[1], 1);
        // Small regions and a threshold of 0 leave the region whole.
        assert_eq!(split_frontier(&f[0], 12), vec![f[0].clone()]);
        assert_eq!(split_frontier(&f[0], 0), vec![f[0].clone()]);
    }

    #[test]
    fn frontier_cells_are_free_with_an_unknown_4_neighbour() {
        let g = grid_from(&["ffff", "ff??", "f#??"]);
        let f = detect_frontiers(&g, &ClassThresholds::default(), 1);
        assert_eq!(f.len(), 1);
        assert_eq!(f[0].cells, vec![[2, 0], [3, 0], [1, 1]]);
    }

    #[test]
    fn the_mask_is_the_rule_on_every_cell_of_random_grids() {
        // Against the definition, cell by cell, on seeded random grids of
        // every shape from one cell up: the word-wide pass, its cell-by-cell
        // tail and the grid's edges all meet the rule.
        let mut rng = crate::rng::SeededRng::new(6);
        let th = ClassThresholds::default();
        for _ in 0..400 {
            let (rows, g) = random_sketch(&mut rng, 21, 9, &['f', 'f', '?', '#']);
            let class = |x: i64, y: i64| g.index_checked(x, y).map(|i| g.classify(i, &th));
            let mask = frontier_mask(&g, &th);
            for (i, &m) in mask.iter().enumerate() {
                let (x, y) = (g.xy(i).0 as i64, g.xy(i).1 as i64);
                let unknown_beside = [(1, 0), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .any(|&(dx, dy)| class(x + dx, y + dy) == Some(CellClass::Unknown));
                let rule = class(x, y) == Some(CellClass::Free) && unknown_beside;
                assert_eq!(m, rule, "{rows:?}, cell ({x}, {y})");
            }
        }
    }

    #[test]
    fn regions_are_8_connected_and_small_ones_dropped() {
        let g = grid_from(&["f?fff", "?ffff", "fffff", "ffff?"]);
        let all = detect_frontiers(&g, &ClassThresholds::default(), 1);
        // (0,0),(1,1),(2,0),(0,2)... the top-left cluster is 8-connected; (4,2),(3,3) the other.
        assert_eq!(all.len(), 2);
        let big = detect_frontiers(&g, &ClassThresholds::default(), 3);
        assert_eq!(big.len(), 1);
        assert_eq!(big[0].size, 4);
    }

    #[test]
    fn c_shaped_region_target_is_a_member_cell() {
        // Frontier cells along the top, left and bottom of an unknown blob: a
        // "C" whose centroid falls on a wall; the target must not.
        let g = grid_from(&[
            "fffff", "f????", "f?###", "f?#??", "f?###", "f????", "fffff",
        ]);
        let f = detect_frontiers(&g, &ClassThresholds::default(), 1);
        for r in &f {
            assert!(r.cells.contains(&r.representative));
            let i = g.index(r.representative[0], r.representative[1]);
            assert_eq!(g.classify(i, &ClassThresholds::default()), CellClass::Free);
        }
        let ring = f.iter().max_by_key(|r| r.size).unwrap();
        let c = ring.centroid;
        let inside = g.index(f64::round(c[0]) as usize, f64::round(c[1]) as usize);
        assert_ne!(
            g.classify(inside, &ClassThresholds::default()),
            CellClass::Free
        );
    }

    #[test]
    fn fully_mapped_and_virgin_maps_have_no_frontiers() {
        let g = OccGrid::new(10, 10, 0.15);
        assert!(detect_frontiers(&g, &ClassThresholds::default(), 1).is_empty());
        let g = grid_from(&["ffff", "f##f", "ffff"]);
        assert!(detect_frontiers(&g, &ClassThresholds::default(), 1).is_empty());
    }
}
