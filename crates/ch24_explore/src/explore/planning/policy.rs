//! The three exploration policies and the lawnmower's script.
//!
//! * `Lawnmower` — a boustrophedon sweep of the apartment's bounding box,
//!   written before the robot sees anything. The script never reads the map;
//!   only its *execution* does, because a robot cannot drive through a wall.
//!   The script and its execution rule live in `lawnmower`.
//! * `Nearest` — Yamauchi's explorer: the utility with `w_I = 0`, so the
//!   cheapest frontier wins, including the one under the wheels.
//! * `Utility` — `U = w_I·I + w_G·Δ − w_C·C` with `w_I = 1`.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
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
}
