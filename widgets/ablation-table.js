// <ablation-table for="chaser">: the chapter's "Putting it together" table, live. The
// three policies over seeds 1–10 at the w_C and robustness settings (windows, inflation,
// blacklist, d_min, hysteresis, splitting) of the element named by `for` (normally the
// <frontier-chaser>), recomputed in Web Workers (each policy's seeds shared among them,
// see worker-pool.js) while that element's settings move: each batch starts from the
// newest settings and is shown when it lands, so a drag is followed table by table. The
// numbers come from ch24_explore::ablation, the same code that prints the native
// `autonomous_explore` table.
import { ChapterWidget, h } from './base.js';
import { runInPool, poolSize } from './worker-pool.js';
import { ATTRIBUTES, ROBUSTNESS_NAMES, parseAttributes, robustnessOf } from './attributes.js';

const FOLLOWED = ['w-c', ...ROBUSTNESS_NAMES];

/** Seeds `1..n` as `parts` runs of consecutive seeds, as even as they go: `[first, last]` each. */
function seedShares(n, parts) {
  const k = Math.min(n, parts);
  return Array.from({ length: k }, (_, i) => [Math.floor((i * n) / k) + 1, Math.floor(((i + 1) * n) / k)]);
}

/** The settings that differ from the chapter's run, for the caption. */
function settingsText(o, defaults) {
  const parts = [];
  if (o.windows !== defaults.windows) parts.push(o.windows ? 'with windows' : 'without windows');
  if (o.inflation !== defaults.inflation) parts.push(`inflation ${o.inflation}`);
  if (o.blacklist !== defaults.blacklist) parts.push(o.blacklist ? 'blacklist on' : 'blacklist off');
  if (o.d_min_m !== defaults.d_min_m) parts.push(`d_min ${o.d_min_m} m`);
  if (o.hysteresis_bits !== defaults.hysteresis_bits) parts.push(`hysteresis ${o.hysteresis_bits} bits`);
  if (o.split_cells !== defaults.split_cells) parts.push(`regions split over ${o.split_cells} cells`);
  if (o.localization === 'slam') parts.push(`SLAM with odometry drift, w_G = ${o.w_g} for utility`);
  return parts.join(', ');
}

const w = (sub) => [h('var', {}, 'w'), h('sub', {}, sub)];
const detail = (...parts) => h('span', { class: 'long' }, ...parts);
const LABELS = {
  lawnmower: () => ['lawnmower', detail(' (scripted sweep)')],
  nearest: () => ['nearest', detail(' frontier (', ...w('I'), ' = 0)')],
  utility: (w_c) => ['utility', detail(' (', ...w('I'), ' = 1, ', ...w('C'), ` = ${w_c})`)],
};

/** A number and its unit; the unit moves to the heading on phone widths (ablation-table.css). */
const withUnit = (text, unit) => [text, h('span', { class: 'unit' }, unit)];
const metres = (m) => (m == null ? ['—'] : withUnit(m.toFixed(1), ' m'));

/** The table's cells for one row, in the chapter's column order. */
function rowCells(row) {
  return [
    [`${row.reached} / ${row.runs}`],
    metres(row.median_distance_to_target_m),
    metres(row.mean_total_distance_m),
    withUnit(String(Math.round(row.mean_final_entropy_bits)), ' b'),
    withUnit((100 * row.mean_cells_resolved).toFixed(1), '%'),
    [row.mean_bits_per_metre.toFixed(1)],
  ];
}

export class AblationTable extends ChapterWidget {
  // `w-c` is used when there is no `for` element.
  static attributeSpecs = ATTRIBUTES['ablation-table'];
  static fallbackText = 'Every policy over ten seeded runs, recomputed for the current w_C.';

  static get observedAttributes() {
    return [...super.observedAttributes, 'for'];
  }

  setup(core, values) {
    this.shadowRoot.append(h('link', { rel: 'stylesheet', href: new URL('./ablation-table.css', import.meta.url).href }));
    this.policies = core.widgetLimits().chaser.policy.values; // the core's row order
    this.defaults = robustnessOf(Object.fromEntries(ROBUSTNESS_NAMES.map((n) => [n, this.schema[n].default])));
    this.pending = null; // the latest w_C asked for while a batch runs
    this.running = false;
    this.generation = 0;
    this.caption = h('caption', {});
    this.rows = h('tbody', {});
    // Not a live region: it changes at every step of a drag. `announce` speaks for the table
    // once it has caught up with the slider.
    this.status = h('p', { class: 'at-status' });
    this.sourceNote = h('p', { class: 'at-note' });
    // Each heading has a long form and a short one for phone widths (ablation-table.css picks).
    const hm = () => ['final ', h('var', {}, 'H'), '(', h('var', {}, 'm'), ')'];
    const head = [
      ['policy', 'policy'],
      ['runs reaching 4000 of 4800 bits', 'reach 4000 b'],
      ['median distance to 4000 bits', 'median m to 4000 b'],
      ['total distance', 'total m'],
      [hm(), [...hm(), ' b']],
      ['cells resolved', 'cells %'],
      ['bits per metre', 'b/m'],
    ].map(([long, short]) => [h('span', { class: 'long' }, long), h('span', { class: 'short', 'aria-hidden': 'true' }, short)]);
    this.tableEl = h('table', { class: 'at-table' }, this.caption,
      h('thead', {}, h('tr', {}, head.map((c) => h('th', { scope: 'col' }, c)))), this.rows);
    this.body.append(h('div', { class: 'at-scroll', tabindex: '0' }, this.tableEl), this.status, this.sourceNote);
    this.attributesChanged(values);
  }

  attributesChanged() {
    this.follow(this.getAttribute('for'));
    this.schedule();
  }

  // Moved in the page (disconnected, then connected again): follow the `for` element again
  // and catch up with its settings.
  connectedCallback() {
    super.connectedCallback();
    if (this.state === 'ready') this.attributesChanged();
  }

  disconnectedCallback() {
    super.disconnectedCallback();
    this.observer?.disconnect();
    clearTimeout(this.timer);
  }

  /** Watches the `w-c` of the element named by `for` (it may be defined or not). */
  follow(id) {
    this.observer?.disconnect();
    this.source = id ? document.getElementById(id) : null;
    if (!this.source) {
      this.sourceNote.textContent = id ? `No element with id "${id}" on the page; using the settings of this table.` : '';
      return;
    }
    this.sourceNote.textContent = '';
    this.observer = new MutationObserver(() => this.schedule());
    this.observer.observe(this.source, { attributes: true, attributeFilter: FOLLOWED });
  }

  /**
   * The w_C and robustness options to compute for, parsed like the chaser parses them
   * (clamp or default, with a note): the `for` element's, else this table's own.
   */
  currentSettings() {
    if (!this.source) return { w_c: this.values['w-c'], options: robustnessOf(this.values), notes: [] };
    const schema = Object.fromEntries(FOLLOWED.map((n) => [n, this.schema[n]]));
    const { values, notes, errors } = parseAttributes(schema, (n) => this.source.getAttribute(n));
    const where = ` (on #${this.source.id})`;
    return { w_c: values['w-c'], options: robustnessOf(values), notes: [...errors, ...notes].map((t) => t + where) };
  }

  /** Recompute for the settings as they are once this task ends (moves within it count once). */
  schedule() {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.request());
  }

  request() {
    const { w_c, options, notes } = this.currentSettings();
    this.sourceNote.textContent = notes.join(' ');
    this.pending = { w_c, options };
    this.setBusy(w_c);
    if (!this.running) this.drain();
  }

  /**
   * One batch at a time in the workers; settings asked for meanwhile replace any earlier
   * waiting ones. Every batch is shown when it lands (its caption names its w_C), so the
   * table follows a moving slider, and the next batch starts from the newest settings.
   */
  async drain() {
    this.running = true;
    while (this.pending !== null) {
      const { w_c, options } = this.pending;
      this.pending = null;
      const started = performance.now();
      this.dispatchEvent(new CustomEvent('computing', { detail: { w_c } }));
      try {
        // Each policy's seeds in one share per worker, so the workers finish together.
        const shares = seedShares(this.values.seeds, poolSize());
        const jobs = this.policies.flatMap((p) => shares.map(([first, last]) => runInPool('ablationRuns', p, w_c, first, last, options)));
        const parts = await Promise.all(jobs);
        // The core puts the shares back together into the rows.
        const table = { ...this.core.ablationTableOf(parts.flatMap((p) => p.result)), options };
        const workers = Math.min(poolSize(), jobs.length);
        this.show(table, Math.max(...parts.map((p) => p.ms)), performance.now() - started, workers);
        if (this.pending !== null) {
          // The slider moved on meanwhile: the table is following it, so what just landed
          // stays legible (not dimmed) while the next batch computes.
          this.classList.add('following');
          this.setBusy(this.pending.w_c);
        }
      } catch (err) {
        this.running = false;
        this.fail(err);
        return;
      }
    }
    this.running = false;
  }

  setBusy(w_c) {
    this.tableEl.setAttribute('aria-busy', 'true');
    this.classList.add('computing');
    this.status.textContent = `computing… (w_C = ${w_c})`; // plain text: it changes often
  }

  show(table, ms, wallMs, workers) {
    this.table = table;
    this.ms = ms;
    this.wallMs = wallMs;
    this.rows.replaceChildren(...table.rows.map((row) =>
      h('tr', { 'data-policy': row.policy },
        h('th', { scope: 'row' }, LABELS[row.policy](table.w_c)),
        rowCells(row).map((c) => h('td', {}, ...c)))));
    const settings = settingsText(table.options, this.defaults);
    this.caption.replaceChildren(`${table.runs.length / table.rows.length} seeds per policy at `,
      h('var', {}, 'w'), h('sub', {}, 'C'), ` = ${table.w_c}`, settings ? `, ${settings}` : '');
    this.tableEl.removeAttribute('aria-busy');
    this.classList.remove('computing', 'following');
    this.status.textContent = `${table.runs.length} runs computed in ${(wallMs / 1000).toFixed(2)} s `
      + `in ${workers} Web Worker${workers > 1 ? 's' : ''}`;
    // Announced once the table has caught up with the slider, not at every step of a drag.
    if (this.pending === null) this.announce(`Table updated for w_C = ${table.w_c}${settings ? `, ${settings}` : ''}.`, true);
    this.dispatchEvent(new CustomEvent('computed', { detail: { w_c: table.w_c, options: table.options, ms, wallMs, table } }));
  }

  /**
   * Resolves once the first table is shown (its Web Workers fill it after the start);
   * rejects if the table fails instead.
   */
  async whenSettled() {
    await this.whenReady();
    if (this.table || this.state === 'failed') return;
    await new Promise((resolve, reject) => {
      this.nextTable().then(resolve);
      this.addEventListener('failed', (e) => reject(new Error(e.detail)), { once: true });
    });
  }

  isSettled() {
    return this.state === 'failed' || (this.state === 'ready' && Boolean(this.table));
  }

  /**
   * Resolves the next table computed (JS API; also what the tests wait on), or with
   * `w_c`, the next one computed for that w_C, and with `options` (any subset of the
   * core's Robustness fields), for those settings: a table already on its way for
   * earlier settings may land first.
   */
  nextTable(w_c, options) {
    const same = (a, b) => Object.entries(b).every(([k, v]) => a[k] === v);
    return new Promise((resolve) => {
      const take = (e) => {
        if (w_c !== undefined && e.detail.w_c !== w_c) return;
        if (options !== undefined && !same(e.detail.options, options)) return;
        this.removeEventListener('computed', take);
        resolve(e.detail);
      };
      this.addEventListener('computed', take);
    });
  }
}

customElements.define('ablation-table', AblationTable);
