// <frontier-chaser>: the Frontier Chaser run in the apartment, step by step.
//
// The engine (ch24_explore, compiled to wasm) does everything; this element draws the
// belief map, the robot, the frontiers and the scored candidates, and forwards input.
// The map is read in place: a Float64Array view of the log odds in wasm memory, rebuilt
// whenever memory grows (growth detaches the old view, which then reads as empty).
import { ChapterWidget, h } from './base.js';

const MAX_SEED = 2 ** 53 - 1;
const CELL_PX = 8; // backing-store pixels per map cell; CSS scales the canvas down
const POLICIES = ['lawnmower', 'nearest', 'utility'];
const STOP_TEXT = {
  no_frontiers: 'no reachable frontier is left',
  gain_rate: 'no candidate buys enough bits per metre (I/C below ε)',
  budget: 'the distance budget is spent',
  step_cap: 'the step cap was reached',
  stalled: 'stalled: it kept rescanning the frontier under its wheels',
  sweep_done: 'the lawnmower finished its script',
};

const fmt = (x, digits = 1) => (Number.isFinite(x) ? x.toFixed(digits) : '—');

/** Any CSS colour as [r, g, b], via a 1 × 1 canvas (the theme may use any syntax). */
function rgbOf(css, scratch) {
  scratch.clearRect(0, 0, 1, 1);
  scratch.fillStyle = '#000';
  scratch.fillStyle = css;
  scratch.fillRect(0, 0, 1, 1);
  return Array.from(scratch.getImageData(0, 0, 1, 1).data.slice(0, 3));
}

export class FrontierChaser extends ChapterWidget {
  static schema = {
    seed: { type: 'int', min: 0, max: MAX_SEED, default: 1 },
    policy: { type: 'enum', values: POLICIES, default: 'utility' },
    'w-c': { type: 'number', min: 0, max: 2, default: 0.35 },
    speed: { type: 'number', min: 1, max: 200, default: 30 },
    autoplay: { type: 'bool', default: false },
  };
  static permalink = ['seed', 'policy', 'w-c'];
  static fallbackText =
    'A robot maps an unknown apartment by chasing frontiers; the utility weighs expected bits against metres of path.';

  // ---- set-up ---------------------------------------------------------------

  setup(core, values) {
    this.shadowRoot.append(
      h('link', { rel: 'stylesheet', href: new URL('./frontier-chaser.css', import.meta.url).href }),
    );
    this.memory = core.wasmMemory();
    this.settings = { seed: values.seed, policy: values.policy, w_c: values['w-c'] };
    this.speed = values.speed;
    this.highlight = null; // candidate index under the pointer or keyboard focus
    this.buildControls();
    this.buildView();
    this.readTheme();
    matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => {
      this.readTheme();
      this.draw();
    });
    this.startRun();
    // A reader who only scrolls should still see the point, but not a moving
    // picture if they asked the system for less motion.
    this.playing = values.autoplay && !this.reducedMotion;
  }

  buildControls() {
    this.policySelect = h(
      'select',
      { name: 'policy', onchange: () => this.changeSetting('policy', this.policySelect.value) },
      ...POLICIES.map((p) => h('option', { value: p, text: p })),
    );
    this.wcSlider = h('input', {
      type: 'range', name: 'w-c', min: 0, max: 2, step: 0.05, 'aria-label': 'w_C, cost weight per metre',
      oninput: () => this.queueWeight(Number(this.wcSlider.value)),
    });
    this.wcOut = h('output', { class: 'wc-value' });
    this.seedField = h('input', {
      type: 'number', name: 'seed', min: 0, max: MAX_SEED, step: 1, 'aria-label': 'seed',
      onchange: () => this.changeSeed(this.seedField.value),
    });
    this.playButton = h('button', { type: 'button', class: 'play', onclick: () => this.togglePlay() });
    this.speedSlider = h('input', {
      type: 'range', name: 'speed', min: 1, max: 200, step: 1, value: this.speed, 'aria-label': 'steps per second',
      oninput: () => {
        this.speed = Number(this.speedSlider.value);
        this.speedOut.textContent = `${this.speed}/s`;
      },
    });
    this.speedOut = h('output', { text: `${this.speed}/s` });
    this.seedNote = h('p', { class: 'note seed-note', hidden: true });
    const row1 = h('div', { class: 'controls' },
      h('label', {}, 'policy', this.policySelect),
      h('label', { class: 'wc' }, h('span', {}, h('var', { text: 'w' }), h('sub', { text: 'C' })), this.wcSlider, this.wcOut),
      h('label', {}, 'seed', this.seedField),
      h('button', { type: 'button', class: 'new-seed', onclick: () => this.changeSeed(this.core.randomSeed()) }, 'New seed'),
    );
    const row2 = h('div', { class: 'controls' },
      this.playButton,
      h('button', { type: 'button', class: 'step', onclick: () => this.guard(() => this.stepBy(1)) }, 'Step'),
      h('button', { type: 'button', class: 'reset', onclick: () => this.guard(() => this.startRun()) }, 'Reset'),
      h('label', {}, 'speed', this.speedSlider, this.speedOut),
      this.copyLinkButton(),
    );
    this.body.append(row1, row2, this.seedNote,
      h('p', { class: 'hint', text: 'Weights are fixed for a run: a new w_C replays the run with that weight up to the same step, so until the weight tips a decision you see the same candidates re-scored. A new policy or seed starts over.' }));
  }

  buildView() {
    this.canvas = h('canvas', { class: 'map', role: 'img', 'aria-label': 'Belief map of the apartment' });
    this.tooltip = h('div', { class: 'tooltip', hidden: true, role: 'tooltip' });
    this.canvas.addEventListener('pointermove', (e) => this.hoverAt(e));
    this.canvas.addEventListener('pointerleave', () => this.setHighlight(null));
    this.cellCanvas = document.createElement('canvas');
    this.candidateBody = h('tbody');
    this.candidateTable = h('table', { class: 'candidates' },
      h('caption', { text: 'Candidates of the current decision, best first' }),
      h('thead', {}, h('tr', {},
        h('th', { scope: 'col', text: '#' }), h('th', { scope: 'col', text: 'target' }),
        h('th', { scope: 'col', text: 'I (bits)' }), h('th', { scope: 'col', text: 'C (m)' }),
        h('th', { scope: 'col', text: 'U' }))),
      this.candidateBody);
    this.readout = {};
    const item = (key, label) => {
      this.readout[key] = h('output', { class: key });
      return h('span', {}, `${label} `, this.readout[key]);
    };
    this.spark = h('canvas', { class: 'sparkline', width: 480, height: 96, role: 'img', 'aria-label': 'Bits per metre over the run' });
    this.stopLine = h('p', { class: 'stop-reason', hidden: true });
    const readouts = h('div', { class: 'readouts' },
      item('distance', 'distance'), item('entropy', 'H(m)'), item('cleared', 'cleared'),
      item('resolved', 'cells resolved'), item('rate', 'bits per metre'), item('steps', 'steps'));
    this.body.append(
      h('div', { class: 'chaser-layout' },
        h('div', { class: 'main' }, h('div', { class: 'map-wrap' }, this.canvas, this.tooltip), readouts, this.stopLine),
        h('div', { class: 'side' }, h('div', { class: 'candidates-wrap' }, this.candidateTable),
          h('figure', { class: 'spark-figure' }, this.spark, h('figcaption', { text: 'bits cleared per metre, against distance' })))));
  }

  readTheme() {
    const style = getComputedStyle(this);
    const scratch = h('canvas', { width: 1, height: 1 }).getContext('2d', { willReadFrequently: true });
    const css = (name) => style.getPropertyValue(name).trim();
    this.theme = {
      unknown: rgbOf(css('--ch24-unknown'), scratch),
      free: rgbOf(css('--ch24-free'), scratch),
      occupied: rgbOf(css('--ch24-occupied'), scratch),
      frontier: css('--ch24-measurement'),
      region: css('--ch24-prior'), // the highlighted candidate's frontier region
      candidate: css('--ch24-prediction'),
      chosen: css('--ch24-posterior'),
      robot: css('--ch24-accent'),
      focus: css('--ch24-focus'),
      fg: css('--ch24-fg'),
      muted: css('--ch24-muted'),
    };
  }

  // ---- the run --------------------------------------------------------------

  /** A fresh run with the current settings, showing its first decision at once. */
  startRun(replaySteps = 0) {
    const { seed, policy, w_c } = this.settings;
    this.generation = (this.generation ?? 0) + 1;
    if (this.run) this.run.reset(seed, policy, w_c);
    else this.run = new this.core.ExplorationRun(seed, policy, w_c);
    this.view = null;
    this.trace = [];
    this.seenDecision = 0;
    this.decisionNow = null;
    this.doneSent = false;
    this.stepCredit = 0;
    this.resizeCanvas();
    // Deciding before the first step is what step() would do itself; the wasm test
    // `deciding_before_the_first_step_leaves_the_run_unchanged` holds us to that.
    this.run.decide();
    if (replaySteps > 0) this.run.stepMany(replaySteps);
    this.syncControls();
    this.refresh();
  }

  resizeCanvas() {
    const { width, height } = this.run;
    this.canvas.width = width * CELL_PX;
    this.canvas.height = height * CELL_PX;
    this.cellCanvas.width = width;
    this.cellCanvas.height = height;
    this.cellContext = this.cellCanvas.getContext('2d');
    this.image = this.cellContext.createImageData(width, height);
  }

  /** The log odds, viewed in place; a new view after wasm memory grew. */
  logOdds() {
    if (!this.view || this.view.buffer !== this.memory.buffer || this.viewPtr !== this.run.logOddsPtr()) {
      this.viewPtr = this.run.logOddsPtr();
      this.view = new Float64Array(this.memory.buffer, this.viewPtr, this.run.cellCount());
    }
    return this.view;
  }

  /** Steps one at a time so that every decision is noticed (and announced as an event). */
  stepBy(n) {
    let taken = 0;
    while (taken < n && this.run.step()) {
      taken += 1;
      this.noticeDecision();
    }
    this.refresh();
    return taken;
  }

  noticeDecision() {
    if (this.run.decisions() === this.seenDecision) return;
    this.seenDecision = this.run.decisions();
    const decision = this.run.lastDecision();
    this.decisionNow = decision;
    this.decisionShown = false;
    this.dispatchEvent(new CustomEvent('decision', {
      detail: { candidates: decision?.candidates ?? [], chosen: decision?.chosen ?? null },
    }));
  }

  tick(dt) {
    this.stepCredit += (this.speed * dt) / 1000;
    const n = Math.floor(this.stepCredit);
    if (n > 0) {
      this.stepCredit -= n;
      this.stepBy(Math.min(n, 50));
    }
    if (this.run.isDone()) this.playing = false;
  }

  /** Pull what changed from the run, update the DOM, fire events, draw. */
  refresh() {
    const run = this.run;
    const fresh = run.traceFrom(this.trace.length);
    for (const p of fresh) this.trace.push(p);
    this.noticeDecision(); // a stopping decision is made inside a step that returns false
    if (!this.decisionShown) this.showDecision(this.decisionNow);
    this.updateReadouts();
    if (run.isDone() && !this.doneSent) {
      this.doneSent = true;
      const summary = run.summary();
      this.showStop(summary.stop_reason);
      this.dispatchEvent(new CustomEvent('done', { detail: { summary } }));
    }
    this.draw();
  }

  /** The table and the frontier overlay follow the latest decision, once per frame at most. */
  showDecision(decision) {
    this.decisionShown = true;
    this.regionCells = this.run.frontierCells();
    this.regionIds = this.run.frontierRegions();
    this.highlight = null;
    this.fillCandidateTable(decision);
    const best = decision?.candidates[0];
    if (best) {
      this.announce(`Heading for frontier at ${best.target.join(', ')}: I ${fmt(best.info_bits)} bits, C ${fmt(best.cost_m, 2)} m, U ${fmt(best.utility, 2)}.`);
    }
  }

  // ---- input ----------------------------------------------------------------

  /**
   * Policy, w_C and seed are fixed for a run (the engine has no way to change a
   * weight mid-run), so a change starts a new run. For w_C we replay the new run
   * to the step the reader was at: both runs make the same moves up to the first
   * decision the weight tips, so a reader who stops just after a decision sees
   * that same map's candidates re-scored, and every state shown is a real run
   * (runToEnd() still gives the native digest for the new w_C).
   */
  changeSetting(key, value) {
    this.guard(() => {
      this.settings[key] = value;
      this.remember(key === 'w_c' ? 'w-c' : key, value);
      this.readAttributes(); // the attribute now holds a good value: clear stale notes
      this.restart(key === 'w_c');
    });
  }

  /** Dragging fires many inputs; replay once per frame, with the latest value. */
  queueWeight(w_c) {
    this.pendingWeight = w_c;
    this.wcOut.textContent = w_c.toFixed(2);
    this.weightFrame ||= requestAnimationFrame(() => {
      this.weightFrame = 0;
      this.changeSetting('w_c', this.pendingWeight);
    });
  }

  restart(replay) {
    const steps = replay && this.run ? this.run.steps() : 0;
    this.startRun(steps);
  }

  changeSeed(raw) {
    const seed = Number(raw);
    if (!Number.isInteger(seed) || seed < 0 || seed > MAX_SEED) {
      this.seedNote.hidden = false;
      this.seedNote.textContent = `Seed "${raw}" is not a whole number from 0 to 2^53 − 1; kept ${this.settings.seed}.`;
      this.seedField.value = this.settings.seed;
      return;
    }
    this.seedNote.hidden = true;
    this.changeSetting('seed', seed);
  }

  attributesChanged(values) {
    this.speed = values.speed;
    this.speedSlider.value = this.speed;
    this.speedOut.textContent = `${this.speed}/s`;
    const next = { seed: values.seed, policy: values.policy, w_c: values['w-c'] };
    const s = this.settings;
    if (next.seed !== s.seed || next.policy !== s.policy || next.w_c !== s.w_c) {
      const onlyWeight = next.seed === s.seed && next.policy === s.policy;
      this.settings = next;
      this.restart(onlyWeight);
    }
  }

  togglePlay() {
    if (this.run.isDone()) this.startRun();
    this.playing = !this.playing;
  }

  // The play button follows `playing` however it changes (controls, the end of a run, the API).
  set playing(on) {
    super.playing = on;
    this.syncPlayButton();
  }

  get playing() {
    return super.playing;
  }

  syncPlayButton() {
    if (!this.playButton) return;
    this.playButton.textContent = this.playing ? 'Pause' : 'Play';
    this.playButton.setAttribute('aria-pressed', String(this.playing));
  }

  syncControls() {
    const { seed, policy, w_c } = this.settings;
    this.policySelect.value = policy;
    this.wcSlider.value = w_c;
    this.wcOut.textContent = w_c.toFixed(2);
    this.seedField.value = seed;
    this.stopLine.hidden = true;
  }

  hoverAt(event) {
    const rect = this.canvas.getBoundingClientRect();
    const x = ((event.clientX - rect.left) / rect.width) * this.run.width;
    const y = ((event.clientY - rect.top) / rect.height) * this.run.height;
    const candidates = this.decisionNow?.candidates ?? [];
    let best = null;
    let bestD = 2.5 ** 2; // within a couple of cells of a target marker
    candidates.forEach((c, k) => {
      const d = (c.target[0] + 0.5 - x) ** 2 + (c.target[1] + 0.5 - y) ** 2;
      if (d < bestD) (bestD = d), (best = k);
    });
    this.setHighlight(best);
  }

  /** Hover on the map and focus in the table share one highlight and one tooltip. */
  setHighlight(k) {
    if (k === this.highlight) return;
    this.highlight = k;
    for (const row of this.candidateBody.rows) row.classList.toggle('highlight', Number(row.dataset.k) === k);
    const c = k === null ? null : this.decisionNow?.candidates[k];
    this.tooltip.hidden = !c;
    if (c) {
      this.tooltip.textContent = `#${k + 1}${c.chosen ? ' (chosen)' : ''}\nI = ${fmt(c.info_bits)} bits · C = ${fmt(c.cost_m, 2)} m · U = ${fmt(c.utility, 2)}`;
      this.placeTooltip(c.target);
    }
    this.draw();
  }

  /** Above (or below, near the top) the target, slid sideways to stay over the map. */
  placeTooltip([cx, cy]) {
    const wrap = this.canvas.getBoundingClientRect();
    const x = ((cx + 0.5) / this.run.width) * wrap.width;
    const left = Math.min(Math.max(0, x - this.tooltip.offsetWidth / 2), Math.max(0, wrap.width - this.tooltip.offsetWidth));
    this.tooltip.style.left = `${left}px`;
    this.tooltip.style.top = `${((cy + 0.5) / this.run.height) * 100}%`;
    this.tooltip.classList.toggle('below', cy < this.run.height * 0.25);
  }

  // ---- DOM readouts ---------------------------------------------------------

  fillCandidateTable(decision) {
    const candidates = decision?.candidates ?? [];
    if (candidates.length === 0) {
      const why = this.settings.policy === 'lawnmower'
        ? 'The lawnmower scores nothing: it follows a sweep written before it saw the map.'
        : 'No candidates.';
      this.candidateBody.replaceChildren(h('tr', {}, h('td', { colspan: 5, class: 'empty', text: why })));
      return;
    }
    const rows = candidates.map((c, k) => {
      const row = h('tr', {
        tabindex: 0, 'data-k': k, class: c.chosen ? 'chosen' : null,
        'aria-label': `candidate ${k + 1}${c.chosen ? ', chosen' : ''}: target ${c.target.join(', ')}, I ${fmt(c.info_bits)} bits, C ${fmt(c.cost_m, 2)} metres, U ${fmt(c.utility, 2)}`,
        onfocus: () => this.setHighlight(k),
        onblur: () => this.setHighlight(null),
        onpointerenter: () => this.setHighlight(k),
        onpointerleave: () => this.setHighlight(null),
      },
      h('td', { text: c.chosen ? `${k + 1} ✓` : String(k + 1) }),
      h('td', { text: `${c.target[0]}, ${c.target[1]}` }),
      h('td', { class: 'info', text: fmt(c.info_bits) }),
      h('td', { class: 'cost', text: fmt(c.cost_m, 2) }),
      h('td', { class: 'utility', text: fmt(c.utility, 2) }));
      return row;
    });
    this.candidateBody.replaceChildren(...rows);
  }

  updateReadouts() {
    const last = this.trace[this.trace.length - 1];
    if (!last) return;
    const h0 = this.run.initialEntropyBits();
    const r = this.readout;
    r.distance.textContent = `${fmt(last.distance_m, 2)} m`;
    r.distance.dataset.value = last.distance_m;
    r.entropy.textContent = `${fmt(last.entropy_bits, 0)} bits`;
    r.cleared.textContent = `${fmt(h0 - last.entropy_bits, 0)} bits`;
    r.resolved.textContent = `${fmt(100 * last.cells_resolved)} %`;
    r.rate.textContent = fmt(last.bits_per_metre);
    r.steps.textContent = String(last.step);
    r.steps.dataset.value = last.step;
  }

  showStop(reason) {
    this.stopLine.hidden = false;
    this.stopLine.textContent = `Stopped: ${STOP_TEXT[reason] ?? reason}.`;
    this.stopLine.dataset.reason = reason;
    this.announce(this.stopLine.textContent, true);
  }

  // ---- drawing --------------------------------------------------------------

  draw() {
    if (!this.run) return;
    const ctx = this.canvas.getContext('2d');
    this.paintBelief();
    ctx.imageSmoothingEnabled = false; // crisp cells, not a blur
    ctx.drawImage(this.cellCanvas, 0, 0, this.canvas.width, this.canvas.height);
    this.paintFrontiers(ctx);
    this.paintPath(ctx);
    this.paintCandidates(ctx);
    this.paintRobot(ctx);
    this.paintSparkline();
  }

  /** Unknown at p = ½, shading to free or occupied as the belief firms up. */
  paintBelief() {
    const lo = this.logOdds();
    const px = this.image.data;
    const { unknown, free, occupied } = this.theme;
    for (let i = 0; i < lo.length; i++) {
      const p = 1 / (1 + Math.exp(-lo[i]));
      const end = p < 0.5 ? free : occupied;
      const t = Math.min(1, Math.abs(p - 0.5) * 2);
      const o = 4 * i;
      px[o] = unknown[0] + (end[0] - unknown[0]) * t;
      px[o + 1] = unknown[1] + (end[1] - unknown[1]) * t;
      px[o + 2] = unknown[2] + (end[2] - unknown[2]) * t;
      px[o + 3] = 255;
    }
    this.cellContext.putImageData(this.image, 0, 0);
  }

  paintFrontiers(ctx) {
    if (!this.regionCells) return;
    const w = this.run.width;
    // The region behind the highlighted candidate stands out, so the reader sees
    // which stretch of frontier its I was computed for.
    const lit = this.highlight === null ? -1 : this.decisionNow?.candidates[this.highlight]?.frontier ?? -1;
    ctx.globalAlpha = 0.85;
    for (let k = 0; k < this.regionCells.length; k++) {
      const i = this.regionCells[k];
      ctx.fillStyle = this.regionIds[k] === lit ? this.theme.region : this.theme.frontier;
      ctx.fillRect((i % w) * CELL_PX + 1, Math.floor(i / w) * CELL_PX + 1, CELL_PX - 2, CELL_PX - 2);
    }
    ctx.globalAlpha = 1;
  }

  paintPath(ctx) {
    const path = this.run.path();
    if (path.length === 0) return;
    const cell = this.run.robotCell();
    ctx.strokeStyle = this.theme.robot;
    ctx.lineWidth = 2;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    ctx.moveTo((cell[0] + 0.5) * CELL_PX, (cell[1] + 0.5) * CELL_PX);
    for (let k = 0; k < path.length; k += 2) ctx.lineTo((path[k] + 0.5) * CELL_PX, (path[k + 1] + 0.5) * CELL_PX);
    ctx.stroke();
    ctx.setLineDash([]);
  }

  paintCandidates(ctx) {
    const candidates = this.decisionNow?.candidates ?? [];
    candidates.forEach((c, k) => {
      const x = (c.target[0] + 0.5) * CELL_PX;
      const y = (c.target[1] + 0.5) * CELL_PX;
      const lit = k === this.highlight;
      ctx.lineWidth = lit ? 4 : 2;
      ctx.strokeStyle = lit ? this.theme.focus : c.chosen ? this.theme.chosen : this.theme.candidate;
      ctx.beginPath();
      ctx.arc(x, y, c.chosen ? 11 : 7, 0, 2 * Math.PI);
      ctx.stroke();
      if (c.chosen) {
        // A cross-hair on the winner, so it reads without colour too.
        ctx.beginPath();
        ctx.moveTo(x - 15, y); ctx.lineTo(x - 6, y); ctx.moveTo(x + 6, y); ctx.lineTo(x + 15, y);
        ctx.moveTo(x, y - 15); ctx.lineTo(x, y - 6); ctx.moveTo(x, y + 6); ctx.lineTo(x, y + 15);
        ctx.stroke();
      }
    });
  }

  paintRobot(ctx) {
    const pose = this.run.pose();
    const cell = this.run.robotCell();
    const x = (cell[0] + 0.5) * CELL_PX;
    const y = (cell[1] + 0.5) * CELL_PX;
    // Grid rows grow downwards, as on the canvas, so the heading is drawn as is.
    const a = pose.heading;
    ctx.fillStyle = this.theme.robot;
    ctx.beginPath();
    ctx.arc(x, y, CELL_PX * 0.9, 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = this.theme.fg;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + Math.cos(a) * CELL_PX * 1.8, y + Math.sin(a) * CELL_PX * 1.8);
    ctx.stroke();
  }

  paintSparkline() {
    const ctx = this.spark.getContext('2d');
    const { width, height } = this.spark;
    ctx.clearRect(0, 0, width, height);
    const pts = this.trace;
    if (pts.length < 2) return;
    const maxD = Math.max(1, pts[pts.length - 1].distance_m);
    // Over the first couple of metres the rate is the first scan divided by almost
    // nothing; scale to what follows and let that start run off the top.
    let maxR = 1;
    for (const p of pts) if (p.distance_m >= 2) maxR = Math.max(maxR, p.bits_per_metre);
    if (maxR === 1) for (const p of pts) maxR = Math.max(maxR, p.bits_per_metre);
    const pad = 4;
    ctx.strokeStyle = this.theme.chosen;
    ctx.lineWidth = 2;
    ctx.beginPath();
    pts.forEach((p, k) => {
      const x = pad + (p.distance_m / maxD) * (width - 2 * pad);
      const y = Math.max(0, height - pad - (p.bits_per_metre / maxR) * (height - 2 * pad));
      if (k === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    });
    ctx.stroke();
    ctx.fillStyle = this.theme.muted;
    ctx.font = '20px system-ui, sans-serif';
    ctx.textAlign = 'right';
    ctx.fillText(`${fmt(maxR, 0)} b/m`, width - pad - 2, 22);
  }

  // ---- JS API ---------------------------------------------------------------

  /** The current decision: `{ candidates, chosen, target, best_rate, stop, number }`. */
  decision() {
    return this.decisionNow ?? null;
  }

  /**
   * Runs the current run to its stop rule, in slices so the page stays responsive,
   * and resolves its summary: the fields and digest of the native `--json` row.
   */
  async runToEnd() {
    await this.whenReady();
    const generation = this.generation;
    this.playing = false;
    while (!this.run.isDone()) {
      if (generation !== this.generation) throw new Error('the run was restarted before it finished');
      this.guard(() => this.stepBy(100));
      if (this.state === 'failed') throw new Error(this.failure);
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
    return this.run.summary();
  }

  /** Takes `n` steps at once (tests and scripted tours). */
  async step(n = 1) {
    await this.whenReady();
    return this.guard(() => this.stepBy(n));
  }
}

customElements.define('frontier-chaser', FrontierChaser);
