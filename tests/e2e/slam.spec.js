// <frontier-chaser> with SLAM localization: the panel switches it on, the pose graph is
// drawn over the map, the four readouts and the G column fill, a decision's graph gains
// equal the native ones bit for bit, and seeded slam runs reproduce their golden digests.
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { golden, field, robustnessAttributes } from './golden.js';
import { chaser, shadow, fresh, timeFrames, mapPixels } from './chaser-page.js';

test('slam runs reproduce their golden digests in the page, with the readouts in the summary', async ({ page }) => {
  await page.goto('/');
  const entries = golden('slam.txt');
  expect(entries).toHaveLength(4);
  for (const { name, digest } of entries) {
    await fresh(page, { seed: field(name, 'seed'), attrs: robustnessAttributes(name) });
    const summary = await page.evaluate(() => document.querySelector('#chaser').runToEnd());
    expect(summary.digest, name).toBe(digest);
    expect(summary.w_g, name).toBe(Number(field(name, 'w_g')));
    expect(summary.loop_closures, name).toBeGreaterThan(0);
    expect(summary.trajectory_error_m, name).toBeGreaterThan(0);
  }
});

test("a slam decision's graph gains equal the native example's, bit for bit", async ({ page }) => {
  const native = JSON.parse(execFileSync('cargo', [
    'run', '--release', '-q', '-p', 'ch24_explore', '--example', 'autonomous_explore', '--',
    '--localization', 'slam', '--decision-at', '150',
  ], { encoding: 'utf8' }));
  await page.goto('/');
  await fresh(page, { seed: 1, attrs: { localization: 'slam' } });
  const d = await page.evaluate(async () => {
    const el = document.querySelector('#chaser');
    await el.step(150);
    return el.decision();
  });
  const gains = d.candidates.map((c) => c.graph_gain);
  expect(gains).toEqual(native.candidates.map((c) => c.graph_gain));
  expect(gains.some((g) => g !== 0 && g !== null)).toBe(true);
  expect(d.candidates.map((c) => c.utility)).toEqual(native.candidates.map((c) => c.utility));
  expect(d.close_loop).toBe(native.close_loop);
});

test('the panel switches to SLAM: readouts, G column and the graph overlay', async ({ page }) => {
  await page.goto('/');
  await fresh(page, { seed: 1 });
  const panel = shadow(page, 'details.slam');
  await panel.scrollIntoViewIfNeeded();
  await panel.locator('summary').click();
  await expect(panel.locator('input[name="w-g"]')).toBeDisabled();
  await expect(panel.locator('output.trajectory')).toHaveText('—');
  await expect(shadow(page, 'th.graph')).toBeHidden(); // no pose graph, no G column
  expect((await mapPixels(page)).graph).toBeNull(); // and no overlay
  await panel.locator('select[name="localization"]').selectOption('slam');
  await expect(chaser(page)).toHaveAttribute('localization', 'slam');
  await expect(panel.locator('input[name="w-g"]')).toBeEnabled();
  await page.evaluate(() => document.querySelector('#chaser').step(120));
  await expect(panel.locator('output.trajectory')).toHaveText(/^\d+\.\d{3}\sm$/);
  await expect(panel.locator('output.closures')).toHaveText(/^\d+$/);
  await expect(panel.locator('output.dopt')).toHaveText(/^-?\d+\.\d{3}$/);
  const g = await shadow(page, 'tbody td.graph').allTextContents();
  expect(g.length).toBeGreaterThan(0);
  expect(g.every((t) => /^-?\d+\.\d{3}$/.test(t))).toBe(true);
  await expect(shadow(page, 'th.graph')).toBeVisible();
  // The overlay as drawn on the map: the pose graph's nodes in its colour.
  const drawn = (await mapPixels(page)).graph;
  expect(drawn.nodes).toBeGreaterThan(20);
  expect(drawn.drawn).toBeGreaterThan(0.9);
  // The w_G slider is an attribute, kept in the link.
  await panel.locator('input[name="w-g"]').fill('800');
  await expect(chaser(page)).toHaveAttribute('w-g', '800');
  const readouts = await page.evaluate(() => document.querySelector('#chaser').slamReadouts());
  expect(readouts.w_g).toBe(800);
  // Further on, with loop closures: they are drawn too, thick in the truth's colour.
  await page.evaluate(() => document.querySelector('#chaser').step(150));
  const later = (await mapPixels(page)).graph;
  expect(later.nodes).toBeGreaterThan(drawn.nodes);
  expect(later.drawn).toBeGreaterThan(0.9);
  expect(later.loops).toBeGreaterThan(0);
  expect(later.loopsDrawn).toBeGreaterThan(0.9);
  mkdirSync('test-results', { recursive: true });
  await chaser(page).screenshot({ path: 'test-results/chaser-slam.png' });
});

test('the median SLAM frame (steps, readouts, graph overlay) at 60 steps/s takes at most 4 ms', async ({ page }) => {
  await page.goto('/');
  await chaser(page).scrollIntoViewIfNeeded();
  const stats = await timeFrames(page, { speed: 60, attrs: { localization: 'slam' }, frames: 400 });
  stats.closures = stats.slam.loop_closures;
  console.log(`[chaser] slam frame at 60 steps/s: ${stats.n} frames, ${stats.closures} loop closures, `
    + `median ${stats.median.toFixed(2)} ms, 95th ${stats.p95.toFixed(2)} ms, longest ${stats.max.toFixed(1)} ms`);
  expect(stats.n).toBeGreaterThan(100);
  expect(stats.closures).toBeGreaterThan(0);
  expect(stats.median).toBeLessThanOrEqual(4);
});
