//! The chapter's algorithms in plain code: the oracles of the tuned kernels.
//!
//! The Frontier Chaser runs tuned kernels (padded copies of the map, bucket
//! queues, words of eight cells, caches of lines and of directions) that
//! compute the chapter's quantities without looking like the chapter's
//! listings. This module holds those listings as a student would write them:
//! one cell at a time, a `BinaryHeap` for Dijkstra, Bresenham walked per
//! beam, a `Vec<bool>` for each visited set. Each function names the fast
//! function it is the oracle of, and the tests beside it tie the two together
//! on random maps and on the chapter's apartment mid-run, bit for bit.
//!
//! What is shared rather than re-derived: the data types (`OccGrid`,
//! `Frontier`, `Candidate`, `Pose`, …), the grid's geometry (`world_to_cell`,
//! `cell_center`, the clamp), Bresenham's line, the logistic and `H_b`, and the
//! beam bearings. Those are definitions, not kernels; the reference re-does
//! only what the kernels speed up.
//!
//! The references are always compiled (not only under `cfg(test)`): they cost
//! nothing unless called, and a reader can call them on any map to check a
//! number the widgets show.

use crate::explore::{probability, CellClass, ClassThresholds, OccGrid};

pub mod frontier;
pub mod info_gain;
pub mod inverse_model;
pub mod nav_field;
pub mod utility;

/// The chapter's `classify`: free below `free_below`, else occupied above
/// `occupied_above`, else unknown. Free is tested first, as
/// [`ClassThresholds::classify`] does, which matters only for thresholds that
/// fail [`ClassThresholds::validate`]; NaN is neither, so unknown.
pub fn classify(p: f64, th: &ClassThresholds) -> CellClass {
    if p < th.free_below {
        CellClass::Free
    } else if p > th.occupied_above {
        CellClass::Occupied
    } else {
        CellClass::Unknown
    }
}

/// Every cell's class, in index order, from its log odds (the chapter's
/// `classify(log_odds_to_prob(l), th)`), ignoring the classes the grid keeps.
pub fn classes(grid: &OccGrid, th: &ClassThresholds) -> Vec<CellClass> {
    grid.log_odds()
        .iter()
        .map(|&l| classify(probability(l), th))
        .collect()
}

/// The maps the reference tests draw: random log-odds grids, a run's grid
/// after a few random scans, and the chapter's apartment mid-run.
#[cfg(test)]
pub(crate) mod maps {
    use proptest::test_runner::Config;

    use crate::explore::{integrate_scan, simulate_scan, InverseModel, Pose, RangeSensor};
    use crate::explore::{Config as RunConfig, Explorer, OccGrid, Policy, ScanScratch, World};
    use crate::rng::SeededRng;

    /// `cases` cases unless `PROPTEST_CASES` says otherwise; the draw is fixed
    /// by `PROPTEST_RNG_SEED` (the test command sets it to 24).
    pub(crate) fn cases(cases: u32) -> Config {
        let mut c = Config::default();
        if std::env::var_os("PROPTEST_CASES").is_none() {
            c.cases = cases;
        }
        c
    }

    /// Log odds a map holds: the inverse model's sums, the clamp, and the
    /// values either side of the two thresholds (ℓ(0.3) ≈ −0.847, ℓ(0.7) ≈
    /// 0.847), where classification turns.
    const LEVELS: [f64; 12] = [
        -6.9, -4.0, -1.0, -0.85, -0.84, -0.5, 0.0, 0.5, 0.84, 0.85, 1.0, 6.9,
    ];

    /// A `w` × `h` grid at resolution `res`, each cell's log odds drawn from
    /// [`LEVELS`] (free-ish levels weighted up by `free_bias` in 0..=3, so that
    /// some maps are mostly open floor).
    pub(crate) fn random_grid(w: usize, h: usize, res: f64, seed: u64, free_bias: u64) -> OccGrid {
        let mut rng = SeededRng::new(seed);
        let mut g = OccGrid::new(w, h, res);
        for i in 0..g.len() {
            let k = if rng.below(4) < free_bias {
                rng.below(3) as usize
            } else {
                rng.below(LEVELS.len() as u64) as usize
            };
            g.set_log_odds(i, LEVELS[k]);
        }
        g
    }

    /// A bordered world with walls scattered at `density` and a free start.
    pub(crate) fn random_world(w: usize, h: usize, density: f64, seed: u64) -> Option<World> {
        let mut rng = SeededRng::new(seed);
        let wall: Vec<bool> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                x == 0 || y == 0 || x + 1 == w || y + 1 == h || rng.uniform() < density
            })
            .collect();
        let start = wall.iter().position(|&b| !b)?;
        World::from_cells(w, h, 0.15, wall, (start % w, start / w)).ok()
    }

    /// A random pose on `grid` (origin at 0) or in the ring of cells round it:
    /// any cell, walls and edges too, anywhere inside it, any heading.
    pub(crate) fn random_pose(grid: &OccGrid, rng: &mut SeededRng) -> Pose {
        let mut along = |cells: usize| {
            (rng.below(cells as u64 + 2) as f64 - 1.0 + rng.uniform()) * grid.resolution()
        };
        let (x, y) = (along(grid.width()), along(grid.height()));
        Pose {
            x,
            y,
            heading: rng.range(-4.0, 4.0),
        }
    }

    /// `world`'s belief after `k` scans from random poses, painted by the
    /// fast path.
    pub(crate) fn scanned(world: &World, k: usize, seed: u64) -> OccGrid {
        let mut rng = SeededRng::new(seed);
        let mut grid = world.blank_grid();
        let mut scratch = ScanScratch::default();
        let sensor = RangeSensor::default();
        for _ in 0..k {
            let pose = random_pose(&grid, &mut rng);
            let scan = simulate_scan(world, &grid, &pose, &sensor, &mut rng, &mut scratch);
            integrate_scan(&mut grid, &scan, &InverseModel::default(), &mut scratch);
        }
        grid
    }

    /// The chapter's apartment after `steps` steps of the utility explorer
    /// (seed 24): its belief and the robot.
    pub(crate) fn apartment_mid_run(steps: usize) -> Explorer {
        let mut e = Explorer::new(World::apartment(), RunConfig::new(Policy::Utility), 24)
            .expect("the chapter's configuration is valid");
        for _ in 0..steps {
            e.step();
        }
        e
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::maps;

    /// The plain classes are the ones the grid keeps (under its thresholds)
    /// and classifies afresh (under others), on random grids, under valid
    /// thresholds and under one that fails validation (free tested first).
    #[test]
    fn the_plain_classes_are_the_grids() {
        let ths = [
            ClassThresholds::default(),
            ClassThresholds {
                free_below: 0.55,
                occupied_above: 0.8,
            },
            ClassThresholds {
                free_below: 0.72,
                occupied_above: 0.31,
            },
        ];
        for seed in 0..200 {
            let g = maps::random_grid(
                1 + seed as usize % 17,
                1 + seed as usize % 5,
                0.15,
                seed,
                seed % 4,
            );
            for th in &ths {
                let plain: Vec<u8> = classes(&g, th).into_iter().map(|c| c as u8).collect();
                assert_eq!(plain[..], g.class_bytes(th)[..], "seed {seed}, {th:?}");
            }
        }
        assert_eq!(classify(f64::NAN, &ths[0]), CellClass::Unknown);
        assert_eq!(classify(0.5, &ths[2]), CellClass::Free);
    }
}
