//! A discrete (histogram) belief over the corridor's cells, and the two halves
//! of the Bayes filter that act on it.
//!
//! Prediction is a convolution with the motion model: shift by the commanded
//! displacement, then spread by the slip kernel. Correction multiplies by a
//! measurement likelihood and renormalises. Entropy is in bits.

use serde::Serialize;

/// Where a commanded move of `shift` cells really ends: `shift + offset` with
/// probability `taps[offset + half]`, for offsets `-half..=half`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MotionKernel {
    pub taps: Vec<f64>,
}

impl MotionKernel {
    /// The robot does not move at all: hold-and-scan adds no uncertainty.
    pub fn exact() -> Self {
        Self { taps: vec![1.0] }
    }

    /// Slips one cell back or forward with probability `slip` each.
    pub fn slip(slip: f64) -> Self {
        Self {
            taps: vec![slip, 1.0 - 2.0 * slip, slip],
        }
    }

    pub fn half_width(&self) -> i64 {
        (self.taps.len() / 2) as i64
    }

    /// Offset (in cells) for a uniform draw `u` in [0, 1): inverse CDF over the taps.
    pub fn offset_for(&self, u: f64) -> i64 {
        let mut acc = 0.0;
        for (k, &p) in self.taps.iter().enumerate() {
            acc += p;
            if u < acc {
                return k as i64 - self.half_width();
            }
        }
        // Only roundoff in the taps' sum gets here: take the last non-zero tap.
        let last = self.taps.iter().rposition(|&p| p > 0.0).unwrap_or(0);
        last as i64 - self.half_width()
    }
}

/// A normalised probability vector over cells.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Belief {
    p: Vec<f64>,
}

impl Belief {
    /// Equal mass on each listed cell (repeats count twice), none elsewhere.
    /// `None` when there are no cells or one lies outside `n`.
    pub fn over_cells(n: usize, cells: &[usize]) -> Option<Self> {
        if cells.is_empty() || cells.iter().any(|&c| c >= n) {
            return None;
        }
        let mut p = vec![0.0; n];
        let w = 1.0 / cells.len() as f64;
        for &c in cells {
            p[c] += w;
        }
        Some(Self { p })
    }

    /// Normalises arbitrary non-negative weights; `None` if they sum to zero or
    /// contain a negative or non-finite value.
    pub fn from_weights(weights: Vec<f64>) -> Option<Self> {
        if weights.iter().any(|w| !(w.is_finite() && *w >= 0.0)) {
            return None;
        }
        let total: f64 = weights.iter().sum();
        if !(total > 0.0 && total.is_finite()) {
            return None;
        }
        Some(Self {
            p: weights.into_iter().map(|w| w / total).collect(),
        })
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.p
    }

    pub fn len(&self) -> usize {
        self.p.len()
    }

    pub fn is_empty(&self) -> bool {
        self.p.is_empty()
    }

    pub fn entropy_bits(&self) -> f64 {
        entropy_bits(&self.p)
    }

    /// The most probable cell; ties go to the lowest index, so a perfectly
    /// symmetric belief still names one hypothesis, the same one on every target.
    pub fn map_cell(&self) -> usize {
        let mut best = 0;
        for (i, &v) in self.p.iter().enumerate() {
            if v > self.p[best] {
                best = i;
            }
        }
        best
    }

    /// The predicted belief after commanding a move of `shift` cells:
    /// `bel_bar(x) = Σ_x' p(x | x', shift) bel(x')`. Mass that would leave the
    /// corridor piles up at the end cell, as the robot stops at the end wall.
    pub fn predict(&self, shift: i64, kernel: &MotionKernel) -> Belief {
        let n = self.p.len();
        let last = n as i64 - 1;
        let half = kernel.half_width();
        let mut out = vec![0.0; n];
        for (from, &mass) in self.p.iter().enumerate() {
            if mass == 0.0 {
                continue;
            }
            for (k, &tap) in kernel.taps.iter().enumerate() {
                let to = (from as i64 + shift + k as i64 - half).clamp(0, last) as usize;
                out[to] += tap * mass;
            }
        }
        Belief { p: out }
    }

    /// The corrected belief `η · likelihood(x) · bel(x)` and the evidence
    /// `Σ_x likelihood(x) bel(x)`. `None` when the evidence is zero (a reading
    /// the belief says cannot happen), so callers decide what that means.
    pub fn correct(&self, likelihood: impl Fn(usize) -> f64) -> Option<(Belief, f64)> {
        let mut out: Vec<f64> = self
            .p
            .iter()
            .enumerate()
            .map(|(i, &b)| likelihood(i) * b)
            .collect();
        let evidence: f64 = out.iter().sum();
        if evidence.is_nan() || evidence <= 0.0 {
            return None;
        }
        for v in &mut out {
            *v /= evidence;
        }
        Some((Belief { p: out }, evidence))
    }
}

/// `H(p) = −Σ p log2 p`, in bits, with `0 · log 0 = 0`.
pub fn entropy_bits(p: &[f64]) -> f64 {
    let h: f64 = p
        .iter()
        .filter(|&&v| v > 0.0)
        .map(|&v| -v * libm::log2(v))
        .sum();
    // A point mass gives -0.0 (one term −1·log2 1); report it as 0.
    h + 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_equal_hypotheses_hold_one_bit() {
        let b = Belief::over_cells(10, &[2, 7]).unwrap();
        assert_eq!(b.entropy_bits(), 1.0);
    }

    #[test]
    fn point_mass_has_zero_entropy() {
        let b = Belief::over_cells(4, &[1]).unwrap();
        assert_eq!(b.entropy_bits().to_bits(), 0.0f64.to_bits());
    }

    #[test]
    fn prediction_shifts_and_spreads_but_keeps_mass() {
        let b = Belief::over_cells(20, &[5]).unwrap();
        let p = b.predict(4, &MotionKernel::slip(0.25));
        assert_eq!(&p.as_slice()[8..11], &[0.25, 0.5, 0.25]);
        assert!((p.as_slice().iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert!(p.entropy_bits() >= b.entropy_bits());
    }

    #[test]
    fn prediction_piles_mass_at_the_end_wall() {
        let b = Belief::over_cells(5, &[3]).unwrap();
        let p = b.predict(10, &MotionKernel::slip(0.25));
        assert_eq!(p.as_slice()[4], 1.0);
    }

    #[test]
    fn correction_reweights_by_the_likelihood() {
        let b = Belief::over_cells(4, &[0, 3]).unwrap();
        let (post, evidence) = b.correct(|i| if i == 0 { 0.9 } else { 0.1 }).unwrap();
        assert!((evidence - 0.5).abs() < 1e-15);
        assert!((post.as_slice()[0] - 0.9).abs() < 1e-15);
    }

    #[test]
    fn impossible_reading_is_reported_not_divided_by() {
        let b = Belief::over_cells(4, &[0]).unwrap();
        assert!(b.correct(|_| 0.0).is_none());
    }

    #[test]
    fn map_ties_go_to_the_lowest_cell() {
        let b = Belief::over_cells(10, &[7, 2]).unwrap();
        assert_eq!(b.map_cell(), 2);
    }

    #[test]
    fn kernel_draws_follow_the_taps() {
        let k = MotionKernel::slip(0.25);
        assert_eq!(k.offset_for(0.1), -1);
        assert_eq!(k.offset_for(0.5), 0);
        assert_eq!(k.offset_for(0.9), 1);
        // A draw is in [0, 1): one at a tap's upper edge belongs to the next tap.
        assert_eq!(k.offset_for(0.25), 0);
        assert_eq!(k.offset_for(0.0), -1);
    }

    #[test]
    fn taps_that_sum_short_of_one_give_the_last_tap_that_can_happen() {
        // Roundoff can leave the taps' sum a hair under 1; a draw above it
        // takes the last non-zero tap, never one of probability 0.
        let k = MotionKernel {
            taps: vec![0.2, 0.3, 0.0],
        };
        assert_eq!(k.offset_for(0.99), 0);
        let k = MotionKernel {
            taps: vec![0.5, 0.0, 0.4, 0.0, 0.0],
        };
        assert_eq!(k.offset_for(0.95), 0);
        assert_eq!(k.offset_for(0.6), 0);
        assert_eq!(k.offset_for(0.3), -2);
    }

    #[test]
    fn a_belief_over_cells_needs_cells_inside_the_corridor() {
        assert_eq!(Belief::over_cells(5, &[]), None);
        assert_eq!(Belief::over_cells(5, &[1, 5]), None);
        assert_eq!(Belief::over_cells(5, &[7]), None);
        let b = Belief::over_cells(5, &[1, 1, 4]).unwrap();
        assert_eq!((b.len(), b.is_empty()), (5, false));
        assert_eq!(b.as_slice()[1], 2.0 / 3.0);
    }

    #[test]
    fn weights_are_refused_unless_finite_non_negative_and_not_all_zero() {
        for bad in [
            vec![-0.5, 1.0],
            vec![f64::NAN, 1.0],
            vec![f64::INFINITY, 1.0],
            vec![0.0, 0.0],
            vec![f64::MAX, f64::MAX],
            vec![],
        ] {
            assert_eq!(Belief::from_weights(bad.clone()), None, "{bad:?}");
        }
        let b = Belief::from_weights(vec![1.0, 3.0]).unwrap();
        assert_eq!(b.as_slice(), &[0.25, 0.75]);
    }
}
