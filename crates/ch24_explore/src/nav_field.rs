//! The navigation field: Dijkstra from the robot over known-free cells.
//!
//! Costs are metres of 8-connected path (an axis step is one resolution, a
//! diagonal √2 resolutions), never straight-line distance: a frontier behind a
//! wall is as far as the way round. An infinite cost means "not reachable
//! through what has been mapped so far", which is the reachability test the
//! completeness argument needs.
//!
//! * Only cells classified free are entered; a diagonal step also needs both
//!   cells it squeezes between to be free, so paths never cut a wall corner.
//! * Inflation: free cells within `inflate` cells (Chebyshev) of an occupied
//!   cell are avoided. Inflation must never strand the robot, so the source
//!   is seeded whatever its own status, and inflated cells may be crossed on
//!   the way *out* of the inflated zone around the source.
//! * The heap orders by cost and then by cell index, so equal-cost ties are
//!   broken the same way on every platform.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::grid::{CellClass, OccGrid, Thresholds, NEIGHBOURS8};

const NONE: u32 = u32::MAX;

#[derive(Clone, Copy, Debug, PartialEq)]
struct Entry {
    cost: f64,
    idx: usize,
}

impl Eq for Entry {}

impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        // Reversed: BinaryHeap is a max-heap and we want the cheapest first.
        other
            .cost
            .total_cmp(&self.cost)
            .then_with(|| other.idx.cmp(&self.idx))
    }
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Dijkstra costs and parents from one source cell.
#[derive(Clone, Debug)]
pub struct NavField {
    width: usize,
    height: usize,
    source: usize,
    cost: Vec<f64>,
    parent: Vec<u32>,
}

impl NavField {
    /// Expands from `source` (a flat index) over the known-free cells of `grid`.
    pub fn new(grid: &OccGrid, source: usize, th: &Thresholds, inflate: usize) -> Self {
        let (w, h) = (grid.width(), grid.height());
        let n = w * h;
        let free: Vec<bool> = grid
            .probabilities()
            .iter()
            .map(|&p| th.classify(p) == CellClass::Free)
            .collect();
        let blocked = inflated(grid, th, inflate);
        let res = grid.resolution();
        let diag = res * core::f64::consts::SQRT_2;
        let mut cost = vec![f64::INFINITY; n];
        let mut parent = vec![NONE; n];
        let mut heap = BinaryHeap::new();
        if source < n {
            cost[source] = 0.0;
            heap.push(Entry { cost: 0.0, idx: source });
        }
        while let Some(Entry { cost: c, idx: i }) = heap.pop() {
            if c > cost[i] {
                continue;
            }
            let (x, y) = ((i % w) as i64, (i / w) as i64);
            // Inflated cells may only be entered while escaping the source's zone.
            let escaping = i == source || blocked[i];
            for &(dx, dy) in &NEIGHBOURS8 {
                let (nx, ny) = (x + dx, y + dy);
                if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                    continue;
                }
                let j = ny as usize * w + nx as usize;
                if !free[j] || (blocked[j] && !escaping) {
                    continue;
                }
                let step = if dx != 0 && dy != 0 {
                    let a = y as usize * w + nx as usize;
                    let b = ny as usize * w + x as usize;
                    if !free[a] || !free[b] {
                        continue;
                    }
                    diag
                } else {
                    res
                };
                let next = c + step;
                if next < cost[j] {
                    cost[j] = next;
                    parent[j] = i as u32;
                    heap.push(Entry { cost: next, idx: j });
                }
            }
        }
        Self {
            width: w,
            height: h,
            source,
            cost,
            parent,
        }
    }

    pub fn source(&self) -> usize {
        self.source
    }

    /// Path cost in metres to cell `i`; infinite when unreachable.
    pub fn cost(&self, i: usize) -> f64 {
        self.cost.get(i).copied().unwrap_or(f64::INFINITY)
    }

    pub fn costs(&self) -> &[f64] {
        &self.cost
    }

    pub fn is_reachable(&self, i: usize) -> bool {
        self.cost(i).is_finite()
    }

    /// The reachable cell nearest to `goal` (squared cell distance), within
    /// `radius` cells of it; ties go to the cheaper cell, then the lower index.
    /// Returns the cell and its path cost.
    pub fn nearest_reachable(&self, goal: (usize, usize), radius: usize) -> Option<(usize, f64)> {
        let r = radius as i64;
        let (gx, gy) = (goal.0 as i64, goal.1 as i64);
        let mut best: Option<(i64, f64, usize)> = None;
        for y in (gy - r).max(0)..=(gy + r).min(self.height as i64 - 1) {
            for x in (gx - r).max(0)..=(gx + r).min(self.width as i64 - 1) {
                let d2 = (x - gx) * (x - gx) + (y - gy) * (y - gy);
                if d2 > r * r {
                    continue;
                }
                let i = y as usize * self.width + x as usize;
                let c = self.cost[i];
                if !c.is_finite() {
                    continue;
                }
                let better = match best {
                    None => true,
                    Some((bd, bc, bi)) => (d2, c, i) < (bd, bc, bi),
                };
                if better {
                    best = Some((d2, c, i));
                }
            }
        }
        best.map(|(_, c, i)| (i, c))
    }

    /// Cells from the source to `goal`, both included; empty when unreachable.
    pub fn path_to(&self, goal: usize) -> Vec<usize> {
        if !self.is_reachable(goal) {
            return Vec::new();
        }
        let mut path = vec![goal];
        let mut i = goal;
        while i != self.source {
            i = self.parent[i] as usize;
            path.push(i);
        }
        path.reverse();
        path
    }
}

/// Cells within `r` (Chebyshev) of an occupied cell.
pub fn inflated(grid: &OccGrid, th: &Thresholds, r: usize) -> Vec<bool> {
    let (w, h) = (grid.width(), grid.height());
    let mut out = vec![false; w * h];
    if r == 0 {
        return out;
    }
    let r = r as i64;
    for (i, &p) in grid.probabilities().iter().enumerate() {
        if th.classify(p) != CellClass::Occupied {
            continue;
        }
        let (x, y) = ((i % w) as i64, (i / w) as i64);
        for ny in (y - r).max(0)..=(y + r).min(h as i64 - 1) {
            for nx in (x - r).max(0)..=(x + r).min(w as i64 - 1) {
                out[ny as usize * w + nx as usize] = true;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid_from(rows: &[&str]) -> OccGrid {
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

    #[test]
    fn cost_goes_round_the_wall_not_through_it() {
        let g = grid_from(&["fffff", "f###f", "fffff"]);
        let th = Thresholds::default();
        let nav = NavField::new(&g, g.index(2, 0), &th, 0);
        let c = nav.cost(g.index(2, 2));
        // Straight line would be 2 cells (0.30 m). The way round is six axis
        // steps: diagonals would clip the wall's corners.
        let expected = 0.15 * 6.0;
        assert!((c - expected).abs() < 1e-12, "{c}");
        let path = nav.path_to(g.index(2, 2));
        assert_eq!(path.first(), Some(&g.index(2, 0)));
        assert_eq!(path.last(), Some(&g.index(2, 2)));
    }

    #[test]
    fn unknown_cells_are_not_entered() {
        let g = grid_from(&["ff?ff"]);
        let nav = NavField::new(&g, 0, &Thresholds::default(), 0);
        assert!(!nav.is_reachable(4));
        assert!(nav.path_to(4).is_empty());
        assert_eq!(nav.nearest_reachable((4, 0), 3), Some((1, 0.15)));
        assert_eq!(nav.nearest_reachable((4, 0), 2), None);
    }

    #[test]
    fn inflation_never_strands_the_robot() {
        // The robot stands right against a wall: every neighbour is inflated.
        let g = grid_from(&["#######", "fffffff", "fffffff", "fffffff", "fffffff"]);
        let th = Thresholds::default();
        let nav = NavField::new(&g, g.index(3, 1), &th, 1);
        assert!(nav.is_reachable(g.index(3, 4)));
        // Without escape the field would be a single cell.
        assert!(nav.costs().iter().filter(|c| c.is_finite()).count() > 10);
    }

    #[test]
    fn no_corner_cutting() {
        let g = grid_from(&["f#", "#f"]);
        let nav = NavField::new(&g, 0, &Thresholds::default(), 0);
        assert!(!nav.is_reachable(3));
    }
}
