// scripts/manifest.mjs, read without a build: the manifest and VS Code's data it makes from the
// core's limits (generated/limits.json), the declarations and the stylesheet. (The built files are
// compared with the elements on the page by tests/e2e/manifest.spec.js.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import ts from 'typescript';
import Ajv from 'ajv';
import { customElementsManifest, describe, htmlCustomData, readCustomProperties, readDeclarations } from '../../scripts/manifest.mjs';
import { limits } from './limits-fixture.js';

const read = (p) => readFileSync(new URL(`../../${p}`, import.meta.url), 'utf8');
const declarations = readDeclarations(ts, read('widgets/index.d.ts'));
const properties = readCustomProperties(read('widgets/widgets.css'));
const cem = customElementsManifest({ limits: limits(), declarations, properties });
const element = (tag) => cem.modules.flatMap((m) => m.declarations).find((d) => d.tagName === tag);

test('each of the six tags is a custom element of its own module, exported and defined', () => {
  const tags = cem.modules.flatMap((m) => m.declarations).filter((d) => d.customElement).map((d) => d.tagName);
  assert.deepEqual(tags, ['frontier-chaser', 'stopping-curve', 'ablation-table', 'reference-run', 'disambiguation-detour', 'd-optimality']);
  const chaser = cem.modules.find((m) => m.path === 'widgets/frontier-chaser.js');
  assert.deepEqual(chaser.exports.map((e) => e.kind), ['js', 'custom-element-definition']);
  assert.equal(chaser.declarations[0].name, 'FrontierChaser');
});

test("an attribute carries the core's default and range, and says what a bad value does", () => {
  const wc = element('frontier-chaser').attributes.find((a) => a.name === 'w-c');
  assert.equal(wc.type.text, 'number');
  assert.equal(wc.default, '0.35');
  assert.match(wc.description, /Values: 0 – 2, step 0\.05\. A value outside the range is clamped/);
  const policy = element('frontier-chaser').attributes.find((a) => a.name === 'policy');
  assert.equal(policy.type.text, "'lawnmower' | 'nearest' | 'utility'");
  const seed = element('d-optimality').attributes.find((a) => a.name === 'seed');
  assert.match(seed.description, /a whole number, 0 – 2\^53 − 1/);
  assert.equal(element('ablation-table').attributes.find((a) => a.name === 'for').type.text, 'string');
});

test('a changed limit in the core changes the manifest', () => {
  const moved = limits();
  moved.chaser.w_c.max = 3;
  const again = customElementsManifest({ limits: moved, declarations, properties });
  const wc = again.modules.flatMap((m) => m.declarations).find((d) => d.tagName === 'stopping-curve').attributes.find((a) => a.name === 'w-c');
  assert.match(wc.description, /0 – 3/);
  assert.throws(() => describe({ type: 'colour' }), /no manifest type/);
});

test('members and events come from the declarations, the inherited ones marked so', () => {
  const chaser = element('frontier-chaser');
  const run = chaser.members.find((m) => m.name === 'runToEnd');
  assert.equal(run.kind, 'method');
  assert.equal(run.return.type.text, 'Promise<ExplorationSummary>');
  assert.deepEqual(chaser.members.find((m) => m.name === 'step').parameters, [{ name: 'n', type: { text: 'number' }, optional: true }]);
  assert.equal(chaser.members.find((m) => m.name === 'run').readonly, true);
  assert.deepEqual(chaser.members.find((m) => m.name === 'whenReady').inheritedFrom, { name: 'ChapterWidget', module: 'widgets/base.js' });
  assert.deepEqual(chaser.events.map((e) => e.name), ['decision', 'done', 'ready', 'failed']);
  assert.deepEqual(element('reference-run').events.map((e) => e.name), ['ready', 'failed']);
});

test("the custom properties are the stylesheet's light palette", () => {
  assert.equal(properties.length, 17);
  assert.deepEqual(properties[0], { name: '--ch24-bg', default: '#ffffff' });
  assert.ok(properties.some((p) => p.name === '--ch24-posterior'));
  assert.deepEqual(element('d-optimality').cssProperties.map((p) => p.name), properties.map((p) => p.name));
});

test("VS Code's data offers an enum's values and marks a boolean as one", () => {
  const data = htmlCustomData(cem, limits());
  const chaser = data.tags.find((t) => t.name === 'frontier-chaser');
  assert.deepEqual(chaser.attributes.find((a) => a.name === 'policy').values, [{ name: 'lawnmower' }, { name: 'nearest' }, { name: 'utility' }]);
  assert.equal(chaser.attributes.find((a) => a.name === 'autoplay').valueSet, 'v');
  assert.match(chaser.attributes.find((a) => a.name === 'w-c').description, /Default: 0\.35\./);
  assert.equal(data.tags.length, 6);
});

// The formats' own schemas, from their packages on npm (custom-elements-manifest's schema.json,
// vscode-html-languageservice's customData.schema.json), pinned in package.json.
const requireJson = (spec) => JSON.parse(readFileSync(new URL(import.meta.resolve(spec)), 'utf8'));
const ajv = new Ajv({ strict: false, allErrors: true });
const errorsOf = (schema, data) => {
  const validate = ajv.compile(schema);
  return validate(data) ? [] : validate.errors.map((e) => `${e.instancePath} ${e.message}`);
};

test('the manifest validates against the Custom Elements Manifest schema 2.1.0', () => {
  const schema = requireJson('custom-elements-manifest/schema.json');
  assert.deepEqual(errorsOf(schema, cem), []);
  // The schema can fail: a declaration without its kind is refused.
  const broken = structuredClone(cem);
  delete broken.modules[1].declarations[0].kind;
  assert.notDeepEqual(errorsOf(schema, broken), []);
});

test("VS Code's data validates against its customData schema", () => {
  const schema = requireJson('vscode-html-languageservice/docs/customData.schema.json');
  const data = htmlCustomData(cem, limits());
  assert.deepEqual(errorsOf(schema, data), []);
  const broken = structuredClone(data);
  broken.tags[0].attributes[0].values = 'utility';
  assert.notDeepEqual(errorsOf(schema, broken), []);
});
