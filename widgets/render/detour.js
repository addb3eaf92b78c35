// Drawing for <disambiguation-detour>: pure functions of plain data and a builder (`svg`
// or `h` from base.js in the page, a string or tree builder under node).
import { UNIT_SPACE, bits, fixed, fixedZero, metres, percent, signedMetres } from '../format.js';

/** The figure's precision for bits, metres and utilities: three decimals, never a -0.000. */
export const fixed3 = (x) => fixedZero(x, 3);

/** A core name as prose: `alcove_detour` → "alcove detour", `forward_2` → "forward ×2". */
export const prettyName = (name) => name.replace(/_/g, ' ').replace(/ (\d)$/, ' ×$1');

/** A policy's label: `entropy_greedy` → "entropy-greedy", `pomcp` → "lookahead (POMCP)". */
export const policyLabel = (policy) => (policy === 'pomcp' ? 'lookahead (POMCP)' : policy.replace(/_/g, '-'));

/** A layout's label: `two_away` → "two-away". */
export const layoutLabel = (layout) => layout.replace(/_/g, '-');

/** Runs of equal features along the corridor: [{ feature, from, to }] in cells, `to` exclusive. */
export function featureRuns(features) {
  const runs = [];
  features.forEach((f, i) => {
    const last = runs[runs.length - 1];
    if (last && last.feature === f) last.to = i + 1;
    else runs.push({ feature: f, from: i, to: i + 1 });
  });
  return runs;
}

/**
 * The corridor strip above the belief histogram, sharing one metre axis. `scene` =
 * { corridor (the core's), width (px), mapM, trueM, entropyBits, belief, phase
 * ('prior' | 'posterior') }. Returns the viewBox and the children of the figure.
 */
export function corridorFigure(svg, { corridor: c, width: W, mapM, trueM, entropyBits, belief, phase }) {
  const { length_m: len, cell_m: cell } = c.layout;
  const narrow = W < 560;
  const left = 34;
  const right = 14;
  const x = (m) => left + ((W - left - right) * m) / len;
  const cellW = x(cell) - x(0);
  const top = 26; // corridor's upper wall
  const floor = 44; // corridor's height
  const histTop = top + floor + 54; // room for the alcove and hypothesis labels
  const histH = 90;
  const H = histTop + histH + 28;
  const label = (px, py, text, anchor, cls = 'label muted') =>
    svg('text', { class: cls, x: px, y: py, 'text-anchor': anchor, text });
  const line = (cls, x1, x2, y1, y2) => svg('line', { class: cls, x1, x2, y1, y2 });

  const layer = [];
  let alcove = null;
  // Floor and walls; doors are openings in the upper wall, the alcove a recess in the lower.
  layer.push(svg('rect', { class: 'floor', x: x(0), y: top, width: x(len) - x(0), height: floor }));
  for (const run of featureRuns(c.features)) {
    const x0 = x(run.from * cell - cell / 2);
    const x1 = x(run.to * cell - cell / 2);
    if (run.feature === 'door') layer.push(svg('rect', { class: 'door', x: x0, y: top - 8, width: x1 - x0, height: 8 }));
    if (run.feature === 'alcove') alcove = [x0, x1];
  }
  layer.push(line('wall', x(0), x(len), top, top), line('wall', x(0), x(len), top + floor, top + floor));
  if (alcove) {
    // A recess in the lower wall: floor colour over the wall, walled on three sides.
    const [x0, x1] = alcove;
    const b = top + floor;
    layer.push(svg('rect', { class: 'floor', x: x0, y: b - 2, width: x1 - x0, height: 14 }));
    layer.push(svg('path', { class: 'alcove', d: `M${x0} ${b} V${b + 12} H${x1} V${b}` }));
    layer.push(label((x0 + x1) / 2, b + 26, 'alcove', 'middle', 'label'));
  }

  // Goal: a flag; start hypotheses: ticks under the floor.
  const gx = x(c.layout.goal_m);
  layer.push(line('goal', gx, gx, top - 16, top + floor + 12), label(gx + 4, top - 12, 'goal', undefined, 'label'));
  c.layout.start_hypotheses_m.forEach((m, i) => layer.push(label(x(m), top + floor + 26, `H${i + 1}`, 'middle')));

  // MAP hypothesis (outlined diamond) and the true robot (filled disc).
  const my = top + floor / 2;
  const mx = x(mapM);
  layer.push(svg('path', { class: 'map-marker', d: `M${mx} ${my - 13} l9 13 l-9 13 l-9 -13 z` }));
  layer.push(svg('circle', { class: 'truth-marker', cx: x(trueM), cy: my, r: 6 }));

  // Belief histogram: one bar per cell on a fixed 0–1 axis, so a collapse reads as height.
  const y = (p) => histTop + histH * (1 - p);
  layer.push(line('axis', x(0), x(len), y(0), y(0)));
  layer.push(label(left - 6, y(1) + 4, '1', 'end'), label(left - 6, y(0) + 4, '0', 'end'));
  layer.push(label(x(0) + 4, histTop - 8, `bel(x), ${phase}`));
  const bars = [];
  belief.forEach((p, i) => {
    if (p < 1e-4) return;
    const bx = x(i * cell) - cellW / 2;
    bars.push(svg('rect', { x: bx + 0.5, y: y(p), width: Math.max(1, cellW - 1), height: histH * p }));
  });
  layer.push(svg('g', { class: `belief ${phase}` }, ...bars));
  // The MAP guide starts below the feature labels so that it never strikes through them.
  layer.push(line('map-line', mx, mx, top + floor + 32, y(0)));

  // Metre axis, every door spacing (every two on a narrow screen).
  const tick = c.layout.door_spacing_m * (narrow ? 2 : 1);
  for (let m = 0; m <= len + 1e-9; m += tick) {
    layer.push(line('axis', x(m), x(m), y(0), y(0) + 4));
    const last = m + tick > len + 1e-9;
    layer.push(label(x(m), y(0) + 17, last ? `${m}${UNIT_SPACE}m` : `${m}`, last ? 'end' : 'middle'));
  }
  const summary = `Robot at ${metres(trueM, 2)}; MAP hypothesis ${metres(mapM, 2)}; H(bel) ${bits(entropyBits, 3)}.`;
  return { viewBox: `0 0 ${W} ${H}`, children: [svg('title', { text: summary }), ...layer] };
}

/** A cell with a bar from `from` to `to` (fractions of the track), the value printed, and an optional zero mark. */
function barCell(h, metric, value, from, to, note, zero) {
  return h('td', { class: `metric ${metric}` },
    h('span', { class: 'track', 'aria-hidden': 'true' },
      h('span', { class: `bar ${metric}`, style: { left: `${100 * Math.min(from, to)}%`, width: `${100 * Math.abs(to - from)}%` } }),
      zero === undefined ? null : h('span', { class: 'zero', style: { left: `${100 * zero}%` } })),
    h('span', { class: 'value', 'data-metric': metric, text: fixed3(value) }),
    note ? h('span', { class: 'note-value', text: note }) : null);
}

/**
 * The candidate rows: bars for I, C and U, numbers to 3 decimals, the argmax marked and,
 * when the policy picks another, its choice too.
 */
/**
 * The candidate rows. `lookahead` is the POMCP root ({ values: [{ candidate, value, visits }] })
 * when the policy searches, else null; its values sit in the last column beside the depth-1 bars.
 */
export function candidateRows(h, list, argmax, choice, policy, lookahead = null) {
  const rootValue = (name) => lookahead?.values.find((v) => v.candidate === name);
  const infoMax = Math.max(1, ...list.map((c) => c.info_bits));
  const costMax = Math.max(1, ...list.map((c) => c.cost_m));
  const uLo = Math.min(-20, ...list.map((c) => c.utility));
  const uHi = Math.max(10, ...list.map((c) => c.utility));
  const f = (v) => (v - uLo) / (uHi - uLo);
  return list.map((c, i) => {
    const isArgmax = i === argmax;
    return h('tr', { 'data-name': c.name, class: isArgmax ? 'is-argmax' : '', 'data-argmax': isArgmax ? 'true' : false },
      h('th', { scope: 'row' }, prettyName(c.name),
        isArgmax ? h('span', { class: 'badge argmax', text: 'argmax U' }) : null,
        i === choice && !isArgmax ? h('span', { class: 'badge choice', text: `${policyLabel(policy)} picks` }) : null),
      h('td', { class: 'move', text: signedMetres(c.displacement_m) }),
      barCell(h, 'info', c.info_bits, 0, c.info_bits / infoMax, `net ${fixed3(c.net_bits)}`),
      barCell(h, 'cost', c.cost_m, 0, c.cost_m / costMax),
      barCell(h, 'utility', c.utility, f(0), f(c.utility), null, f(0)),
      lookaheadCell(h, rootValue(c.name)));
  });
}

/** The trial batch's rows, one per policy. */
export const trialRows = (h, summary) => summary.policies.map((t) =>
  h('tr', { 'data-policy': t.policy },
    h('th', { scope: 'row', text: policyLabel(t.policy) }),
    h('td', { 'data-field': 'success', text: percent(t.success_rate) }),
    h('td', { text: fixed(t.mean_steps, 2) }),
    h('td', { class: 'digest', 'data-field': 'digest', text: t.digest }),
    h('td', { 'data-field': 'ms-per-decision', text: fixed(t.ms_per_decision, 2) })));

/** The batch in one sentence: trials, noise, base seed and each policy's success rate. */
export const trialsText = (summary) =>
  `${summary.policies[0].trials} trials at noise ${fixed(summary.noise, 3)} from seed ${summary.base_seed}: ` +
  summary.policies.map((t) => `${policyLabel(t.policy)} ${percent(t.success_rate)}`).join(', ');

/** A root action's mean return and visits, or a dash where the search has no such action. */
function lookaheadCell(h, v) {
  if (!v) return h('td', { class: 'lookahead', 'data-field': 'lookahead', text: '—' });
  return h('td', { class: 'lookahead', 'data-field': 'lookahead', title: `${v.visits} simulations` },
    `${fixed3(v.value)} `, h('small', { text: `(${v.visits})` }));
}

/** The episode's end in words; `o` is the outcome with `distance_to_goal_m`. */
export function outcomeText(o) {
  const verdict = o.success ? 'success' : 'failure';
  const where = o.arrived ? 'believes it is at the goal' : 'stopped by the step cap';
  return `${verdict}: ${where}; truly ${metres(o.distance_to_goal_m, 2)} from the goal after ${o.steps} decisions.`;
}

/** A table with a head row of `columns`, an empty body and, if `captioned`, an empty caption. */
function table(h, cls, columns, captioned, attrs = {}) {
  const caption = captioned ? h('caption', {}) : null;
  const body = h('tbody', {});
  const root = h('table', { class: cls, ...attrs }, caption,
    h('thead', {}, h('tr', {}, ...columns.map((text) => h('th', { scope: 'col', text })))), body);
  return { root, caption, body };
}

/** The widget's fixed parts, built with `h`: the legend, the readouts and the two tables. */
export function detourView(h) {
  const item = (cls, text) => h('span', { class: `key ${cls}` }, h('i', { 'aria-hidden': 'true' }), text);
  const legend = h('p', { class: 'legend' },
    item('truth', 'true position'),
    item('door', 'door'),
    item('map', 'MAP hypothesis'),
    item('prior', 'belief before the first step (prior)'),
    item('posterior', 'belief after correction (posterior)'));
  const out = (name) => h('output', { 'data-readout': name });
  const r = {
    entropy: out('entropy'), steps: out('steps'), reading: out('reading'), outcome: out('outcome'), decisionMs: out('decision-ms'),
  };
  r.root = h('div', { class: 'readouts' },
    h('span', {}, 'H(bel) = ', r.entropy, `${UNIT_SPACE}bits`),
    h('span', {}, 'decisions: ', r.steps),
    h('span', {}, 'last reading: ', r.reading),
    h('span', {}, 'time per decision: ', r.decisionMs),
    h('span', { class: 'outcome' }, r.outcome));
  const candidates = table(h, 'candidates', ['candidate', 'move', 'information I (bits)', 'cost C (m)', 'utility U', 'lookahead value (POMCP, visits)'], true);
  const trials = table(h, 'trials', ['policy', 'success', 'decisions', 'digest', 'ms per decision'], false, { hidden: true });
  return { legend, readouts: r, table: candidates, trials: { table: trials.root, results: trials.body } };
}
