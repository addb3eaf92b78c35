//! How the robot knows where it is: ideally, or by SLAM with odometry drift.
//!
//! * `Ideal` — the robot's belief about its pose is its true pose. The
//!   chapter's ablation table, the stopping curve and the fidelity figures are
//!   all measured this way, and it is the default.
//! * `Slam` — the robot drives by dead reckoning. Its true pose follows each
//!   commanded motion with seeded odometry noise; scans are painted into the
//!   map at the *estimated* pose, so drift smears the walls; a pose graph under
//!   the map is optimized whenever a loop closure is found, and the map is
//!   rebuilt from the optimized poses (see [`crate::explore::Slam`]).
//!
//! The ranges of `w_G` and the back-end's parameters live here, once.

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::dopt::Sigmas;

/// Whether the explorer localizes ideally or keeps a pose graph.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub enum Localization {
    #[default]
    Ideal,
    Slam,
}

impl Localization {
    pub const ALL: [Localization; 2] = [Localization::Ideal, Localization::Slam];

    pub fn as_str(&self) -> &'static str {
        match self {
            Localization::Ideal => "ideal",
            Localization::Slam => "slam",
        }
    }

    /// Parses `ideal` or `slam`.
    pub fn parse(s: &str) -> Result<Self, String> {
        match s.trim() {
            "ideal" => Ok(Localization::Ideal),
            "slam" => Ok(Localization::Slam),
            other => Err(format!(
                "unknown localization {other:?}: expected ideal or slam"
            )),
        }
    }
}

impl fmt::Display for Localization {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The least `w_G` a SLAM run accepts, per nat of graph information per degree of freedom.
pub const W_G_MIN: f64 = 0.0;
/// The most `w_G` a SLAM run accepts.
pub const W_G_MAX: f64 = 2000.0;
/// The `w_G` a SLAM run uses unless told otherwise (`docs/frontier-chaser.md` says what it buys).
pub const W_G_DEFAULT: f64 = 300.0;
/// The `w_G` slider's step.
pub const W_G_STEP: f64 = 50.0;

/// Odometry noise: standard deviations that grow with each commanded motion.
///
/// A motion of `d` metres that turns by `Δθ` radians is executed with
/// independent Gaussian errors of standard deviation `sigma_xy_per_m · d` along
/// each axis of the robot's frame and `sigma_theta_per_m · d +
/// sigma_theta_per_rad · |Δθ|` in heading.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct OdometryNoise {
    /// Metres of position error per metre driven.
    pub sigma_xy_per_m: f64,
    /// Radians of heading error per metre driven.
    pub sigma_theta_per_m: f64,
    /// Radians of heading error per radian turned.
    pub sigma_theta_per_rad: f64,
}

impl Default for OdometryNoise {
    fn default() -> Self {
        Self {
            sigma_xy_per_m: 0.03,
            sigma_theta_per_m: 0.01,
            sigma_theta_per_rad: 0.01,
        }
    }
}

impl OdometryNoise {
    /// The standard deviations `[x, y, θ]` of one motion of `d` metres turning `turn` radians.
    pub fn sigmas(&self, d: f64, turn: f64) -> [f64; 3] {
        let xy = self.sigma_xy_per_m * d;
        [
            xy,
            xy,
            self.sigma_theta_per_m * d + self.sigma_theta_per_rad * turn.abs(),
        ]
    }
}

/// The pose-graph back-end of a `slam` run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SlamParams {
    pub odometry: OdometryNoise,
    /// A new pose-graph node (a keyframe) once the robot has driven this far
    /// since the last one, metres; and at the end of every path.
    pub keyframe_m: f64,
    /// The simulated scan matcher looks for old nodes within this distance of
    /// a new node's estimate, metres.
    pub closure_radius_m: f64,
    /// …and accepts the one whose scan shares the largest fraction of hit
    /// cells with the new scan (within one cell), if that fraction is at least this.
    pub closure_overlap: f64,
    /// Nodes this recent are the robot's own tail, not a loop.
    pub closure_gap: usize,
    /// A node this soon after the last closure's does not look for another.
    pub closure_every: usize,
    /// Noise of a loop-closure measurement: the true relative pose perturbed by
    /// these standard deviations (metres, metres, radians); its factor's Ω.
    pub closure_sigmas: Sigmas,
}

impl Default for SlamParams {
    fn default() -> Self {
        Self {
            odometry: OdometryNoise::default(),
            keyframe_m: 0.45,
            closure_radius_m: 1.0,
            closure_overlap: 0.5,
            closure_gap: 12,
            closure_every: 4,
            closure_sigmas: Sigmas::new(0.05, 0.05, 0.02),
        }
    }
}

impl SlamParams {
    pub fn validate(&self) -> Result<(), String> {
        let o = &self.odometry;
        for (name, v) in [
            ("sigma_xy_per_m", o.sigma_xy_per_m),
            ("sigma_theta_per_m", o.sigma_theta_per_m),
        ] {
            if !(v.is_finite() && v > 0.0 && v <= 1.0) {
                return Err(format!("odometry {name} must be in (0, 1] (got {v})"));
            }
        }
        let v = o.sigma_theta_per_rad;
        if !(v.is_finite() && (0.0..=1.0).contains(&v)) {
            return Err(format!(
                "odometry sigma_theta_per_rad must be in [0, 1] (got {v})"
            ));
        }
        if !(self.keyframe_m.is_finite() && self.keyframe_m >= 0.1 && self.keyframe_m <= 5.0) {
            return Err(format!(
                "keyframe spacing must be in [0.1, 5] metres (got {})",
                self.keyframe_m
            ));
        }
        if !(self.closure_radius_m.is_finite() && self.closure_radius_m > 0.0) {
            return Err(format!(
                "loop-closure radius must be positive metres (got {})",
                self.closure_radius_m
            ));
        }
        if !(self.closure_overlap.is_finite() && self.closure_overlap > 0.0)
            || self.closure_overlap > 1.0
        {
            return Err(format!(
                "loop-closure overlap must be in (0, 1] (got {})",
                self.closure_overlap
            ));
        }
        if self.closure_gap == 0 || self.closure_every == 0 {
            return Err("the loop-closure gap and spacing must be at least one node".into());
        }
        self.closure_sigmas
            .information()
            .map(|_| ())
            .map_err(|e| format!("loop-closure noise: {e}"))
    }
}

/// Checks `w_G` for a run localized as `localization`.
pub fn validate_w_g(localization: Localization, w_g: f64) -> Result<(), String> {
    match localization {
        Localization::Ideal if w_g != 0.0 => Err(format!(
            "w_G must be 0 with ideal localization: the explorer keeps no pose graph to weigh (got {w_g})"
        )),
        Localization::Slam if !(w_g.is_finite() && (W_G_MIN..=W_G_MAX).contains(&w_g)) => Err(
            format!("w_G must be a number in [{W_G_MIN}, {W_G_MAX}] (got {w_g})"),
        ),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_accepts_both_names_and_refuses_others() {
        for l in Localization::ALL {
            assert_eq!(Localization::parse(l.as_str()), Ok(l));
        }
        assert!(Localization::parse("gps").unwrap_err().contains("gps"));
        assert_eq!(Localization::default(), Localization::Ideal);
    }

    #[test]
    fn w_g_is_zero_without_a_graph_and_bounded_with_one() {
        assert!(validate_w_g(Localization::Ideal, 0.0).is_ok());
        assert!(validate_w_g(Localization::Ideal, 1.0)
            .unwrap_err()
            .contains("w_G must be 0"));
        for w in [0.0, W_G_DEFAULT, W_G_MAX] {
            assert!(validate_w_g(Localization::Slam, w).is_ok());
        }
        for w in [-1.0, W_G_MAX + 1.0, f64::NAN, f64::INFINITY] {
            assert!(validate_w_g(Localization::Slam, w).is_err(), "{w}");
        }
    }

    #[test]
    fn default_params_are_valid_and_bad_ones_are_named() {
        assert!(SlamParams::default().validate().is_ok());
        let mut p = SlamParams::default();
        p.odometry.sigma_xy_per_m = 0.0;
        assert!(p.validate().unwrap_err().contains("sigma_xy_per_m"));
        let p = SlamParams {
            keyframe_m: f64::NAN,
            ..SlamParams::default()
        };
        assert!(p.validate().unwrap_err().contains("keyframe"));
        let p = SlamParams {
            closure_overlap: 1.5,
            ..SlamParams::default()
        };
        assert!(p.validate().unwrap_err().contains("overlap"));
    }

    #[test]
    fn odometry_sigmas_grow_with_distance_and_turn() {
        let n = OdometryNoise::default();
        let [x, y, t] = n.sigmas(0.15, 0.0);
        assert_eq!(x, y);
        assert!(x > 0.0 && t > 0.0);
        let [x2, _, t2] = n.sigmas(0.3, -1.0);
        assert!(x2 > x && t2 > t);
    }
}
