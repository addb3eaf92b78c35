// <d-optimality>: active SLAM's decision between pushing on and closing the loop.
//
// The robot has dead-reckoned a tree-shaped pose graph through the apartment and
// stands at the door of room E. Hovering or focusing a branch button previews what
// that branch does to the graph and to log det Ω, Dopt, A-opt and E-opt; clicking it
// takes the branch. Every figure comes from the wasm core (DOptScenario); this file
// only draws and forwards input.
//
// Attributes: seed, odometry-sigma, odometry-sigma-theta, loop-sigma, loop-sigma-theta,
// branch (none, or a branch the core names). JS API (after `await el.whenReady()`):
// preview(branch), take(branch), scenario(), loadG2o(text, name). Event: `branch` when the taken branch changes.
import { ChapterWidget, asJson, h, svg } from './base.js';
import { runInPool, warmPool } from './worker-pool.js';
import { ATTRIBUTES } from './attributes.js';
import * as paint from './render/dopt.js';
import { g2oView } from './controls/dopt.js';
import { UNIT_SPACE, fixed, fixedSmall, metres } from './format.js';

const { BRANCH_SHORT, describe } = paint;
const STYLESHEET = new URL('./d-optimality.css', import.meta.url).href;
const BRANCH_LABEL = { push_on: 'Push on into room E', close_loop: 'Close the loop at room B' };
// A loaded g2o graph larger than this gets its criteria but no drawing: its path data
// alone would run to megabytes.
const MAX_DRAWN_NODES = 20_000;
// Room letters for orientation, placed beside the path the core drives (metres).
const ROOM_LABELS = [['A', 1.0, 0.6], ['B', 6.0, 0.6], ['C', 10.5, 0.6], ['D', 11.4, 6.5], ['E', 6.0, 8.55]];

// The σ sliders' labels; their ranges, steps and defaults are the core's (widgetLimits().dopt).
const SIGMAS = {
  'odometry-sigma': ['odometry σxy', 'm'],
  'odometry-sigma-theta': ['odometry σθ', 'rad'],
  'loop-sigma': ['loop closure σxy', 'm'],
  'loop-sigma-theta': ['loop closure σθ', 'rad'],
};

const round = (x) => Math.round(x * 1000) / 1000;

export class DOptimality extends ChapterWidget {
  static attributeSpecs = ATTRIBUTES['d-optimality'];
  static permalink = ['seed', ...Object.keys(SIGMAS), 'branch'];
  static fallbackText =
    'A pose graph at a decision point: pushing on leaves D-optimality unchanged, closing the loop raises it.';

  setup(core, values) {
    this.shadowRoot.append(h('link', { rel: 'stylesheet', href: STYLESHEET }));
    this.limits = core.widgetLimits().dopt;
    // The first value is "none", the decision point; the others are the branches.
    this.branches = this.schema.branch.values.slice(1);
    this.previewing = null;
    this.sliders = {};
    this.body.append(
      h('div', { class: 'dopt' },
        this.buildSliders(),
        h('div', { class: 'dopt-layout' }, this.buildMap(), this.buildPanel()),
        this.bars,
        this.buildWorkedExample(core),
        this.buildG2o(),
        h('p', { class: 'dopt-footer' }, this.copyLinkButton(), ' ',
          this.saveButtons({
            csv: () => this.handle?.csv(), json: () => this.handle && asJson(this.handle.rows()), 'graph.svg': () => this.svg,
          }, 'criteria and branches')),
      ),
    );
    this.attributesChanged(values);
  }

  attributesChanged(values) {
    this.taken = values.branch === 'none' ? null : values.branch;
    for (const name of Object.keys(SIGMAS)) this.syncSlider(name, values[name]);
    this.recompute();
  }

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
    this.views = { decision: this.handle.decision() };
    for (const b of this.branches) this.views[b] = this.handle.preview(b);
    this.ellipseScale = paint.ellipseScale([this.views.decision, ...this.branches.map((b) => this.views[b].graph)]);
    this.render();
  }

  setTaken(branch) {
    if (branch === this.taken) return;
    this.taken = branch;
    if (branch) this.handle.take(branch);
    else this.handle.backToDecision();
    this.remember('branch', branch ?? 'none');
    this.render();
    const view = branch ? this.views[branch] : null;
    this.announce(branch ? `Took: ${describe(view)}` : 'Back at the decision point.', true);
    this.dispatchEvent(new CustomEvent('branch', { detail: { branch: branch ?? 'none', view } }));
  }

  showPreview(branch) {
    if (this.previewing === branch) return;
    this.previewing = branch;
    this.render();
    if (branch) this.announce(`Preview, ${describe(this.views[branch])}`, true);
  }

  /** The branch on the map: the preview while hovering or focusing, else the one taken. */
  shownBranch() {
    return this.previewing ?? this.taken;
  }

  buildSliders() {
    const box = h('div', { class: 'controls dopt-sliders' });
    for (const [name, [label, unit]] of Object.entries(SIGMAS)) {
      const sp = this.schema[name];
      const input = h('input', {
        type: 'range', min: sp.min, max: sp.max, step: sp.step, name,
        'aria-label': `${label} (${unit})`,
      });
      const out = h('output', { class: 'dopt-slider-value' });
      input.addEventListener('input', () => this.onSlider(name, input));
      this.sliders[name] = { input, out, unit };
      box.append(h('label', {}, h('span', { text: label }), input, out));
    }
    return box;
  }

  syncSlider(name, value) {
    const { input, out, unit } = this.sliders[name];
    input.value = String(value);
    out.textContent = `${round(value)}${UNIT_SPACE}${unit}`;
  }

  onSlider(name, input) {
    this.guard(() => {
      const value = Number(input.value);
      this.remember(name, value);
      this.syncSlider(name, value);
      this.recompute();
      const view = this.views[this.shownBranch() ?? this.branches.at(-1)]; // else the loop closure's
      this.announce(`${SIGMAS[name][0]} ${round(value)}. ${describe(view)}`);
    });
  }

  buildMap() {
    const { apartment_width: width, apartment_height: height } = this.limits;
    const view = paint.mapView(h, svg, { width, height, rooms: ROOM_LABELS });
    Object.assign(this, { svg: view.svg, mapTitle: view.title, layers: view.layers, legend: view.legend });
    return view.figure;
  }

  renderMap() {
    const branch = this.shownBranch();
    const graph = branch ? this.views[branch].graph : this.views.decision;
    const { apartment_width: w, apartment_height: ht } = this.limits;
    const layers = paint.graphLayers(svg, graph, {
      decisionNodes: this.views.decision.nodes.length, scale: this.ellipseScale, centre: [w / 2, ht / 2],
    });
    for (const [name, children] of Object.entries(layers)) this.layers[name].replaceChildren(...children);
    this.svg.classList.toggle('previewing', this.previewing !== null);
    const what = branch ? `${this.previewing ? 'previewing' : 'after'} ${BRANCH_SHORT[branch]}, optimised` : 'at the decision';
    this.mapTitle.textContent =
      `Pose graph ${what}: ${graph.nodes.length} nodes, ${graph.edges.length} factors, ` +
      `trajectory error ${metres(graph.error_m, 2)}.`;
    this.legend.replaceChildren(...paint.mapLegend(h, graph, this.ellipseScale));
  }

  buildPanel() {
    this.buttons = {};
    const row = h('div', { class: 'dopt-branches', role: 'group', 'aria-label': 'Branches' });
    for (const b of this.branches) {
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
    this.bars = h('div', { class: 'dopt-bars', role: 'group', 'aria-label': 'Criteria and trajectory error at the decision and after each branch' });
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
    for (const b of this.branches) {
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
      `log det ${fixed(d.criteria.log_det, 2)}${UNIT_SPACE}nats, Dopt ${fixed(d.criteria.d_opt, 2)}, ` +
      `trajectory error at the decision ${metres(d.error_m, 2)}. Each branch drives ${this.limits.branch_steps} more steps.`;
    const shown = this.shownBranch();
    const digest = shown ? this.views[shown].digest : '';
    this.digestOut.textContent = shown ? `${shown} ${digest}` : '— (hover or focus a branch)';
    this.digestOut.dataset.digest = digest;
  }

  renderBars() {
    this.bars.replaceChildren(...paint.criteriaBars(h, this.views, this.branches, this.shownBranch()));
  }

  showCoreError(message) {
    if (!this.coreError) return;
    this.coreError.hidden = !message;
    this.coreError.textContent = message ? `The core refused these settings: ${message}` : '';
  }

  buildWorkedExample(core) {
    return h('details', { class: 'dopt-worked' }, ...paint.workedExample(h, core.dOptWorkedExample()));
  }

  buildG2o() {
    const view = g2oView(h, svg);
    Object.assign(this, { g2oOut: view.out, g2oShape: view.shape, g2oFigure: view.figure });
    // A file goes straight to the reader: laying out a 200 KB file in the text area
    // alone would hold the page for a quarter of a second.
    view.file.addEventListener('change', async () => {
      const f = view.file.files?.[0];
      if (f) this.loadG2o(await f.text(), f.name);
    });
    view.run.addEventListener('click', () => this.loadG2o(view.text.value, 'pasted text'));
    // Opening the panel starts the workers, so that their wasm is compiled before a file comes.
    view.root.addEventListener('toggle', () => view.root.open && warmPool());
    return view.root;
  }

  /**
   * Reads the file in a worker, draws it, then factors Ω in another: the page's
   * own thread only draws (a first read of a large file in a fresh wasm instance
   * takes a tenth of a second, a factorisation a second or two). The newest file
   * wins. Resolves to the criteria shown, or null when the file was refused (the
   * reason is shown) or superseded.
   */
  async loadG2o(text, source = 'pasted text') {
    const ticket = (this.g2oTicket = (this.g2oTicket ?? 0) + 1);
    // Both jobs start at once; each settles into a value, so that a refusal
    // landing before it is awaited (or after a newer file took over) is never an
    // unhandled rejection.
    const settle = (job) => job.then(({ result }) => ({ result }), (error) => ({ error }));
    const read = settle(runInPool('g2oGraph', text));
    const job = settle(runInPool('g2oCriteria', text));
    this.g2oResult(`${source}: reading…`, false);
    this.g2oOut.classList.add('busy');
    const { result: shape, error: refused } = await read;
    if (ticket !== this.g2oTicket) return null;
    if (refused) {
      this.g2oResult(`${source}: ${refused.message}`, true);
      return null;
    }
    const drawn = shape.nodes.length <= MAX_DRAWN_NODES;
    const counts = `${source}: ${shape.nodes.length} nodes, ${shape.edges.length} edges` +
      (drawn ? '' : ` (not drawn: more than ${MAX_DRAWN_NODES} nodes)`);
    this.g2oResult(`${counts} · computing the criteria…`, false);
    this.g2oOut.classList.add('busy');
    // Draw in a task of its own, after the counts are on screen.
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
      `${counts} · log det Ω ${fixed(c.log_det, 3)}${UNIT_SPACE}nats · ` +
        `Dopt ${fixed(c.d_opt, 3)} · A-opt ${fixed(c.a_opt, 3)} · E-opt ${fixedSmall(c.e_opt)}`,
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

  drawG2o(shape) {
    const { viewBox, children } = paint.g2oFigure(svg, shape);
    this.g2oShape.setAttribute('viewBox', viewBox);
    this.g2oShape.replaceChildren(...children);
  }
}

customElements.define('d-optimality', DOptimality);
