//! The chapter's paragraph on how completeness fails on a real robot, as
//! runs: a window that no scan resolves, doorways closed by inflation, and
//! the nearest-frontier stall; and the remedies that fix them (a blacklist of
//! targets that failed to grow the known map, a minimum target distance).
//! The options are off by default: the chapter's table is unchanged.

use ch24_explore::explore::Policy;
use ch24_explore::explore::{ablation_configured, BlacklistRule, Config, Explorer, Robustness};
use ch24_explore::explore::{
    bresenham, CellClass, StopReason, World, APARTMENT_WINDOWS, NEIGHBOURS8,
};

/// Free cells beside a window pane that are still frontier cells (the pane
/// itself unknown) when the run ends.
fn window_frontier_cells(e: &Explorer) -> usize {
    let th = e.config().thresholds;
    let g = e.grid();
    e.current_frontiers()
        .iter()
        .flat_map(|f| f.cells.iter())
        .filter(|&&[x, y]| {
            APARTMENT_WINDOWS
                .iter()
                .any(|&(x0, wy, len)| (x0..x0 + len).contains(&x) && y.abs_diff(wy) == 1)
        })
        .filter(|&&[x, y]| th.classify(g.probabilities()[g.index(x, y)]) == CellClass::Free)
        .count()
}

/// Share of the cells reachable from the start (through the true world)
/// that the run classified.
fn reachable_resolved(e: &Explorer) -> f64 {
    let th = e.config().thresholds;
    let reach = e.world().reachable_from_start();
    let probs = e.grid().probabilities();
    let (mut n, mut known) = (0usize, 0usize);
    for (i, &r) in reach.iter().enumerate() {
        if r {
            n += 1;
            known += usize::from(th.classify(probs[i]) != CellClass::Unknown);
        }
    }
    known as f64 / n as f64
}

fn run(world: World, config: Config, seed: u64) -> Explorer {
    let mut e = Explorer::new(world, config, seed).unwrap();
    e.run_to_end();
    e
}

#[test]
fn a_window_is_a_frontier_no_scan_resolves_until_the_blacklist_gives_it_up() {
    // Without the blacklist, some utility run keeps going back to a pane
    // until the stall rule ends it, the pane's frontier still drawn.
    let stalled = (1..=10)
        .map(|seed| {
            run(
                World::apartment_with_windows(),
                Config::new(Policy::Utility),
                seed,
            )
        })
        .find(|e| e.stop_reason() == Some(StopReason::Stalled))
        .expect("a utility run of seeds 1-10 stalls at a window");
    assert!(window_frontier_cells(&stalled) >= 3);
    // The panes themselves are never learnt: every beam at them is lost.
    let g = stalled.grid();
    for (x0, y, len) in APARTMENT_WINDOWS {
        for x in x0..x0 + len {
            assert_eq!(g.log_odds()[g.index(x, y)], 0.0, "pane ({x}, {y})");
        }
    }
    // With it, the same seed lists the pane and resolves everything else reachable.
    let mut config = Config::new(Policy::Utility);
    config.blacklist = Some(BlacklistRule::default());
    let e = run(World::apartment_with_windows(), config, stalled.seed());
    assert_ne!(e.stop_reason(), Some(StopReason::Stalled));
    assert!(!e.blacklisted().is_empty());
    let share = reachable_resolved(&e);
    assert!(share >= 0.95, "{share}");
}

#[test]
fn nearest_frontier_at_a_window_stalls_every_time_and_the_blacklist_ends_it_truthfully() {
    for seed in 1..=3 {
        let e = run(
            World::apartment_with_windows(),
            Config::new(Policy::Nearest),
            seed,
        );
        assert_eq!(e.stop_reason(), Some(StopReason::Stalled), "seed {seed}");
        let mut config = Config::new(Policy::Nearest);
        config.blacklist = Some(BlacklistRule::default());
        let e = run(World::apartment_with_windows(), config, seed);
        // The frontiers are still drawn, and the reason says why.
        assert_eq!(
            e.stop_reason(),
            Some(StopReason::AllBlacklisted),
            "seed {seed}"
        );
        assert!(!e.current_frontiers().is_empty());
        assert!(reachable_resolved(&e) >= 0.95);
    }
}

#[test]
fn one_cell_too_much_inflation_closes_the_doorways_and_the_run_says_so() {
    let mut config = Config::new(Policy::Nearest);
    config.inflation = 3; // the doorways are 6 cells (0.9 m)
    let e = run(World::apartment(), config, 2);
    assert_eq!(e.stop_reason(), Some(StopReason::Unreachable));
    assert!(!e.current_frontiers().is_empty());
    let resolved = e.grid().resolved_fraction(&e.config().thresholds);
    assert!(resolved < 0.6, "{resolved}");
    // Two cells leave every doorway open.
    let mut config = Config::new(Policy::Nearest);
    config.inflation = 2;
    let e = run(World::apartment(), config, 2);
    assert_ne!(e.stop_reason(), Some(StopReason::Unreachable));
}

#[test]
fn a_minimum_target_distance_ends_the_nearest_frontier_stall() {
    let reached = |d_min_m: f64| {
        let table = ablation_configured(&World::apartment(), &[Policy::Nearest], 10, |p| {
            let mut c = Config::new(p);
            c.d_min_m = d_min_m;
            c
        })
        .unwrap();
        table.rows[0].reached
    };
    assert_eq!(reached(0.0), 3);
    assert_eq!(reached(0.5), 10);
}

#[test]
fn bad_remedy_settings_are_refused_with_a_message() {
    for d in [-0.5, f64::NAN, 9.0] {
        let mut c = Config::new(Policy::Utility);
        c.d_min_m = d;
        let err = Explorer::new(World::apartment(), c, 1).unwrap_err();
        assert!(err.contains("d_min"), "{err}");
    }
    let mut c = Config::new(Policy::Utility);
    c.blacklist = Some(BlacklistRule {
        patience: 0,
        ..BlacklistRule::default()
    });
    let err = Explorer::new(World::apartment(), c, 1).unwrap_err();
    assert!(err.contains("patience"), "{err}");
}

#[test]
fn a_window_in_an_ascii_floorplan_is_glass() {
    let w = World::from_ascii("#####\n#R..g\n#####\n", 0.15).unwrap();
    assert!(w.is_wall(4, 1) && w.is_glass(4, 1));
    assert!(w.is_wall(0, 1) && !w.is_glass(0, 1));
    let err = World::from_ascii("#####\n#R..x\n#####\n", 0.15).unwrap_err();
    assert!(err.to_string().contains("'g'"), "{err}");
}

#[test]
fn the_window_runs_end_as_docs_frontier_chaser_md_counts_them() {
    let stops = |blacklist: bool| {
        let table = ablation_configured(
            &World::apartment_with_windows(),
            &[Policy::Nearest, Policy::Utility],
            10,
            |p| {
                let mut c = Config::new(p);
                c.blacklist = blacklist.then(BlacklistRule::default);
                c
            },
        )
        .unwrap();
        let count = |p: Policy, r: StopReason| {
            table
                .runs
                .iter()
                .filter(|x| x.summary.policy == p && x.summary.stop_reason == r)
                .count()
        };
        (
            table.rows[0].reached,
            count(Policy::Nearest, StopReason::Stalled),
            count(Policy::Nearest, StopReason::AllBlacklisted),
            count(Policy::Utility, StopReason::Stalled),
        )
    };
    // Without the blacklist: nearest 0/10 reach 4000 bits, all ten stall; utility stalls in 4.
    assert_eq!(stops(false), (0, 10, 0, 4));
    // With it: nearest 10/10, every run ends all_blacklisted; utility never stalls.
    assert_eq!(stops(true), (10, 0, 10, 0));
}

#[test]
fn hysteresis_keeps_the_current_target_and_splitting_offers_more_candidates() {
    // Utility, seed 1, re-scoring every few steps: with a margin of 5 bits
    // the robot changes its target less often than with a token one.
    let switches = |hysteresis_bits: f64| {
        let mut c = Config::new(Policy::Utility);
        c.hysteresis_bits = hysteresis_bits;
        let mut e = Explorer::new(World::apartment(), c, 1).unwrap();
        let (mut last, mut switches, mut seen) = (None, 0usize, 0usize);
        while e.step() {
            if e.decisions() != seen {
                seen = e.decisions();
                let target = e.last_decision().and_then(|d| d.target);
                if target.is_some() && last.is_some() && target != last {
                    switches += 1;
                }
                last = target.or(last);
            }
        }
        switches
    };
    let (free, sticky) = (switches(0.01), switches(5.0));
    assert!(
        sticky < free,
        "switches: {sticky} with 5 b of hysteresis, {free} without"
    );
    // Splitting: over the first ten decisions of the run, the regions cut at
    // 12 cells are scored as more candidates than the regions found whole.
    let first = |split_cells: usize| {
        let mut c = Config::new(Policy::Utility);
        c.split_cells = split_cells;
        let mut e = Explorer::new(World::apartment(), c, 1).unwrap();
        let (mut n, mut seen) = (0, 0);
        while e.decisions() < 10 && e.step() {
            if e.decisions() != seen {
                seen = e.decisions();
                n += e.candidates().len();
            }
        }
        n
    };
    assert!(first(12) > first(0), "{} vs {}", first(12), first(0));
    let mut c = Config::new(Policy::Utility);
    c.hysteresis_bits = f64::NAN;
    let err = Explorer::new(World::apartment(), c, 1).unwrap_err();
    assert!(err.contains("hysteresis"), "{err}");
}

#[test]
fn a_decision_shown_before_the_first_step_is_that_steps_decision() {
    // The widget decides before its first step, to draw the first candidates.
    // Counted again by the step, the blacklist would judge it twice.
    let r = Robustness {
        windows: true,
        blacklist: true,
        ..Robustness::default()
    };
    let make = || Explorer::new(r.world(), r.config(Policy::Utility, 0.35).unwrap(), 1).unwrap();
    let (mut plain, mut shown) = (make(), make());
    shown.decide();
    for _ in 0..200 {
        plain.step();
        shown.step();
    }
    assert_eq!(plain.decisions(), shown.decisions());
    plain.run_to_end();
    shown.run_to_end();
    assert_eq!(plain.blacklisted(), shown.blacklisted());
    assert_eq!(plain.digest(), shown.digest());
}

#[test]
fn the_nearest_frontier_stall_is_a_grazing_beam_at_a_corner() {
    // Seeds 1 and 3: the robot stands beside a block of furniture, its target
    // its own cell, and rescans a frontier along the block's side. Every
    // unknown cell beside that frontier is in range, but every beam from the
    // robot towards it meets a wall cell first: only a beam that grazes the
    // block's corner could resolve it, so no rescan from here learns anything.
    for seed in [1, 3] {
        let e = run(World::apartment(), Config::new(Policy::Nearest), seed);
        assert_eq!(e.stop_reason(), Some(StopReason::Stalled), "seed {seed}");
        let robot = e.robot_cell();
        let d = e.last_decision().unwrap();
        assert_eq!(
            d.target,
            Some(robot),
            "seed {seed}: the target is under the wheels"
        );
        let region = &e.frontiers()[d.candidates[0].frontier.expect("a frontier candidate")];
        let th = e.config().thresholds;
        let g = e.grid();
        let mut unknown: Vec<[usize; 2]> = Vec::new();
        for &[x, y] in &region.cells {
            for (dx, dy) in NEIGHBOURS8 {
                let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                let n = [nx as usize, ny as usize];
                let inside =
                    (0..g.width() as i64).contains(&nx) && (0..g.height() as i64).contains(&ny);
                if inside
                    && th.classify(g.probabilities()[g.index(n[0], n[1])]) == CellClass::Unknown
                    && !unknown.contains(&n)
                {
                    unknown.push(n);
                }
            }
        }
        assert!(!unknown.is_empty(), "seed {seed}");
        let from = (robot[0] as i64, robot[1] as i64);
        let max_cells = e.config().sensor.max_range / g.resolution();
        for u in unknown {
            let to = (u[0] as i64, u[1] as i64);
            let (dx, dy) = ((to.0 - from.0) as f64, (to.1 - from.1) as f64);
            assert!(
                dx * dx + dy * dy < max_cells * max_cells,
                "seed {seed}: {u:?} in range"
            );
            let shadowed = bresenham(from, to)
                .skip(1)
                .take_while(|&c| c != to)
                .any(|(x, y)| e.world().is_wall(x, y));
            assert!(shadowed, "seed {seed}: a beam reaches {u:?}");
        }
    }
}
