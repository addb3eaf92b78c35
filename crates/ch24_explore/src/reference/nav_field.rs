//! The navigation field as the chapter writes it: Dijkstra over known-free
//! cells, 8-connected, in metres, from a binary heap.
//!
//! The rules are those of [`crate::explore::NavField`]:
//! * a cell may be entered when it is classified free and not inflated, that
//!   is, not within `inflate` cells (Chebyshev) of an occupied cell; an
//!   inflated free cell within `inflate` cells (Chebyshev) of the source may
//!   be entered too (the way out for a robot standing against a wall);
//! * the source is seeded at cost 0 whatever its own class;
//! * an axis step costs one resolution, a diagonal `resolution · √2`, and a
//!   diagonal needs both cells it passes between to be free (inflated or
//!   not): no path cuts a wall corner.
//!
//! Deliberately plainer than the fast path, and one departure from the
//! chapter's listing: a cost is lowered when the new sum is strictly less
//! (the listing's `next < cost − 1e-12` would keep a sum a rounding error
//! above the least one). With that, the costs equal the bucket queue's bit for
//! bit: both take every cell at its least sum of steps, each sum added from
//! the source in path order, and `a ≤ b ⇒ a + s ≤ b + s` in floating point.
//! The parents may differ where two paths tie (the heap takes equal costs by
//! cell index, the bucket queue last-in first-out): both paths are then legal
//! and sum to the same cost, bit for bit.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::explore::{CellClass, ClassThresholds, OccGrid, NEIGHBOURS8};
use crate::reference::classes;

/// A queued cell, ordered so that `BinaryHeap` (a max-heap) pops the least
/// cost first, the lower cell index on a tie.
#[derive(Clone, Copy, Debug)]
struct Queued {
    cost: f64,
    cell: usize,
}

impl Ord for Queued {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .cost
            .total_cmp(&self.cost)
            .then(other.cell.cmp(&self.cell))
    }
}

impl PartialOrd for Queued {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl PartialEq for Queued {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Queued {}

/// Dijkstra's costs and parents from one source cell.
#[derive(Clone, Debug)]
pub struct NavField {
    width: usize,
    height: usize,
    source: usize,
    cost: Vec<f64>,
    parent: Vec<Option<usize>>,
}

/// Whether each cell lies within `r` cells (Chebyshev) of an occupied cell:
/// every window looked at in full.
fn inflated(grid: &OccGrid, class: &[CellClass], r: usize) -> Vec<bool> {
    let (w, h) = (grid.width(), grid.height());
    let r = r.min(w.max(h));
    (0..grid.len())
        .map(|i| {
            let (x, y) = grid.xy(i);
            (y.saturating_sub(r)..=(y + r).min(h - 1)).any(|oy| {
                (x.saturating_sub(r)..=(x + r).min(w - 1))
                    .any(|ox| class[oy * w + ox] == CellClass::Occupied)
            })
        })
        .collect()
}

/// Expands from `source` (a flat index; off the grid, nothing is reached)
/// over the known-free cells of `grid`.
///
/// The oracle of [`crate::explore::NavField::new`].
pub fn dijkstra(grid: &OccGrid, source: usize, th: &ClassThresholds, inflate: usize) -> NavField {
    let (w, h) = (grid.width(), grid.height());
    let n = grid.len();
    let class = classes(grid, th);
    let free = |x: i64, y: i64| {
        grid.index_checked(x, y)
            .is_some_and(|i| class[i] == CellClass::Free)
    };
    let near_wall = inflated(grid, &class, inflate);
    let near_source = |i: usize| {
        let ((x, y), (sx, sy)) = (grid.xy(i), grid.xy(source));
        x.abs_diff(sx) <= inflate && y.abs_diff(sy) <= inflate
    };
    let enterable: Vec<bool> = (0..n)
        .map(|i| class[i] == CellClass::Free && (!near_wall[i] || (source < n && near_source(i))))
        .collect();
    let res = grid.resolution();
    let diagonal = res * core::f64::consts::SQRT_2;
    let mut cost = vec![f64::INFINITY; n];
    let mut parent = vec![None; n];
    let mut heap = BinaryHeap::new();
    if source < n {
        cost[source] = 0.0;
        heap.push(Queued {
            cost: 0.0,
            cell: source,
        });
    }
    while let Some(Queued { cost: c, cell: i }) = heap.pop() {
        if c > cost[i] {
            continue; // a stale entry: the cell was taken at a lower cost
        }
        let (x, y) = (grid.xy(i).0 as i64, grid.xy(i).1 as i64);
        for (dx, dy) in NEIGHBOURS8 {
            let Some(j) = grid.index_checked(x + dx, y + dy) else {
                continue;
            };
            let is_diagonal = dx != 0 && dy != 0;
            if !enterable[j] || (is_diagonal && !(free(x + dx, y) && free(x, y + dy))) {
                continue;
            }
            let next = c + if is_diagonal { diagonal } else { res };
            if next < cost[j] {
                cost[j] = next;
                parent[j] = Some(i);
                heap.push(Queued {
                    cost: next,
                    cell: j,
                });
            }
        }
    }
    NavField {
        width: w,
        height: h,
        source,
        cost,
        parent,
    }
}

impl NavField {
    pub fn source(&self) -> usize {
        self.source
    }

    /// Path cost in metres to cell `i`; infinite when unreachable or off the
    /// grid. The oracle of [`crate::explore::NavField::cost`].
    pub fn cost(&self, i: usize) -> f64 {
        self.cost.get(i).copied().unwrap_or(f64::INFINITY)
    }

    pub fn is_reachable(&self, i: usize) -> bool {
        self.cost(i).is_finite()
    }

    /// Cells from the source to `goal`, both included, by walking the parents
    /// back; empty when unreachable.
    ///
    /// The oracle of [`crate::explore::NavField::path_to`] (the same cost,
    /// maybe another of several equal paths: see the module notes).
    pub fn path_to(&self, goal: usize) -> Vec<usize> {
        if !self.is_reachable(goal) {
            return Vec::new();
        }
        let mut path = vec![goal];
        let mut i = goal;
        while let Some(p) = self.parent[i] {
            path.push(p);
            i = p;
        }
        path.reverse();
        path
    }

    /// The reachable cells within `radius` cells (Euclidean) of `goal`, each
    /// with its cost and squared distance to `goal`, in index order.
    fn disc(
        &self,
        goal: (usize, usize),
        radius: usize,
    ) -> impl Iterator<Item = (usize, f64, u128)> + '_ {
        let r2 = (radius as u128) * (radius as u128);
        (0..self.width * self.height).filter_map(move |i| {
            let (dx, dy) = (
                (i % self.width).abs_diff(goal.0),
                (i / self.width).abs_diff(goal.1),
            );
            let d2 = (dx as u128) * (dx as u128) + (dy as u128) * (dy as u128);
            (d2 <= r2 && self.is_reachable(i)).then(|| (i, self.cost[i], d2))
        })
    }

    /// The reachable cell nearest `goal` within `radius` cells of it; ties to
    /// the cheaper cell, then the lower index. Returns the cell and its cost.
    ///
    /// The oracle of [`crate::explore::NavField::nearest_reachable`].
    pub fn nearest_reachable(&self, goal: (usize, usize), radius: usize) -> Option<(usize, f64)> {
        self.disc(goal, radius)
            .min_by(|a, b| a.2.cmp(&b.2).then(a.1.total_cmp(&b.1)))
            .map(|(i, c, _)| (i, c))
    }

    /// The cheapest reachable cell within `radius` cells of `goal` (the
    /// chapter's target rule); ties to the cell nearer `goal`, then the lower
    /// index. Returns the cell and its cost.
    ///
    /// The oracle of [`crate::explore::NavField::cheapest_reachable`].
    pub fn cheapest_reachable(&self, goal: (usize, usize), radius: usize) -> Option<(usize, f64)> {
        self.disc(goal, radius)
            .min_by(|a, b| a.1.total_cmp(&b.1).then(a.2.cmp(&b.2)))
            .map(|(i, c, _)| (i, c))
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::explore;
    use crate::reference::maps;

    /// Costs equal bit for bit; both paths to every cell are legal walks of
    /// the field whose steps, summed from the source, give that cost exactly;
    /// the radius queries agree.
    fn agree(
        g: &OccGrid,
        source: usize,
        inflate: usize,
        goal: (usize, usize),
        th: &ClassThresholds,
    ) -> Result<(), TestCaseError> {
        let (plain, fast) = (
            dijkstra(g, source, th, inflate),
            explore::NavField::new(g, source, th, inflate),
        );
        let w = g.width();
        for i in 0..g.len() {
            let c = plain.cost(i);
            prop_assert_eq!(
                c.to_bits(),
                fast.cost(i).to_bits(),
                "cell {} of source {} inflate {}",
                i,
                source,
                inflate
            );
            for path in [plain.path_to(i), fast.path_to(i)] {
                prop_assert_eq!(path.is_empty(), c.is_infinite());
                if path.is_empty() {
                    continue;
                }
                prop_assert_eq!((path[0], path[path.len() - 1]), (source, i));
                let mut sum = 0.0;
                for s in path.windows(2) {
                    let (dx, dy) = ((s[1] % w).abs_diff(s[0] % w), (s[1] / w).abs_diff(s[0] / w));
                    prop_assert!(dx <= 1 && dy <= 1 && dx + dy > 0 && plain.is_reachable(s[1]));
                    sum += if dx + dy == 2 {
                        g.resolution() * core::f64::consts::SQRT_2
                    } else {
                        g.resolution()
                    };
                }
                prop_assert_eq!(sum.to_bits(), c.to_bits());
            }
        }
        for radius in [0, 1, 2, 4, 9, 17, 40, usize::MAX] {
            prop_assert_eq!(
                plain.nearest_reachable(goal, radius),
                fast.nearest_reachable(goal, radius)
            );
            prop_assert_eq!(
                plain.cheapest_reachable(goal, radius),
                fast.cheapest_reachable(goal, radius)
            );
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(maps::cases(192))]

        /// Random log-odds grids at several resolutions (whose bucket edges
        /// fall elsewhere among the sums), under the chapter's thresholds and
        /// under ones that call p = ½ free, sources on every kind of cell and
        /// off the grid, inflation from none to past the map, goals on the
        /// grid and past its edges (one draw in two), where a radius must
        /// reach back across the gap.
        #[test]
        fn the_heap_and_the_bucket_queue_give_the_same_field(
            w in 1usize..24, h in 1usize..20, seed in any::<u64>(), bias in 0u64..4,
            res_k in 0usize..7, source in any::<u64>(), inflate_k in 0usize..5,
            gx in any::<u64>(), gy in any::<u64>(), wide in any::<bool>(),
        ) {
            let res = [0.15, 0.1, 1.0 / 3.0, 0.05, 2.5, 1e-3, 1e3][res_k];
            let th = if wide {
                ClassThresholds { free_below: 0.55, occupied_above: 0.8 }
            } else {
                ClassThresholds::default()
            };
            let g = maps::random_grid(w, h, res, seed, bias.max(2));
            // One draw in sixteen puts the source off the grid.
            let source = (source % (g.len() as u64 + g.len() as u64 / 15 + 1)) as usize;
            let inflate = [0, 1, 2, 3, usize::MAX][inflate_k];
            let goal = ((gx % (2 * w as u64)) as usize, (gy % (2 * h as u64)) as usize);
            agree(&g, source, inflate, goal, &th)?;
        }

        /// A run's belief after a few random scans, from any cell.
        #[test]
        fn the_fields_of_partly_scanned_worlds_agree(
            w in 6usize..40, h in 6usize..30, density in 0.0f64..0.25, seed in any::<u64>(),
            scans in 1usize..6, inflate in 0usize..3, source in any::<u64>(),
        ) {
            let Some(world) = maps::random_world(w, h, density, seed) else {
                return Ok(());
            };
            let g = maps::scanned(&world, scans, seed ^ 2);
            let source = (source % g.len() as u64) as usize;
            agree(&g, source, inflate, world.start(), &ClassThresholds::default())?;
        }
    }

    #[test]
    fn the_apartment_mid_run_has_the_chapters_field() {
        let e = maps::apartment_mid_run(40);
        let g = e.grid();
        let [x, y] = e.robot_cell();
        let here = g.index(x, y);
        let (inflate, th) = (e.config().inflation, &e.config().thresholds);
        let plain = dijkstra(g, here, th, inflate);
        assert!((0..g.len()).filter(|&i| plain.is_reachable(i)).count() > 200);
        agree(g, here, inflate, (40, 30), th).unwrap();
        agree(g, here, inflate + 1, (x, y), th).unwrap();
    }
}
