// The ablation table's drawing, on the tree builder.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as paint from '../../widgets/render/ablation.js';
import { el, findAll, classes, text } from './fakes.js';

const row = (policy, over = {}) => ({
  policy, runs: 10, reached: 9, median_distance_to_target_m: 61.04, mean_total_distance_m: 98.25,
  mean_final_entropy_bits: 512.5, mean_cells_resolved: 0.90349, mean_bits_per_metre: 43.06,
  median_distance_to_90_m: null, median_distance_to_99_m: null, stall_steps: 0, steps: 400, ...over,
});
const table = {
  w_c: 0.35, seeds: 10,
  rows: [row('lawnmower', { reached: 0, median_distance_to_target_m: null }), row('nearest'), row('utility')],
  runs: Array.from({ length: 30 }, () => ({})),
};
const defaults = { windows: false, inflation: 0, blacklist: false, d_min_m: 0, hysteresis_bits: 0, split_cells: 0, localization: 'ideal', w_g: 0, range_m: 4.5, fov_deg: 240, beams: 61 };

test("each row's cells are the chapter's columns, rounded as the native table prints them", () => {
  const rows = paint.tableRows(el, table);
  assert.deepEqual(rows.map((r) => r.attrs['data-policy']), ['lawnmower', 'nearest', 'utility']);
  const cells = (r) => findAll(r, (n) => n.tag === 'td').map(text);
  assert.deepEqual(cells(rows[1]), ['9 / 10', '61.0\u00a0m', '98.3\u00a0m', '513\u00a0b', '90.3%', '43.1']);
  // No run reached the target: a dash, with no unit after it.
  assert.deepEqual(cells(rows[0]).slice(0, 2), ['0 / 10', '—']);
});

test('units are spans of their own, so that phone widths can move them to the heading', () => {
  const [, nearest] = paint.tableRows(el, table);
  const units = findAll(nearest, (n) => classes(n).includes('unit')).map(text);
  assert.deepEqual(units, ['\u00a0m', '\u00a0m', '\u00a0b', '%']);
});

test("the policy labels name their weights, the utility's at the table's w_C", () => {
  const heads = paint.tableRows(el, table).map((r) => text(r.children[0]));
  assert.deepEqual(heads, ['lawnmower (scripted sweep)', 'nearest frontier (wI = 0)', 'utility (wI = 1, wC = 0.35)']);
  // The details are the long form only (ablation-table.css hides them on a phone).
  const [utility] = paint.tableRows(el, { ...table, w_c: 1.2 }).slice(2);
  const [long] = findAll(utility, (n) => classes(n).includes('long'));
  assert.match(text(long), /wC = 1\.2\)$/);
});

test('the caption gives the seeds per policy, w_C and only the settings that differ', () => {
  assert.equal(paint.settingsText(defaults, defaults), '');
  const moved = { ...defaults, windows: true, blacklist: true, d_min_m: 0.5, localization: 'slam', w_g: 400 };
  const settings = paint.settingsText(moved, defaults);
  assert.equal(settings, 'with windows, blacklist on, d_min 0.5\u00a0m, SLAM with odometry drift, w_G = 400 for utility');
  assert.equal(paint.settingsText({ ...defaults, fov_deg: 90 }, defaults), 'a sensor of 4.5\u00a0m over 90° with 61 beams');
  const caption = paint.captionParts(el, table, settings);
  assert.equal(caption.map(text).join(''), `10 seeds per policy at wC = 0.35, ${settings}`);
  assert.equal(paint.captionParts(el, table, '').map(text).join(''), '10 seeds per policy at wC = 0.35');
});

test('the frame has seven headings, each with a long and a short form, and an empty body', () => {
  const view = paint.tableView(el);
  const heads = findAll(view.table, (n) => n.tag === 'th');
  assert.equal(heads.length, 7);
  for (const th of heads) {
    assert.deepEqual(th.children.map((c) => classes(c)[0]), ['long', 'short']);
  }
  assert.equal(text(heads[5].children[1]), 'cells %');
  assert.equal(view.body.children.length, 0);
  assert.equal(view.root.attrs.class, 'at-scroll');
  assert.equal(view.root.children[0], view.table);
});

test('the status line gives the runs, the wall-clock seconds and the workers', () => {
  assert.equal(paint.statusText(30, 1249, 2), '30 runs computed in 1.25\u00a0s in 2 Web Workers');
  assert.equal(paint.statusText(30, 3000, 1), '30 runs computed in 3.00\u00a0s in 1 Web Worker');
});

test('the figure draws each policy\'s median over its quartile band, metre by metre', () => {
  const row = (policy, q1, med, q3) => ({ policy, band: { lower_quartile: q1, median: med, upper_quartile: q3 } });
  const table = { rows: [row('nearest', [0, 0.2], [0.1, 0.5], [0.2, 0.6]), row('utility', [0, 0.4, 0.8], [0.1, 0.5, 0.9], [0.2, 0.6, 1])] };
  const fig = paint.bandFigure(el, table);
  const medians = findAll(fig, (n) => classes(n).includes('at-median'));
  assert.deepEqual(medians.map((m) => m.attrs['data-policy']), ['nearest', 'utility']);
  // Two metres wide: x = 26 + k / 2 · 428; y = 154 − share · 128.
  assert.equal(medians[1].attrs.points, '26.0,141.2 240.0,90.0 454.0,38.8');
  const [band] = findAll(fig, (n) => classes(n).includes('at-band'));
  assert.equal(band.attrs.points, '26.0,128.4 240.0,77.2 240.0,128.4 26.0,154.0', 'upper forward, lower back');
});
