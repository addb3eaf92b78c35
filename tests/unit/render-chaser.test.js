// The Frontier Chaser's drawing, against a recording 2D context.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as paint from '../../widgets/render/chaser.js';
import { classes, fakeContext, el, findAll, text } from './fakes.js';
import { limits } from './limits-fixture.js';

const theme = {
  unknown: [100, 100, 100], free: [250, 250, 250], occupied: [0, 0, 0],
  frontier: 'orange', region: 'blue', candidate: 'purple', chosen: 'green',
  robot: 'navy', focus: 'red', fg: 'black', muted: 'grey',
};
const candidate = (x, y, chosen, frontier = 0) =>
  ({ target: [x, y], chosen, frontier, info_bits: 13.7, cost_m: 4.7, utility: 12.05 });

function scene(over = {}) {
  return {
    cells: 'cells', width: 10, regionCells: [], regionIds: [], path: [], robot: [2, 3], heading: 0,
    candidates: [], highlight: null, ...over,
  };
}

test('unknown cells keep the unknown colour; firm ones take the free or occupied colour', () => {
  const px = new Uint8ClampedArray(12);
  paint.shadeBelief(new Float64Array([0, -20, 20]), px, theme);
  assert.deepEqual([...px], [100, 100, 100, 255, 250, 250, 250, 255, 0, 0, 0, 255]);
});

/** Each stroke or fill with its style and the shapes of its path: `[{ op, style, width, shapes }]`. */
function paths(calls) {
  const out = [];
  let shapes = [];
  const style = { strokeStyle: null, fillStyle: null, lineWidth: null };
  for (const [k, ...args] of calls) {
    if (k.endsWith('=')) style[k.slice(0, -1)] = args[0];
    else if (k === 'beginPath') shapes = [];
    else if (k === 'arc' || k === 'rect') shapes.push([k, ...args.slice(0, k === 'arc' ? 3 : 4)]);
    else if (k === 'stroke' || k === 'fill') {
      out.push({ op: k, style: k === 'stroke' ? style.strokeStyle : style.fillStyle, width: style.lineWidth, shapes });
    }
  }
  return out;
}

test('shading with the last shaded log odds redraws only the cells that changed, to the same bytes', () => {
  const shown = new Float64Array(3).fill(NaN);
  const px = new Uint8ClampedArray(12);
  paint.shadeBelief(new Float64Array([0, -20, 20]), px, theme, shown);
  assert.deepEqual([...shown], [0, -20, 20]);
  px.fill(7); // anything left in place shows that the cell was skipped
  paint.shadeBelief(new Float64Array([0, 20, 20]), px, theme, shown);
  assert.deepEqual([...px], [7, 7, 7, 7, 0, 0, 0, 255, 7, 7, 7, 7]);
  const full = new Uint8ClampedArray(12);
  paint.shadeBelief(new Float64Array([0, 20, 20]), full, theme);
  assert.deepEqual([...px.slice(4, 8)], [...full.slice(4, 8)]);
});

test('the chosen candidate has a larger ring and a cross-hair; the others a plain ring', () => {
  const { ctx, calls } = fakeContext();
  paint.drawMap(ctx, scene({ candidates: [candidate(9, 30, true), candidate(43, 9, false), candidate(20, 2, false)] }), theme);
  const c = paint.CELL_PX;
  const rings = paths(calls).filter((p) => p.op === 'stroke' && p.shapes.some(([k, , , r]) => k === 'arc' && r !== 0.9 * c));
  assert.deepEqual(rings.map((p) => [p.style, p.shapes]), [
    ['purple', [['arc', 43.5 * c, 9.5 * c, 7], ['arc', 20.5 * c, 2.5 * c, 7]]],
    ['green', [['arc', 9.5 * c, 30.5 * c, 11]]],
  ]);
  // Four arms of the cross-hair: four moveTo/lineTo pairs centred on the winner.
  const arms = calls.filter(([k, x, y]) => k === 'lineTo' && (x === 9.5 * c || y === 30.5 * c) && Math.hypot(x - 9.5 * c, y - 30.5 * c) === 15);
  assert.equal(arms.length, 4);
  // Each ring starts at its own rim: no stray line joins one ring to the next.
  const rim = calls.filter(([k]) => k === 'moveTo').map((m) => m.slice(1, 3));
  assert.ok(rim.some(([x, y]) => x === 43.5 * c + 7 && y === 9.5 * c));
  assert.ok(rim.some(([x, y]) => x === 20.5 * c + 7 && y === 2.5 * c));
});

test('the highlighted candidate is drawn in the focus colour and its frontier region lit', () => {
  const { ctx, calls } = fakeContext();
  const candidates = [candidate(1, 1, true, 7), candidate(4, 4, false, 8)];
  paint.drawMap(ctx, scene({ candidates, highlight: 1, regionCells: [11, 12, 13], regionIds: [7, 8, 8] }), theme);
  const c = paint.CELL_PX;
  const cell = (x, y) => ['rect', x * c + 1, y * c + 1, c - 2, c - 2];
  const fills = paths(calls).filter((p) => p.op === 'fill' && p.shapes.every(([k]) => k === 'rect'));
  assert.deepEqual(fills.map((p) => [p.style, p.shapes]), [['orange', [cell(1, 1)]], ['blue', [cell(2, 1), cell(3, 1)]]]);
  const focused = paths(calls).filter((p) => p.style === 'red');
  assert.deepEqual(focused.map((p) => [p.width, p.shapes]), [[4, [['arc', 4.5 * c, 4.5 * c, 7]]]]);
});

test('the path starts at the robot and runs through every waypoint', () => {
  const { ctx, calls } = fakeContext();
  paint.drawMap(ctx, scene({ path: [3, 3, 4, 5] }), theme);
  const c = paint.CELL_PX;
  const i = calls.findIndex(([k]) => k === 'setLineDash');
  assert.deepEqual(calls.slice(i + 2, i + 5).map((x) => x.slice(0, 3)),
    [['moveTo', 2.5 * c, 3.5 * c], ['lineTo', 3.5 * c, 3.5 * c], ['lineTo', 4.5 * c, 5.5 * c]]);
});

test('the sparkline draws the recent rate over the average, scaled to both after the first two metres', () => {
  const { ctx, calls } = fakeContext(480, 96);
  const trace = [
    { distance_m: 0.5, bits_per_metre: 900, recent_bits_per_metre: 900 },
    { distance_m: 2, bits_per_metre: 60, recent_bits_per_metre: 30 },
    { distance_m: 10, bits_per_metre: 40, recent_bits_per_metre: 120 },
  ];
  paint.drawSparkline(ctx, trace, theme);
  assert.ok(calls.some(([k, t]) => k === 'fillText' && t === '120\u00a0b/m'));
  const lines = paths(calls).filter((p) => p.op === 'stroke');
  assert.deepEqual(lines.map((p) => [p.style, p.width]), [['grey', 1.5], ['green', 2]], 'average first, thin; recent on top');
  const ys = calls.filter(([k]) => k === 'lineTo' || k === 'moveTo').map((p) => p[2]);
  assert.deepEqual(ys.slice(0, 3), [0, 92 - 88 / 2, 92 - 88 / 3], 'the average: its first scan runs off the top');
  assert.deepEqual(ys.slice(3), [0, 92 - 88 / 4, 4], 'the recent rate: its largest later value touches the top pad');
});

test('a sparkline of one point draws nothing but the clear', () => {
  const { ctx, calls } = fakeContext();
  paint.drawSparkline(ctx, [{ distance_m: 0, bits_per_metre: 0 }], theme);
  assert.deepEqual(calls.map(([k]) => k), ['clearRect']);
});

test('hovering finds the candidate within a couple of cells, else none', () => {
  const cs = [candidate(9, 30, true), candidate(43, 9, false)];
  assert.equal(paint.candidateAt(cs, 43.6, 10.9), 1);
  assert.equal(paint.candidateAt(cs, 20, 20), null);
});

test('the candidate rows mark the chosen one and report focus to the element', () => {
  const seen = [];
  const rows = paint.candidateRows(el, [candidate(9, 30, true), candidate(43, 9, false)], 'utility', (k) => seen.push(k));
  assert.equal(rows.length, 2);
  assert.equal(rows[0].attrs.class, 'chosen');
  assert.equal(rows[1].attrs.class, null);
  assert.equal(text(rows[0].children[0]), '1 ✓');
  assert.equal(text(rows[1].children[2]), '13.7');
  rows[1].attrs.onfocus();
  rows[1].attrs.onblur();
  assert.deepEqual(seen, [1, null]);
});

test('the lawnmower gets one row saying why it has no candidates', () => {
  const rows = paint.candidateRows(el, [], 'lawnmower', () => {});
  assert.equal(rows.length, 1);
  assert.match(text(rows[0]), /sweep written before it saw the map/);
  assert.match(text(paint.candidateRows(el, [], 'utility', () => {})[0]), /^No candidates\.$/);
});

test('the view has the six readouts the element fills', () => {
  const view = paint.chaserView(el);
  const outputs = findAll(view.root, (n) => n.tag === 'output').map((n) => n.attrs.class);
  assert.deepEqual(outputs, Object.keys(paint.readoutTexts({ distance_m: 1, entropy_bits: 4000, cells_resolved: 0.5, bits_per_metre: 2, step: 3 }, 4800)));
  assert.equal(paint.readoutTexts({ distance_m: 1, entropy_bits: 4000, cells_resolved: 0.5, bits_per_metre: 2, step: 3 }, 4800).cleared, '800\u00a0bits');
});

const reasons = limits().chaser.stop_reasons;
const summary = (stop_reason, frontiers_left = 0, blacklisted = 0) => ({ stop_reason, frontiers_left, blacklisted });

test("the stop reason is printed in the core's words, an unknown one as it is", () => {
  assert.equal(paint.stopText(summary('budget'), reasons), 'the distance budget is spent');
  assert.equal(paint.stopText(summary('odd_reason'), reasons), 'odd_reason');
});

test('a run that stops with frontiers drawn says how many, and how many targets it gave up', () => {
  assert.equal(paint.stopText(summary('all_blacklisted', 2, 3), reasons),
    'frontiers remain, every reachable one blacklisted (2 frontier regions left, 3 targets blacklisted)');
  assert.equal(paint.stopText(summary('stalled', 1), reasons),
    'stalled: it kept rescanning the frontier under its wheels (1 frontier region left)');
});

test('a blacklisted target is crossed out, in the focus colour when highlighted, with its reason', () => {
  const listed = [{ target: [4, 5], decision: 12, choices: 5, grew_cells: 3 }, { target: [8, 1], decision: 20, choices: 5, grew_cells: 0 }];
  const { ctx, calls } = fakeContext();
  paint.drawMap(ctx, scene({ blacklisted: listed, listedHighlight: 1 }), theme);
  const c = paint.CELL_PX;
  const crossAt = (x, y) => calls.filter(([k, px, py]) => k === 'lineTo' && Math.abs(px - (x + 0.5) * c) === 7 && Math.abs(py - (y + 0.5) * c) === 7);
  assert.equal(crossAt(4, 5).length, 2);
  assert.equal(crossAt(8, 1).length, 2);
  assert.ok(calls.some(([k, v]) => k === 'strokeStyle=' && v === 'red'));
  const rule = limits().chaser.robustness.blacklist_rule;
  assert.equal(paint.listedText(listed[0], rule),
    'Blacklisted at decision 12: chosen 5 decisions in a row while the known map grew by 3 cells (the rule asks for 10 within 5).');
  assert.match(paint.listedText({ ...listed[0], grew_cells: -2 }, rule), /while the known map shrank by 2 cells/);
  const rows = paint.listedRows(el, listed, rule, () => {});
  assert.equal(rows.length, 2);
  assert.match(text(rows[1]), /^✗ 8, 1: Blacklisted at decision 20/);
  assert.equal(rows[0].attrs.tabindex, 0);
});

test('with a pose graph the rows, tooltip and announcement carry G; a loop candidate names its node', () => {
  const frontier = { ...candidate(9, 30, true), graph_gain: -0.0012, close_loop: null };
  const loop = { ...candidate(4, 5, false, null), graph_gain: 0.0734, close_loop: 17 };
  const rows = paint.candidateRows(el, [frontier, loop], 'utility', () => {});
  assert.equal(text(rows[0].children[4]), '-0.001');
  assert.equal(text(rows[1].children[4]), '0.073');
  assert.match(rows[1].attrs['aria-label'], /loop closure with node 17/);
  assert.match(paint.tooltipText(loop, 1), /G = 0\.0734\u00a0nats\/dof · U = /);
  assert.match(paint.decisionText(loop), /^Going back to close the loop with node 17 at 4, 5: .*G 0\.0734/);
  // Without a pose graph G is absent, not a zero.
  const ideal = { ...candidate(9, 30, true), graph_gain: null, close_loop: null };
  assert.equal(text(paint.candidateRows(el, [ideal], 'utility', () => {})[0].children[4]), '—');
  assert.doesNotMatch(paint.tooltipText(ideal, 0), /G =/);
  assert.match(paint.decisionText(ideal), /^Heading for frontier at 9, 30/);
});

test('the SLAM readouts print each figure, and dashes with ideal localization', () => {
  const t = paint.slamReadoutTexts({ trajectory_error_m: 0.0634, map_error_cells: 1, ln_d_opt: 9.1234, loop_closures: 22 });
  assert.deepEqual(t, { trajectory: '0.063\u00a0m', mapError: '1 cell', dopt: '9.123', closures: '22' });
  assert.deepEqual(Object.values(paint.slamReadoutTexts(null)), ['—', '—', '—', '—']);
});

test('the graph overlay draws odometry and loop closures apart, in metres scaled to the map', () => {
  const { ctx, calls } = fakeContext();
  const graph = {
    nodes: [0.15, 0.15, 0, 0.3, 0.15, 0, 0.3, 0.3, 1.5], truth: [],
    factors: [0, 1, 0, 1, 2, 0, 0, 2, 1], true_path: [0.15, 0.15, 0.31, 0.16], true_pose: [0.3, 0.3, 0],
  };
  paint.drawGraph(ctx, graph, 0.15, { ...theme, truth: 'crimson', graph: 'steelblue' });
  const lines = calls.filter(([k]) => k === 'lineTo').map(([, x, y]) => [x, y]);
  // The true path (1 segment), two odometry factors, one loop closure.
  assert.equal(lines.length, 4);
  assert.deepEqual(lines[3], [16, 16]); // node 2 at (0.3, 0.3) m = 2 cells = 16 px
  const widths = calls.filter(([k]) => k === 'lineWidth=').map(([, w]) => w);
  assert.ok(widths.includes(3), 'loop closures drawn thick');
  paint.drawGraph(ctx, null, 0.15, theme); // ideal: nothing
});

test('compare mode draws a line and a label per run, and a ring per crossing on the leader\'s curve', () => {
  const trace = (pts) => pts.map(([distance_m, cells_resolved]) => ({ distance_m, cells_resolved }));
  const runs = [
    { policy: 'nearest', trace: trace([[0, 0.1], [1, 0.4], [4, 0.5]]) },
    { policy: 'utility', trace: trace([[0, 0.1], [2, 0.45], [8, 0.9]]) },
  ];
  const crossings = [{ distance_m: 2, leader: 'utility', other: 'nearest' }];
  const chart = paint.compareChart(el, { runs, crossings });
  const lines = findAll(chart, (n) => classes(n).includes('compare-line'));
  assert.deepEqual(lines.map((l) => l.attrs['data-policy']), ['nearest', 'utility']);
  // x: 28 + d / 8 · 424; y: 172 − share · 144.
  assert.equal(lines[1].attrs.points, '28.0,157.6 134.0,107.2 452.0,42.4');
  const [ring] = findAll(chart, (n) => classes(n).includes('compare-crossing'));
  assert.deepEqual([ring.attrs.cx, ring.attrs.cy], [134, 172 - 0.45 * 144]);
  assert.deepEqual(findAll(chart, (n) => classes(n).includes('compare-label')).map(text), ['nearest', 'utility']);
  assert.equal(paint.crossingsText(crossings), 'The curves cross 1 time: at 2.0\u00a0m (utility ahead).');
  assert.match(paint.crossingsText([]), /never cross/);
});
