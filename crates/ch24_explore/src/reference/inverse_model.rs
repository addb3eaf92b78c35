//! The inverse sensor model as the chapter describes it: each beam's cells
//! free until the hit, occupied at the hit, added to the log odds and clamped.
//!
//! Conventions shared with [`crate::explore::integrate_scan`]:
//! * a beam's line runs by Bresenham from the robot's cell to its max-range
//!   cell (`Beam::far`), and a walk stops at the first cell off the grid;
//! * on a hit, the end is the first cell after the robot's whose centre lies
//!   at least `range − ½ resolution` from the pose (squared distances
//!   compared); it gets `l_occ`, and the cells before it (the robot's cell
//!   first) get `l_free`; when the robot's cell is off the grid, the beam's
//!   end alone is painted;
//! * a hit whose end the line never reaches, and a miss, paint their cells
//!   free up to the first off the grid (a hit's also up to its range);
//! * within one scan a cell is updated once: occupied if any beam ends in it,
//!   else free if any beam passed it (a wall grazed by one beam and hit by
//!   another reads as a hit);
//! * the grid clamps what it stores at `±clamp`, and stores NaN as 0.
//!
//! The fast path paints in two passes over a table of lines, with the squared
//! offsets of the columns and rows computed once per scan; this reference
//! walks each beam once into a per-cell verdict, then updates each cell once.
//! The log odds agree bit for bit.

use crate::explore::{bresenham, InverseModel, OccGrid, Scan};

/// What a scan says of one cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Evidence {
    Silent,
    Free,
    /// Outranks `Free`: the verdicts are merged by `max`.
    Hit,
}

/// Integrates one scan into `grid`'s log odds. Returns how many cells changed
/// their log odds.
///
/// The oracle of [`crate::explore::integrate_scan`] (and of
/// [`crate::explore::integrate_scan_into`], which computes the same values
/// apart from the grid).
pub fn integrate_scan(grid: &mut OccGrid, scan: &Scan, model: &InverseModel) -> usize {
    let verdict = scan_evidence(grid, scan);
    let mut changed = 0;
    for (i, v) in verdict.into_iter().enumerate() {
        let delta = match v {
            Evidence::Silent => continue,
            Evidence::Free => model.l_free,
            Evidence::Hit => model.l_occ,
        };
        let l = grid.log_odds()[i] + delta;
        changed += usize::from(grid.set_log_odds(i, l));
    }
    changed
}

/// Every cell's verdict under one scan.
fn scan_evidence(grid: &OccGrid, scan: &Scan) -> Vec<Evidence> {
    let origin = grid.world_to_cell([scan.pose.x, scan.pose.y]);
    let origin_on_grid = grid.index_checked(origin.0, origin.1).is_some();
    let half = 0.5 * grid.resolution();
    let dist2 = |x: i64, y: i64| {
        let c = grid.cell_center(x as usize, y as usize);
        let (dx, dy) = (c[0] - scan.pose.x, c[1] - scan.pose.y);
        dx * dx + dy * dy
    };
    let mut verdict = vec![Evidence::Silent; grid.len()];
    let mut mark = |i: usize, e: Evidence| verdict[i] = verdict[i].max(e);
    for beam in &scan.beams {
        // The beam's cells on the grid, up to the first off it (the robot's
        // own cell is not looked at: a walk from off the grid may enter it).
        let line: Vec<(i64, i64)> = bresenham(origin, beam.far).collect();
        let on_grid = |cells: &[(i64, i64)]| -> Vec<(usize, f64)> {
            cells
                .iter()
                .map_while(|&(x, y)| grid.index_checked(x, y).map(|i| (i, dist2(x, y))))
                .collect()
        };
        let measured = {
            let r = (beam.range - half).max(0.0);
            r * r
        };
        let ahead = on_grid(&line[1..]);
        let end = if beam.hit {
            ahead.iter().position(|&(_, d2)| d2 >= measured)
        } else {
            None
        };
        match end {
            Some(k) => {
                mark(ahead[k].0, Evidence::Hit);
                if origin_on_grid {
                    let robot = grid.index_checked(origin.0, origin.1).expect("on the grid");
                    mark(robot, Evidence::Free);
                    ahead[..k]
                        .iter()
                        .for_each(|&(i, _)| mark(i, Evidence::Free));
                }
            }
            None => {
                for (i, d2) in on_grid(&line) {
                    if beam.hit && d2 >= measured {
                        break;
                    }
                    mark(i, Evidence::Free);
                }
            }
        }
    }
    verdict
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::explore::{self, Pose, RangeSensor, ScanScratch, World};
    use crate::reference::maps;
    use crate::rng::SeededRng;

    /// `scans` scans of `world` from random poses with `sensor`, painted into
    /// one copy of `blank` by the fast path and into another by the
    /// reference: the same count of changed cells each scan and the same log
    /// odds, bit for bit.
    fn agree(
        world: &World,
        blank: &OccGrid,
        sensor: &RangeSensor,
        model: &InverseModel,
        scans: usize,
        seed: u64,
    ) -> Result<(), TestCaseError> {
        let mut rng = SeededRng::new(seed);
        let (mut fast, mut plain) = (blank.clone(), blank.clone());
        let mut scratch = ScanScratch::default();
        for k in 0..scans {
            let pose = maps::random_pose(&fast, &mut rng);
            let scan = explore::simulate_scan(world, &fast, &pose, sensor, &mut rng, &mut scratch);
            let quick = explore::integrate_scan(&mut fast, &scan, model, &mut scratch);
            prop_assert_eq!(
                integrate_scan(&mut plain, &scan, model),
                quick,
                "scan {}",
                k
            );
            let same = fast
                .log_odds()
                .iter()
                .zip(plain.log_odds())
                .all(|(a, b)| a.to_bits() == b.to_bits());
            prop_assert!(same, "scan {} from {:?}", k, pose);
        }
        prop_assert_eq!(
            fast.resolved_count(fast.thresholds()),
            plain.resolved_count(plain.thresholds())
        );
        Ok(())
    }

    /// A sensor with noise (so that a measured range may fall short of the
    /// wall or past it), short or long, narrow or all round.
    fn sensor(rng: &mut SeededRng) -> RangeSensor {
        RangeSensor {
            n_beams: 1 + rng.below(90) as usize,
            fov: rng.range(0.05, 2.0 * core::f64::consts::PI),
            max_range: rng.range(0.05, 9.0),
            noise_sigma: [0.0, 0.03, 0.3][rng.below(3) as usize],
        }
    }

    proptest! {
        #![proptest_config(maps::cases(128))]

        /// The chapter's sensor and model, or random ones with a clamp that
        /// a few scans reach.
        #[test]
        fn scans_of_random_worlds_paint_the_chapters_log_odds(
            w in 3usize..60, h in 3usize..45, density in 0.0f64..0.35, seed in any::<u64>(),
            scans in 1usize..12, chapter in any::<bool>(),
        ) {
            let Some(world) = maps::random_world(w, h, density, seed) else {
                return Ok(());
            };
            let mut rng = SeededRng::new(seed ^ 6);
            let s = if chapter { RangeSensor::default() } else { sensor(&mut rng) };
            let model = if chapter {
                InverseModel::default()
            } else {
                InverseModel { l_free: -rng.range(0.1, 3.0), l_occ: rng.range(0.1, 3.0) }
            };
            let clamp = if chapter { crate::explore::LOG_ODDS_CLAMP } else { rng.range(0.5, 4.0) };
            let blank = world.blank_grid().with_clamp(clamp);
            agree(&world, &blank, &s, &model, scans, seed ^ 7)?;
        }
    }

    /// From a pose off the grid a beam paints its end alone (the free walk
    /// starts at the robot's cell, which is off the grid), and a model that
    /// was never validated (NaN evidence) leaves 0 where it would put NaN.
    #[test]
    fn poses_off_the_grid_and_unvalidated_models_paint_the_same() {
        let world = World::apartment();
        let nan = InverseModel {
            l_occ: f64::NAN,
            ..InverseModel::default()
        };
        for (model, off_grid) in [(InverseModel::default(), true), (nan, true), (nan, false)] {
            let mut rng = SeededRng::new(9);
            let (mut fast, mut plain) = (world.blank_grid(), world.blank_grid());
            let (w, h) = (fast.width() as f64 * 0.15, fast.height() as f64 * 0.15);
            let mut scratch = ScanScratch::default();
            for k in 0..60 {
                // Round the map's edge, a cell or two outside it.
                let along = |rng: &mut SeededRng, side: f64| rng.range(-0.4, side + 0.4);
                let pose = match (off_grid, k % 2) {
                    (false, _) => maps::random_pose(&fast, &mut rng),
                    (true, 0) => Pose {
                        x: along(&mut rng, w),
                        y: [-0.1, h + 0.2][k % 4 / 2],
                        heading: rng.range(-4.0, 4.0),
                    },
                    (true, _) => Pose {
                        x: [-0.2, w + 0.1][k % 4 / 2],
                        y: along(&mut rng, h),
                        heading: rng.range(-4.0, 4.0),
                    },
                };
                let scan = explore::simulate_scan(
                    &world,
                    &fast,
                    &pose,
                    &RangeSensor::default(),
                    &mut rng,
                    &mut scratch,
                );
                let quick = explore::integrate_scan(&mut fast, &scan, &model, &mut scratch);
                assert_eq!(integrate_scan(&mut plain, &scan, &model), quick, "scan {k}");
            }
            let l = fast.log_odds();
            assert!(l
                .iter()
                .zip(plain.log_odds())
                .all(|(a, b)| a.to_bits() == b.to_bits()));
            let (hits, passes) = (
                l.iter().filter(|&&l| l > 0.0).count(),
                l.iter().filter(|&&l| l < 0.0).count(),
            );
            match (model.l_occ.is_nan(), off_grid) {
                (false, _) => assert!(hits > 0 && passes == 0, "{hits} hits, {passes} passes"),
                (true, true) => assert_eq!((hits, passes), (0, 0)),
                (true, false) => assert!(hits == 0 && passes > 0 && !l.iter().any(|l| l.is_nan())),
            }
        }
    }

    #[test]
    fn the_apartment_mid_run_takes_its_next_scan_as_the_chapter_says() {
        let e = maps::apartment_mid_run(40);
        let (world, pose) = (e.world(), e.pose());
        let (mut fast, mut plain) = (e.grid().clone(), e.grid().clone());
        let mut scratch = ScanScratch::default();
        let scan = explore::simulate_scan(
            world,
            &fast,
            &pose,
            &e.config().sensor,
            &mut SeededRng::new(24),
            &mut scratch,
        );
        let model = e.config().inverse;
        let quick = explore::integrate_scan(&mut fast, &scan, &model, &mut scratch);
        assert!(quick > 0);
        assert_eq!(integrate_scan(&mut plain, &scan, &model), quick);
        assert!(fast
            .log_odds()
            .iter()
            .zip(plain.log_odds())
            .all(|(a, b)| a.to_bits() == b.to_bits()));
    }
}
