//! The exploration loop: identify, select, execute — one cell at a time.
//!
//! [`Explorer`] is driven step by step (the browser widget calls
//! [`Explorer::step`] once per animation tick) or to the end
//! ([`Explorer::run_to_end`]). Each step moves the robot one cell along its
//! current path, or rescans in place when the chosen target is the cell it
//! stands on, then takes a scan and appends a [`TracePoint`].
//!
//! Decisions (frontier policies): find the frontier regions, expand the
//! navigation field from the robot, score one candidate per reachable region,
//! then either stop or adopt the best candidate's path. A fresh decision is
//! made when the path runs out, and also after `replan_every` steps if the
//! target no longer has a frontier cell near it (it was cleared on the way).
//! When every region is smaller than `min_frontier_size`, the small ones are
//! used rather than declaring the map finished.
//!
//! The cell under the robot is set free (to the clamp) before each scan: the
//! robot is standing on it. With the timid default inverse model the very
//! first decision is therefore "rescan here" (C = 0), the stall in miniature.
//!
//! The stall proper comes from the target rule (the chapter's
//! `nearest_reachable(representative, 4)`: the *cheapest* reachable cell
//! within `target_radius` cells of the representative). Once the robot stands
//! within that radius of a region's representative, that region's target is
//! the cell under the wheels, at `C = 0`. With `w_I = 0` nothing outranks
//! it, yet standing there need not resolve the region: its unknown cells may
//! lie beyond the representative on the far side of a wall (the radius is
//! measured in cells, not along a path), round a door jamb, or in the
//! sensor's blind sector: outside what one scan from that cell can see. So nearest-frontier rescans in place
//! (`TracePoint::stalled`) until `max_stall` ends the run with frontiers
//! still on the map. The utility policy sees the same candidate with its
//! expected gain `I` scored at that pose; a rescan that cannot see the
//! region is worth little, and a candidate elsewhere wins.
//!
//! Stop rules, checked at each decision (and the first two before each move):
//! * `Budget` — distance travelled reached `budget_m`;
//! * `StepCap` — `max_steps` steps taken (moves and in-place rescans);
//! * `NoFrontiers` — no frontier region is left on the map;
//! * `Unreachable` — frontier regions remain, none with a reachable target
//!   (what an over-inflated map reports as completion);
//! * `AllBlacklisted` — frontier regions remain, every reachable one on the
//!   blacklist (when it is on, see [`crate::explore::Blacklist`]);
//! * `GainRate` — the best `I / C` over the candidates is below `ε`. A
//!   candidate under the wheels has `C ≈ 0`; its cost is floored at one cell
//!   (the grid resolution) so the rate stays finite and "I bits for one step";
//! * `Stalled` — more than `max_stall` consecutive in-place rescans (the
//!   nearest-frontier stall: the cheapest frontier is where the robot stands,
//!   and rescanning does not clear it);
//! * `SweepDone` — the lawnmower ran out of waypoints.

use crate::explore::planning::Lawnmower;
use crate::explore::run::{recent_rate, DecisionRow};
use crate::explore::slam::Localizer;
use crate::explore::InfoGainEstimator;
use crate::explore::World;
use crate::explore::{detect_frontiers, Blacklist, Listed};
use crate::explore::{Candidate, Frontier, Pose, ScanScratch, Slam};
use crate::explore::{Config, Decision, OccGrid, Policy, StopReason, Summary, TracePoint};
use crate::rng::SeededRng;

/// The explorer: true world, belief, robot, and the loop's state.
#[derive(Clone, Debug)]
pub struct Explorer {
    pub(super) world: World,
    pub(super) config: Config,
    pub(super) seed: u64,
    pub(super) rng: SeededRng,
    pub(super) grid: OccGrid,
    pub(super) cell: usize,
    pub(super) heading: f64,
    /// Remaining path, stored reversed (next cell last).
    pub(super) path: Vec<usize>,
    pub(super) arrival_heading: Option<f64>,
    pub(super) frontiers: Vec<Frontier>,
    pub(super) decision: Option<Decision>,
    /// Every decision made, in order (the decision log).
    pub(super) log: Vec<DecisionRow>,
    pub(super) trace: Vec<TracePoint>,
    pub(super) stop: Option<StopReason>,
    pub(super) distance: f64,
    pub(super) steps: usize,
    pub(super) stall_steps: usize,
    pub(super) consecutive_stall: usize,
    pub(super) decisions: usize,
    pub(super) since_decide: usize,
    /// The step count when the last decision was made: a decision made
    /// before a step (as the widget shows the first one) is that step's.
    pub(super) decided_at: Option<usize>,
    pub(super) lawnmower: Lawnmower,
    pub(super) initial_entropy: f64,
    pub(super) scan_scratch: ScanScratch,
    pub(super) gain: InfoGainEstimator,
    pub(super) blacklist: Blacklist,
    /// How the robot knows where it is: ideally, or by a pose graph.
    pub(super) localizer: Localizer,
}

impl Explorer {
    /// Drops the robot at the world's start with a virgin map and takes the
    /// first scan (facing +x).
    pub fn new(world: World, config: Config, seed: u64) -> Result<Self, String> {
        config.validate()?;
        let grid = world
            .blank_grid()
            .with_clamp(config.clamp)
            .with_thresholds(config.thresholds);
        let (sx, sy) = world.start();
        let cell = grid.index(sx, sy);
        let lawnmower = Lawnmower::new(&world, &config);
        let initial_entropy = grid.entropy_bits();
        let localizer = Localizer::new(config.localization, &grid, (sx, sy), config.slam, seed);
        let mut e = Self {
            world,
            config,
            seed,
            rng: SeededRng::new(seed),
            grid,
            cell,
            heading: 0.0,
            path: Vec::new(),
            arrival_heading: None,
            frontiers: Vec::new(),
            decision: None,
            log: Vec::new(),
            trace: Vec::new(),
            stop: None,
            distance: 0.0,
            steps: 0,
            stall_steps: 0,
            consecutive_stall: 0,
            decisions: 0,
            since_decide: 0,
            decided_at: None,
            lawnmower,
            initial_entropy,
            scan_scratch: ScanScratch::default(),
            gain: InfoGainEstimator::new(),
            blacklist: Blacklist::default(),
            localizer,
        };
        e.scan();
        e.record(false);
        Ok(e)
    }

    // ---- accessors ------------------------------------------------------

    pub fn world(&self) -> &World {
        &self.world
    }
    pub fn config(&self) -> &Config {
        &self.config
    }
    pub fn seed(&self) -> u64 {
        self.seed
    }
    pub fn grid(&self) -> &OccGrid {
        &self.grid
    }
    /// The robot's pose as it believes it (cell centre and heading; the SLAM
    /// estimate, which an optimization can move off the centre).
    pub fn pose(&self) -> Pose {
        self.localizer.pose(&self.grid, self.cell, self.heading)
    }
    /// The SLAM back-end (`None` with ideal localization).
    pub fn slam(&self) -> Option<&Slam> {
        self.localizer.slam()
    }
    /// The robot's cell `[x, y]`.
    pub fn robot_cell(&self) -> [usize; 2] {
        let (x, y) = self.grid.xy(self.cell);
        [x, y]
    }
    /// Remaining path, next cell first, `[x, y]`.
    pub fn path(&self) -> Vec<[usize; 2]> {
        self.path
            .iter()
            .rev()
            .map(|&i| {
                let (x, y) = self.grid.xy(i);
                [x, y]
            })
            .collect()
    }
    /// Frontier regions found by the last decision (frontier policies).
    pub fn frontiers(&self) -> &[Frontier] {
        &self.frontiers
    }
    /// Frontier regions of the current map, computed now (any policy).
    pub fn current_frontiers(&self) -> Vec<Frontier> {
        detect_frontiers(
            &self.grid,
            &self.config.thresholds,
            self.config.min_frontier_size,
        )
    }
    /// Candidates of the last decision, the chosen one first (the best, unless
    /// hysteresis kept the current target).
    pub fn candidates(&self) -> &[Candidate] {
        self.decision.as_ref().map_or(&[], |d| &d.candidates)
    }
    pub fn last_decision(&self) -> Option<&Decision> {
        self.decision.as_ref()
    }
    pub fn trace(&self) -> &[TracePoint] {
        &self.trace
    }
    pub fn stop_reason(&self) -> Option<StopReason> {
        self.stop
    }
    pub fn is_done(&self) -> bool {
        self.stop.is_some()
    }
    pub fn distance_m(&self) -> f64 {
        self.distance
    }
    pub fn steps(&self) -> usize {
        self.steps
    }
    /// Steps spent rescanning in place because the target was under the wheels.
    pub fn stall_steps(&self) -> usize {
        self.stall_steps
    }
    pub fn decisions(&self) -> usize {
        self.decisions
    }
    /// Targets the blacklist has listed (empty when it is off).
    /// Every decision made so far, one row each (see [`decisions_csv`](crate::explore::decisions_csv)).
    pub fn decision_log(&self) -> &[DecisionRow] {
        &self.log
    }
    pub fn blacklisted(&self) -> &[Listed] {
        self.blacklist.listed()
    }
    pub fn initial_entropy_bits(&self) -> f64 {
        self.initial_entropy
    }

    // ---- execute (the decision is in `decision.rs`) ---------------------

    /// Execute: one move along the path (or an in-place rescan), then a scan.
    /// Returns `false` once the run has stopped.
    pub fn step(&mut self) -> bool {
        if self.stop.is_some() {
            return false;
        }
        if let Some(r) = self.limits_reached() {
            self.halt(r);
            return false;
        }
        // By default a target is pursued until its frontier clears; with
        // hysteresis the robot re-scores every `replan_every` steps and keeps
        // its target unless another beats it by the margin.
        let replan = self.config.policy != Policy::Lawnmower
            && self.since_decide >= self.config.replan_every.max(1)
            && (self.config.hysteresis_bits > 0.0 || !self.target_still_open());
        // A decision already made since the last step (by `decide`) is this
        // step's: deciding again would count it twice and judge it twice.
        let decided = self.decided_at == Some(self.steps);
        if (self.path.is_empty() || replan) && !decided {
            self.decide();
            if self.stop.is_some() {
                return false;
            }
        }
        let stalled = match self.path.pop() {
            Some(next) => {
                self.drive_to(next);
                self.consecutive_stall = 0;
                false
            }
            None => {
                // The target is the cell under the wheels: turn and rescan.
                if let Some(h) = self.arrival_heading {
                    self.turn_to(h);
                }
                self.stall_steps += 1;
                self.consecutive_stall += 1;
                true
            }
        };
        self.steps += 1;
        self.since_decide += 1;
        let node = self.localizer.keyframe(self.path.is_empty());
        self.scan();
        if let Some(node) = node {
            self.close_loop(node);
        }
        self.record(stalled);
        if stalled
            && self.config.policy != Policy::Lawnmower
            && self.consecutive_stall > self.config.max_stall
        {
            self.halt(StopReason::Stalled);
            return false;
        }
        true
    }

    /// Steps until a stop rule fires, then summarises.
    pub fn run_to_end(&mut self) -> Summary {
        while self.step() {}
        self.summary()
    }

    /// One move to the neighbouring cell `next`, facing along the move; then,
    /// at the path's end, the turn to the arrival heading.
    fn drive_to(&mut self, next: usize) {
        let (metres, heading) = self.localizer.drive(&self.grid, self.cell, next);
        self.distance += metres;
        self.heading = heading;
        self.cell = next;
        if self.path.is_empty() {
            if let Some(h) = self.arrival_heading {
                self.turn_to(h);
            }
        }
    }

    /// Turns in place to `heading` (with SLAM, a commanded rotation with noise).
    pub(super) fn turn_to(&mut self, heading: f64) {
        self.heading = self.localizer.turn(heading);
    }

    /// With SLAM, a loop closure at the new node that moved the graph: the map
    /// has been rebuilt from the optimized poses, and the robot, now somewhere
    /// else on it, plans afresh.
    fn close_loop(&mut self, node: usize) {
        let Some(e) = self.localizer.close_loop(
            &mut self.grid,
            node,
            &self.config.inverse,
            &mut self.scan_scratch,
        ) else {
            return;
        };
        let (x, y) = self.grid.world_to_cell([e.x, e.y]);
        let (w, h) = (self.grid.width() as i64 - 1, self.grid.height() as i64 - 1);
        self.cell = self
            .grid
            .index(x.clamp(0, w) as usize, y.clamp(0, h) as usize);
        self.heading = e.theta;
        self.path.clear();
    }

    fn scan(&mut self) {
        // The footprint: the robot is standing on this cell, so it is free.
        let clamp = self.grid.clamp();
        self.grid.set_log_odds(self.cell, -clamp);
        let believed = self.pose();
        self.localizer.scan(
            &self.world,
            &mut self.grid,
            believed,
            &self.config.sensor,
            &self.config.inverse,
            &mut self.rng,
            &mut self.scan_scratch,
        );
    }

    fn record(&mut self, stalled: bool) {
        let h = self.grid.entropy_bits();
        let cleared = self.initial_entropy - h;
        let recent_bits_per_metre = recent_rate(&self.trace, self.distance, h);
        self.trace.push(TracePoint {
            step: self.steps,
            distance_m: self.distance,
            entropy_bits: h,
            cells_resolved: self.grid.resolved_fraction(&self.config.thresholds),
            bits_per_metre: if self.distance > 0.0 {
                cleared / self.distance
            } else {
                0.0
            },
            recent_bits_per_metre,
            stalled,
        });
    }

    /// Bits that count as "mapped": 5/6 of the initial entropy (4000 of 4800).
    pub fn target_bits(&self) -> f64 {
        self.initial_entropy * 5.0 / 6.0
    }
}

#[cfg(test)]
#[path = "explorer_tests.rs"]
mod tests;
