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

use serde::Serialize;

/// Cell edge length of the chapter's apartment, metres.
pub const RESOLUTION: f64 = 0.15;

/// Default log-odds clamp: |ℓ| ≤ 6.9 keeps every probability in [0.001, 0.999].
pub const LOG_ODDS_CLAMP: f64 = 6.9;

/// How a cell reads under the two thresholds. As a byte, a class is 0 for
/// occupied, 1 for free and 2 for unknown (the frontier pass's codes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[repr(u8)]
pub enum CellClass {
    Free = 1,
    Occupied = 0,
    Unknown = 2,
}

/// Two thresholds rather than one: probabilities strictly between them are
/// "unknown", which is the band a frontier borders.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ClassThresholds {
    /// A cell is free when p < `free_below` (default 0.3).
    pub free_below: f64,
    /// A cell is occupied when p > `occupied_above` (default 0.7).
    pub occupied_above: f64,
}

/// The chapter's band: below 0.3 free, above 0.7 occupied.
impl Default for ClassThresholds {
    fn default() -> Self {
        Self {
            free_below: 0.3,
            occupied_above: 0.7,
        }
    }
}

impl ClassThresholds {
    /// Both inside (0, 1) and ordered.
    pub fn validate(&self) -> Result<(), String> {
        let ok = self.free_below > 0.0
            && self.free_below <= self.occupied_above
            && self.occupied_above < 1.0;
        if ok {
            Ok(())
        } else {
            Err(format!(
                "thresholds must satisfy 0 < free_below ≤ occupied_above < 1 (got {} and {})",
                self.free_below, self.occupied_above
            ))
        }
    }

    /// Free, else occupied, else unknown: two tests and no branch, for the
    /// loops that classify every cell.
    pub fn classify(&self, p: f64) -> CellClass {
        let (free, occupied) = (self.free(p), self.occupied(p));
        match u8::from(free) | (u8::from(!free & !occupied) << 1) {
            1 => CellClass::Free,
            0 => CellClass::Occupied,
            _ => CellClass::Unknown,
        }
    }

    /// Whether p is classified free. Free is tested first, so a cell that
    /// passes both tests (only under thresholds that fail `validate`) is free,
    /// and NaN passes neither: the two tests give the class without a branch
    /// where a loop classifies every cell.
    pub fn free(&self, p: f64) -> bool {
        p < self.free_below
    }

    /// Whether p is classified occupied (see [`ClassThresholds::free`]).
    pub fn occupied(&self, p: f64) -> bool {
        p > self.occupied_above
    }
}

/// The logistic: probability of occupancy from log odds.
pub fn probability(log_odds: f64) -> f64 {
    1.0 - 1.0 / (1.0 + libm::exp(log_odds))
}

/// Log odds from a probability (p strictly inside (0, 1)).
pub fn log_odds_of(p: f64) -> f64 {
    libm::log(p / (1.0 - p))
}

/// H_b(p) in bits; 0 at p ∈ {0, 1} (and outside, where it has no meaning).
pub fn binary_entropy(p: f64) -> f64 {
    if p > 0.0 && p < 1.0 {
        -p * libm::log2(p) - (1.0 - p) * libm::log2(1.0 - p)
    } else {
        0.0
    }
}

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

const MEMO_BITS: u32 = 9;
pub(crate) const MEMO_SIZE: usize = 1 << MEMO_BITS;

/// The memo slot of a log-odds value: the top bits of a mixed copy of its
/// bits (MurmurHash3's finaliser step), so that every bit counts. Evidence in
/// steps of ½ differs only in the exponent and the mantissa's first bits; a
/// slot taken from the low bits would put most of a map's values in one slot.
pub(crate) fn memo_slot(bits: u64) -> usize {
    slot_of(bits, MEMO_BITS)
}

/// The top `slot_bits` (1..=63) of a mixed copy of `bits`: a direct-mapped
/// memo's slot for a key of 64 bits.
pub(crate) fn slot_of(bits: u64, slot_bits: u32) -> usize {
    let z = (bits ^ (bits >> 33)).wrapping_mul(0xff51_afd7_ed55_8ccd);
    ((z ^ (z >> 33)) >> (64 - slot_bits)) as usize
}

/// The lowest bit of every byte of a word: the passes that read class bytes
/// eight to a word (the frontier rule, the navigation field's states) mask
/// with it.
pub(crate) const LOW_BITS: u64 = 0x0101_0101_0101_0101;

/// `out[k] = f([spans[0][k], …])` for a byte-wise `f` (no bit of one byte
/// reaches another byte), eight entries to a 64-bit word and then one by one:
/// a word at a time is eight times fewer operations, and the compiler puts
/// two words in a SIMD register where it can. Every span is `out`'s length.
pub(crate) fn words_of<const N: usize>(
    out: &mut [u8],
    spans: [&[u8]; N],
    f: impl Fn([u64; N]) -> u64,
) {
    let n = out.len();
    let spans = spans.map(|s| &s[..n]);
    let word = |c: &[u8]| u64::from_le_bytes(c.try_into().expect("eight bytes"));
    let mut words = out.chunks_exact_mut(8);
    let mut ins = spans.map(|s| s.chunks_exact(8));
    for o in &mut words {
        let w = ins
            .each_mut()
            .map(|c| word(c.next().expect("as many words as the output")));
        o.copy_from_slice(&f(w).to_le_bytes());
    }
    let done = n - n % 8;
    for (k, o) in words.into_remainder().iter_mut().enumerate() {
        *o = f(spans.map(|s| u64::from(s[done + k]))) as u8;
    }
}

/// `f64::floor(x) as i64`, for every `x` (NaN gives 0; the ends saturate),
/// without the call: the baseline x86-64 has no rounding instruction, so
/// `floor` is a library routine there, and a scan finds a cell for each of its
/// beams. The cast truncates toward zero, which is the floor except for a
/// negative non-integer, one less.
pub(crate) fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    t.saturating_sub(i64::from(t as f64 > x))
}

/// A bit pattern no stored log odds has (a NaN; the grid stores NaN as 0),
/// marking an empty memo slot.
pub(crate) const MEMO_EMPTY: u64 = 0x7ff8_0000_dead_0001;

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

/// Bresenham's line from `(x0, y0)` to `(x1, y1)`, both ends included.
#[derive(Clone, Debug)]
pub struct Bresenham {
    x: i64,
    y: i64,
    x1: i64,
    y1: i64,
    dx: i64,
    dy: i64,
    sx: i64,
    sy: i64,
    err: i64,
    done: bool,
}

impl Bresenham {
    pub fn new(from: (i64, i64), to: (i64, i64)) -> Self {
        let dx = (to.0 - from.0).abs();
        let dy = -(to.1 - from.1).abs();
        Self {
            x: from.0,
            y: from.1,
            x1: to.0,
            y1: to.1,
            dx,
            dy,
            sx: if from.0 < to.0 { 1 } else { -1 },
            sy: if from.1 < to.1 { 1 } else { -1 },
            err: dx + dy,
            done: false,
        }
    }
}

impl Iterator for Bresenham {
    type Item = (i64, i64);
    fn next(&mut self) -> Option<(i64, i64)> {
        if self.done {
            return None;
        }
        let out = (self.x, self.y);
        if self.x == self.x1 && self.y == self.y1 {
            self.done = true;
            return Some(out);
        }
        let e2 = 2 * self.err;
        if e2 >= self.dy {
            self.err += self.dy;
            self.x += self.sx;
        }
        if e2 <= self.dx {
            self.err += self.dx;
            self.y += self.sy;
        }
        Some(out)
    }
}

/// Bresenham's lines from the origin to every offset within [`LineTable::REACH`]
/// cells on each axis, each walked on first use and kept. The line from `a` to
/// `b` is the line from the origin to `b − a`, moved by `a` (the algorithm sees
/// only the differences), so a table of offsets replaces the walk's
/// data-dependent branches with a read. Longer lines are not kept.
#[derive(Debug, Default)]
pub(crate) struct LineTable {
    /// Per offset, `(start, len)` in `cells`; `len == 0`: not walked yet.
    spans: Vec<(u32, u32)>,
    cells: Vec<(i16, i16)>,
}

impl Clone for LineTable {
    /// A copy keeps the original's spare room for lines: a copy cut to its
    /// length (what a derived clone gives) copies every line again at the
    /// first one it adds, and the copies a replay or a timing takes of an
    /// explorer go on adding lines.
    fn clone(&self) -> Self {
        let mut cells = Vec::with_capacity(self.cells.capacity());
        cells.extend_from_slice(&self.cells);
        Self {
            spans: self.spans.clone(),
            cells,
        }
    }
}

impl LineTable {
    /// The largest offset per axis kept: beyond the default sensor's 30 cells.
    pub(crate) const REACH: i64 = 40;
    const SIDE: i64 = 2 * Self::REACH + 1;

    /// The cells of `bresenham((0, 0), d)` as offsets, both ends included;
    /// `None` if `d` is beyond the reach.
    #[inline(always)]
    pub(crate) fn line(&mut self, d: (i64, i64)) -> Option<&[(i16, i16)]> {
        let r = Self::REACH;
        if d.0.abs() > r || d.1.abs() > r {
            return None;
        }
        if self.spans.is_empty() {
            self.spans = vec![(0, 0); (Self::SIDE * Self::SIDE) as usize];
        }
        let k = ((d.1 + r) * Self::SIDE + d.0 + r) as usize;
        if self.spans[k].1 == 0 {
            let start = self.cells.len();
            // Within the reach every offset fits an i16.
            self.cells
                .extend(bresenham((0, 0), d).map(|(x, y)| (x as i16, y as i16)));
            self.spans[k] = (start as u32, (self.cells.len() - start) as u32);
        }
        let (start, len) = self.spans[k];
        Some(&self.cells[start as usize..(start + len) as usize])
    }

    /// Visits the cells of Bresenham's line from `from` to `to`, from its
    /// `skip`-th on, with their grid indices, until the first cell off the grid
    /// or until `visit` returns `false`. A line in reach is read from the table;
    /// one whose ends are both on the grid lies on it throughout (the line stays
    /// in its ends' bounding box), so its cells go unchecked.
    #[inline(always)]
    pub(crate) fn walk(
        &mut self,
        grid: &OccGrid,
        from: (i64, i64),
        to: (i64, i64),
        skip: usize,
        mut visit: impl FnMut((i64, i64), usize) -> bool,
    ) {
        // Cells of the grid in line order, up to the first one off it.
        let on_grid = |c: (i64, i64)| grid.index_checked(c.0, c.1).map(|i| (c, i));
        let Some(line) = self.line((to.0 - from.0, to.1 - from.1)) else {
            for (c, i) in bresenham(from, to).skip(skip).map_while(on_grid) {
                if !visit(c, i) {
                    return;
                }
            }
            return;
        };
        let cells = line
            .get(skip..)
            .unwrap_or_default()
            .iter()
            .map(|&(dx, dy)| (from.0 + i64::from(dx), from.1 + i64::from(dy)));
        if on_grid(from).is_some() && on_grid(to).is_some() {
            let w = grid.width() as i64;
            for c in cells {
                if !visit(c, (c.1 * w + c.0) as usize) {
                    return;
                }
            }
        } else {
            for (c, i) in cells.map_while(on_grid) {
                if !visit(c, i) {
                    return;
                }
            }
        }
    }
}

/// Convenience wrapper around [`Bresenham`].
pub fn bresenham(from: (i64, i64), to: (i64, i64)) -> Bresenham {
    Bresenham::new(from, to)
}

/// A small grid drawn in text, for tests: `f` free, `#` occupied, anything else unknown;
/// one string per row, 0.15 m cells.
#[cfg(test)]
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
#[cfg(test)]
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
    fn two_thresholds_leave_an_unknown_band() {
        let th = ClassThresholds::default();
        assert_eq!(th.classify(0.29), CellClass::Free);
        assert_eq!(th.classify(0.3), CellClass::Unknown);
        assert_eq!(th.classify(0.5), CellClass::Unknown);
        assert_eq!(th.classify(0.7), CellClass::Unknown);
        assert_eq!(th.classify(0.71), CellClass::Occupied);
    }

    #[test]
    fn logistic_and_logit_invert() {
        for p in [0.01, 0.3, 0.5, 0.7, 0.99] {
            assert!((probability(log_odds_of(p)) - p).abs() < 1e-12);
        }
    }

    #[test]
    fn neighbours_respect_the_border() {
        let g = OccGrid::new(4, 3, RESOLUTION);
        assert_eq!(g.neighbours4(0).count(), 2);
        assert_eq!(g.neighbours8(0).count(), 3);
        assert_eq!(g.neighbours8(g.index(1, 1)).count(), 8);
    }

    #[test]
    fn the_line_table_holds_bresenhams_lines_to_every_offset_in_reach() {
        let mut table = LineTable::default();
        let r = LineTable::REACH;
        for dy in -r..=r {
            for dx in -r..=r {
                let walked: Vec<_> = bresenham((3, -7), (3 + dx, -7 + dy)).collect();
                let kept: Vec<_> = table
                    .line((dx, dy))
                    .expect("within reach")
                    .iter()
                    .map(|&(x, y)| (3 + x as i64, -7 + y as i64))
                    .collect();
                assert_eq!(kept, walked, "offset ({dx}, {dy})");
            }
        }
        // Asked again, the same lines (now read, not walked).
        assert_eq!(table.line((r, -1)).map(<[_]>::len), Some(r as usize + 1));
        assert!(table.line((r + 1, 0)).is_none());
        assert!(table.line((0, -r - 1)).is_none());
    }

    #[test]
    fn bresenham_includes_both_ends_and_is_connected() {
        let cells: Vec<_> = bresenham((0, 0), (5, -3)).collect();
        assert_eq!(cells.first(), Some(&(0, 0)));
        assert_eq!(cells.last(), Some(&(5, -3)));
        for w in cells.windows(2) {
            assert!((w[0].0 - w[1].0).abs() <= 1 && (w[0].1 - w[1].1).abs() <= 1);
        }
        assert_eq!(bresenham((2, 2), (2, 2)).count(), 1);
    }

    #[test]
    fn floor_i64_is_the_floor_cast_for_every_value() {
        let mut rng = crate::rng::SeededRng::new(8);
        let specials = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            -1.5,
            2.5,
            1e-300,
            -1e-300,
            4503599627370495.5,
            -4503599627370495.5,
            9.2e18,
            -9.2e18,
            9.3e18,
            -9.3e18,
            1e300,
            -1e300,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            i64::MIN as f64,
            i64::MAX as f64,
        ];
        let draws = (0..200_000).map(|k| {
            let bits = rng.next_u64();
            // Every magnitude, then values near the cells the grids use.
            if k % 2 == 0 {
                f64::from_bits(bits)
            } else {
                rng.range(-1e4, 1e4)
            }
        });
        for x in specials.into_iter().chain(draws) {
            assert_eq!(floor_i64(x), f64::floor(x) as i64, "{x:e}");
        }
    }
}
