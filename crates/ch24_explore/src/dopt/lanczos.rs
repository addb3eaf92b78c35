//! λ_min(Ω) by Lanczos on Ω⁻¹ (shift-invert with shift zero), each step one solve
//! with the sparse factor.
//!
//! The largest eigenvalue θ of Ω⁻¹ is 1/λ_min(Ω), and Lanczos finds the extreme
//! eigenvalues first. The start vector is fixed (a spread of `sin` values), the
//! basis is reorthogonalised in full (twice, Gram–Schmidt in a fixed order), so
//! the run is the same on every target. It stops when the Ritz residual
//! `β_m |s_m|` — a bound on the distance from θ to an eigenvalue of Ω⁻¹ — is at
//! most `LANCZOS_TOLERANCE · θ`, so λ_min is then known to that relative accuracy.

use nalgebra::{DMatrix, SymmetricEigen};

use crate::dopt::envelope::dot;

/// Relative bound on the Ritz residual at which Lanczos stops.
pub const LANCZOS_TOLERANCE: f64 = 1e-12;

/// Most Lanczos steps (the basis holds this many vectors of dim Ω).
pub const LANCZOS_MAX_STEPS: usize = 300;
/// The most `f64`s the Lanczos basis may hold (128 MB): a graph with more
/// unknowns runs fewer steps, so memory stays bounded in the page.
pub const LANCZOS_MAX_BASIS_ENTRIES: usize = 1 << 24;

/// The result of a Lanczos run: the estimate of λ_min, the steps taken and
/// whether the residual met the tolerance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmallestEigenvalue {
    pub lambda: f64,
    pub steps: usize,
    pub converged: bool,
}

/// Ritz value of the largest eigenvalue of the m×m tridiagonal (alpha, beta) and the
/// last component of its eigenvector.
fn largest_ritz(alpha: &[f64], beta: &[f64]) -> (f64, f64) {
    let m = alpha.len();
    let t = DMatrix::from_fn(m, m, |i, j| {
        if i == j {
            alpha[i]
        } else if i + 1 == j {
            beta[i]
        } else if j + 1 == i {
            beta[j]
        } else {
            0.0
        }
    });
    let eig = SymmetricEigen::new(t);
    let mut best = 0;
    for k in 1..m {
        if eig.eigenvalues[k] > eig.eigenvalues[best] {
            best = k;
        }
    }
    (eig.eigenvalues[best], eig.eigenvectors[(m - 1, best)])
}

/// λ_min of the n×n SPD matrix whose inverse `solve` applies in place.
pub fn smallest_eigenvalue(n: usize, mut solve: impl FnMut(&mut [f64])) -> SmallestEigenvalue {
    let mut v: Vec<f64> = (0..n)
        .map(|i| libm::sin((i * 7919 + 1) as f64) + 1e-3)
        .collect();
    let norm = f64::sqrt(dot(&v, &v));
    v.iter_mut().for_each(|x| *x /= norm);
    let mut basis: Vec<Vec<f64>> = Vec::new();
    let (mut alpha, mut beta) = (Vec::new(), Vec::new());
    let mut theta = 0.0;
    let steps = LANCZOS_MAX_STEPS
        .min(n)
        .min((LANCZOS_MAX_BASIS_ENTRIES / n.max(1)).max(2));
    for m in 0..steps {
        let mut w = v.clone();
        solve(&mut w);
        let a = dot(&v, &w);
        basis.push(v);
        alpha.push(a);
        for _ in 0..2 {
            for q in &basis {
                let c = dot(q, &w);
                w.iter_mut().zip(q).for_each(|(x, y)| *x -= c * y);
            }
        }
        let b = f64::sqrt(dot(&w, &w));
        let (t, s_last) = largest_ritz(&alpha, &beta);
        theta = t;
        let residual = b * s_last.abs();
        if residual <= LANCZOS_TOLERANCE * theta || m + 1 == n {
            return SmallestEigenvalue {
                lambda: 1.0 / theta,
                steps: m + 1,
                converged: true,
            };
        }
        beta.push(b);
        v = w.iter().map(|x| x / b).collect();
    }
    SmallestEigenvalue {
        lambda: 1.0 / theta,
        steps,
        converged: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dopt::{random_tree, sparse_information_factor, FactorKind, Pose2, Sigmas};
    use crate::rng::SeededRng;

    #[test]
    fn lanczos_with_the_sparse_factor_finds_the_dense_smallest_eigenvalue() {
        for (seed, free, extra) in [(1, 30, 10), (7, 80, 40), (2026, 150, 5)] {
            let mut rng = SeededRng::new(seed);
            let omega = Sigmas::new(0.05, 0.07, 0.03).information().unwrap();
            let mut g = random_tree(free, &omega, &mut rng).unwrap();
            for _ in 0..extra {
                let i = rng.below(free as u64) as usize;
                let j = i + 1 + rng.below((free - i) as u64) as usize;
                let z = Pose2::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), 0.3);
                g.add_factor(i, j, z, omega, FactorKind::LoopClosure)
                    .unwrap();
            }
            let factor = sparse_information_factor(&g).unwrap();
            let got = smallest_eigenvalue(factor.dim(), |b| factor.solve(b));
            let dense = SymmetricEigen::new(g.information_dense().unwrap())
                .eigenvalues
                .min();
            assert!(got.converged, "seed {seed}: {} steps", got.steps);
            assert!(
                (got.lambda - dense).abs() <= 1e-10 * dense,
                "seed {seed}: {} vs {dense}",
                got.lambda
            );
        }
    }

    #[test]
    fn a_diagonal_matrix_gives_its_smallest_entry_in_at_most_n_steps() {
        let d = [4.0, 0.5, 9.0, 2.0, 0.5000001];
        let got = smallest_eigenvalue(d.len(), |b| {
            for (x, di) in b.iter_mut().zip(&d) {
                *x /= di;
            }
        });
        assert!(got.converged && got.steps <= d.len());
        assert!((got.lambda - 0.5).abs() <= 1e-12, "{}", got.lambda);
    }
}
