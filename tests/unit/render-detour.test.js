// The Disambiguation Detour's drawing, built as a tree of plain objects.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as paint from '../../widgets/render/detour.js';
import { el, findAll, classes, text } from './fakes.js';

// A small corridor: 10 cells of 0.5 m, doors at cells 2 and 6–7, the alcove at 4.
const corridor = {
  layout: { length_m: 5, cell_m: 0.5, goal_m: 4, door_spacing_m: 2, start_hypotheses_m: [1, 3] },
  features: ['wall', 'wall', 'door', 'wall', 'alcove', 'wall', 'door', 'door', 'wall', 'wall'],
};
const scene = (over = {}) => ({
  corridor, width: 800, mapM: 1, trueM: 3, entropyBits: 1, phase: 'prior',
  belief: [0, 0.5, 0, 0, 0, 0.00005, 0.5, 0, 0, 0], ...over,
});
const byClass = (tree, cls) => findAll(tree, (n) => classes(n).includes(cls));

test('runs of equal features merge', () => {
  assert.deepEqual(paint.featureRuns(['a', 'a', 'b', 'a']), [
    { feature: 'a', from: 0, to: 2 }, { feature: 'b', from: 2, to: 3 }, { feature: 'a', from: 3, to: 4 },
  ]);
});

test('one door rect per run of door cells, and one alcove', () => {
  const { children } = paint.corridorFigure(el, scene());
  assert.equal(byClass(children, 'door').length, 2);
  assert.equal(byClass(children, 'alcove').length, 1);
  assert.equal(findAll(children, (n) => n.attrs.text === 'alcove').length, 1);
});

test('a belief bar per cell worth drawing, coloured by the phase', () => {
  const { children } = paint.corridorFigure(el, scene({ phase: 'posterior' }));
  const [bars] = byClass(children, 'belief');
  assert.deepEqual(classes(bars), ['belief', 'posterior']);
  assert.equal(bars.children.length, 2, 'p < 1e-4 is not drawn');
  assert.ok(bars.children.every((b) => b.attrs.height === 45), 'half the 90 px histogram');
});

test('the title states the robot, the MAP hypothesis and the entropy', () => {
  const { viewBox, children } = paint.corridorFigure(el, scene());
  assert.equal(children[0].tag, 'title');
  assert.equal(text(children[0]), 'Robot at 3.00\u00a0m; MAP hypothesis 1.00\u00a0m; H(bel) 1.000\u00a0bits.');
  assert.match(viewBox, /^0 0 800 \d+$/);
});

test('a narrow figure labels every other door spacing', () => {
  const ticks = (width) => findAll(paint.corridorFigure(el, scene({ width })).children,
    (n) => n.tag === 'text' && /^\d+(\u00a0m)?$/.test(n.attrs.text) && n.attrs.y > 220).map((n) => n.attrs.text);
  assert.deepEqual(ticks(800), ['0', '2', '4\u00a0m']);
  assert.deepEqual(ticks(400), ['0', '4\u00a0m']);
});

const cand = (name, info, cost, utility) =>
  ({ name, displacement_m: -2.5, info_bits: info, net_bits: info, cost_m: cost, utility });

test('the argmax row is marked; another choice of the policy gets its own badge', () => {
  const list = [cand('alcove_detour', 1, 3, -2), cand('direct_to_goal', 0, 2, -5)];
  const rows = paint.candidateRows(el, list, 0, 1, 'goal_greedy');
  assert.equal(rows[0].attrs['data-argmax'], 'true');
  assert.equal(rows[1].attrs['data-argmax'], false);
  assert.equal(text(rows[0].children[0]), 'alcove detourargmax U');
  assert.equal(text(rows[1].children[0]), 'direct to goalgoal-greedy picks');
  assert.equal(text(rows[0].children[1]), '−2.50\u00a0m');
});

test('the search root values sit beside the depth-1 bars; other rows get a dash', () => {
  const list = [cand('alcove_detour', 0, 2.5, -9), cand('forward_1', 0, 2.5, -9.5), cand('direct_to_goal', 0, 2.5, -9.5)];
  const lookahead = { values: [
    { action: 'detour', candidate: 'alcove_detour', value: -6.21, visits: 993 },
    { action: 'direct', candidate: 'direct_to_goal', value: -29.68, visits: 6 },
  ] };
  const rows = paint.candidateRows(el, list, 1, 0, 'pomcp', lookahead);
  const cell = (row) => findAll(row, (n) => n.attrs?.['data-field'] === 'lookahead')[0];
  assert.equal(text(cell(rows[0])), '-6.210 (993)');
  assert.equal(text(cell(rows[1])), '—');
  assert.equal(text(cell(rows[2])), '-29.680 (6)');
  assert.equal(text(rows[0].children[0]), 'alcove detourlookahead (POMCP) picks');
  assert.equal(paint.layoutLabel('two_away'), 'two-away');
  const plain = paint.candidateRows(el, list, 1, 1, 'entropy_greedy');
  assert.equal(text(cell(plain[0])), '—');
});

test("the utility bar runs from the zero mark to the value", () => {
  const [row] = paint.candidateRows(el, [cand('x', 0, 1, -20)], 0, 0, 'entropy_greedy');
  const [bar] = findAll(row, (n) => classes(n).includes('bar') && classes(n).includes('utility'));
  const [zero] = findAll(row, (n) => classes(n).includes('zero'));
  // The axis spans −20 … 10: zero sits at two thirds, the bar reaches back to the left end.
  assert.ok(Math.abs(parseFloat(zero.attrs.style.left) - 200 / 3) < 1e-9, zero.attrs.style.left);
  assert.equal(bar.attrs.style.left, '0%');
});

test('values that round to zero print without a sign', () => {
  assert.equal(paint.fixed3(-0.0001), '0.000');
  assert.equal(paint.fixed3(-0.0123), '-0.012');
});

test('the trial sentence names every policy with its label', () => {
  const summary = { noise: 0.1, base_seed: 24, policies: [
    { policy: 'entropy_greedy', trials: 200, success_rate: 0.985, mean_steps: 9, digest: 'a' },
    { policy: 'goal_greedy', trials: 200, success_rate: 0.5, mean_steps: 4, digest: 'b' },
  ] };
  assert.equal(paint.trialsText(summary), '200 trials at noise 0.100 from seed 24: entropy-greedy 98.5\u00a0%, goal-greedy 50.0\u00a0%');
  assert.equal(paint.trialRows(el, summary)[1].attrs['data-policy'], 'goal_greedy');
});
