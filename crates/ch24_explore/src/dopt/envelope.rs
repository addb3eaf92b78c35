//! The envelope (skyline) Cholesky of Ω over the node ordering: row i of L is
//! stored from its first non-zero column to the diagonal. An odometry chain has
//! a band of width 6, and each loop closure adds only one long block row, so a
//! chain with a few closures factors in time linear in its length. No step
//! depends on a runtime-dispatched kernel: the loops are plain Rust and give
//! the same bits on every target.

use nalgebra::Matrix3;

/// The largest envelope a loaded graph may have (16 M entries, 128 MB of `f64`): chains with
/// loop closures stay far below it; only graphs with many long-range factors reach it.
pub const MAX_ENVELOPE_ENTRIES: usize = 1 << 24;

/// How many entries [`Envelope::for_blocks`] would store for this block profile.
pub fn envelope_entries(first_blocks: &[usize]) -> usize {
    // Block row b spans columns 3·first ..= 3b + r for its rows r = 0, 1, 2.
    first_blocks
        .iter()
        .enumerate()
        .map(|(b, &f)| 3 * 3 * (b - f) + 6)
        .sum()
}

/// A symmetric matrix stored by its lower envelope: row i holds columns
/// `first[i] ..= i`.
#[derive(Clone, Debug)]
pub struct Envelope {
    first: Vec<usize>,
    start: Vec<usize>,
    values: Vec<f64>,
}

impl Envelope {
    /// An all-zero envelope for 3×3 blocks whose block rows start at
    /// `first_blocks[b]` (≤ b).
    pub fn for_blocks(first_blocks: &[usize]) -> Self {
        let n = 3 * first_blocks.len();
        let mut first = Vec::with_capacity(n);
        let mut start = Vec::with_capacity(n + 1);
        let mut len = 0;
        for i in 0..n {
            let f = 3 * first_blocks[i / 3];
            first.push(f);
            start.push(len);
            len += i - f + 1;
        }
        start.push(len);
        Self {
            first,
            start,
            values: vec![0.0; len],
        }
    }

    pub fn dim(&self) -> usize {
        self.first.len()
    }

    /// Stored entries: the memory, and roughly the work, of the factorisation.
    pub fn stored(&self) -> usize {
        self.values.len()
    }

    fn row(&self, i: usize) -> &[f64] {
        &self.values[self.start[i]..self.start[i + 1]]
    }

    /// Adds a lower-triangle block (`row ≥ col`); on the diagonal only the
    /// lower half of `m` is used, since the matrix is symmetric.
    pub fn add_block(&mut self, row: usize, col: usize, m: &Matrix3<f64>) {
        for r in 0..3 {
            for c in 0..3 {
                let (i, j) = (3 * row + r, 3 * col + c);
                if j <= i {
                    let k = self.start[i] + (j - self.first[i]);
                    self.values[k] += m[(r, c)];
                }
            }
        }
    }

    /// Entry (i, j) of the symmetric matrix (zero outside the envelope).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if j > i { (j, i) } else { (i, j) };
        if j < self.first[i] {
            0.0
        } else {
            self.row(i)[j - self.first[i]]
        }
    }

    /// Whether entry (i, j) of the symmetric matrix lies inside the envelope.
    pub fn contains(&self, i: usize, j: usize) -> bool {
        let (i, j) = if j > i { (j, i) } else { (i, j) };
        j >= self.first[i]
    }

    /// Sets entry (i, j), j ≤ i, which must lie inside the envelope.
    fn set(&mut self, i: usize, j: usize, v: f64) {
        let k = self.start[i] + (j - self.first[i]);
        self.values[k] = v;
    }

    /// In-place row-oriented Cholesky; fill-in stays inside the envelope.
    /// A pivot that is not clearly positive returns its row.
    pub fn cholesky(mut self) -> Result<EnvelopeFactor, usize> {
        for i in 0..self.dim() {
            let fi = self.first[i];
            let (before, rest) = self.values.split_at_mut(self.start[i]);
            let row_i = &mut rest[..i - fi + 1];
            for j in fi..i {
                let fj = self.first[j];
                let row_j = &before[self.start[j]..self.start[j + 1]];
                let k0 = fi.max(fj);
                let dot = dot(&row_i[k0 - fi..j - fi], &row_j[k0 - fj..j - fj]);
                row_i[j - fi] = (row_i[j - fi] - dot) / row_j[j - fj];
            }
            let original = row_i[i - fi];
            let d = original - dot(&row_i[..i - fi], &row_i[..i - fi]);
            // Relative test: a pivot lost to cancellation is singularity, not information.
            if !(d.is_finite() && d > original.abs() * 1e-13 && d > 0.0) {
                return Err(i);
            }
            row_i[i - fi] = f64::sqrt(d);
        }
        Ok(EnvelopeFactor { l: self })
    }
}

/// `Σ aᵢbᵢ`, folded left to right (the order the factor and the criteria both rely on).
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |s, (x, y)| s + x * y)
}

/// The factor L of Ω = L Lᵀ, in the envelope of Ω.
#[derive(Clone, Debug)]
pub struct EnvelopeFactor {
    l: Envelope,
}

impl EnvelopeFactor {
    /// Stored entries of L: the memory of the factor.
    pub fn stored(&self) -> usize {
        self.l.stored()
    }

    pub fn dim(&self) -> usize {
        self.l.dim()
    }

    fn diag(&self, i: usize) -> f64 {
        let row = self.l.row(i);
        row[row.len() - 1]
    }

    /// log det Ω = 2 Σ ln L_kk, in nats.
    pub fn log_det(&self) -> f64 {
        2.0 * (0..self.dim())
            .map(|i| libm::log(self.diag(i)))
            .sum::<f64>()
    }

    /// Solves L y = b in place, starting at row `from` (rows before it are zero).
    fn forward(&self, b: &mut [f64], from: usize) {
        for i in from..self.dim() {
            let fi = self.l.first[i].max(from);
            let row = self.l.row(i);
            let off = self.l.first[i];
            let s = dot(&row[fi - off..i - off], &b[fi..i]);
            b[i] = (b[i] - s) / self.diag(i);
        }
    }

    /// Solves Lᵀ x = y in place.
    fn backward(&self, y: &mut [f64]) {
        for i in (0..self.dim()).rev() {
            y[i] /= self.diag(i);
            let xi = y[i];
            let off = self.l.first[i];
            let row = self.l.row(i);
            for (k, l) in (off..i).zip(row) {
                y[k] -= l * xi;
            }
        }
    }

    /// Solves Ω x = b in place.
    pub fn solve(&self, b: &mut [f64]) {
        self.forward(b, 0);
        self.backward(b);
    }

    /// Ω⁻¹ at every position of Ω's envelope — every marginal block, and its
    /// trace — by Takahashi's recurrence on `Lᵀ Ω⁻¹ = L⁻¹`: for i ≤ j,
    /// `Z_ij = (δ_ij / L_ii − Σ_{k>i} L_ki Z_kj) / L_ii`, taken for i from the
    /// last row up. The sum only reaches rows k with `L_ki ≠ 0`, and the `Z_kj` it
    /// needs lie in the envelope again, so the work is that of the factorisation
    /// itself rather than one triangular solve per column.
    pub fn selected_inverse(&self) -> Envelope {
        let l = &self.l;
        let n = self.dim();
        // below[b]: the block rows B > b whose envelope reaches block column b.
        let mut below: Vec<Vec<usize>> = vec![Vec::new(); n / 3];
        for block in 0..n / 3 {
            for column in &mut below[l.first[3 * block] / 3..block] {
                column.push(block);
            }
        }
        let mut z = Envelope {
            first: l.first.clone(),
            start: l.start.clone(),
            values: vec![0.0; l.values.len()],
        };
        let mut reach = Vec::new();
        for i in (0..n).rev() {
            // The rows k > i of L's column i: the rest of i's own block, then the blocks below.
            let b = i / 3;
            reach.clear();
            reach.extend(i + 1..3 * b + 3);
            reach.extend(below[b].iter().flat_map(|&block| 3 * block..3 * block + 3));
            let lii = self.diag(i);
            let weighted = |z: &Envelope, j: usize| -> f64 {
                reach.iter().map(|&k| l.get(k, i) * z.get(k, j)).sum()
            };
            for &j in &reach {
                let v = -weighted(&z, j) / lii;
                z.set(j, i, v);
            }
            let v = (1.0 / lii - weighted(&z, i)) / lii;
            z.set(i, i, v);
        }
        z
    }
}

#[cfg(test)]
mod envelope_size_tests {
    use super::*;

    #[test]
    fn envelope_entries_counts_what_for_blocks_stores() {
        for first in [vec![0, 0, 1, 0], vec![0, 1, 2], vec![0, 0, 0, 0, 2]] {
            assert_eq!(
                envelope_entries(&first),
                Envelope::for_blocks(&first).stored()
            );
        }
    }
}
