// Printing the chapter page: each widget prints its current drawing and readouts as a static
// figure (no controls, no blank canvas, the light palette even on a dark system), checked in
// the PDF Chromium renders. The PDF and its first page as a PNG are kept in /tmp/shots.
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { golden } from './golden.js';

const TAGS = 'frontier-chaser, stopping-curve, ablation-table, disambiguation-detour, d-optimality, reference-run';
const SHOTS = '/tmp/shots';

test('the page prints every widget as a figure: drawings and readouts, no controls', async ({ page }) => {
  test.setTimeout(120_000);
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.goto('/');
  await page.evaluate(async (tags) => {
    await Promise.all([...document.querySelectorAll(tags)].map((el) => el.whenReady()));
    const chaser = document.querySelector('#chaser');
    chaser.playing = false;
    chaser.startRun();
    await chaser.step(120);
    const table = document.querySelector('ablation-table');
    if (!table.table) await table.nextTable();
  }, TAGS);
  // What the screen shows, to be found on paper.
  const shown = await page.evaluate(() => {
    const out = (css) => document.querySelector('#chaser').shadowRoot.querySelector(css).textContent;
    return { resolved: out('output.resolved'), steps: out('output.steps') };
  });
  const reference = golden('foundation.txt').find((g) => g.name === 'reference_walk/seed=24/steps=1000').digest;
  await page.emulateMedia({ media: 'print', colorScheme: 'dark' });
  // Media-query listeners hear of the change at the next rendering step.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

  const seen = await page.evaluate((tags) => [...document.querySelectorAll(tags)].map((el) => {
    const root = el.shadowRoot;
    const shown = (e) => e.getClientRects().length > 0;
    const controls = [...root.querySelectorAll('button, input, select, textarea, details:not([open])')].filter(shown).length;
    // The map, as printed: more than a handful of distinct colours means cells and marks.
    const canvas = root.querySelector('canvas.map');
    let colours = null;
    let corner = null;
    if (canvas) {
      const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      const set = new Set();
      for (let i = 0; i < data.length; i += 4 * 97) set.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
      colours = set.size;
      const at = 4 * (2 * canvas.width + 2); // inside the top-left cell, still unknown
      corner = `rgb(${data[at]}, ${data[at + 1]}, ${data[at + 2]})`;
    }
    return { tag: el.localName, scheme: el.dataset.ch24Scheme, controls, colours, corner, bg: getComputedStyle(root.querySelector('.frame')).backgroundColor };
  }), TAGS);
  for (const w of seen) {
    expect(w, w.tag).toMatchObject({ scheme: 'light', controls: 0, bg: 'rgb(255, 255, 255)' });
  }
  const map = seen.find((w) => w.tag === 'frontier-chaser');
  expect(map.colours).toBeGreaterThan(4);
  expect(map.corner, 'the map redrawn in the light palette').toBe('rgb(154, 163, 173)');

  mkdirSync(SHOTS, { recursive: true });
  const pdf = `${SHOTS}/chapter-print.pdf`;
  writeFileSync(pdf, await page.pdf({ format: 'A4', printBackground: true }));
  const text = execFileSync('pdftotext', ['-layout', pdf, '-'], { encoding: 'utf8' }).replace(/\s+/g, ' ');
  // Each figure's readouts and tables, as the page shows them.
  for (const words of [
    'Candidates of the current decision', `cells resolved ${shown.resolved.replace(/\s/g, ' ')}`, `steps ${shown.steps}`, // the chaser
    'lawnmower (scripted sweep) 10 / 10', '30 runs computed', // the ablation table
    'At ε = 4 b/m the robot stops at', // the stopping curve
    'H(bel) = 1.000 bits', 'alcove detour argmax U', // the detour
    'log det Ω (nats)', // d-optimality
    `reference_walk seed=24 steps=1000: ${reference}`,
  ]) {
    expect(text, words).toContain(words);
  }
  expect(text).not.toContain('needs JavaScript');
  expect(text).not.toContain('Copy link');
  execFileSync('pdftoppm', ['-png', '-r', '60', '-f', '1', '-l', '2', pdf, `${SHOTS}/chapter-print`]);
});

test('printing starts the widgets the reader has not scrolled to, and ends in the reader\'s scheme', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'dark' });
  // A short window: the widgets start two screens ahead of the reader, so the last ones wait.
  await page.setViewportSize({ width: 1200, height: 300 });
  await page.goto('/');
  await page.waitForTimeout(500);
  const before = await page.evaluate((tags) => [...document.querySelectorAll(tags)].map((el) => el.state), TAGS);
  expect(before).toContain('idle'); // the figures further down have not started
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  await expect.poll(() => page.evaluate((tags) => [...document.querySelectorAll(tags)].map((el) => `${el.state} ${el.dataset.ch24Scheme}`), TAGS))
    .toEqual(Array(6).fill('ready light'));
  await page.evaluate(() => dispatchEvent(new Event('afterprint')));
  const after = await page.evaluate((tags) => [...document.querySelectorAll(tags)].map((el) => el.dataset.ch24Scheme), TAGS);
  expect(after).toEqual(Array(6).fill('dark'));
});
