// The one place the widgets round their figures.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as f from '../../widgets/format.js';

test('a missing or non-finite figure prints as a dash, a finite one to the digits asked', () => {
  assert.equal(f.fixed(13.75), '13.8');
  assert.equal(f.fixed(4.7, 2), '4.70');
  for (const x of [null, undefined, NaN, Infinity]) assert.equal(f.fixed(x, 2), '—');
  assert.equal(f.metres(null), '—\u00a0m');
});

test('a value that rounds to zero loses its sign with fixedZero, a larger negative keeps it', () => {
  assert.equal(f.fixedZero(-0.0001, 3), '0.000');
  assert.equal(f.fixedZero(-0, 3), '0.000');
  assert.equal(f.fixedZero(-0.0123, 3), '-0.012');
  assert.equal(f.fixedZero(2.5, 3), '2.500');
  // The plain rounding keeps toFixed's own sign.
  assert.equal(f.fixed(-0.0001, 3), '-0.000');
});

test('a signed change uses the minus sign and prints a rounded-away change as ±0', () => {
  assert.equal(f.signed(1.234, 2), '+1.23');
  assert.equal(f.signed(-1.234, 2), '−1.23');
  assert.equal(f.signed(-0.001, 2), '±0.00');
  assert.equal(f.signedMetres(-0.75), '−0.75\u00a0m');
  assert.equal(f.signedMetres(0), '±0.00\u00a0m');
});

test('small criteria keep four significant digits instead of printing 0.0000', () => {
  assert.equal(f.fixedSmall(0.000123456), '0.0001235');
  assert.equal(f.fixedSmall(0.5), '0.5000');
  assert.equal(f.fixedSmall(0), '0.0000');
});

test('shares print as percent: one decimal by default, whole percent for prose', () => {
  assert.equal(f.percent(0.975), '97.5\u00a0%');
  assert.equal(f.percent(0.625, 0), '63\u00a0%');
  assert.equal(f.percentOf(0.9871), '98.7');
});

test('rough metres give one decimal below 10\u00a0m and whole metres from there', () => {
  assert.equal(f.roughMetres(7.46), '7.5\u00a0m');
  assert.equal(f.roughMetres(9.94), '9.9\u00a0m');
  assert.equal(f.roughMetres(10), '10\u00a0m');
  assert.equal(f.roughMetres(64.5), '65\u00a0m');
  assert.equal(f.metres(64.5), '64.5\u00a0m');
});

test('bits, milliseconds and seconds carry their unit after a no-break space, where no line breaks', () => {
  assert.equal(f.bits(4799.6), '4800\u00a0bits');
  assert.equal(f.bits(0.1234, 3), '0.123\u00a0bits');
  assert.equal(f.milliseconds(36.6), '37\u00a0ms');
  assert.equal(f.milliseconds(0.25, 1), '0.3\u00a0ms');
  assert.equal(f.seconds(1249), '1.25\u00a0s');
});

test('a count takes the plural unless it is one', () => {
  assert.equal(f.plural(1, 'cell'), '1 cell');
  assert.equal(f.plural(0, 'target'), '0 targets');
  assert.equal(f.plural(3, 'frontier region'), '3 frontier regions');
});
