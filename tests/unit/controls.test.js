// The widgets' controls: built from the core's limits, forwarding input and nothing else.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as controls from '../../widgets/controls/chaser.js';
import { g2oView } from '../../widgets/controls/dopt.js';
import { el, findAll, text } from './fakes.js';
import { limits } from './limits-fixture.js';
import { ATTRIBUTES, ROBUSTNESS_NAMES, schemaFrom } from '../../widgets/attributes.js';

const schema = schemaFrom(ATTRIBUTES['frontier-chaser'], limits());

test("the run's controls take their ranges from the core and forward each input as a value", () => {
  const seen = [];
  const record = (name) => (v) => seen.push([name, v]);
  const on = {
    policy: record('policy'), weight: record('weight'), seed: record('seed'), newSeed: record('newSeed'),
    play: record('play'), step: record('step'), reset: record('reset'), speed: record('speed'),
  };
  const copy = el('button', { class: 'copy-link' });
  const c = controls.chaserControls(el, schema, 12, copy, on);
  const core = limits().chaser;
  assert.deepEqual(c.policySelect.children.map((o) => o.attrs.value), core.policy.values);
  assert.deepEqual([c.wcSlider.attrs.min, c.wcSlider.attrs.max, c.wcSlider.attrs.step], [core.w_c.min, core.w_c.max, core.w_c.step]);
  assert.deepEqual([c.seedField.attrs.min, c.seedField.attrs.max], [core.seed.min, core.seed.max]);
  assert.equal(text(c.speedOut), '12/s');
  c.policySelect.attrs.onchange({ target: { value: 'nearest' } });
  c.wcSlider.attrs.oninput({ target: { value: '0.7' } });
  c.speedSlider.attrs.oninput({ target: { value: '30' } });
  c.seedField.attrs.onchange({ target: { value: '12x' } }); // raw: the element judges it
  assert.deepEqual(seen, [['policy', 'nearest'], ['weight', 0.7], ['speed', 30], ['seed', '12x']]);
  const buttons = findAll(c.rows, (n) => n.tag === 'button').map((b) => b.attrs.class);
  assert.deepEqual(buttons, ['new-seed', 'play', 'step', 'reset', 'copy-link']);
});

test('the robustness and SLAM panels have one control per attribute, and say "off" for a remedy at 0', () => {
  const panel = controls.robustnessControls(el, schema, () => 0.15, { change: () => {}, listed: () => {} });
  const changed = [];
  const slam = controls.slamControls(el, schema, { change: (name, value) => changed.push([name, value]) });
  assert.deepEqual([...Object.keys(panel.inputs), ...Object.keys(slam.inputs)].sort(), [...ROBUSTNESS_NAMES].sort());
  assert.deepEqual(slam.inputs.localization.children.map((o) => o.attrs.value), ['ideal', 'slam']);
  assert.equal(slam.inputs['w-g'].attrs.max, 2000);
  slam.inputs.localization.attrs.onchange({ target: { value: 'slam' } });
  slam.inputs['w-g'].attrs.onchange({ target: { value: '450' } });
  assert.deepEqual(changed, [['localization', 'slam'], ['w-g', 450]]);
  assert.deepEqual(Object.keys(slam.readout), ['trajectory', 'mapError', 'dopt', 'closures']);
  assert.equal(panel.inputs['d-min'].attrs.max, 5);
  assert.equal(panel.inputs.inflation.attrs.max, 4);
  assert.equal(controls.robustnessValueText('inflation', 3, 0.15), '3 cells (0.45\u00a0m)');
  assert.equal(controls.robustnessValueText('d-min', 0, 0.15), 'off');
  assert.equal(controls.robustnessValueText('d-min', 0.5, 0.15), '0.5\u00a0m');
  assert.equal(controls.robustnessValueText('split-cells', 12, 0.15), '12 cells');
  // The sensor's sliders take the core's ranges and say their unit.
  assert.deepEqual(['range', 'fov', 'beams'].map((n) => [panel.inputs[n].attrs.min, panel.inputs[n].attrs.max]), [[0.5, 30], [10, 360], [3, 720]]);
  assert.equal(controls.robustnessValueText('range', 4.5, 0.15), '4.5\u00a0m');
  assert.equal(controls.robustnessValueText('fov', 90, 0.15), '90°');
  assert.equal(controls.robustnessValueText('beams', 1, 0.15), '1 beam');
});

test('the g2o panel has its file input, text area and button, and a hidden figure frame', () => {
  const v = g2oView(el, el);
  assert.equal(v.file.attrs.type, 'file');
  assert.match(v.file.attrs.accept, /\.g2o/);
  assert.equal(v.text.tag, 'textarea');
  assert.equal(v.run.attrs.text, 'Compute criteria');
  assert.equal(v.figure.attrs.hidden, true);
  assert.deepEqual(findAll(v.root, (n) => n === v.shape).length, 1);
});
