//! The inverse sensor model: a scan painted into the log-odds grid. Every cell
//! before a beam's measured end gets free evidence, the end cell occupied
//! evidence when the beam hit something, and a beam that flew to `max_range`
//! marks nothing occupied. Within one scan each cell is updated at most once,
//! endpoints first, so a wall cell grazed by one beam and hit by another reads
//! as a hit.

use serde::Serialize;

use crate::explore::{OccGrid, Scan, ScanScratch};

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
    use crate::explore::{
        simulate_scan, CellClass, ClassThresholds, Pose, RangeSensor, World, RESOLUTION,
    };
    use crate::rng::SeededRng;

    fn corridor() -> World {
        World::from_ascii("##########\n#R.......#\n##########", RESOLUTION).unwrap()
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
}
