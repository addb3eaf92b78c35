//! SE(2): planar rigid motions (x, y, θ), the vertices of the pose graph.
//!
//! All trigonometry goes through `libm` so that composing the same poses gives
//! the same bits on x86_64 and wasm32. Angles are kept wrapped to (−π, π].

use core::f64::consts::PI;

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

/// A planar pose: position in metres, heading in radians, wrapped to (−π, π].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Pose2 {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
}

/// Wraps an angle to (−π, π]. `remainder` is exact, so wrapping never adds
/// rounding error beyond the representation of 2π itself.
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let r = libm::remainder(a, 2.0 * PI);
    if r <= -PI {
        r + 2.0 * PI
    } else {
        r
    }
}

impl Pose2 {
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Self {
            x,
            y,
            theta: wrap_angle(theta),
        }
    }

    pub fn identity() -> Self {
        Self::new(0.0, 0.0, 0.0)
    }

    fn cos_sin(&self) -> (f64, f64) {
        (libm::cos(self.theta), libm::sin(self.theta))
    }

    /// `self ∘ other`: apply `other` in the frame of `self`.
    pub fn compose(&self, other: &Pose2) -> Pose2 {
        let (c, s) = self.cos_sin();
        Pose2::new(
            self.x + c * other.x - s * other.y,
            self.y + s * other.x + c * other.y,
            self.theta + other.theta,
        )
    }

    pub fn inverse(&self) -> Pose2 {
        let (c, s) = self.cos_sin();
        Pose2::new(
            -c * self.x - s * self.y,
            s * self.x - c * self.y,
            -self.theta,
        )
    }

    /// The relative pose `self⁻¹ ∘ other`: where `other` sits as seen from `self`.
    /// This is what an odometry or loop-closure factor measures.
    pub fn between(&self, other: &Pose2) -> Pose2 {
        self.inverse().compose(other)
    }

    /// The adjoint Ad_T, with twists ordered (vx, vy, ω): T·exp(ξ)·T⁻¹ = exp(Ad_T ξ).
    /// Its determinant is det R = 1, which is why the chapter's tree identity
    /// cannot pick up any geometry from the Jacobians.
    pub fn adjoint(&self) -> Matrix3<f64> {
        let (c, s) = self.cos_sin();
        Matrix3::new(c, -s, self.y, s, c, -self.x, 0.0, 0.0, 1.0)
    }

    /// Euclidean distance between the two positions, in metres.
    pub fn distance(&self, other: &Pose2) -> f64 {
        libm::hypot(self.x - other.x, self.y - other.y)
    }

    pub fn to_array(&self) -> [f64; 3] {
        [self.x, self.y, self.theta]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: &Pose2, b: &Pose2) -> bool {
        (a.x - b.x).abs() < 1e-12
            && (a.y - b.y).abs() < 1e-12
            && wrap_angle(a.theta - b.theta).abs() < 1e-12
    }

    #[test]
    fn wrap_angle_lands_in_half_open_interval() {
        for a in [-10.0, -PI, -3.0, 0.0, 3.0, PI, 7.0, 100.0] {
            let w = wrap_angle(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            assert!(libm::sin(w - a).abs() < 1e-12);
        }
        assert_eq!(wrap_angle(-PI), PI);
    }

    #[test]
    fn compose_with_inverse_is_identity() {
        let p = Pose2::new(1.5, -2.0, 2.7);
        assert!(close(&p.compose(&p.inverse()), &Pose2::identity()));
        assert!(close(&p.inverse().compose(&p), &Pose2::identity()));
    }

    #[test]
    fn between_recovers_the_relative_motion() {
        let a = Pose2::new(1.0, 2.0, 0.5);
        let z = Pose2::new(0.4, -0.1, -0.3);
        assert!(close(&a.between(&a.compose(&z)), &z));
    }

    #[test]
    fn adjoint_conjugates_small_motions() {
        // T·exp(ξ)·T⁻¹ ≈ exp(Ad_T ξ) to first order for a small twist ξ.
        let t = Pose2::new(0.7, -1.2, 1.1);
        let h = 1e-6;
        let xi = Pose2::new(0.3 * h, -0.5 * h, 0.8 * h);
        let lhs = t.compose(&xi).compose(&t.inverse());
        let ad = t.adjoint() * nalgebra::Vector3::new(xi.x, xi.y, xi.theta);
        assert!((lhs.x - ad[0]).abs() < 1e-11);
        assert!((lhs.y - ad[1]).abs() < 1e-11);
        assert!((lhs.theta - ad[2]).abs() < 1e-11);
        assert!((t.adjoint().determinant() - 1.0).abs() < 1e-12);
    }
}
