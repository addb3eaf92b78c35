// The stopping curve's drawing, on the tree builder.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as paint from '../../widgets/render/stopping.js';
import { el, findAll, classes, text } from './fakes.js';

const stopAt = (point, distance_m, share, reason = 'gain_rate') => ({
  point, distance_m, cleared_bits: 4000 * share, share, remaining_m: 64 - distance_m,
  remaining_share: 1 - share, reason, decision_rate: reason === 'gain_rate' ? 3 : null,
});

// Five states of a 64 m run; decisions at states 0, 2 and 3 with best rates 40, 6 and 3\u00a0b/m.
const chart = {
  total_distance_m: 64, full_cleared_bits: 4000,
  points: [
    { distance_m: 0, share: 0 }, { distance_m: 8, share: 0.3 }, { distance_m: 20, share: 0.6 },
    { distance_m: 40, share: 0.9 }, { distance_m: 64, share: 1 },
  ],
  decisions: [
    { point: 0, distance_m: 0, best_rate: 40 }, { point: 2, distance_m: 20, best_rate: 6 },
    { point: 3, distance_m: 40, best_rate: 3 },
  ],
  bands: [
    { above: null, up_to: 3, stop: stopAt(4, 64, 1, 'no_frontiers') },
    { above: 3, up_to: 6, stop: stopAt(3, 40, 0.9) },
    { above: 6, up_to: null, stop: stopAt(2, 20, 0.6) },
  ],
};

const figure = (epsilon, width = 640, height = 340) => {
  const stop = paint.pickStop(chart.bands, epsilon);
  const fig = paint.stoppingFigure(el, { chart, epsilon, stop, width, height, rateMax: 30, title: 'the readout', titleId: 't' });
  return { ...fig, stop, g: paint.geometry(chart, width, height, 30) };
};
const byClass = (children, cls) => findAll(children, (n) => classes(n).includes(cls));
/** A path's `d` as [x, y] pairs. */
const vertices = (d) => d.split(/[ML]/).filter(Boolean).map((p) => p.split(',').map(Number));

test('ε picks the band that holds it: the lower end exclusive, the upper inclusive', () => {
  assert.equal(paint.pickStop(chart.bands, 0).point, 4);
  assert.equal(paint.pickStop(chart.bands, 3).point, 4);
  assert.equal(paint.pickStop(chart.bands, 3.01).point, 3);
  assert.equal(paint.pickStop(chart.bands, 6).point, 3);
  assert.equal(paint.pickStop(chart.bands, 29).point, 2);
});

test('the curve is solid through the stop and dashed from it to the end of the run', () => {
  const { children, g } = figure(5);
  const [solid] = byClass(children, 'sc-curve');
  const [rest] = byClass(children, 'sc-curve-rest');
  const at = (p) => [Number(g.x(p.distance_m).toFixed(1)), Number(g.y(p.share).toFixed(1))];
  assert.deepEqual(vertices(solid.attrs.d), chart.points.slice(0, 4).map(at));
  assert.deepEqual(vertices(rest.attrs.d), chart.points.slice(3).map(at));
  // The full run's last point tops the curve panel, short of the axis' round end.
  const [x, y] = vertices(rest.attrs.d).at(-1);
  assert.equal(y, g.top);
  assert.ok(x < g.right);
});

test('the distance axis ends on a round tick past the run, and the share axis runs 0–100\u00a0%', () => {
  const { children, g } = figure(5);
  const ticks = byClass(children, 'sc-tick').map(text);
  assert.deepEqual(ticks.slice(0, 8), ['0', '10', '20', '30', '40', '50', '60', '70']);
  assert.equal(g.maxX, 70);
  for (const label of ['0%', '25%', '50%', '75%', '100%']) assert.ok(ticks.includes(label), label);
});

test('the ε line sits at ε on the rate scale, and the dot under it is the one that fired', () => {
  const { children, g } = figure(5);
  const [line] = byClass(children, 'sc-eps');
  assert.equal(line.attrs.y1, g.yRate(5));
  assert.equal(line.attrs.y1, line.attrs.y2);
  assert.equal(text(byClass(children, 'sc-eps-label')[0]), 'ε = 5');
  const fired = byClass(children, 'sc-rate-fired');
  assert.equal(fired.length, 1);
  assert.equal(fired[0].attrs.cx, g.x(40));
  assert.equal(fired[0].attrs.cy, g.yRate(3));
  // A higher ε moves the line up (smaller y) and the stop to the earlier decision.
  const high = figure(10);
  assert.ok(byClass(high.children, 'sc-eps')[0].attrs.y1 < line.attrs.y1);
  assert.equal(byClass(high.children, 'sc-rate-fired')[0].attrs.cx, g.x(20));
});

test('a rate above the slider range is a triangle at the top of the panel, not a clipped dot', () => {
  const { children, g } = figure(5);
  const rates = byClass(children, 'sc-rate');
  assert.deepEqual(rates.map((n) => n.tag), ['path', 'circle', 'circle']);
  assert.ok(rates[0].attrs.d.includes(`,${g.rateTop - 4}Z`), rates[0].attrs.d);
  assert.equal(text(rates[1]), '20.0\u00a0m: best I/C 6.0\u00a0b/m');
});

test('the stop marker sits on the curve at the stop, labelled with its distance and share', () => {
  const { children, g } = figure(5);
  const [dot] = byClass(children, 'sc-stop');
  assert.deepEqual([dot.attrs.cx, dot.attrs.cy], [g.x(40), g.y(0.9)]);
  const [label] = byClass(children, 'sc-stop-label');
  assert.equal(text(label), 'stop: 40\u00a0m, 90\u00a0%');
  // Right of the middle, the label reads leftwards from the marker.
  assert.equal(label.attrs['text-anchor'], 'end');
  assert.equal(byClass(children, 'sc-stop-line').length, 3);
});

test('the figure is named by the readout and sized to its room', () => {
  const { viewBox, children } = figure(5, 400, 300);
  assert.equal(viewBox, '0 0 400 300');
  assert.equal(children[0].tag, 'title');
  assert.equal(children[0].attrs.id, 't');
  assert.equal(text(children[0]), 'the readout');
  assert.deepEqual(paint.figureSize(0), { width: 640, height: 340 });
  assert.deepEqual(paint.figureSize(380), { width: 380, height: 300 });
  assert.deepEqual(paint.figureSize(2000), { width: 960, height: 340 });
});

test('the readout says where the floor stops and what the rest buys, or that it never fires', () => {
  assert.equal(paint.describeStop(paint.pickStop(chart.bands, 5), chart, 5),
    'At ε = 5\u00a0b/m the robot stops at 40\u00a0m holding 90\u00a0% of the information; the remaining 24\u00a0m would buy 10\u00a0%.');
  assert.equal(paint.describeStop(paint.pickStop(chart.bands, 1), chart, 1),
    'At ε = 1\u00a0b/m the floor never fires: the run drives all 64\u00a0m and ends (no frontiers) with all 4000\u00a0bits it can clear.');
  assert.equal(paint.runText({ seed: 3, policy: 'utility', w_c: 0.35 }, chart, 41.6),
    'seed 3, utility, w_C = 0.35: 64\u00a0m and 4000\u00a0bits with the floor off · computed in 42\u00a0ms');
});
