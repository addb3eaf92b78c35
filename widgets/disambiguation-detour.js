// <disambiguation-detour>: active Markov localization in a corridor whose doors repeat.
//
// The widget draws and forwards input; the core (DetourSession, detourTrials) scores the
// candidates, chooses, moves, senses and filters. What it shows:
//  * the corridor (doors, the alcove, the goal), the true robot, the MAP hypothesis and the
//    belief histogram, in the chapter's term colours (prior before a step, posterior after);
//  * per candidate motion: information I (bits), cost C (m) and utility U, to 3 decimals,
//    with the argmax marked. They move with the noise slider, so the flip point of
//    exercise 4 can be found by hand;
//  * with the lookahead policy (POMCP, exercise 7), the search's root values beside the depth-1
//    bars and the time a decision takes; a layout choice between the chapter's corridor and the
//    two-away one, where every first move is worth 0 bits;
//  * a batch of seeded trials of every policy, run in a Web Worker so that the page stays live.
import { ChapterWidget, asJson, h, onResize, svg } from './base.js';
import { runInPool } from './worker-pool.js';
import { ATTRIBUTES, clampNumber } from './attributes.js';
import * as paint from './render/detour.js';
import { bits, fixed, milliseconds } from './format.js';

const STEP_MS = 700; // one decision per 0.7 s when animated: slow enough to follow the belief
const STYLESHEET = new URL('./disambiguation-detour.css', import.meta.url).href;

export class DisambiguationDetour extends ChapterWidget {
  static attributeSpecs = ATTRIBUTES['disambiguation-detour'];
  static permalink = ['noise', 'policy', 'layout', 'seed'];
  static fallbackText =
    'A robot in a corridor with a door every 2.5\u00a0m does not know which of two doors it faces. ' +
    'Moves by whole door spacings are worth 0\u00a0bits; only the alcove behind it tells the places apart.';

  setup(core, values) {
    this.shadowRoot.append(h('link', { rel: 'stylesheet', href: STYLESHEET }));
    this.flipNoise = core.detourFlipNoise();
    this.width = 800;
    this.buildControls(values);
    this.figure = svg('svg', { class: 'corridor', role: 'img' });
    const view = paint.detourView(h);
    this.readouts = view.readouts;
    this.table = view.table;
    this.trialPanel = this.buildTrialPanel(view.trials, values);
    this.body.append(this.figure, view.legend, this.readouts.root, this.controls, this.table.root, this.trialPanel.root);
    this.resizer = onResize(this.body, (width) => this.resized(width));
    this.reset();
  }

  buildControls({ noise, policy, layout, seed }) {
    const range = this.schema.noise;
    this.noiseInput = h('input', {
      type: 'range', min: range.min, max: range.max, step: range.step, value: noise, name: 'noise',
      'aria-describedby': 'noise-readout',
      oninput: () => this.noiseMoved(false),
      onchange: () => this.noiseMoved(true),
    });
    this.noiseOut = h('output', { id: 'noise-readout', class: 'noise-value', text: fixed(noise, 3) });
    this.policySelect = h('select', { name: 'policy', onchange: () => this.policyChosen() },
      this.schema.policy.values.map((p) => h('option', { value: p, text: paint.policyLabel(p), selected: p === policy })));
    this.layoutSelect = h('select', { name: 'layout', onchange: () => this.layoutChosen() },
      this.schema.layout.values.map((l) => h('option', { value: l, text: paint.layoutLabel(l), selected: l === layout })));
    this.seedInput = h('input', {
      type: 'number', min: 0, step: 1, value: seed, name: 'seed', inputmode: 'numeric',
      onchange: () => this.seedChosen(),
    });
    this.stepButton = h('button', { type: 'button', text: 'Step', onclick: () => this.stepOnce() });
    this.runButton = h('button', { type: 'button', text: 'Run', onclick: () => this.run() });
    this.resetButton = h('button', { type: 'button', text: 'Reset', onclick: () => this.reset() });
    this.controls = h('div', { class: 'controls' },
      h('label', {}, 'detector noise ', this.noiseInput, this.noiseOut),
      h('label', {}, 'policy ', this.policySelect),
      h('label', {}, 'corridor ', this.layoutSelect),
      h('label', {}, 'seed ', this.seedInput),
      h('span', { class: 'buttons' }, this.stepButton, this.runButton, this.resetButton, this.copyLinkButton()),
      this.saveButtons({ svg: () => this.figure }, 'corridor'));
  }

  buildTrialPanel({ table, results }, { trials }) {
    const button = h('button', { type: 'button', class: 'trials-button', onclick: () => this.trialsClicked() });
    const status = h('output', { class: 'trials-status', 'data-readout': 'trials' });
    // The saved batches leave out this browser's timings: the same bytes as native.
    const batches = () => this.trials && this.trials.policies.map(({ ms_per_decision, ...b }) => b);
    const save = this.saveButtons({
      csv: () => this.trials && this.core.detourTrialsCsv(batches(), this.trials.base_seed, this.trials.layout),
      json: () => this.trials && asJson({ ...this.trials, policies: batches() }),
    }, 'trials');
    const root = h('div', { class: 'trial-panel' }, h('p', {}, button, ' ', status), table, save);
    const panel = { root, button, status, table, results };
    this.setTrialsLabel(panel, trials);
    return panel;
  }

  setTrialsLabel(panel, n) {
    panel.button.textContent = `Run ${n} trial${n === 1 ? '' : 's'}`;
  }

  noiseMoved(committed) {
    const { min, max } = this.schema.noise;
    const noise = clampNumber(this.noiseInput.value, min, max, this.values.noise);
    this.guard(() => this.session.setNoise(noise));
    this.noiseOut.textContent = fixed(noise, 3);
    this.values.noise = noise;
    this.renderCandidates();
    // The link is written once the slider settles: history.replaceState is rate-limited.
    if (committed) {
      this.remember('noise', noise);
      this.announceCandidates();
    }
  }

  policyChosen() {
    const policy = this.policySelect.value;
    this.guard(() => this.session.setPolicy(policy));
    this.remember('policy', policy);
    this.renderCandidates();
  }

  layoutChosen() {
    this.remember('layout', this.layoutSelect.value);
    this.reset();
  }

  seedChosen() {
    const { min, max } = this.schema.seed;
    const seed = clampNumber(this.seedInput.value, min, max, this.values.seed);
    this.seedInput.value = Math.round(seed);
    this.remember('seed', Math.round(seed));
    this.reset();
  }

  attributesChanged(values) {
    this.noiseInput.value = values.noise;
    this.noiseOut.textContent = fixed(values.noise, 3);
    this.policySelect.value = values.policy;
    this.layoutSelect.value = values.layout;
    this.seedInput.value = values.seed;
    this.setTrialsLabel(this.trialPanel, values.trials);
    if (values.seed !== this.sessionSeed || values.layout !== this.session.layout) this.reset();
    else {
      this.session.setNoise(values.noise);
      this.session.setPolicy(values.policy);
      this.renderCandidates();
    }
  }

  reset() {
    this.guard(() => {
      this.playing = false;
      this.session?.free();
      const { noise, policy, layout, seed } = this.values;
      this.session = new this.core.DetourSession(noise, seed, policy, layout);
      this.decisionMs = null;
      this.sessionSeed = seed;
      this.corridor = this.session.corridor();
      this.lastRecord = null;
      this.render();
    });
  }

  /** One decision by the core; returns the step record, or undefined when the episode is over. */
  stepOnce() {
    return this.guard(() => {
      const t0 = performance.now();
      const record = this.session.step();
      if (record === undefined) return undefined;
      this.decisionMs = performance.now() - t0;
      this.lastRecord = record;
      this.render();
      this.dispatchEvent(new CustomEvent('step', { detail: record }));
      if (this.session.done) this.finished();
      else this.announce(`Step ${record.step}: ${paint.prettyName(record.candidate)}; H(bel) ${bits(record.entropy_bits, 3)}.`);
      return record;
    });
  }

  run() {
    if (this.session.done) return;
    if (this.reducedMotion) {
      while (this.state === 'ready' && this.stepOnce() !== undefined && !this.session.done);
      return;
    }
    this.sinceStep = STEP_MS; // the first step comes at once
    this.playing = true;
  }

  tick(dt) {
    this.sinceStep += dt;
    if (this.sinceStep < STEP_MS) return;
    this.sinceStep = 0;
    if (this.stepOnce() === undefined || this.session.done) this.playing = false;
  }

  finished() {
    this.playing = false;
    const outcome = this.outcome();
    this.dispatchEvent(new CustomEvent('done', { detail: outcome }));
    this.announce(paint.outcomeText(outcome), true);
  }

  /** The core's outcome plus the distance to the goal that the readout prints. */
  outcome() {
    const o = this.session.outcome();
    return { ...o, distance_to_goal_m: Math.abs(o.true_position_m - this.corridor.layout.goal_m) };
  }

  resized(width) {
    const w = Math.max(300, Math.round(width));
    if (Math.abs(w - this.width) < 2) return;
    this.width = w;
    this.drawFigure();
  }

  render() {
    this.drawFigure();
    this.renderReadouts();
    this.renderCandidates();
  }

  renderReadouts() {
    const r = this.readouts;
    r.entropy.textContent = fixed(this.session.entropyBits, 3);
    r.steps.textContent = String(this.session.steps);
    r.reading.textContent = this.lastRecord ? this.lastRecord.reading : '—';
    r.decisionMs.textContent = this.decisionMs == null ? '—' : milliseconds(this.decisionMs, 1);
    const done = this.session.done;
    r.outcome.textContent = done ? paint.outcomeText(this.outcome()) : '';
    r.outcome.className = done ? (this.outcome().success ? 'success' : 'failure') : '';
    this.stepButton.disabled = done;
    this.runButton.disabled = done;
  }

  drawFigure() {
    const { viewBox, children } = paint.corridorFigure(svg, {
      corridor: this.corridor, width: this.width,
      mapM: this.session.mapPositionM, trueM: this.session.truePositionM, entropyBits: this.session.entropyBits,
      belief: this.session.belief(), phase: this.lastRecord ? 'posterior' : 'prior',
    });
    this.figure.setAttribute('viewBox', viewBox);
    this.figure.replaceChildren(...children);
  }

  /** The candidate rows for the current belief and noise. */
  renderCandidates() {
    if (!this.session) return;
    const list = this.session.candidates();
    // The search the next lookahead step runs (same seed), timed; its choice is its command.
    let lookahead = null;
    let choice;
    if (this.session.policy === 'pomcp') {
      const t0 = performance.now();
      lookahead = this.session.lookahead();
      this.searchMs = performance.now() - t0;
      choice = list.findIndex((c) => c.name === lookahead.command);
    } else {
      choice = this.session.choiceIndex();
    }
    this.table.caption.textContent =
      `Candidate motions at noise ${fixed(this.session.noise, 3)}; U = w_I·I − w_C·C − w_T·T, T the metres still owed to the goal` +
      (this.flipNoise !== undefined ? `; at the start the argmax flips to the direct route above noise ${fixed(this.flipNoise, 4)}` : '');
    this.table.body.replaceChildren(
      ...paint.candidateRows(h, list, this.session.argmaxIndex(), choice, this.session.policy, lookahead),
    );
    if (lookahead) {
      this.table.caption.textContent +=
        `; lookahead: ${lookahead.simulations} simulations to depth ${lookahead.depth}, ${milliseconds(this.searchMs, 1)}`;
    }
    this.lastCandidates = list;
  }

  announceCandidates() {
    const list = this.lastCandidates ?? [];
    const best = list[this.session.argmaxIndex()];
    const alcove = list.find((c) => c.name === 'alcove_detour');
    if (!best) return;
    const alcoveText = alcove ? `; the alcove detour is worth ${paint.fixed3(alcove.info_bits)} bits` : '';
    this.announce(`Noise ${fixed(this.session.noise, 3)}: argmax ${paint.prettyName(best.name)}${alcoveText}.`);
  }

  async trialsClicked() {
    try {
      await this.runTrials(this.values.trials);
    } catch {
      // runTrials has already written the reason into the panel.
    }
  }

  /**
   * Every policy over `n` seeded trials at the current noise and layout, from base seed = the widget's
   * seed (trial 0 is the episode on screen), in the shared worker. Resolves what the native
   * example prints with --json --layout L --policy P for each P: { noise, base_seed, layout,
   * policies: [{ policy, trials, success_rate, mean_steps, digest, ms_per_decision }] }
   * (ms_per_decision: this browser's worker, wall clock).
   */
  async runTrials(n = this.values.trials) {
    // Awaited only when needed, so that the 'running…' state shows in the same task as the call.
    if (this.state !== 'ready') await this.whenReady();
    const p = this.trialPanel;
    const noise = this.values.noise;
    const baseSeed = this.values.seed;
    const layout = this.values.layout;
    p.button.disabled = true;
    p.root.classList.add('running');
    const policies = [];
    let elapsed = 0;
    try {
      const all = this.schema.policy.values;
      for (const [i, policy] of all.entries()) {
        p.status.textContent = `running… ${paint.policyLabel(policy)} (${i + 1} of ${all.length})`;
        const job = await runInPool('detourTrials', noise, n, policy, baseSeed, layout);
        const decisions = job.result.mean_steps * job.result.trials;
        policies.push({ ...job.result, ms_per_decision: job.ms / decisions });
        elapsed += job.ms;
      }
    } catch (err) {
      p.status.textContent = `The trial batch failed: ${err.message}`;
      throw err;
    } finally {
      p.button.disabled = false;
      p.root.classList.remove('running');
    }
    const summary = { noise, base_seed: baseSeed, layout, policies };
    this.showTrials(summary, elapsed);
    return summary;
  }

  showTrials(summary, elapsed) {
    this.trials = summary;
    const p = this.trialPanel;
    p.results.replaceChildren(...paint.trialRows(h, summary));
    p.table.hidden = false;
    const text = paint.trialsText(summary);
    p.status.textContent = `${text} (${milliseconds(elapsed)} in a worker).`;
    this.announce(`${text}.`, true);
  }

  /** The candidates scored at the current belief (plain objects from the core). */
  candidates() {
    return this.session ? this.session.candidates() : [];
  }
}

customElements.define('disambiguation-detour', DisambiguationDetour);
