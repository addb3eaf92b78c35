import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseAttributes, clampNumber } from '../../widgets/attributes.js';
import { limits } from './limits-fixture.js';

// The parser over three of the core's specs (the chaser's) and a page-owned flag.
const { seed, w_c: wc, policy } = limits().chaser;
const schema = { seed, 'w-c': wc, policy, autoplay: { type: 'bool', default: true } };
const read = (attrs) => (name) => (name in attrs ? attrs[name] : null);

test('absent attributes take their defaults silently', () => {
  const r = parseAttributes(schema, read({}));
  assert.deepEqual(r.values, { seed: seed.default, 'w-c': wc.default, policy: policy.default, autoplay: true });
  assert.deepEqual([r.notes, r.errors], [[], []]);
});

test('a malformed number is an error and falls back to the default', () => {
  const r = parseAttributes(schema, read({ 'w-c': 'abc' }));
  assert.equal(r.values['w-c'], wc.default);
  assert.match(r.errors[0], /w-c="abc" is not a number/);
});

test('an out-of-range number is clamped with a note', () => {
  const r = parseAttributes(schema, read({ 'w-c': '-3', seed: '1e99' }));
  assert.equal(r.values['w-c'], wc.min);
  assert.equal(r.values.seed, seed.max);
  assert.equal(r.notes.length, 2);
  assert.deepEqual(r.errors, []);
});

test('a fractional seed is refused, an unknown policy too', () => {
  const r = parseAttributes(schema, read({ seed: '2.5', policy: 'random' }));
  assert.equal(r.values.seed, seed.default);
  assert.equal(r.values.policy, policy.default);
  assert.equal(r.errors.length, 2);
});

test('NaN and Infinity spelled out are malformed, not clamped', () => {
  for (const bad of ['NaN', 'Infinity', '', '0x10', '1,5']) {
    const r = parseAttributes(schema, read({ 'w-c': bad }));
    assert.equal(r.values['w-c'], wc.default, bad);
    assert.equal(r.errors.length, 1, bad);
  }
});

test('boolean attributes: present is true, "false" is false', () => {
  assert.equal(parseAttributes(schema, read({ autoplay: '' })).values.autoplay, true);
  assert.equal(parseAttributes(schema, read({ autoplay: 'false' })).values.autoplay, false);
});

test('clampNumber keeps controls in range and refuses NaN', () => {
  assert.equal(clampNumber('5', 0, 2, 1), 2);
  assert.equal(clampNumber(NaN, 0, 2, 1), 1);
  assert.equal(clampNumber(-1, 0, 2, 1), 0);
});
