//! The failure modes and remedies one Frontier Chaser run is given, and how it
//! localizes, as one value: what the widget's panels, its attributes, the live
//! table and the golden entries all pass to the core.
//!
//! The failure modes change the world or the planner (windows, inflation);
//! the remedies change the explorer (blacklist, `d_min`, hysteresis,
//! centroid splitting); `localization` and `w_G` choose ideal localization or
//! SLAM with the graph term (`w_G` prices the utility policy's `Δ`; nearest
//! frontier is `w_I = w_G = 0` by definition). [`Robustness::default`] is the
//! chapter's run: no window, one cell of inflation, every remedy off, ideal
//! localization, the chapter's sensor.
//!
//! The sensor (range, field of view, beam count) is the simulated range
//! finder's and the planner's model's alike: a 90° LiDAR is a failure mode of
//! its own (frontiers behind the robot are seen only when it turns). The
//! planner keeps its coarser beam count unless the sensor has fewer beams.

use serde::{Deserialize, Serialize};

use crate::explore::{validate_w_g, BlacklistRule, Config, Localization, Policy, World};
use crate::explore::{
    SENSOR_BEAMS_MAX, SENSOR_BEAMS_MIN, SENSOR_FOV_DEG_DEFAULT, SENSOR_FOV_DEG_MAX,
    SENSOR_FOV_DEG_MIN, SENSOR_RANGE_MAX, SENSOR_RANGE_MIN,
};

/// The most obstacle inflation accepted, cells: at 4 (0.6 m) every doorway
/// of the apartment is closed, so more shows nothing new.
pub const INFLATION_MAX: usize = 4;
/// The largest region size centroid splitting takes, cells.
pub const SPLIT_CELLS_MAX: usize = 60;

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
#[serde(default, deny_unknown_fields)]
pub struct Robustness {
    /// The apartment with its two windows (glass returns no echo).
    pub windows: bool,
    /// Obstacle inflation of the navigation field, cells (the chapter's 1;
    /// 3 closes the 0.9 m doorways).
    pub inflation: usize,
    /// The blacklist of targets that fail to grow the map, with
    /// [`BlacklistRule::default`].
    pub blacklist: bool,
    /// Minimum target distance, metres of path (0 = off).
    pub d_min_m: f64,
    /// Hysteresis margin, bits (0 = off).
    pub hysteresis_bits: f64,
    /// Centroid splitting: regions over this many cells are split (0 = off).
    pub split_cells: usize,
    /// Ideal localization, or SLAM with odometry drift and a pose graph.
    pub localization: Localization,
    /// The graph term's weight for a SLAM run of the utility policy (kept,
    /// and unused, with ideal localization, so a toggle does not lose it).
    pub w_g: f64,
    /// The sensor's range, metres.
    pub range_m: f64,
    /// The sensor's field of view, degrees, centred on the heading.
    pub fov_deg: f64,
    /// The sensor's beam count, spread evenly over the field of view.
    pub beams: usize,
}

impl Default for Robustness {
    fn default() -> Self {
        let chapter = Config::new(Policy::Utility);
        Self {
            windows: false,
            inflation: chapter.inflation,
            blacklist: chapter.blacklist.is_some(),
            d_min_m: chapter.d_min_m,
            hysteresis_bits: chapter.hysteresis_bits,
            split_cells: chapter.split_cells,
            localization: chapter.localization,
            w_g: crate::explore::W_G_DEFAULT,
            range_m: chapter.sensor.max_range,
            fov_deg: SENSOR_FOV_DEG_DEFAULT,
            beams: chapter.sensor.n_beams,
        }
    }
}

impl Robustness {
    /// The field names, as an options object from JavaScript spells them.
    pub const FIELDS: [&'static str; 11] = [
        "windows",
        "inflation",
        "blacklist",
        "d_min_m",
        "hysteresis_bits",
        "split_cells",
        "localization",
        "w_g",
        "range_m",
        "fov_deg",
        "beams",
    ];
    /// The fields that are whole numbers.
    pub const WHOLE_FIELDS: [&'static str; 3] = ["inflation", "split_cells", "beams"];

    /// The world these settings explore.
    pub fn world(&self) -> World {
        if self.windows {
            World::apartment_with_windows()
        } else {
            World::apartment()
        }
    }

    /// `config` with these settings applied (the rest untouched).
    pub fn configure(&self, mut config: Config) -> Config {
        config.inflation = self.inflation;
        config.blacklist = self.blacklist.then(BlacklistRule::default);
        config.d_min_m = self.d_min_m;
        config.hysteresis_bits = self.hysteresis_bits;
        config.split_cells = self.split_cells;
        config.localization = self.localization;
        let priced = config.policy == Policy::Utility && self.localization == Localization::Slam;
        config.weights.w_g = if priced { self.w_g } else { 0.0 };
        config.sensor.max_range = self.range_m;
        config.sensor.fov = self.fov_deg.to_radians();
        config.sensor.n_beams = self.beams;
        config.planner.max_range = self.range_m;
        config.planner.fov = config.sensor.fov;
        config.planner.n_beams = config.planner.n_beams.min(self.beams);
        config
    }

    /// The run's configuration for `policy` at `w_c`, checked.
    pub fn config(&self, policy: Policy, w_c: f64) -> Result<Config, String> {
        self.validate()?;
        let config = self.configure(Config::new(policy).with_w_c(w_c));
        config.validate()?;
        Ok(config)
    }

    /// Refuses what [`Config::validate`] does not cover: inflation and split
    /// sizes, the sensor's range, field of view and beams (`d_min` and the
    /// hysteresis are checked by [`Self::config`]).
    pub fn validate(&self) -> Result<(), String> {
        let range = (SENSOR_RANGE_MIN, SENSOR_RANGE_MAX);
        let fov = (SENSOR_FOV_DEG_MIN, SENSOR_FOV_DEG_MAX);
        let beams = (SENSOR_BEAMS_MIN, SENSOR_BEAMS_MAX);
        sensor_within("range", "", " m", self.range_m, range)?;
        sensor_within("field of view", "", " degrees", self.fov_deg, fov)?;
        sensor_within("beams", "a whole number ", "", self.beams, beams)?;
        if self.inflation > INFLATION_MAX {
            return Err(format!(
                "inflation must be a whole number of cells in [0, {INFLATION_MAX}] (got {})",
                self.inflation
            ));
        }
        if self.split_cells > SPLIT_CELLS_MAX {
            return Err(format!(
                "centroid splitting takes regions of 0 (off) to {SPLIT_CELLS_MAX} cells (got {})",
                self.split_cells
            ));
        }
        validate_w_g(Localization::Slam, self.w_g)
    }

    /// The settings that differ from the chapter's, as `key=value` parts of a
    /// golden entry's name (`window=on/blacklist=on`); empty for the default.
    pub fn describe(&self) -> Vec<String> {
        let d = Self::default();
        let on = |b: bool| if b { "on" } else { "off" };
        let mut parts = Vec::new();
        if self.windows != d.windows {
            parts.push(format!("window={}", on(self.windows)));
        }
        if self.inflation != d.inflation {
            parts.push(format!("inflation={}", self.inflation));
        }
        if self.blacklist != d.blacklist {
            parts.push(format!("blacklist={}", on(self.blacklist)));
        }
        if self.d_min_m != d.d_min_m {
            parts.push(format!("d_min={}", self.d_min_m));
        }
        if self.hysteresis_bits != d.hysteresis_bits {
            parts.push(format!("hysteresis={}", self.hysteresis_bits));
        }
        if self.split_cells != d.split_cells {
            parts.push(format!("split={}", self.split_cells));
        }
        if self.localization != d.localization {
            parts.push(format!("localization={}", self.localization));
        }
        if self.localization == Localization::Slam && self.w_g != d.w_g {
            parts.push(format!("w_g={}", self.w_g));
        }
        if self.range_m != d.range_m {
            parts.push(format!("range={}", self.range_m));
        }
        if self.fov_deg != d.fov_deg {
            parts.push(format!("fov={}", self.fov_deg));
        }
        if self.beams != d.beams {
            parts.push(format!("beams={}", self.beams));
        }
        parts
    }

    /// Reads the parts [`Self::describe`] writes (other `key=value` parts are
    /// ignored, so a whole golden name can be given); [`Self::config`] checks
    /// the rest of the values.
    pub fn from_description(name: &str) -> Result<Self, String> {
        let mut r = Self::default();
        for part in name.split('/') {
            let Some((key, value)) = part.split_once('=') else {
                continue;
            };
            let bad = || format!("{part:?}: not a value for {key}");
            let flag = || match value {
                "on" => Ok(true),
                "off" => Ok(false),
                _ => Err(bad()),
            };
            match key {
                "window" => r.windows = flag()?,
                "inflation" => r.inflation = value.parse().map_err(|_| bad())?,
                "blacklist" => r.blacklist = flag()?,
                "d_min" => r.d_min_m = value.parse().map_err(|_| bad())?,
                "hysteresis" => r.hysteresis_bits = value.parse().map_err(|_| bad())?,
                "split" => r.split_cells = value.parse().map_err(|_| bad())?,
                "localization" => r.localization = Localization::parse(value)?,
                "w_g" => r.w_g = value.parse().map_err(|_| bad())?,
                "range" => r.range_m = value.parse().map_err(|_| bad())?,
                "fov" => r.fov_deg = value.parse().map_err(|_| bad())?,
                "beams" => r.beams = value.parse().map_err(|_| bad())?,
                _ => {}
            }
        }
        r.validate()?;
        Ok(r)
    }
}

/// Refuses a sensor setting outside `[min, max]` (NaN included), naming it, what kind of
/// number it must be (`"a whole number "` or nothing) and its unit.
fn sensor_within<T: PartialOrd + core::fmt::Display>(
    what: &str,
    kind: &str,
    unit: &str,
    value: T,
    (min, max): (T, T),
) -> Result<(), String> {
    if min <= value && value <= max {
        Ok(())
    } else {
        Err(format!(
            "the sensor's {what} must be {kind}in [{min}, {max}]{unit} (got {value})"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_the_chapters_run() {
        let r = Robustness::default();
        assert!(r.describe().is_empty());
        let c = Config::new(Policy::Nearest).with_w_c(0.5);
        assert_eq!(r.configure(c.clone()), c);
        assert_eq!(r.world(), World::apartment());
    }

    #[test]
    fn a_description_reads_back_to_the_same_settings() {
        let r = Robustness {
            windows: true,
            inflation: 3,
            blacklist: true,
            d_min_m: 0.5,
            hysteresis_bits: 2.5,
            split_cells: 12,
            localization: Localization::Slam,
            w_g: 300.0,
            range_m: 3.5,
            fov_deg: 90.0,
            beams: 31,
        };
        let name = format!("explore/policy=utility/{}", r.describe().join("/"));
        assert_eq!(Robustness::from_description(&name), Ok(r));
        assert!(Robustness::from_description("window=maybe").is_err());
        assert!(Robustness::from_description("inflation=9").is_err());
    }

    #[test]
    fn the_sensor_is_the_range_finders_and_the_planners_alike() {
        let r = Robustness {
            range_m: 3.0,
            fov_deg: 90.0,
            beams: 8,
            ..Robustness::default()
        };
        let c = r.config(Policy::Utility, 0.35).unwrap();
        assert_eq!((c.sensor.max_range, c.sensor.n_beams), (3.0, 8));
        assert_eq!(c.sensor.fov, core::f64::consts::FRAC_PI_2);
        assert_eq!((c.planner.max_range, c.planner.fov), (3.0, c.sensor.fov));
        // The planner keeps its coarser model (12 beams) unless the sensor has fewer.
        assert_eq!(c.planner.n_beams, 8);
        let many = Robustness { beams: 180, ..r }
            .config(Policy::Utility, 0.35)
            .unwrap();
        assert_eq!((many.sensor.n_beams, many.planner.n_beams), (180, 12));
        assert_eq!(
            r.describe(),
            ["range=3", "fov=90", "beams=8"].map(String::from)
        );
    }

    #[test]
    fn out_of_range_settings_are_refused_with_the_range() {
        let bad = |r: Robustness| r.config(Policy::Utility, 0.35).unwrap_err();
        let base = Robustness::default();
        assert!(bad(Robustness {
            inflation: INFLATION_MAX + 1,
            ..base
        })
        .contains("[0, 4]"));
        assert!(bad(Robustness {
            split_cells: SPLIT_CELLS_MAX + 1,
            ..base
        })
        .contains("60"));
        assert!(bad(Robustness {
            d_min_m: f64::NAN,
            ..base
        })
        .contains("d_min"));
        assert!(bad(Robustness {
            hysteresis_bits: -1.0,
            ..base
        })
        .contains("hysteresis"));
        for w_g in [f64::NAN, -1.0, crate::explore::W_G_MAX + 1.0] {
            assert!(bad(Robustness { w_g, ..base }).contains("w_G must be a number"));
        }
        for (r, words) in [
            (
                Robustness {
                    range_m: 0.4,
                    ..base
                },
                "range must be in [0.5, 30] m",
            ),
            (
                Robustness {
                    range_m: f64::INFINITY,
                    ..base
                },
                "range",
            ),
            (
                Robustness {
                    fov_deg: 361.0,
                    ..base
                },
                "field of view must be in [10, 360] degrees",
            ),
            (
                Robustness {
                    fov_deg: f64::NAN,
                    ..base
                },
                "got NaN",
            ),
            (
                Robustness { beams: 2, ..base },
                "beams must be a whole number in [3, 720]",
            ),
            (Robustness { beams: 721, ..base }, "(got 721)"),
        ] {
            assert!(bad(r).contains(words), "{r:?}: {}", bad(r));
        }
    }

    #[test]
    fn the_graph_weight_prices_the_utility_policy_only() {
        let r = Robustness {
            localization: Localization::Slam,
            w_g: 300.0,
            ..Robustness::default()
        };
        let u = r.config(Policy::Utility, 0.35).unwrap();
        assert_eq!((u.localization, u.weights.w_g), (Localization::Slam, 300.0));
        let n = r.config(Policy::Nearest, 0.35).unwrap();
        assert_eq!((n.localization, n.weights.w_g), (Localization::Slam, 0.0));
        let ideal = Robustness {
            localization: Localization::Ideal,
            ..r
        };
        let i = ideal.config(Policy::Utility, 0.35).unwrap();
        assert_eq!((i.localization, i.weights.w_g), (Localization::Ideal, 0.0));
        assert!(ideal.describe().is_empty());
    }
}
