// End-to-end tests of <d-optimality> on the served chapter page.
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { golden, field } from './golden.js';
import { expectPicture } from './picture.js';
import { savedFile } from './saved.js';

const SUMMARY_KEYS = [
  'delta_log_det', 'd_opt_before', 'd_opt_after', 'a_opt_after', 'e_opt_after',
  'error_before_m', 'error_after_m', 'digest',
];

/** The native example's JSON (`d_optimality --json`), run once per worker. */
let native = null;
function nativeJson() {
  native ??= JSON.parse(
    execFileSync('cargo', ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'd_optimality', '--', '--json'], {
      encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'],
    }),
  );
  return native;
}

/** Watches for page errors and CSP refusals; the widget must cause neither. */
function watch(page) {
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  return problems;
}

async function openWidget(page) {
  await page.goto('/');
  const el = page.locator('#dopt');
  await el.scrollIntoViewIfNeeded();
  await page.evaluate(() => document.getElementById('dopt').whenReady());
  return el;
}

/** A fresh widget with the given attributes, appended to the page and started. */
async function freshWidget(page, attrs) {
  return page.evaluate(async (attrs) => {
    const el = document.createElement('d-optimality');
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.querySelector('main').append(el);
    await el.whenReady();
    const root = el.shadowRoot;
    return {
      messages: root.querySelector('.messages').textContent,
      nodes: root.querySelectorAll('.dopt-node').length,
      bars: root.querySelectorAll('.dopt-metric').length,
      failed: el.state === 'failed',
      preview: el.preview('close_loop').digest,
      values: el.values,
    };
  }, attrs);
}

const num = (el, metric, branch, which) =>
  el.locator(`.metric-${metric} .dopt-cell.${branch} .num.${which}`);

test('the widget draws the decision graph: nodes, odometry edges, ellipses, truth', async ({ page }) => {
  const problems = watch(page);
  const el = await openWidget(page);
  await expect(el.locator('.dopt-node')).toHaveCount(23);
  await expect(el.locator('.dopt-edge.odometry')).toHaveCount(22);
  await expect(el.locator('.dopt-edge.loop-closure')).toHaveCount(0);
  await expect(el.locator('.dopt-ellipse')).toHaveCount(22);
  await expect(el.locator('.dopt-truth-path')).toHaveCount(1);
  await expect(el.locator('.dopt-legend')).toContainText(/1σ position ellipse, drawn ×\d/);
  expect(problems).toEqual([]);
});

test('previewing: pushing on leaves Dopt unchanged, closing the loop raises it and lowers the error', async ({ page }) => {
  const el = await openWidget(page);
  const push = el.locator('button.branch.push_on');
  const close = el.locator('button.branch.close_loop');

  await push.hover();
  await expect(el.locator('.dopt-node.branch-node')).toHaveCount(30);
  await expect(el.locator('.dopt-edge.loop-closure')).toHaveCount(0);
  const dBefore = await num(el, 'd_opt', 'push_on', 'decision').textContent();
  const dAfter = await num(el, 'd_opt', 'push_on', 'optimised').textContent();
  expect(dBefore).toBe('1312.73');
  expect(dAfter).toBe(dBefore);
  await expect(el.locator('.metric-d_opt .push_on .delta')).toHaveText('Δ ±0.00');
  await expect(el.locator('.digest')).toHaveText(/push_on 8b661a49c22b9e1a/);

  await close.focus(); // keyboard focus previews too
  await expect(el.locator('.dopt-edge.loop-closure')).toHaveCount(1);
  const before = Number(await num(el, 'd_opt', 'close_loop', 'decision').textContent());
  const after = Number(await num(el, 'd_opt', 'close_loop', 'optimised').textContent());
  expect(after).toBeGreaterThan(before);
  expect([before, after]).toEqual([1312.73, 1424.23]);
  const errBefore = Number(await num(el, 'error', 'close_loop', 'reckoned').textContent());
  const errAfter = Number(await num(el, 'error', 'close_loop', 'optimised').textContent());
  expect(errAfter).toBeLessThan(errBefore);
  expect([errBefore, errAfter]).toEqual([0.84, 0.34]);
  // One name per error, the same in the status line, the bars and their key: the error at the
  // decision is the status line's, and each branch's row starts from it.
  const errDecision = await num(el, 'error', 'close_loop', 'decision').textContent();
  await expect(el.locator('.dopt-status')).toContainText(`trajectory error at the decision ${errDecision} m`);
  await expect(num(el, 'error', 'push_on', 'decision')).toHaveText(errDecision);
  await expect(el.locator('.metric-error .close_loop .delta')).toHaveText(`Δ −${(Number(errDecision) - errAfter).toFixed(2)}`);
  await expect(el.locator('.dopt-bars-key')).toHaveText(
    'at the decisionthe branch, dead-reckoned (the error only)the branch, optimisedΔ: optimised minus at the decision');
  // Which way is better, on every row; what A-opt and E-opt measure, in a line each.
  for (const m of ['log_det', 'd_opt', 'a_opt', 'e_opt']) {
    await expect(el.locator(`.metric-${m} .better`)).toHaveText('↑ higher is better');
  }
  await expect(el.locator('.metric-error .better')).toHaveText('↓ lower is better');
  await expect(el.locator('.dopt-bars-defs')).toContainText('A-opt: n / trace(Ω⁻¹)');
  await expect(el.locator('.dopt-bars-defs')).toContainText('E-opt: the smallest eigenvalue of Ω');

  // Enter takes the branch: the attribute, the pressed state and the event follow.
  // The listener is in place before the key goes down.
  await page.evaluate(() => {
    window.doptBranch = new Promise((resolve) =>
      document.getElementById('dopt').addEventListener('branch', (e) => resolve(e.detail.branch), { once: true }));
  });
  await expect(close).toBeFocused();
  await page.keyboard.press('Enter');
  expect(await page.evaluate(() => window.doptBranch)).toBe('close_loop');
  await expect(close).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#dopt')).toHaveAttribute('branch', 'close_loop');
  expect(page.url()).toContain('dopt.branch=close_loop');
});

test('the criteria and branches save as CSV and JSON, equal to the native --csv and --rows-json', async ({ page }) => {
  const native = (flag) => execFileSync('cargo', ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'd_optimality', '--', flag],
    { encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  const el = await openWidget(page);
  const saved = (ext) => savedFile(page, el.locator(`button.save-${ext}`), new RegExp(`^d-optimality.*\\.${ext}$`));
  const csv = await saved('csv');
  expect(csv).toBe(native('--csv'));
  expect(csv.split('\r\n').map((l) => l.split(',')[0])).toEqual(['state', 'decision', 'push_on', 'close_loop', '']);
  expect(JSON.parse(await saved('json'))).toEqual(JSON.parse(native('--rows-json')));
});

test('the JS API returns the native figures and the golden digests', async ({ page }) => {
  test.setTimeout(300_000); // the first run may build the native example
  const expected = nativeJson().scenario;
  await openWidget(page);
  const got = await page.evaluate(() => {
    const el = document.getElementById('dopt');
    const pick = (v) => Object.fromEntries(
      ['delta_log_det', 'd_opt_before', 'd_opt_after', 'a_opt_after', 'e_opt_after',
        'error_before_m', 'error_after_m', 'digest'].map((k) => [k, v[k]]));
    return {
      scenario: el.scenario(),
      push_on: pick(el.preview('push_on')),
      close_loop: pick(el.take('close_loop')),
    };
  });
  // Bit for bit: JSON numbers from serde_json parse to the same doubles the wasm returns.
  expect(got.scenario).toEqual(expected);
  for (const b of ['push_on', 'close_loop']) {
    expect(Object.keys(got[b]).sort()).toEqual([...SUMMARY_KEYS].sort());
    expect(got[b]).toEqual(expected[b]);
  }

  for (const { name, digest } of golden('dopt.txt')) {
    const d = await page.evaluate(async ([seed, branch]) => {
      const el = document.createElement('d-optimality');
      el.setAttribute('seed', seed);
      document.querySelector('main').append(el);
      await el.whenReady();
      const viaPreview = el.preview(branch).digest;
      const viaTake = el.take(branch).digest;
      el.remove();
      return { viaPreview, viaTake };
    }, [field(name, 'seed'), field(name, 'branch')]);
    expect(d, name).toEqual({ viaPreview: digest, viaTake: digest });
  }
});

test('moving a noise slider by keyboard recomputes the figures', async ({ page }) => {
  const el = await openWidget(page);
  const slider = el.locator('input[name="odometry-sigma"]');
  const logDet = num(el, 'log_det', 'close_loop', 'optimised');
  const start = await logDet.textContent();
  await slider.focus();
  // From the default 0.029 m, four steps of 1 mm.
  for (let i = 0; i < 4; i += 1) await page.keyboard.press('ArrowRight');
  await expect(el.locator('.dopt-slider-value').first()).toHaveText('0.033 m');
  await expect(logDet).not.toHaveText(start);
  // Still the theorem: identical odometry factors, so pushing on leaves Dopt where it was.
  const pushBefore = await num(el, 'd_opt', 'push_on', 'decision').textContent();
  await expect(num(el, 'd_opt', 'push_on', 'optimised')).toHaveText(pushBefore);
  await expect(page.locator('#dopt')).toHaveAttribute('odometry-sigma', '0.033');

  const loop = el.locator('input[name="loop-sigma-theta"]');
  const closeD = num(el, 'd_opt', 'close_loop', 'optimised');
  const d0 = await closeD.textContent();
  await loop.focus();
  await page.keyboard.press('End');
  await expect(closeD).not.toHaveText(d0);
});

test('bad attributes get a note or a clear message, and the widget still works', async ({ page }) => {
  const problems = watch(page);
  await openWidget(page);
  const cases = [
    [{ 'odometry-sigma': 'abc' }, /odometry-sigma="abc" is not a number; using 0\.029/],
    [{ 'odometry-sigma': '-3' }, /odometry-sigma="-3" is outside .*clamped to 0\.005/],
    [{ 'odometry-sigma': 'NaN' }, /odometry-sigma="NaN" is not a number/],
    [{ 'loop-sigma': '7' }, /loop-sigma="7" is outside .*clamped to 1/],
    [{ branch: 'sideways' }, /branch="sideways" is not one of none, push_on, close_loop/],
  ];
  for (const [attrs, message] of cases) {
    const r = await freshWidget(page, attrs);
    expect(r.messages, JSON.stringify(attrs)).toMatch(message);
    expect(r.failed).toBe(false);
    expect(r.nodes).toBeGreaterThan(22);
    expect(r.bars).toBe(5);
    expect(r.preview).toMatch(/^[0-9a-f]{16}$/);
  }
  expect(problems).toEqual([]);
});

test('a malformed g2o upload shows an error naming the line; a good one its criteria', async ({ page }) => {
  const el = await openWidget(page);
  await el.locator('.dopt-g2o summary').click();
  const bad = 'VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 oops 400 0 0 400 0 1111\n';
  await el.locator('input.g2o-file').setInputFiles({ name: 'bad.g2o', mimeType: 'text/plain', buffer: Buffer.from(bad) });
  await expect(el.locator('.g2o-result.error')).toContainText('bad.g2o: g2o line 3');
  await expect(el.locator('.g2o-result')).toHaveAttribute('role', 'alert');

  const good = 'VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 400 0 0 400 0 1111.111111111111\n';
  await el.locator('textarea.g2o-text').fill(good);
  await el.getByRole('button', { name: 'Compute criteria' }).click();
  await expect(el.locator('.g2o-result.ok')).toContainText('2 nodes, 1 edges · log det Ω 18.996 nats');
  await expect(el.locator('svg.g2o-shape')).toBeVisible();
  await expect(el.locator('.g2o-figure figcaption')).toContainText('first vertex (the gauge)');
  await expect(el.locator('svg.g2o-shape path.dopt-edge.odometry')).toHaveAttribute('d', 'M0 0L1 0');

  // A disconnected graph reads fine; the worker's refusal names the node and hides the drawing.
  const disconnected = 'VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 7 2 0 0\nEDGE_SE2 0 1 1 0 0 400 0 0 400 0 400\n';
  const got = await page.evaluate((t) => document.getElementById('dopt').loadG2o(t, 'split.g2o'), disconnected);
  expect(got).toBeNull();
  await expect(el.locator('.g2o-result.error')).toContainText('split.g2o:');
  await expect(el.locator('.g2o-result.error')).toContainText('node 7');
  await expect(el.locator('.g2o-figure')).toBeHidden();
});

/** A g2o file of `n` poses on a square spiral, closing a loop 100 poses back every `every` poses. */
function spiralG2o(n, every) {
  const lines = [];
  const info = '400 0 0 400 0 1111.111111111111';
  let [x, y, theta] = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    lines.push(`VERTEX_SE2 ${i} ${x.toFixed(6)} ${y.toFixed(6)} ${theta.toFixed(6)}`);
    if (i % 25 === 24) theta += Math.PI / 2;
    x += 0.4 * Math.cos(theta);
    y += 0.4 * Math.sin(theta);
  }
  for (let i = 0; i + 1 < n; i++) lines.push(`EDGE_SE2 ${i} ${i + 1} 0.4 0 0 ${info}`);
  for (let i = 100; i < n; i += every) lines.push(`EDGE_SE2 ${i - 100} ${i} 0 0.4 0 ${info}`);
  return `${lines.join('\n')}\n`;
}

test('a graph of thousands of nodes is drawn at once and its criteria, equal to native, computed off the main thread', async ({ page }, testInfo) => {
  const text = spiralG2o(3000, 40);
  const file = testInfo.outputPath('spiral.g2o');
  mkdirSync(testInfo.outputDir, { recursive: true });
  writeFileSync(file, text);
  const want = JSON.parse(execFileSync('cargo', ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'd_optimality', '--', '--g2o', file, '--json'], {
    encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'],
  }));
  const el = await openWidget(page);
  await el.locator('.dopt-g2o summary').click();
  // The file is put in the input from inside the page: Playwright's setInputFiles
  // decodes the file on the page's thread itself (a 200 ms task for 200 KB before the
  // widget sees a byte), which would be measured as the widget's.
  await page.evaluate((text) => { window.g2oFile = new File([text], 'spiral.g2o', { type: 'text/plain' }); }, text);
  // Watch the main thread (a 10 ms timer) and every text the result line shows.
  await page.evaluate(() => {
    const root = document.getElementById('dopt').shadowRoot;
    const out = root.querySelector('.g2o-result');
    const watch = { texts: [], maxGap: 0, last: performance.now(), started: performance.now() };
    watch.timer = setInterval(() => {
      const now = performance.now();
      watch.maxGap = Math.max(watch.maxGap, now - watch.last);
      watch.last = now;
    }, 10);
    // The end is awaited here, in the page: Playwright's polling of a locator runs on
    // the page's thread too, and would be measured as the widget's.
    watch.done = new Promise((resolve) => {
      new MutationObserver(() => {
        watch.texts.push(out.textContent);
        if (out.matches('.ok:not(.busy)') && out.textContent.includes('log det')) resolve();
      }).observe(out, { childList: true, characterData: true, subtree: true });
      setTimeout(resolve, 20_000);
    });
    window.g2oWatch = watch;
    const input = root.querySelector('input.g2o-file');
    const files = new DataTransfer();
    files.items.add(window.g2oFile);
    input.files = files.files;
    input.dispatchEvent(new Event('change'));
  });
  const r = await page.evaluate(async () => {
    const watch = window.g2oWatch;
    await watch.done;
    clearInterval(watch.timer);
    const root = document.getElementById('dopt').shadowRoot;
    return {
      texts: watch.texts,
      maxGap: watch.maxGap,
      ms: performance.now() - watch.started,
      dots: root.querySelector('path.g2o-nodes').getAttribute('d').split('M').length - 1,
      final: root.querySelector('.g2o-result').textContent,
    };
  });
  console.log(`[dopt] 3000-node g2o: criteria in ${r.ms.toFixed(0)} ms, longest main-thread gap ${r.maxGap.toFixed(0)} ms`);
  // The widget prints E-opt to four decimals, or four significant digits when that would read 0.
  const small = (x) => (Math.abs(x) < 1e-3 ? x.toPrecision(4) : x.toFixed(4));
  expect(r.texts.slice(0, 2)).toEqual(['spiral.g2o: reading…', 'spiral.g2o: 3000 nodes, 3072 edges · computing the criteria…']);
  expect(r.dots).toBe(3000);
  expect(r.final).toBe(
    `spiral.g2o: ${want.nodes} nodes, ${want.edges} edges · log det Ω ${want.log_det.toFixed(3)}\u00a0nats · ` +
      `Dopt ${want.d_opt.toFixed(3)} · A-opt ${want.a_opt.toFixed(3)} · E-opt ${small(want.e_opt)}`,
  );
  expect(r.maxGap).toBeLessThan(250); // the page never froze
});

// The street grids of the budgets table (`d_optimality --manhattan NODES EDGES`), timed whole:
// the native process (read, check, factor, four criteria) against the page's loadG2o.
for (const [nodes, edges] of [[3500, 5453], [10000, 20000]]) {
  test(`the ${nodes}-node Manhattan world: the page computes the native criteria, and how long it takes against native`, async ({ page }, testInfo) => {
    test.setTimeout(180_000);
    const run = (args) => execFileSync('cargo', ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'd_optimality', '--', ...args], {
      encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 64 << 20,
    });
    const text = run(['--manhattan', String(nodes), String(edges)]);
    const name = `m${nodes}.g2o`;
    const file = testInfo.outputPath(name);
    mkdirSync(testInfo.outputDir, { recursive: true });
    writeFileSync(file, text);
    const want = JSON.parse(run(['--g2o', file, '--json']));
    // Native and page runs alternate, five of each, so that a swing of this machine's
    // load falls on both sides; each side's best is compared, and each pair's ratio logged.
    await openWidget(page);
    const nativeOnce = () => {
      const start = process.hrtime.bigint();
      execFileSync('target/release/examples/d_optimality', ['--g2o', file, '--json'], { stdio: ['ignore', 'ignore', 'inherit'] });
      return Number(process.hrtime.bigint() - start) / 1e6;
    };
    const pageOnce = () => page.evaluate(async ([text, name]) => {
      const widget = document.getElementById('dopt');
      const start = performance.now();
      await widget.loadG2o(text, name);
      return { ms: performance.now() - start, final: widget.shadowRoot.querySelector('.g2o-result').textContent };
    }, [text, name]);
    const pairs = [];
    let r = null;
    for (let i = 0; i < 5; i++) {
      const native = nativeOnce();
      r = await pageOnce();
      pairs.push({ page: r.ms, native });
    }
    const best = (side) => Math.min(...pairs.map((p) => p[side]));
    console.log(`[dopt] Manhattan ${nodes}: page ${best('page').toFixed(0)} ms, native ${best('native').toFixed(0)} ms (whole process), ` +
      `${(best('page') / best('native')).toFixed(2)} × (best of 5 each, alternating; pair by pair ${pairs.map((p) => (p.page / p.native).toFixed(2)).join(', ')})`);
    const small = (x) => (Math.abs(x) < 1e-3 ? x.toPrecision(4) : x.toFixed(4));
    expect(r.final).toContain(
      `${want.nodes} nodes, ${want.edges} edges · log det Ω ${want.log_det.toFixed(3)}\u00a0nats · ` +
        `Dopt ${want.d_opt.toFixed(3)} · A-opt ${want.a_opt.toFixed(3)} · E-opt ${small(want.e_opt)}`,
    );
  });
}

test('a graph too large to draw still gets its criteria, and says why it is not drawn', async ({ page }) => {
  const el = await openWidget(page);
  await el.locator('.dopt-g2o summary').click();
  const text = spiralG2o(25_000, 5_000);
  await el.locator('input.g2o-file').setInputFiles({ name: 'long.g2o', mimeType: 'text/plain', buffer: Buffer.from(text) });
  await expect(el.locator('.g2o-result.ok:not(.busy)')).toContainText('log det', { timeout: 30_000 });
  await expect(el.locator('.g2o-result')).toContainText('long.g2o: 25000 nodes, 25004 edges (not drawn: more than 20000 nodes)');
  await expect(el.locator('.g2o-figure')).toBeHidden();
});

test('the newest g2o wins: a small graph pasted while a large one computes is the one shown', async ({ page }) => {
  const el = await openWidget(page);
  await el.locator('.dopt-g2o summary').click();
  const final = await page.evaluate(async ([big, small]) => {
    const widget = document.getElementById('dopt');
    // Both jobs finish (in different workers) before the result is read.
    await Promise.all([widget.loadG2o(big, 'big.g2o'), widget.loadG2o(small, 'small.g2o')]);
    return widget.shadowRoot.querySelector('.g2o-result').textContent;
  }, [spiralG2o(3000, 40), 'VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 400 0 0 400 0 1111.111111111111\n']);
  expect(final).toContain('small.g2o: 2 nodes, 1 edges · log det Ω 18.996\u00a0nats');
});

test('at 1200 and 390 px, light and dark, hovering close-loop previews its edge, inside the figure (screenshots kept)', async ({ page }) => {
  mkdirSync('/tmp/shots', { recursive: true });
  for (const scheme of ['light', 'dark']) {
    for (const width of [1200, 390]) {
      await page.emulateMedia({ colorScheme: scheme });
      await page.setViewportSize({ width, height: 900 });
      const el = await openWidget(page);
      await el.locator('button.branch.close_loop').hover();
      await expect(el.locator('.dopt-edge.loop-closure')).toHaveCount(1);
      await expectPicture(page, '#dopt', scheme);
      await el.screenshot({ path: `/tmp/shots/dopt-${width}-${scheme}.png` });
    }
  }
});

test('every slider at either end of its range still computes both branches', async ({ page }) => {
  const problems = watch(page);
  await openWidget(page);
  const results = await page.evaluate(() => {
    const el = document.getElementById('dopt');
    const names = ['odometry-sigma', 'odometry-sigma-theta', 'loop-sigma', 'loop-sigma-theta'];
    const out = [];
    for (const end of ['min', 'max']) {
      for (const n of names) {
        const input = el.shadowRoot.querySelector(`input[name="${n}"]`);
        el.setAttribute(n, input[end]);
      }
      const s = el.scenario();
      out.push({
        end,
        error: el.shadowRoot.querySelector('.dopt-core-error').hidden ? '' : 'shown',
        push: s.push_on.d_opt_after - s.push_on.d_opt_before,
        close: s.close_loop.d_opt_after - s.close_loop.d_opt_before,
      });
    }
    return out;
  });
  for (const r of results) {
    expect(r.error, r.end).toBe('');
    expect(Math.abs(r.push), r.end).toBeLessThan(1e-6 * 1e4);
    expect(r.close, r.end).toBeGreaterThan(0);
  }
  expect(problems).toEqual([]);
});

test('pushing on taken, the chain table and a g2o error naming its line are shown (screenshot kept)', async ({ page }) => {
  mkdirSync('/tmp/shots', { recursive: true });
  await page.setViewportSize({ width: 1200, height: 900 });
  const el = await openWidget(page);
  await el.locator('button.branch.push_on').click();
  await page.mouse.move(0, 0);
  await el.locator('.dopt-worked summary').click();
  await expect(el.locator('.dopt-chains tbody tr')).toHaveCount(4);
  await expect(el.locator('.dopt-worked')).toContainText('adds 9.607 nats');
  await el.locator('.dopt-g2o summary').click();
  await el.locator('textarea.g2o-text').fill('VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0\n');
  await el.getByRole('button', { name: 'Compute criteria' }).click();
  await expect(el.locator('.g2o-result.error')).toContainText('line 2');
  await el.screenshot({ path: '/tmp/shots/dopt-1200-light-push-on-taken.png' });
});
