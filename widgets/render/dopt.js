// Drawing for <d-optimality>: pure functions of plain data (the core's views) and a
// builder (`svg` or `h` from base.js in the page, a string or tree builder under node).
import { UNIT_SPACE, fixed, signed } from '../format.js';

export const BRANCH_SHORT = { push_on: 'push on', close_loop: 'close the loop' };
// The ellipse magnification is a "nice" number so that the stated scale reads easily.
const ELLIPSE_SCALES = [0.1, 0.2, 0.5, 1, 2, 3, 5, 10, 20, 50, 100];
const LARGEST_DRAWN_SEMI_AXIS_M = 1.4;
const LOOP_ARC_BULGE_M = 0.9;

// What the bars show. Every criterion grows with the information, so higher is better; the
// trajectory error (which no criterion sees) is better lower. Each bar is one of three states:
// at the decision, the branch dead-reckoned (the error only: the criteria do not depend on
// the estimates of a tree) and the branch optimised.
const METRICS = [
  { key: 'log_det', label: 'log det Ω (nats)', digits: 2, better: 'higher' },
  { key: 'd_opt', label: 'Dopt', digits: 2, better: 'higher' },
  { key: 'a_opt', label: 'A-opt', digits: 2, better: 'higher' },
  { key: 'e_opt', label: 'E-opt', digits: 3, better: 'higher' },
];
export const STATES = {
  decision: 'at the decision',
  reckoned: 'the branch, dead-reckoned',
  optimised: 'the branch, optimised',
};

/** A branch's figures in one sentence (the live region's and the announcements'). */
export const describe = (view) =>
  `${BRANCH_SHORT[view.branch]}: log det ${signed(view.delta_log_det, 2)} nats, ` +
  `Dopt ${fixed(view.d_opt_before, 2)} to ${fixed(view.d_opt_after, 2)}, ` +
  `trajectory error ${fixed(view.error_before_m, 2)} m dead-reckoned, ${fixed(view.error_after_m, 2)} m optimised.`;

/** The largest nice magnification that keeps every graph's largest ellipse within bounds. */
export function ellipseScale(graphs) {
  const largest = Math.max(...graphs.flatMap((g) => g.ellipses.map((e) => e.semi_major)));
  const fits = ELLIPSE_SCALES.filter((k) => k * largest <= LARGEST_DRAWN_SEMI_AXIS_M);
  return fits.length ? fits[fits.length - 1] : ELLIPSE_SCALES[0];
}

/** One entry of a legend: a swatch styled by `cls`, then its label. */
export const key = (h, cls, text) => h('span', { class: `key ${cls}` }, h('span', { class: 'swatch', 'aria-hidden': 'true' }), text);

const deg = (rad) => (rad * 180) / Math.PI;

/**
 * A loop closure often joins two poses a few centimetres apart; drawn as a lobe
 * bulging towards `centre` (the apartment's middle) it stays visible beside the chain.
 */
export function loopArc(a, b, centre) {
  const len = Math.hypot(b.x - a.x, b.y - a.y) || 1;
  const t = [(b.x - a.x) / len, (b.y - a.y) / len];
  const mid = [(a.x + b.x) / 2, (a.y + b.y) / 2];
  let n = [-t[1], t[0]];
  if (n[0] * (centre[0] - mid[0]) + n[1] * (centre[1] - mid[1]) < 0) n = [-n[0], -n[1]];
  const k = LOOP_ARC_BULGE_M;
  const c1 = [a.x + n[0] * k - t[0] * k * 0.5, a.y + n[1] * k - t[1] * k * 0.5];
  const c2 = [b.x + n[0] * k + t[0] * k * 0.5, b.y + n[1] * k + t[1] * k * 0.5];
  return `M ${a.x} ${a.y} C ${c1.join(' ')} ${c2.join(' ')} ${b.x} ${b.y}`;
}

/**
 * The pose graph's layers in apartment metres (y up): `{ truth, ellipses, edges, nodes }`,
 * each a list of children. Nodes from `decisionNodes` on are the branch's; `scale`
 * magnifies the 1σ ellipses; the gauge (node `graph.gauge`) has none.
 */
export function graphLayers(svg, graph, { decisionNodes, scale, centre }) {
  const points = graph.nodes.map((n) => `${n.truth.x},${n.truth.y}`).join(' ');
  const ellipses = graph.ellipses.map((e, i) => (i === graph.gauge ? svg('g') : svg('ellipse', {
    cx: e.x, cy: e.y, rx: Math.max(scale * e.semi_major, 0.01), ry: Math.max(scale * e.semi_minor, 0.01),
    transform: `rotate(${deg(e.angle)} ${e.x} ${e.y})`, class: 'dopt-ellipse',
  })));
  const edges = graph.edges.map((e) => {
    const a = graph.nodes[e.from].estimate;
    const b = graph.nodes[e.to].estimate;
    return e.kind === 'loop_closure'
      ? svg('path', { d: loopArc(a, b, centre), class: 'dopt-edge loop-closure' })
      : svg('line', { x1: a.x, y1: a.y, x2: b.x, y2: b.y, class: 'dopt-edge odometry' });
  });
  const nodes = graph.nodes.map((n, i) => {
    const cls = ['dopt-node', i >= decisionNodes && 'branch-node', i === 0 && 'gauge'].filter(Boolean).join(' ');
    return svg('circle', { cx: n.estimate.x, cy: n.estimate.y, r: i === 0 ? 0.12 : 0.065, class: cls });
  });
  // The robot, a triangle at the last pose pointing along its heading.
  const p = graph.nodes[graph.nodes.length - 1].estimate;
  nodes.push(svg('polygon', {
    points: '0.28,0 -0.16,0.16 -0.16,-0.16',
    transform: `translate(${p.x} ${p.y}) rotate(${deg(p.theta)})`, class: 'dopt-robot',
  }));
  return { truth: [svg('polyline', { points, class: 'dopt-truth-path' })], ellipses, edges, nodes };
}

/** The map's legend for `graph`, ellipses drawn ×`scale`. */
export function mapLegend(h, graph, scale) {
  const loops = graph.edges.filter((e) => e.kind === 'loop_closure').length;
  return [
    key(h, 'odometry', 'odometry factor'),
    key(h, 'loop-closure', `loop closure${loops ? '' : ' (none yet)'}`),
    key(h, 'ellipse', `1σ position ellipse, drawn ×${scale}`),
    key(h, 'truth', 'ground truth'),
    key(h, 'branch-node', 'nodes the branch adds'),
  ];
}

/**
 * One metric: for each branch a bar per state it has (`{ decision, reckoned?, optimised }`),
 * normalised to the row's largest value, and Δ = optimised − at the decision.
 */
function barRow(h, { label, key: metric, digits, better }, cells, shown) {
  const top = Math.max(...cells.flatMap((c) => Object.values(c.values)));
  const bar = (which, value) => h('span', { class: `bar ${which}`, title: STATES[which] },
    h('span', { class: 'track' }, h('span', {
      class: `fill ${which}`, style: { width: `${top > 0 ? Math.max(0, (100 * value) / top) : 0}%` },
    })),
    h('span', { class: `num ${which}`, 'data-value': value, text: fixed(value, digits) }));
  return h('div', { class: `dopt-metric metric-${metric}`, role: 'group', 'aria-label': `${label}, ${better} is better` },
    h('span', { class: 'metric-name' }, label, h('span', { class: 'better', text: `${better === 'higher' ? '↑' : '↓'} ${better} is better` })),
    ...cells.map(({ branch, values }) => h('div', { class: `dopt-cell ${branch}${shown === branch ? ' shown' : ''}`, 'data-branch': branch },
      ...Object.entries(values).map(([which, value]) => bar(which, value)),
      h('span', { class: 'delta', text: `Δ ${signed(values.optimised - values.decision, digits)}` }))));
}

/**
 * The bars: each criterion and the trajectory error of each of `branches` (views of the
 * decision's graph and of the branches); `shown` is outlined.
 */
export function criteriaBars(h, views, branches, shown) {
  const cells = (values) => branches.map((b) => ({ branch: b, values: values(views[b]) }));
  return [
    h('div', { class: 'dopt-bars-head' },
      h('span', { class: 'metric-name' }),
      ...branches.map((b) => h('span', { class: `col-head ${b}`, text: BRANCH_SHORT[b] }))),
    ...METRICS.map((m) => barRow(h, m, cells((v) => ({ decision: v.before[m.key], optimised: v.after[m.key] })), shown)),
    barRow(h, { label: 'trajectory error (m)', key: 'error', digits: 2, better: 'lower' },
      cells((v) => ({ decision: views.decision.error_m, reckoned: v.error_before_m, optimised: v.error_after_m })), shown),
    h('p', { class: 'dopt-bars-key' },
      ...Object.entries(STATES).map(([which, text]) => key(h, which, which === 'reckoned' ? `${text} (the error only)` : text)),
      h('span', {}, 'Δ: optimised minus at the decision')),
    h('p', { class: 'dopt-bars-defs' },
      'A-opt: n / trace(Ω⁻¹), one over the mean variance of the pose coordinates. ',
      'E-opt: the smallest eigenvalue of Ω, the information along the least-known direction.'),
  ];
}

/** A loaded g2o graph at its own scale: one path per edge kind, one for the nodes. */
export function g2oFigure(svg, { nodes, edges }) {
  const xs = nodes.map((n) => n.x);
  const ys = nodes.map((n) => -n.y); // y up in the file, down in SVG
  // The bounding box, padded, and widened so that a straight chain is not a sliver.
  const range = (v) => v.reduce(([lo, hi], x) => [Math.min(lo, x), Math.max(hi, x)], [Infinity, -Infinity]);
  const [rx, ry] = [range(xs), range(ys)];
  const size = Math.max(rx[1] - rx[0], ry[1] - ry[0], 1e-9);
  const span = ([lo, hi]) => {
    const half = Math.max(hi - lo, 0.25 * size) / 2 + 0.05 * size;
    return [(lo + hi) / 2 - half, 2 * half];
  };
  const [[x0, w], [y0, ht]] = [span(rx), span(ry)];
  const at = (i) => `${xs[i]} ${ys[i]}`;
  const path = (kind) => edges.filter((e) => e.kind === kind).map((e) => `M${at(e.from)}L${at(e.to)}`).join('');
  // A zero-length segment with a round cap is a dot whose size does not scale.
  const dots = nodes.map((_, i) => `M${at(i)}h0`).join('');
  return {
    viewBox: `${x0} ${y0} ${w} ${ht}`,
    children: [
      svg('path', { d: path('odometry'), class: 'dopt-edge odometry' }),
      svg('path', { d: path('loop_closure'), class: 'dopt-edge loop-closure' }),
      svg('path', { d: dots, class: 'g2o-nodes' }),
      svg('path', { d: `M${at(0)}h0`, class: 'g2o-gauge' }),
    ],
  };
}

/** The chapter's chain table recomputed on our seeded chains (`w` is the core's dOptWorkedExample()). */
export function workedExample(h, w) {
  const lc = w.loop_closure;
  const row = (...cells) => h('tr', {}, ...cells.map((c) => h('td', { text: c })));
  const table = h('table', { class: 'dopt-chains' },
    h('thead', {}, h('tr', {}, ...['graph', 'free nodes', 'factors', 'log det Ω', 'Dopt'].map((t) => h('th', { scope: 'col', text: t })))),
    h('tbody', {},
      ...w.chains.map((c) => row(`${c.steps}-step chain`, c.free_nodes, c.factors, fixed(c.log_det, 2), fixed(c.d_opt, 2))),
      row(`${lc.steps}-step chain + 1 loop closure`, lc.steps, lc.steps + 1, fixed(lc.log_det_after, 2), fixed(lc.d_opt_after, 2))));
  return [
    h('summary', { text: 'The chain table, recomputed on our seeded chains' }),
    h('p', { text: `Per factor, σ = (0.05${UNIT_SPACE}m, 0.05${UNIT_SPACE}m, 0.03${UNIT_SPACE}rad): log det Ω_e = ${fixed(w.per_edge_log_det, 3)}${UNIT_SPACE}nats.` }),
    table,
    h('p', {
      text: `Closing 0 → ${lc.steps} with σθ = 0.02 adds ${fixed(lc.increment, 3)}${UNIT_SPACE}nats (determinant lemma: ` +
        `${fixed(lc.closed_form, 3)}). The chapter's 8.675 came from its own random chain.`,
    }),
  ];
}

/**
 * The map's frame: the apartment (`width` × `height` m, y up, flipped once for every
 * layer), the room letters (`rooms`: [letter, x, y]) and the empty layers
 * `renderMap` fills.
 */
export function mapView(h, svg, { width: w, height: ht, rooms }) {
  const pad = 0.35;
  const title = svg('title', { id: 'dopt-map-title' });
  const layers = {};
  for (const name of ['walls', 'truth', 'ellipses', 'edges', 'nodes']) layers[name] = svg('g', { class: `dopt-${name}` },
    name === 'walls' ? svg('rect', { x: 0, y: 0, width: w, height: ht, class: 'dopt-wall' }) : null);
  const root = svg('svg', {
    viewBox: `${-pad} ${-pad} ${w + 2 * pad} ${ht + 2 * pad}`, class: 'dopt-map',
    role: 'img', 'aria-labelledby': 'dopt-map-title',
  },
  title,
  svg('g', { transform: `translate(0 ${ht}) scale(1 -1)` }, ...Object.values(layers)),
  svg('g', { class: 'dopt-rooms', 'aria-hidden': 'true' }, ...rooms.map(([text, x, y]) => svg('text', { x, y: ht - y }, text))));
  const legend = h('p', { class: 'dopt-legend' });
  return { svg: root, title, layers, legend, figure: h('figure', { class: 'dopt-figure' }, root, h('figcaption', {}, legend)) };
}
