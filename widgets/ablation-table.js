// <ablation-table for="chaser">: the chapter's "Putting it together" table, live. The
// three policies over seeds 1–10 at the w_C and the settings (windows, inflation, blacklist,
// d_min, hysteresis, splitting, localization and w_G, the sensor) of the element named by `for` (normally the
// <frontier-chaser>), recomputed in Web Workers (each policy's seeds shared among them,
// see worker-pool.js) while that element's settings move: each batch starts from the
// newest settings and is shown when it lands, so a drag is followed table by table. The
// numbers come from ch24_explore::ablation, the same code that prints the native
// `autonomous_explore` table.
import { ChapterWidget, asJson, h, svg } from './base.js';
import { runInPool, poolSize } from './worker-pool.js';
import { ATTRIBUTES, ROBUSTNESS_NAMES, parseAttributes, robustnessOf } from './attributes.js';
import * as paint from './render/ablation.js';

const FOLLOWED = ['w-c', ...ROBUSTNESS_NAMES];

/** Seeds `1..n` as `parts` runs of consecutive seeds, as even as they go: `[first, last]` each. */
function seedShares(n, parts) {
  const k = Math.min(n, parts);
  return Array.from({ length: k }, (_, i) => [Math.floor((i * n) / k) + 1, Math.floor(((i + 1) * n) / k)]);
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
    const view = paint.tableView(h);
    this.tableEl = view.table;
    this.caption = view.caption;
    this.rows = view.body;
    // Not a live region: it changes at every step of a drag. `announce` speaks for the table
    // once it has caught up with the slider.
    this.status = h('p', { class: 'at-status' });
    this.sourceNote = h('p', { class: 'at-note' });
    const save = this.saveButtons({
      csv: () => this.table && this.core.ablationCsv(this.table.runs),
      json: () => this.table && asJson({ w_c: this.table.w_c, seeds: this.table.seeds, rows: this.table.rows, runs: this.table.runs }),
      'figure.svg': () => this.figure.querySelector('svg'),
    }, 'table');
    this.figure = h('figure', { class: 'at-figure-wrap' });
    this.body.append(view.root, this.status, this.figure, save, this.sourceNote);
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
    this.rows.replaceChildren(...paint.tableRows(h, table));
    this.figure.replaceChildren(paint.bandFigure(svg, table),
      h('figcaption', { text: 'Cells resolved against metres driven: the median of each policy’s runs, and shaded, the middle half of them.' }));
    const settings = paint.settingsText(table.options, this.defaults);
    this.caption.replaceChildren(...paint.captionParts(h, table, settings));
    this.tableEl.removeAttribute('aria-busy');
    this.classList.remove('computing', 'following');
    this.status.textContent = paint.statusText(table.runs.length, wallMs, workers);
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
