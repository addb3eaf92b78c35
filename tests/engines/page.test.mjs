// The served page in another engine than Chromium (CH24_ENGINE = firefox | webkit), over W3C
// WebDriver: each widget's seeded JS API gives the native example's figures and the golden
// digests, the module's widgetLimits() is the generated limits.json the JS unit tests read, a
// permalink restores, nothing is logged as an error, and a screenshot is kept for a
// person to look at (test-results/engines/ENGINE.png). With CH24_SITE the same checks run on
// another build of the page: the npm package bundled into an author's app.
//
// `scripts/test.sh` builds dist/ and the native examples first.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { golden, field, robustnessAttributes, ROBUSTNESS_ATTRIBUTES } from '../e2e/golden.js';
import { freePort, launch } from './webdriver.mjs';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const ENGINE = process.env.CH24_ENGINE ?? 'firefox';
// The page to test: dist/ by default, or another build of it (CH24_SITE, a directory under
// the repository, such as an app tests/package/bundle-app.mjs built with one of the bundlers).
const SOURCE = process.env.CH24_SITE ? `${ROOT}${process.env.CH24_SITE}` : `${ROOT}dist`;
const LABEL = process.env.CH24_SITE ? `${ENGINE}-${process.env.CH24_SITE.split('/').filter(Boolean)[1] ?? 'site'}` : ENGINE;
const SITE = `${ROOT}target/engines-site-${LABEL}`;
const SHOTS = `${ROOT}test-results/engines`;

/** The native example's output (already built by the test command). */
function native(example, ...args) {
  return execFileSync('cargo', ['run', '--release', '-q', '-p', 'ch24_explore', '--example', example, '--', ...args], {
    cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'],
  });
}

let browser;
let server;
let origin;

before(async () => {
  // dist/ as built, plus one classic script run before the modules that records every error
  // and console.error on the page (WebDriver has no portable console log).
  rmSync(SITE, { recursive: true, force: true });
  cpSync(SOURCE, SITE, { recursive: true });
  cpSync(`${ROOT}tests/engines/record-errors.js`, `${SITE}/record-errors.js`);
  const html = readFileSync(`${SITE}/index.html`, 'utf8');
  writeFileSync(`${SITE}/index.html`, html.replace('<head>', '<head>\n  <script src="record-errors.js"></script>'));
  const port = await freePort();
  // CH24_CSP=off for a site with inline scripts of its own (the mdBook build).
  const csp = process.env.CH24_CSP === 'off' ? ['--no-csp'] : [];
  server = spawn('node', [`${ROOT}scripts/static-server.mjs`, SITE, String(port), ...csp], { stdio: 'ignore' });
  origin = `http://127.0.0.1:${port}`;
  browser = await launch(ENGINE);
  await browser.timeouts(300_000);
  for (let i = 0; ; i++) {
    try {
      await browser.goto(`${origin}/`);
      break;
    } catch (e) {
      if (i > 50) throw e;
      await new Promise((r) => setTimeout(r, 100));
    }
  }
  console.log(`# engine: ${browser.version}`);
});

after(async () => {
  await browser?.close();
  server?.kill();
});

/** Opens the page (optionally at a fragment) and starts every widget at once. */
async function open(fragment = '') {
  // A fragment-only change would not reload the page: start from a blank one.
  await browser.goto('about:blank');
  await browser.goto(`${origin}/${fragment}`);
  await browser.run(async () => {
    const tags = ['frontier-chaser', 'stopping-curve', 'disambiguation-detour', 'd-optimality', 'reference-run'];
    // The module script may still be loading when navigation returns.
    await Promise.all(tags.map((t) => customElements.whenDefined(t)));
    await Promise.all([...document.querySelectorAll(tags.join(', '))].map((el) => el.whenReady()));
  });
}

const pageErrors = () => browser.run(() => window.ch24Errors);

test('the reference run gives every golden digest', async () => {
  await open();
  const shown = await browser.run(() => document.querySelector('reference-run').digest);
  assert.equal(shown, golden('foundation.txt').find((g) => g.name === 'reference_walk/seed=24/steps=1000').digest);
  for (const { name, digest } of golden('foundation.txt')) {
    const got = await browser.run(async (seed, steps) => {
      const el = document.createElement('reference-run');
      el.setAttribute('seed', seed);
      el.setAttribute('steps', steps);
      document.body.append(el);
      await el.whenReady();
      const d = el.digest;
      el.remove();
      return d;
    }, field(name, 'seed'), field(name, 'steps'));
    assert.equal(got, digest, name);
  }
});

test('<frontier-chaser> runToEnd() is the native run, golden digests included', async () => {
  const rows = native('autonomous_explore', '--seeds', '3', '--json').trim().split('\n').map((l) => JSON.parse(l));
  await open();
  for (const { name, digest } of golden('explore.txt')) {
    const [policy, seed, wc] = [field(name, 'policy'), field(name, 'seed'), field(name, 'w_c')];
    const summary = await browser.run(async (seed, policy, wc) => {
      const el = document.querySelector('#chaser');
      el.playing = false;
      el.setAttribute('seed', seed);
      el.setAttribute('policy', policy);
      el.setAttribute('w-c', wc);
      el.startRun();
      return el.runToEnd();
    }, seed, policy, wc);
    assert.equal(summary.digest, digest, name);
    const row = rows.find((r) => r.policy === policy && r.seed === Number(seed) && String(r.w_c) === wc);
    assert.ok(row, `the native example printed no row for ${name}`);
    assert.deepEqual(summary, row, name);
  }
});

test("the module's widgetLimits() is the generated limits.json the unit tests read", async () => {
  const generated = JSON.parse(readFileSync(`${ROOT}tests/unit/generated/limits.json`, 'utf8'));
  await open();
  const fromModule = await browser.run(() => document.querySelector('#chaser').core.widgetLimits());
  assert.deepEqual(fromModule, generated);
});

test('<frontier-chaser> under every failure mode and remedy gives its golden digest', async () => {
  await open();
  for (const { name, digest } of golden('robustness.txt')) {
    const got = await browser.run(async (seed, policy, wc, attrs, clear) => {
      const el = document.querySelector('#chaser');
      el.playing = false;
      for (const n of clear) el.removeAttribute(n);
      el.setAttribute('seed', seed);
      el.setAttribute('policy', policy);
      el.setAttribute('w-c', wc);
      for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
      return (await el.runToEnd()).digest;
    }, field(name, 'seed'), field(name, 'policy'), field(name, 'w_c'), robustnessAttributes(name), ROBUSTNESS_ATTRIBUTES);
    assert.equal(got, digest, name);
  }
});

test('<ablation-table> fills from its Web Workers with the native runs', async () => {
  const want = native('autonomous_explore', '--seeds', '10', '--w-c', '0.35', '--json').trim().split('\n').map((l) => JSON.parse(l));
  await open();
  const runs = await browser.run(async () => {
    const table = document.querySelector('ablation-table');
    await table.whenReady();
    return (table.table ?? (await table.nextTable(0.35)).table).runs;
  });
  assert.equal(runs.length, 30);
  assert.deepEqual(runs.map((r) => [r.policy, r.seed, r.digest]), want.map((r) => [r.policy, r.seed, r.digest]));
});

test('<disambiguation-detour> runTrials(200) is the native example', async () => {
  const want = JSON.parse(native('disambiguation_detour', '--trials', '200', '--noise', '0.1', '--json'));
  await open();
  const got = await browser.run(() => document.querySelector('#detour').runTrials(200));
  assert.equal(got.noise, want.noise);
  for (const n of want.policies) {
    const p = got.policies.find((x) => x.policy === n.policy);
    assert.deepEqual([p.trials, p.success_rate, p.digest, p.mean_steps], [n.trials, n.success_rate, n.digest, n.mean_steps], n.policy);
  }
  // The chapter's 200-trial batches (the lookahead's entries name a layout and run 50).
  for (const g of golden('detour.txt').filter((x) => field(x.name, 'noise') === '0.1' && !x.name.includes('layout='))) {
    assert.equal(got.policies.find((p) => p.policy === field(g.name, 'policy')).digest, g.digest, g.name);
  }
});

test('<d-optimality> scenario() and a loaded g2o file are the native figures', async () => {
  const want = JSON.parse(native('d_optimality', '--json'));
  await open();
  const scenario = await browser.run(() => document.getElementById('dopt').scenario());
  assert.deepEqual(scenario, want.scenario);
  for (const { name, digest } of golden('dopt.txt')) {
    const d = await browser.run(async (seed, branch) => {
      const el = document.createElement('d-optimality');
      el.setAttribute('seed', seed);
      document.querySelector('main').append(el);
      await el.whenReady();
      const r = el.preview(branch).digest;
      el.remove();
      return r;
    }, field(name, 'seed'), field(name, 'branch'));
    assert.equal(d, digest, name);
  }
  // A small square with one loop closure, as an author's file would come.
  const lines = [];
  for (let i = 0; i < 40; i++) lines.push(`VERTEX_SE2 ${i} ${0.5 * (i % 10)} ${0.5 * Math.floor(i / 10)} 0`);
  for (let i = 0; i + 1 < 40; i++) lines.push(`EDGE_SE2 ${i} ${i + 1} 0.5 0 0 400 0 0 400 0 1111.111111111111`);
  lines.push('EDGE_SE2 0 39 4.5 1.5 0 100 0 0 100 0 400');
  const text = `${lines.join('\n')}\n`;
  mkdirSync(SITE, { recursive: true });
  const file = `${SITE}/square.g2o`;
  writeFileSync(file, text);
  const wantG2o = JSON.parse(native('d_optimality', '--g2o', file, '--json'));
  const gotG2o = await browser.run((t) => document.getElementById('dopt').loadG2o(t, 'square.g2o'), text);
  // Every figure the native example prints, bit for bit.
  assert.deepEqual(Object.fromEntries(Object.keys(wantG2o).map((k) => [k, gotG2o?.[k]])), wantG2o);
});

test('a permalink restores every widget\'s settings', async () => {
  await open('#v1&chaser.policy=nearest&chaser.w-c=1.2&detour.noise=0.2&stopping.epsilon=6&dopt.branch=close_loop');
  const got = await browser.run(() => ({
    policy: document.querySelector('#chaser').getAttribute('policy'),
    wc: document.querySelector('#chaser').getAttribute('w-c'),
    wcInput: document.querySelector('#chaser').shadowRoot?.querySelector('input[name="w-c"]')?.value
      ?? document.querySelector('#chaser input[name="w-c"]')?.value,
    noise: document.querySelector('#detour').getAttribute('noise'),
    epsilon: document.querySelector('#stopping').getAttribute('epsilon'),
    branch: document.querySelector('#dopt').getAttribute('branch'),
  }));
  assert.deepEqual(got, { policy: 'nearest', wc: '1.2', wcInput: '1.2', noise: '0.2', epsilon: '6', branch: 'close_loop' });
});

test('every widget\'s stylesheets arrive and apply: a bundled build keeps them', async () => {
  await open();
  const sheets = await browser.run(async () => {
    const tags = ['frontier-chaser', 'stopping-curve', 'ablation-table', 'disambiguation-detour', 'd-optimality', 'reference-run'];
    const els = tags.map((t) => document.querySelector(t));
    await Promise.all(els.map((el) => el.whenReady()));
    // A link's sheet is null until it has loaded (and stays null if it cannot).
    const loaded = (link) => new Promise((resolve) => {
      if (link.sheet) resolve(true);
      else {
        link.addEventListener('load', () => resolve(true), { once: true });
        link.addEventListener('error', () => resolve(false), { once: true });
        setTimeout(() => resolve(Boolean(link.sheet)), 5000);
      }
    });
    const out = [];
    for (const el of els) {
      const links = [...el.shadowRoot.querySelectorAll('link[rel="stylesheet"]')];
      const ok = await Promise.all(links.map(loaded));
      const rules = links.map((l) => l.sheet?.cssRules.length ?? 0);
      // widgets.css gives every frame its container and border: read back, it is applied.
      const frame = getComputedStyle(el.shadowRoot.querySelector('.frame'));
      out.push({ tag: el.localName, links: links.length, loaded: ok.every(Boolean), rules: Math.min(...rules), container: frame.containerType });
    }
    return out;
  });
  for (const s of sheets) {
    assert.ok(s.links >= 1, `${s.tag} has no stylesheet`);
    assert.ok(s.loaded && s.rules > 0, `${s.tag}: a stylesheet did not load (${JSON.stringify(s)})`);
    assert.equal(s.container, 'inline-size', `${s.tag}: widgets.css is not applied`);
  }
  assert.equal(sheets.filter((s) => s.links >= 2).length, 5, 'every widget but <reference-run> has a stylesheet of its own');
});

test('no error is logged, and a screenshot is kept', async () => {
  await open();
  await browser.run(() => new Promise((r) => setTimeout(r, 1500)));
  mkdirSync(SHOTS, { recursive: true });
  writeFileSync(`${SHOTS}/${LABEL}.png`, await browser.screenshot());
  assert.deepEqual(await pageErrors(), []);
});
