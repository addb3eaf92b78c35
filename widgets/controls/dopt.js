// The controls of <d-optimality>'s g2o panel, built with `h` and `svg`: a file input, a
// text area and a button, with the empty result line and figure frame the element fills
// (render/dopt.js's g2oFigure draws into it). Input is the element's to forward.
import { key } from '../render/dopt.js';

/** The g2o panel: a file input, a text area, a button, the result line and the (hidden) figure. */
export function g2oView(h, svg) {
  const file = h('input', { type: 'file', accept: '.g2o,.txt,text/plain', class: 'g2o-file' });
  const text = h('textarea', {
    class: 'g2o-text', rows: 4, spellcheck: 'false',
    placeholder: 'VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 400 0 0 400 0 1111.1',
  });
  const run = h('button', { type: 'button', text: 'Compute criteria' });
  const out = h('output', { class: 'g2o-result' });
  const shape = svg('svg', { class: 'g2o-shape', role: 'img', 'aria-label': 'The loaded pose graph' });
  const figure = h('figure', { class: 'g2o-figure', hidden: true }, shape,
    h('figcaption', { class: 'g2o-legend' },
      key(h, 'odometry', 'edge between consecutive ids'), key(h, 'loop-closure', 'any other edge'),
      key(h, 'g2o-node', 'vertex estimate'), key(h, 'g2o-gauge', 'first vertex (the gauge)')));
  const root = h('details', { class: 'dopt-g2o' },
    h('summary', { text: 'Load a pose graph of your own (g2o)' }),
    h('p', { text: 'VERTEX_SE2 and EDGE_SE2 lines; the first vertex is the gauge, and the graph is linearised at its vertex estimates.' }),
    h('div', { class: 'controls' }, h('label', {}, 'File ', file)),
    h('label', { class: 'g2o-paste' }, h('span', { text: 'or paste it' }), text),
    h('div', { class: 'controls' }, run),
    out, figure);
  return { file, text, run, out, shape, figure, root };
}
