//! The simulated range finder: each beam cast through the *true* world with
//! Bresenham, the range of a hit perturbed by seeded Gaussian noise.

use serde::Serialize;

use crate::explore::kernels::{LineTable, Turns};
use crate::explore::map::bresenham;
use crate::explore::{OccGrid, Pose, ScanScratch, World};
use crate::rng::SeededRng;

/// The chapter's sensor: 61 beams over 240°, reaching 4.5 m.
pub const SENSOR_BEAMS_DEFAULT: usize = 61;
/// The chapter's field of view, degrees.
pub const SENSOR_FOV_DEG_DEFAULT: f64 = 240.0;
/// The chapter's range, metres.
pub const SENSOR_RANGE_DEFAULT: f64 = 4.5;
/// The fewest beams a run's sensor may have (3: a left, a centre and a right beam).
pub const SENSOR_BEAMS_MIN: usize = 3;
/// The most: one every half degree all round. A scan's cost grows with it.
pub const SENSOR_BEAMS_MAX: usize = 720;
/// The narrowest field of view a run accepts, degrees.
pub const SENSOR_FOV_DEG_MIN: f64 = 10.0;
/// The widest: all round.
pub const SENSOR_FOV_DEG_MAX: f64 = 360.0;
/// The shortest range a run accepts, metres (a little over three cells).
pub const SENSOR_RANGE_MIN: f64 = 0.5;
/// The longest, metres: a beam's cost grows with its reach in cells.
pub const SENSOR_RANGE_MAX: f64 = 30.0;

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
            n_beams: SENSOR_BEAMS_DEFAULT,
            fov: SENSOR_FOV_DEG_DEFAULT.to_radians(),
            max_range: SENSOR_RANGE_DEFAULT,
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

#[cfg(test)]
mod tests {
    use super::*;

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
