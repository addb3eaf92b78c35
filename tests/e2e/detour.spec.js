// End-to-end tests of <disambiguation-detour> on the served chapter page.
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { golden, field } from './golden.js';
import { savedFile } from './saved.js';
import { expectInside, expectPalette, expectPicture } from './picture.js';
import { LIMITS } from './limits.js';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const SHOTS = '/tmp/shots';

/** Opens the page and waits until the figure's widget has started. */
async function openDetour(page) {
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  const el = page.locator('disambiguation-detour#detour');
  await el.scrollIntoViewIfNeeded();
  await page.evaluate(() => document.querySelector('#detour').whenReady());
  return { el, errors };
}

const row = (el, name) => el.locator(`table.candidates tr[data-name="${name}"]`);
const info = (el, name) => row(el, name).locator('[data-metric="info"]');

/** Mounts a fresh widget with the given attributes and returns what it shows. */
async function mount(page, attrs) {
  return page.evaluate(async (attrs) => {
    const el = document.createElement('disambiguation-detour');
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.body.append(el);
    await el.whenReady();
    const before = el.candidates().length;
    [...el.shadowRoot.querySelectorAll('button')].find((b) => b.textContent === 'Step').click();
    const result = {
      messages: el.shadowRoot.querySelector('.messages').textContent,
      candidates: before,
      steps: el.shadowRoot.querySelector('[data-readout="steps"]').textContent,
      noise: el.shadowRoot.querySelector('.noise-value').textContent,
      trialsLabel: el.shadowRoot.querySelector('.trials-button').textContent,
      failed: el.state === 'failed',
    };
    el.remove();
    return result;
  }, attrs);
}

test('the detour widget renders the corridor, the belief and the candidates', async ({ page }) => {
  const { el, errors } = await openDetour(page);
  await expect(el.locator('svg.corridor')).toBeVisible();
  await expect(el.locator('svg.corridor .belief.prior rect')).toHaveCount(2); // two start hypotheses
  await expect(el.locator('svg.corridor .truth-marker')).toHaveCount(1);
  await expect(el.locator('svg.corridor .map-marker')).toHaveCount(1);
  await expect(el.locator('svg.corridor .door').first()).toBeAttached();
  await expect(el.locator('[data-readout="entropy"]')).toHaveText('1.000');
  await expect(el.locator('table.candidates tbody tr')).toHaveCount(7);
  await expect(el.locator('tr[data-argmax="true"]')).toHaveAttribute('data-name', 'alcove_detour');
  expect(errors).toEqual([]);
});

test('every whole-spacing candidate reads 0.000 bits and the alcove more', async ({ page }) => {
  const { el } = await openDetour(page);
  const list = await el.evaluate((e) => e.candidates());
  const whole = list.filter((c) => c.whole_spacings);
  expect(whole.length).toBeGreaterThanOrEqual(5);
  for (const c of whole) await expect(info(el, c.name), c.name).toHaveText('0.000');
  const alcove = Number(await info(el, 'alcove_detour').textContent());
  expect(alcove).toBeGreaterThan(0);
  expect(alcove).toBeCloseTo(list.find((c) => c.name === 'alcove_detour').info_bits, 3);
});

test('the noise slider moves the alcove bits, and past the flip point the argmax', async ({ page }) => {
  const { el } = await openDetour(page);
  const slider = el.locator('input[type="range"]');
  const before = await info(el, 'alcove_detour').textContent();
  await slider.focus();
  for (let i = 0; i < 4; i++) await slider.press('ArrowRight');
  await expect(el.locator('.noise-value')).toHaveText('0.120');
  await expect(info(el, 'alcove_detour')).not.toHaveText(before);
  const flip = await page.evaluate(async () => (await import('/widgets/core.js')).loadCore().then((c) => c.detourFlipNoise()));
  expect(flip).toBeCloseTo(0.2544, 3);
  await slider.fill('0.25');
  await expect(el.locator('tr[data-argmax="true"]')).toHaveAttribute('data-name', 'alcove_detour');
  await slider.fill('0.255');
  await expect(el.locator('tr[data-argmax="true"]')).toHaveAttribute('data-name', 'direct_to_goal');
  for (const c of await el.evaluate((e) => e.candidates())) {
    if (c.whole_spacings) await expect(info(el, c.name)).toHaveText('0.000');
  }
  await expect(page).toHaveURL(/detour\.noise=0\.255/);
});

test('runTrials(200) reproduces the golden digests and the native example', async ({ page }) => {
  test.setTimeout(300_000);
  const { el } = await openDetour(page);
  const got = await el.evaluate((e) => e.runTrials(200));
  expect(got.noise).toBe(0.1);
  // The chapter's 200-trial batches (the lookahead's entries name a layout and run 50).
  const expected = golden('detour.txt').filter((g) => field(g.name, 'noise') === '0.1' && !g.name.includes('layout='));
  expect(expected).toHaveLength(2);
  for (const g of expected) {
    const p = got.policies.find((x) => x.policy === field(g.name, 'policy'));
    expect(p.digest, g.name).toBe(g.digest);
    expect(p.trials).toBe(200);
  }
  expect(got.policies.map((p) => p.policy)).toEqual(['entropy_greedy', 'goal_greedy', 'pomcp']);
  expect(got.policies.find((p) => p.policy === 'entropy_greedy').success_rate).toBe(0.975);
  expect(got.policies.find((p) => p.policy === 'goal_greedy').success_rate).toBe(0.475);

  // The native example, same flags: the same figures and digests, number for number.
  const json = execFileSync(
    'cargo',
    ['run', '-q', '--release', '-p', 'ch24_explore', '--example', 'disambiguation_detour', '--',
      '--trials', '200', '--noise', '0.1', '--json'],
    { cwd: ROOT, encoding: 'utf8', timeout: 280_000 },
  );
  const native = JSON.parse(json);
  expect(got.noise).toBe(native.noise);
  for (const n of native.policies) {
    const p = got.policies.find((x) => x.policy === n.policy);
    expect([p.trials, p.success_rate, p.digest, p.mean_steps]).toEqual([n.trials, n.success_rate, n.digest, n.mean_steps]);
  }
  const shown = await el.evaluate((e) => e.candidates());
  expect(shown.map((c) => c.name)).toEqual(native.candidates.map((c) => c.name));
  shown.forEach((c, i) => expect(c.info_bits).toBe(native.candidates[i].info_bits));

  // The button shows both success rates and digests.
  await el.locator('.trials-button').click();
  await expect(el.locator('table.trials tr[data-policy="entropy_greedy"] [data-field="success"]')).toHaveText('97.5 %');
  await expect(el.locator('table.trials tr[data-policy="goal_greedy"] [data-field="digest"]')).toHaveText(
    expected.find((g) => g.name.includes('goal_greedy')).digest,
  );
});

test('the page keeps drawing frames while a trial batch runs', async ({ page }) => {
  const { el } = await openDetour(page);
  const r = await el.evaluate(async (e) => {
    // Warm the worker first: its start-up (fetching and compiling the wasm) is not the batch.
    await e.runTrials(1);
    const stamps = [];
    let on = true;
    const loop = (t) => { stamps.push(t); if (on) requestAnimationFrame(loop); };
    requestAnimationFrame(loop);
    let timers = 0;
    const timer = setInterval(() => timers++, 20);
    const started = performance.now();
    const pending = e.runTrials(1000);
    const statusWhileRunning = e.shadowRoot.querySelector('.trials-status').textContent;
    const summary = await pending;
    const elapsed = performance.now() - started;
    on = false;
    clearInterval(timer);
    const gaps = stamps.slice(1).map((t, i) => t - stamps[i]);
    return { elapsed, frames: stamps.length, maxGap: Math.max(...gaps), timers, statusWhileRunning, n: summary.policies[0].trials };
  });
  console.log(`1000 × 2 trials: ${r.elapsed.toFixed(0)} ms, ${r.frames} frames, longest gap ${r.maxGap.toFixed(0)} ms`);
  expect(r.n).toBe(1000);
  expect(r.statusWhileRunning).toContain('running');
  // The batch ran in the worker: frames kept coming, none held up by the batch.
  expect(r.frames).toBeGreaterThan(3);
  expect(r.maxGap).toBeLessThan(250);
  expect(r.timers).toBeGreaterThan(1);
});

test('Run with reduced motion steps at once to the end, with step and done events', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  const { el } = await openDetour(page);
  const events = await el.evaluate((e) => {
    const seen = { step: 0, done: null };
    e.addEventListener('step', () => seen.step++);
    e.addEventListener('done', (ev) => (seen.done = ev.detail));
    [...e.shadowRoot.querySelectorAll('button')].find((b) => b.textContent === 'Run').click();
    return seen;
  });
  expect(events.step).toBeGreaterThan(0);
  expect(events.done).not.toBeNull();
  expect(events.done.steps).toBe(events.step);
  await expect(el.locator('[data-readout="outcome"]')).toContainText(/^(success|failure):/);
  await expect(el.locator('svg.corridor .belief.posterior rect').first()).toBeAttached();
  await expect(el.getByRole('button', { name: 'Step' })).toBeDisabled();
  await el.getByRole('button', { name: 'Reset' }).click();
  await expect(el.locator('[data-readout="steps"]')).toHaveText('0');
});

test('Run animates the episode one decision at a time until done', async ({ page }) => {
  const { el } = await openDetour(page);
  await el.evaluate((e) => {
    const times = [];
    e.addEventListener('step', () => times.push(performance.now()));
    window.detourDone = new Promise((resolve) => e.addEventListener('done', (ev) => resolve({ times, outcome: ev.detail })));
  });
  await el.getByRole('button', { name: 'Run', exact: true }).click();
  const { times, outcome } = await page.evaluate(() => window.detourDone);
  expect(times.length).toBe(outcome.steps);
  if (times.length > 1) expect(times[1] - times[0]).toBeGreaterThan(300); // animated, not instant
  expect(outcome.distance_to_goal_m).toBeGreaterThanOrEqual(0);
  await expect(el.locator('[data-readout="outcome"]')).toContainText(/^(success|failure):/);
});

test('bad attributes give a clamp note or a clear message and still a working widget', async ({ page }) => {
  await openDetour(page);
  const { noise, policy, trials } = LIMITS.detour;
  const shown = (x) => x.toFixed(3);
  const cases = [
    [{ noise: 'abc' }, `noise="abc" is not a number; using ${noise.default}`, shown(noise.default)],
    [{ noise: '-3' }, `clamped to ${noise.min}`, shown(noise.min)],
    [{ noise: 'NaN' }, 'noise="NaN" is not a number', shown(noise.default)],
    [{ policy: 'random' }, `policy="random" is not one of ${policy.values.join(', ')}`, shown(noise.default)],
    [{ trials: '0' }, `trials="0" is outside ${trials.min}–${trials.max}; clamped to ${trials.min}`, shown(noise.default)],
  ];
  for (const [attrs, message, noiseShown] of cases) {
    const r = await mount(page, attrs);
    expect(r.failed, JSON.stringify(attrs)).toBe(false);
    expect(r.messages).toContain(message);
    expect(r.noise).toBe(noiseShown);
    expect(r.candidates).toBeGreaterThan(0);
    expect(r.steps).toBe('1');
  }
  expect((await mount(page, { trials: '0' })).trialsLabel).toBe('Run 1 trial');
  // The API refuses a zero-trial batch with the core's message.
  const err = await page.evaluate(() => document.querySelector('#detour').runTrials(0).catch((e) => e.message));
  expect(err).toContain('a trial batch needs at least one trial');
});

/** The belief histogram as drawn (its bars' heights) beside the session's belief. */
const beliefDrawn = (el) => el.evaluate((e) => {
  const bars = [...e.shadowRoot.querySelectorAll('g.belief rect')].map((r) => Number(r.getAttribute('height')));
  const belief = Array.from(e.session.belief());
  return { bars, shown: belief.filter((p) => p >= 1e-4) };
});

/** The drawn bars are the belief's cells above 1e-4, each as tall as its probability. */
function expectBeliefDrawn({ bars, shown }) {
  expect(bars.length).toBe(shown.length);
  expect(bars.length).toBeGreaterThan(1);
  const scale = bars[0] / shown[0]; // the histogram's height for p = 1
  bars.forEach((b, i) => expect(b).toBeCloseTo(shown[i] * scale, 6));
}

for (const width of [1200, 390]) {
  for (const scheme of ['light', 'dark']) {
    test(`at ${width} px in the ${scheme} palette the belief, a step and a trial batch are drawn (screenshots kept)`, async ({ page }) => {
      mkdirSync(SHOTS, { recursive: true });
      await page.setViewportSize({ width, height: 1000 });
      await page.emulateMedia({ colorScheme: scheme });
      const { el, errors } = await openDetour(page);
      await expectPicture(page, '#detour', scheme);
      const start = await beliefDrawn(el);
      expectBeliefDrawn(start);
      await page.locator('#detour-figure').screenshot({ path: `${SHOTS}/detour-${width}-${scheme}-start.png` });
      await el.getByRole('button', { name: 'Step' }).click();
      await expect(el.locator('[data-readout="steps"]')).toHaveText('1');
      const stepped = await beliefDrawn(el);
      expectBeliefDrawn(stepped);
      expect(stepped.shown).not.toEqual(start.shown); // the step's observation reshaped it
      const summary = await el.evaluate((e) => e.runTrials(200));
      await el.locator('table.trials').waitFor();
      const policies = summary.policies.map((p) => p.policy);
      expect(policies.length).toBeGreaterThan(1);
      await expect(el.locator('table.trials tbody tr')).toHaveCount(policies.length);
      await el.getByRole('button', { name: 'Step' }).focus();
      expect(await el.evaluate((e) => e.shadowRoot.activeElement?.textContent)).toBe('Step');
      await expectPalette(page, '#detour', scheme);
      await expectInside(page, '#detour');
      expect(errors).toEqual([]);
      await page.locator('#detour-figure').screenshot({ path: `${SHOTS}/detour-${width}-${scheme}.png` });
    });
  }
}

test('at 390 px the trial batch\'s table stays inside the widget\'s frame', async ({ page }) => {
  // The five-column table (its digest column) is wider than the frame at 390 px: it scrolls
  // inside the frame, as the candidates table does, and never widens the page.
  await page.setViewportSize({ width: 390, height: 1000 });
  const { el } = await openDetour(page);
  await expectInside(page, '#detour');
  await el.evaluate((e) => e.runTrials(20));
  await el.locator('table.trials').waitFor();
  await expectInside(page, '#detour');
});

test('on the two-away corridor runTrials(50) gives the lookahead golden digests and the native example', async ({ page }) => {
  test.setTimeout(300_000);
  const { el } = await openDetour(page);
  await el.locator('select[name="layout"]').selectOption('two_away');
  await expect(page).toHaveURL(/detour\.layout=two_away/);
  const got = await el.evaluate((e) => e.runTrials(50));
  expect(got.layout).toBe('two_away');
  const expected = golden('detour.txt').filter((g) => g.name.includes('layout=two_away'));
  expect(expected).toHaveLength(2);
  for (const g of expected) {
    const p = got.policies.find((x) => x.policy === field(g.name, 'policy'));
    expect(p.digest, g.name).toBe(g.digest);
  }
  const json = execFileSync(
    'cargo',
    ['run', '-q', '--release', '-p', 'ch24_explore', '--example', 'disambiguation_detour', '--',
      '--trials', '50', '--layout', 'two_away', '--policy', 'pomcp', '--json'],
    { cwd: ROOT, encoding: 'utf8', timeout: 280_000 },
  );
  const [n] = JSON.parse(json).policies;
  const p = got.policies.find((x) => x.policy === 'pomcp');
  expect([p.trials, p.success_rate, p.digest, p.mean_steps]).toEqual([n.trials, n.success_rate, n.digest, n.mean_steps]);
  // The batches save as CSV and JSON: the native --csv and --trials-json, byte for byte and value for value.
  const native = (flag) => execFileSync('cargo', ['run', '-q', '--release', '-p', 'ch24_explore', '--example',
    'disambiguation_detour', '--', '--trials', '50', '--layout', 'two_away', flag], { cwd: ROOT, encoding: 'utf8', timeout: 280_000 });
  const saved = (ext) => savedFile(page, el.locator(`button.save-${ext}`), new RegExp(`^disambiguation-detour.*layout=two_away.*\\.${ext}$`));
  expect(await saved('csv')).toBe(native('--csv'));
  expect(JSON.parse(await saved('json'))).toEqual(JSON.parse(native('--trials-json')));
  // Every first move on this corridor is worth 0 bits; with the lookahead chosen the root values show.
  await el.locator('select[name="policy"]').selectOption('pomcp');
  const cells = el.locator('td[data-field="lookahead"]');
  await expect(el.locator('tr[data-name="alcove_detour"] td[data-field="lookahead"]')).not.toHaveText('—');
  expect(await cells.count()).toBeGreaterThan(2);
});
