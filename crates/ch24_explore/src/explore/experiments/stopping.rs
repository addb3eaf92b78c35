//! When to stop: the gain-per-cost floor evaluated after the fact.
//!
//! The rule stops a run at the first decision whose best `I / C` over the
//! candidates is below `ε` (bits per metre). `ε` enters the loop nowhere else,
//! so a run with floor `ε` is, step for step, the run with floor 0 cut at that
//! decision. One run with `ε = 0` therefore answers the question for every `ε`:
//! [`StoppingCurve::new`] records the run's trace and each decision's best
//! rate, and [`StoppingCurve::stop_at`] reads off where the rule would have
//! stopped, how much of the information it held by then, and what the rest of
//! the run bought. (The test `post_hoc_stop_equals_a_real_run` checks the cut
//! against runs made with the floor switched on.)
//!
//! Where the rule stops is a step function of `ε`; [`StoppingCurve::bands`]
//! lists its steps, so that a widget can pick the stop for any `ε` without
//! calling back into the core.
//!
//! The lawnmower makes no scored decisions; for it the floor never fires and
//! every `ε` stops where the sweep ends.

use crate::table::Csv;
use serde::Serialize;

use crate::explore::Policy;
use crate::explore::World;
use crate::explore::{Config, Explorer, StopReason};

/// One point of the curve: information cleared against distance driven.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct CurvePoint {
    pub distance_m: f64,
    /// Bits cleared since the start (initial `H(m)` minus current).
    pub cleared_bits: f64,
    /// `cleared_bits` as a share of what the full run clears, 0–1.
    pub share: f64,
}

/// A decision of the full run and its best gain-per-cost rate.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct DecisionRate {
    /// Index into [`StoppingCurve::points`] of the state the decision saw.
    pub point: usize,
    pub distance_m: f64,
    /// `max_a I(a) / C(a)`, bits per metre.
    pub best_rate: f64,
}

/// Where the floor stops the run, and what it leaves on the table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct StopPoint {
    /// Index into [`StoppingCurve::points`] of the last state of the cut run.
    pub point: usize,
    pub distance_m: f64,
    pub cleared_bits: f64,
    /// Share of the full run's information held at the stop, 0–1.
    pub share: f64,
    /// Distance the full run drives after this stop.
    pub remaining_m: f64,
    /// Share of the information that distance buys, 0–1.
    pub remaining_share: f64,
    /// `gain_rate` when the floor fires, else the full run's own reason.
    pub reason: StopReason,
    /// The best rate at the decision that fired (`None` if the floor did not).
    pub decision_rate: Option<f64>,
}

/// A range of `ε` that stops at the same point: `above < ε ≤ up_to`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct StopBand {
    /// Exclusive lower end; `None` means every `ε ≥ 0` down to 0 included.
    pub above: Option<f64>,
    /// Inclusive upper end; `None` means no upper end.
    pub up_to: Option<f64>,
    pub stop: StopPoint,
}

/// One seeded run with the floor off, ready to be cut at any `ε`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct StoppingCurve {
    pub policy: Policy,
    #[cfg_attr(test, ts(type = "number"))]
    pub seed: u64,
    pub w_c: f64,
    pub initial_entropy_bits: f64,
    /// Bits the full run clears; the 100 % of every share.
    pub full_cleared_bits: f64,
    pub total_distance_m: f64,
    /// Why the full run ended (never `gain_rate`: its floor is 0).
    pub stop_reason: StopReason,
    /// The full run's digest (with `ε = 0`, so not the ablation's digest).
    pub digest: String,
    pub points: Vec<CurvePoint>,
    pub decisions: Vec<DecisionRate>,
}

/// Checks a gain-per-cost floor: a number of bits per metre, zero or more.
pub fn validate_epsilon(epsilon: f64) -> Result<(), String> {
    if epsilon.is_finite() && epsilon >= 0.0 {
        Ok(())
    } else {
        Err(format!(
            "ε (gain-per-cost floor) must be a non-negative number of bits per metre (got {epsilon})"
        ))
    }
}

impl StoppingCurve {
    /// Runs `policy` at `w_C` from `seed` with the floor off (`config`'s other
    /// settings are the defaults) and records every decision's best rate.
    pub fn new(world: &World, policy: Policy, seed: u64, w_c: f64) -> Result<Self, String> {
        let config = Config::new(policy).with_w_c(w_c).with_epsilon(0.0);
        Self::from_config(world, config, seed)
    }

    /// As [`StoppingCurve::new`] with a full configuration; its `ε` must be 0,
    /// or the run would not be the full one.
    pub fn from_config(world: &World, config: Config, seed: u64) -> Result<Self, String> {
        if config.epsilon != 0.0 {
            return Err(format!(
                "the stopping curve needs the full run (ε = 0), got ε = {}",
                config.epsilon
            ));
        }
        let mut e = Explorer::new(world.clone(), config, seed)?;
        let mut decisions = Vec::new();
        loop {
            // A decision made inside `step` sees the state traced last before it.
            let (before, seen) = (e.trace().len() - 1, e.decisions());
            let more = e.step();
            if e.decisions() != seen {
                if let Some(rate) = e.last_decision().and_then(|d| d.best_rate) {
                    decisions.push((before, rate));
                }
            }
            if !more {
                break;
            }
        }
        let initial = e.initial_entropy_bits();
        let trace = e.trace();
        let last = trace.last().expect("the first scan is traced");
        let full = initial - last.entropy_bits;
        let share = |cleared: f64| if full > 0.0 { cleared / full } else { 1.0 };
        let points = trace
            .iter()
            .map(|t| {
                let cleared = initial - t.entropy_bits;
                CurvePoint {
                    distance_m: t.distance_m,
                    cleared_bits: cleared,
                    share: share(cleared),
                }
            })
            .collect();
        let decisions = decisions
            .into_iter()
            .map(|(point, best_rate)| DecisionRate {
                point,
                distance_m: trace[point].distance_m,
                best_rate,
            })
            .collect();
        Ok(Self {
            policy: e.config().policy,
            seed,
            w_c: e.config().weights.w_c,
            initial_entropy_bits: initial,
            full_cleared_bits: full,
            total_distance_m: e.distance_m(),
            stop_reason: e.stop_reason().unwrap_or(StopReason::StepCap),
            digest: e.digest(),
            points,
            decisions,
        })
    }

    /// Where the floor `ε` stops the run: the first decision whose best rate
    /// is below `ε`, or the end of the full run if there is none.
    pub fn stop_at(&self, epsilon: f64) -> Result<StopPoint, String> {
        validate_epsilon(epsilon)?;
        Ok(
            match self.decisions.iter().find(|d| d.best_rate < epsilon) {
                Some(d) => self.stop_point(d.point, StopReason::GainRate, Some(d.best_rate)),
                None => self.end(),
            },
        )
    }

    /// The steps of [`StoppingCurve::stop_at`] as a function of `ε`, from the
    /// highest `ε` (earliest stop) down to the full run.
    pub fn bands(&self) -> Vec<StopBand> {
        let mut bands = Vec::new();
        // The rule fires at decision k for ε in (min of rates 0..=k, min of
        // rates 0..k]: only decisions that lower the running minimum start a band.
        let mut upper: Option<f64> = None;
        for d in &self.decisions {
            if upper.is_some_and(|u| d.best_rate >= u) {
                continue;
            }
            bands.push(StopBand {
                above: Some(d.best_rate),
                up_to: upper,
                stop: self.stop_point(d.point, StopReason::GainRate, Some(d.best_rate)),
            });
            upper = Some(d.best_rate);
        }
        bands.push(StopBand {
            above: None,
            up_to: upper,
            stop: self.end(),
        });
        bands
    }

    fn end(&self) -> StopPoint {
        self.stop_point(self.points.len() - 1, self.stop_reason, None)
    }

    fn stop_point(&self, point: usize, reason: StopReason, rate: Option<f64>) -> StopPoint {
        let p = self.points[point];
        StopPoint {
            point,
            distance_m: p.distance_m,
            cleared_bits: p.cleared_bits,
            share: p.share,
            remaining_m: self.total_distance_m - p.distance_m,
            remaining_share: 1.0 - p.share,
            reason,
            decision_rate: rate,
        }
    }
}

/// The curve and its bands in one value: what the stopping widget draws.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct StoppingChart {
    #[serde(flatten)]
    pub curve: StoppingCurve,
    pub bands: Vec<StopBand>,
}

/// [`StoppingCurve::new`] with its bands.
pub fn stopping_chart(
    world: &World,
    policy: Policy,
    seed: u64,
    w_c: f64,
) -> Result<StoppingChart, String> {
    let curve = StoppingCurve::new(world, policy, seed, w_c)?;
    let bands = curve.bands();
    Ok(StoppingChart { curve, bands })
}

/// The curve of `chart` as CSV, one row per point: what `<stopping-curve>`
/// saves and `autonomous_explore --stopping-csv` prints.
pub fn stopping_csv(chart: &StoppingChart) -> String {
    let mut t = Csv::new(&["distance_m", "cleared_bits", "share"]);
    for p in &chart.curve.points {
        t.row(vec![
            p.distance_m.into(),
            p.cleared_bits.into(),
            p.share.into(),
        ]);
    }
    t.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn utility(seed: u64) -> StoppingCurve {
        StoppingCurve::new(&World::apartment(), Policy::Utility, seed, 0.35).unwrap()
    }

    #[test]
    fn post_hoc_stop_equals_a_real_run() {
        let curve = utility(1);
        for eps in [30.0, 15.0, 8.0, 4.0, 2.0, 1.0, 0.5, 0.0] {
            let stop = curve.stop_at(eps).unwrap();
            let cfg = Config::new(Policy::Utility).with_epsilon(eps);
            let mut e = Explorer::new(World::apartment(), cfg, 1).unwrap();
            let s = e.run_to_end();
            assert_eq!(s.total_distance_m, stop.distance_m, "ε = {eps}");
            assert_eq!(e.trace().len(), stop.point + 1, "ε = {eps}");
            assert_eq!(s.stop_reason, stop.reason, "ε = {eps}");
            let cleared = curve.initial_entropy_bits - s.final_entropy_bits;
            assert_eq!(cleared, stop.cleared_bits, "ε = {eps}");
        }
    }

    #[test]
    fn a_higher_floor_never_stops_later() {
        let curve = utility(2);
        let mut last = f64::INFINITY;
        for i in 0..=60 {
            let stop = curve.stop_at(i as f64 * 0.5).unwrap();
            assert!(stop.distance_m <= last);
            last = stop.distance_m;
        }
        assert_eq!(curve.stop_at(0.0).unwrap().share, 1.0);
    }

    #[test]
    fn bands_agree_with_stop_at_and_cover_every_epsilon() {
        let curve = utility(3);
        let bands = curve.bands();
        assert!(bands.len() >= 2, "the floor must bite somewhere");
        assert_eq!(bands[0].up_to, None);
        assert_eq!(bands.last().unwrap().above, None);
        for w in bands.windows(2) {
            assert_eq!(w[0].above, w[1].up_to, "bands are contiguous");
        }
        let pick = |eps: f64| {
            bands
                .iter()
                .find(|b| b.above.is_none_or(|a| eps > a) && b.up_to.is_none_or(|u| eps <= u))
                .unwrap()
                .stop
        };
        let mut probes: Vec<f64> = (0..=120).map(|i| i as f64 * 0.25).collect();
        for b in &bands {
            if let Some(a) = b.above {
                probes.extend([a, a + 1e-9, (a - 1e-9).max(0.0)]);
            }
        }
        for eps in probes {
            assert_eq!(pick(eps), curve.stop_at(eps).unwrap(), "ε = {eps}");
        }
    }

    #[test]
    fn shares_and_remainders_add_up() {
        let curve = utility(1);
        assert_eq!(curve.points[0].distance_m, 0.0);
        assert!(curve
            .points
            .windows(2)
            .all(|w| w[0].distance_m <= w[1].distance_m));
        for eps in [15.0, 4.0] {
            let s = curve.stop_at(eps).unwrap();
            assert!((s.share + s.remaining_share - 1.0).abs() < 1e-12);
            assert!((s.distance_m + s.remaining_m - curve.total_distance_m).abs() < 1e-9);
        }
        // Diminishing returns: a strict floor stops early holding less.
        let (strict, loose) = (curve.stop_at(15.0).unwrap(), curve.stop_at(4.0).unwrap());
        assert!(strict.distance_m < loose.distance_m);
        assert!(strict.share < loose.share);
        // The last metres buy little: the loose floor's leftover distance
        // is a bigger share of the run than its leftover information.
        assert!(loose.remaining_m / curve.total_distance_m > loose.remaining_share);
    }

    #[test]
    fn the_lawnmower_is_never_stopped_by_the_floor() {
        let curve = StoppingCurve::new(&World::apartment(), Policy::Lawnmower, 1, 0.35).unwrap();
        assert!(curve.decisions.is_empty());
        assert_eq!(curve.bands().len(), 1);
        let s = curve.stop_at(30.0).unwrap();
        assert_eq!(s.reason, curve.stop_reason);
        assert_eq!(s.share, 1.0);
    }

    #[test]
    fn bad_floors_and_configs_are_refused() {
        let curve = utility(1);
        for eps in [-3.0, f64::NAN, f64::INFINITY] {
            assert!(curve.stop_at(eps).unwrap_err().contains('ε'));
        }
        let world = World::apartment();
        assert!(StoppingCurve::new(&world, Policy::Utility, 1, -1.0)
            .unwrap_err()
            .contains("w_C"));
        let cfg = Config::new(Policy::Utility).with_epsilon(4.0);
        assert!(StoppingCurve::from_config(&world, cfg, 1).is_err());
    }
}
