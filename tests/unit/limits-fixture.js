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
    robustness: {
      windows: { type: 'bool', default: false },
      inflation: { type: 'int', min: 0, max: 4, default: 1, step: 1 },
      blacklist: { type: 'bool', default: false },
      blacklist_rule: { min_growth_cells: 10, patience: 5, radius_cells: 4 },
      d_min: { type: 'number', min: 0, max: 5, default: 0, step: 0.1 },
      hysteresis: { type: 'number', min: 0, max: 50, default: 0, step: 0.5 },
      split_cells: { type: 'int', min: 0, max: 60, default: 0, step: 1 },
      localization: { type: 'enum', values: ['ideal', 'slam'], default: 'ideal' },
      w_g: { type: 'number', min: 0, max: 2000, default: 300, step: 50 },
    },
    stop_reasons: [
      { value: 'no_frontiers', words: 'no frontier is left on the map' },
      { value: 'gain_rate', words: 'no candidate buys enough bits per metre (I/C below ε)' },
      { value: 'budget', words: 'the distance budget is spent' },
      { value: 'step_cap', words: 'the step cap was reached' },
      { value: 'stalled', words: 'stalled: it kept rescanning the frontier under its wheels' },
      { value: 'sweep_done', words: 'the lawnmower finished its script' },
      { value: 'unreachable', words: 'frontiers remain, but none can be reached through the mapped (inflated) free space' },
      { value: 'all_blacklisted', words: 'frontiers remain, every reachable one blacklisted' },
    ],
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
