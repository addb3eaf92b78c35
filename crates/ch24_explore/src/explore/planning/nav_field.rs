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
//!   is seeded whatever its own status, and inflated cells within `inflate`
//!   cells (Chebyshev) of the source may be crossed on the way out of it.
//!   Nowhere else: a wall's inflated band is not a road, and a doorway that
//!   inflation has closed stays closed unless the robot stands in it.
//! * The queue is a bucket queue (see [`NavField::new`]); its order, and so
//!   the choice among equal-cost parents, is fixed by the grid alone.

use crate::explore::kernels::nav_grid::{
    block, lowest_in_bucket, squeezes, states, steps, MOVES, OPEN,
};
use crate::explore::{ClassThresholds, OccGrid};

/// Dijkstra costs and parents from one source cell.
///
/// Both are kept on the padded copy the search ran on (one ring of cells
/// round the grid, never entered): a cell `(x, y)` of the grid is entry
/// `(y + 1)·(width + 2) + x + 1`.
#[derive(Clone, Debug)]
pub struct NavField {
    width: usize,
    height: usize,
    source: usize,
    /// Each cell's cost as the search left it (negated once taken, −∞ if
    /// closed): read it through `cost_at`.
    cost: Vec<f64>,
    /// The move that reached each cell (an index into [`MOVES`]; 8: none).
    reached_by: Vec<u8>,
}

impl NavField {
    /// Expands from `source` (a flat index) over the known-free cells of `grid`,
    /// whose resolution is positive (a world's grid's is).
    pub fn new(grid: &OccGrid, source: usize, th: &ClassThresholds, inflate: usize) -> Self {
        debug_assert!(
            grid.resolution() > 0.0,
            "a grid's cells have a positive size"
        );
        let (w, h) = (grid.width(), grid.height());
        let n = w * h;
        // Work on a copy padded with one ring of non-free cells, so that the
        // inner loop needs no bounds tests of its own.
        let pw = w + 2;
        let pn = pw * (h + 2);
        let psource = if source < n {
            (source / w + 1) * pw + source % w + 1
        } else {
            usize::MAX
        };
        let state = states(grid, th, source, inflate);
        let squeeze = squeezes(&state, pw);
        let res = grid.resolution();
        let diag = res * core::f64::consts::SQRT_2;
        let step_of = steps(pw);
        // (A row of 2³² cells would not fit in memory, let alone the grid.)
        let block_width = u32::try_from(pw).expect("a grid row fits in memory");
        // The search's costs, signed: +∞ for a cell that may be entered and
        // is not reached yet, −∞ for one that may never be entered, and a
        // cell's cost negated once it is taken from the queue (−0 for a
        // source at cost 0). A move's one test is then `next < cost`: every
        // `next` is positive (the resolution is), so it never beats a cost of
        // −0 or below, and a closed or taken cell never passes.
        // (The two infinities differ in the sign bit alone.)
        let mut pcost: Vec<f64> = state
            .iter()
            .map(|&s| f64::from_bits(f64::NEG_INFINITY.to_bits() ^ u64::from(s & OPEN) << 63))
            .collect();
        // The move that reached each cell (an index into `MOVES`; 8: none).
        let mut pmove = vec![8u8; pn];
        // Dial's bucket queue with buckets one resolution wide. No edge is
        // shorter than a bucket, so every cell in the lowest non-empty bucket
        // already has its final cost, and an edge (≤ √2 buckets) lands at most
        // two buckets ahead: a ring of three buckets suffices. Within a bucket
        // cells are taken last-in first-out, which fixes the tie-breaking. A
        // cell queued twice is expanded once: its first entry to come out
        // comes out in the bucket of the cell's lowest cost (costs only fall,
        // and every entry is queued in its cost's bucket), where that cost is
        // final; any later entry finds the cell done.
        // (Costs stay far below 2³² buckets: a path has fewer steps than the
        // grid has cells, and a side is at most 4096 cells.)
        // `ring[0]` is the lowest bucket, `b`; the ring turns when it empties.
        // A cost pushed from bucket b is at least the cell's, and less than
        // b + 3 buckets: it goes `(next / res) as u32 − b` (0, 1 or 2)
        // buckets along, which two comparisons with the lowest costs of
        // buckets b + 1 and b + 2 tell without a division.
        // A bucket is a buffer and how many cells it holds, apart (unlike a
        // `Vec`'s length, a count no store to the costs can reach, so that the
        // compiler need not read it back after each).
        let mut ring: [Vec<u32>; 3] = core::array::from_fn(|_| vec![0; 2 * pw]);
        let mut held = [0usize; 3];
        if source < n {
            pcost[psource] = 0.0;
            ring[0][0] = psource as u32;
            held[0] = 1;
        }
        let mut b = 0usize;
        let mut edges = [lowest_in_bucket(1, res), lowest_in_bucket(2, res)];
        loop {
            if held[0] == 0 {
                if held == [0; 3] {
                    break;
                }
                ring.rotate_left(1);
                held.rotate_left(1);
                b += 1;
                edges = [edges[1], lowest_in_bucket(b + 2, res)];
                continue;
            }
            held[0] -= 1;
            let i = ring[0][held[0]] as usize;
            let c = pcost[i];
            if c.is_sign_negative() {
                continue;
            }
            pcost[i] = -c;
            // The costs round the cell, and the moves open from it (bit k for
            // move k): cheaper than the cell's cost so far (so into an open
            // cell not yet taken), and allowed by the neighbours' kinds (a
            // diagonal between two free cells). Every test is made without a
            // branch; the loop then visits only the open moves, in order.
            let costs = block(&pcost, i, block_width);
            let (axis, diagonal) = (c + res, c + diag);
            // `next < cost` is tested on the bits as signed integers, which
            // is the same test here: every `next` is positive, positive
            // doubles order as their bits do, and every cost with the sign
            // bit set (−∞, −0, a taken cell's) reads as a negative integer.
            // (An integer comparison can read its operand from memory.)
            let mut open = 0u8;
            let (axis_bits, diagonal_bits) = (axis.to_bits() as i64, diagonal.to_bits() as i64);
            for (k, &(q, is_diagonal)) in MOVES.iter().enumerate() {
                let next = if is_diagonal {
                    diagonal_bits
                } else {
                    axis_bits
                };
                open |= u8::from(costs[q].to_bits() as i64 > next) << k;
            }
            open &= squeeze[i];
            // The axis moves (bits 0–3) all land in one bucket, the diagonals
            // (bits 4–7) in one.
            for (moves, next, first) in [(open & 0x0f, axis, 0), (open >> 4, diagonal, 4)] {
                if moves == 0 {
                    continue;
                }
                let ahead = usize::from(next >= edges[0]) + usize::from(next >= edges[1]);
                let (bucket, len) = (&mut ring[ahead], &mut held[ahead]);
                if *len + 4 > bucket.len() {
                    bucket.resize(2 * bucket.len() + 4, 0);
                }
                let mut moves = moves;
                while moves != 0 {
                    let k = first + moves.trailing_zeros() as usize;
                    moves &= moves - 1;
                    let j = i.wrapping_add_signed(step_of[k]);
                    pcost[j] = next;
                    pmove[j] = k as u8;
                    bucket[*len] = j as u32;
                    *len += 1;
                }
            }
        }
        // Every cell queued was taken, so every finite cost is negated; a
        // closed cell's −∞ reads as unreachable. The costs are kept as the
        // search left them and read through `abs` (see `cost_at`).
        Self {
            width: w,
            height: h,
            source,
            cost: pcost,
            reached_by: pmove,
        }
    }

    /// The path cost at padded entry `p`: the search leaves every reached
    /// cell's cost negated (and a closed cell's at −∞); a pass over every
    /// cell to undo that would cost more than the reads do.
    fn cost_at(&self, p: usize) -> f64 {
        self.cost[p].abs()
    }

    /// The padded index of cell `(x, y)` of the grid.
    fn padded(&self, x: usize, y: usize) -> usize {
        (y + 1) * (self.width + 2) + x + 1
    }

    /// The padded index of flat cell `i`, `None` off the grid.
    fn padded_of(&self, i: usize) -> Option<usize> {
        (i < self.width * self.height).then(|| self.padded(i % self.width, i / self.width))
    }

    pub fn source(&self) -> usize {
        self.source
    }

    /// Path cost in metres to cell `i`; infinite when unreachable.
    pub fn cost(&self, i: usize) -> f64 {
        self.padded_of(i).map_or(f64::INFINITY, |p| self.cost_at(p))
    }

    /// Every cell's path cost, in index order.
    pub fn costs(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.height).flat_map(move |y| {
            let p = self.padded(0, y);
            self.cost[p..p + self.width].iter().map(|c| c.abs())
        })
    }

    pub fn is_reachable(&self, i: usize) -> bool {
        self.cost(i).is_finite()
    }

    /// The best reachable cell within `radius` cells (Euclidean, in cells) of
    /// `goal`: the one with the least `key(cost, squared distance to goal,
    /// cell)`, the cost given as its bits (a reachable cell's is finite and
    /// never negative, so its bits order as it does). Returns the cell and its
    /// path cost.
    fn best_within(
        &self,
        goal: (usize, usize),
        radius: usize,
        key: impl Fn(u64, u128, usize) -> (u128, u128, usize),
    ) -> Option<(usize, f64)> {
        // The rows of the grid the disc reaches, each with its span: the
        // widest `dx` with dx² + dy² ≤ r². Squares of coordinates and radii
        // up to 2⁶⁴ fit a u128, so a goal or radius anywhere is answered.
        let r = radius as u128;
        let (gx, gy) = (goal.0 as i128, goal.1 as i128);
        let rows = (gy - r as i128).max(0)..=(gy + r as i128).min(self.height as i128 - 1);
        let mut best: Option<((u128, u128, usize), usize, f64)> = None;
        for y in rows {
            let dy = y.abs_diff(gy);
            let room = r * r - dy * dy;
            let half = room.isqrt() as i128;
            let (x0, x1) = ((gx - half).max(0), (gx + half).min(self.width as i128 - 1));
            let row = self.padded(0, y as usize);
            for x in x0..=x1 {
                let c = self.cost_at(row + x as usize);
                if !c.is_finite() {
                    continue;
                }
                let dx = x.abs_diff(gx);
                let d2 = dx * dx + dy * dy;
                let cell = y as usize * self.width + x as usize;
                let here = key(c.to_bits(), d2, cell);
                if best.is_none_or(|(b, ..)| here < b) {
                    best = Some((here, cell, c));
                }
            }
        }
        best.map(|(_, i, c)| (i, c))
    }

    /// The reachable cell nearest to `goal` (squared cell distance), within
    /// `radius` cells of it; ties go to the cheaper cell, then the lower index.
    /// Returns the cell and its path cost.
    pub fn nearest_reachable(&self, goal: (usize, usize), radius: usize) -> Option<(usize, f64)> {
        self.best_within(goal, radius, |cost, d2, cell| (d2, cost.into(), cell))
    }

    /// The cheapest reachable cell (path cost from the source) within `radius`
    /// cells (Euclidean, in cells) of `goal`; ties go to the cell nearer
    /// `goal`, then the lower index. Returns the cell and its path cost.
    ///
    /// This is the chapter's target rule, which its listing names
    /// `nearest_reachable` and describes as the cheapest reachable cell; here
    /// the name says which of the two queries it is. When the robot already stands
    /// within `radius` of a frontier's representative, the target is the
    /// robot's own cell and its cost is 0.
    pub fn cheapest_reachable(&self, goal: (usize, usize), radius: usize) -> Option<(usize, f64)> {
        self.best_within(goal, radius, |cost, d2, cell| (cost.into(), d2, cell))
    }

    /// Cells from the source to `goal`, both included; empty when unreachable.
    pub fn path_to(&self, goal: usize) -> Vec<usize> {
        if !self.is_reachable(goal) {
            return Vec::new();
        }
        // Walk back on the padded grid; each step back is the same step on
        // the grid itself, once the padding's extra two columns are undone.
        let (pw, w) = ((self.width + 2) as isize, self.width as isize);
        let mut p = self.padded_of(goal).expect("reachable: on the grid") as isize;
        let mut path = vec![goal];
        let mut i = goal as isize;
        while i as usize != self.source {
            let step = steps(self.width + 2)[usize::from(self.reached_by[p as usize])];
            let dy = (step + pw / 2).div_euclid(pw);
            p -= step;
            i -= step - dy * pw + dy * w;
            path.push(i as usize);
        }
        path.reverse();
        path
    }
}

#[cfg(test)]
#[path = "nav_field_tests.rs"]
mod tests;
