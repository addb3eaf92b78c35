//! The three exploration policies and the lawnmower's script.
//!
//! * `Lawnmower` — a boustrophedon sweep of the apartment's bounding box,
//!   written before the robot sees anything. The script never reads the map;
//!   only its *execution* does, because a robot cannot drive through a wall.
//!   Execution rule (see `explorer`): head for the next waypoint in a
//!   straight line while the next cell on that line is mapped free; if that
//!   cell is still unknown, hold and rescan facing the lane (at most
//!   `max_stall` scans); if it is a wall (or the hold ran out), plan through
//!   the known-free map to the reachable cell nearest the waypoint and drive
//!   there; if no reachable cell is strictly nearer than where the robot
//!   stands, give the waypoint up and take the next one.
//!   Distance to the waypoint strictly falls on every leg, so each waypoint
//!   is finished or skipped in finitely many steps.
//! * `Nearest` — Yamauchi's explorer: the utility with `w_I = 0`, so the
//!   cheapest frontier wins, including the one under the wheels.
//! * `Utility` — `U = w_I·I + w_G·Δ − w_C·C` with `w_I = 1`.

use std::fmt;
use std::str::FromStr;

use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Policy {
    Lawnmower,
    Nearest,
    Utility,
}

impl Policy {
    pub const ALL: [Policy; 3] = [Policy::Lawnmower, Policy::Nearest, Policy::Utility];

    pub fn as_str(&self) -> &'static str {
        match self {
            Policy::Lawnmower => "lawnmower",
            Policy::Nearest => "nearest",
            Policy::Utility => "utility",
        }
    }

    /// Parses `lawnmower`, `nearest` or `utility`.
    pub fn parse(s: &str) -> Result<Self, String> {
        match s.trim() {
            "lawnmower" => Ok(Policy::Lawnmower),
            "nearest" => Ok(Policy::Nearest),
            "utility" => Ok(Policy::Utility),
            other => Err(format!(
                "unknown policy {other:?}: expected lawnmower, nearest or utility"
            )),
        }
    }

    /// The information weight the policy uses.
    pub fn w_i(&self) -> f64 {
        match self {
            Policy::Nearest => 0.0,
            _ => 1.0,
        }
    }
}

impl FromStr for Policy {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Policy::parse(s)
    }
}

impl fmt::Display for Policy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The lawnmower's waypoints: horizontal lanes `spacing` rows apart across
/// the bounding box `[x0, x1] × [y0, y1]` (cells), alternating direction,
/// starting at the top-left corner.
pub fn boustrophedon(
    x0: usize,
    y0: usize,
    x1: usize,
    y1: usize,
    spacing: usize,
) -> Vec<(usize, usize)> {
    let spacing = spacing.max(1);
    let mut out = Vec::new();
    let mut y = y0;
    let mut left_to_right = true;
    while y <= y1 {
        if left_to_right {
            out.push((x0, y));
            out.push((x1, y));
        } else {
            out.push((x1, y));
            out.push((x0, y));
        }
        left_to_right = !left_to_right;
        y += spacing;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_accepts_the_three_names_and_refuses_others() {
        for p in Policy::ALL {
            assert_eq!(Policy::parse(p.as_str()), Ok(p));
        }
        let e = Policy::parse("random").unwrap_err();
        assert!(e.contains("random"));
        assert_eq!(Policy::Nearest.w_i(), 0.0);
    }

    #[test]
    fn boustrophedon_alternates_lanes() {
        let w = boustrophedon(3, 3, 76, 56, 8);
        assert_eq!(&w[..4], &[(3, 3), (76, 3), (76, 11), (3, 11)]);
        assert_eq!(w.len(), 14);
    }
}
