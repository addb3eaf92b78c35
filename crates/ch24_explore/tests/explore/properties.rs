//! Property tests on random floorplans, and the completeness argument with an
//! ideal sensor.

use ch24_explore::explore::detect_frontiers;
use ch24_explore::explore::NavField;
use ch24_explore::explore::Policy;
use ch24_explore::explore::World;
use ch24_explore::explore::{CellClass, ClassThresholds};
use ch24_explore::explore::{Config, Explorer, StopReason};
use ch24_explore::explore::{InverseModel, RangeSensor, SensingParams};
use ch24_explore::rng::SeededRng;
use proptest::prelude::*;

/// A bordered random floorplan: rectangles of wall dropped on open floor.
fn random_world(w: usize, h: usize, seed: u64, blocks: usize) -> Option<World> {
    let mut rng = SeededRng::new(seed);
    let mut wall = vec![false; w * h];
    for y in 0..h {
        for x in 0..w {
            wall[y * w + x] = x == 0 || y == 0 || x == w - 1 || y == h - 1;
        }
    }
    for _ in 0..blocks {
        let (bx, by) = (rng.below(w as u64) as usize, rng.below(h as u64) as usize);
        let (bw, bh) = (1 + rng.below(4) as usize, 1 + rng.below(4) as usize);
        for y in by..(by + bh).min(h) {
            for x in bx..(bx + bw).min(w) {
                wall[y * w + x] = true;
            }
        }
    }
    let first = rng.below((w * h) as u64) as usize;
    let start = (0..w * h)
        .map(|k| (first + k) % (w * h))
        .find(|&i| !wall[i])?;
    World::from_cells(w, h, 0.15, wall, (start % w, start / w)).ok()
}

fn ideal(policy: Policy) -> Config {
    let mut c = Config::new(policy);
    c.sensor = RangeSensor {
        n_beams: 360,
        fov: 2.0 * core::f64::consts::PI,
        max_range: 4.0,
        noise_sigma: 0.0,
    };
    c.planner = SensingParams {
        n_beams: 24,
        fov: 2.0 * core::f64::consts::PI,
        max_range: 4.0,
        q: 0.9,
    };
    c.inverse = InverseModel {
        l_free: -2.0,
        l_occ: 2.0,
    };
    c.epsilon = 0.0;
    c.inflation = 0;
    c.min_frontier_size = 1;
    // The completeness argument stands the robot *on* a frontier cell
    // (Step 2). The default target rule (cheapest reachable cell within 4
    // cells of the representative) may stop it short, which is the
    // nearest-frontier stall, not a counterexample.
    c.target_radius = 0;
    c.budget_m = 1e9;
    c.max_steps = 20_000;
    c.max_stall = 100;
    c
}

proptest! {
    #![proptest_config(crate::common::cases(32))]

    #[test]
    fn random_floorplans_never_panic_and_frontiers_are_frontiers(
        w in 5usize..24, h in 5usize..18, seed in any::<u64>(), blocks in 0usize..12,
        policy in 0usize..3, steps in 0usize..80,
    ) {
        let Some(world) = random_world(w, h, seed, blocks) else { return Ok(()); };
        let mut e = Explorer::new(world, Config::new(Policy::ALL[policy]), seed).unwrap();
        for _ in 0..steps {
            if !e.step() { break; }
        }
        let s = e.summary();
        prop_assert!(s.final_entropy_bits.is_finite());
        prop_assert!(!s.digest.starts_with("nan"));
        let th = ClassThresholds::default();
        let g = e.grid();
        let mut in_region = vec![false; g.len()];
        for f in detect_frontiers(g, &th, 1) {
            prop_assert!(f.cells.contains(&f.representative));
            for [x, y] in f.cells {
                let i = g.index(x, y);
                in_region[i] = true;
                prop_assert_eq!(g.classify(i, &th), CellClass::Free);
                prop_assert!(g.neighbours4(i).any(|j| g.classify(j, &th) == CellClass::Unknown));
            }
        }
        // Conversely every free cell with an unknown 4-neighbour is in a region.
        for (i, &member) in in_region.iter().enumerate() {
            let frontier = g.classify(i, &th) == CellClass::Free
                && g.neighbours4(i).any(|j| g.classify(j, &th) == CellClass::Unknown);
            prop_assert_eq!(frontier, member);
        }
    }

    #[test]
    fn nav_costs_are_path_lengths(
        w in 5usize..24, h in 5usize..18, seed in any::<u64>(), blocks in 0usize..12, steps in 0usize..60,
        inflate in 0usize..2,
    ) {
        let Some(world) = random_world(w, h, seed, blocks) else { return Ok(()); };
        let mut e = Explorer::new(world, Config::new(Policy::Utility), seed).unwrap();
        for _ in 0..steps {
            if !e.step() { break; }
        }
        let g = e.grid();
        let th = ClassThresholds::default();
        let [rx, ry] = e.robot_cell();
        let nav = NavField::new(g, g.index(rx, ry), &th, inflate);
        for i in 0..g.len() {
            let path = nav.path_to(i);
            if !nav.is_reachable(i) {
                prop_assert!(path.is_empty());
                continue;
            }
            prop_assert_eq!(path[0], nav.source());
            prop_assert_eq!(*path.last().unwrap(), i);
            let mut len = 0.0;
            for pair in path.windows(2) {
                let ((x0, y0), (x1, y1)) = (g.xy(pair[0]), g.xy(pair[1]));
                let (dx, dy) = (x0.abs_diff(x1), y0.abs_diff(y1));
                prop_assert!(dx <= 1 && dy <= 1 && dx + dy > 0);
                prop_assert_eq!(g.classify(pair[1], &th), CellClass::Free);
                len += if dx + dy == 2 { 0.15 * core::f64::consts::SQRT_2 } else { 0.15 };
            }
            prop_assert!((len - nav.cost(i)).abs() < 1e-9, "cost {} path {}", nav.cost(i), len);
            // Never shorter than the straight line.
            let (x, y) = g.xy(i);
            let straight = 0.15 * (((x as f64 - rx as f64).powi(2) + (y as f64 - ry as f64).powi(2)).sqrt());
            prop_assert!(nav.cost(i) + 1e-9 >= straight);
        }
    }

    #[test]
    fn ideal_sensor_exploration_terminates_with_every_reachable_cell_classified(
        w in 5usize..16, h in 5usize..12, seed in any::<u64>(), blocks in 0usize..8, policy in 1usize..3,
    ) {
        let Some(world) = random_world(w, h, seed, blocks) else { return Ok(()); };
        check_completeness(world, seed, policy).map_err(TestCaseError::fail)?;
    }
}

/// The chapter's completeness theorem, with its hypotheses made true of the
/// generated worlds: a noise-free 360° sensor, a complete planner (every
/// frontier region with a reachable cell yields a candidate, and "reachable"
/// means the same 4-connected-without-corner-cutting moves for the world,
/// the planner and the robot), and a positive-range guarantee (standing on a
/// frontier cell, the scan resolves its unknown 4-neighbour). The run must
/// then stop because no reachable frontier is left — not stall — with every
/// cell reachable from the start classified. Frontiers the robot cannot reach
/// may stay (a free cell seen through a diagonal gap between two walls): the
/// run then says `Unreachable` rather than `NoFrontiers`.
fn check_completeness(world: World, seed: u64, policy: usize) -> Result<(), String> {
    let reachable = world.reachable_from_start();
    let mut e =
        Explorer::new(world, ideal(Policy::ALL[policy]), seed).map_err(|e| e.to_string())?;
    let s = e.run_to_end();
    if !matches!(
        s.stop_reason,
        StopReason::NoFrontiers | StopReason::Unreachable
    ) {
        return Err(format!("stopped with {:?}", s.stop_reason));
    }
    let th = ClassThresholds::default();
    for (i, &r) in reachable.iter().enumerate() {
        if r && e.grid().classify(i, &th) == CellClass::Unknown {
            return Err(format!("reachable cell {:?} still unknown", e.grid().xy(i)));
        }
    }
    Ok(())
}

fn completeness_case(w: usize, h: usize, seed: u64, blocks: usize, policy: usize) {
    let world = random_world(w, h, seed, blocks).expect("the case has a free cell");
    if let Err(why) = check_completeness(world, seed, policy) {
        panic!("{w} x {h}, seed {seed}, {blocks} blocks, policy {policy}: {why}");
    }
}

/// The region {(3, 2), (4, 3), (5, 3)} straddles a wall corner: its
/// representative (4, 3) is walled off from the robot, (3, 2) is not. The
/// explorer used to drop the region with its representative and declare the
/// map finished from the pocket at (1, 1); it now drives to (3, 2).
#[test]
fn a_region_whose_representative_is_walled_off_is_reached_by_another_member_8x10() {
    completeness_case(8, 10, 86_325_423_098_045_681, 6, 1);
}

/// The same cause in a longer region: {(1, 6), (2, 7), (3, 7), (4, 6)} has its
/// representative (2, 7) walled in, while (1, 6) and (4, 6) are reachable.
#[test]
fn a_region_whose_representative_is_walled_off_is_reached_by_another_member_11x9() {
    completeness_case(11, 9, 1_162_585_486_663_065_199, 3, 1);
}

/// A case the property test once shrank to, fixed by an earlier change to the
/// target rule; kept so that it runs every time, not only when drawn.
#[test]
fn ideal_sensor_completeness_case_w11_h10() {
    completeness_case(11, 10, 4_433_691_537_485_110_236, 4, 1);
}
