// The version follows semver over the elements' API: the manifest made from today's sources is
// compared with the last release's API (tests/package/released-api.json, see CHANGELOG.md), and
// the version (the core crate's) must be at least what the difference asks for, with its own
// section in the CHANGELOG.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import ts from 'typescript';
import {
  RELEASED, apiSurface, atLeast, compareSurfaces, customElementsManifest, leastVersion, readCustomProperties, readDeclarations,
} from '../../scripts/manifest.mjs';
import { limits } from './limits-fixture.js';
import { crateVersion } from '../../scripts/version.mjs';
import { fileURLToPath } from 'node:url';

const read = (p) => readFileSync(new URL(`../../${p}`, import.meta.url), 'utf8');
const now = apiSurface(customElementsManifest({
  limits: limits(),
  declarations: readDeclarations(ts, read('widgets/index.d.ts')),
  properties: readCustomProperties(read('widgets/widgets.css')),
}), limits());
const released = JSON.parse(read(RELEASED));
const version = crateVersion(fileURLToPath(new URL('../../', import.meta.url)));

test('the version is at least what the change since the last release asks for', () => {
  const change = compareSurfaces(released.elements, now);
  const least = leastVersion(released.version, change);
  assert.ok(atLeast(version, least),
    `version ${version}, but since ${released.version}: ${[...change.breaking, ...change.added].join('; ')} ask for ${least}`);
});

test('a version after the last release has its section in the CHANGELOG', () => {
  const changelog = read('CHANGELOG.md');
  assert.match(changelog, new RegExp(`^## ${version.replace(/\./g, '\\.')} — \\d{4}-\\d{2}-\\d{2}$`, 'm'));
  assert.ok(atLeast(version, released.version), `version ${version} is older than the release ${released.version}`);
});

test('removing, renaming or narrowing is breaking; adding is not', () => {
  const edit = (fn) => { const s = structuredClone(now); fn(s); return compareSurfaces(now, s); };
  assert.deepEqual(edit(() => {}), { breaking: [], added: [] });
  const renamed = edit((s) => { s['frontier-chaser'].attributes['w-cost'] = s['frontier-chaser'].attributes['w-c']; delete s['frontier-chaser'].attributes['w-c']; });
  assert.deepEqual(renamed, { breaking: ['<frontier-chaser w-c> is gone'], added: ['<frontier-chaser w-cost>'] });
  const narrowed = edit((s) => { s['frontier-chaser'].attributes.policy.type = "'nearest' | 'utility' | 'explore_lite'"; });
  assert.deepEqual(narrowed, { breaking: ['<frontier-chaser policy> no longer takes lawnmower'], added: ['<frontier-chaser policy> takes explore_lite'] });
  const retyped = edit((s) => { s['d-optimality'].attributes.seed = { type: 'string' }; });
  assert.deepEqual(retyped.breaking, ['<d-optimality seed> was number, is string']);
  // A number's range: narrowed (or made whole) breaks, widened adds.
  const fewer = edit((s) => { s['frontier-chaser'].attributes.beams.max = 100; });
  assert.deepEqual(fewer.breaking, ['<frontier-chaser beams> takes 3–720 (whole), now 3–100 (whole)']);
  const whole = edit((s) => { s['frontier-chaser'].attributes['w-c'].whole = true; });
  assert.equal(whole.breaking.length, 1);
  const wider = edit((s) => { s['frontier-chaser'].attributes.range.max = 60; });
  assert.deepEqual(wider, { breaking: [], added: ['<frontier-chaser range> takes 0.5–60'] });
  const gone = edit((s) => { delete s['reference-run']; s['stopping-curve'].events = s['stopping-curve'].events.filter((e) => e !== 'stop'); delete s['ablation-table'].members.nextTable; });
  assert.deepEqual(gone.breaking.sort(), ['<ablation-table>.nextTable is gone', '<reference-run> is gone', "<stopping-curve>'s stop event is gone"].sort());
  const grown = edit((s) => { s['frontier-chaser'].attributes.map = 'string'; s['frontier-chaser'].events.push('loaded'); });
  assert.deepEqual(grown, { breaking: [], added: ['<frontier-chaser map>', "<frontier-chaser>'s loaded event"] });
});

test('a break takes the next major (minor before 1.0), an addition the next minor (patch before 1.0)', () => {
  const broke = { breaking: ['x'], added: [] };
  const grew = { breaking: [], added: ['y'] };
  const same = { breaking: [], added: [] };
  assert.equal(leastVersion('0.1.0', broke), '0.2.0');
  assert.equal(leastVersion('0.1.3', grew), '0.1.4');
  assert.equal(leastVersion('1.4.2', broke), '2.0.0');
  assert.equal(leastVersion('1.4.2', grew), '1.5.0');
  assert.equal(leastVersion('1.4.2', same), '1.4.2');
  assert.ok(atLeast('0.10.0', '0.9.9') && !atLeast('0.1.9', '0.2.0') && atLeast('1.0.0', '1.0.0'));
});
