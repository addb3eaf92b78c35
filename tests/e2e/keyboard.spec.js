// Keyboard alone: every control of every widget is reached with Tab, shows a visible
// focus ring, and does its job with the keys a reader would press.
import { test, expect } from '@playwright/test';
import { LIMITS } from './limits.js';

/** The focused element, looking through shadow roots: `{ host, tag, name, text, outline }`. */
async function focused(page) {
  return page.evaluate(() => {
    let el = document.activeElement;
    let host = null;
    while (el?.shadowRoot?.activeElement) {
      host = el.localName;
      el = el.shadowRoot.activeElement;
    }
    const style = el ? getComputedStyle(el) : null;
    return {
      host,
      tag: el?.localName,
      name: el?.getAttribute('name') ?? el?.getAttribute('aria-label') ?? el?.id ?? '',
      text: (el?.textContent ?? '').trim().slice(0, 30),
      outline: style ? `${style.outlineStyle} ${style.outlineWidth}` : '',
    };
  });
}

/** Tabs forward until `match(focus)` holds; returns the focus, or null after `limit` presses. */
async function tabTo(page, match, limit = 150) {
  for (let i = 0; i < limit; i++) {
    await page.keyboard.press('Tab');
    const f = await focused(page);
    if (match(f)) return f;
  }
  return null;
}

test.beforeEach(async ({ page }) => {
  await page.goto('/');
  // Start every widget, then put the keyboard at the top of the page.
  await page.evaluate(() => Promise.all(
    [...document.querySelectorAll('frontier-chaser, stopping-curve, disambiguation-detour, d-optimality')]
      .map((el) => el.whenReady()),
  ));
  await page.evaluate(() => document.activeElement?.blur());
});

test('Tab reaches a control in every widget, each with a visible focus ring', async ({ page }) => {
  const hosts = new Set();
  for (let i = 0; i < 200; i++) {
    await page.keyboard.press('Tab');
    const f = await focused(page);
    if (!f.host) continue;
    hosts.add(f.host);
    expect(f.outline, `${f.host} ${f.tag} ${f.name || f.text}`).not.toMatch(/^none/);
  }
  // The widgets with controls (the ablation table and the reference run have none); each is on
  // the page, and Tab reaches it.
  for (const tag of ['frontier-chaser', 'stopping-curve', 'disambiguation-detour', 'd-optimality']) {
    expect(await page.locator(tag).count(), `<${tag}> on the page`).toBeGreaterThan(0);
    expect([...hosts]).toContain(tag);
  }
});

test('the detour steps with Enter on its Step button', async ({ page }) => {
  const f = await tabTo(page, (x) => x.host === 'disambiguation-detour' && x.tag === 'button' && x.text === 'Step');
  expect(f).not.toBeNull();
  const before = await page.evaluate(() => document.querySelector('disambiguation-detour').session.steps);
  await page.keyboard.press('Enter');
  await expect.poll(() => page.evaluate(() => document.querySelector('disambiguation-detour').session.steps))
    .toBe(before + 1);
});

test('the chaser w_C slider moves with the arrow keys', async ({ page }) => {
  const f = await tabTo(page, (x) => x.host === 'frontier-chaser' && x.tag === 'input' && x.name === 'w-c');
  expect(f).not.toBeNull();
  const from = Number(await page.locator('#chaser').getAttribute('w-c'));
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  const { step } = LIMITS.chaser.w_c; // two of the core's notches up from the page's w-c
  await expect.poll(() => page.locator('#chaser').getAttribute('w-c')).toBe(String(Math.round((from + 2 * step) * 1e9) / 1e9));
});

test('the stopping-curve ε slider moves with the arrow keys', async ({ page }) => {
  const f = await tabTo(page, (x) => x.host === 'stopping-curve' && x.tag === 'input');
  expect(f).not.toBeNull();
  const before = await page.locator('#stopping').getAttribute('epsilon');
  await page.keyboard.press('ArrowLeft');
  await expect.poll(() => page.locator('#stopping').getAttribute('epsilon')).not.toBe(before);
});
