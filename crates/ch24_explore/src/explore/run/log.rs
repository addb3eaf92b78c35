//! The decision log: one row per decision of a run, what exercise 6 asks a
//! student to record ("log, per decision, the chosen candidate's cost") and
//! what the widget's download and `autonomous_explore --csv` write.

use serde::Serialize;

use crate::explore::{Decision, StopReason};
use crate::table::Csv;

/// One decision as the log keeps it: where the robot was, what it chose, and
/// how much of the map it had then.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct DecisionRow {
    /// Counted from 1.
    pub decision: usize,
    /// Steps taken before it.
    pub step: usize,
    pub distance_m: f64,
    /// The believed pose, metres and radians.
    pub x_m: f64,
    pub y_m: f64,
    pub heading_rad: f64,
    /// The chosen target cell, `[x, y]` (none when the decision stops the run).
    pub target: Option<[usize; 2]>,
    /// The chosen candidate's terms (none for the lawnmower, which scores none).
    pub info_bits: Option<f64>,
    pub cost_m: Option<f64>,
    pub graph_gain: Option<f64>,
    pub utility: Option<f64>,
    /// Bits cleared and cells resolved when it was made.
    pub cleared_bits: f64,
    pub cells_resolved: f64,
    pub stop: Option<StopReason>,
}

/// What a [`DecisionRow`] records of the run at the moment of deciding.
pub(crate) struct DecisionMoment {
    pub decision: usize,
    pub step: usize,
    pub distance_m: f64,
    pub pose: [f64; 3],
    pub cleared_bits: f64,
    pub cells_resolved: f64,
}

impl DecisionRow {
    pub(crate) fn new(at: DecisionMoment, d: &Decision) -> Self {
        let chosen = d.chosen.and_then(|k| d.candidates.get(k));
        Self {
            decision: at.decision,
            step: at.step,
            distance_m: at.distance_m,
            x_m: at.pose[0],
            y_m: at.pose[1],
            heading_rad: at.pose[2],
            target: d.target,
            info_bits: chosen.map(|c| c.info_bits),
            cost_m: chosen.map(|c| c.cost_m),
            graph_gain: chosen.and_then(|c| c.graph_gain),
            utility: chosen.map(|c| c.utility),
            cleared_bits: at.cleared_bits,
            cells_resolved: at.cells_resolved,
            stop: d.stop,
        }
    }
}

/// The log as CSV, one row per decision, the columns named as the fields.
pub fn decisions_csv(rows: &[DecisionRow]) -> String {
    let mut t = Csv::new(&[
        "decision",
        "step",
        "distance_m",
        "x_m",
        "y_m",
        "heading_rad",
        "target_x",
        "target_y",
        "info_bits",
        "cost_m",
        "graph_gain",
        "utility",
        "cleared_bits",
        "cells_resolved",
        "stop",
    ]);
    for r in rows {
        t.row(vec![
            r.decision.into(),
            r.step.into(),
            r.distance_m.into(),
            r.x_m.into(),
            r.y_m.into(),
            r.heading_rad.into(),
            r.target.map(|c| c[0]).into(),
            r.target.map(|c| c[1]).into(),
            r.info_bits.into(),
            r.cost_m.into(),
            r.graph_gain.into(),
            r.utility.into(),
            r.cleared_bits.into(),
            r.cells_resolved.into(),
            r.stop.map(|s| s.as_str()).into(),
        ]);
    }
    t.finish()
}
