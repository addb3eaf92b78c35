// <frontier-chaser>: the Frontier Chaser run in the apartment, step by step.
//
// The engine (ch24_explore, compiled to wasm) does everything; this element draws the
// belief map, the robot, the frontiers and the scored candidates, and forwards input.
// The map is read in place: a Float64Array view of the log odds in wasm memory, rebuilt
// whenever memory grows (growth detaches the old view, which then reads as empty).
import { ChapterWidget, asJson, h, svg } from './base.js';
import { runInPool } from './worker-pool.js';
import { ATTRIBUTES, ROBUSTNESS_NAMES, robustnessOf } from './attributes.js';
import * as paint from './render/chaser.js';
import * as controls from './controls/chaser.js';
import { fixed } from './format.js';

export class FrontierChaser extends ChapterWidget {
  static attributeSpecs = ATTRIBUTES['frontier-chaser'];
  static permalink = ['seed', 'policy', 'w-c', ...ROBUSTNESS_NAMES];
  static fallbackText =
    'A robot maps an unknown apartment by chasing frontiers; the utility weighs expected bits against metres of path.';

  setup(core, values) {
    this.shadowRoot.append(h('link', { rel: 'stylesheet', href: new URL('./frontier-chaser.css', import.meta.url).href }));
    this.memory = core.wasmMemory();
    const chaser = core.widgetLimits().chaser;
    this.stopReasons = chaser.stop_reasons;
    this.blacklistRule = chaser.robustness.blacklist_rule;
    this.settings = settingsOf(values);
    this.speed = values.speed;
    this.highlight = null; // candidate index under the pointer or keyboard focus
    this.listedHighlight = null; // blacklisted target under the pointer or keyboard focus
    this.listed = [];
    this.buildControls();
    this.buildView();
    this.buildRobustness();
    this.readTheme();
    this.startRun();
    // A reader who only scrolls should still see the point, but not a moving
    // picture if they asked the system for less motion.
    this.playing = values.autoplay && !this.reducedMotion;
  }

  buildControls() {
    const save = this.saveButtons({
      csv: () => this.run.decisionsCsv(), json: () => asJson(this.run.decisionLog()),
      'map.png': () => this.canvas, 'sparkline.png': () => this.spark,
    }, 'decision log');
    const { rows, ...refs } = controls.chaserControls(h, this.schema, this.speed, [this.copyLinkButton(), save], {
      policy: (p) => this.changeSetting('policy', p),
      weight: (w_c) => this.queueWeight(w_c),
      seed: (raw) => this.changeSeed(raw),
      newSeed: () => this.changeSeed(this.core.randomSeed()),
      play: () => this.togglePlay(),
      step: () => this.guard(() => this.stepBy(1)),
      reset: () => this.guard(() => this.startRun()),
      speed: (v) => {
        this.speed = v;
        this.speedOut.textContent = `${v}/s`;
      },
    });
    this.body.append(...rows);
    Object.assign(this, refs);
  }

  buildRobustness() {
    const { root, ...parts } = controls.robustnessControls(h, this.schema, () => this.run.resolution, {
      change: (name, value) => this.changeSetting(name, value),
      listed: (k) => this.setListedHighlight(k),
    });
    this.robustness = parts;
    this.body.append(root);
    // The active-SLAM panel: its inputs sync and permalink like the robustness panel's.
    const slam = controls.slamControls(h, this.schema, { change: (name, value) => this.changeSetting(name, value) });
    Object.assign(this.robustness.inputs, slam.inputs);
    Object.assign(this.robustness.outputs, slam.outputs);
    this.slamReadout = slam.readout;
    this.body.append(slam.root);
    this.comparePanel = controls.compareControls(h, this.schema.policy.values, {
      compare: () => this.guard(() => this.compare()),
      find: () => this.findGreed(),
    }, this.saveButtons({ svg: () => this.comparePanel.chart.querySelector('svg') }, 'comparison chart'));
    this.body.append(this.comparePanel.root);
  }

  /** Compare mode: the chosen policies on the current seed and w_C, to their ends. */
  compare() {
    const p = this.comparePanel;
    const c = this.core.compareRuns(this.settings.seed, this.settings.w_c, p.chosen());
    p.chart.replaceChildren(paint.compareChart(svg, c));
    p.crossings.textContent = paint.crossingsText(c.crossings);
    return c;
  }

  /** Exercise 5's finder over seeds 1–10 in the page's workers; resolves the wins, as --exercise-5 lists them. */
  async findGreed(seeds = 10) {
    const p = this.comparePanel;
    p.finderStatus.textContent = `scanning seeds 1–${seeds} at every w_C…`;
    const shares = Array.from({ length: seeds }, (_, k) => runInPool('greedWins', k + 1, k + 1));
    try {
      const wins = (await Promise.all(shares)).flatMap((s) => s.result);
      p.found.replaceChildren(...paint.finderRows(h, wins, (g) => this.guard(() => {
        this.changeSeed(g.seed);
        this.changeSetting('w_c', g.w_c);
        this.compare();
      })));
      p.finderStatus.textContent = `${wins.length} (seed, w_C) pairs where nearest frontier leads utility at equal distance.`;
      return wins;
    } catch (err) {
      p.finderStatus.textContent = `The scan failed: ${err.message}`;
      throw err;
    }
  }

  buildView() {
    const { root, ...parts } = paint.chaserView(h);
    Object.assign(this, parts);
    this.body.append(root);
    this.canvas.addEventListener('pointermove', (e) => this.hoverAt(e));
    this.canvas.addEventListener('pointerleave', () => {
      this.setHighlight(null);
      this.setListedHighlight(null);
    });
    this.cellCanvas = document.createElement('canvas');
  }

  /** The page or the system switched between light and dark: redraw in the new palette. */
  schemeChanged() {
    this.readTheme();
    this.draw();
  }

  readTheme() {
    const style = getComputedStyle(this);
    const scratch = h('canvas', { width: 1, height: 1 }).getContext('2d', { willReadFrequently: true });
    this.theme = paint.chaserTheme((name) => style.getPropertyValue(name).trim(), scratch);
    this.shown?.fill(NaN); // new colours: every cell is shaded again
  }

  /** A fresh run with the current settings, showing its first decision at once. */
  startRun(replaySteps = 0) {
    const { seed, policy, w_c, options } = this.settings;
    this.generation = (this.generation ?? 0) + 1;
    if (this.run) this.run.reset(seed, policy, w_c, options);
    else this.run = new this.core.ExplorationRun(seed, policy, w_c, options);
    this.listed = [];
    this.highlight = null;
    this.listedHighlight = null;
    this.tooltip.hidden = true;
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
    this.canvas.width = width * paint.CELL_PX;
    this.canvas.height = height * paint.CELL_PX;
    this.cellCanvas.width = width;
    this.cellCanvas.height = height;
    this.cellContext = this.cellCanvas.getContext('2d');
    this.image = this.cellContext.createImageData(width, height);
    this.shown = new Float64Array(width * height).fill(NaN); // the log odds in `image`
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
      this.showStop(summary);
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
    this.showListed();
    const best = decision?.candidates[0];
    if (best) this.announce(paint.decisionText(best));
  }

  /** The blacklisted targets, listed with their reasons (they only change at a decision). */
  showListed() {
    if (!this.settings.options.blacklist) return;
    const listed = this.run.blacklisted();
    if (listed.length === this.listed.length) return; // the list only grows: keep focus where it is
    this.setListedHighlight(null);
    this.listed = listed;
    this.robustness.listedBody.replaceChildren(
      ...paint.listedRows(h, this.listed, this.blacklistRule, (k) => this.setListedHighlight(k)));
  }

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
      this.remember(key === 'w_c' ? 'w-c' : key, value);
      this.readAttributes(); // the attribute now holds a good value: clear stale notes
      this.settings = settingsOf(this.values);
      this.restart(key === 'w_c');
    });
  }

  /** Dragging fires many inputs; replay once per frame, with the latest value. */
  queueWeight(w_c) {
    this.pendingWeight = w_c;
    this.wcOut.textContent = fixed(w_c, 2);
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
    const { min, max } = this.schema.seed;
    if (!Number.isInteger(seed) || seed < min || seed > max) {
      this.seedNote.hidden = false;
      this.seedNote.textContent = `Seed "${raw}" is not a whole number from ${min} to ${max}; kept ${this.settings.seed}.`;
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
    const next = settingsOf(values);
    const s = this.settings;
    const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
    const others = (x) => ({ ...x, w_c: null });
    if (!same(next, s)) {
      this.settings = next;
      this.restart(same(others(next), others(s)));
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
    this.wcOut.textContent = fixed(w_c, 2);
    this.seedField.value = seed;
    this.stopLine.hidden = true;
    for (const [name, input] of Object.entries(this.robustness.inputs)) {
      const v = this.values[name];
      if (input.type === 'checkbox') input.checked = v;
      else {
        input.value = v;
        const out = this.robustness.outputs[name];
        if (out) out.textContent = controls.robustnessValueText(name, v, this.run.resolution);
      }
    }
    const slam = this.values.localization === 'slam';
    this.robustness.inputs['w-g'].disabled = !slam;
    this.candidateBody.closest('table').classList.toggle('with-graph', slam);
    this.slamShownAt = -Infinity;
    this.robustness.listedBody.replaceChildren();
  }

  hoverAt(event) {
    const rect = this.canvas.getBoundingClientRect();
    const x = ((event.clientX - rect.left) / rect.width) * this.run.width;
    const y = ((event.clientY - rect.top) / rect.height) * this.run.height;
    const best = paint.candidateAt(this.decisionNow?.candidates ?? [], x, y);
    this.setHighlight(best);
    this.setListedHighlight(best === null ? paint.candidateAt(this.listed, x, y) : null);
  }

  /** A blacklisted target under the pointer or focus: its cross lights up, its reason shows. */
  setListedHighlight(k) {
    if (k === this.listedHighlight) return;
    this.listedHighlight = k;
    for (const row of this.robustness.listedBody.children) row.classList.toggle('highlight', Number(row.dataset.k) === k);
    const l = k === null ? null : this.listed[k];
    if (l) {
      this.tooltip.hidden = false;
      this.tooltip.textContent = paint.listedText(l, this.blacklistRule);
      this.placeTooltip(l.target);
    } else if (this.highlight === null) this.tooltip.hidden = true;
    this.draw();
  }

  /** Hover on the map and focus in the table share one highlight and one tooltip. */
  setHighlight(k) {
    if (k === this.highlight) return;
    this.highlight = k;
    for (const row of this.candidateBody.rows) row.classList.toggle('highlight', Number(row.dataset.k) === k);
    const c = k === null ? null : this.decisionNow?.candidates[k];
    this.tooltip.hidden = !c;
    if (c) {
      this.tooltip.textContent = paint.tooltipText(c, k);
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

  fillCandidateTable(decision) {
    const rows = paint.candidateRows(h, decision?.candidates ?? [], this.settings.policy, (k) => this.setHighlight(k));
    this.candidateBody.replaceChildren(...rows);
  }

  updateReadouts() {
    const last = this.trace[this.trace.length - 1];
    if (!last) return;
    const text = paint.readoutTexts(last, this.run.initialEntropyBits());
    for (const [key, out] of Object.entries(this.readout)) out.textContent = text[key];
    this.readout.distance.dataset.value = last.distance_m;
    this.readout.steps.dataset.value = last.step;
    // The SLAM readouts factor the graph: every few steps, and at the end, is enough.
    if (last.step - this.slamShownAt >= 5 || this.run.isDone()) {
      this.slamShownAt = last.step;
      const readouts = this.run.slamReadouts();
      const texts = paint.slamReadoutTexts(readouts);
      for (const [key, out] of Object.entries(this.slamReadout)) out.textContent = texts[key];
      if (readouts) this.slamReadout.trajectory.dataset.value = readouts.trajectory_error_m;
    }
  }

  showStop(summary) {
    const reason = summary.stop_reason;
    this.stopLine.hidden = false;
    this.stopLine.textContent = `Stopped: ${paint.stopText(summary, this.stopReasons)}.`;
    this.stopLine.dataset.reason = reason;
    this.announce(this.stopLine.textContent, true);
  }

  draw() {
    if (!this.run) return;
    paint.shadeBelief(this.logOdds(), this.image.data, this.theme, this.shown);
    this.cellContext.putImageData(this.image, 0, 0);
    const candidates = this.decisionNow?.candidates ?? [];
    paint.drawMap(this.canvas.getContext('2d'), {
      cells: this.cellCanvas, width: this.run.width,
      regionCells: this.regionCells ?? [], regionIds: this.regionIds ?? [],
      path: this.run.path(), robot: this.run.robotCell(), heading: this.run.pose().heading,
      candidates, highlight: this.highlight,
      blacklisted: this.listed, listedHighlight: this.listedHighlight,
    }, this.theme);
    if (this.settings.options.localization === 'slam') {
      paint.drawGraph(this.canvas.getContext('2d'), this.run.graph(), this.run.resolution, this.theme);
    }
    paint.drawSparkline(this.spark.getContext('2d'), this.trace, this.theme);
  }

  /** The SLAM readouts now (`null` with ideal localization): see ExplorationRun.slamReadouts. */
  slamReadouts() {
    return this.run?.slamReadouts() ?? null;
  }

  /** The current decision: `{ candidates, chosen, target, best_rate, stop, close_loop, number }`. */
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

/** A run's settings from parsed attribute values: what ExplorationRun is built from. */
function settingsOf(values) {
  return { seed: values.seed, policy: values.policy, w_c: values['w-c'], options: robustnessOf(values) };
}

customElements.define('frontier-chaser', FrontierChaser);
