// <frontier-chaser> on the served chapter page: it plays by itself, w_C re-scores the
// candidates and tips the choice past its crossover, nearest-frontier chooses the frontier
// under its wheels, runToEnd() is the native run bit for bit, bad attributes are
// reported, and the median frame stays inside 4 ms.
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { golden, field } from './golden.js';
import { chaser, shadow, fresh, timeFrames, mapPixels } from './chaser-page.js';
import { expectPicture } from './picture.js';
import { savedFile } from './saved.js';
import { LIMITS } from './limits.js';

const { w_c: wc, policy: policies, robustness } = LIMITS.chaser;

const rows = (page) =>
  page.evaluate(() =>
    document.querySelector('#chaser').decision().candidates.map((c) => ({
      target: c.target.join(','), I: c.info_bits, C: c.cost_m, U: c.utility, chosen: c.chosen,
    })),
  );

test('the default run plays by itself: the distance readout grows', async ({ page }) => {
  await page.goto('/');
  await chaser(page).scrollIntoViewIfNeeded();
  const distance = shadow(page, 'output.distance');
  await expect(distance).toHaveText(/m$/);
  const first = Number(await distance.getAttribute('data-value'));
  await expect.poll(async () => Number(await distance.getAttribute('data-value')), { timeout: 10_000 })
    .toBeGreaterThan(first + 1);
  await expect(shadow(page, 'tbody tr').first()).toBeVisible();
  await expect(shadow(page, 'button.play')).toHaveText('Pause');
});

/** The w_C at which the argmax of U = I − w_C·C first moves away from `rows`' winner. */
function crossover(rows, from) {
  const best = (w) => rows.reduce((b, r, i) => (r.I - w * r.C > rows[b].I - w * rows[b].C ? i : b), 0);
  const winner = best(from);
  for (let w = from; w <= wc.max + 1e-9; w += wc.step) {
    const x = Math.round(w * 100) / 100;
    if (best(x) !== winner) return { w: x, before: rows[winner].target, after: rows[best(x)].target };
  }
  return null;
}

test('moving w_C re-scores the same candidates, and past the crossover the choice changes', async ({ page }) => {
  await page.goto('/');
  // Seed 3, step 2: the first decision with more than one candidate. Up to here the run
  // does not depend on w_C (one candidate each time), so every w_C replays to this map.
  await fresh(page, { seed: 3 });
  await shadow(page, 'button.step').click();
  await shadow(page, 'button.step').click();
  const base = await rows(page);
  expect(base.length).toBeGreaterThan(1);
  const flip = crossover(base, 0.35);
  expect(flip, 'the cost weight tips this decision somewhere in 0–2').not.toBeNull();
  // Our apartment's crossover sits higher than the chapter's "about 0.9" (docs/frontier-chaser.md).
  expect(flip.w).toBeGreaterThan(0.9);
  expect(base.find((r) => r.chosen).target).toBe(flip.before);

  // Keyboard: four notches of 0.05 take w_C to 0.55; I and C stay, U is re-scored.
  const slider = shadow(page, 'input[name="w-c"]');
  await slider.focus();
  for (let i = 0; i < 4; i++) await slider.press('ArrowRight');
  await expect(shadow(page, 'output.wc-value')).toHaveText('0.55');
  // The slider's re-score is queued, so intermediate notches may land first: wait for the
  // table to show the 0.55 weights (every U re-scored), then check every row exactly.
  const scoredAt = (list, w) => list.every((r) => Math.abs(r.U - (r.I - w * r.C)) < 1e-9);
  await expect.poll(async () => scoredAt(await rows(page), 0.55)).toBe(true);
  const at055 = await rows(page);
  const byTarget = (list) => Object.fromEntries(list.map((r) => [r.target, r]));
  for (const r of base) {
    const now = byTarget(at055)[r.target];
    expect(now.I).toBe(r.I); // same map, same expected bits
    expect(now.C).toBe(r.C); // same path costs
    expect(now.U).toBeCloseTo(r.I - 0.55 * r.C, 9);
  }

  // Fill: just below the crossover the informative candidate still wins; at it, the cheap one.
  const below = Math.round((flip.w - 0.05) * 100) / 100;
  await slider.fill(String(below));
  await expect.poll(async () => (await rows(page))[0].U).toBeCloseTo(
    byTarget(base)[flip.before].I - below * byTarget(base)[flip.before].C, 9);
  expect((await rows(page)).find((r) => r.chosen).target).toBe(flip.before);
  await slider.fill(String(flip.w));
  await expect.poll(async () => (await rows(page)).find((r) => r.chosen).target).toBe(flip.after);
  expect(byTarget(base)[flip.after].C).toBeLessThan(byTarget(base)[flip.before].C);
  await expect(shadow(page, 'tbody tr.chosen td').nth(1)).toHaveText(flip.after.replace(',', ', '));
  // The slider reached the link.
  expect(await chaser(page).getAttribute('w-c')).toBe(String(flip.w));
  expect(page.url()).toContain(`chaser.w-c=${flip.w}`);
});

test('switching to nearest: it picks the frontier under its wheels and rescans in place', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 8 });
  await shadow(page, 'select[name="policy"]').selectOption('nearest');
  await expect(shadow(page, 'select[name="policy"]')).toHaveValue('nearest');
  // Walk the run until a mid-run step is an in-place rescan: the chosen frontier is the
  // cell under the wheels (C ≈ 0), so steps advance while the distance does not.
  const found = await page.evaluate(async () => {
    const el = document.querySelector('#chaser');
    const readout = (k) => el.shadowRoot.querySelector(`output.${k}`).dataset.value;
    for (let i = 0; i < 400; i++) {
      const before = { distance: readout('distance'), steps: Number(readout('steps')) };
      await el.step(1);
      const last = el.trace[el.trace.length - 1];
      if (last.stalled && last.step > 1) {
        return {
          before,
          after: { distance: readout('distance'), steps: Number(readout('steps')) },
          chosenCost: el.decision().candidates[0].cost_m,
        };
      }
    }
    return null;
  });
  expect(found, 'an in-place rescan mid-run').not.toBeNull();
  expect(found.after.steps).toBe(found.before.steps + 1);
  expect(found.after.distance).toBe(found.before.distance);
  expect(found.chosenCost).toBeLessThan(0.16); // at most one cell: C ≈ 0
  const counts = await page.evaluate(async () => {
    const { loadCore } = await import('/widgets/core.js');
    const core = await loadCore();
    const count = (policy) => {
      const run = new core.ExplorationRun(8, policy, 0.35);
      while (run.step());
      const n = run.traceFrom(2).filter((t) => t.stalled).length;
      run.free();
      return n;
    };
    return { nearest: count('nearest'), utility: count('utility') };
  });
  console.log(`[chaser] in-place rescans after step 1, seed 8: nearest ${counts.nearest}, utility ${counts.utility}`);
  expect(counts.nearest).toBeGreaterThan(0);
});

test('runToEnd() equals the native run for seeds 1–3 under every policy', async ({ page }) => {
  test.setTimeout(600_000);
  // The native example's --json rows (built once; cached by cargo afterwards).
  const native = execFileSync(
    'cargo',
    ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'autonomous_explore', '--', '--seeds', '3', '--json'],
    { encoding: 'utf8', timeout: 540_000 },
  ).trim().split('\n').map((l) => JSON.parse(l));
  expect(native).toHaveLength(9);
  await page.goto('/');
  const goldens = golden('explore.txt');
  for (const { name, digest } of goldens) {
    const [policy, seed, wc] = [field(name, 'policy'), field(name, 'seed'), field(name, 'w_c')];
    await fresh(page, { seed, policy, wc });
    const summary = await page.evaluate(() => document.querySelector('#chaser').runToEnd());
    expect(summary.digest, name).toBe(digest);
    const row = native.find((r) => r.policy === policy && r.seed === Number(seed));
    expect(summary, name).toEqual(row);
    await expect(shadow(page, 'p.stop-reason')).toBeVisible();
  }
});

test('the decision log saves as CSV and JSON, equal to the native --log-csv and --log-json', async ({ page }) => {
  test.setTimeout(300_000);
  const native = (flag) => execFileSync('cargo',
    ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'autonomous_explore', '--', flag, '--seed', '2', '--policy', 'nearest'],
    { encoding: 'utf8', timeout: 240_000 });
  await page.goto('/');
  await fresh(page, { seed: 2, policy: 'nearest' });
  await page.evaluate(() => document.querySelector('#chaser').runToEnd());
  const saved = (ext) => savedFile(page, shadow(page, `button.save-${ext}`), `frontier-chaser_seed=2_policy=nearest_w-c=0.35.${ext}`);
  const csv = await saved('csv');
  expect(csv).toBe(native('--log-csv'));
  expect(csv.split('\r\n')[0]).toBe('decision,step,distance_m,x_m,y_m,heading_rad,target_x,target_y,info_bits,cost_m,graph_gain,utility,cleared_bits,cells_resolved,stop');
  expect(csv.trimEnd().split('\r\n').at(-1)).toMatch(/,[a-z_]+$/); // the last decision names its stop
  expect(JSON.parse(await saved('json'))).toEqual(JSON.parse(native('--log-json')));
});

test('compare mode draws each policy and marks where the curves cross; the finder lists what --exercise-5 lists', async ({ page }) => {
  test.setTimeout(300_000);
  await page.goto('/');
  await fresh(page, { seed: 4 });
  await shadow(page, 'details.compare summary').click();
  await shadow(page, 'button.compare-run').click();
  await expect(shadow(page, '.compare-line')).toHaveCount(2);
  const c = await page.evaluate(() => document.querySelector('#chaser').compare());
  expect(c.runs.map((r) => r.policy)).toEqual(['nearest', 'utility']);
  expect(c.crossings.length).toBeGreaterThan(0);
  await expect(shadow(page, '.compare-crossing')).toHaveCount(c.crossings.length);
  await expect(shadow(page, '.compare-crossings')).toContainText(`${c.crossings[0].distance_m.toFixed(1)} m (${c.crossings[0].leader} ahead)`);
  // Each line is its policy's run: its last point is the run's end.
  const end = await page.evaluate(() => {
    const el = document.querySelector('#chaser');
    return el.runToEnd().then((s) => s.total_distance_m);
  });
  expect(c.runs[1].trace.at(-1).distance_m).toBe(end);

  const native = execFileSync('cargo',
    ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'autonomous_explore', '--', '--exercise-5', '--json'],
    { encoding: 'utf8', timeout: 240_000 }).trim().split('\n').map((l) => JSON.parse(l));
  const wins = await page.evaluate(() => document.querySelector('#chaser').findGreed());
  expect(wins).toEqual(native);
  await expect(shadow(page, '.finder-list li')).toHaveCount(native.length);
  await shadow(page, '.finder-list button.finder-pick').first().click();
  await expect(page.locator('#chaser')).toHaveAttribute('seed', String(native[0].seed));
  await expect(page.locator('#chaser')).toHaveAttribute('w-c', String(native[0].w_c));
});

test('the done and decision events carry the summary and the candidates', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 2 });
  const got = await page.evaluate(async () => {
    const el = document.querySelector('#chaser');
    const decisions = [];
    el.addEventListener('decision', (e) => decisions.push(e.detail));
    const done = new Promise((resolve) => el.addEventListener('done', (e) => resolve(e.detail.summary), { once: true }));
    const summary = await el.runToEnd();
    return { summary, fromEvent: await done, decisions: decisions.length, first: decisions[0] };
  });
  expect(got.fromEvent).toEqual(got.summary);
  expect(got.decisions).toBeGreaterThan(10);
  expect(got.first.candidates[0]).toHaveProperty('utility');
  // The robot localizes ideally: no pose graph, so no graph term, and it says so.
  expect(got.first.candidates.map((c) => c.graph_gain)).toEqual(got.first.candidates.map(() => null));
  expect(got.first.chosen).toBe(0);
});

for (const [attr, value, expected] of [
  ['w-c', 'abc', `w-c="abc" is not a number; using ${wc.default}`],
  ['w-c', '-3', `w-c="-3" is outside ${wc.min}–${wc.max}; clamped to ${wc.min}`],
  ['seed', '1e99', 'seed="1e99" is outside'],
  ['policy', 'random', `policy="random" is not one of ${policies.values.join(', ')}`],
  ['inflation', '9', `inflation="9" is outside ${robustness.inflation.min}–${robustness.inflation.max}; clamped to ${robustness.inflation.max}`],
  ['d-min', 'far', `d-min="far" is not a number; using ${robustness.d_min.default}`],
  ['split-cells', '2.5', `split-cells="2.5" is not a whole number; using ${robustness.split_cells.default}`],
]) {
  test(`bad input ${attr}="${value}" gives a visible message and a working widget`, async ({ page }) => {
    await page.goto('/');
    const state = await page.evaluate(async ([attr, value]) => {
      const el = document.createElement('frontier-chaser');
      el.setAttribute(attr, value);
      document.body.append(el);
      el.scrollIntoView();
      await el.whenReady();
      await el.step(5);
      return {
        messages: el.shadowRoot.querySelector('.messages').textContent,
        steps: el.shadowRoot.querySelector('output.steps').textContent,
        candidates: el.decision() !== null,
        state: el.state,
      };
    }, [attr, value]);
    expect(state.messages).toContain(expected);
    expect(state.state).toBe('ready');
    expect(state.steps).toBe('5');
    expect(state.candidates).toBe(true);
  });
}

test('an unparseable seed typed in the field is refused with a note, the run kept', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 3 });
  await shadow(page, 'input[name="seed"]').fill('1.5');
  await shadow(page, 'input[name="seed"]').press('Enter');
  await expect(shadow(page, 'p.seed-note')).toContainText('not a whole number');
  expect(await page.evaluate(() => document.querySelector('#chaser').run.seed)).toBe(3);
  await shadow(page, 'button.new-seed').click();
  await expect.poll(() => page.evaluate(() => document.querySelector('#chaser').run.seed)).not.toBe(3);
});

test('a candidate row on keyboard focus highlights its target and shows I, C, U', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 1 });
  await shadow(page, 'button.step').click();
  await shadow(page, 'button.step').click();
  const row = shadow(page, 'tbody tr').nth(1);
  await row.focus();
  await expect(row).toHaveClass(/highlight/);
  const tip = shadow(page, '.tooltip');
  await expect(tip).toBeVisible();
  await expect(tip).toContainText(/I = .*\sbits · C = .*\sm · U = /);
  await page.keyboard.press('Tab');
  await expect(shadow(page, 'tbody tr').nth(2)).toHaveClass(/highlight/);
  await expect(row).not.toHaveClass(/highlight/);
});

test('hovering a candidate target on the map shows its I, C, U', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 1 });
  await shadow(page, 'button.step').click();
  await shadow(page, 'button.step').click();
  const target = await page.evaluate(() => document.querySelector('#chaser').decision().candidates[1].target);
  await page.setViewportSize({ width: 1200, height: 1100 });
  await shadow(page, 'canvas.map').scrollIntoViewIfNeeded();
  const box = await shadow(page, 'canvas.map').boundingBox();
  await page.mouse.move(box.x + ((target[0] + 0.5) / 80) * box.width, box.y + ((target[1] + 0.5) / 60) * box.height);
  await expect(shadow(page, '.tooltip')).toBeVisible();
  await expect(shadow(page, '.tooltip')).toContainText('#2');
  await expect(shadow(page, 'tbody tr').nth(1)).toHaveClass(/highlight/);
  await page.mouse.move(box.x - 20, box.y - 20);
  await expect(shadow(page, '.tooltip')).toBeHidden();
});

// A frame is the steps the speed asks for plus the draw; 60 steps/s is a brisk default,
// 200 the top of the speed slider. The ablation table below the chaser fills its first
// table in two Web Workers when it comes into view; on a two-core machine they take both
// cores, so the frames are timed once it has (the page's responsiveness while it computes
// is measured in stopping.spec.js).
for (const speed of [60, 200]) {
  test(`the median frame (steps + draw) at ${speed} steps/s takes at most 4 ms`, async ({ page }) => {
    await page.goto('/');
    await chaser(page).scrollIntoViewIfNeeded();
    const stats = await timeFrames(page, { speed });
    console.log(`[chaser] frame at ${speed} steps/s: ${stats.n} frames, median ${stats.median.toFixed(2)} ms, 95th ${stats.p95.toFixed(2)} ms`);
    // At the top speed a loaded machine's long frames take many steps each, so the run
    // can end in fewer frames; enough of them still to speak of a median.
    expect(stats.n).toBeGreaterThan(speed === 60 ? 100 : 20);
    expect(stats.median).toBeLessThanOrEqual(4);
  });
}

// The budget itself (wasm ÷ native) is measured by scripts/budgets.mjs, where nothing else
// shares the cores; this test checks that the state it times is a fair one to time.
test('the timed mid-run decision, decided again and again, decides the same and leaves the run as it was', async ({ page }) => {
  await page.goto('/');
  const ms = await page.evaluate(async () => {
    const { loadCore } = await import('/widgets/core.js');
    const core = await loadCore();
    // The state scripts/budgets.mjs and the native bench time: seed 1, utility, 150 steps.
    const run = new core.ExplorationRun(1, 'utility', 0.35);
    run.stepMany(150);
    const before = { digest: run.digest(), steps: run.steps(), distance: run.distanceM() };
    const decided = run.decide();
    const counts = new Set();
    counts.add(run.decideCount());
    for (let i = 0; i < 50; i++) counts.add(run.decideCount());
    const samples = [];
    for (let k = 0; k < 15; k++) {
      const t0 = performance.now();
      for (let i = 0; i < 100; i++) counts.add(run.decideCount());
      samples.push((performance.now() - t0) / 100);
    }
    const after = { digest: run.digest(), steps: run.steps(), distance: run.distanceM() };
    const again = run.decide();
    run.free();
    samples.sort((a, b) => a - b);
    return {
      before, after, counts: [...counts], candidates: decided.candidates.length,
      first: decided.candidates, last: again.candidates,
      median: samples[samples.length >> 1], min: samples[0],
    };
  });
  console.log(`[chaser] wasm decision mid-run (${ms.candidates} candidates): median ${(ms.median * 1000).toFixed(1)} µs, min ${(ms.min * 1000).toFixed(1)} µs`);
  expect(ms.candidates).toBeGreaterThan(1);
  // 1,551 decisions on the one state: every one counts the first decision's candidates ...
  expect(ms.counts).toEqual([ms.candidates]);
  // ... none of them moved the run, and the last is the first, candidate for candidate.
  expect(ms.after).toEqual(ms.before);
  expect(ms.last).toEqual(ms.first);
});

test('with reduced motion it does not play by itself but shows the first decision', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto('/');
  await chaser(page).scrollIntoViewIfNeeded();
  await expect(shadow(page, 'tbody tr').first()).toBeVisible();
  await expect(shadow(page, 'button.play')).toHaveText('Play');
  await page.waitForTimeout(800);
  await expect(shadow(page, 'output.steps')).toHaveText('0');
  await shadow(page, 'button.play').click();
  await expect.poll(async () => Number(await shadow(page, 'output.steps').getAttribute('data-value'))).toBeGreaterThan(3);
});

test('the map view is rebuilt after wasm memory grows', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 1 });
  const result = await page.evaluate(async () => {
    const el = document.querySelector('#chaser');
    const { loadCore } = await import('/widgets/core.js');
    const core = await loadCore();
    const before = el.logOdds();
    const pages = el.memory.buffer.byteLength;
    const keep = [];
    while (el.memory.buffer.byteLength === pages) keep.push(new core.ExplorationRun(1, 'utility', 0.35));
    const detached = before.length; // a detached view reads as empty
    await el.step(3);
    const after = el.logOdds();
    const known = after.filter((l) => l !== 0).length;
    for (const r of keep) r.free();
    return { detached, length: after.length, same: after.buffer === el.memory.buffer, known };
  });
  expect(result.detached).toBe(0);
  expect(result.length).toBe(80 * 60);
  expect(result.same).toBe(true);
  expect(result.known).toBeGreaterThan(100);
});

for (const width of [1200, 390]) {
  for (const scheme of ['light', 'dark']) {
    test(`at ${width} px in the ${scheme} palette the map and the focused row's tooltip are drawn (screenshot kept)`, async ({ page }) => {
      await page.setViewportSize({ width, height: 1100 });
      await page.emulateMedia({ colorScheme: scheme });
      await page.goto('/');
      await fresh(page, { seed: 1 });
      await page.evaluate(() => document.querySelector('#chaser').step(120));
      await chaser(page).scrollIntoViewIfNeeded();
      // Point at the chosen target so the tooltip shows in the picture too.
      await shadow(page, 'tbody tr').first().focus();
      await expect(shadow(page, '.tooltip')).toBeVisible();
      await expect(shadow(page, '.tooltip')).toContainText(/I = .*\sbits · C = .*\sm · U = /);
      await expectPicture(page, '#chaser', scheme);
      const tip = await shadow(page, '.tooltip').boundingBox();
      const map = await shadow(page, 'canvas.map').boundingBox();
      expect(tip.x).toBeGreaterThanOrEqual(0);
      expect(tip.x + tip.width).toBeLessThanOrEqual(width);
      expect(map.x + map.width).toBeLessThanOrEqual(width);
      // The map's pixels: unknown cells in the palette's unknown colour, free cells lighter than
      // them in the light palette and darker in the dark one, the robot's disc in its colour.
      const shown = await mapPixels(page);
      expect(shown.cells.unknown).toBeGreaterThan(100);
      expect(shown.cells.free).toBeGreaterThan(100);
      expect(shown.unknown).toBeGreaterThan(0.9);
      if (scheme === 'dark') expect(shown.freeLum).toBeLessThan(shown.unknownLum);
      else expect(shown.freeLum).toBeGreaterThan(shown.unknownLum);
      expect(shown.robot).toBe(1);
      mkdirSync('/tmp/shots', { recursive: true });
      await chaser(page).screenshot({ path: `/tmp/shots/chaser-${width}-${scheme}.png` });
    });
  }
}
