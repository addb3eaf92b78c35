//! 200 seeded trials of each depth-1 policy at the default noise: the batch the
//! widget's trial runner and the example run. Target: under 0.1 s native.
//! One POMCP decision at the default budget from the start of each layout.
//! Target: under 20 ms native.

use ch24_explore::detour::pomcp::search;
use ch24_explore::detour::{
    run_trials, DetourConfig, LayoutName, Model, Policy, PomcpParams, DEFAULT_BASE_SEED,
    DEFAULT_NOISE,
};
use criterion::{criterion_group, criterion_main, Criterion};

fn both_policies_200_trials(c: &mut Criterion) {
    let config = DetourConfig::default();
    c.bench_function("detour/200 trials x 2 policies", |b| {
        b.iter(|| {
            for policy in [Policy::EntropyGreedy, Policy::GoalGreedy] {
                let s = run_trials(&config, 200, policy, DEFAULT_BASE_SEED).expect("valid batch");
                criterion::black_box(s);
            }
        })
    });
}

fn one_pomcp_decision(c: &mut Criterion) {
    for layout in LayoutName::ALL {
        let model = Model::new(&DetourConfig::with_layout(layout, DEFAULT_NOISE)).expect("valid");
        let belief = model.start_belief();
        let params = PomcpParams::default();
        c.bench_function(&format!("detour/pomcp decision/{}", layout.name()), |b| {
            b.iter(|| {
                let d = search(&belief, &model, &params, DEFAULT_BASE_SEED).expect("valid");
                criterion::black_box(d);
            })
        });
    }
}

criterion_group!(benches, both_policies_200_trials, one_pomcp_decision);
criterion_main!(benches);
