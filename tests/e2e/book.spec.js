// The chapter in an mdBook (book/, built into target/book by tests/book/build-book.mjs in the
// test command): every widget starts inside the book's page, and switching the book's theme
// from its own menu re-colours the widgets to match, with WCAG AA contrast in each theme; each
// widget lays out whole in the book's column.
// (The native digests on the book are checked by tests/engines with CH24_SITE=target/book.)
// Screenshots of the light and coal themes are kept in /tmp/shots.
import { test, expect } from '@playwright/test';
import { execFileSync, spawn } from 'node:child_process';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { contrastFailures } from './contrast.js';
import { layoutProblems } from './layout.js';
import { WIDGET_TAGS, holdStill } from './still.js';
import { freePort } from '../engines/webdriver.mjs';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const BOOK = `${ROOT}target/book`;
let PORT;
const TAGS = WIDGET_TAGS.join(', ');
const DARK = new Set(['coal', 'navy', 'ayu']);

let server;
test.beforeAll(async () => {
  if (!existsSync(`${BOOK}/chapter-24.html`)) throw new Error('target/book is not built: node tests/book/build-book.mjs');
  PORT = await freePort();
  // As the book's host would serve it: mdBook's pages have inline scripts of their own.
  server = spawn('node', [`${ROOT}scripts/static-server.mjs`, BOOK, String(PORT), '--no-csp'], { stdio: 'ignore' });
  for (let i = 0; ; i++) {
    try {
      await fetch(`http://127.0.0.1:${PORT}/`);
      break;
    } catch (e) {
      if (i > 100) throw e;
      await new Promise((r) => setTimeout(r, 50));
    }
  }
});
test.afterAll(() => server?.kill());

test('in the mdBook, every widget runs and follows the theme picked from the book\'s menu', async ({ page }) => {
  test.setTimeout(120_000);
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.emulateMedia({ colorScheme: 'light' });
  await page.setViewportSize({ width: 1200, height: 1000 });
  await page.goto(`http://127.0.0.1:${PORT}/chapter-24.html`);
  const states = await page.evaluate(async (tags) => {
    await Promise.all(tags.split(', ').map((t) => customElements.whenDefined(t)));
    const els = [...document.querySelectorAll(tags)];
    await Promise.all(els.map((el) => el.whenReady()));
    return els.map((el) => `${el.localName}: ${el.state}`);
  }, TAGS);
  expect(states).toHaveLength(6);
  for (const s of states) expect(s).toMatch(/: ready$/);

  mkdirSync('/tmp/shots', { recursive: true });
  for (const theme of ['coal', 'navy', 'ayu', 'rust', 'light']) {
    // The book's theme menu (it may still be open from the last pick).
    if (!(await page.locator('#mdbook-theme-list').isVisible())) await page.locator('#mdbook-theme-toggle').click();
    await page.locator(`#mdbook-theme-${theme}`).click();
    await expect(page.locator('html')).toHaveClass(new RegExp(`\\b${theme}\\b`));
    const want = DARK.has(theme) ? 'dark' : 'light';
    await expect.poll(() => page.evaluate((tags) =>
      [...new Set([...document.querySelectorAll(tags)].map((el) => el.dataset.ch24Scheme))].join(), TAGS)).toBe(want);
    expect(await contrastFailures(page), theme).toEqual([]);
    if (theme === 'coal' || theme === 'light') {
      await page.locator('#chaser').scrollIntoViewIfNeeded();
      await page.keyboard.press('Escape'); // close the theme menu for the picture
      await page.screenshot({ path: `/tmp/shots/book-${theme}.png` });
    }
  }
  expect(errors).toEqual([]);
});

// The room the book gives a widget is its content column (about 720 px on a wide window, the
// screen less the margins on a phone): each widget keeps its numbers whole and its parts apart
// there, as tests/e2e/layout.spec.js reads it.
for (const width of [1200, 390]) {
  test(`in the mdBook at a ${width} px window, every widget lays out in the book's column`, async ({ page }) => {
    test.setTimeout(120_000);
    await page.setViewportSize({ width, height: 900 });
    await page.goto(`http://127.0.0.1:${PORT}/chapter-24.html`);
    const els = page.locator(TAGS);
    await holdStill(page, { open: true });
    const found = [];
    for (const el of await els.all()) {
      const tag = await el.evaluate((node) => node.localName);
      for (const p of await el.evaluate(layoutProblems)) found.push(`<${tag}>: ${p}`);
    }
    expect(found).toEqual([]);
  });
}

test('the book\'s print page prints every widget as a figure, though it prints itself on load', async ({ page }) => {
  test.setTimeout(120_000);
  await page.emulateMedia({ colorScheme: 'dark' });
  // The page calls window.print() 100 ms after loading. A stand-in for the browser's print
  // (the dialog) notes what state the widgets are in when it is called: started, and the
  // ablation table filled.
  await page.addInitScript((tags) => {
    window.print = () => {
      window.ch24AtPrint = [...document.querySelectorAll(tags)].map((el) => el.state);
      window.ch24TableAtPrint = Boolean(document.querySelector('ablation-table').table);
    };
  }, TAGS);
  await page.goto(`http://127.0.0.1:${PORT}/print.html`);
  await page.waitForFunction(() => window.ch24AtPrint !== undefined);
  expect(await page.evaluate(() => window.ch24AtPrint)).toEqual(Array(6).fill('ready'));
  expect(await page.evaluate(() => window.ch24TableAtPrint)).toBe(true);
  await page.emulateMedia({ media: 'print', colorScheme: 'dark' });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const pdf = '/tmp/shots/book-print.pdf';
  writeFileSync(pdf, await page.pdf({ format: 'A4' }));
  const text = execFileSync('pdftotext', ['-layout', pdf, '-'], { encoding: 'utf8' }).replace(/\s+/g, ' ');
  for (const words of ['Candidates of the current decision', 'cells resolved', '30 runs computed',
    'At ε = 4 b/m the robot stops at', 'H(bel) = 1.000 bits', 'optimised minus at the decision',
    'reference_walk seed=24 steps=1000']) {
    expect(text, words).toContain(words);
  }
  expect(text).not.toContain('Copy link');
});
