// The widgets' attribute schemas are built from the core's limits, never written in JS.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { ATTRIBUTES, ROBUSTNESS_NAMES, schemaFrom, parseAttributes, robustnessOf } from '../../widgets/attributes.js';
import { limits } from './limits-fixture.js';

const read = (attrs) => (name) => (name in attrs ? attrs[name] : null);

test('every widget attribute resolves to a spec with a type and a default', () => {
  for (const [tag, attributes] of Object.entries(ATTRIBUTES)) {
    const schema = schemaFrom(attributes, limits());
    assert.deepEqual(Object.keys(schema), Object.keys(attributes), tag);
    for (const [name, spec] of Object.entries(schema)) {
      assert.ok(['int', 'number', 'enum', 'bool'].includes(spec.type), `${tag} ${name}`);
      assert.ok('default' in spec, `${tag} ${name} has a default`);
    }
  }
});

test("a range the core widens reaches the widget: detour trials clamp at the core's maximum", () => {
  const { trials, seed } = limits().detour;
  const schema = schemaFrom(ATTRIBUTES['disambiguation-detour'], limits());
  const over = String(trials.max * 2);
  const r = parseAttributes(schema, read({ trials: over, seed: '1e99' }));
  assert.equal(r.values.trials, trials.max);
  assert.equal(r.values.seed, seed.max);
  assert.equal(seed.max, Number.MAX_SAFE_INTEGER, 'a seed is exact as a JavaScript number');
  const note = `trials="${over}" is outside ${trials.min}–${trials.max}`;
  assert.ok(r.notes.some((n) => n.includes(note)), r.notes.join(' '));
});

test("the ablation table's seed count is the core's, not a JS bound", () => {
  const { seeds } = limits().chaser;
  const schema = schemaFrom(ATTRIBUTES['ablation-table'], limits());
  const inside = Math.floor((seeds.min + seeds.max) / 2);
  assert.equal(parseAttributes(schema, read({ seeds: String(inside) })).values.seeds, inside);
  assert.equal(parseAttributes(schema, read({ seeds: String(seeds.max * 5) })).values.seeds, seeds.max);
  assert.equal(parseAttributes(schema, read({})).values.seeds, seeds.default);
});

test('a changed default or enum in the limits changes the schema, with nothing else edited', () => {
  const l = limits();
  l.chaser.w_c.default = 0.9;
  l.chaser.policy.values = ['utility', 'greedy'];
  const schema = schemaFrom(ATTRIBUTES['frontier-chaser'], l);
  const r = parseAttributes(schema, read({ policy: 'greedy' }));
  assert.equal(r.values['w-c'], 0.9);
  assert.equal(r.values.policy, 'greedy');
  assert.equal(parseAttributes(schema, read({ policy: 'nearest' })).errors.length, 1);
});

test('the chaser, the stopping curve and the ablation table share one w_c spec', () => {
  const l = limits();
  const specs = ['frontier-chaser', 'stopping-curve', 'ablation-table'].map((tag) => schemaFrom(ATTRIBUTES[tag], l)['w-c']);
  assert.ok(specs.every((s) => s === l.chaser.w_c));
});

test("the d-optimality σ sliders take the core's ranges and defaults", () => {
  const { dopt } = limits();
  const schema = schemaFrom(ATTRIBUTES['d-optimality'], limits());
  const sliders = {
    'odometry-sigma': dopt.odometry_sigma_xy,
    'odometry-sigma-theta': dopt.odometry_sigma_theta,
    'loop-sigma': dopt.loop_sigma_xy,
    'loop-sigma-theta': dopt.loop_sigma_theta,
  };
  for (const [name, spec] of Object.entries(sliders)) assert.deepEqual(schema[name], spec, name);
  const r = parseAttributes(schema, read({ 'loop-sigma': '7', 'odometry-sigma': '-3' }));
  assert.equal(r.values['loop-sigma'], dopt.loop_sigma_xy.max);
  assert.equal(r.values['odometry-sigma'], dopt.odometry_sigma_xy.min);
  assert.equal(r.values['odometry-sigma-theta'], dopt.odometry_sigma_theta.default);
  assert.equal(r.values['loop-sigma-theta'], dopt.loop_sigma_theta.default);
  assert.equal(r.values.branch, dopt.branch.default);
  // The core picks the odometry steps so that the scenario's defaults sit on the slider.
  for (const [name, { min, step, default: d }] of Object.entries(sliders)) {
    const k = (d - min) / step;
    assert.ok(Math.abs(k - Math.round(k)) < 1e-9, `${name}: default ${d} is ${k} steps of ${step} above ${min}`);
  }
});

test('a limit missing from the core is an error naming it, not a silent default', () => {
  const l = limits();
  delete l.detour.noise;
  assert.throws(() => schemaFrom(ATTRIBUTES['disambiguation-detour'], l), /detour\.noise/);
});

test("the robustness attributes map to the core's Robustness fields, with the core's defaults", () => {
  const l = limits();
  const schema = schemaFrom(ATTRIBUTES['frontier-chaser'], l);
  const k = l.chaser.robustness;
  const tooMuch = String(k.inflation.max + 5);
  const r = parseAttributes(schema, read({ windows: '', inflation: tooMuch, 'd-min': '0.5', 'split-cells': 'x', localization: 'gps', fov: '400', beams: '8' }));
  assert.deepEqual(robustnessOf(r.values), {
    windows: true, inflation: k.inflation.max, blacklist: k.blacklist.default, d_min_m: 0.5,
    hysteresis_bits: k.hysteresis.default, split_cells: k.split_cells.default,
    localization: k.localization.default, w_g: k.w_g.default,
    range_m: k.range.default, fov_deg: k.fov.max, beams: 8,
  });
  const vocabulary = `localization="gps" is not one of ${k.localization.values.join(', ')}`;
  assert.ok(r.errors.some((n) => n.includes(vocabulary)), r.errors.join(' '));
  const slam = parseAttributes(schema, read({ localization: 'slam', 'w-g': String(k.w_g.max * 2) }));
  assert.deepEqual([slam.values.localization, slam.values['w-g']], ['slam', k.w_g.max]);
  const clamp = `inflation="${tooMuch}" is outside ${k.inflation.min}–${k.inflation.max}`;
  assert.ok(r.notes.some((n) => n.includes(clamp)), r.notes.join(' '));
  assert.ok(r.errors.some((n) => n.includes('split-cells="x" is not a number')), r.errors.join(' '));
  const table = schemaFrom(ATTRIBUTES['ablation-table'], l);
  for (const name of ROBUSTNESS_NAMES) assert.equal(table[name], schema[name], name);
});
