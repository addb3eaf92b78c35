//! Yamauchi's frontiers, cell for cell: the chapter's `detect_frontiers`.
//!
//! One marking pass (free, with an unknown 4-neighbour), then union-find over
//! 8-connected marked pairs, as the chapter's listing does. The fast path
//! ([`crate::explore::detect_frontiers`]) marks eight cells to a word on a
//! padded copy and floods each region from its first cell; the two agree bit
//! for bit on every field of every region. Where the chapter gathers regions
//! in a hash map, this reference orders them by their first cell in row-major
//! order, which is the fast path's order (no hash order reaches a result).

use crate::explore::{CellClass, ClassThresholds, Frontier, OccGrid};
use crate::reference::classes;

/// The frontier marks, in index order: a cell is marked when it is free and
/// one of its in-grid 4-neighbours (right, left, down, up) is unknown.
///
/// The oracle of [`crate::explore::frontier_mask`].
pub fn frontier_cells(grid: &OccGrid, th: &ClassThresholds) -> Vec<bool> {
    let class = classes(grid, th);
    (0..grid.len())
        .map(|i| {
            class[i] == CellClass::Free
                && grid.neighbours4(i).any(|j| class[j] == CellClass::Unknown)
        })
        .collect()
}

/// Union-find with path halving: the root of each cell's region.
struct UnionFind {
    parent: Vec<usize>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        Self {
            parent: (0..n).collect(),
        }
    }

    fn find(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        // The smaller root wins: any rule gives the same regions.
        self.parent[ra.max(rb)] = ra.min(rb);
    }
}

/// The frontier regions of `grid` with at least `min_size` cells (a
/// `min_size` of 0 keeps every region, as 1 does): marked cells joined by
/// their 8-neighbours, each region's cells in row-major order, the regions
/// ordered by their first cell. The centroid is the mean `[x, y]` of the
/// members, summed in row-major order; the representative is the member
/// nearest the centroid (squared distance in cells), the first such member
/// on a tie.
///
/// The oracle of [`crate::explore::detect_frontiers`].
pub fn detect_frontiers(grid: &OccGrid, th: &ClassThresholds, min_size: usize) -> Vec<Frontier> {
    // Mark the cells, then join the marked neighbours into regions.
    let on_frontier = frontier_cells(grid, th);
    let len = grid.len();
    let mut uf = UnionFind::new(len);
    for i in (0..len).filter(|&i| on_frontier[i]) {
        for j in grid.neighbours8(i) {
            if on_frontier[j] {
                uf.union(i, j);
            }
        }
    }
    // Region number of each root, given the first time a root's cell is met
    // in row-major order: regions come out ordered by their first cell.
    let mut region_of_root = vec![usize::MAX; len];
    let mut regions: Vec<Vec<[usize; 2]>> = Vec::new();
    for i in (0..len).filter(|&i| on_frontier[i]) {
        let root = uf.find(i);
        if region_of_root[root] == usize::MAX {
            region_of_root[root] = regions.len();
            regions.push(Vec::new());
        }
        let (x, y) = grid.xy(i);
        regions[region_of_root[root]].push([x, y]);
    }
    regions
        .into_iter()
        .filter(|cells| cells.len() >= min_size)
        .map(frontier_of)
        .collect()
}

/// A region's centroid and representative from its cells (row-major).
fn frontier_of(cells: Vec<[usize; 2]>) -> Frontier {
    let n = cells.len() as f64;
    let mut sum = [0.0, 0.0];
    for c in &cells {
        sum[0] += c[0] as f64;
        sum[1] += c[1] as f64;
    }
    let centroid = [sum[0] / n, sum[1] / n];
    let d2 = |c: &[usize; 2]| {
        let (dx, dy) = (c[0] as f64 - centroid[0], c[1] as f64 - centroid[1]);
        dx * dx + dy * dy
    };
    // `min_by` keeps the first of equal minima: the earliest member.
    let representative = *cells
        .iter()
        .min_by(|a, b| d2(a).total_cmp(&d2(b)))
        .expect("a region has a cell");
    Frontier {
        size: cells.len(),
        centroid,
        representative,
        cells,
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::explore::{self, ClassThresholds};
    use crate::reference::maps;

    /// Marks, regions, centroids (their bits) and representatives agree.
    fn agree(grid: &OccGrid, th: &ClassThresholds, min_size: usize) -> Result<(), TestCaseError> {
        prop_assert_eq!(frontier_cells(grid, th), explore::frontier_mask(grid, th));
        let (plain, fast) = (
            detect_frontiers(grid, th, min_size),
            explore::detect_frontiers(grid, th, min_size),
        );
        prop_assert_eq!(&plain, &fast);
        let bits = |f: &[Frontier]| -> Vec<[u64; 2]> {
            f.iter().map(|r| r.centroid.map(f64::to_bits)).collect()
        };
        prop_assert_eq!(bits(&plain), bits(&fast));
        Ok(())
    }

    proptest! {
        #![proptest_config(maps::cases(256))]

        /// Random log-odds grids of every shape from one cell, under the
        /// chapter's thresholds and others (which the grid classifies afresh).
        #[test]
        fn frontiers_of_random_grids_are_the_chapters(
            w in 1usize..40, h in 1usize..24, seed in any::<u64>(), bias in 0u64..4,
            min_size in 0usize..5, other in any::<bool>(),
        ) {
            let g = maps::random_grid(w, h, 0.15, seed, bias);
            let th = if other {
                ClassThresholds { free_below: 0.45, occupied_above: 0.6 }
            } else {
                ClassThresholds::default()
            };
            agree(&g, &th, min_size)?;
        }

        /// A run's belief after a few random scans of a random world.
        #[test]
        fn frontiers_of_partly_scanned_worlds_are_the_chapters(
            w in 6usize..50, h in 6usize..40, density in 0.0f64..0.3, seed in any::<u64>(),
            scans in 1usize..6, min_size in 1usize..4,
        ) {
            let Some(world) = maps::random_world(w, h, density, seed) else {
                return Ok(());
            };
            let g = maps::scanned(&world, scans, seed ^ 1);
            agree(&g, &ClassThresholds::default(), min_size)?;
        }
    }

    #[test]
    fn the_apartment_mid_run_has_the_chapters_frontiers() {
        let e = maps::apartment_mid_run(40);
        let th = e.config().thresholds;
        let regions = detect_frontiers(e.grid(), &th, e.config().min_frontier_size);
        assert!(regions.len() >= 2, "{} regions", regions.len());
        assert_eq!(
            regions,
            explore::detect_frontiers(e.grid(), &th, e.config().min_frontier_size)
        );
        assert_eq!(
            frontier_cells(e.grid(), &th),
            explore::frontier_mask(e.grid(), &th)
        );
    }
}
