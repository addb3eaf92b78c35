// The D-optimality figure's drawing, built as a tree of plain objects.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as paint from '../../widgets/render/dopt.js';
import { el, findAll, classes, text } from './fakes.js';

const node = (x, y) => ({ estimate: { x, y, theta: 0 }, truth: { x, y } });
const ellipse = (semi) => ({ x: 0, y: 0, angle: 0, semi_major: semi, semi_minor: semi / 2 });
const graph = {
  nodes: [node(0, 0), node(1, 0), node(1, 1)],
  edges: [{ from: 0, to: 1, kind: 'odometry' }, { from: 1, to: 2, kind: 'odometry' }, { from: 2, to: 0, kind: 'loop_closure' }],
  ellipses: [ellipse(0), ellipse(0.1), ellipse(0.2)],
  gauge: 0,
};

test('the gauge has no ellipse; the others are magnified by the scale', () => {
  const layers = paint.graphLayers(el, graph, { decisionNodes: 2, scale: 5, centre: [6, 4.5] });
  assert.equal(layers.ellipses[0].tag, 'g');
  assert.deepEqual(layers.ellipses.slice(1).map((e) => e.attrs.rx), [0.5, 1]);
});

test("nodes after the decision's are the branch's; the first is the gauge; the robot comes last", () => {
  const { nodes } = paint.graphLayers(el, graph, { decisionNodes: 2, scale: 1, centre: [6, 4.5] });
  assert.deepEqual(nodes.map((n) => n.attrs.class), ['dopt-node gauge', 'dopt-node', 'dopt-node branch-node', 'dopt-robot']);
});

test('a loop closure is a curve bulging towards the centre, odometry a straight line', () => {
  const { edges } = paint.graphLayers(el, graph, { decisionNodes: 3, scale: 1, centre: [6, 4.5] });
  assert.deepEqual(edges.map((e) => e.tag), ['line', 'line', 'path']);
  // Two poses 1 cm apart on the x axis, the centre above: the control points lie above.
  const d = paint.loopArc({ x: 0, y: 0 }, { x: 0.01, y: 0 }, [0, 5]);
  const [, , c1y] = d.split(' ').slice(3).map(Number);
  assert.ok(c1y > 0.5, d);
  const below = paint.loopArc({ x: 0, y: 0 }, { x: 0.01, y: 0 }, [0, -5]).split(' ').slice(3).map(Number)[2];
  assert.ok(below < -0.5);
});

test('the ellipse scale is the largest nice factor that fits', () => {
  assert.equal(paint.ellipseScale([{ ellipses: [ellipse(0.1)] }]), 10);
  assert.equal(paint.ellipseScale([{ ellipses: [ellipse(0.1)] }, { ellipses: [ellipse(0.5)] }]), 2);
  assert.equal(paint.ellipseScale([{ ellipses: [ellipse(100)] }]), 0.1);
});

const view = (branch, before, after, err) => ({
  branch,
  before: { log_det: before, d_opt: 10, a_opt: 1, e_opt: 0.1 },
  after: { log_det: after, d_opt: branch === 'push_on' ? 10 : 12, a_opt: 1, e_opt: 0.1 },
  error_before_m: err, error_after_m: err / 2,
});

test("the bars print each change from the decision, and 'no change' as ±0", () => {
  const views = {
    decision: { error_m: 0.6 },
    push_on: view('push_on', 100, 150, 0.9), close_loop: view('close_loop', 100, 160, 0.8),
  };
  const parts = paint.criteriaBars(el, views, ['push_on', 'close_loop'], 'close_loop');
  const cell = (metric, branch) => findAll(parts, (n) => classes(n).includes(`metric-${metric}`))[0]
    .children.find((c) => classes(c).includes(branch));
  const delta = (metric, branch) => text(cell(metric, branch).children.at(-1));
  assert.equal(delta('d_opt', 'push_on'), 'Δ ±0.00');
  assert.equal(delta('d_opt', 'close_loop'), 'Δ +2.00');
  // The error row has the three states, and its Δ is from the decision too: 0.4 − 0.6.
  const nums = (metric, branch) => findAll(cell(metric, branch), (n) => classes(n).includes('num'))
    .map((n) => [classes(n)[1], text(n)]);
  assert.deepEqual(nums('error', 'close_loop'), [['decision', '0.60'], ['reckoned', '0.80'], ['optimised', '0.40']]);
  assert.deepEqual(nums('d_opt', 'close_loop'), [['decision', '10.00'], ['optimised', '12.00']]);
  assert.equal(delta('error', 'close_loop'), 'Δ −0.20');
  const better = (metric) => text(findAll(parts, (n) => classes(n).includes(`metric-${metric}`))[0].children[0]);
  assert.equal(better('a_opt'), 'A-opt↑ higher is better');
  assert.equal(better('error'), 'trajectory error (m)↓ lower is better');
  const shown = findAll(parts, (n) => classes(n).includes('shown'));
  assert.ok(shown.length > 0 && shown.every((n) => classes(n).includes('close_loop')));
  // Normalised to the row's largest value: 160 fills the track.
  const fills = findAll(parts, (n) => classes(n).includes('fill') && n.attrs.style);
  assert.equal(fills.find((f) => f.attrs.style.width === '100%') !== undefined, true);
});

test('a g2o graph: one path per edge kind, the viewBox around the nodes', () => {
  const { viewBox, children } = paint.g2oFigure(el, {
    nodes: [{ x: 0, y: 0 }, { x: 1, y: 0 }, { x: 2, y: 0 }],
    edges: [{ from: 0, to: 1, kind: 'odometry' }, { from: 1, to: 2, kind: 'odometry' }, { from: 0, to: 2, kind: 'loop_closure' }],
  });
  assert.deepEqual(children.map((c) => c.attrs.d), ['M0 0L1 0M1 0L2 0', 'M0 0L2 0', 'M0 0h0M1 0h0M2 0h0', 'M0 0h0']);
  // 2 m wide, widened to a quarter of that in height, padded by 5 %.
  const expected = [-0.1, -0.35, 2.2, 0.7];
  viewBox.split(' ').map(Number).forEach((v, i) => assert.ok(Math.abs(v - expected[i]) < 1e-12, viewBox));
});

test('the map frame draws the apartment and the rooms it is given', () => {
  const v = paint.mapView(el, el, { width: 12, height: 9, rooms: [['A', 1, 0.6], ['E', 6, 8.55]] });
  assert.deepEqual(findAll(v.svg, (n) => classes(n).includes('dopt-wall')).map((n) => [n.attrs.width, n.attrs.height]), [[12, 9]]);
  const labels = findAll(v.svg, (n) => n.tag === 'text');
  assert.deepEqual(labels.map(text), ['A', 'E']);
  assert.ok(Math.abs(labels[0].attrs.y - 8.4) < 1e-12 && Math.abs(labels[1].attrs.y - 0.45) < 1e-12, 'y flipped');
});

test('the worked example names its rows from the core, not from JS', () => {
  const w = {
    per_edge_log_det: 18.996,
    chains: [{ steps: 3, free_nodes: 3, factors: 3, log_det: 57, d_opt: 562.29 }],
    loop_closure: { steps: 7, increment: 9.6, closed_form: 9.6, log_det_after: 1, d_opt_after: 2 },
  };
  const parts = paint.workedExample(el, w);
  const rows = findAll(parts, (n) => n.tag === 'tr').slice(1).map((r) => text(r.children[0]));
  assert.deepEqual(rows, ['3-step chain', '7-step chain + 1 loop closure']);
});
