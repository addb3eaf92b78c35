// <stopping-curve>: "When to stop". One seeded run with the gain-per-cost floor off,
// drawn as information cleared against distance driven, and the decisions' best I/C
// under it. The reader picks ε; the widget marks where the floor would have sent the
// robot home and says what the rest of the run would have bought.
//
// The core (ch24_explore::stopping) does all the arithmetic: it returns the curve and
// the "bands" of ε that stop at the same point, so moving the slider only picks a band.
import { ChapterWidget, asJson, h, onResize, svg } from './base.js';
import { runInPool } from './worker-pool.js';
import { ATTRIBUTES } from './attributes.js';
import { UNIT_SPACE, fixed } from './format.js';
import * as paint from './render/stopping.js';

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
        h('label', { for: 'sc-epsilon' }, 'floor ε', this.slider, h('span', {}, this.epsilonOut, `${UNIT_SPACE}b/m`)),
        this.copyLinkButton(), ' ',
        this.saveButtons({
          csv: () => this.chart && this.core.stoppingCsv(this.chart.seed, this.chart.policy, this.chart.w_c),
          json: () => this.chart && asJson(this.chart),
          svg: () => this.chart && this.figure,
        }, 'curve')),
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
      this.status.textContent = paint.runText({ seed, policy, w_c }, result, ms);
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
    this.epsilonOut.textContent = fixed(eps);
    this.update();
  }

  /** The stop for the current ε, or null before the curve arrives. */
  get stop() {
    return this.chart ? paint.pickStop(this.chart.bands, this.epsilon) : null;
  }

  update() {
    if (!this.chart) return;
    const stop = this.stop;
    this.readout.textContent = paint.describeStop(stop, this.chart, this.epsilon);
    this.draw();
    this.dispatchEvent(new CustomEvent('stop', { detail: { epsilon: this.epsilon, stop } }));
  }

  draw() {
    if (!this.chart) return;
    const { width, height } = paint.figureSize(this.body.clientWidth);
    const { viewBox, children } = paint.stoppingFigure(svg, {
      chart: this.chart, epsilon: this.epsilon, stop: this.stop, width, height,
      rateMax: this.schema.epsilon.max, title: this.readout.textContent, titleId: 'sc-title',
    });
    this.figure.setAttribute('viewBox', viewBox);
    this.figure.replaceChildren(...children);
  }
}

customElements.define('stopping-curve', StoppingCurve);
