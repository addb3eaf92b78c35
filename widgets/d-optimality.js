// <d-optimality>: active SLAM's decision between pushing on and closing the loop.
//
// The robot has dead-reckoned a tree-shaped pose graph through the apartment and
// stands at the door of room E. Hovering or focusing a branch button previews what
// that branch does to the graph and to log det Ω, Dopt, A-opt and E-opt; clicking it
// takes the branch. Every figure comes from the wasm core (DOptScenario); this file
// only draws and forwards input.
//
// Attributes: seed, odometry-sigma, odometry-sigma-theta, loop-sigma, loop-sigma-theta,
// branch (none | push_on | close_loop). JS API (after `await el.whenReady()`):
// preview(branch), take(branch), scenario(), loadG2o(text, name). Event: `branch` when the taken branch changes.
import { ChapterWidget, h } from './base.js';
import { runInWorker } from './core.js';

const SVG_NS = 'http://www.w3.org/2000/svg';
const STYLESHEET = new URL('./d-optimality.css', import.meta.url).href;
const BRANCHES = ['push_on', 'close_loop'];
const BRANCH_LABEL = { push_on: 'Push on into room E', close_loop: 'Close the loop at room B' };
const BRANCH_SHORT = { push_on: 'push on', close_loop: 'close the loop' };
// The ellipse magnification is a "nice" number so that the stated scale reads easily.
const ELLIPSE_SCALES = [0.1, 0.2, 0.5, 1, 2, 3, 5, 10, 20, 50, 100];
const LARGEST_DRAWN_SEMI_AXIS_M = 1.4;
const LOOP_ARC_BULGE_M = 0.9;
// A loaded g2o graph larger than this gets its criteria but no drawing: its path data
// alone would run to megabytes.
const MAX_DRAWN_NODES = 20_000;
// Room letters for orientation, placed beside the path the core drives (metres).
const ROOM_LABELS = [['A', 1.0, 0.6], ['B', 6.0, 0.6], ['C', 10.5, 0.6], ['D', 11.4, 6.5], ['E', 6.0, 8.55]];

// Slider ranges. The maxima are the core's limits (active_slam::*_MAX, checked against
// dOptLimits() at setup); the minima keep σ positive and the defaults on the step grid.
const SIGMAS = {
  'odometry-sigma': { label: 'odometry σxy', unit: 'm', min: 0.005, max: 0.5, step: 0.001, default: 0.029, limit: 'odometry_sigma_xy_max' },
  'odometry-sigma-theta': { label: 'odometry σθ', unit: 'rad', min: 0.002, max: 0.2, step: 0.001, default: 0.025, limit: 'odometry_sigma_theta_max' },
  'loop-sigma': { label: 'loop closure σxy', unit: 'm', min: 0.01, max: 1.0, step: 0.01, default: 0.05, limit: 'loop_sigma_xy_max' },
  'loop-sigma-theta': { label: 'loop closure σθ', unit: 'rad', min: 0.005, max: 0.5, step: 0.005, default: 0.02, limit: 'loop_sigma_theta_max' },
};

// What the bars show: the criteria at the decision ("before") and after the branch.
const METRICS = [
  { key: 'log_det', label: 'log det Ω', unit: 'nats', digits: 2 },
  { key: 'd_opt', label: 'Dopt', unit: '', digits: 2 },
  { key: 'a_opt', label: 'A-opt', unit: '', digits: 2 },
  { key: 'e_opt', label: 'E-opt', unit: '', digits: 3 },
];

/** An SVG element; presentation attributes are allowed under the page's CSP. */
function s(tag, attrs = {}, ...children) {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) el.setAttribute(k, v);
  el.append(...children);
  return el;
}

const fmt = (x, digits) => x.toFixed(digits);
/** A change with its sign; one that rounds to zero is "±0", never a rounding-noise "−0". */
function signed(x, digits) {
  const magnitude = Math.abs(x).toFixed(digits);
  if (Number(magnitude) === 0) return `±${magnitude}`;
  return `${x > 0 ? '+' : '−'}${magnitude}`;
}
const round = (x) => Math.round(x * 1000) / 1000;
/** One entry of a legend: a swatch styled by `cls`, then its label. */
const key = (cls, text) => h('span', { class: `key ${cls}` }, h('span', { class: 'swatch', 'aria-hidden': 'true' }), text);
/** Four decimals, or four significant digits for a value they would print as 0.0000. */
const fmtSmall = (x) => (x !== 0 && Math.abs(x) < 1e-3 ? x.toPrecision(4) : x.toFixed(4));

function schemaFromSigmas() {
  const out = {};
  for (const [name, sp] of Object.entries(SIGMAS)) {
    out[name] = { type: 'number', min: sp.min, max: sp.max, default: sp.default };
  }
  return out;
}

export class DOptimality extends ChapterWidget {
  static schema = {
    seed: { type: 'int', min: 0, max: 2 ** 53 - 1, default: 24 },
    ...schemaFromSigmas(),
    branch: { type: 'enum', values: ['none', ...BRANCHES], default: 'none' },
  };
  static permalink = ['seed', ...Object.keys(SIGMAS), 'branch'];
  static fallbackText =
    'A pose graph at a decision point: pushing on leaves D-optimality unchanged, closing the loop raises it.';

  setup(core, values) {
    this.shadowRoot.append(h('link', { rel: 'stylesheet', href: STYLESHEET }));
    this.limits = core.dOptLimits();
    this.checkLimits();
    this.previewing = null;
    this.sliders = {};
    this.body.append(
      h('div', { class: 'dopt' },
        this.buildSliders(),
        h('div', { class: 'dopt-layout' }, this.buildMap(), this.buildPanel()),
        this.bars,
        this.buildWorkedExample(core),
        this.buildG2o(),
        h('p', { class: 'dopt-footer' }, this.copyLinkButton()),
      ),
    );
    this.attributesChanged(values);
  }

  /** The schema's maxima must be the core's; a mismatch is a bug worth seeing. */
  checkLimits() {
    for (const [name, sp] of Object.entries(SIGMAS)) {
      if (this.limits[sp.limit] !== sp.max) {
        throw new Error(`${name} slider max ${sp.max} differs from the core's ${this.limits[sp.limit]}`);
      }
    }
  }

  attributesChanged(values) {
    this.taken = values.branch === 'none' ? null : values.branch;
    for (const name of Object.keys(SIGMAS)) this.syncSlider(name, values[name]);
    this.recompute();
  }

  // ---- JS API -------------------------------------------------------------------------

  /** What `branch` would do, without taking it; shows it in the figure too. */
  preview(branch) {
    const view = this.requireHandle().preview(branch);
    this.showPreview(branch);
    return view;
  }

  /** Takes `branch` ("none" returns to the decision); returns the branch's figures. */
  take(branch) {
    const handle = this.requireHandle();
    if (branch === 'none') {
      this.setTaken(null);
      return null;
    }
    const view = handle.preview(branch); // throws on an unknown name before anything changes
    this.setTaken(branch);
    return view;
  }

  /** The native example's `scenario` object: seed, both σ and both branch summaries. */
  scenario() {
    return this.requireHandle().summary();
  }

  requireHandle() {
    if (!this.handle) throw new Error('<d-optimality> is not ready: await el.whenReady() first');
    return this.handle;
  }

  // ---- computing ----------------------------------------------------------------------

  /** Rebuilds the scenario from the current values; a core error is shown, not thrown. */
  recompute() {
    const v = this.values;
    let next;
    try {
      next = new this.core.DOptScenario(
        v.seed, v['odometry-sigma'], v['odometry-sigma-theta'], v['loop-sigma'], v['loop-sigma-theta'],
      );
    } catch (err) {
      if (this.core.takePanicMessage?.()) throw err; // a panic is the base's to show
      this.showCoreError(err.message);
      return;
    }
    this.showCoreError(null);
    this.handle?.free();
    this.handle = next;
    if (this.taken) this.handle.take(this.taken);
    this.views = {
      decision: this.handle.decision(),
      push_on: this.handle.preview('push_on'),
      close_loop: this.handle.preview('close_loop'),
    };
    this.ellipseScale = this.pickEllipseScale();
    this.render();
  }

  pickEllipseScale() {
    const graphs = [this.views.decision, this.views.push_on.graph, this.views.close_loop.graph];
    const largest = Math.max(...graphs.flatMap((g) => g.ellipses.map((e) => e.semi_major)));
    const fits = ELLIPSE_SCALES.filter((k) => k * largest <= LARGEST_DRAWN_SEMI_AXIS_M);
    return fits.length ? fits[fits.length - 1] : ELLIPSE_SCALES[0];
  }

  setTaken(branch) {
    if (branch === this.taken) return;
    this.taken = branch;
    if (branch) this.handle.take(branch);
    else this.handle.backToDecision();
    this.remember('branch', branch ?? 'none');
    this.render();
    const view = branch ? this.views[branch] : null;
    this.announce(branch ? `Took: ${this.describe(view)}` : 'Back at the decision point.', true);
    this.dispatchEvent(new CustomEvent('branch', { detail: { branch: branch ?? 'none', view } }));
  }

  showPreview(branch) {
    if (this.previewing === branch) return;
    this.previewing = branch;
    this.render();
    if (branch) this.announce(`Preview, ${this.describe(this.views[branch])}`, true);
  }

  describe(view) {
    return `${BRANCH_SHORT[view.branch]}: log det ${signed(view.delta_log_det, 2)} nats, ` +
      `Dopt ${fmt(view.d_opt_before, 2)} to ${fmt(view.d_opt_after, 2)}, ` +
      `trajectory error ${fmt(view.error_before_m, 2)} to ${fmt(view.error_after_m, 2)} m.`;
  }

  /** The branch on the map: the preview while hovering or focusing, else the one taken. */
  shownBranch() {
    return this.previewing ?? this.taken;
  }

  // ---- controls -----------------------------------------------------------------------

  buildSliders() {
    const box = h('div', { class: 'controls dopt-sliders' });
    for (const [name, sp] of Object.entries(SIGMAS)) {
      const input = h('input', {
        type: 'range', min: sp.min, max: sp.max, step: sp.step, name,
        'aria-label': `${sp.label} (${sp.unit})`,
      });
      const out = h('output', { class: 'dopt-slider-value' });
      input.addEventListener('input', () => this.onSlider(name, input));
      this.sliders[name] = { input, out, spec: sp };
      box.append(h('label', {}, h('span', { text: sp.label }), input, out));
    }
    return box;
  }

  syncSlider(name, value) {
    const { input, out, spec } = this.sliders[name];
    input.value = String(value);
    out.textContent = `${round(value)} ${spec.unit}`;
  }

  onSlider(name, input) {
    this.guard(() => {
      const value = Number(input.value);
      this.remember(name, value);
      this.syncSlider(name, value);
      this.recompute();
      const view = this.views[this.shownBranch() ?? 'close_loop'];
      this.announce(`${SIGMAS[name].label} ${round(value)}. ${this.describe(view)}`);
    });
  }

  // ---- the map ------------------------------------------------------------------------

  buildMap() {
    const { apartment_width: w, apartment_height: ht } = this.limits;
    const pad = 0.35;
    this.svg = s('svg', {
      viewBox: `${-pad} ${-pad} ${w + 2 * pad} ${ht + 2 * pad}`, class: 'dopt-map',
      role: 'img', 'aria-labelledby': 'dopt-map-title',
    });
    this.mapTitle = s('title', { id: 'dopt-map-title' });
    this.layers = {};
    // y points up in the apartment and down in SVG: one flip for every metric layer.
    const world = s('g', { transform: `translate(0 ${ht}) scale(1 -1)` });
    for (const name of ['walls', 'truth', 'ellipses', 'edges', 'nodes']) {
      this.layers[name] = s('g', { class: `dopt-${name}` });
      world.append(this.layers[name]);
    }
    this.layers.walls.append(s('rect', { x: 0, y: 0, width: w, height: ht, class: 'dopt-wall' }));
    const labels = s('g', { class: 'dopt-rooms', 'aria-hidden': 'true' });
    for (const [text, x, y] of ROOM_LABELS) labels.append(s('text', { x, y: ht - y }, text));
    this.svg.append(this.mapTitle, world, labels);
    this.legend = h('p', { class: 'dopt-legend' });
    return h('figure', { class: 'dopt-figure' }, this.svg, h('figcaption', {}, this.legend));
  }

  renderMap() {
    const branch = this.shownBranch();
    const graph = branch ? this.views[branch].graph : this.views.decision;
    const decisionNodes = this.views.decision.nodes.length;
    this.layers.truth.replaceChildren(this.truthPath(graph));
    this.layers.ellipses.replaceChildren(...graph.ellipses.map((e, i) => this.ellipse(e, i === graph.gauge)));
    this.layers.edges.replaceChildren(...graph.edges.map((e) => this.edgeLine(graph, e)));
    this.layers.nodes.replaceChildren(
      ...graph.nodes.map((n, i) => this.nodeDot(n, i, i >= decisionNodes)),
      this.robot(graph.nodes[graph.nodes.length - 1].estimate),
    );
    this.svg.classList.toggle('previewing', this.previewing !== null);
    const what = branch ? `${this.previewing ? 'previewing' : 'after'} ${BRANCH_SHORT[branch]}` : 'at the decision';
    this.mapTitle.textContent =
      `Pose graph ${what}: ${graph.nodes.length} nodes, ${graph.edges.length} factors, ` +
      `trajectory error ${fmt(graph.error_m, 2)} m.`;
    this.renderLegend(graph);
  }

  truthPath(graph) {
    const points = graph.nodes.map((n) => `${n.truth.x},${n.truth.y}`).join(' ');
    return s('polyline', { points, class: 'dopt-truth-path' });
  }

  ellipse(e, isGauge) {
    if (isGauge) return s('g');
    const k = this.ellipseScale;
    const deg = (e.angle * 180) / Math.PI;
    return s('ellipse', {
      cx: e.x, cy: e.y, rx: Math.max(k * e.semi_major, 0.01), ry: Math.max(k * e.semi_minor, 0.01),
      transform: `rotate(${deg} ${e.x} ${e.y})`, class: 'dopt-ellipse',
    });
  }

  edgeLine(graph, e) {
    const a = graph.nodes[e.from].estimate;
    const b = graph.nodes[e.to].estimate;
    if (e.kind === 'loop_closure') return this.loopArc(a, b);
    return s('line', { x1: a.x, y1: a.y, x2: b.x, y2: b.y, class: 'dopt-edge odometry' });
  }

  /**
   * A loop closure often joins two poses a few centimetres apart; drawn as a lobe
   * bulging towards the apartment's middle it stays visible beside the chain.
   */
  loopArc(a, b) {
    const len = Math.hypot(b.x - a.x, b.y - a.y) || 1;
    const t = [(b.x - a.x) / len, (b.y - a.y) / len];
    const mid = [(a.x + b.x) / 2, (a.y + b.y) / 2];
    const centre = [this.limits.apartment_width / 2, this.limits.apartment_height / 2];
    let n = [-t[1], t[0]];
    if (n[0] * (centre[0] - mid[0]) + n[1] * (centre[1] - mid[1]) < 0) n = [-n[0], -n[1]];
    const k = LOOP_ARC_BULGE_M;
    const c1 = [a.x + n[0] * k - t[0] * k * 0.5, a.y + n[1] * k - t[1] * k * 0.5];
    const c2 = [b.x + n[0] * k + t[0] * k * 0.5, b.y + n[1] * k + t[1] * k * 0.5];
    return s('path', {
      d: `M ${a.x} ${a.y} C ${c1.join(' ')} ${c2.join(' ')} ${b.x} ${b.y}`,
      class: 'dopt-edge loop-closure',
    });
  }

  nodeDot(n, i, isNew) {
    const cls = ['dopt-node', isNew ? 'branch-node' : '', i === 0 ? 'gauge' : ''].join(' ').trim();
    return s('circle', { cx: n.estimate.x, cy: n.estimate.y, r: i === 0 ? 0.12 : 0.065, class: cls });
  }

  /** The robot, a triangle at the last pose pointing along its heading. */
  robot(p) {
    const deg = (p.theta * 180) / Math.PI;
    return s('polygon', {
      points: '0.28,0 -0.16,0.16 -0.16,-0.16',
      transform: `translate(${p.x} ${p.y}) rotate(${deg})`, class: 'dopt-robot',
    });
  }

  renderLegend(graph) {
    const loops = graph.edges.filter((e) => e.kind === 'loop_closure').length;
    this.legend.replaceChildren(
      key('odometry', 'odometry factor'),
      key('loop-closure', `loop closure${loops ? '' : ' (none yet)'}`),
      key('ellipse', `1σ position ellipse, drawn ×${this.ellipseScale}`),
      key('truth', 'ground truth'),
      key('branch-node', 'nodes the branch adds'),
    );
  }

  // ---- the branches and the bars ------------------------------------------------------

  buildPanel() {
    this.buttons = {};
    const row = h('div', { class: 'dopt-branches', role: 'group', 'aria-label': 'Branches' });
    for (const b of BRANCHES) {
      const button = h('button', { type: 'button', class: `branch ${b}`, 'aria-pressed': 'false', text: BRANCH_LABEL[b] });
      const show = () => this.guard(() => this.showPreview(b));
      const hide = () => this.guard(() => this.previewing === b && this.showPreview(null));
      button.addEventListener('pointerenter', show);
      button.addEventListener('focus', show);
      button.addEventListener('pointerleave', hide);
      button.addEventListener('blur', hide);
      button.addEventListener('click', () => this.guard(() => this.setTaken(this.taken === b ? null : b)));
      this.buttons[b] = button;
      row.append(button);
    }
    this.backButton = h('button', { type: 'button', class: 'back', text: 'Back to the decision' });
    this.backButton.addEventListener('click', () => this.guard(() => this.setTaken(null)));
    row.append(this.backButton);
    this.status = h('p', { class: 'dopt-status' });
    this.coreError = h('p', { class: 'dopt-core-error', role: 'alert', hidden: true });
    this.bars = h('div', { class: 'dopt-bars', role: 'group', 'aria-label': 'Criteria before and after each branch' });
    this.digestOut = h('output', { class: 'digest', 'data-digest': '' });
    return h('div', { class: 'dopt-panel' },
      row, this.coreError, this.status,
      h('p', { class: 'dopt-digest-line' }, 'Digest of the branch shown: ', this.digestOut));
  }

  render() {
    this.renderMap();
    this.renderButtons();
    this.renderStatus();
    this.renderBars();
  }

  renderButtons() {
    for (const b of BRANCHES) {
      this.buttons[b].setAttribute('aria-pressed', String(this.taken === b));
      this.buttons[b].classList.toggle('previewed', this.previewing === b);
    }
    this.backButton.disabled = this.taken === null;
  }

  renderStatus() {
    const d = this.views.decision;
    let where = this.taken ? `Took “${BRANCH_SHORT[this.taken]}”.` : 'At the decision point.';
    if (this.previewing && this.previewing !== this.taken) where += ` Previewing “${BRANCH_SHORT[this.previewing]}”.`;
    this.status.textContent =
      `${where} Seed ${this.values.seed}; the decision graph has ${d.nodes.length} nodes, ` +
      `log det ${fmt(d.criteria.log_det, 2)} nats, Dopt ${fmt(d.criteria.d_opt, 2)}, ` +
      `error ${fmt(d.error_m, 2)} m. Each branch drives ${this.limits.branch_steps} more steps.`;
    const shown = this.shownBranch();
    const digest = shown ? this.views[shown].digest : '';
    this.digestOut.textContent = shown ? `${shown} ${digest}` : '— (hover or focus a branch)';
    this.digestOut.dataset.digest = digest;
  }

  renderBars() {
    const header = h('div', { class: 'dopt-bars-head' },
      h('span', { class: 'metric-name' }),
      ...BRANCHES.map((b) => h('span', { class: `col-head ${b}`, text: BRANCH_SHORT[b] })));
    const rows = METRICS.map((m) => this.metricRow(m));
    rows.push(this.errorRow());
    this.bars.replaceChildren(
      header, ...rows,
      h('p', { class: 'dopt-bars-key' },
        h('span', { class: 'key before' }, h('span', { class: 'swatch', 'aria-hidden': 'true' }), 'before: at the decision (error: dead reckoning)'),
        h('span', { class: 'key after' }, h('span', { class: 'swatch', 'aria-hidden': 'true' }), 'after: the branch, optimised')),
    );
  }

  metricRow({ key, label, unit, digits }) {
    const cells = BRANCHES.map((b) => {
      const v = this.views[b];
      return { branch: b, before: v.before[key], after: v.after[key], delta: v.after[key] - v.before[key] };
    });
    const top = Math.max(...cells.flatMap((c) => [c.before, c.after]));
    return this.barRow(`${label}${unit ? ` (${unit})` : ''}`, key, cells, top, digits);
  }

  errorRow() {
    const cells = BRANCHES.map((b) => {
      const v = this.views[b];
      return { branch: b, before: v.error_before_m, after: v.error_after_m, delta: v.error_after_m - v.error_before_m };
    });
    const top = Math.max(...cells.flatMap((c) => [c.before, c.after]));
    return this.barRow('trajectory error (m)', 'error', cells, top, 2);
  }

  /** One metric: for each branch a before and an after bar, normalised to the row's largest value. */
  barRow(label, key, cells, top, digits) {
    const shown = this.shownBranch();
    return h('div', { class: `dopt-metric metric-${key}`, role: 'group', 'aria-label': label },
      h('span', { class: 'metric-name', text: label }),
      ...cells.map((c) => h('div', {
        class: `dopt-cell ${c.branch}${shown === c.branch ? ' shown' : ''}`,
        'data-branch': c.branch,
      },
      this.bar('before', c.before, top, digits),
      this.bar('after', c.after, top, digits),
      h('span', { class: 'delta', text: `Δ ${signed(c.delta, digits)}` }))));
  }

  bar(which, value, top, digits) {
    const fill = h('span', { class: `fill ${which}` });
    fill.style.width = `${top > 0 ? Math.max(0, (100 * value) / top) : 0}%`;
    return h('span', { class: `bar ${which}` },
      h('span', { class: 'track' }, fill),
      h('span', { class: `num ${which}`, 'data-value': value, text: fmt(value, digits) }));
  }

  showCoreError(message) {
    if (!this.coreError) return;
    this.coreError.hidden = !message;
    this.coreError.textContent = message ? `The core refused these settings: ${message}` : '';
  }

  // ---- the chapter's chain table ------------------------------------------------------

  buildWorkedExample(core) {
    const w = core.dOptWorkedExample();
    const lc = w.loop_closure;
    const row = (...cells) => h('tr', {}, ...cells.map((c) => h('td', { text: c })));
    const table = h('table', { class: 'dopt-chains' },
      h('thead', {}, h('tr', {}, ...['graph', 'free nodes', 'factors', 'log det Ω', 'Dopt'].map((t) => h('th', { scope: 'col', text: t })))),
      h('tbody', {},
        ...w.chains.map((c) => row(`${c.steps}-step chain`, c.free_nodes, c.factors, fmt(c.log_det, 2), fmt(c.d_opt, 2))),
        row('12-step chain + 1 loop closure', lc.steps, lc.steps + 1, fmt(lc.log_det_after, 2), fmt(lc.d_opt_after, 2))));
    return h('details', { class: 'dopt-worked' },
      h('summary', { text: 'The chain table, recomputed on our seeded chains' }),
      h('p', { text: `Per factor, σ = (0.05 m, 0.05 m, 0.03 rad): log det Ω_e = ${fmt(w.per_edge_log_det, 3)} nats.` }),
      table,
      h('p', {
        text: `Closing 0 → 12 with σθ = 0.02 adds ${fmt(lc.increment, 3)} nats (determinant lemma: ` +
          `${fmt(lc.closed_form, 3)}). The chapter's 8.675 came from its own random chain.`,
      }));
  }

  // ---- a pose graph of the reader's own -----------------------------------------------

  buildG2o() {
    const file = h('input', { type: 'file', accept: '.g2o,.txt,text/plain', class: 'g2o-file' });
    const text = h('textarea', {
      class: 'g2o-text', rows: 4, spellcheck: 'false',
      placeholder: 'VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 400 0 0 400 0 1111.1',
    });
    const run = h('button', { type: 'button', text: 'Compute criteria' });
    this.g2oOut = h('output', { class: 'g2o-result' });
    this.g2oShape = s('svg', { class: 'g2o-shape', role: 'img', 'aria-label': 'The loaded pose graph' });
    this.g2oFigure = h('figure', { class: 'g2o-figure', hidden: true }, this.g2oShape,
      h('figcaption', { class: 'g2o-legend' },
        key('odometry', 'edge between consecutive ids'), key('loop-closure', 'any other edge'),
        key('g2o-node', 'vertex estimate'), key('g2o-gauge', 'first vertex (the gauge)')));
    // A file goes straight to the reader: laying out a 200 KB file in the text area
    // alone would hold the page for a quarter of a second.
    file.addEventListener('change', async () => {
      const f = file.files?.[0];
      if (f) this.loadG2o(await f.text(), f.name);
    });
    run.addEventListener('click', () => this.loadG2o(text.value, 'pasted text'));
    return h('details', { class: 'dopt-g2o' },
      h('summary', { text: 'Load a pose graph of your own (g2o)' }),
      h('p', { text: 'VERTEX_SE2 and EDGE_SE2 lines; the first vertex is the gauge, and the graph is linearised at its vertex estimates.' }),
      h('div', { class: 'controls' }, h('label', {}, 'File ', file)),
      h('label', { class: 'g2o-paste' }, h('span', { text: 'or paste it' }), text),
      h('div', { class: 'controls' }, run),
      this.g2oOut, this.g2oFigure);
  }

  /**
   * Reads the file here (fast, and a bad line is named at once), draws it, then
   * factors Ω in a worker: a graph of thousands of nodes takes a second or two,
   * during which the page keeps scrolling. The newest file wins. Resolves to the
   * criteria shown, or null when the file was refused (the reason is shown) or
   * superseded.
   */
  async loadG2o(text, source = 'pasted text') {
    const ticket = (this.g2oTicket = (this.g2oTicket ?? 0) + 1);
    const shape = this.guard(() => {
      try {
        return this.core.g2oGraph(text);
      } catch (err) {
        if (this.core.takePanicMessage?.()) throw err;
        this.g2oResult(`${source}: ${err.message}`, true);
        return null;
      }
    });
    if (!shape) {
      this.g2oFigure.hidden = true;
      return null;
    }
    const drawn = shape.nodes.length <= MAX_DRAWN_NODES;
    const counts = `${source}: ${shape.nodes.length} nodes, ${shape.edges.length} edges` +
      (drawn ? '' : ` (not drawn: more than ${MAX_DRAWN_NODES} nodes)`);
    this.g2oResult(`${counts} · computing the criteria…`, false);
    this.g2oOut.classList.add('busy');
    // Settled at once into a value, so that a refusal landing before it is awaited
    // (or after a newer file took over) is never an unhandled rejection.
    const job = runInWorker('g2oCriteria', text).then(({ result }) => ({ result }), (error) => ({ error }));
    // Draw in a task of its own: reading and drawing a large graph in one would
    // hold the page twice as long.
    await new Promise((resolve) => setTimeout(resolve));
    if (ticket !== this.g2oTicket) return null;
    if (drawn) this.drawG2o(shape);
    this.g2oFigure.hidden = !drawn;
    const { result: c, error } = await job;
    if (ticket !== this.g2oTicket) return null;
    if (error) {
      this.g2oResult(`${source}: ${error.message}`, true);
      return null;
    }
    this.g2oResult(
      `${counts} · log det Ω ${fmt(c.log_det, 3)} nats · ` +
        `Dopt ${fmt(c.d_opt, 3)} · A-opt ${fmt(c.a_opt, 3)} · E-opt ${fmtSmall(c.e_opt)}`,
      false,
    );
    this.announce(this.g2oOut.textContent, true);
    return c;
  }

  g2oResult(message, isError) {
    this.g2oOut.className = `g2o-result ${isError ? 'error' : 'ok'}`;
    if (isError) this.g2oOut.setAttribute('role', 'alert');
    else this.g2oOut.removeAttribute('role');
    this.g2oOut.textContent = message;
    if (isError) this.g2oFigure.hidden = true;
  }

  /** The loaded graph at its own scale: one path per edge kind, one for the nodes. */
  drawG2o({ nodes, edges }) {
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
    this.g2oShape.setAttribute('viewBox', `${x0} ${y0} ${w} ${ht}`);
    const at = (i) => `${xs[i]} ${ys[i]}`;
    const path = (kind) => edges.filter((e) => e.kind === kind).map((e) => `M${at(e.from)}L${at(e.to)}`).join('');
    // A zero-length segment with a round cap is a dot whose size does not scale.
    const dots = nodes.map((_, i) => `M${at(i)}h0`).join('');
    this.g2oShape.replaceChildren(
      s('path', { d: path('odometry'), class: 'dopt-edge odometry' }),
      s('path', { d: path('loop_closure'), class: 'dopt-edge loop-closure' }),
      s('path', { d: dots, class: 'g2o-nodes' }),
      s('path', { d: `M${at(0)}h0`, class: 'g2o-gauge' }),
    );
  }
}

customElements.define('d-optimality', DOptimality);
