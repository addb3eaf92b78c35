//! The selected inverse: Z = Ω⁻¹ at every block position of the sparse factor's
//! pattern — every marginal covariance block, hence trace(Ω⁻¹) — by Takahashi's
//! recurrence on `Lᵀ Z = L⁻¹`, over block columns from the last up:
//!
//! `Z_mj = −(Σ_i Z_mi L_ij) L_jj⁻¹` for m > j, and
//! `Z_jj = L_jj⁻ᵀ (L_jj⁻¹ − Σ_i L_ijᵀ Z_ij)`,
//!
//! with i and m over the rows of L's column j. Those rows form a clique of the
//! filled graph, so every `Z_mi` the sum needs is on the pattern and already
//! known: the work is that of the factorisation, and the memory is the factor's.

use nalgebra::Matrix3;

use crate::dopt::sparse_cholesky::SparseFactor;

/// Z on the pattern of L (in the factor's order): `diag[j] = Z_jj`, and `lower[p]`
/// is `Z_ij` at the position p where L stores `L_ij`.
#[derive(Clone, Debug)]
pub struct SelectedInverse {
    diag: Vec<Matrix3<f64>>,
    lower: Vec<Matrix3<f64>>,
    position: Vec<usize>,
}

impl SelectedInverse {
    /// The marginal covariance of (original) block b: `Ω⁻¹` restricted to it.
    pub fn marginal(&self, b: usize) -> Matrix3<f64> {
        self.diag[self.position[b]]
    }

    /// trace(Ω⁻¹), summed over blocks in the factor's order.
    pub fn trace(&self) -> f64 {
        let mut s = 0.0;
        for z in &self.diag {
            s += z[(0, 0)] + z[(1, 1)] + z[(2, 2)];
        }
        s
    }

    /// Ω⁻¹ between (original) blocks a and b if that block lies on the factor's
    /// pattern, else `None`.
    pub fn block(&self, factor: &SparseFactor, a: usize, b: usize) -> Option<Matrix3<f64>> {
        let (pa, pb) = (self.position[a], self.position[b]);
        if pa == pb {
            return Some(self.diag[pa]);
        }
        let (hi, lo, transposed) = if pa > pb {
            (pa, pb, false)
        } else {
            (pb, pa, true)
        };
        let range = factor.col_ptr[lo]..factor.col_ptr[lo + 1];
        let found = factor.rows[range.clone()].binary_search(&hi).ok()?;
        let z = self.lower[range.start + found];
        Some(if transposed { z.transpose() } else { z })
    }
}

impl SparseFactor {
    /// Ω⁻¹ on the factor's pattern, by Takahashi's recurrence.
    pub fn selected_inverse(&self) -> SelectedInverse {
        let n = self.diag.len();
        let mut diag = vec![Matrix3::zeros(); n];
        let mut lower = vec![Matrix3::zeros(); self.blocks.len()];
        // acc[m] = Σ_i Z_mi L_ij for the rows m of the current column.
        let mut acc = vec![Matrix3::<f64>::zeros(); n];
        for j in (0..n).rev() {
            let column = self.col_ptr[j]..self.col_ptr[j + 1];
            for p in column.clone() {
                let i = self.rows[p];
                acc[i] = diag[i] * self.blocks[p];
            }
            for p in column.clone() {
                let i = self.rows[p];
                let lij = self.blocks[p];
                // Row i's terms from the rows above it in this column are in
                // acc[i] already; those from the rows below it are summed here,
                // in the same order as ever, without a store per term (the
                // compiler cannot tell that acc[m] is never acc[i]).
                let mut acc_i = acc[i];
                // Rows m > i of column j are rows of column i too; walk both in step.
                let column_i = self.col_ptr[i]..self.col_ptr[i + 1];
                let (rows_i, z_i) = (&self.rows[column_i.clone()], &lower[column_i]);
                let mut q = 0;
                let after = p + 1..column.end;
                for (&m, lmj) in self.rows[after.clone()].iter().zip(&self.blocks[after]) {
                    while rows_i[q] < m {
                        q += 1;
                    }
                    let zmi = &z_i[q];
                    add_product::<false>(&mut acc[m], zmi, &lij);
                    add_product::<true>(&mut acc_i, zmi, lmj);
                }
                acc[i] = acc_i;
            }
            let inv = self.diag_inv[j];
            let mut s = Matrix3::zeros();
            for p in column {
                let z = -acc[self.rows[p]] * inv;
                lower[p] = z;
                s += self.blocks[p].transpose() * z;
            }
            diag[j] = inv.transpose() * (inv - s);
        }
        let mut position = vec![0; n];
        for (k, &b) in self.perm.iter().enumerate() {
            position[b] = k;
        }
        SelectedInverse {
            diag,
            lower,
            position,
        }
    }
}

/// `acc += a b`, or `acc += aᵀ b` when `TRANSPOSED`: the inner loop's two
/// block products, written out entry by entry and each entry rounded exactly
/// as nalgebra rounds the plain expression (the product's entry is
/// `(x₀y₀ + x₁y₁) + x₂y₂`, then added to `acc`), so the bits are the
/// expression's. On the column-major arrays, with no product held in a
/// temporary, they take 0.89 × the instructions.
#[inline(always)]
fn add_product<const TRANSPOSED: bool>(acc: &mut Matrix3<f64>, a: &Matrix3<f64>, b: &Matrix3<f64>) {
    let (a, b, acc) = (a.as_slice(), b.as_slice(), acc.as_mut_slice());
    // Entry (r, k) of a, or of aᵀ, in a's column-major array.
    let a_rk = |r: usize, k: usize| {
        if TRANSPOSED {
            a[3 * r + k]
        } else {
            a[3 * k + r]
        }
    };
    for c in 0..3 {
        let (b0, b1, b2) = (b[3 * c], b[3 * c + 1], b[3 * c + 2]);
        for r in 0..3 {
            acc[3 * c + r] += (a_rk(r, 0) * b0 + a_rk(r, 1) * b1) + a_rk(r, 2) * b2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SeededRng;

    /// A block of entries of mixed signs and magnitudes over forty binary
    /// orders, so that any other order of rounding shows in the bits.
    fn block(rng: &mut SeededRng) -> Matrix3<f64> {
        Matrix3::from_fn(|_, _| rng.range(-1.0, 1.0) * libm::exp2(rng.range(-20.0, 20.0)))
    }

    #[test]
    fn the_block_products_round_as_nalgebras_expressions() {
        let mut rng = SeededRng::new(24);
        let bits = |m: Matrix3<f64>| m.map(f64::to_bits);
        for _ in 0..20_000 {
            let (a, b, start) = (block(&mut rng), block(&mut rng), block(&mut rng));
            let (mut ours, mut plain) = (start, start);
            add_product::<false>(&mut ours, &a, &b);
            plain += a * b;
            assert_eq!(bits(ours), bits(plain));
            let (mut ours, mut plain) = (start, start);
            add_product::<true>(&mut ours, &a, &b);
            plain += a.transpose() * b;
            assert_eq!(bits(ours), bits(plain));
        }
    }
}
