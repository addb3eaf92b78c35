//! The simulated range finder and the inverse sensor model that paints it
//! into the log-odds grid.
//!
//! The simulator casts each beam through the *true* world with Bresenham and
//! perturbs the range of a hit with seeded Gaussian noise. The inverse model
//! then walks the beam again through the *belief*: every cell before the
//! measured end gets free evidence, the end cell gets occupied evidence when
//! the beam hit something, and a beam that flew to `max_range` marks nothing
//! occupied. Within one scan each cell is updated at most once, endpoints
//! first, so a wall cell grazed by one beam and hit by another reads as a hit.
//!
//! The planner does not use this model. It sees the sensor only through
//! [`SensingParams`]: beam count, field of view, range and one reliability
//! number `q`.

use serde::Serialize;

use crate::explore::grid::{bresenham, slot_of};
use crate::explore::World;
use crate::explore::{LineTable, OccGrid};
use crate::rng::SeededRng;

/// Where the robot is and which way it faces (metres, radians from +x to +y).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Pose {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
}

impl Pose {
    /// Standing at the centre of grid cell `(x, y)`, facing `heading`.
    pub fn at_cell(grid: &OccGrid, (x, y): (usize, usize), heading: f64) -> Self {
        let [x, y] = grid.cell_center(x, y);
        Self { x, y, heading }
    }
}

/// The simulated range finder.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RangeSensor {
    pub n_beams: usize,
    /// Field of view, radians, centred on the heading.
    pub fov: f64,
    /// Metres.
    pub max_range: f64,
    /// Standard deviation of the range noise on a hit, metres.
    pub noise_sigma: f64,
}

impl Default for RangeSensor {
    fn default() -> Self {
        Self {
            n_beams: 61,
            fov: 240.0_f64.to_radians(),
            max_range: 4.5,
            noise_sigma: 0.03,
        }
    }
}

impl RangeSensor {
    pub fn validate(&self) -> Result<(), String> {
        if self.n_beams == 0 || self.n_beams > 4096 {
            return Err(format!(
                "n_beams must be in 1..=4096 (got {})",
                self.n_beams
            ));
        }
        if !(self.fov.is_finite() && self.fov > 0.0 && self.fov <= 2.0 * core::f64::consts::PI) {
            return Err(format!("fov must be in (0, 2π] radians (got {})", self.fov));
        }
        if !(self.max_range.is_finite() && self.max_range > 0.0) {
            return Err(format!(
                "max_range must be positive (got {})",
                self.max_range
            ));
        }
        if !(self.noise_sigma.is_finite() && self.noise_sigma >= 0.0) {
            return Err(format!(
                "noise_sigma must be ≥ 0 (got {})",
                self.noise_sigma
            ));
        }
        Ok(())
    }
}

/// The sensor as the planner models it (the chapter's `SensingParams`). The
/// chapter calls the reliability `z_hit`; here it is `q`, the symbol of
/// [`cell_mutual_information`](crate::explore::cell_mutual_information)`(p, q)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SensingParams {
    /// Beams the planner casts from a candidate pose.
    pub n_beams: usize,
    /// Field of view they spread over, radians.
    pub fov: f64,
    /// Reach of each beam, metres.
    pub max_range: f64,
    /// Probability the inverse model calls one cell correctly.
    pub q: f64,
}

impl Default for SensingParams {
    /// The simulated sensor's geometry with only 12 beams: the planner's model
    /// is deliberately coarser than the estimator it feeds (and cheaper).
    fn default() -> Self {
        let s = RangeSensor::default();
        Self {
            n_beams: 12,
            fov: s.fov,
            max_range: s.max_range,
            q: 0.9,
        }
    }
}

impl SensingParams {
    pub fn validate(&self) -> Result<(), String> {
        RangeSensor {
            n_beams: self.n_beams,
            fov: self.fov,
            max_range: self.max_range,
            noise_sigma: 0.0,
        }
        .validate()?;
        if !(self.q > 0.5 && self.q <= 1.0) {
            return Err(format!("q must be in (0.5, 1] (got {})", self.q));
        }
        Ok(())
    }
}

/// Log-odds increments of the inverse sensor model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct InverseModel {
    /// Added to a cell a beam passed through (negative).
    pub l_free: f64,
    /// Added to the cell a beam ended on (positive).
    pub l_occ: f64,
}

impl Default for InverseModel {
    /// A deliberately timid model: −0.5 per pass leaves a virgin cell at
    /// p = 0.38 (still unknown), two passes make it free (p = 0.27); +1.0
    /// per hit makes it occupied (p = 0.73) at once. Multiples of 0.5 add
    /// exactly in binary, so a map holds few distinct log-odds values.
    fn default() -> Self {
        Self {
            l_free: -0.5,
            l_occ: 1.0,
        }
    }
}

impl InverseModel {
    pub fn validate(&self) -> Result<(), String> {
        if !(self.l_free.is_finite()
            && self.l_free < 0.0
            && self.l_occ.is_finite()
            && self.l_occ > 0.0)
        {
            return Err(format!(
                "inverse model needs l_free < 0 < l_occ (got {} and {})",
                self.l_free, self.l_occ
            ));
        }
        Ok(())
    }
}

/// Beam bearings relative to the heading: `n` evenly over the field of view
/// (a full circle is split into `n` equal sectors so no bearing repeats).
pub fn beam_bearing(k: usize, n: usize, fov: f64) -> f64 {
    if n <= 1 {
        return 0.0;
    }
    let full = fov >= 2.0 * core::f64::consts::PI - 1e-9;
    let step = if full {
        fov / n as f64
    } else {
        fov / (n - 1) as f64
    };
    -fov / 2.0 + k as f64 * step
}

/// The cell a beam of length `range` from `pose` ends in (may be off-grid).
pub fn beam_end(grid: &OccGrid, pose: &Pose, bearing: f64, range: f64) -> (i64, i64) {
    let theta = pose.heading + bearing;
    end_along(grid, pose, (libm::cos(theta), libm::sin(theta)), range)
}

/// [`beam_end`] with the cosine and sine of the beam's direction given.
fn end_along(grid: &OccGrid, pose: &Pose, (c, s): (f64, f64), range: f64) -> (i64, i64) {
    grid.world_to_cell([pose.x + range * c, pose.y + range * s])
}

/// [`beam_end`], with the directions' cosines and sines kept in `turns`.
pub(crate) fn beam_end_memo(
    grid: &OccGrid,
    pose: &Pose,
    bearing: f64,
    range: f64,
    turns: &mut Turns,
) -> (i64, i64) {
    end_along(grid, pose, turns.cos_sin(pose.heading + bearing), range)
}

/// `(cos θ, sin θ)` by the bits of θ, direct-mapped. A robot that drives the
/// grid's moves faces few headings, so its beams point in few directions
/// (85 % of the lookups in the 3 × 10 ablation are hits); a hit returns
/// exactly what `libm` would, so results do not depend on the memo.
#[derive(Clone, Debug)]
pub(crate) struct Turns {
    slots: Vec<(u64, f64, f64)>,
}

impl Turns {
    const SLOT_BITS: u32 = 10;

    pub(crate) fn cos_sin(&mut self, theta: f64) -> (f64, f64) {
        let bits = theta.to_bits();
        let slot = &mut self.slots[slot_of(bits, Self::SLOT_BITS)];
        if slot.0 != bits {
            *slot = (bits, libm::cos(theta), libm::sin(theta));
        }
        (slot.1, slot.2)
    }
}

impl Default for Turns {
    /// Every slot holds θ = +0, whose cosine and sine are exactly 1 and 0.
    fn default() -> Self {
        Self {
            slots: vec![(0.0f64.to_bits(), 1.0, 0.0); 1 << Self::SLOT_BITS],
        }
    }
}

/// One simulated beam.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Beam {
    pub bearing: f64,
    /// The cell at max range along the beam, where its Bresenham line ends.
    pub far: (i64, i64),
    /// Measured range, metres (noisy on a hit, `max_range` on a miss).
    pub range: f64,
    pub hit: bool,
}

/// One simulated scan.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Scan {
    pub pose: Pose,
    /// The sensor's max range, metres (where a beam's line ends).
    pub max_range: f64,
    pub beams: Vec<Beam>,
}

/// Casts every beam through the true world, along the lines of `scratch`'s
/// table. Randomness: one Gaussian draw per beam that hits, in beam order.
pub fn simulate_scan(
    world: &World,
    grid: &OccGrid,
    pose: &Pose,
    sensor: &RangeSensor,
    rng: &mut SeededRng,
    scratch: &mut ScanScratch,
) -> Scan {
    let origin = grid.world_to_cell([pose.x, pose.y]);
    let mut beams = Vec::with_capacity(sensor.n_beams);
    for k in 0..sensor.n_beams {
        let bearing = beam_bearing(k, sensor.n_beams, sensor.fov);
        let end = beam_end_memo(grid, pose, bearing, sensor.max_range, &mut scratch.turns);
        let hit = first_wall(world, &mut scratch.lines, origin, end);
        if hit.is_some_and(|(x, y)| world.is_glass(x, y)) {
            continue; // no echo: nothing to integrate
        }
        let beam = match hit {
            Some((hx, hy)) => {
                let centre = [
                    grid.origin()[0] + (hx as f64 + 0.5) * grid.resolution(),
                    grid.origin()[1] + (hy as f64 + 0.5) * grid.resolution(),
                ];
                let (dx, dy) = (centre[0] - pose.x, centre[1] - pose.y);
                let truth = f64::sqrt(dx * dx + dy * dy);
                let noisy = if sensor.noise_sigma > 0.0 {
                    truth + rng.normal(sensor.noise_sigma)
                } else {
                    truth
                };
                Beam {
                    bearing,
                    far: end,
                    range: noisy.clamp(0.0, sensor.max_range),
                    hit: true,
                }
            }
            None => Beam {
                bearing,
                far: end,
                range: sensor.max_range,
                hit: false,
            },
        };
        beams.push(beam);
    }
    Scan {
        pose: *pose,
        max_range: sensor.max_range,
        beams,
    }
}

/// The first wall (or cell off the map) on Bresenham's line from `from` to
/// `to`, after `from` itself. A line in reach is read from the table and
/// crossed in strides of the world's clearance: a line moves at most one cell
/// per axis a step, so from a cell `d` clear of every wall the next `d − 1`
/// cells of the line are floor, and the first that may not be is `d` on.
fn first_wall(
    world: &World,
    lines: &mut LineTable,
    from: (i64, i64),
    to: (i64, i64),
) -> Option<(i64, i64)> {
    let Some(line) = lines.line((to.0 - from.0, to.1 - from.1)) else {
        return bresenham(from, to)
            .skip(1)
            .find(|&(x, y)| world.is_wall(x, y));
    };
    let mut k = 1;
    while let Some(&(dx, dy)) = line.get(k) {
        let c = (from.0 + i64::from(dx), from.1 + i64::from(dy));
        match world.clearance(c.0, c.1) {
            0 => return Some(c),
            d => k += usize::from(d),
        }
    }
    None
}

/// Scratch space for [`simulate_scan`] and [`integrate_scan`]: a per-cell
/// stamp so that each cell is updated at most once per scan, without a hash
/// set, the scan's painted cells, and the beams' lines and directions, kept
/// from scan to scan.
#[derive(Clone, Debug, Default)]
pub struct ScanScratch {
    marks: Marks,
    /// Each hit beam's walk in pass 1, before its end cell (flat).
    walked: Vec<u32>,
    /// Per beam: whether pass 1 found its end, and its span of `walked`.
    ends: Vec<(bool, usize, usize)>,
    /// Per column and per row of the grid, the squared offset of its cell
    /// centres from the scan's pose along that axis.
    dx2: Vec<f64>,
    dy2: Vec<f64>,
    lines: LineTable,
    turns: Turns,
}

/// The cells one scan paints, each once.
#[derive(Clone, Debug, Default)]
struct Marks {
    stamp: Vec<u32>,
    current: u32,
    /// The cells the last rasterized scan paints, in order: (index, hit).
    painted: Vec<(u32, bool)>,
}

impl Marks {
    fn begin(&mut self, n: usize) {
        if self.stamp.len() != n {
            self.stamp = vec![0; n];
            self.current = 0;
        }
        self.current = self.current.wrapping_add(1);
        if self.current == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.current = 1;
        }
        self.painted.clear();
    }
    /// Paints cell `i` unless this scan has painted it already.
    fn paint(&mut self, i: usize, hit: bool) {
        if self.stamp[i] != self.current {
            self.stamp[i] = self.current;
            self.painted.push((i as u32, hit));
        }
    }
}

/// Paints a scan into the grid with the inverse model. Returns how many cells
/// changed their log odds.
///
/// Each beam is walked along the same Bresenham line the simulator cast (to
/// the max-range end); on a hit the walk ends at the first cell whose centre
/// lies within half a cell of the measured range, which is marked occupied.
/// With zero noise that is exactly the wall the simulator hit.
pub fn integrate_scan(
    grid: &mut OccGrid,
    scan: &Scan,
    model: &InverseModel,
    scratch: &mut ScanScratch,
) -> usize {
    rasterize(grid, scan, scratch);
    let mut changed = 0;
    for &(i, hit) in &scratch.marks.painted {
        let delta = if hit { model.l_occ } else { model.l_free };
        changed += usize::from(grid.update(i as usize, delta));
    }
    changed
}

/// What [`integrate_scan`] does to the log odds, into `log_odds` (one value
/// per cell of `grid`, clamped at its clamp as it would clamp them), leaving
/// the grid itself alone: for repainting a whole map from stored scans, where
/// the probabilities and entropies are needed only at the end.
pub fn integrate_scan_into(
    log_odds: &mut [f64],
    grid: &OccGrid,
    scan: &Scan,
    model: &InverseModel,
    scratch: &mut ScanScratch,
) {
    rasterize(grid, scan, scratch);
    for &(i, hit) in &scratch.marks.painted {
        let delta = if hit { model.l_occ } else { model.l_free };
        let l = &mut log_odds[i as usize];
        *l = grid.clamped(*l + delta);
    }
}

/// The cells a scan paints, each once and in the order painted, into
/// `scratch.marks.painted`: first every hit beam's end (a hit outranks another
/// beam's pass-through within one scan), then each beam's free cells up to
/// (not including) its end. Reads only the grid's geometry.
fn rasterize(grid: &OccGrid, scan: &Scan, scratch: &mut ScanScratch) {
    let ScanScratch {
        marks,
        walked,
        ends,
        dx2,
        dy2,
        lines,
        ..
    } = scratch;
    marks.begin(grid.len());
    walked.clear();
    ends.clear();
    let origin = grid.world_to_cell([scan.pose.x, scan.pose.y]);
    let half = 0.5 * grid.resolution();
    // Squared distance from the pose to the centre of a cell on the grid (the
    // walks visit no other): each axis's square is the same for a whole
    // column or row, so it is computed once per column and per row.
    let squares = |out: &mut Vec<f64>, n: usize, origin: f64, at: f64| {
        out.clear();
        out.extend((0..n).map(|k| {
            let d = origin + (k as f64 + 0.5) * grid.resolution() - at;
            d * d
        }));
    };
    squares(dx2, grid.width(), grid.origin()[0], scan.pose.x);
    squares(dy2, grid.height(), grid.origin()[1], scan.pose.y);
    let dist2 = |c: Cell| dx2[c.0 as usize] + dy2[c.1 as usize];
    let reach2 = |range: f64| {
        let r = (range - half).max(0.0);
        r * r
    };
    // Pass 1: each hit beam's end cell. The cells walked before it are kept:
    // pass 2 walks the same line from the origin to the same end.
    for b in &scan.beams {
        let mut end = false;
        let from = walked.len();
        if b.hit {
            let r2 = reach2(b.range);
            lines.walk(grid, origin, b.far, 1, |c, i| {
                if dist2(c) >= r2 {
                    end = true;
                    marks.paint(i, true);
                    return false;
                }
                walked.push(i as u32);
                true
            });
        }
        ends.push((end, from, walked.len()));
    }
    // Pass 2: free evidence up to (not including) the end.
    let origin_cell = grid.index_checked(origin.0, origin.1);
    for (b, &(end, from, to)) in scan.beams.iter().zip(ends.iter()) {
        if end {
            // The origin, then pass 1's walk (every cell of it in the grid).
            let Some(o) = origin_cell else {
                continue;
            };
            marks.paint(o, false);
            for &i in &walked[from..to] {
                marks.paint(i as usize, false);
            }
            continue;
        }
        let stop_short = b.hit;
        let r2 = reach2(b.range);
        lines.walk(grid, origin, b.far, 0, |c, i| {
            if stop_short && dist2(c) >= r2 {
                return false;
            }
            marks.paint(i, false);
            true
        });
    }
}

type Cell = (i64, i64);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::explore::{CellClass, ClassThresholds, RESOLUTION};

    fn corridor() -> World {
        World::from_ascii("##########\n#R.......#\n##########", RESOLUTION).unwrap()
    }

    #[test]
    fn the_first_wall_on_a_line_is_the_walks_in_reach_and_beyond() {
        let mut rng = SeededRng::new(17);
        let mut lines = LineTable::default();
        let mut worlds = vec![World::apartment(), World::apartment_with_windows()];
        for _ in 0..40 {
            let (w, h) = (1 + rng.below(90) as usize, 1 + rng.below(90) as usize);
            let density = rng.uniform() * 0.3;
            let wall = (0..w * h).map(|_| rng.uniform() < density).collect();
            if let Ok(world) = World::from_cells(w, h, 0.15, wall, (0, 0)) {
                worlds.push(world);
            }
        }
        let far = LineTable::REACH + 8;
        for world in &worlds {
            let (w, h) = (world.width() as i64, world.height() as i64);
            for _ in 0..2_000 {
                // Origins on the map and off it, ends in reach and beyond.
                let from = (
                    rng.below(w as u64 + 4) as i64 - 2,
                    rng.below(h as u64 + 4) as i64 - 2,
                );
                let reach = if rng.uniform() < 0.8 { 30 } else { far };
                let d = (
                    rng.below(2 * reach as u64 + 1) as i64 - reach,
                    rng.below(2 * reach as u64 + 1) as i64 - reach,
                );
                let to = (from.0 + d.0, from.1 + d.1);
                let walked = bresenham(from, to)
                    .skip(1)
                    .find(|&(x, y)| world.is_wall(x, y));
                assert_eq!(
                    first_wall(world, &mut lines, from, to),
                    walked,
                    "{from:?} to {to:?}"
                );
            }
        }
    }

    #[test]
    fn beam_down_a_corridor_marks_free_then_wall() {
        let world = corridor();
        let mut grid = world.blank_grid();
        let pose = Pose::at_cell(&grid, (1, 1), 0.0);
        let sensor = RangeSensor {
            n_beams: 1,
            fov: 0.1,
            max_range: 3.0,
            noise_sigma: 0.0,
        };
        let (mut rng, mut scratch) = (SeededRng::new(1), ScanScratch::default());
        let scan = simulate_scan(&world, &grid, &pose, &sensor, &mut rng, &mut scratch);
        assert!(scan.beams[0].hit);
        assert!((scan.beams[0].range - 8.0 * RESOLUTION).abs() < 1e-12);
        let th = ClassThresholds::default();
        // The default model is timid: one pass leaves a cell unknown, two make it free.
        integrate_scan(&mut grid, &scan, &InverseModel::default(), &mut scratch);
        assert_eq!(grid.classify(grid.index(4, 1), &th), CellClass::Unknown);
        integrate_scan(&mut grid, &scan, &InverseModel::default(), &mut scratch);
        for x in 1..9 {
            assert_eq!(
                grid.classify(grid.index(x, 1), &th),
                CellClass::Free,
                "x = {x}"
            );
        }
        assert_eq!(grid.classify(grid.index(9, 1), &th), CellClass::Occupied);
        assert_eq!(grid.classify(grid.index(5, 0), &th), CellClass::Unknown);
    }

    /// Painting scans into log odds apart gives the grid's own values, bit
    /// for bit, including beams that leave the grid and scans from its edge.
    #[test]
    fn painting_apart_gives_the_grids_log_odds() {
        let world = World::apartment();
        let mut grid = world.blank_grid();
        let mut apart = vec![0.0; grid.len()];
        let sensor = RangeSensor::default();
        let (mut rng, mut scratch) = (SeededRng::new(3), ScanScratch::default());
        // Scans from random cells (some at the edge, some in walls), then
        // with a model that was never validated (NaN evidence).
        let nan = InverseModel {
            l_occ: f64::NAN,
            ..InverseModel::default()
        };
        for (model, scans) in [(InverseModel::default(), 200), (nan, 20)] {
            for k in 0..scans {
                let x = rng.below(grid.width() as u64) as usize;
                let y = rng.below(grid.height() as u64) as usize;
                let pose = Pose::at_cell(&grid, (x, y), k as f64 * 0.37);
                let scan = simulate_scan(&world, &grid, &pose, &sensor, &mut rng, &mut scratch);
                integrate_scan_into(&mut apart, &grid, &scan, &model, &mut scratch);
                integrate_scan(&mut grid, &scan, &model, &mut scratch);
            }
            let same = grid.log_odds().iter().zip(&apart);
            assert!(same.clone().all(|(a, b)| a.to_bits() == b.to_bits()));
            assert!(!same.clone().any(|(a, _)| a.is_nan()));
            assert!(same.clone().any(|(&a, _)| a.abs() == grid.clamp()));
        }
    }

    /// The memo of directions returns libm's cosine and sine bit for bit:
    /// for the angles it starts with (+0), for −0, for NaN, for angles that
    /// share a slot and evict one another, and for repeats.
    #[test]
    fn remembered_directions_are_libms() {
        let mut turns = Turns::default();
        let mut rng = SeededRng::new(11);
        let mut angles = vec![0.0, -0.0, f64::NAN, 1e300, -7.5];
        angles.extend((0..3000).map(|_| rng.range(-10.0, 10.0)));
        // A few dozen headings' worth of repeats, as a robot on the grid sees.
        angles.extend((0..3000).map(|k| (k % 40) as f64 * 0.25 - 5.0));
        for &theta in angles.iter().chain(angles.iter().rev()) {
            let (c, s) = turns.cos_sin(theta);
            assert_eq!(c.to_bits(), libm::cos(theta).to_bits(), "cos {theta}");
            assert_eq!(s.to_bits(), libm::sin(theta).to_bits(), "sin {theta}");
        }
        let pose = Pose {
            x: 1.3,
            y: 2.1,
            heading: 0.7,
        };
        let grid = World::apartment().blank_grid();
        for k in 0..61 {
            let b = beam_bearing(k, 61, 4.0);
            assert_eq!(
                beam_end_memo(&grid, &pose, b, 4.5, &mut turns),
                beam_end(&grid, &pose, b, 4.5)
            );
        }
    }

    #[test]
    fn a_miss_at_max_range_marks_nothing_occupied() {
        let world = World::from_ascii(
            &format!(
                "{}\n#R{}#\n{}",
                "#".repeat(40),
                ".".repeat(37),
                "#".repeat(40)
            ),
            RESOLUTION,
        )
        .unwrap();
        let mut grid = world.blank_grid();
        let pose = Pose::at_cell(&grid, (1, 1), 0.0);
        let sensor = RangeSensor {
            n_beams: 1,
            fov: 0.1,
            max_range: 1.5,
            noise_sigma: 0.0,
        };
        let scan = simulate_scan(
            &world,
            &grid,
            &pose,
            &sensor,
            &mut SeededRng::new(3),
            &mut ScanScratch::default(),
        );
        assert!(!scan.beams[0].hit);
        integrate_scan(
            &mut grid,
            &scan,
            &InverseModel::default(),
            &mut ScanScratch::default(),
        );
        assert!(grid.log_odds().iter().all(|&l| l <= 0.0));
    }

    #[test]
    fn same_seed_same_scan() {
        let world = World::apartment();
        let grid = world.blank_grid();
        let s = world.start();
        let pose = Pose::at_cell(&grid, (s.0, s.1), 0.3);
        let sensor = RangeSensor::default();
        let cast = |seed| {
            let mut rng = SeededRng::new(seed);
            simulate_scan(
                &world,
                &grid,
                &pose,
                &sensor,
                &mut rng,
                &mut ScanScratch::default(),
            )
        };
        let (a, b) = (cast(9), cast(9));
        assert_eq!(a, b);
    }
}
