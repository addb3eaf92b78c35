//! log det Ω by the envelope Cholesky: a 300-dimensional graph (100 free
//! nodes) and a 3000-node graph, both odometry chains with a few loop closures.
//! Each iteration assembles Ω and factors it, as scoring a candidate would.
//! Then A-optimality of the 3000-node graph, whose trace of Ω⁻¹ comes from the
//! selected inverse (Takahashi's recurrence) on top of that factorisation.
//!
//! Then the Manhattan-world graphs (3500 nodes and 5453 edges, 10 000 and 20 000),
//! which the entry point factors sparsely: log det, A- and E-optimality, and all
//! criteria, each from its own factorisation.
//!
//! cargo bench -p ch24_explore --bench optimality -- --warm-up-time 1 --measurement-time 3

use ch24_explore::dopt::{a_optimality, criteria, e_optimality, graph_log_det, manhattan_world};
use ch24_explore::dopt::{information_from_sigmas, random_odometry_chain, FactorKind, PoseGraph};
use ch24_explore::rng::SeededRng;
use criterion::{black_box, criterion_group, criterion_main, Criterion};

/// A chain of `steps` odometry factors plus `closures` loop closures from
/// late nodes back to early ones.
fn chain_with_closures(steps: usize, closures: usize) -> PoseGraph {
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let loop_info = information_from_sigmas(0.05, 0.05, 0.02).unwrap();
    let mut rng = SeededRng::new(24);
    let mut g = random_odometry_chain(steps, &omega, &mut rng).unwrap();
    for k in 1..=closures {
        let to = steps * k / closures;
        let from = rng.below((to / 2).max(1) as u64) as usize;
        let z = g.relative_pose(from, to);
        g.add_factor(from, to, z, loop_info, FactorKind::LoopClosure)
            .unwrap();
    }
    g
}

fn bench_log_det(c: &mut Criterion) {
    let small = chain_with_closures(100, 3);
    assert_eq!(small.dim(), 300);
    c.bench_function("log_det/dim=300", |b| {
        b.iter(|| graph_log_det(black_box(&small)).unwrap())
    });
    let large = chain_with_closures(2999, 5);
    assert_eq!(large.node_count(), 3000);
    c.bench_function("log_det/nodes=3000", |b| {
        b.iter(|| graph_log_det(black_box(&large)).unwrap())
    });
    c.bench_function("a_opt/nodes=3000", |b| {
        b.iter(|| a_optimality(black_box(&large)).unwrap())
    });
}

fn bench_manhattan(c: &mut Criterion) {
    let mut group = c.benchmark_group("manhattan");
    group.sample_size(10);
    let m3500 = manhattan_world(3500, 5453, 1).unwrap();
    group.bench_function("log_det/nodes=3500", |b| {
        b.iter(|| graph_log_det(black_box(&m3500)).unwrap())
    });
    group.bench_function("a_opt/nodes=3500", |b| {
        b.iter(|| a_optimality(black_box(&m3500)).unwrap())
    });
    group.bench_function("e_opt/nodes=3500", |b| {
        b.iter(|| e_optimality(black_box(&m3500)).unwrap())
    });
    group.bench_function("criteria/nodes=3500", |b| {
        b.iter(|| criteria(black_box(&m3500)).unwrap())
    });
    let m10k = manhattan_world(10_000, 20_000, 1).unwrap();
    group.bench_function("criteria/nodes=10000", |b| {
        b.iter(|| criteria(black_box(&m10k)).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench_log_det, bench_manhattan);
criterion_main!(benches);
