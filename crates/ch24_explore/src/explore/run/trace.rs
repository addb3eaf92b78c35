//! What a run records: one trace point per step, the decisions, why it
//! stopped, and its summary.

use serde::{Deserialize, Serialize};

use crate::digest::Digest;
use crate::explore::{detect_frontiers, map_error_cells, Candidate, Explorer, Policy};

/// Why a run ended: the chapter's three (`NoFrontiers`, `GainRate`, `Budget`),
/// three more that a bounded, steppable run needs (`StepCap`, `Stalled`,
/// `SweepDone`, the lawnmower's end), and two that say why frontiers are
/// still drawn (`Unreachable`, `AllBlacklisted`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub enum StopReason {
    NoFrontiers,
    GainRate,
    Budget,
    StepCap,
    Stalled,
    SweepDone,
    /// Frontiers remain, but none has a reachable target (an over-inflated
    /// map closes doorways: the run believes it is done).
    Unreachable,
    /// Frontiers remain, every reachable one blacklisted.
    AllBlacklisted,
}

impl StopReason {
    pub const ALL: [StopReason; 8] = [
        StopReason::NoFrontiers,
        StopReason::GainRate,
        StopReason::Budget,
        StopReason::StepCap,
        StopReason::Stalled,
        StopReason::SweepDone,
        StopReason::Unreachable,
        StopReason::AllBlacklisted,
    ];

    /// Why the run ended, in the words the widget prints after "Stopped: ".
    pub fn words(&self) -> &'static str {
        match self {
            StopReason::NoFrontiers => "no frontier is left on the map",
            StopReason::GainRate => "no candidate buys enough bits per metre (I/C below ε)",
            StopReason::Budget => "the distance budget is spent",
            StopReason::StepCap => "the step cap was reached",
            StopReason::Stalled => "stalled: it kept rescanning the frontier under its wheels",
            StopReason::SweepDone => "the lawnmower finished its script",
            StopReason::Unreachable => {
                "frontiers remain, but none can be reached through the mapped (inflated) free space"
            }
            StopReason::AllBlacklisted => "frontiers remain, every reachable one blacklisted",
        }
    }

    pub fn as_str(&self) -> &'static str {
        match self {
            StopReason::NoFrontiers => "no_frontiers",
            StopReason::GainRate => "gain_rate",
            StopReason::Budget => "budget",
            StopReason::StepCap => "step_cap",
            StopReason::Stalled => "stalled",
            StopReason::SweepDone => "sweep_done",
            StopReason::Unreachable => "unreachable",
            StopReason::AllBlacklisted => "all_blacklisted",
        }
    }
}

/// The stretch of path, in metres, over which [`TracePoint::recent_bits_per_metre`]
/// measures the rate: about four steps of the robot, short enough that a room
/// resolving at once shows as a spike, long enough that one scan does not.
pub const RATE_WINDOW_M: f64 = 1.0;

/// One step of the trace (what the sparkline and the stopping chart draw).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct TracePoint {
    pub step: usize,
    pub distance_m: f64,
    pub entropy_bits: f64,
    /// Fraction of all cells classified free or occupied.
    pub cells_resolved: f64,
    /// Bits cleared so far per metre travelled, the run's average (0 before
    /// the robot moves): it only settles as the run goes on.
    pub bits_per_metre: f64,
    /// Bits cleared over the last [`RATE_WINDOW_M`] of path per metre of it:
    /// the rate the chapter's sparkline shows, spiking when a room resolves at
    /// once (see [`recent_rate`]).
    pub recent_bits_per_metre: f64,
    /// This step was an in-place rescan (the target was under the wheels).
    pub stalled: bool,
}

/// Bits cleared per metre over the last [`RATE_WINDOW_M`] of path, for a point
/// at `distance_m` with `entropy_bits` after the points of `trace`. The stretch
/// starts at the last point at least the window behind (or the first point,
/// early in the run), so it spans one window or a little more; 0 while the
/// robot has not moved.
pub fn recent_rate(trace: &[TracePoint], distance_m: f64, entropy_bits: f64) -> f64 {
    let from = trace
        .iter()
        .rev()
        .find(|t| distance_m - t.distance_m >= RATE_WINDOW_M)
        .or(trace.first());
    match from {
        Some(t) if distance_m > t.distance_m => {
            (t.entropy_bits - entropy_bits) / (distance_m - t.distance_m)
        }
        _ => 0.0,
    }
}

/// Cells resolved (a fraction of the map) by the time `distance_m` has been
/// driven: the last trace point at or before it (the first point before the
/// robot moves, the last after it stopped).
pub fn resolved_at(trace: &[TracePoint], distance_m: f64) -> f64 {
    let at = trace.partition_point(|t| t.distance_m <= distance_m);
    trace[at.saturating_sub(1)].cells_resolved
}

/// One decision, as the widget shows it. The chapter's `Decision` is an enum
/// (`Goto`, `CloseLoop`, `Done`); this one is a struct because the widget draws
/// the candidates of a stopping decision too: `stop` is `Done`, `target` and
/// `path` are `Goto`. The grid explorer has no `CloseLoop` (that decision is the
/// D-optimality widget's `Branch`).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Decision {
    /// Scored candidates, best first (empty for the lawnmower).
    pub candidates: Vec<Candidate>,
    /// Index of the chosen candidate (always 0 when there is one).
    pub chosen: Option<usize>,
    /// Where the robot is heading, `[x, y]`.
    pub target: Option<[usize; 2]>,
    /// Cells from the robot (excluded) to the target (included).
    pub path: Vec<[usize; 2]>,
    /// Best gain-per-cost rate among the candidates, bits per metre.
    pub best_rate: Option<f64>,
    pub stop: Option<StopReason>,
    /// The chapter's `CloseLoop { node }`: the chosen candidate drives back to
    /// re-observe this pose-graph node rather than to a frontier.
    pub close_loop: Option<usize>,
}

impl Decision {
    /// A decision with no candidate, target or stop yet.
    pub fn none() -> Self {
        Self {
            candidates: Vec::new(),
            chosen: None,
            target: None,
            path: Vec::new(),
            best_rate: None,
            stop: None,
            close_loop: None,
        }
    }
}

/// Per-run summary; its JSON is the `--json` line of `autonomous_explore`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Summary {
    pub policy: Policy,
    #[cfg_attr(test, ts(type = "number"))]
    pub seed: u64,
    pub w_c: f64,
    /// Cleared at least 5/6 of the initial entropy (4000 of 4800 bits).
    pub reached_target: bool,
    pub distance_to_target_m: Option<f64>,
    pub total_distance_m: f64,
    pub final_entropy_bits: f64,
    pub cells_resolved: f64,
    pub bits_per_metre: f64,
    pub stop_reason: StopReason,
    pub digest: String,
    pub distance_to_90_m: Option<f64>,
    pub distance_to_99_m: Option<f64>,
    /// Frontier regions on the final map (of at least `min_frontier_size`
    /// cells, or of any size when none is that large): what a run that
    /// "finished" still leaves unexplored.
    pub frontiers_left: usize,
    /// Targets the blacklist listed (0 when it is off).
    pub blacklisted: usize,
    /// The SLAM readouts, absent with ideal localization; flattened into the
    /// summary's JSON (its TypeScript type is [`SlamSummary`], exported apart).
    #[serde(flatten)]
    #[cfg_attr(test, ts(skip))]
    pub slam: Option<SlamSummary>,
}

/// What a `slam` run adds to its summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct SlamSummary {
    pub w_g: f64,
    /// RMS of the pose-graph nodes' estimated positions against the true ones, metres.
    pub trajectory_error_m: f64,
    /// Cells the map classifies as free or occupied where the world disagrees.
    pub map_error_cells: usize,
    /// ln Dopt of the final graph, nats per degree of freedom (`None` with no free node).
    pub ln_d_opt: Option<f64>,
    pub loop_closures: usize,
    /// Pose-graph nodes (keyframes), the start included.
    pub nodes: usize,
}

/// What a run reports about itself, read through its accessors.
impl Explorer {
    /// The run's digest: policy, seed, w_C, every trace point, the final log
    /// odds and the stop reason.
    pub fn digest(&self) -> String {
        let mut d = Digest::new();
        d.str(self.config().policy.as_str())
            .u64(self.seed())
            .f64(self.config().weights.w_c)
            .usize(self.trace().len());
        for t in self.trace() {
            d.usize(t.step)
                .f64(t.distance_m)
                .f64(t.entropy_bits)
                .f64(t.cells_resolved)
                .f64(t.bits_per_metre)
                .bool(t.stalled);
        }
        d.f64s(self.grid().log_odds());
        d.str(self.stop_reason().map_or("running", |r| r.as_str()));
        if let Some(s) = self.slam() {
            d.str("slam").f64(self.config().weights.w_g);
            for (n, t) in s.graph().nodes().iter().zip(s.node_truth()) {
                d.f64(n.estimate.x)
                    .f64(n.estimate.y)
                    .f64(n.estimate.theta)
                    .f64(t.x)
                    .f64(t.y)
                    .f64(t.theta);
            }
            for c in s.closures() {
                d.usize(c.from).usize(c.to);
            }
        }
        d.hex().unwrap_or_else(|e| format!("nan:{}", e.position))
    }

    /// Frontier regions on the map now, counted as a decision finds them:
    /// regions of at least `min_frontier_size` cells, or, when there are none,
    /// of any size (so a run that stops with small regions drawn says so).
    fn frontiers_left(&self) -> usize {
        let th = &self.config().thresholds;
        match detect_frontiers(self.grid(), th, self.config().min_frontier_size).len() {
            0 => detect_frontiers(self.grid(), th, 1).len(),
            n => n,
        }
    }

    /// The summary of the run so far (stop reason `step_cap` if still running).
    pub fn summary(&self) -> Summary {
        let last = self
            .trace()
            .last()
            .copied()
            .expect("the first scan is traced");
        let target = self.target_bits();
        let first = |pred: &dyn Fn(&TracePoint) -> bool| {
            self.trace().iter().find(|t| pred(t)).map(|t| t.distance_m)
        };
        let distance_to_target_m =
            first(&|t| self.initial_entropy_bits() - t.entropy_bits >= target);
        Summary {
            policy: self.config().policy,
            seed: self.seed(),
            w_c: self.config().weights.w_c,
            reached_target: distance_to_target_m.is_some(),
            distance_to_target_m,
            total_distance_m: self.distance_m(),
            final_entropy_bits: last.entropy_bits,
            cells_resolved: last.cells_resolved,
            bits_per_metre: last.bits_per_metre,
            stop_reason: self.stop_reason().unwrap_or(StopReason::StepCap),
            digest: self.digest(),
            distance_to_90_m: first(&|t| t.cells_resolved >= 0.90),
            distance_to_99_m: first(&|t| t.cells_resolved >= 0.99),
            frontiers_left: self.frontiers_left(),
            blacklisted: self.blacklisted().len(),
            slam: self.slam_summary(),
        }
    }

    /// The SLAM readouts now (`None` with ideal localization): what the
    /// widget prints under the map, and what the summary carries.
    pub fn slam_summary(&self) -> Option<SlamSummary> {
        self.slam().map(|s| SlamSummary {
            w_g: self.config().weights.w_g,
            trajectory_error_m: s.trajectory_error_m(),
            map_error_cells: map_error_cells(self.grid(), self.world(), &self.config().thresholds),
            ln_d_opt: s.ln_d_opt(),
            loop_closures: s.closures().len(),
            nodes: s.graph().node_count(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(distance_m: f64, entropy_bits: f64) -> TracePoint {
        TracePoint {
            step: 0,
            distance_m,
            entropy_bits,
            cells_resolved: 0.0,
            bits_per_metre: 0.0,
            recent_bits_per_metre: 0.0,
            stalled: false,
        }
    }

    #[test]
    fn the_recent_rate_spans_the_last_window_of_path() {
        assert_eq!(recent_rate(&[], 0.0, 100.0), 0.0);
        // Not moved yet: no rate, whatever the scan cleared.
        assert_eq!(recent_rate(&[point(0.0, 100.0)], 0.0, 60.0), 0.0);
        // Early in the run the stretch starts at the first point.
        assert_eq!(recent_rate(&[point(0.0, 100.0)], 0.5, 60.0), 80.0);
        let trace = [
            point(0.0, 100.0),
            point(0.5, 90.0),
            point(1.0, 70.0),
            point(1.25, 60.0),
        ];
        // At 2.0 m the last point at least 1 m behind is the one at 1.0 m.
        assert_eq!(recent_rate(&trace, 2.0, 50.0), 20.0);
        // Exactly one window behind counts as behind.
        assert_eq!(recent_rate(&trace, 1.5, 55.0), 35.0);
        // A rescan in place keeps the stretch: the bits it clears raise the rate.
        assert_eq!(recent_rate(&trace, 1.25, 50.0), 50.0 / 1.25);
    }
}
