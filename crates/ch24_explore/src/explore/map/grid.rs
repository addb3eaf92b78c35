//! The occupancy grid the explorer believes in: one log-odds value per cell.
//!
//! Conventions used everywhere in the Frontier Chaser:
//! * cells are addressed `(x, y)` with `x` the column and `y` the row, and the
//!   flat index is `y * width + x` (row-major, row 0 first);
//! * the centre of cell `(x, y)` lies at `origin + ((x + ½)·res, (y + ½)·res)`
//!   metres, so world `y` grows with the row number (downwards on a screen
//!   that draws row 0 at the top), and headings are measured from +x towards +y.
//!
//! Log odds are clamped to `±clamp` (default [`LOG_ODDS_CLAMP`] = 6.9, i.e.
//! probabilities in [0.0010, 0.9990]). A clamped map stays revisable: no cell
//! ever becomes certain, which is also why re-scanning mapped space keeps a
//! small positive expected gain.
//!
//! Besides the log odds the grid caches each cell's probability, binary
//! entropy and class (under the thresholds it was given, with the count of
//! resolved cells). They are refreshed only when a cell's log odds actually
//! change, so scanning a saturated region costs no transcendental calls, `H(m)`
//! is a plain sum over a vector, and a decision reads the classes it needs.

use std::borrow::Cow;

use crate::explore::kernels::{floor_i64, memo_slot, MEMO_EMPTY, MEMO_SIZE};
use crate::explore::{binary_entropy, probability, CellClass, ClassThresholds};

/// Cell edge length of the chapter's apartment, metres.
pub const RESOLUTION: f64 = 0.15;

/// Default log-odds clamp: |ℓ| ≤ 6.9 keeps every probability in [0.001, 0.999].
pub const LOG_ODDS_CLAMP: f64 = 6.9;

/// An occupancy grid in log odds. See the module notes for the conventions.
#[derive(Clone, Debug)]
pub struct OccGrid {
    width: usize,
    height: usize,
    resolution: f64,
    origin: [f64; 2],
    clamp: f64,
    log_odds: Vec<f64>,
    prob: Vec<f64>,
    entropy: Vec<f64>,
    /// Direct-mapped memo of (log-odds bits, p, H_b(p)). Evidence arrives in
    /// fixed increments, so a map holds only a few dozen distinct values and
    /// almost every update is a memo hit. A hit returns exactly what the
    /// computation would, so results do not depend on the memo.
    memo: Vec<(u64, f64, f64)>,
    /// Each cell's class under `thresholds`, as its byte (`CellClass as u8`),
    /// and how many are free or occupied, kept as cells change: a decision
    /// reads the classes of every cell, eight to a word, and a run's trace
    /// counts the resolved ones every step.
    thresholds: ClassThresholds,
    class: Vec<u8>,
    resolved: usize,
}

impl OccGrid {
    /// A virgin map: every cell at ℓ = 0 (p = ½, one bit of entropy).
    pub fn new(width: usize, height: usize, resolution: f64) -> Self {
        let n = width * height;
        Self {
            width,
            height,
            resolution,
            origin: [0.0, 0.0],
            clamp: LOG_ODDS_CLAMP,
            log_odds: vec![0.0; n],
            prob: vec![0.5; n],
            entropy: vec![1.0; n],
            memo: vec![(MEMO_EMPTY, 0.0, 0.0); MEMO_SIZE],
            thresholds: ClassThresholds::default(),
            class: Vec::new(),
            resolved: 0,
        }
        .with_thresholds(ClassThresholds::default())
    }

    /// Keeps the cells' classes, and the count of resolved ones, under `th`
    /// from now on (a grid keeps them under the chapter's thresholds until
    /// told otherwise).
    pub fn with_thresholds(mut self, th: ClassThresholds) -> Self {
        self.thresholds = th;
        self.class = self.classify_all(&th);
        self.resolved = self
            .class
            .iter()
            .filter(|&&c| c != CellClass::Unknown as u8)
            .count();
        self
    }

    fn classify_all(&self, th: &ClassThresholds) -> Vec<u8> {
        self.prob.iter().map(|&p| th.classify(p) as u8).collect()
    }

    /// The thresholds the grid keeps its cells' classes under.
    pub fn thresholds(&self) -> &ClassThresholds {
        &self.thresholds
    }

    /// Every cell's class under `th` as its byte (`CellClass as u8`: occupied
    /// 0, free 1, unknown 2), in index order: the kept classes under the
    /// grid's own thresholds, classified afresh under others.
    pub fn class_bytes(&self, th: &ClassThresholds) -> Cow<'_, [u8]> {
        if *th == self.thresholds {
            Cow::Borrowed(&self.class)
        } else {
            Cow::Owned(self.classify_all(th))
        }
    }

    pub fn with_origin(mut self, origin: [f64; 2]) -> Self {
        self.origin = origin;
        self
    }

    /// Sets the clamp (must be positive and finite) and re-clamps every cell.
    pub fn with_clamp(mut self, clamp: f64) -> Self {
        self.clamp = clamp;
        for i in 0..self.log_odds.len() {
            let l = self.log_odds[i];
            self.set_log_odds(i, l);
        }
        self
    }

    pub fn width(&self) -> usize {
        self.width
    }
    pub fn height(&self) -> usize {
        self.height
    }
    pub fn len(&self) -> usize {
        self.log_odds.len()
    }
    pub fn is_empty(&self) -> bool {
        self.log_odds.is_empty()
    }
    pub fn resolution(&self) -> f64 {
        self.resolution
    }
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }
    pub fn clamp(&self) -> f64 {
        self.clamp
    }

    /// The log odds, row-major (`y * width + x`), one contiguous slice: the
    /// browser reads it as a `Float64Array` view.
    pub fn log_odds(&self) -> &[f64] {
        &self.log_odds
    }

    /// Cached probabilities, same layout as [`OccGrid::log_odds`].
    pub fn probabilities(&self) -> &[f64] {
        &self.prob
    }

    pub fn index(&self, x: usize, y: usize) -> usize {
        y * self.width + x
    }

    pub fn xy(&self, i: usize) -> (usize, usize) {
        (i % self.width, i / self.width)
    }

    /// Flat index of signed cell coordinates, `None` outside the grid.
    pub fn index_checked(&self, x: i64, y: i64) -> Option<usize> {
        if x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height {
            Some(y as usize * self.width + x as usize)
        } else {
            None
        }
    }

    /// World position (metres) of a cell centre.
    pub fn cell_center(&self, x: usize, y: usize) -> [f64; 2] {
        [
            self.origin[0] + (x as f64 + 0.5) * self.resolution,
            self.origin[1] + (y as f64 + 0.5) * self.resolution,
        ]
    }

    /// Signed cell coordinates of a world point (may lie outside the grid).
    pub fn world_to_cell(&self, p: [f64; 2]) -> (i64, i64) {
        (
            floor_i64((p[0] - self.origin[0]) / self.resolution),
            floor_i64((p[1] - self.origin[1]) / self.resolution),
        )
    }

    pub fn prob(&self, i: usize) -> f64 {
        self.prob[i]
    }

    pub fn classify(&self, i: usize, th: &ClassThresholds) -> CellClass {
        th.classify(self.prob[i])
    }

    /// The value the grid stores for log odds `l`: clamped at its clamp, and
    /// NaN (evidence from a model that was never validated) as 0.
    pub fn clamped(&self, l: f64) -> f64 {
        if l.is_nan() {
            0.0
        } else {
            l.clamp(-self.clamp, self.clamp)
        }
    }

    /// Sets one cell's log odds (clamped). Returns whether the value changed.
    /// Inlined up to that test: most of a scan's updates leave a cell at its
    /// clamp.
    #[inline]
    pub fn set_log_odds(&mut self, i: usize, l: f64) -> bool {
        let l = self.clamped(l);
        if l.to_bits() == self.log_odds[i].to_bits() {
            return false;
        }
        self.store(i, l);
        true
    }

    /// [`OccGrid::set_log_odds`] once the value is known to change.
    #[inline(never)]
    fn store(&mut self, i: usize, l: f64) {
        self.log_odds[i] = l;
        let bits = l.to_bits();
        let slot = memo_slot(bits);
        let (p, h) = if self.memo[slot].0 == bits {
            (self.memo[slot].1, self.memo[slot].2)
        } else {
            let p = probability(l);
            let h = binary_entropy(p);
            self.memo[slot] = (bits, p, h);
            (p, h)
        };
        let class = self.thresholds.classify(p) as u8;
        let resolved = |c: u8| usize::from(c != CellClass::Unknown as u8);
        self.resolved = self.resolved + resolved(class) - resolved(self.class[i]);
        self.class[i] = class;
        self.prob[i] = p;
        self.entropy[i] = h;
    }

    /// Adds evidence to one cell (clamped). Returns whether the value changed.
    #[inline]
    pub fn update(&mut self, i: usize, delta: f64) -> bool {
        let l = self.log_odds[i] + delta;
        self.set_log_odds(i, l)
    }

    /// H(m) = Σᵢ H_b(pᵢ), bits. 4800 for the virgin 80 × 60 map.
    pub fn entropy_bits(&self) -> f64 {
        // Eight running sums in a fixed order, then combined pairwise: the
        // same bits on every target, and no long dependency chain.
        let mut acc = [0.0f64; 8];
        let chunks = self.entropy.chunks_exact(8);
        let rest = chunks.remainder();
        for c in chunks {
            for k in 0..8 {
                acc[k] += c[k];
            }
        }
        for (k, &v) in rest.iter().enumerate() {
            acc[k] += v;
        }
        ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]))
    }

    /// Number of cells classified free or occupied: kept under the thresholds
    /// the grid keeps classes under ([`OccGrid::with_thresholds`]), counted
    /// under others.
    pub fn resolved_count(&self, th: &ClassThresholds) -> usize {
        if *th == self.thresholds {
            self.resolved
        } else {
            self.count_resolved(th)
        }
    }

    fn count_resolved(&self, th: &ClassThresholds) -> usize {
        // `|`, not `||`: both tests on every cell, and no branch, so the
        // loop runs over several cells at a time.
        self.prob
            .iter()
            .map(|&p| usize::from(th.free(p) | th.occupied(p)))
            .sum()
    }

    /// Fraction of all cells classified free or occupied, in [0, 1].
    pub fn resolved_fraction(&self, th: &ClassThresholds) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        self.resolved_count(th) as f64 / self.len() as f64
    }

    /// The in-grid 4-neighbours of cell `i` (right, left, down, up).
    pub fn neighbours4(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        let (x, y) = self.xy(i);
        const D4: [(i64, i64); 4] = [(1, 0), (-1, 0), (0, 1), (0, -1)];
        D4.iter()
            .filter_map(move |&(dx, dy)| self.index_checked(x as i64 + dx, y as i64 + dy))
    }

    /// The in-grid 8-neighbours of cell `i`, in a fixed order.
    pub fn neighbours8(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        let (x, y) = self.xy(i);
        NEIGHBOURS8
            .iter()
            .filter_map(move |&(dx, dy)| self.index_checked(x as i64 + dx, y as i64 + dy))
    }
}

/// The eight neighbour offsets: the four axis moves first, then the diagonals.
pub const NEIGHBOURS8: [(i64, i64); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (-1, 1),
    (1, -1),
    (-1, -1),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn virgin_apartment_sized_map_holds_4800_bits() {
        let g = OccGrid::new(80, 60, RESOLUTION);
        assert_eq!(g.entropy_bits(), 4800.0);
        assert_eq!(g.resolved_count(&ClassThresholds::default()), 0);
    }

    /// The classes and the count a grid keeps as its cells change are those of
    /// its cells, under its own thresholds; under others the grid classifies
    /// and counts them afresh.
    #[test]
    fn the_kept_classes_and_count_of_resolved_cells_are_the_cells() {
        let own = ClassThresholds {
            free_below: 0.55,
            occupied_above: 0.8,
        };
        let count = |g: &OccGrid, th: &ClassThresholds| {
            (0..g.len())
                .filter(|&i| g.classify(i, th) != CellClass::Unknown)
                .count()
        };
        let classes = |g: &OccGrid, th: &ClassThresholds| -> Vec<u8> {
            (0..g.len()).map(|i| g.classify(i, th) as u8).collect()
        };
        let mut rng = crate::rng::SeededRng::new(17);
        for th in [ClassThresholds::default(), own] {
            // p = ½ is free under `own`: the count starts at every cell.
            let mut g = OccGrid::new(12, 9, RESOLUTION).with_thresholds(th);
            assert_eq!(g.resolved_count(&th), count(&g, &th));
            for step in 0..4000 {
                let i = rng.below(g.len() as u64) as usize;
                let delta = [0.85, -0.4, 2.0, -2.0, f64::NAN][rng.below(5) as usize];
                if step % 500 == 0 {
                    g.set_log_odds(i, 0.0);
                } else {
                    g.update(i, delta);
                }
                assert_eq!(g.resolved_count(&th), count(&g, &th), "step {step}");
                assert_eq!(g.class_bytes(&th)[..], classes(&g, &th)[..], "step {step}");
            }
            let other = if th == own {
                ClassThresholds::default()
            } else {
                own
            };
            assert_eq!(g.resolved_count(&other), count(&g, &other));
            assert_eq!(g.class_bytes(&other)[..], classes(&g, &other)[..]);
            assert!(count(&g, &th) > 0 && count(&g, &th) < g.len());
            assert!(classes(&g, &th).contains(&(CellClass::Occupied as u8)));
        }
    }

    /// Every value the chapter's inverse model can give a cell (sums of its
    /// two increments, clamped) has a memo slot of its own, so that painting
    /// a scan never recomputes p and H_b after the first few scans.
    #[test]
    fn the_inverse_models_values_each_have_their_own_memo_slot() {
        let m = crate::explore::InverseModel::default();
        let c = LOG_ODDS_CLAMP;
        let mut values = vec![0.0f64];
        let mut next = 0;
        while next < values.len() {
            let v = values[next];
            next += 1;
            for d in [m.l_occ, m.l_free] {
                let w = (v + d).clamp(-c, c);
                if !values.iter().any(|x| x.to_bits() == w.to_bits()) {
                    values.push(w);
                }
            }
        }
        assert!(values.len() > 60, "{} values", values.len());
        let mut slots: Vec<usize> = values.iter().map(|v| memo_slot(v.to_bits())).collect();
        slots.sort_unstable();
        slots.dedup();
        assert_eq!(slots.len(), values.len());
    }

    #[test]
    fn clamp_keeps_cells_uncertain() {
        let mut g = OccGrid::new(3, 1, RESOLUTION);
        for _ in 0..100 {
            g.update(0, -1.0);
            g.update(1, 2.0);
        }
        assert_eq!(g.log_odds()[0], -LOG_ODDS_CLAMP);
        assert_eq!(g.log_odds()[1], LOG_ODDS_CLAMP);
        assert!(g.prob(0) > 0.00099 && g.prob(1) < 0.99901);
        assert!(g.entropy_bits() > 2.0 * 0.011);
        // Once saturated, more of the same evidence changes nothing.
        assert!(!g.update(0, -1.0));
    }

    #[test]
    fn neighbours_respect_the_border() {
        let g = OccGrid::new(4, 3, RESOLUTION);
        assert_eq!(g.neighbours4(0).count(), 2);
        assert_eq!(g.neighbours8(0).count(), 3);
        assert_eq!(g.neighbours8(g.index(1, 1)).count(), 8);
    }
}
