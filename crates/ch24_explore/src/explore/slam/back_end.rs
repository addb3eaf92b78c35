//! The pose graph under the map: dead reckoning, keyframes, loop closures and
//! the map rebuilt from optimized poses.
//!
//! A `slam` run keeps two poses. The **true** pose is where the robot really
//! is: it follows each commanded motion with seeded odometry noise. The
//! **estimate** is dead-reckoned: it moves exactly as commanded. The robot
//! plans in its map, so it never drives into a wall it has mapped; the true
//! robot is not stopped by a wall its drift takes it into (it would bump and
//! slide; the simulation has no contact model), and its scan from there sees
//! that wall. Scans are cast from the true pose through the true
//! world and painted into the map at the estimate, so drift smears the walls.
//!
//! Every `keyframe_m` metres (and at the end of each path) the estimate
//! becomes a node of a [`PoseGraph`], joined to the previous node by an
//! odometry factor whose Ω is the inverse of the motion noise accumulated
//! since (the sum of the steps' variances, per axis). A new node looks for a
//! loop closure: the simulated scan matcher takes the old nodes (at least
//! `closure_gap` nodes back) within `closure_radius_m` of its estimate, and
//! accepts the one whose scan's hit cells best overlap the new scan's (each
//! hit within one cell of one of the other's), if the overlap reaches
//! `closure_overlap`, and if `closure_every` nodes have passed since the last
//! closure (one revisit is one closure, not one per keyframe). Its factor measures the **true** relative pose of the
//! two nodes perturbed by `closure_sigmas`: the matcher is simulated, and a
//! real one would estimate that pose from the two scans. On a closure the
//! graph is optimized by the crate's Gauss–Newton and the map is rebuilt from
//! the stored scans at the optimized poses: the reader sees it snap back.

use crate::dopt::{
    information_factor_with, noisy_measurement, optimize, rms_position_error, FactorKind,
    FactorMethod, GaussNewton, Pose2, PoseGraph,
};
use crate::explore::{
    integrate_scan, integrate_scan_into, Beam, CellClass, ClassThresholds, InverseModel, OccGrid,
    Pose, Scan, ScanScratch, SlamParams, World,
};
use crate::rng::SeededRng;

use super::recast::{directions, recast, same_bearings, Direction};

/// The Gauss–Newton run after each loop closure (warm-started, so a few
/// iterations suffice; the tolerance is far below a cell).
const OPTIMIZER: GaussNewton = GaussNewton {
    max_iterations: 10,
    step_tolerance: 1e-7,
};

/// A scan kept to rebuild the map: its node, its pose relative to that node,
/// and its beams (bearing, range, hit).
#[derive(Clone, Debug)]
struct StoredScan {
    node: usize,
    offset: Pose2,
    max_range: f64,
    beams: Vec<Beam>,
}

/// Motion since the last node: where the estimate is relative to it, how far
/// it drove, and the accumulated variance per axis.
#[derive(Clone, Copy, Debug)]
struct SinceNode {
    offset: Pose2,
    distance: f64,
    variance: [f64; 3],
}

impl SinceNode {
    fn zero() -> Self {
        Self {
            offset: Pose2::identity(),
            distance: 0.0,
            variance: [0.0; 3],
        }
    }
}

/// One loop closure, as the widget draws it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closure {
    /// The old node.
    pub from: usize,
    /// The new node that re-observed it.
    pub to: usize,
    /// How far the optimization moved the node it moved most, metres.
    pub correction_m: f64,
}

/// The SLAM back-end of one run.
#[derive(Clone, Debug)]
pub struct Slam {
    params: SlamParams,
    rng: SeededRng,
    truth: Pose2,
    estimate: Pose2,
    graph: PoseGraph,
    /// The true pose of each node.
    node_truth: Vec<Pose2>,
    /// The scan taken at each node (index into `scans`).
    node_scan: Vec<usize>,
    since: SinceNode,
    scans: Vec<StoredScan>,
    closures: Vec<Closure>,
    /// The true pose at every scan, for the widget's faint true trajectory.
    true_path: Vec<Pose2>,
    /// The last scan's bearings with their cosines and sines: a scan with
    /// the same bearings (every scan, unless windows drop the beams that meet
    /// glass) is recast with two trigonometric calls, not two per beam.
    directions: Vec<Direction>,
    /// Each node's hit cells at its estimate, computed on first use and
    /// kept until an optimization moves the estimates.
    hits: Vec<Option<Vec<usize>>>,
    stamp: Vec<u32>,
    stamp_now: u32,
}

/// Seeds the back-end's stream apart from the sensor's, so that the same seed
/// gives the same range noise in both modes until the paths part.
const STREAM: u64 = 0x5eed_0d0e_7e41_0000;

impl Slam {
    /// Starts at `start` (estimate = truth), node 0 the graph's gauge.
    pub fn new(start: Pose2, params: SlamParams, seed: u64) -> Self {
        Self {
            params,
            rng: SeededRng::new(seed ^ STREAM),
            truth: start,
            estimate: start,
            graph: PoseGraph::new(start),
            node_truth: vec![start],
            node_scan: Vec::new(),
            since: SinceNode::zero(),
            scans: Vec::new(),
            closures: Vec::new(),
            true_path: Vec::new(),
            directions: Vec::new(),
            hits: Vec::new(),
            stamp: Vec::new(),
            stamp_now: 0,
        }
    }

    pub fn params(&self) -> &SlamParams {
        &self.params
    }
    pub fn estimate(&self) -> Pose2 {
        self.estimate
    }
    pub fn truth(&self) -> Pose2 {
        self.truth
    }
    pub fn graph(&self) -> &PoseGraph {
        &self.graph
    }
    pub fn node_truth(&self) -> &[Pose2] {
        &self.node_truth
    }
    pub fn closures(&self) -> &[Closure] {
        &self.closures
    }
    pub fn true_path(&self) -> &[Pose2] {
        &self.true_path
    }
    /// Metres driven since the last node.
    pub fn since_node_m(&self) -> f64 {
        self.since.distance
    }

    /// Executes a commanded motion that takes the estimate to `target`.
    /// Returns the commanded distance, metres.
    pub fn drive(&mut self, target: Pose2) -> f64 {
        let command = self.estimate.between(&target);
        let d = libm::hypot(command.x, command.y);
        let s = self.params.odometry.sigmas(d, command.theta);
        let noise = Pose2::new(
            self.rng.normal(s[0]),
            self.rng.normal(s[1]),
            self.rng.normal(s[2]),
        );
        self.truth = self
            .truth
            .compose(&Pose2::new(command.x, command.y, command.theta))
            .compose(&noise);
        self.estimate = target;
        self.since.offset = self.since.offset.compose(&command);
        self.since.distance += d;
        for (v, s) in self.since.variance.iter_mut().zip(s) {
            *v += s * s;
        }
        d
    }

    /// Makes the estimate a node if the robot has driven `keyframe_m` since the
    /// last one, or if `arrived` and it has driven a third of that (a shorter
    /// tail joins the next keyframe: a factor over millimetres would dwarf
    /// every other). Returns the new node.
    pub fn keyframe(&mut self, arrived: bool) -> Option<usize> {
        let due = self.since.distance >= self.params.keyframe_m
            || (arrived && self.since.distance >= self.params.keyframe_m / 3.0);
        if !due {
            return None;
        }
        let [vx, vy, vt] = self.since.variance;
        let omega =
            crate::dopt::information_from_sigmas(f64::sqrt(vx), f64::sqrt(vy), f64::sqrt(vt))
                .ok()?;
        let last = self.graph.node_count() - 1;
        let node = self.graph.add_node(self.estimate);
        self.graph
            .add_factor(last, node, self.since.offset, omega, FactorKind::Odometry)
            .ok()?;
        self.node_truth.push(self.truth);
        self.since = SinceNode::zero();
        Some(node)
    }

    /// Paints `scan` (cast from the true pose) into `grid` at the estimate and
    /// keeps it. The grid's footprint cell is the estimate's.
    pub fn integrate(
        &mut self,
        grid: &mut OccGrid,
        scan: &Scan,
        model: &InverseModel,
        scratch: &mut ScanScratch,
    ) {
        let node = self.graph.node_count() - 1;
        if self.node_scan.len() < self.graph.node_count() {
            self.node_scan.push(self.scans.len());
        }
        self.scans.push(StoredScan {
            node,
            offset: self.since.offset,
            max_range: scan.max_range,
            beams: scan.beams.clone(),
        });
        self.true_path.push(self.truth);
        if !same_bearings(&self.directions, &scan.beams) {
            self.directions = directions(&scan.beams);
        }
        let at = to_pose(&self.estimate);
        let scan = recast(grid, &at, scan.max_range, &scan.beams, &self.directions);
        integrate_scan(grid, &scan, model, scratch);
    }

    /// The simulated scan matcher at node `node`: the best old node to close a
    /// loop with, if any. Adds the factor, optimizes, and returns the closure.
    pub fn close_loop(&mut self, grid: &OccGrid, node: usize) -> Option<Closure> {
        let p = self.params;
        if node < p.closure_gap {
            return None;
        }
        if self
            .closures
            .last()
            .is_some_and(|c| c.to + p.closure_every > node)
        {
            return None;
        }
        let here = self.graph.nodes()[node].estimate;
        let mut hits = std::mem::take(&mut self.hits);
        hits.resize(self.graph.node_count(), None);
        let mine = self.hit_cells(grid, node, &mut hits).to_vec();
        let mut best: Option<(usize, f64)> = None;
        if !mine.is_empty() {
            self.begin_stamp(grid.len());
            for j in 0..=node - p.closure_gap {
                let there = self.graph.nodes()[j].estimate;
                if here.distance(&there) > p.closure_radius_m {
                    continue;
                }
                let theirs = self.hit_cells(grid, j, &mut hits);
                if theirs.is_empty() {
                    continue;
                }
                let overlap = self.overlap(grid, &mine, theirs);
                if overlap >= p.closure_overlap && best.is_none_or(|(_, o)| overlap > o) {
                    best = Some((j, overlap));
                }
            }
        }
        self.hits = hits;
        let (from, _) = best?;
        let truth = self.node_truth[from].between(&self.node_truth[node]);
        let z = noisy_measurement(&truth, &p.closure_sigmas, &mut self.rng);
        let omega = p.closure_sigmas.information().ok()?;
        self.graph
            .add_factor(from, node, z, omega, FactorKind::LoopClosure)
            .ok()?;
        let before = self.graph.estimates();
        let mut correction_m = 0.0;
        if let Ok(report) = optimize(&self.graph, &OPTIMIZER) {
            if self.graph.set_estimates(&report.estimates).is_ok() {
                self.hits.clear();
                let last = self.graph.nodes()[self.graph.node_count() - 1].estimate;
                self.estimate = last.compose(&self.since.offset);
                correction_m = before
                    .iter()
                    .zip(&report.estimates)
                    .map(|(a, b)| a.distance(b))
                    .fold(0.0, f64::max);
            }
        }
        let c = Closure {
            from,
            to: node,
            correction_m,
        };
        self.closures.push(c);
        Some(c)
    }

    /// Repaints `grid` (blank, at its clamp) from every stored scan at its
    /// node's current estimate. The log odds are summed apart and set once
    /// at the end (the same values, cell by cell, as painting the grid).
    pub fn rebuild(&self, grid: &mut OccGrid, model: &InverseModel, scratch: &mut ScanScratch) {
        let clamp = grid.clamp();
        let mut log_odds = vec![0.0; grid.len()];
        for s in &self.scans {
            let at = to_pose(&self.graph.nodes()[s.node].estimate.compose(&s.offset));
            let (x, y) = grid.world_to_cell([at.x, at.y]);
            if let Some(i) = grid.index_checked(x, y) {
                log_odds[i] = -clamp;
            }
            let scan = recast(grid, &at, s.max_range, &s.beams, &self.directions);
            integrate_scan_into(&mut log_odds, grid, &scan, model, scratch);
        }
        for (i, l) in log_odds.into_iter().enumerate() {
            grid.set_log_odds(i, l);
        }
    }

    /// The grid cells of the hits of node `node`'s scan, at its estimate:
    /// from `hits` if computed since the estimates last moved.
    fn hit_cells<'h>(
        &self,
        grid: &OccGrid,
        node: usize,
        hits: &'h mut [Option<Vec<usize>>],
    ) -> &'h [usize] {
        // A node without its scan yet has no hits, and is not remembered so.
        let Some(&k) = self.node_scan.get(node) else {
            return &[];
        };
        hits[node].get_or_insert_with(|| self.cells_hit(grid, k))
    }

    /// The grid cells of the hits of stored scan `k`, at its node's estimate.
    fn cells_hit(&self, grid: &OccGrid, k: usize) -> Vec<usize> {
        let s = &self.scans[k];
        let at = self.graph.nodes()[s.node].estimate.compose(&s.offset);
        s.beams
            .iter()
            .filter(|b| b.hit)
            .filter_map(|b| {
                let a = at.theta + b.bearing;
                let x = at.x + b.range * libm::cos(a);
                let y = at.y + b.range * libm::sin(a);
                let (cx, cy) = grid.world_to_cell([x, y]);
                grid.index_checked(cx, cy)
            })
            .collect()
    }

    fn begin_stamp(&mut self, n: usize) {
        if self.stamp.len() != n {
            self.stamp = vec![0; n];
            self.stamp_now = 0;
        }
    }

    /// The fraction of `mine` within one cell of a cell of `theirs`.
    fn overlap(&mut self, grid: &OccGrid, mine: &[usize], theirs: &[usize]) -> f64 {
        self.stamp_now = self.stamp_now.wrapping_add(1);
        if self.stamp_now == 0 {
            self.stamp.fill(0);
            self.stamp_now = 1;
        }
        let now = self.stamp_now;
        for &c in theirs {
            let (x, y) = grid.xy(c);
            for dy in -1i64..=1 {
                for dx in -1i64..=1 {
                    if let Some(i) = grid.index_checked(x as i64 + dx, y as i64 + dy) {
                        self.stamp[i] = now;
                    }
                }
            }
        }
        let shared = mine.iter().filter(|&&c| self.stamp[c] == now).count();
        shared as f64 / mine.len() as f64
    }

    /// RMS position error of the nodes' estimates against their true poses, metres.
    pub fn trajectory_error_m(&self) -> f64 {
        rms_position_error(&self.graph.estimates(), &self.node_truth).unwrap_or(f64::NAN)
    }

    /// ln Dopt of the graph, nats per degree of freedom (`None` before the first free node).
    pub fn ln_d_opt(&self) -> Option<f64> {
        if self.graph.free_node_count() == 0 {
            return None;
        }
        let f = information_factor_with(&self.graph, FactorMethod::Sparse).ok()?;
        Some(f.log_det() / self.graph.dim() as f64)
    }
}

/// Cells the map classifies as free or occupied where the world disagrees
/// (unknown cells are unmapped, not wrong).
pub fn map_error_cells(grid: &OccGrid, world: &World, th: &ClassThresholds) -> usize {
    (0..grid.len())
        .filter(|&i| {
            let (x, y) = grid.xy(i);
            let wall = world.is_wall(x as i64, y as i64);
            match grid.classify(i, th) {
                CellClass::Free => wall,
                CellClass::Occupied => !wall,
                CellClass::Unknown => false,
            }
        })
        .count()
}

fn to_pose(p: &Pose2) -> Pose {
    Pose {
        x: p.x,
        y: p.y,
        heading: p.theta,
    }
}
