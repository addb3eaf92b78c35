// Every chart a widget draws saves as a file that draws the same picture on its own: an SVG chart
// as a standalone SVG (its styles written in, compared with the page as images), a canvas as a
// PNG holding exactly its pixels.
import { writeFileSync } from 'node:fs';
import { test, expect } from '@playwright/test';
import { compareCanvas, compareDrawing, savedBytes, savedFile } from './saved.js';
import { fresh, shadow } from './chaser-page.js';
import { holdStill } from './still.js';

/** At most this share of a chart's pixels may differ (anti-aliased edges and glyphs). */
const MOST_DIFFER = 0.01;

async function expectSameDrawing(page, chart, file) {
  expect(file.startsWith('<?xml')).toBe(true);
  expect(file).toContain('xmlns="http://www.w3.org/2000/svg"');
  expect(file).not.toMatch(/<(script|link|style)\b/); // nothing it needs from the page
  const got = await compareDrawing(page, chart, file);
  if (got.differ > MOST_DIFFER) {
    // Both pictures stay in test-results/, to see what differs.
    writeFileSync(test.info().outputPath('page.png'), got.shot);
    writeFileSync(test.info().outputPath('file.png'), got.drawn);
    writeFileSync(test.info().outputPath('file.svg'), file);
  }
  for (const k of [0, 1]) expect(Math.abs(got.page[k] - got.file[k]), `size ${got.page} vs ${got.file}`).toBeLessThanOrEqual(1);
  expect(got.differ, 'share of pixels drawn otherwise').toBeLessThanOrEqual(MOST_DIFFER);
}

// The widget `id` on a page that holds still (still.js): a widget moving above the chart
// between the screenshot's scroll and its capture would put the wrong part of the page in it.
async function started(page, id) {
  const el = page.locator(`#${id}`);
  await el.scrollIntoViewIfNeeded();
  await holdStill(page);
  await el.scrollIntoViewIfNeeded();
  return el;
}

for (const scheme of ['light', 'dark']) {
  test(`the stopping curve saves as an SVG that draws what the page draws (${scheme})`, async ({ page }) => {
    await page.emulateMedia({ colorScheme: scheme });
    await page.goto('/');
    const el = await started(page, 'stopping');
    await expect(el.locator('circle.sc-stop')).toHaveCount(1);
    const file = await savedFile(page, el.locator('button.save-svg'), /^stopping-curve.*epsilon=4.*\.svg$/);
    // The file carries the page's colours: the curve's stroke is the one the stylesheet gives.
    const stroke = await el.locator('path.sc-curve').evaluate((p) => getComputedStyle(p).stroke);
    expect(file).toContain(`stroke="${stroke}"`);
    await expectSameDrawing(page, el.locator('svg.sc-chart'), file);
  });
}

test('the ablation figure, the corridor and the pose graph save as SVGs that draw what the page draws', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('/');
  const table = await started(page, 'ablation');
  await expect(table.locator('svg.at-figure')).toBeVisible();
  await expectSameDrawing(page, table.locator('svg.at-figure'),
    await savedFile(page, table.locator('button.save-figure-svg'), /^ablation-table.*\.figure\.svg$/));

  const detour = await started(page, 'detour');
  await expectSameDrawing(page, detour.locator('svg.corridor'),
    await savedFile(page, detour.locator('button.save-svg'), /^disambiguation-detour.*\.svg$/));

  const dopt = await started(page, 'dopt');
  await expectSameDrawing(page, dopt.locator('svg.dopt-map'),
    await savedFile(page, dopt.locator('button.save-graph-svg'), /^d-optimality.*\.graph\.svg$/));
});

test('the chaser saves its map and sparkline as PNGs of their pixels, and the comparison chart as an SVG', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('/');
  await fresh(page, { seed: 2, policy: 'nearest' });
  await page.evaluate(() => document.querySelector('#chaser').runToEnd());
  for (const [part, css] of [['map', 'canvas.map'], ['sparkline', 'canvas.sparkline']]) {
    const bytes = await savedBytes(page, shadow(page, `button.save-${part}-png`), `frontier-chaser_seed=2_policy=nearest_w-c=0.35.${part}.png`);
    expect(bytes.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
    const got = await compareCanvas(page, await shadow(page, css).elementHandle(), bytes);
    expect(got.file, part).toEqual(got.canvas);
    expect(got.differ, `${part}: channels of ${got.of} that differ`).toBe(0);
  }

  await shadow(page, 'details.compare summary').click();
  const save = shadow(page, 'details.compare button.save-svg');
  // Before a comparison there is no chart, and nothing to save.
  let downloads = 0;
  page.on('download', () => downloads++);
  await save.click();
  await shadow(page, 'button.compare-run').click();
  await expect(shadow(page, '.compare-line')).toHaveCount(2);
  expect(downloads).toBe(0);
  await expectSameDrawing(page, shadow(page, '.compare-chart svg'),
    await savedFile(page, save, /^frontier-chaser.*\.svg$/));
});
