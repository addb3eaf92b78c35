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
  const schema = schemaFrom(ATTRIBUTES['disambiguation-detour'], limits());
  const r = parseAttributes(schema, read({ trials: '20000', seed: '1e99' }));
  assert.equal(r.values.trials, 10000);
  assert.equal(r.values.seed, 2 ** 53 - 1);
  assert.ok(r.notes.some((n) => n.includes('trials="20000" is outside 1–10000')), r.notes.join(' '));
});

test("the ablation table's seed count is the core's (1000), not a JS bound", () => {
  const schema = schemaFrom(ATTRIBUTES['ablation-table'], limits());
  assert.equal(parseAttributes(schema, read({ seeds: '500' })).values.seeds, 500);
  assert.equal(parseAttributes(schema, read({ seeds: '5000' })).values.seeds, 1000);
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
  const schema = schemaFrom(ATTRIBUTES['d-optimality'], limits());
  const r = parseAttributes(schema, read({ 'loop-sigma': '7', 'odometry-sigma': '-3' }));
  assert.equal(r.values['loop-sigma'], 1);
  assert.equal(r.values['odometry-sigma'], 0.005);
  assert.equal(r.values['odometry-sigma-theta'], 0.02);
  assert.equal(r.values.branch, 'none');
});

test('a limit missing from the core is an error naming it, not a silent default', () => {
  const l = limits();
  delete l.detour.noise;
  assert.throws(() => schemaFrom(ATTRIBUTES['disambiguation-detour'], l), /detour\.noise/);
});

test("the robustness attributes map to the core's Robustness fields, with the core's defaults", () => {
  const l = limits();
  const schema = schemaFrom(ATTRIBUTES['frontier-chaser'], l);
  const r = parseAttributes(schema, read({ windows: '', inflation: '9', 'd-min': '0.5', 'split-cells': 'x', localization: 'gps' }));
  assert.deepEqual(robustnessOf(r.values), {
    windows: true, inflation: 4, blacklist: false, d_min_m: 0.5, hysteresis_bits: 0, split_cells: 0,
    localization: 'ideal', w_g: 300,
  });
  assert.ok(r.errors.some((n) => n.includes('localization="gps" is not one of ideal, slam')), r.errors.join(' '));
  const slam = parseAttributes(schema, read({ localization: 'slam', 'w-g': '5000' }));
  assert.deepEqual([slam.values.localization, slam.values['w-g']], ['slam', 2000]);
  assert.ok(r.notes.some((n) => n.includes('inflation="9" is outside 0–4')), r.notes.join(' '));
  assert.ok(r.errors.some((n) => n.includes('split-cells="x" is not a number')), r.errors.join(' '));
  const table = schemaFrom(ATTRIBUTES['ablation-table'], l);
  for (const name of ROBUSTNESS_NAMES) assert.equal(table[name], schema[name], name);
});
