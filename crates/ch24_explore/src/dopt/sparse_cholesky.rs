//! Sparse Cholesky Ω = L Lᵀ over 3×3 blocks, in a fill-reducing order.
//!
//! One block per pose: the pattern, the elimination tree and the factor are
//! all over poses, and every stored block is a dense 3×3. The factor is
//! up-looking (block row k of L is a sparse triangular solve with the rows
//! above it, whose pattern is the reach of row k of Ω in the elimination tree)
//! and simplicial: no supernodes, so each step is a handful of 3×3 products in
//! a fixed order, with the same bits on every target. The symbolic pass counts
//! each column before the numeric pass fills it, so memory is exactly the
//! factor's non-zeros plus O(n) workspace, and a factor over its limit is
//! refused before any of it is allocated.

use nalgebra::Matrix3;

use crate::dopt::ordering::approximate_minimum_degree;

const NONE: usize = usize::MAX;

/// Why a sparse factorisation stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SparseFailure {
    /// A pivot that is not clearly positive, at this (original) block and component.
    Pivot { block: usize, component: usize },
    /// The factor would store more scalar entries than allowed (a lower bound: the
    /// count stops once past the limit).
    TooLarge { entries: usize },
}

/// Scalar entries stored for `n` blocks with `off_diagonal` strictly-lower blocks: nine
/// per off-diagonal block and the six of each diagonal block's lower triangle.
pub fn sparse_entries(n: usize, off_diagonal: usize) -> usize {
    9 * off_diagonal + 6 * n
}

/// The most strictly-lower blocks a factor of `n` blocks may have within `max_entries`
/// scalar entries: [`sparse_entries`] inverted.
pub fn blocks_within(n: usize, max_entries: usize) -> usize {
    max_entries.saturating_sub(6 * n) / 9
}

/// The strictly-lower pattern of a symmetric matrix in the factor's order: block
/// row k has the columns `cols[ptr[k]..ptr[k + 1]]`, all < k.
struct LowerPattern {
    ptr: Vec<usize>,
    cols: Vec<usize>,
}

impl LowerPattern {
    /// The pattern of the graph with these adjacency lists (an edge at one end or both),
    /// renumbered by `position`.
    fn of_graph(adjacency: &[Vec<usize>], position: &[usize]) -> Self {
        let mut rows: Vec<Vec<usize>> = vec![Vec::new(); adjacency.len()];
        for (u, list) in adjacency.iter().enumerate() {
            for &v in list {
                let (pu, pv) = (position[u], position[v]);
                if pv != pu {
                    rows[pu.max(pv)].push(pu.min(pv));
                }
            }
        }
        let mut ptr = Vec::with_capacity(rows.len() + 1);
        let mut cols = Vec::new();
        ptr.push(0);
        for mut row in rows {
            row.sort_unstable();
            row.dedup();
            cols.extend(row);
            ptr.push(cols.len());
        }
        Self { ptr, cols }
    }

    fn row(&self, k: usize) -> &[usize] {
        &self.cols[self.ptr[k]..self.ptr[k + 1]]
    }
}

/// The blocks of L's columns in this order, counted row by row; `Err` with the count
/// so far once it passes `max_blocks`.
fn column_counts(
    a: &LowerPattern,
    parent: &[usize],
    max_blocks: usize,
) -> Result<Vec<usize>, usize> {
    let n = parent.len();
    let mut flag = vec![NONE; n];
    let mut path = Vec::new();
    let mut pattern = Vec::new();
    let mut counts = vec![0usize; n];
    let mut total = 0usize;
    for k in 0..n {
        row_pattern(a, parent, k, &mut flag, &mut path, &mut pattern);
        total += pattern.len();
        if total > max_blocks {
            return Err(total);
        }
        for &j in &pattern {
            counts[j] += 1;
        }
    }
    Ok(counts)
}

/// The strictly-lower blocks of the factor of the graph with these adjacency lists,
/// in its approximate-minimum-degree order (no numeric work); `Err` with a lower
/// bound once past `max_blocks`.
pub fn factor_blocks(adjacency: &[Vec<usize>], max_blocks: usize) -> Result<usize, usize> {
    let perm = approximate_minimum_degree(adjacency);
    let position = positions(&perm);
    let a = LowerPattern::of_graph(adjacency, &position);
    let parent = elimination_tree(&a);
    column_counts(&a, &parent, max_blocks).map(|c| c.iter().sum())
}

/// `position[perm[k]] = k`.
fn positions(perm: &[usize]) -> Vec<usize> {
    let mut position = vec![0; perm.len()];
    for (k, &b) in perm.iter().enumerate() {
        position[b] = k;
    }
    position
}

/// The lower triangle of a block-symmetric matrix in the factor's order: for each
/// block row k, the columns j < k with their summed blocks, and the diagonal block.
struct LowerRows {
    pattern: LowerPattern,
    /// `vals[p]` is the block at `pattern.cols[p]`.
    vals: Vec<Matrix3<f64>>,
    diag: Vec<Matrix3<f64>>,
}

impl LowerRows {
    /// Sums `(row, col, block)` contributions (row ≥ col in the original order) after
    /// renumbering with `position`. Repeated positions are added in input order.
    fn assemble(n: usize, position: &[usize], blocks: &[(usize, usize, Matrix3<f64>)]) -> Self {
        let mut diag = vec![Matrix3::zeros(); n];
        let mut off: Vec<(usize, usize, Matrix3<f64>)> = Vec::with_capacity(blocks.len());
        for (r, c, b) in blocks {
            let (pr, pc) = (position[*r], position[*c]);
            if pr == pc {
                diag[pr] += b;
            } else if pr > pc {
                off.push((pr, pc, *b));
            } else {
                off.push((pc, pr, b.transpose()));
            }
        }
        // Stable: equal positions keep the input order, so the sums are reproducible.
        off.sort_by_key(|&(r, c, _)| (r, c));
        let mut ptr = vec![0; n + 1];
        let mut cols: Vec<usize> = Vec::with_capacity(off.len());
        let mut vals: Vec<Matrix3<f64>> = Vec::with_capacity(off.len());
        let mut last = (NONE, NONE);
        for (r, c, b) in off {
            if (r, c) == last {
                let v = vals.last_mut().expect("a previous block");
                *v += b;
            } else {
                cols.push(c);
                vals.push(b);
                ptr[r + 1] += 1;
                last = (r, c);
            }
        }
        for k in 0..n {
            ptr[k + 1] += ptr[k];
        }
        Self {
            pattern: LowerPattern { ptr, cols },
            vals,
            diag,
        }
    }
}

/// The factor L of P Ω Pᵀ = L Lᵀ, by block columns.
#[derive(Clone, Debug)]
pub struct SparseFactor {
    /// `perm[k]`: the original block at position k.
    pub(super) perm: Vec<usize>,
    /// Block column j holds rows `rows[col_ptr[j]..col_ptr[j + 1]]`, ascending, all > j.
    pub(super) col_ptr: Vec<usize>,
    pub(super) rows: Vec<usize>,
    pub(super) blocks: Vec<Matrix3<f64>>,
    /// L_jj (lower triangular) and its inverse.
    pub(super) diag: Vec<Matrix3<f64>>,
    pub(super) diag_inv: Vec<Matrix3<f64>>,
}

/// Elimination tree of the lower rows (Liu's algorithm with path compression).
fn elimination_tree(a: &LowerPattern) -> Vec<usize> {
    let n = a.ptr.len() - 1;
    let mut parent = vec![NONE; n];
    let mut ancestor = vec![NONE; n];
    for k in 0..n {
        for &j in a.row(k) {
            let mut i = j;
            while i != NONE && i < k {
                let next = ancestor[i];
                ancestor[i] = k;
                if next == NONE {
                    parent[i] = k;
                }
                i = next;
            }
        }
    }
    parent
}

/// The pattern of block row k of L (columns j < k), in a topological order of the
/// elimination tree, written to `out`. `flag` marks visited nodes with k.
fn row_pattern(
    a: &LowerPattern,
    parent: &[usize],
    k: usize,
    flag: &mut [usize],
    path: &mut Vec<usize>,
    out: &mut Vec<usize>,
) {
    out.clear();
    flag[k] = k;
    for &j in a.row(k) {
        path.clear();
        let mut i = j;
        while flag[i] != k {
            path.push(i);
            flag[i] = k;
            i = parent[i];
        }
        // Each path is pushed deepest-last, so reversing the whole list at the end
        // puts every node before its ancestors.
        out.extend(path.iter().rev());
    }
    out.reverse();
}

/// Dense Cholesky of a 3×3 block; `original` is the diagonal of Ω before any update,
/// for the same relative pivot test the envelope factor uses.
fn cholesky3(d: &Matrix3<f64>, original: &Matrix3<f64>) -> Result<Matrix3<f64>, usize> {
    let mut l = Matrix3::zeros();
    for i in 0..3 {
        for j in 0..i {
            let mut s = d[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = s / l[(j, j)];
        }
        let mut p = d[(i, i)];
        for k in 0..i {
            p -= l[(i, k)] * l[(i, k)];
        }
        let o = original[(i, i)];
        if !(p.is_finite() && p > o.abs() * 1e-13 && p > 0.0) {
            return Err(i);
        }
        l[(i, i)] = f64::sqrt(p);
    }
    Ok(l)
}

/// Inverse of a lower-triangular 3×3 block with a positive diagonal.
fn lower_inverse(l: &Matrix3<f64>) -> Matrix3<f64> {
    let mut inv = Matrix3::zeros();
    for j in 0..3 {
        inv[(j, j)] = 1.0 / l[(j, j)];
        for i in j + 1..3 {
            let mut s = 0.0;
            for k in j..i {
                s -= l[(i, k)] * inv[(k, j)];
            }
            inv[(i, j)] = s / l[(i, i)];
        }
    }
    inv
}

impl SparseFactor {
    /// Orders, analyses and factors the `n`-block matrix whose lower blocks are the
    /// `(row, col, block)` contributions (row ≥ col), with `max_entries` scalar
    /// entries at most in the factor.
    pub fn new(
        n: usize,
        adjacency: &[Vec<usize>],
        blocks: &[(usize, usize, Matrix3<f64>)],
        max_entries: usize,
    ) -> Result<Self, SparseFailure> {
        let perm = approximate_minimum_degree(adjacency);
        let position = positions(&perm);
        let a = LowerRows::assemble(n, &position, blocks);
        let parent = elimination_tree(&a.pattern);
        let counts = column_counts(&a.pattern, &parent, blocks_within(n, max_entries)).map_err(
            |blocks| SparseFailure::TooLarge {
                entries: sparse_entries(n, blocks),
            },
        )?;
        let mut col_ptr = vec![0; n + 1];
        for j in 0..n {
            col_ptr[j + 1] = col_ptr[j] + counts[j];
        }
        let nnz = col_ptr[n];

        // Numeric, row by row.
        let mut rows = vec![0; nnz];
        let mut values = vec![Matrix3::zeros(); nnz];
        let mut diag = vec![Matrix3::zeros(); n];
        let mut diag_inv = vec![Matrix3::zeros(); n];
        let mut next = col_ptr[..n].to_vec();
        let mut x = vec![Matrix3::zeros(); n];
        let mut flag = vec![NONE; n];
        let (mut path, mut pattern) = (Vec::new(), Vec::new());
        for k in 0..n {
            row_pattern(&a.pattern, &parent, k, &mut flag, &mut path, &mut pattern);
            for p in a.pattern.ptr[k]..a.pattern.ptr[k + 1] {
                x[a.pattern.cols[p]] = a.vals[p];
            }
            let mut d = a.diag[k];
            for &j in &pattern {
                // L_kj = x_j L_jj⁻ᵀ; then x_i -= L_kj L_ijᵀ for the rows i < k of column j.
                let lkj = x[j] * diag_inv[j].transpose();
                x[j] = Matrix3::zeros();
                let above = col_ptr[j]..next[j];
                for (&i, lij) in rows[above.clone()].iter().zip(&values[above]) {
                    x[i] -= lkj * lij.transpose();
                }
                d -= lkj * lkj.transpose();
                rows[next[j]] = k;
                values[next[j]] = lkj;
                next[j] += 1;
            }
            let l = cholesky3(&d, &a.diag[k]).map_err(|component| SparseFailure::Pivot {
                block: perm[k],
                component,
            })?;
            diag[k] = l;
            diag_inv[k] = lower_inverse(&l);
        }
        Ok(Self {
            perm,
            col_ptr,
            rows,
            blocks: values,
            diag,
            diag_inv,
        })
    }

    /// Dimension of Ω (three per block).
    pub fn dim(&self) -> usize {
        3 * self.perm.len()
    }

    /// Scalar entries stored in L: the memory of the factor.
    pub fn entries(&self) -> usize {
        sparse_entries(self.perm.len(), self.rows.len())
    }

    /// Strictly-lower blocks of L.
    pub fn off_diagonal_blocks(&self) -> usize {
        self.rows.len()
    }

    /// log det Ω = 2 Σ ln L_kk, in nats (P is a permutation: det P Ω Pᵀ = det Ω).
    pub fn log_det(&self) -> f64 {
        let mut s = 0.0;
        for l in &self.diag {
            for i in 0..3 {
                s += libm::log(l[(i, i)]);
            }
        }
        2.0 * s
    }

    /// Solves Ω x = b in place (b in the original block order).
    pub fn solve(&self, b: &mut [f64]) {
        let n = self.perm.len();
        let mut y: Vec<nalgebra::Vector3<f64>> = self
            .perm
            .iter()
            .map(|&o| nalgebra::Vector3::new(b[3 * o], b[3 * o + 1], b[3 * o + 2]))
            .collect();
        for j in 0..n {
            let yj = self.diag_inv[j] * y[j];
            y[j] = yj;
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                y[self.rows[p]] -= self.blocks[p] * yj;
            }
        }
        for j in (0..n).rev() {
            let mut s = y[j];
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                s -= self.blocks[p].transpose() * y[self.rows[p]];
            }
            y[j] = self.diag_inv[j].transpose() * s;
        }
        for (k, &o) in self.perm.iter().enumerate() {
            b[3 * o..3 * o + 3].copy_from_slice(y[k].as_slice());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_3x3_block_factor_reproduces_its_block_and_inverts_its_triangle() {
        let a = Matrix3::new(4.0, 2.0, 0.4, 2.0, 5.0, 1.0, 0.4, 1.0, 3.0);
        let l = cholesky3(&a, &a).unwrap();
        assert!((l * l.transpose() - a).abs().max() < 1e-14);
        assert!((l * lower_inverse(&l) - Matrix3::identity()).abs().max() < 1e-15);
        let singular = Matrix3::new(1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0);
        assert_eq!(cholesky3(&singular, &singular), Err(1));
    }
}
