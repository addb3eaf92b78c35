// The controls of <frontier-chaser>, built with `h` from the attribute schema (ranges,
// steps and choices are the core's, through attributes.js): the run's controls, the
// robustness panel and the active-SLAM panel. Each returns its root and the inputs and
// outputs the element syncs; input is forwarded through the `on` handlers, nothing else
// happens here.
import { bits, fixed, metres, plural } from '../format.js';

/**
 * The controls, built with `h` from the attribute schema: policy, w_C, seed and New seed;
 * play, step, reset, speed and `copyLink`. `on` holds the element's handlers.
 */
export function chaserControls(h, { policy, 'w-c': wc, seed, speed: steps }, speed, copyLink, on) {
  const policySelect = h('select', { name: 'policy', onchange: (e) => on.policy(e.target.value) },
    ...policy.values.map((p) => h('option', { value: p, text: p })));
  const wcSlider = h('input', {
    type: 'range', name: 'w-c', min: wc.min, max: wc.max, step: wc.step, 'aria-label': 'w_C, cost weight per metre',
    oninput: (e) => on.weight(Number(e.target.value)),
  });
  const wcOut = h('output', { class: 'wc-value' });
  const seedField = h('input', {
    type: 'number', name: 'seed', min: seed.min, max: seed.max, step: 1, 'aria-label': 'seed',
    onchange: (e) => on.seed(e.target.value),
  });
  const playButton = h('button', { type: 'button', class: 'play', onclick: on.play });
  const speedSlider = h('input', {
    type: 'range', name: 'speed', min: steps.min, max: steps.max, step: steps.step, value: speed, 'aria-label': 'steps per second',
    oninput: (e) => on.speed(Number(e.target.value)),
  });
  const speedOut = h('output', { text: `${speed}/s` });
  const seedNote = h('p', { class: 'note seed-note', hidden: true });
  const button = (cls, text, onclick) => h('button', { type: 'button', class: cls, onclick }, text);
  const rows = [
    h('div', { class: 'controls' },
      h('label', {}, 'policy', policySelect),
      h('label', { class: 'wc' }, h('span', {}, h('var', { text: 'w' }), h('sub', { text: 'C' })), wcSlider, wcOut),
      h('label', {}, 'seed', seedField),
      button('new-seed', 'New seed', on.newSeed)),
    h('div', { class: 'controls' },
      playButton, button('step', 'Step', on.step), button('reset', 'Reset', on.reset),
      h('label', {}, 'speed', speedSlider, speedOut),
      copyLink),
    seedNote,
    h('p', { class: 'hint', text: 'Weights are fixed for a run: a new w_C replays the run with that weight up to the same step, so until the weight tips a decision you see the same candidates re-scored. A new policy or seed starts over.' }),
  ];
  return { rows, policySelect, wcSlider, wcOut, seedField, playButton, speedSlider, speedOut, seedNote };
}

/**
 * The robustness panel, built with `h` from the attribute schema: the failure modes
 * (windows, inflation) and the remedies (blacklist, d_min, hysteresis, centroid
 * splitting), and the list of blacklisted targets; `resolution()` gives the map's cell edge
 * in metres. `on.change(attribute, value)` is
 * called with the new value; `on.listed(k | null)` when a listed target gains or loses
 * focus or the pointer.
 */
export function robustnessControls(h, schema, resolution, on) {
  const inputs = {};
  const outputs = {};
  const check = (name, label, hint) => {
    inputs[name] = h('input', { type: 'checkbox', name, onchange: (e) => on.change(name, e.target.checked) });
    return h('label', { class: 'check', title: hint }, inputs[name], ` ${label}`);
  };
  const slider = (name, label, hint) => {
    const { min, max, step } = schema[name];
    const read = (e) => Number(e.target.value);
    inputs[name] = h('input', {
      type: 'range', name, min, max, step, 'aria-label': label,
      oninput: (e) => (outputs[name].textContent = robustnessValueText(name, read(e), resolution())),
      onchange: (e) => on.change(name, read(e)),
    });
    outputs[name] = h('output', {});
    return h('label', { title: hint }, `${label} `, inputs[name], outputs[name]);
  };
  const listedBody = h('ul', { class: 'listed', 'aria-label': 'blacklisted targets' });
  const root = h('details', { class: 'robustness' },
    h('summary', {}, 'Where exploration fails, and the remedies'),
    h('div', { class: 'controls' },
      check('windows', 'windows (glass returns no echo)', 'Two panes in outside walls: a frontier no scan resolves.'),
      slider('inflation', 'inflation', 'Obstacle inflation of the planner: 3 cells close the 0.9 m doorways.')),
    h('div', { class: 'controls' },
      check('blacklist', 'blacklist', 'List a target the robot keeps choosing while the map does not grow.'),
      slider('d-min', 'd_min', 'Reject targets closer than this (metres of path) while a farther one remains.'),
      slider('hysteresis', 'hysteresis', 'Re-score every few steps; keep the target unless another beats it by this many bits.'),
      slider('split-cells', 'split regions over', 'Split a frontier region larger than this along its principal axis.')),
    // The sensor: a short or narrow one is a failure mode of its own.
    h('div', { class: 'controls' },
      slider('range', 'sensor range', 'How far a beam reaches: the range finder\'s and the planner\'s model alike.'),
      slider('fov', 'field of view', 'The angle the beams spread over, centred on the heading.'),
      slider('beams', 'beams', 'How many beams one scan casts (the planner keeps 12 unless there are fewer).')),
    h('p', { class: 'hint', text: 'A new setting starts the run over. The ablation table below follows these settings.' }),
    listedBody);
  return { root, inputs, outputs, listedBody };
}

/** What the robustness panel prints beside a slider (`resolution`: metres per cell). */
export function robustnessValueText(name, v, resolution) {
  switch (name) {
    case 'inflation': return `${plural(v, 'cell')} (${metres(v * resolution, 2)})`;
    case 'd-min': return v > 0 ? metres(v) : 'off';
    case 'hysteresis': return v > 0 ? bits(v, 1) : 'off';
    case 'split-cells': return v > 0 ? plural(v, 'cell') : 'off';
    case 'w-g': return fixed(v, 0);
    case 'range': return metres(v);
    case 'fov': return `${v}°`;
    case 'beams': return plural(v, 'beam');
    default: return String(v);
  }
}

/**
 * The active-SLAM panel, built with `h` from the attribute schema: localization and w_G,
 * and the four readouts. `on.change(name, value)` is called with the attribute's name.
 */
export function slamControls(h, schema, on) {
  const inputs = {};
  const outputs = {};
  inputs.localization = h('select', { name: 'localization', 'aria-label': 'localization',
    onchange: (e) => on.change('localization', e.target.value) },
  ...schema.localization.values.map((v) => h('option', { value: v, text: v === 'slam' ? 'SLAM (odometry drift, pose graph)' : 'ideal (the pose is known)' })));
  const { min, max, step } = schema['w-g'];
  const read = (e) => Number(e.target.value);
  inputs['w-g'] = h('input', {
    type: 'range', name: 'w-g', min, max, step, 'aria-label': 'w_G',
    oninput: (e) => (outputs['w-g'].textContent = robustnessValueText('w-g', read(e))),
    onchange: (e) => on.change('w-g', read(e)),
  });
  outputs['w-g'] = h('output', {});
  const readout = {};
  const item = (key, label, hint) => {
    readout[key] = h('output', { class: key });
    return h('span', { title: hint }, `${label} `, readout[key]);
  };
  const root = h('details', { class: 'slam' },
    h('summary', {}, 'Active SLAM: odometry drift, the pose graph and w_G'),
    h('div', { class: 'controls' },
      h('label', {}, 'localization ', inputs.localization),
      h('label', { title: 'The price of one nat of graph information per degree of freedom (SLAM only).' },
        'w_G ', inputs['w-g'], outputs['w-g'])),
    h('div', { class: 'readouts' },
      item('trajectory', 'trajectory error', 'RMS of the nodes’ estimated positions against the true ones'),
      item('mapError', 'map error', 'cells mapped free or occupied that the apartment contradicts'),
      item('dopt', 'ln Dopt', 'of the pose graph, nats per degree of freedom'),
      item('closures', 'loop closures', 'found by the simulated scan matcher')),
    h('p', { class: 'hint', text: 'Dashed: the true trajectory. Dots and thin lines: the pose graph’s nodes and odometry; thick lines: loop closures. A new setting starts the run over.' }));
  return { root, inputs, outputs, readout };
}

/**
 * Compare mode (exercise 5): a box per policy, Compare, and the finder's button. `on.compare()`
 * and `on.find()` are called on the buttons; the panel's chart and lists are filled by the element,
 * and `save` (its Save buttons) goes under the chart.
 */
export function compareControls(h, policies, on, save) {
  const boxes = policies.map((p) => h('input', { type: 'checkbox', name: `compare-${p}`, value: p, checked: p !== 'lawnmower' }));
  const chart = h('div', { class: 'compare-chart' });
  const crossings = h('p', { class: 'compare-crossings', 'aria-live': 'polite' });
  const finderStatus = h('output', { class: 'finder-status' });
  const found = h('ul', { class: 'finder-list' });
  const root = h('details', { class: 'compare' },
    h('summary', {}, 'Compare policies on this seed (exercise 5)'),
    h('div', { class: 'controls' },
      ...policies.map((p, k) => h('label', {}, boxes[k], ` ${p}`)),
      h('button', { type: 'button', class: 'compare-run', onclick: on.compare }, 'Compare')),
    chart, crossings, save,
    h('div', { class: 'controls' },
      h('button', { type: 'button', class: 'finder-run', onclick: on.find }, 'Find where nearest leads utility'), ' ', finderStatus),
    found);
  return { root, chosen: () => boxes.filter((b) => b.checked).map((b) => b.value), chart, crossings, finderStatus, found };
}
