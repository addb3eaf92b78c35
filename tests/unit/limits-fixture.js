// What the core's widgetLimits() returns (the shape and values of /work/limits-spec.md's
// contract), for tests that run without the wasm module.
const seed = (dflt) => ({ type: 'int', min: 0, max: 9007199254740991, default: dflt, step: 1 });

export const limits = () => ({
  chaser: {
    seed: seed(1),
    policy: { type: 'enum', values: ['lawnmower', 'nearest', 'utility'], default: 'utility' },
    w_c: { type: 'number', min: 0, max: 2, default: 0.35, step: 0.05 },
    epsilon: { type: 'number', min: 0, max: 30, default: 4, step: 0.5 },
    seeds: { type: 'int', min: 1, max: 1000, default: 10, step: 1 },
    reference_steps: { type: 'int', min: 1, max: 1000000, default: 100, step: 1 },
  },
  detour: {
    seed: seed(24),
    policy: { type: 'enum', values: ['entropy_greedy', 'goal_greedy', 'pomcp'], default: 'entropy_greedy' },
    layout: { type: 'enum', values: ['chapter', 'two_away'], default: 'chapter' },
    noise: { type: 'number', min: 0, max: 0.5, default: 0.1, step: 0.005 },
    trials: { type: 'int', min: 1, max: 10000, default: 200, step: 1 },
  },
  dopt: {
    seed: seed(24),
    odometry_sigma_xy: { type: 'number', min: 0.005, max: 0.5, default: 0.03, step: 0.005 },
    odometry_sigma_theta: { type: 'number', min: 0.002, max: 0.2, default: 0.02, step: 0.002 },
    loop_sigma_xy: { type: 'number', min: 0.01, max: 1.0, default: 0.05, step: 0.01 },
    loop_sigma_theta: { type: 'number', min: 0.005, max: 0.5, default: 0.02, step: 0.005 },
    branch: { type: 'enum', values: ['none', 'push_on', 'close_loop'], default: 'none' },
    branch_steps: 24,
    chain_steps: [2, 5, 12],
    apartment_width: 12,
    apartment_height: 9,
  },
});
