// <stopping-curve>: "When to stop". One seeded run with the gain-per-cost floor off,
// drawn as information cleared against distance driven, and the decisions' best I/C
// under it. The reader picks ε; the widget marks where the floor would have sent the
// robot home and says what the rest of the run would have bought.
//
// The core (ch24_explore::stopping) does all the arithmetic: it returns the curve and
// the "bands" of ε that stop at the same point, so moving the slider only picks a band.
import { ChapterWidget, h, onResize, svg } from './base.js';
import { runInPool } from './worker-pool.js';
import { ATTRIBUTES } from './attributes.js';

/** The band whose range `above < ε ≤ up_to` holds ε (the core's bands cover every ε ≥ 0). */
function pickStop(bands, epsilon) {
  const band = bands.find(
    (b) => (b.above == null || epsilon > b.above) && (b.up_to == null || epsilon <= b.up_to),
  );
  return band ? band.stop : bands[bands.length - 1].stop;
}

const pct = (share) => `${Math.round(100 * share)} %`;
const metres = (m) => `${m < 10 ? m.toFixed(1) : Math.round(m)} m`;

/** The readout sentence, in the chapter's terms but our own words. */
function describeStop(stop, chart, epsilon) {
  const eps = `At ε = ${epsilon} b/m`;
  if (stop.reason !== 'gain_rate') {
    return `${eps} the floor never fires: the run drives all ${metres(chart.total_distance_m)} and ends `
      + `(${stop.reason.replace('_', ' ')}) with all ${Math.round(chart.full_cleared_bits)} bits it can clear.`;
  }
  return `${eps} the robot stops at ${metres(stop.distance_m)} holding ${pct(stop.share)} of the information; `
    + `the remaining ${metres(stop.remaining_m)} would buy ${pct(stop.remaining_share)}.`;
}

/** Round tick step (1, 2 or 5 × 10^k) giving about `count` ticks over `span`. */
function tickStep(span, count) {
  const raw = span / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((f) => f * mag).find((s) => s >= raw) ?? 10 * mag;
}

export class StoppingCurve extends ChapterWidget {
  static attributeSpecs = ATTRIBUTES['stopping-curve'];
  static permalink = ['seed', 'epsilon'];
  static fallbackText =
    'Bits cleared against metres driven for one seeded run, and where a gain-per-cost floor ε would stop it.';

  setup(core, values) {
    this.shadowRoot.append(h('link', { rel: 'stylesheet', href: new URL('./stopping.css', import.meta.url).href }));
    this.chart = null;
    this.request = 0;
    this.figure = svg('svg', { class: 'sc-chart', role: 'img', 'aria-labelledby': 'sc-title' });
    this.slider = h('input', {
      type: 'range', min: 0, max: this.schema.epsilon.max, step: this.schema.epsilon.step, id: 'sc-epsilon',
      'aria-describedby': 'sc-readout', oninput: () => this.onSlider(),
    });
    this.epsilonOut = h('output', { for: 'sc-epsilon', class: 'sc-eps-value' });
    this.readout = h('p', { class: 'sc-readout', id: 'sc-readout', 'aria-live': 'polite' });
    this.status = h('p', { class: 'sc-status' });
    this.body.append(
      h('div', { class: 'sc-plot' }, this.figure),
      h('div', { class: 'controls' },
        h('label', { for: 'sc-epsilon' }, 'floor ε', this.slider, h('span', {}, this.epsilonOut, ' b/m')),
        this.copyLinkButton()),
      this.readout,
      this.status,
    );
    // Redraw at the element's own width so that text keeps its size on a phone.
    this.resizer = onResize(this.body, () => this.draw());
    this.attributesChanged(values);
  }

  attributesChanged(values) {
    const key = `${values.seed}/${values.policy}/${values['w-c']}`;
    this.setEpsilon(values.epsilon);
    if (key !== this.runKey) {
      this.runKey = key;
      this.compute(values);
    }
  }

  /** Runs the full run in the worker (a few tens of ms) so the page never stalls. */
  async compute({ seed, policy, 'w-c': w_c }) {
    const request = ++this.request;
    this.status.textContent = 'computing…';
    this.classList.add('computing');
    try {
      const { result, ms } = await runInPool('stoppingCurve', seed, policy, w_c);
      if (request !== this.request) return; // a newer run superseded this one
      this.chart = result;
      this.status.textContent = `seed ${seed}, ${policy}, w_C = ${w_c}: ${metres(result.total_distance_m)} `
        + `and ${Math.round(result.full_cleared_bits)} bits with the floor off · computed in ${Math.round(ms)} ms`;
      this.classList.remove('computing');
      this.update();
    } catch (err) {
      if (request === this.request) this.fail(err);
    }
  }

  onSlider() {
    this.guard(() => {
      const eps = Number(this.slider.value);
      this.remember('epsilon', eps);
      this.setEpsilon(eps);
      this.announce(this.readout.textContent);
    });
  }

  setEpsilon(eps) {
    this.epsilon = eps;
    this.slider.value = String(eps);
    this.epsilonOut.textContent = eps.toFixed(1);
    this.update();
  }

  /** The stop for the current ε, or null before the curve arrives. */
  get stop() {
    return this.chart ? pickStop(this.chart.bands, this.epsilon) : null;
  }

  update() {
    if (!this.chart) return;
    const stop = this.stop;
    this.readout.textContent = describeStop(stop, this.chart, this.epsilon);
    this.draw();
    this.dispatchEvent(new CustomEvent('stop', { detail: { epsilon: this.epsilon, stop } }));
  }

  draw() {
    if (!this.chart) return;
    const width = Math.max(300, Math.min(960, Math.round(this.body.clientWidth || 640)));
    const height = width < 520 ? 300 : 340;
    const g = this.geometry(width, height);
    this.figure.setAttribute('viewBox', `0 0 ${width} ${height}`);
    this.figure.replaceChildren(
      svg('title', { id: 'sc-title' }, this.readout.textContent),
      ...this.axes(g),
      ...this.curve(g),
      ...this.rates(g),
      ...this.marker(g),
    );
  }

  /** Plot areas and scales: the curve on top, the decisions' best I/C below it. */
  geometry(width, height) {
    const left = 46, right = width - 14;
    const top = 22, bottom = height - 40;
    const split = top + Math.round((bottom - top) * 0.58);
    const rateTop = split + 34;
    // The distance axis ends on a round tick, so the last label sits at the edge.
    const step = tickStep(this.chart.total_distance_m || 1, width < 520 ? 4 : 8);
    // (A budget overshoot of a fraction of a cell does not earn a whole extra tick.)
    const maxX = Math.max(step, Math.ceil(this.chart.total_distance_m / step - 0.01) * step);
    // Rates crowd near zero; a square-root scale spreads the few b/m where floors bite.
    // The rate panel shows what the slider can reach.
    const rateMax = this.schema.epsilon.max;
    const rateY = (r) => bottom - Math.sqrt(Math.min(Math.max(r, 0), rateMax) / rateMax) * (bottom - rateTop);
    return {
      width, height, left, right, top, bottom, step, maxX,
      curveBottom: split, rateTop,
      x: (m) => left + (m / maxX) * (right - left),
      y: (share) => split - share * (split - top),
      yRate: rateY,
    };
  }

  axes(g) {
    const out = [];
    const { step } = g;
    for (let m = 0; m <= g.maxX + 1e-9; m += step) {
      out.push(
        svg('line', { class: 'sc-grid', x1: g.x(m), x2: g.x(m), y1: g.top, y2: g.curveBottom }),
        svg('line', { class: 'sc-grid', x1: g.x(m), x2: g.x(m), y1: g.rateTop, y2: g.bottom }),
        svg('text', { class: 'sc-tick', x: g.x(m), y: g.bottom + 15, 'text-anchor': 'middle' }, `${m}`),
      );
    }
    for (const share of [0, 0.25, 0.5, 0.75, 1]) {
      out.push(
        svg('line', { class: 'sc-grid', x1: g.left, x2: g.right, y1: g.y(share), y2: g.y(share) }),
        svg('text', { class: 'sc-tick', x: g.left - 5, y: g.y(share) + 4, 'text-anchor': 'end' }, `${share * 100}%`),
      );
    }
    for (const r of [0, 2, 5, 10, 20, this.schema.epsilon.max]) {
      out.push(svg('line', { class: 'sc-grid', x1: g.left, x2: g.right, y1: g.yRate(r), y2: g.yRate(r) }));
      out.push(svg('text', { class: 'sc-tick', x: g.left - 5, y: g.yRate(r) + 4, 'text-anchor': 'end' }, `${r}`));
    }
    out.push(
      svg('line', { class: 'sc-axis', x1: g.left, x2: g.right, y1: g.curveBottom, y2: g.curveBottom }),
      svg('line', { class: 'sc-axis', x1: g.left, x2: g.right, y1: g.bottom, y2: g.bottom }),
      svg('text', { class: 'sc-label', x: g.right, y: g.height - 6, 'text-anchor': 'end' }, 'distance driven (m)'),
      svg('text', { class: 'sc-label', x: g.left, y: g.top - 9 }, 'information cleared, share of the full run'),
      svg('text', { class: 'sc-label', x: g.left, y: g.rateTop - 9 }, 'best I/C at each decision, b/m (√ scale)'),
    );
    return out;
  }

  /** The curve, solid up to the stop and dashed beyond it: what the floor gives up. */
  curve(g) {
    const stop = this.stop;
    const path = (pts) => pts.map((p, i) => `${i ? 'L' : 'M'}${g.x(p.distance_m).toFixed(1)},${g.y(p.share).toFixed(1)}`).join('');
    const pts = this.chart.points;
    return [
      svg('path', { class: 'sc-curve-rest', d: path(pts.slice(stop.point)) }),
      svg('path', { class: 'sc-curve', d: path(pts.slice(0, stop.point + 1)) }),
    ];
  }

  /** Each decision's best rate; the floor fires at the first dot under the ε line. */
  rates(g) {
    const stop = this.stop;
    const dots = this.chart.decisions.map((d) => {
      const fired = d.point === stop.point && stop.reason === 'gain_rate';
      const cls = `sc-rate${fired ? ' sc-rate-fired' : ''}`;
      const x = g.x(d.distance_m), y = g.yRate(d.best_rate);
      const tip = svg('title', {}, `${d.distance_m.toFixed(1)} m: best I/C ${d.best_rate.toFixed(1)} b/m`);
      // Off the scale (above the slider's range): a triangle pointing up, not a clipped dot.
      return d.best_rate > this.schema.epsilon.max
        ? svg('path', { class: cls, d: `M${x - 4},${y + 3}L${x + 4},${y + 3}L${x},${y - 4}Z` }, tip)
        : svg('circle', { class: cls, cx: x, cy: y, r: 2.5 }, tip);
    });
    const y = g.yRate(this.epsilon);
    return [
      ...dots,
      svg('line', { class: 'sc-eps', x1: g.left, x2: g.right, y1: y, y2: y }),
      svg('text', { class: 'sc-eps-label', x: g.right - 2, y: y - 4, 'text-anchor': 'end' }, `ε = ${this.epsilon}`),
    ];
  }

  marker(g) {
    const stop = this.stop;
    const x = g.x(stop.distance_m), y = g.y(stop.share);
    const onRight = x > (g.left + g.right) / 2;
    const label = `${metres(stop.distance_m)}, ${pct(stop.share)}`;
    return [
      svg('line', { class: 'sc-stop-line', x1: x, x2: x, y1: g.top, y2: g.curveBottom }),
      svg('line', { class: 'sc-stop-line', x1: x, x2: x, y1: g.rateTop, y2: g.bottom }),
      svg('line', { class: 'sc-stop-line', x1: g.left, x2: x, y1: y, y2: y }),
      svg('circle', { class: 'sc-stop', cx: x, cy: y, r: 5 }),
      svg('text', {
        class: 'sc-stop-label', x: onRight ? x - 8 : x + 8, y: Math.min(g.curveBottom - 6, y + 18),
        'text-anchor': onRight ? 'end' : 'start',
      }, `stop: ${label}`),
    ];
  }
}

customElements.define('stopping-curve', StoppingCurve);
