// <disambiguation-detour>: active Markov localization in a corridor whose doors repeat.
//
// The widget draws and forwards input; the core (DetourSession, detourTrials) scores the
// candidates, chooses, moves, senses and filters. What it shows:
//  * the corridor (doors, the alcove, the goal), the true robot, the MAP hypothesis and the
//    belief histogram, in the chapter's term colours (prior before a step, posterior after);
//  * per candidate motion: information I (bits), cost C (m) and utility U, to 3 decimals,
//    with the argmax marked. They move with the noise slider, so the flip point of
//    exercise 4 can be found by hand;
//  * a 200-trial batch of both policies, run in a Web Worker so that the page stays live.
import { ChapterWidget, h } from './base.js';
import { runInWorker } from './core.js';
import { clampNumber } from './attributes.js';

const SVG = 'http://www.w3.org/2000/svg';
const POLICIES = ['entropy_greedy', 'goal_greedy'];
const POLICY_LABEL = { entropy_greedy: 'entropy-greedy', goal_greedy: 'goal-greedy' };
const STEP_MS = 700; // one decision per 0.7 s when animated: slow enough to follow the belief
const STYLESHEET = new URL('./disambiguation-detour.css', import.meta.url).href;

/** An SVG element with presentation attributes. */
function s(tag, attrs = {}, ...children) {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'text') el.textContent = v;
    else el.setAttribute(k, String(v));
  }
  el.append(...children);
  return el;
}

/** Three decimals; a value that rounds to zero prints as 0.000, never -0.000. */
export function fixed3(x) {
  return (Math.abs(x) < 5e-4 ? 0 : x).toFixed(3);
}

function prettyName(name) {
  return name.replace(/_/g, ' ').replace(/ (\d)$/, ' ×$1');
}

function signedMetres(x) {
  return `${x > 0 ? '+' : x < 0 ? '−' : '±'}${Math.abs(x).toFixed(2)} m`;
}

/** Runs of equal features along the corridor: [{ feature, from, to }] in cells, `to` exclusive. */
function featureRuns(features) {
  const runs = [];
  features.forEach((f, i) => {
    const last = runs[runs.length - 1];
    if (last && last.feature === f) last.to = i + 1;
    else runs.push({ feature: f, from: i, to: i + 1 });
  });
  return runs;
}

export class DisambiguationDetour extends ChapterWidget {
  static schema = {
    noise: { type: 'number', min: 0, max: 0.5, default: 0.1 },
    policy: { type: 'enum', values: POLICIES, default: 'entropy_greedy' },
    seed: { type: 'int', min: 0, max: 2 ** 53 - 1, default: 24 },
    trials: { type: 'int', min: 1, max: 1000, default: 200 },
  };
  static permalink = ['noise', 'policy', 'seed'];
  static fallbackText =
    'A robot in a corridor with a door every 2.5 m does not know which of two doors it faces. ' +
    'Moves by whole door spacings are worth 0 bits; only the alcove behind it tells the places apart.';

  setup(core, values) {
    this.shadowRoot.append(h('link', { rel: 'stylesheet', href: STYLESHEET }));
    this.flipNoise = core.detourFlipNoise();
    this.width = 800;
    this.buildControls(values);
    this.figure = s('svg', { class: 'corridor', role: 'img' });
    this.readouts = this.buildReadouts();
    this.table = this.buildCandidateTable();
    this.trialPanel = this.buildTrialPanel(values);
    this.body.append(
      this.figure,
      this.buildLegend(),
      this.readouts.root,
      this.controls,
      this.table.root,
      this.trialPanel.root,
    );
    this.resizer = new ResizeObserver(([entry]) => this.resized(entry.contentRect.width));
    this.resizer.observe(this.body);
    this.reset();
  }

  // ---- controls -------------------------------------------------------------------------

  buildControls({ noise, policy, seed }) {
    this.noiseInput = h('input', {
      type: 'range', min: 0, max: 0.5, step: 0.005, value: noise, name: 'noise',
      'aria-describedby': 'noise-readout',
      oninput: () => this.noiseMoved(false),
      onchange: () => this.noiseMoved(true),
    });
    this.noiseOut = h('output', { id: 'noise-readout', class: 'noise-value', text: noise.toFixed(3) });
    this.policySelect = h(
      'select',
      { name: 'policy', onchange: () => this.policyChosen() },
      POLICIES.map((p) => h('option', { value: p, text: POLICY_LABEL[p], selected: p === policy })),
    );
    this.seedInput = h('input', {
      type: 'number', min: 0, step: 1, value: seed, name: 'seed', inputmode: 'numeric',
      onchange: () => this.seedChosen(),
    });
    this.stepButton = h('button', { type: 'button', text: 'Step', onclick: () => this.stepOnce() });
    this.runButton = h('button', { type: 'button', text: 'Run', onclick: () => this.run() });
    this.resetButton = h('button', { type: 'button', text: 'Reset', onclick: () => this.reset() });
    this.controls = h(
      'div',
      { class: 'controls' },
      h('label', {}, 'detector noise ', this.noiseInput, this.noiseOut),
      h('label', {}, 'policy ', this.policySelect),
      h('label', {}, 'seed ', this.seedInput),
      h('span', { class: 'buttons' }, this.stepButton, this.runButton, this.resetButton, this.copyLinkButton()),
    );
  }

  buildReadouts() {
    const out = (name) => h('output', { 'data-readout': name });
    const r = { entropy: out('entropy'), steps: out('steps'), reading: out('reading'), outcome: out('outcome') };
    r.root = h(
      'div',
      { class: 'readouts' },
      h('span', {}, 'H(bel) = ', r.entropy, ' bits'),
      h('span', {}, 'decisions: ', r.steps),
      h('span', {}, 'last reading: ', r.reading),
      h('span', { class: 'outcome' }, r.outcome),
    );
    return r;
  }

  buildLegend() {
    const item = (cls, text) => h('span', { class: `key ${cls}` }, h('i', { 'aria-hidden': 'true' }), text);
    return h(
      'p',
      { class: 'legend' },
      item('truth', 'true position'),
      item('door', 'door'),
      item('map', 'MAP hypothesis'),
      item('prior', 'belief before the first step (prior)'),
      item('posterior', 'belief after correction (posterior)'),
    );
  }

  buildCandidateTable() {
    const caption = h('caption', {});
    const body = h('tbody', {});
    const head = h(
      'thead',
      {},
      h(
        'tr',
        {},
        ...['candidate', 'move', 'information I (bits)', 'cost C (m)', 'utility U'].map((t) =>
          h('th', { scope: 'col', text: t }),
        ),
      ),
    );
    const root = h('table', { class: 'candidates' }, caption, head, body);
    return { root, caption, body };
  }

  buildTrialPanel({ trials }) {
    const button = h('button', { type: 'button', class: 'trials-button', onclick: () => this.trialsClicked() });
    const status = h('output', { class: 'trials-status', 'data-readout': 'trials' });
    const results = h('tbody', {});
    const table = h(
      'table',
      { class: 'trials', hidden: true },
      h(
        'thead',
        {},
        h('tr', {}, ...['policy', 'success', 'decisions', 'digest'].map((t) => h('th', { scope: 'col', text: t }))),
      ),
      results,
    );
    const root = h('div', { class: 'trial-panel' }, h('p', {}, button, ' ', status), table);
    const panel = { root, button, status, table, results };
    this.setTrialsLabel(panel, trials);
    return panel;
  }

  setTrialsLabel(panel, n) {
    panel.button.textContent = `Run ${n} trial${n === 1 ? '' : 's'}`;
  }

  // ---- input ----------------------------------------------------------------------------

  noiseMoved(committed) {
    const noise = clampNumber(this.noiseInput.value, 0, 0.5, this.values.noise);
    this.guard(() => this.session.setNoise(noise));
    this.noiseOut.textContent = noise.toFixed(3);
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

  seedChosen() {
    const seed = clampNumber(this.seedInput.value, 0, 2 ** 53 - 1, this.values.seed);
    this.seedInput.value = Math.round(seed);
    this.remember('seed', Math.round(seed));
    this.reset();
  }

  attributesChanged(values) {
    this.noiseInput.value = values.noise;
    this.noiseOut.textContent = values.noise.toFixed(3);
    this.policySelect.value = values.policy;
    this.seedInput.value = values.seed;
    this.setTrialsLabel(this.trialPanel, values.trials);
    if (values.seed !== this.sessionSeed) this.reset();
    else {
      this.session.setNoise(values.noise);
      this.session.setPolicy(values.policy);
      this.renderCandidates();
    }
  }

  // ---- the episode ----------------------------------------------------------------------

  reset() {
    this.guard(() => {
      this.playing = false;
      this.session?.free();
      const { noise, policy, seed } = this.values;
      this.session = new this.core.DetourSession(noise, seed, policy);
      this.sessionSeed = seed;
      this.corridor = this.session.corridor();
      this.lastRecord = null;
      this.render();
    });
  }

  /** One decision by the core; returns the step record, or undefined when the episode is over. */
  stepOnce() {
    return this.guard(() => {
      const record = this.session.step();
      if (record === undefined) return undefined;
      this.lastRecord = record;
      this.render();
      this.dispatchEvent(new CustomEvent('step', { detail: record }));
      if (this.session.done) this.finished();
      else this.announce(`Step ${record.step}: ${prettyName(record.candidate)}; H(bel) ${record.entropy_bits.toFixed(3)} bits.`);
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
    this.announce(this.outcomeText(outcome), true);
  }

  /** The core's outcome plus the distance to the goal that the readout prints. */
  outcome() {
    const o = this.session.outcome();
    return { ...o, distance_to_goal_m: Math.abs(o.true_position_m - this.corridor.layout.goal_m) };
  }

  outcomeText(o) {
    const verdict = o.success ? 'success' : 'failure';
    const where = o.arrived ? 'believes it is at the goal' : 'stopped by the step cap';
    return `${verdict}: ${where}; truly ${o.distance_to_goal_m.toFixed(2)} m from the goal after ${o.steps} decisions.`;
  }

  // ---- drawing --------------------------------------------------------------------------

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
    r.entropy.textContent = this.session.entropyBits.toFixed(3);
    r.steps.textContent = String(this.session.steps);
    r.reading.textContent = this.lastRecord ? this.lastRecord.reading : '—';
    const done = this.session.done;
    r.outcome.textContent = done ? this.outcomeText(this.outcome()) : '';
    r.outcome.className = done ? (this.outcome().success ? 'success' : 'failure') : '';
    this.stepButton.disabled = done;
    this.runButton.disabled = done;
  }

  /** The corridor strip above the belief histogram, sharing one metre axis. */
  drawFigure() {
    const c = this.corridor;
    const W = this.width;
    const narrow = W < 560;
    const left = 34;
    const right = 14;
    const len = c.layout.length_m;
    const x = (m) => left + ((W - left - right) * m) / len;
    const cellW = x(c.layout.cell_m) - x(0);
    const top = 26; // corridor's upper wall
    const floor = 44; // corridor's height
    const histTop = top + floor + 54; // room for the alcove and hypothesis labels
    const histH = 90;
    const H = histTop + histH + 28;
    this.figure.setAttribute('viewBox', `0 0 ${W} ${H}`);

    const layer = [];
    let alcove = null;
    // Floor and walls; doors are openings in the upper wall, the alcove a recess in the lower.
    layer.push(s('rect', { class: 'floor', x: x(0), y: top, width: x(len) - x(0), height: floor }));
    for (const run of featureRuns(c.features)) {
      const x0 = x(run.from * c.layout.cell_m - c.layout.cell_m / 2);
      const x1 = x(run.to * c.layout.cell_m - c.layout.cell_m / 2);
      if (run.feature === 'door') layer.push(s('rect', { class: 'door', x: x0, y: top - 8, width: x1 - x0, height: 8 }));
      if (run.feature === 'alcove') alcove = [x0, x1];
    }
    layer.push(s('line', { class: 'wall', x1: x(0), x2: x(len), y1: top, y2: top }));
    layer.push(s('line', { class: 'wall', x1: x(0), x2: x(len), y1: top + floor, y2: top + floor }));
    if (alcove) {
      // A recess in the lower wall: floor colour over the wall, walled on three sides.
      const [x0, x1] = alcove;
      const b = top + floor;
      layer.push(s('rect', { class: 'floor', x: x0, y: b - 2, width: x1 - x0, height: 14 }));
      layer.push(s('path', { class: 'alcove', d: `M${x0} ${b} V${b + 12} H${x1} V${b}` }));
      layer.push(s('text', { class: 'label', x: (x0 + x1) / 2, y: b + 26, 'text-anchor': 'middle', text: 'alcove' }));
    }

    // Goal: a flag; start hypotheses: ticks under the floor.
    const gx = x(c.layout.goal_m);
    layer.push(s('line', { class: 'goal', x1: gx, x2: gx, y1: top - 16, y2: top + floor + 12 }));
    layer.push(s('text', { class: 'label', x: gx + 4, y: top - 12, text: 'goal' }));
    c.layout.start_hypotheses_m.forEach((m, i) => {
      layer.push(s('text', { class: 'label muted', x: x(m), y: top + floor + 26, 'text-anchor': 'middle', text: `H${i + 1}` }));
    });

    // MAP hypothesis (outlined diamond) and the true robot (filled disc).
    const my = top + floor / 2;
    const mx = x(this.session.mapPositionM);
    layer.push(s('path', { class: 'map-marker', d: `M${mx} ${my - 13} l9 13 l-9 13 l-9 -13 z` }));
    const tx = x(this.session.truePositionM);
    layer.push(s('circle', { class: 'truth-marker', cx: tx, cy: my, r: 6 }));

    // Belief histogram: one bar per cell on a fixed 0–1 axis, so a collapse reads as height.
    const belief = this.session.belief();
    const phase = this.lastRecord ? 'posterior' : 'prior';
    const y = (p) => histTop + histH * (1 - p);
    layer.push(s('line', { class: 'axis', x1: x(0), x2: x(len), y1: y(0), y2: y(0) }));
    layer.push(s('text', { class: 'label muted', x: left - 6, y: y(1) + 4, 'text-anchor': 'end', text: '1' }));
    layer.push(s('text', { class: 'label muted', x: left - 6, y: y(0) + 4, 'text-anchor': 'end', text: '0' }));
    layer.push(s('text', { class: 'label muted', x: x(0) + 4, y: histTop - 8, text: `bel(x), ${phase}` }));
    const bars = s('g', { class: `belief ${phase}` });
    belief.forEach((p, i) => {
      if (p < 1e-4) return;
      const bx = x(i * c.layout.cell_m) - cellW / 2;
      bars.append(s('rect', { x: bx + 0.5, y: y(p), width: Math.max(1, cellW - 1), height: histH * p }));
    });
    layer.push(bars);
    // The MAP guide starts below the feature labels so that it never strikes through them.
    layer.push(s('line', { class: 'map-line', x1: mx, x2: mx, y1: top + floor + 32, y2: y(0) }));

    // Metre axis, every door spacing (every two on a narrow screen).
    const tick = c.layout.door_spacing_m * (narrow ? 2 : 1);
    for (let m = 0; m <= len + 1e-9; m += tick) {
      layer.push(s('line', { class: 'axis', x1: x(m), x2: x(m), y1: y(0), y2: y(0) + 4 }));
      const last = m + tick > len + 1e-9;
      const text = last ? `${m} m` : `${m}`;
      layer.push(s('text', { class: 'label muted', x: x(m), y: y(0) + 17, 'text-anchor': last ? 'end' : 'middle', text }));
    }
    this.figure.replaceChildren(s('title', { text: this.figureSummary() }), ...layer);
  }

  figureSummary() {
    const m = this.session.mapPositionM.toFixed(2);
    return `Robot at ${this.session.truePositionM.toFixed(2)} m; MAP hypothesis ${m} m; H(bel) ${this.session.entropyBits.toFixed(3)} bits.`;
  }

  /** The candidate rows: bars for I, C and U, numbers to 3 decimals, the argmax marked. */
  renderCandidates() {
    if (!this.session) return;
    const list = this.session.candidates();
    const argmax = this.session.argmaxIndex();
    const choice = this.session.choiceIndex();
    const infoMax = Math.max(1, ...list.map((c) => c.info_bits));
    const costMax = Math.max(1, ...list.map((c) => c.cost_m));
    const uLo = Math.min(-20, ...list.map((c) => c.utility));
    const uHi = Math.max(10, ...list.map((c) => c.utility));
    this.table.caption.textContent =
      `Candidate motions at noise ${this.session.noise.toFixed(3)}; U = w_I·I − w_C·C − w_T·T, T the metres still owed to the goal` +
      (this.flipNoise !== undefined ? `; at the start the argmax flips to the direct route above noise ${this.flipNoise.toFixed(4)}` : '');
    this.table.body.replaceChildren(
      ...list.map((c, i) => this.candidateRow(c, i === argmax, i === choice, { infoMax, costMax, uLo, uHi })),
    );
    this.lastCandidates = list;
  }

  candidateRow(c, isArgmax, isChoice, scale) {
    const marks = [];
    if (isArgmax) marks.push(h('span', { class: 'badge argmax', text: 'argmax U' }));
    if (isChoice && !isArgmax) marks.push(h('span', { class: 'badge choice', text: `${POLICY_LABEL[this.session.policy]} picks` }));
    const row = h(
      'tr',
      { 'data-name': c.name, class: isArgmax ? 'is-argmax' : '', 'data-argmax': isArgmax ? 'true' : false },
      h('th', { scope: 'row' }, prettyName(c.name), ...marks),
      h('td', { class: 'move', text: signedMetres(c.displacement_m) }),
      this.barCell('info', c.info_bits, 0, c.info_bits / scale.infoMax, `net ${fixed3(c.net_bits)}`),
      this.barCell('cost', c.cost_m, 0, c.cost_m / scale.costMax),
      this.utilityCell(c.utility, scale),
    );
    return row;
  }

  /** A cell with a bar from `from` to `to` (fractions of the track) and the value printed. */
  barCell(metric, value, from, to, note) {
    const bar = h('span', { class: `bar ${metric}` });
    bar.style.left = `${100 * Math.min(from, to)}%`;
    bar.style.width = `${100 * Math.abs(to - from)}%`;
    return h(
      'td',
      { class: `metric ${metric}` },
      h('span', { class: 'track', 'aria-hidden': 'true' }, bar),
      h('span', { class: 'value', 'data-metric': metric, text: fixed3(value) }),
      note ? h('span', { class: 'note-value', text: note }) : null,
    );
  }

  utilityCell(u, { uLo, uHi }) {
    const f = (v) => (v - uLo) / (uHi - uLo);
    const cell = this.barCell('utility', u, f(0), f(u));
    const zero = h('span', { class: 'zero' });
    zero.style.left = `${100 * f(0)}%`;
    cell.querySelector('.track').append(zero);
    return cell;
  }

  announceCandidates() {
    const list = this.lastCandidates ?? [];
    const best = list[this.session.argmaxIndex()];
    const alcove = list.find((c) => c.name === 'alcove_detour');
    if (!best) return;
    const alcoveText = alcove ? `; the alcove detour is worth ${fixed3(alcove.info_bits)} bits` : '';
    this.announce(`Noise ${this.session.noise.toFixed(3)}: argmax ${prettyName(best.name)}${alcoveText}.`);
  }

  // ---- the trial batch ------------------------------------------------------------------

  async trialsClicked() {
    try {
      await this.runTrials(this.values.trials);
    } catch {
      // runTrials has already written the reason into the panel.
    }
  }

  /**
   * Both policies over `n` seeded trials at the current noise, from base seed = the widget's
   * seed (trial 0 is the episode on screen), in the shared worker. Resolves what the native
   * example prints with --json: { noise, base_seed, policies: [{ policy, trials, success_rate,
   * digest, … }] }.
   */
  async runTrials(n = this.values.trials) {
    // Awaited only when needed, so that the 'running…' state shows in the same task as the call.
    if (this.state !== 'ready') await this.whenReady();
    const p = this.trialPanel;
    const noise = this.values.noise;
    const baseSeed = this.values.seed;
    p.button.disabled = true;
    p.root.classList.add('running');
    const policies = [];
    let ms = 0;
    try {
      for (const [i, policy] of POLICIES.entries()) {
        p.status.textContent = `running… ${POLICY_LABEL[policy]} (${i + 1} of ${POLICIES.length})`;
        const job = await runInWorker('detourTrials', noise, n, policy, baseSeed);
        policies.push(job.result);
        ms += job.ms;
      }
    } catch (err) {
      p.status.textContent = `The trial batch failed: ${err.message}`;
      throw err;
    } finally {
      p.button.disabled = false;
      p.root.classList.remove('running');
    }
    const summary = { noise, base_seed: baseSeed, policies };
    this.showTrials(summary, ms);
    return summary;
  }

  showTrials(summary, ms) {
    const p = this.trialPanel;
    const pct = (r) => `${(100 * r).toFixed(1)} %`;
    p.results.replaceChildren(
      ...summary.policies.map((t) =>
        h(
          'tr',
          { 'data-policy': t.policy },
          h('th', { scope: 'row', text: POLICY_LABEL[t.policy] }),
          h('td', { 'data-field': 'success', text: pct(t.success_rate) }),
          h('td', { text: t.mean_steps.toFixed(2) }),
          h('td', { class: 'digest', 'data-field': 'digest', text: t.digest }),
        ),
      ),
    );
    p.table.hidden = false;
    const [a, b] = summary.policies;
    const text = `${a.trials} trials at noise ${summary.noise.toFixed(3)} from seed ${summary.base_seed}: ` +
      `${POLICY_LABEL[a.policy]} ${pct(a.success_rate)}, ${POLICY_LABEL[b.policy]} ${pct(b.success_rate)}`;
    p.status.textContent = `${text} (${Math.round(ms)} ms in a worker).`;
    this.announce(`${text}.`, true);
  }

  // ---- JS API ---------------------------------------------------------------------------

  /** The candidates scored at the current belief (plain objects from the core). */
  candidates() {
    return this.session ? this.session.candidates() : [];
  }
}

customElements.define('disambiguation-detour', DisambiguationDetour);
