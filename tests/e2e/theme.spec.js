// The widgets follow the host page's theme: a class on <html> that sets color-scheme (mdBook
// switches its themes, light, rust, coal, navy and ayu, by such a class) re-colours them, canvas included,
// whatever the reader's system prefers; a page that names no scheme leaves it to the system.
import { test, expect } from '@playwright/test';
import { chaser } from './chaser-page.js';

const LIGHT_BG = 'rgb(255, 255, 255)';
const DARK_BG = 'rgb(20, 24, 29)';

/** The frame's background and the colour of the map's top-left cell (unknown at the start). */
function looks(page) {
  return page.evaluate(() => {
    const el = document.querySelector('#chaser');
    const canvas = el.shadowRoot.querySelector('canvas.map');
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    copy.getContext('2d').drawImage(canvas, 0, 0);
    const [r, g, b] = copy.getContext('2d').getImageData(2, 2, 1, 1).data;
    return {
      scheme: el.dataset.ch24Scheme,
      bg: getComputedStyle(el.shadowRoot.querySelector('.frame')).backgroundColor,
      cell: `rgb(${r}, ${g}, ${b})`,
    };
  });
}

test('a theme class on <html> that sets color-scheme re-colours the widgets, canvas included', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'light' });
  await page.goto('/');
  await chaser(page).scrollIntoViewIfNeeded();
  await page.evaluate(async () => {
    const el = document.querySelector('#chaser');
    await el.whenReady();
    el.playing = false;
    el.startRun();
    // The one rule a book adds to its stylesheet.
    const sheet = new CSSStyleSheet();
    sheet.replaceSync('html.coal, html.navy, html.ayu { color-scheme: dark; } html.light, html.rust { color-scheme: light; }');
    document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
  });
  const light = await looks(page);
  expect(light).toMatchObject({ scheme: 'light', bg: LIGHT_BG, cell: 'rgb(154, 163, 173)' });

  for (const theme of ['coal', 'navy', 'ayu']) {
    await page.evaluate((t) => { document.documentElement.className = t; }, theme);
    await expect.poll(() => looks(page)).toMatchObject({ scheme: 'dark', bg: DARK_BG, cell: 'rgb(89, 98, 109)' });
  }
  await page.evaluate(() => { document.documentElement.className = 'rust'; });
  await expect.poll(() => looks(page)).toEqual(light);

  // A light book theme holds against a dark system; with no theme class the system decides.
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.waitForTimeout(100);
  expect(await looks(page)).toEqual(light);
  await page.evaluate(() => { document.documentElement.className = ''; });
  await expect.poll(() => looks(page)).toMatchObject({ scheme: 'dark', bg: DARK_BG, cell: 'rgb(89, 98, 109)' });
});
