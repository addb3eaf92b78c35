//! Speed of the Frontier Chaser's hot paths.
//!
//! ```text
//! cargo bench -p ch24_explore --bench explore -- --warm-up-time 1 --measurement-time 3
//! ```
//! Targets (`docs/performance.md`): one mid-run decision on the apartment
//! ≤ 60 µs; a `slam` decision with `Δ` for every candidate ≤ 1 ms; the 3 × 10
//! ablation ≤ 150 ms; the 10-seed `slam` runs ≤ 2 s; a frontier pass over a
//! 1000 × 1000 grid ≤ 10 ms.

use std::hint::black_box;

use ch24_explore::explore::detect_frontiers;
use ch24_explore::explore::Policy;
use ch24_explore::explore::World;
use ch24_explore::explore::{ablation as ablation_table, run_configured, table_of, AblationRun};
use ch24_explore::explore::{ClassThresholds, OccGrid, ScanScratch};
use ch24_explore::explore::{Config, Explorer, W_C_DEFAULT};
use ch24_explore::rng::SeededRng;
use criterion::{criterion_group, criterion_main, Criterion};

fn mid_run_decision(c: &mut Criterion) {
    let mut e = Explorer::new(World::apartment(), Config::new(Policy::Utility), 1).unwrap();
    for _ in 0..150 {
        e.step();
    }
    assert!(!e.is_done());
    let n = e.decide().candidates.len();
    c.bench_function(
        &format!("decision mid-run (apartment, {n} candidates)"),
        |b| b.iter(|| black_box(e.decide().candidates.len())),
    );
}

/// A `slam` decision: the graph factored once, `Δ` for every candidate and
/// the loop-closing candidates scored (budget ≤ 1 ms).
fn slam_decision(c: &mut Criterion) {
    let cfg = Config::new(Policy::Utility).with_slam(ch24_explore::explore::W_G_DEFAULT);
    let mut e = Explorer::new(World::apartment(), cfg, 1).unwrap();
    for _ in 0..150 {
        e.step();
    }
    assert!(!e.is_done());
    let nodes = e.slam().map_or(0, |s| s.graph().node_count());
    let n = e.decide().candidates.len();
    c.bench_function(
        &format!("slam decision mid-run ({n} candidates, {nodes} nodes)"),
        |b| b.iter(|| black_box(e.decide().candidates.len())),
    );
}

fn ablation(c: &mut Criterion) {
    let mut g = c.benchmark_group("ablation");
    g.sample_size(10);
    // The chapter's table as the native example computes it: the world built
    // once, a copy for each run, the runs shared among the machine's threads.
    let world = World::apartment();
    g.bench_function("3 policies x 10 seeds", |b| {
        b.iter(|| black_box(ablation_table(&world, W_C_DEFAULT, 10).unwrap().rows.len()))
    });
    // The same thirty runs one after another in one thread, as one wasm
    // thread runs them.
    let one_thread = || {
        let runs: Vec<AblationRun> = Policy::ALL
            .iter()
            .flat_map(|&p| (1..=10).map(move |seed| (p, seed)))
            .map(|(p, seed)| {
                run_configured(&world, Config::new(p).with_w_c(W_C_DEFAULT), seed)
                    .expect("valid settings")
            })
            .collect();
        table_of(runs).expect("a whole table")
    };
    assert_eq!(
        one_thread(),
        ablation_table(&world, W_C_DEFAULT, 10).unwrap(),
        "the threads make the same table"
    );
    g.bench_function("3 policies x 10 seeds, one thread", |b| {
        b.iter(|| black_box(one_thread().rows.len()))
    });
    g.finish();
}

/// The map rebuilt from every stored scan of a whole `slam` run, as after a
/// loop closure, and the 10 seeds of `slam` runs (the budget: ≤ 2 s).
fn slam_runs(c: &mut Criterion) {
    let cfg = Config::new(Policy::Utility).with_slam(ch24_explore::explore::W_G_DEFAULT);
    let mut e = Explorer::new(World::apartment(), cfg.clone(), 1).unwrap();
    e.run_to_end();
    let slam = e.slam().expect("a slam run");
    let scans = slam.true_path().len();
    let mut grid = e.grid().clone();
    let mut scratch = ScanScratch::default();
    let mut g = c.benchmark_group("slam");
    g.sample_size(10);
    g.bench_function(format!("map rebuild ({scans} scans)"), |b| {
        b.iter(|| {
            slam.rebuild(&mut grid, &cfg.inverse, &mut scratch);
            black_box(grid.entropy_bits())
        })
    });
    g.bench_function("10 seeds (w_G default)", |b| {
        b.iter(|| {
            let mut total = 0.0;
            for seed in 1..=10 {
                let mut e = Explorer::new(World::apartment(), cfg.clone(), seed).unwrap();
                total += e.run_to_end().total_distance_m;
            }
            black_box(total)
        })
    });
    g.finish();
}

fn big_frontier_pass(c: &mut Criterion) {
    // A 1000 × 1000 belief: free blobs, walls and unknown space in 20-cell tiles.
    let (w, h) = (1000, 1000);
    let mut grid = OccGrid::new(w, h, 0.05);
    let mut rng = SeededRng::new(7);
    for ty in 0..h / 20 {
        for tx in 0..w / 20 {
            let l = match rng.below(3) {
                0 => -5.0,
                1 => 5.0,
                _ => 0.0,
            };
            for y in ty * 20..ty * 20 + 20 {
                for x in tx * 20..tx * 20 + 20 {
                    let i = grid.index(x, y);
                    grid.set_log_odds(i, l);
                }
            }
        }
    }
    let th = ClassThresholds::default();
    let n = detect_frontiers(&grid, &th, 1).len();
    let mut g = c.benchmark_group("frontiers");
    g.sample_size(20);
    g.bench_function(format!("1000 x 1000 grid ({n} regions)"), |b| {
        b.iter(|| black_box(detect_frontiers(&grid, &th, 1).len()))
    });
    g.finish();
}

criterion_group!(
    benches,
    mid_run_decision,
    slam_decision,
    ablation,
    slam_runs,
    big_frontier_pass
);
criterion_main!(benches);
