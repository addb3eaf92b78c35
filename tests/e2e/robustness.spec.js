// <frontier-chaser>'s robustness panel: each failure mode and remedy, set by attribute or
// by the reader's click, gives the native run bit for bit; a blacklisted target is drawn
// crossed out with its reason on focus; the stop line says what is left; the settings go
// into the link; and the ablation table follows them, equal to the native example. (Bad
// robustness attributes are among chaser.spec.js's bad-input cases.)
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { golden, field, robustnessAttributes } from './golden.js';
import { shadow, fresh, mapPixels } from './chaser-page.js';
import { LIMITS } from './limits.js';

const digestOf = (wanted) => golden('robustness.txt').find((g) => g.name === wanted).digest;

function nativeRows(flags) {
  return execFileSync(
    'cargo',
    ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'autonomous_explore', '--', ...flags, '--json'],
    { encoding: 'utf8', timeout: 540_000 },
  ).trim().split('\n').map((l) => JSON.parse(l));
}

/** The runs of the first table `#ablation` computes with `options` among its settings. */
function runsOfTable(page, options) {
  return page.evaluate((wanted) => new Promise((resolve) => {
    document.querySelector('#ablation').addEventListener('computed', (e) => {
      if (Object.entries(wanted).every(([k, v]) => e.detail.options[k] === v)) {
        resolve(e.detail.table.runs.map((r) => ({ policy: r.policy, seed: r.seed, digest: r.digest, stop_reason: r.stop_reason })));
      }
    });
  }), options);
}

test('every failure mode and remedy, set as attributes, gives its native golden digest', async ({ page }) => {
  test.setTimeout(300_000);
  await page.goto('/');
  const entries = golden('robustness.txt');
  expect(entries).toHaveLength(7);
  for (const { name, digest } of entries) {
    await fresh(page, { seed: field(name, 'seed'), policy: field(name, 'policy'), wc: field(name, 'w_c'), attrs: robustnessAttributes(name) });
    const summary = await page.evaluate(() => document.querySelector('#chaser').runToEnd());
    expect(summary.digest, name).toBe(digest);
  }
});

test('a window without the blacklist: the run stalls with the pane still a frontier, and says so', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 2, attrs: { windows: '' } });
  const summary = await page.evaluate(() => document.querySelector('#chaser').runToEnd());
  expect(summary.digest).toBe(digestOf('robustness/policy=utility/seed=2/w_c=0.35/window=on'));
  expect(summary.stop_reason).toBe('stalled');
  expect(summary.frontiers_left).toBeGreaterThan(1);
  expect(summary.blacklisted).toBe(0);
  await expect(shadow(page, 'p.stop-reason')).toHaveText(
    `Stopped: stalled: it kept rescanning the frontier under its wheels (${summary.frontiers_left} frontier regions left).`);
});

test('the reader ticks windows and the blacklist: the pane is crossed out, its reason on focus, the link keeps it', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 2 });
  await shadow(page, 'details.robustness > summary').click();
  await shadow(page, 'input[name=windows]').check();
  await shadow(page, 'input[name=blacklist]').check();
  await expect.poll(() => page.evaluate(() => location.hash)).toContain('chaser.blacklist=true');
  expect(await page.evaluate(() => location.hash)).toContain('chaser.windows=true');
  const summary = await page.evaluate(() => document.querySelector('#chaser').runToEnd());
  expect(summary.digest).toBe(digestOf('robustness/policy=utility/seed=2/w_c=0.35/window=on/blacklist=on'));
  expect(summary.stop_reason).not.toBe('stalled');
  expect(summary.blacklisted).toBeGreaterThan(0);
  const rows = shadow(page, 'ul.listed li');
  await expect(rows).toHaveCount(summary.blacklisted);
  // The crossed-out target is beside a frontier still drawn when the run ends.
  const near = await page.evaluate(() => {
    const el = document.querySelector('#chaser');
    const w = el.run.width;
    const cells = [...el.run.frontierCells()].map((i) => [i % w, Math.floor(i / w)]);
    return el.listed.map(({ target: [x, y] }) => cells.some(([cx, cy]) => (cx - x) ** 2 + (cy - y) ** 2 <= 4 ** 2));
  });
  expect(near).toContain(true);
  // Each listed target is crossed out on the map (its centre in the cross's colour).
  expect((await mapPixels(page)).crossed).toBe(1);
  await rows.first().focus();
  const tooltip = shadow(page, '.tooltip');
  await expect(tooltip).toBeVisible();
  const rule = LIMITS.chaser.robustness.blacklist_rule;
  await expect(tooltip).toHaveText(new RegExp(`^Blacklisted at decision \\d+: chosen ${rule.patience} decisions in a row while the known map `
    + `grew by \\d+ cells? \\(the rule asks for ${rule.min_growth_cells} within ${rule.patience}\\)\\.$`));
  mkdirSync('test-results', { recursive: true });
  await page.locator('#chaser').screenshot({ path: 'test-results/chaser-blacklist.png' });
  // The link carries the panel's settings to a fresh page.
  const link = await page.evaluate(() => location.href);
  const other = await page.context().newPage();
  await other.goto(link);
  const restored = await other.evaluate(async () => {
    const el = document.querySelector('#chaser');
    await el.whenReady();
    const box = (n) => el.shadowRoot.querySelector(`input[name=${n}]`).checked;
    return { windows: box('windows'), blacklist: box('blacklist'), attribute: el.getAttribute('blacklist') };
  });
  expect(restored).toEqual({ windows: true, blacklist: true, attribute: 'true' });
  await other.close();
});

test('the sliders set d_min, inflation, hysteresis and splitting, each starting the run over', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 1, policy: 'nearest' });
  await shadow(page, 'details.robustness > summary').click();
  const slider = shadow(page, 'input[name=d-min]');
  await slider.focus();
  for (let k = 0; k < 5; k++) await slider.press('ArrowRight'); // 5 × 0.1 m
  await expect(shadow(page, 'input[name=d-min] + output')).toHaveText('0.5 m');
  await expect.poll(() => page.evaluate(() => document.querySelector('#chaser').getAttribute('d-min'))).toBe('0.5');
  const summary = await page.evaluate(() => document.querySelector('#chaser').runToEnd());
  expect(summary.digest).toBe(digestOf('robustness/policy=nearest/seed=1/w_c=0.35/d_min=0.5'));
  // Each of the other three: the readout, the attribute, and a run started over.
  for (const [name, presses, text, attribute] of [
    ['inflation', 1, '2 cells (0.30 m)', '2'],
    ['hysteresis', 4, '2.0 bits', '2'],
    ['split-cells', 12, '12 cells', '12'],
  ]) {
    await page.evaluate(() => document.querySelector('#chaser').step(20));
    const input = shadow(page, `input[name=${name}]`);
    await input.focus();
    for (let k = 0; k < presses; k++) await input.press('ArrowRight');
    await expect(shadow(page, `input[name=${name}] + output`)).toHaveText(text);
    await expect.poll(() => page.evaluate((n) => document.querySelector('#chaser').getAttribute(n), name)).toBe(attribute);
    expect(await page.evaluate(() => document.querySelector('#chaser').run.steps()), name).toBe(0);
  }
});

test("the ablation table follows the chaser's robustness settings and equals the native example", async ({ page }) => {
  test.setTimeout(600_000);
  const native = nativeRows(['--window', '--blacklist']);
  expect(native).toHaveLength(30);
  await page.goto('/');
  await fresh(page, { seed: 1 });
  await page.evaluate(() => document.querySelector('#ablation').whenReady());
  const computed = runsOfTable(page, { windows: true, blacklist: true });
  await shadow(page, 'details.robustness > summary').click();
  await shadow(page, 'input[name=windows]').check();
  await shadow(page, 'input[name=blacklist]').check();
  const runs = await computed;
  expect(runs).toEqual(native.map((r) => ({ policy: r.policy, seed: r.seed, digest: r.digest, stop_reason: r.stop_reason })));
  await expect(page.locator('#ablation caption')).toHaveText(/with windows, blacklist on$/);
});

test('a narrow, short sensor set from its sliders gives the native run, and the table follows it', async ({ page }) => {
  test.setTimeout(600_000);
  const native = nativeRows(['--fov', '90', '--range', '3']);
  expect(native).toHaveLength(30);
  await page.goto('/');
  await fresh(page, { seed: 1 });
  await page.evaluate(() => document.querySelector('#ablation').whenReady());
  const computed = runsOfTable(page, { fov_deg: 90, range_m: 3 });
  await shadow(page, 'details.robustness > summary').click();
  for (const [name, presses, text, attribute] of [['fov', 15, '90°', '90'], ['range', 3, '3.0 m', '3']]) {
    const input = shadow(page, `input[name=${name}]`);
    await input.focus();
    for (let k = 0; k < presses; k++) await input.press('ArrowLeft');
    await expect(shadow(page, `input[name=${name}] + output`)).toHaveText(text);
    await expect.poll(() => page.evaluate((n) => document.querySelector('#chaser').getAttribute(n), name)).toBe(attribute);
  }
  const summary = await page.evaluate(() => document.querySelector('#chaser').runToEnd());
  const row = native.find((r) => r.policy === 'utility' && r.seed === 1);
  expect(summary.digest).toBe(row.digest);
  expect(summary.digest).not.toBe(golden('explore.txt').find((g) => g.name.includes('policy=utility/seed=1/')).digest);
  const runs = await computed;
  expect(runs).toEqual(native.map((r) => ({ policy: r.policy, seed: r.seed, digest: r.digest, stop_reason: r.stop_reason })));
  // The link carries the sensor, as it carries every other setting of the panel.
  expect(await page.evaluate(() => location.hash)).toMatch(/chaser\.fov=90.*chaser\.range=3|chaser\.range=3.*chaser\.fov=90/);
});
