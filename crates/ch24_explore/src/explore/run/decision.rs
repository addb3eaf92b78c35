//! One decision of the exploration loop, in the chapter's stages:
//!
//! 1. **identify** — the frontier regions of the current map, and the
//!    navigation field from the robot;
//! 2. **score** — one candidate per reachable region (and, with SLAM, the
//!    loop-closing candidates), ranked by the utility;
//! 3. **remedies** — the minimum target distance, the blacklist and
//!    hysteresis, each only when the run turns it on;
//! 4. **select** — stop when the best gain per metre is below `ε`, otherwise
//!    adopt the best candidate's path.
//!
//! Each stage that can end the run returns the [`StopReason`] it found.

use crate::dopt::Pose2;
use crate::explore::planning::frontier_near;
use crate::explore::remedies::near;
use crate::explore::run::log::{DecisionMoment, DecisionRow};
use crate::explore::{apply_min_distance, detect_frontiers, split_frontier};
use crate::explore::{gain_rate, score_candidates, sort_candidates, Candidate};
use crate::explore::{loop_candidates, GraphGainModel, NavField, Pose};
use crate::explore::{Decision, Explorer, Policy, StopReason};

impl Explorer {
    /// Identify and select: makes a new decision from the current map and
    /// adopts its path (or records the stop).
    pub fn decide(&mut self) -> &Decision {
        let d = self.make_decision();
        if let Some(r) = d.stop {
            self.stop = Some(r);
        }
        self.decisions += 1;
        self.since_decide = 0;
        self.decided_at = Some(self.steps);
        self.log
            .push(DecisionRow::new(self.moment(self.decisions), &d));
        self.decision = Some(d);
        self.decision.as_ref().expect("just set")
    }

    /// Ends the run between decisions (the stall rule, a limit): the log gets
    /// a last row numbered after the last decision, with the stop and no target.
    pub(super) fn halt(&mut self, reason: StopReason) {
        self.stop = Some(reason);
        let end = Decision {
            stop: Some(reason),
            ..Decision::none()
        };
        self.log
            .push(DecisionRow::new(self.moment(self.decisions + 1), &end));
    }

    /// The run's state as a log row records it.
    fn moment(&self, decision: usize) -> DecisionMoment {
        let pose = self.pose();
        DecisionMoment {
            decision,
            step: self.steps,
            distance_m: self.distance,
            pose: [pose.x, pose.y, pose.heading],
            cleared_bits: self.initial_entropy - self.grid.entropy_bits(),
            cells_resolved: self.grid.resolved_fraction(&self.config.thresholds),
        }
    }

    fn make_decision(&mut self) -> Decision {
        let mut d = Decision::none();
        if let Some(r) = self.stop.or_else(|| self.limits_reached()) {
            d.stop = Some(r);
            return d;
        }
        if self.config.policy == Policy::Lawnmower {
            self.lawnmower_leg(&mut d);
            return d;
        }
        let nav = self.identify();
        let outcome = self
            .score(&nav)
            .and_then(|mut candidates| self.remedies(&mut candidates).map(|()| candidates));
        match outcome {
            Ok(candidates) => self.select(d, candidates, &nav),
            Err(stop) => {
                d.stop = Some(stop);
                d
            }
        }
    }

    /// Identify: the frontier regions (kept in `self.frontiers`) and the
    /// navigation field from the robot's cell.
    fn identify(&mut self) -> NavField {
        let th = self.config.thresholds;
        self.frontiers = detect_frontiers(&self.grid, &th, self.config.min_frontier_size);
        if self.frontiers.is_empty() {
            // Small regions are dropped only while bigger ones exist: the run
            // never declares the map finished with a reachable frontier left.
            self.frontiers = detect_frontiers(&self.grid, &th, 1);
        }
        if self.config.split_cells > 0 {
            let n = self.config.split_cells;
            self.frontiers = self
                .frontiers
                .iter()
                .flat_map(|f| split_frontier(f, n))
                .collect();
        }
        NavField::new(&self.grid, self.cell, &th, self.config.inflation)
    }

    /// Score: one candidate per region with a reachable target, and with a
    /// pose graph the loop-closing candidates too, best first. No candidate
    /// is a stop: no frontier is left, or none can be reached.
    fn score(&mut self, nav: &NavField) -> Result<Vec<Candidate>, StopReason> {
        let slam = self.localizer.slam();
        let model = slam.and_then(|s| GraphGainModel::new(s, self.grid.resolution()));
        // Before the first keyframe there is no Ω to compare with: Δ = 0.
        let predict = |pose: &Pose, cost: f64| {
            model.as_ref().map_or(0.0, |m| {
                m.predict(Pose2::new(pose.x, pose.y, pose.heading), cost)
                    .graph_gain
            })
        };
        let mut candidates = score_candidates(
            &self.grid,
            &self.frontiers,
            nav,
            &self.config.planner,
            &self.config.weights,
            self.config.target_radius,
            &mut self.gain,
            slam.is_some()
                .then_some(&predict as &dyn Fn(&Pose, f64) -> f64),
        );
        if candidates.is_empty() {
            return Err(if self.frontiers.is_empty() {
                StopReason::NoFrontiers
            } else {
                StopReason::Unreachable
            });
        }
        if let Some(m) = &model {
            candidates.extend(loop_candidates(
                m,
                &self.grid,
                nav,
                self.cell,
                self.config.target_radius,
                &self.config.planner,
                &self.config.weights,
                &mut self.gain,
            ));
            sort_candidates(&mut candidates);
        }
        Ok(candidates)
    }

    /// The remedies the run turns on, in order: the minimum target distance,
    /// the blacklist's covered regions, hysteresis, then the blacklist's
    /// judgement of the best target. Every reachable region blacklisted is a
    /// stop.
    fn remedies(&mut self, candidates: &mut Vec<Candidate>) -> Result<(), StopReason> {
        apply_min_distance(candidates, self.config.d_min_m);
        if let Some(rule) = self.config.blacklist {
            self.blacklist
                .drop_covered(candidates, &self.frontiers, &rule);
        }
        self.keep_current_target(candidates);
        if let Some(rule) = self.config.blacklist {
            let (list, frontiers) = (&mut self.blacklist, &self.frontiers);
            let known = self.grid.resolved_count(&self.config.thresholds);
            while let Some(best) = candidates.first() {
                // A loop closure is judged by the graph, not by the map's growth.
                if best.close_loop.is_some() {
                    break;
                }
                if !list.judge(best.target, known, self.decisions + 1, &rule) {
                    break;
                }
                list.drop_covered(candidates, frontiers, &rule);
            }
            if candidates.is_empty() {
                return Err(StopReason::AllBlacklisted);
            }
        }
        Ok(())
    }

    /// Select: stop when the best gain per metre is below `ε`; otherwise adopt
    /// the first candidate's path.
    fn select(&mut self, mut d: Decision, candidates: Vec<Candidate>, nav: &NavField) -> Decision {
        let res = self.grid.resolution();
        let best_rate = candidates
            .iter()
            .map(|c| gain_rate(c, res))
            .fold(f64::NEG_INFINITY, f64::max);
        d.best_rate = Some(best_rate);
        if best_rate < self.config.epsilon {
            d.candidates = candidates;
            d.stop = Some(StopReason::GainRate);
            return d;
        }
        let best = &candidates[0];
        let target = self.grid.index(best.target[0], best.target[1]);
        let path = nav.path_to(target);
        self.adopt_path(&path, Some(best.heading));
        d.chosen = Some(0);
        d.close_loop = best.close_loop;
        d.target = Some(best.target);
        d.path = self.path();
        d.candidates = candidates;
        d
    }

    /// Hysteresis: at a replan, the candidate aiming where the robot is
    /// already driving (its target within `target_radius` cells of the
    /// current goal) goes first unless the best beats it by the margin.
    fn keep_current_target(&self, candidates: &mut Vec<Candidate>) {
        let margin = self.config.hysteresis_bits;
        let Some(&goal) = self.path.first() else {
            return;
        };
        if margin <= 0.0 || candidates.is_empty() {
            return;
        }
        let (gx, gy) = self.grid.xy(goal);
        let r = self.config.target_radius;
        if let Some(k) = candidates.iter().position(|c| near(c.target, [gx, gy], r)) {
            if k > 0 && candidates[0].utility < candidates[k].utility + margin {
                let current = candidates.remove(k);
                candidates.insert(0, current);
            }
        }
    }

    pub(super) fn limits_reached(&self) -> Option<StopReason> {
        if self.distance >= self.config.budget_m {
            Some(StopReason::Budget)
        } else if self.steps >= self.config.max_steps {
            Some(StopReason::StepCap)
        } else {
            None
        }
    }

    /// `path` runs from the robot's cell to the target, both included.
    fn adopt_path(&mut self, path: &[usize], arrival_heading: Option<f64>) {
        self.path.clear();
        self.path.extend(path.iter().skip(1).rev());
        self.arrival_heading = arrival_heading;
    }

    /// The lawnmower's next leg (the rule is in `lawnmower`).
    fn lawnmower_leg(&mut self, d: &mut Decision) {
        let th = self.config.thresholds;
        let leg = self.lawnmower.leg(
            &self.grid,
            self.cell,
            &th,
            self.consecutive_stall,
            self.config.max_stall,
        );
        match leg {
            Some(leg) => {
                d.target = Some(leg.target);
                self.adopt_path(&leg.path, leg.arrival_heading);
                d.path = self.path();
            }
            None => {
                d.target = None;
                d.stop = Some(StopReason::SweepDone);
            }
        }
    }

    /// Whether the current target still has a frontier cell within
    /// `target_radius + 1` cells. A target whose frontier has been cleared
    /// on the way is not worth finishing the drive for.
    pub(super) fn target_still_open(&self) -> bool {
        let Some(&goal) = self.path.first() else {
            return false;
        };
        let r = self.config.target_radius as i64 + 1;
        frontier_near(&self.grid, goal, r, &self.config.thresholds)
    }
}
