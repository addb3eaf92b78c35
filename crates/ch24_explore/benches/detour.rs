//! 200 seeded trials of each policy at the default noise: the batch the widget's
//! trial runner and the example run. Target: under 0.1 s native.

use ch24_explore::detour::{run_trials, DetourConfig, Policy, DEFAULT_BASE_SEED};
use criterion::{criterion_group, criterion_main, Criterion};

fn both_policies_200_trials(c: &mut Criterion) {
    let config = DetourConfig::default();
    c.bench_function("detour/200 trials x 2 policies", |b| {
        b.iter(|| {
            for policy in Policy::ALL {
                let s = run_trials(&config, 200, policy, DEFAULT_BASE_SEED).expect("valid batch");
                criterion::black_box(s);
            }
        })
    });
}

criterion_group!(benches, both_policies_200_trials);
criterion_main!(benches);
