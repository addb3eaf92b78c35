//! The engineering answers to the ways completeness fails on a real robot:
//! a blacklist of targets that failed to grow the known set, and a minimum
//! target distance. Both are off by default, so the chapter's table holds.
//!
//! * **Blacklist.** A window reads no echo and stays a frontier that no scan
//!   resolves; a corner cell behind a grazing beam may see nothing new; the
//!   nearest-frontier robot rescans the frontier under its wheels. Each keeps
//!   choosing a target whose scans do not grow the known map. The rule
//!   watches the chosen target: when the robot has chosen (within
//!   `radius_cells` of) the same target `patience` decisions in a row and
//!   the known set has grown by fewer than `min_growth_cells` since it first
//!   chose it, the target goes on the list, and no candidate within
//!   `radius_cells` of a listed target is chosen again. Growth resets the
//!   watch, so a long drive that maps as it goes is never listed. Cost: a
//!   frontier that would have resolved with more patience is given up, and
//!   a run ends with frontiers drawn but all listed (`AllBlacklisted`).
//!   The list is kept for the whole run. Clearing it whenever the map grows
//!   was measured on the apartment with windows (seeds 1–10): coverage moved
//!   by under 0.3 points, but a robot that had grown the map elsewhere drove
//!   back to the pane to list it again, and nearest-frontier's runs then
//!   ended on the gain-per-cost floor instead of saying that every frontier
//!   left is listed.
//! * **Minimum target distance** `d_min` (the chapter's exercise 6):
//!   candidates whose target is cheaper to reach than `d_min` metres are
//!   dropped while any other remains. It ends nearest-frontier's rescans in
//!   place; the cost is a longer drive for every near frontier.

use serde::Serialize;

use crate::explore::{Candidate, Frontier};

/// When a target counts as failed (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BlacklistRule {
    /// Known cells the map must gain while the target is pursued.
    pub min_growth_cells: usize,
    /// Decisions in a row on the same target before it is judged.
    pub patience: usize,
    /// Cells (Euclidean) within which two targets are the same one.
    pub radius_cells: usize,
}

impl Default for BlacklistRule {
    fn default() -> Self {
        Self {
            min_growth_cells: 10,
            patience: 5,
            radius_cells: 4,
        }
    }
}

impl BlacklistRule {
    pub fn validate(&self) -> Result<(), String> {
        if self.patience == 0 {
            return Err("the blacklist's patience must be at least 1 decision".into());
        }
        if self.min_growth_cells == 0 {
            return Err("the blacklist's minimum growth must be at least 1 cell".into());
        }
        Ok(())
    }
}

/// The run's listed targets and the one being watched.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Blacklist {
    listed: Vec<Listed>,
    watch: Option<Watch>,
}

/// A listed target and why: chosen `choices` decisions in a row while the
/// known map grew by `grew_cells`, fewer than the rule asks (negative when
/// rescans pushed known cells back into the unknown band).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Listed {
    pub target: [usize; 2],
    /// The decision (counted from 1) that listed it.
    pub decision: usize,
    pub choices: usize,
    #[cfg_attr(test, ts(type = "number"))]
    pub grew_cells: i64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Watch {
    target: [usize; 2],
    known_at_start: usize,
    decisions: usize,
}

/// Whether two cells lie within `r` cells (Euclidean) of each other.
pub(crate) fn near(a: [usize; 2], b: [usize; 2], r: usize) -> bool {
    let (dx, dy) = (a[0].abs_diff(b[0]), a[1].abs_diff(b[1]));
    dx * dx + dy * dy <= r * r
}

impl Blacklist {
    /// Targets listed so far, in the order they were listed.
    pub fn listed(&self) -> &[Listed] {
        &self.listed
    }

    /// Whether a frontier region lies on the list: any of its cells within
    /// the radius of a listed target.
    pub fn covers(&self, frontier: &Frontier, rule: &BlacklistRule) -> bool {
        self.listed.iter().any(|l| {
            frontier
                .cells
                .iter()
                .any(|&c| near(c, l.target, rule.radius_cells))
        })
    }

    /// Drops the candidates whose region the list covers.
    pub fn drop_covered(
        &self,
        candidates: &mut Vec<Candidate>,
        frontiers: &[Frontier],
        rule: &BlacklistRule,
    ) {
        candidates.retain(|c| c.frontier.is_none_or(|k| !self.covers(&frontiers[k], rule)));
    }

    /// Records that `target` was chosen at `decision` with `known` cells
    /// resolved; returns `true` when this choice lists it (the caller then
    /// chooses again).
    pub fn judge(
        &mut self,
        target: [usize; 2],
        known: usize,
        decision: usize,
        rule: &BlacklistRule,
    ) -> bool {
        match &mut self.watch {
            Some(w) if known >= w.known_at_start + rule.min_growth_cells => {
                // The map grew: whatever was pursued is working.
                *w = Watch {
                    target,
                    known_at_start: known,
                    decisions: 1,
                };
            }
            Some(w) if near(w.target, target, rule.radius_cells) => {
                w.decisions += 1;
                if w.decisions >= rule.patience {
                    self.listed.push(Listed {
                        target: w.target,
                        decision,
                        choices: w.decisions,
                        grew_cells: known as i64 - w.known_at_start as i64,
                    });
                    self.watch = None;
                    return true;
                }
            }
            _ => {
                self.watch = Some(Watch {
                    target,
                    known_at_start: known,
                    decisions: 1,
                });
            }
        }
        false
    }
}

/// Drops candidates cheaper than `d_min_m` metres while any other remains.
pub fn apply_min_distance(candidates: &mut Vec<Candidate>, d_min_m: f64) {
    if d_min_m > 0.0 && candidates.iter().any(|c| c.cost_m >= d_min_m) {
        candidates.retain(|c| c.cost_m >= d_min_m);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_target_that_does_not_grow_the_map_is_listed_after_patience_decisions() {
        let rule = BlacklistRule {
            min_growth_cells: 10,
            patience: 3,
            radius_cells: 2,
        };
        let mut b = Blacklist::default();
        assert!(!b.judge([10, 10], 100, 1, &rule));
        assert!(!b.judge([11, 10], 105, 2, &rule)); // the same target, 5 cells gained
        assert!(b.judge([10, 11], 109, 3, &rule)); // 9 < 10: listed
        let why = Listed {
            target: [10, 10],
            decision: 3,
            choices: 3,
            grew_cells: 9,
        };
        assert_eq!(b.listed(), &[why]);
    }

    #[test]
    fn growth_resets_the_watch_and_another_target_starts_one() {
        let rule = BlacklistRule {
            min_growth_cells: 10,
            patience: 2,
            radius_cells: 2,
        };
        let mut b = Blacklist::default();
        assert!(!b.judge([10, 10], 100, 1, &rule));
        assert!(!b.judge([10, 10], 110, 2, &rule)); // grew by 10: a fresh watch
        assert!(!b.judge([30, 30], 111, 3, &rule)); // another target
        assert!(b.judge([30, 30], 112, 4, &rule));
        assert_eq!(b.listed()[0].target, [30, 30]);
        assert_eq!(b.listed()[0].grew_cells, 1);
    }

    #[test]
    fn a_region_near_a_listed_target_is_covered() {
        let rule = BlacklistRule::default();
        let mut b = Blacklist::default();
        for k in 0..rule.patience {
            b.judge([5, 5], 0, k + 1, &rule);
        }
        let region = |cells: Vec<[usize; 2]>| Frontier {
            size: cells.len(),
            centroid: [0.0, 0.0],
            representative: cells[0],
            cells,
        };
        assert!(b.covers(&region(vec![[20, 20], [8, 5]]), &rule));
        assert!(!b.covers(&region(vec![[20, 20], [10, 5]]), &rule));
    }

    #[test]
    fn d_min_drops_near_candidates_only_while_a_far_one_remains() {
        let c = |cost_m| Candidate {
            frontier: Some(0),
            close_loop: None,
            target: [0, 0],
            heading: 0.0,
            info_bits: 1.0,
            cost_m,
            graph_gain: None,
            utility: 0.0,
        };
        let mut cs = vec![c(0.0), c(0.4), c(2.0)];
        apply_min_distance(&mut cs, 1.5);
        assert_eq!(cs.len(), 1);
        let mut near_only = vec![c(0.0), c(0.4)];
        apply_min_distance(&mut near_only, 1.5);
        assert_eq!(near_only.len(), 2);
    }
}
