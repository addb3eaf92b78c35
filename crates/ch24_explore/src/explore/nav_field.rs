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

use crate::explore::grid::{words_of, LOW_BITS};
use crate::explore::{CellClass, ClassThresholds, OccGrid};

/// The padded copy's state bits: open (may be entered, because free and not
/// inflated unless near the source) and classified free (which a diagonal
/// needs of both cells it squeezes between).
const OPEN: u8 = 1;
const FREE: u8 = 2;

/// The moves, in the order they are tried (which fixes the ties): the four
/// axis moves (right, left, down, up), then the diagonals (down-right,
/// down-left, up-right, up-left). Each names its cell in the 3 × 3 block
/// round the expanded cell (row-major, 4 is the centre) and whether it is
/// diagonal; [`squeezes`] knows which two axis neighbours each diagonal
/// passes between.
const MOVES: [(usize, bool); 8] = [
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
fn steps(pw: usize) -> [isize; 8] {
    let pw = pw as isize;
    MOVES.map(|(q, ..)| (q / 3) as isize * pw - pw + (q % 3) as isize - 1)
}

/// The 3 × 3 block of `v` round entry `centre` of a grid `pw` entries wide,
/// read entry by entry from the one slice that spans it (its bounds tested
/// once; the entries' tests against its length the compiler drops): a slice
/// copy per row would be a `memory.copy` call where the wasm is not
/// optimised (the tests' builds), and those calls are the search's hot loop.
#[inline(always)]
fn block<T: Copy>(v: &[T], centre: usize, pw: u32) -> [T; 9] {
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

/// `out[k] = f(out[k], other[k])` for a byte-wise `f` (no bit of one byte
/// reaches another's low bit), eight entries to a 64-bit word, then one by
/// one, as [`words_of`] does for an output that is not also an input.
fn bytewise(out: &mut [u8], other: &[u8], f: impl Fn(u64, u64) -> u64) {
    let word = |c: &[u8]| u64::from_le_bytes(c.try_into().expect("eight bytes"));
    let (mut wo, mut wt) = (out.chunks_exact_mut(8), other.chunks_exact(8));
    for (o, t) in (&mut wo).zip(&mut wt) {
        o.copy_from_slice(&f(word(o), word(t)).to_le_bytes());
    }
    for (o, &t) in wo.into_remainder().iter_mut().zip(wt.remainder()) {
        *o = f(u64::from(*o), u64::from(t)) as u8;
    }
}

/// Whether each cell of a `w`-wide grid of class bytes (`CellClass as u8`)
/// lies within `r` cells (Chebyshev) of an occupied one (1) or not (0). A
/// square's reach is a row's reach then a column's, each an OR of the grid
/// with itself shifted by up to `r` cells, whole rows at a time.
fn inflated(classes: &[u8], w: usize, r: usize) -> Vec<u8> {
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
fn states(grid: &OccGrid, th: &ClassThresholds, source: usize, inflate: usize) -> Vec<u8> {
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
fn squeezes(state: &[u8], pw: usize) -> Vec<u8> {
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
fn lowest_in_bucket(k: usize, res: f64) -> f64 {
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
        key: impl Fn(u64, u64, usize) -> (u64, u64, usize),
    ) -> Option<(usize, f64)> {
        // (Past w + h cells the disc covers the grid from any goal on it.)
        let r = radius.min(self.width + self.height) as i64;
        let (gx, gy) = (goal.0 as i64, goal.1 as i64);
        let mut best: Option<((u64, u64, usize), usize, f64)> = None;
        // Row by row, the disc's span: the widest `dx` with dx² + dy² ≤ r²,
        // found by narrowing the previous row's (rows move away from the
        // centre, so spans only narrow).
        let mut half = r;
        for dy in 0..=r {
            while half * half + dy * dy > r * r {
                half -= 1;
            }
            // The row dy above the goal, and the one below unless it is the same.
            for y in [gy - dy, gy + dy]
                .into_iter()
                .take(if dy == 0 { 1 } else { 2 })
            {
                if y < 0 || y >= self.height as i64 {
                    continue;
                }
                let (x0, x1) = ((gx - half).max(0), (gx + half).min(self.width as i64 - 1));
                let row = self.padded(0, y as usize);
                for x in x0..=x1 {
                    let c = self.cost_at(row + x as usize);
                    if !c.is_finite() {
                        continue;
                    }
                    let d2 = ((x - gx) * (x - gx) + dy * dy) as u64;
                    let cell = y as usize * self.width + x as usize;
                    let here = key(c.to_bits(), d2, cell);
                    if best.is_none_or(|(b, ..)| here < b) {
                        best = Some((here, cell, c));
                    }
                }
            }
        }
        best.map(|(_, i, c)| (i, c))
    }

    /// The reachable cell nearest to `goal` (squared cell distance), within
    /// `radius` cells of it; ties go to the cheaper cell, then the lower index.
    /// Returns the cell and its path cost.
    pub fn nearest_reachable(&self, goal: (usize, usize), radius: usize) -> Option<(usize, f64)> {
        self.best_within(goal, radius, |cost, d2, cell| (d2, cost, cell))
    }

    /// The cheapest reachable cell (path cost from the source) within `radius`
    /// cells (Euclidean, in cells) of `goal`; ties go to the cell nearer
    /// `goal`, then the lower index. Returns the cell and its path cost.
    ///
    /// This is the chapter's target rule: when the robot already stands
    /// within `radius` of a frontier's representative, the target is the
    /// robot's own cell and its cost is 0.
    pub fn cheapest_reachable(&self, goal: (usize, usize), radius: usize) -> Option<(usize, f64)> {
        self.best_within(goal, radius, |cost, d2, cell| (cost, d2, cell))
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
mod tests {
    use super::*;

    use crate::explore::grid::{random_sketch, sketch as grid_from};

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
    fn cost_goes_round_the_wall_not_through_it() {
        let g = grid_from(&["fffff", "f###f", "fffff"]);
        let th = ClassThresholds::default();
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
    fn an_inflation_wider_than_the_map_neither_panics_nor_strands_the_source() {
        let g = grid_from(&["fff", "f#f", "fff"]);
        let th = ClassThresholds::default();
        let nav = NavField::new(&g, 0, &th, usize::MAX);
        assert_eq!(nav.cost(0), 0.0);
    }

    #[test]
    fn unknown_cells_are_not_entered() {
        let g = grid_from(&["ff?ff"]);
        let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
        assert!(!nav.is_reachable(4));
        assert!(nav.path_to(4).is_empty());
        assert_eq!(nav.nearest_reachable((4, 0), 3), Some((1, 0.15)));
        assert_eq!(nav.nearest_reachable((4, 0), 2), None);
    }

    #[test]
    fn cheapest_reachable_is_the_robots_own_cell_when_it_is_in_range() {
        // Robot at x = 0; the goal at x = 3 is reachable, but within radius 3
        // of it the cheapest cell is where the robot stands: C = 0.
        let g = grid_from(&["fffff"]);
        let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
        assert_eq!(nav.cheapest_reachable((3, 0), 3), Some((0, 0.0)));
        assert_eq!(nav.nearest_reachable((3, 0), 3).map(|t| t.0), Some(3));
        let (i, c) = nav.cheapest_reachable((3, 0), 1).unwrap();
        assert_eq!(i, 2);
        assert!((c - 0.3).abs() < 1e-12);
        let g = grid_from(&["ff?ff"]);
        let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
        assert_eq!(nav.cheapest_reachable((4, 0), 2), None);
    }

    #[test]
    fn inflation_never_strands_the_robot() {
        // The robot stands right against a wall: every neighbour is inflated.
        let g = grid_from(&["#######", "fffffff", "fffffff", "fffffff", "fffffff"]);
        let th = ClassThresholds::default();
        let nav = NavField::new(&g, g.index(3, 1), &th, 1);
        assert!(nav.is_reachable(g.index(3, 4)));
        // Without escape the field would be a single cell.
        assert!(nav.costs().filter(|c| c.is_finite()).count() > 10);
    }

    #[test]
    fn a_doorway_closed_by_inflation_stays_closed_unless_the_robot_stands_in_it() {
        // A wall across the room with a one-cell doorway at x = 3: with
        // inflation 1 every cell of the doorway and beside the wall is
        // inflated, so the band along the wall must not lead through it.
        let g = grid_from(&[
            "fffffff", "fffffff", "fffffff", "###f###", "fffffff", "fffffff", "fffffff",
        ]);
        let th = ClassThresholds::default();
        let far = NavField::new(&g, g.index(0, 0), &th, 1);
        assert!(!far.is_reachable(g.index(3, 6)));
        // From beside the wall (inflated), the robot still gets out, and no further.
        let beside = NavField::new(&g, g.index(0, 2), &th, 1);
        assert!(beside.is_reachable(g.index(6, 0)));
        assert!(!beside.is_reachable(g.index(3, 6)));
        // Standing in the doorway, it may leave by either side.
        let inside = NavField::new(&g, g.index(3, 3), &th, 1);
        assert!(inside.is_reachable(g.index(3, 6)));
        assert!(inside.is_reachable(g.index(3, 0)));
    }

    #[test]
    fn no_corner_cutting() {
        let g = grid_from(&["f#", "#f"]);
        let nav = NavField::new(&g, 0, &ClassThresholds::default(), 0);
        assert!(!nav.is_reachable(3));
    }

    /// Every cell's cost by relaxing every move again and again until none
    /// lowers a cost (Bellman–Ford, with the same sums as the search): the
    /// field's definition, with no queue and no order.
    fn relaxed_costs(g: &OccGrid, source: usize, th: &ClassThresholds, r: usize) -> Vec<f64> {
        let (w, h) = (g.width() as i64, g.height() as i64);
        let class = |x: i64, y: i64| {
            (x >= 0 && y >= 0 && x < w && y < h)
                .then(|| g.classify(g.index(x as usize, y as usize), th))
        };
        let free = |x: i64, y: i64| class(x, y) == Some(CellClass::Free);
        let (sx, sy) = (source as i64 % w, source as i64 / w);
        let near = |x: i64, y: i64, cx: i64, cy: i64| {
            let r = r.min(1 << 20) as i64;
            (x - cx).abs() <= r && (y - cy).abs() <= r
        };
        let inflated = |x: i64, y: i64| {
            (0..h).any(|oy| {
                (0..w).any(|ox| class(ox, oy) == Some(CellClass::Occupied) && near(x, y, ox, oy))
            })
        };
        let enterable: Vec<bool> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                free(x, y) && (!inflated(x, y) || near(x, y, sx, sy))
            })
            .collect();
        let mut cost = vec![f64::INFINITY; (w * h) as usize];
        cost[source] = 0.0;
        let res = g.resolution();
        let diag = res * core::f64::consts::SQRT_2;
        loop {
            let mut lowered = false;
            for i in 0..w * h {
                let (x, y) = (i % w, i / w);
                for (dx, dy) in crate::explore::NEIGHBOURS8 {
                    let (nx, ny) = (x + dx, y + dy);
                    let diagonal = dx != 0 && dy != 0;
                    if class(nx, ny).is_none()
                        || !enterable[(ny * w + nx) as usize]
                        || (diagonal && !(free(nx, y) && free(x, ny)))
                    {
                        continue;
                    }
                    let next = cost[i as usize] + if diagonal { diag } else { res };
                    let j = (ny * w + nx) as usize;
                    if next < cost[j] {
                        cost[j] = next;
                        lowered = true;
                    }
                }
            }
            if !lowered {
                return cost;
            }
        }
    }

    #[test]
    fn the_costs_are_the_least_sums_over_every_path() {
        // Seeded random grids, sources on every kind of cell, inflation from
        // none to past the map: the queue's costs equal the relaxed ones bit
        // for bit, are never negative (the search marks a cell it has taken
        // by negating its cost), and every path adds up to its cell's cost.
        let mut rng = crate::rng::SeededRng::new(7);
        let th = ClassThresholds::default();
        for _ in 0..150 {
            let (rows, sketched) = random_sketch(&mut rng, 14, 14, &['#', '?', 'f', 'f', 'f', 'f']);
            let (w, h) = (sketched.width(), sketched.height());
            // At the chapter's resolution and others, whose bucket edges fall
            // elsewhere among the sums.
            let res = [0.15, 0.1, 1.0 / 3.0, 0.05, 2.5][rng.below(5) as usize];
            let mut g = OccGrid::new(w, h, res);
            for (i, &l) in sketched.log_odds().iter().enumerate() {
                g.set_log_odds(i, l);
            }
            let source = rng.below((w * h) as u64) as usize;
            for r in [0, 1, 2, usize::MAX] {
                let nav = NavField::new(&g, source, &th, r);
                let expected = relaxed_costs(&g, source, &th, r);
                for (i, (c, e)) in nav.costs().zip(&expected).enumerate() {
                    assert_eq!(
                        c.to_bits(),
                        e.to_bits(),
                        "{rows:?}, source {source}, r {r}, cell {i}"
                    );
                    let path = nav.path_to(i);
                    assert_eq!(path.is_empty(), c.is_infinite());
                    if let Some(&first) = path.first() {
                        assert_eq!((first, path.last()), (source, Some(&i)));
                    }
                    // The steps, summed from the source in order (as the
                    // search summed them), give the cell's cost exactly.
                    let steps = path.windows(2).map(|p| {
                        let diagonal = p[0] % w != p[1] % w && p[0] / w != p[1] / w;
                        if diagonal {
                            g.resolution() * core::f64::consts::SQRT_2
                        } else {
                            g.resolution()
                        }
                    });
                    if !path.is_empty() {
                        assert_eq!(
                            steps.fold(0.0, |sum, s| sum + s).to_bits(),
                            c.to_bits(),
                            "cell {i}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn the_best_cell_within_a_radius_is_the_best_of_every_cell_in_the_disc() {
        // Against every cell of the grid, tested for the disc one by one, on
        // seeded random grids, goals anywhere on them, radii from none to
        // past the grid's far corner.
        let mut rng = crate::rng::SeededRng::new(11);
        let th = ClassThresholds::default();
        for _ in 0..200 {
            let (rows, g) = random_sketch(&mut rng, 12, 12, &['#', '?', 'f', 'f']);
            let (w, h) = (g.width(), g.height());
            let nav = NavField::new(&g, rng.below((w * h) as u64) as usize, &th, 0);
            let goal = (rng.below(w as u64) as usize, rng.below(h as u64) as usize);
            for radius in [0, 1, 2, 3, 4, 7, 30, usize::MAX] {
                let disc: Vec<(usize, f64, i64)> = (0..w * h)
                    .filter_map(|i| {
                        let (dx, dy) = ((i % w).abs_diff(goal.0), (i / w).abs_diff(goal.1));
                        let d2 = (dx * dx + dy * dy) as u128;
                        let inside = d2 <= (radius as u128) * (radius as u128);
                        (inside && nav.is_reachable(i)).then(|| (i, nav.cost(i), d2 as i64))
                    })
                    .collect();
                let cheapest = disc
                    .iter()
                    .min_by(|a, b| a.1.total_cmp(&b.1).then(a.2.cmp(&b.2)).then(a.0.cmp(&b.0)));
                let nearest = disc
                    .iter()
                    .min_by(|a, b| a.2.cmp(&b.2).then(a.1.total_cmp(&b.1)).then(a.0.cmp(&b.0)));
                let found = |b: Option<&(usize, f64, i64)>| b.map(|&(i, c, _)| (i, c));
                assert_eq!(
                    nav.cheapest_reachable(goal, radius),
                    found(cheapest),
                    "{rows:?} {goal:?} {radius}"
                );
                assert_eq!(
                    nav.nearest_reachable(goal, radius),
                    found(nearest),
                    "{rows:?} {goal:?} {radius}"
                );
            }
        }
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
