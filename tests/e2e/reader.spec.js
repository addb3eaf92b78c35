// How the page treats readers: live readouts that do not chatter, phone width with touch,
// and reduced motion honoured page-wide.
import { test, expect } from '@playwright/test';

const WIDGETS = 'frontier-chaser, stopping-curve, disambiguation-detour, d-optimality';

test('live regions speak at most every two seconds while the chaser autoplays', async ({ page }) => {
  await page.goto('/');
  await page.locator('#chaser').scrollIntoViewIfNeeded();
  await page.evaluate(() => document.querySelector('#chaser').whenReady());
  const changes = await page.evaluate(async () => {
    const counts = {};
    const observers = [];
    for (const el of document.querySelectorAll('frontier-chaser, disambiguation-detour, d-optimality, stopping-curve')) {
      for (const region of el.shadowRoot.querySelectorAll('[aria-live]')) {
        const o = new MutationObserver(() => (counts[el.localName] = (counts[el.localName] ?? 0) + 1));
        o.observe(region, { childList: true, characterData: true, subtree: true });
        observers.push(o);
      }
    }
    await new Promise((r) => setTimeout(r, 6000));
    observers.forEach((o) => o.disconnect());
    return counts;
  });
  // Six seconds of autoplay at 30 steps a second: at most one announcement every 2 s.
  // It does speak: the chaser announces the decisions it makes.
  expect(changes['frontier-chaser'] ?? 0).toBeGreaterThan(0);
  for (const [tag, n] of Object.entries(changes)) expect(n, tag).toBeLessThanOrEqual(4);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 412, height: 915 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });

  test('the page fits 412 px without sideways scrolling, and a tap steps the detour', async ({ page }) => {
    await page.goto('/');
    await page.evaluate((sel) => Promise.all([...document.querySelectorAll(sel)].map((el) => el.whenReady())), WIDGETS);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    expect(overflow).toBeLessThanOrEqual(0);
    const detour = page.locator('#detour');
    await detour.scrollIntoViewIfNeeded();
    const before = await detour.evaluate((el) => el.session.steps);
    await detour.getByRole('button', { name: 'Step' }).tap();
    await expect.poll(() => detour.evaluate((el) => el.session.steps)).toBe(before + 1);
  });
});

test('with reduced motion nothing animates by itself', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto('/');
  await page.locator('#chaser').scrollIntoViewIfNeeded();
  await page.evaluate(() => document.querySelector('#chaser').whenReady());
  const steps = () => page.evaluate(() => document.querySelector('#chaser').run.steps());
  const first = await steps();
  await page.waitForTimeout(1500);
  expect(await steps()).toBe(first);
  // Every widget, not only the one that would autoplay: none plays, none has a frame loop.
  const loops = await page.evaluate(async (sel) => {
    const els = [...document.querySelectorAll(sel)];
    await Promise.all(els.map((el) => el.whenReady()));
    return els.map((el) => ({ tag: el.localName, playing: el.playing, loop: el.frameRequest !== 0 }));
  }, WIDGETS);
  expect(loops.length).toBe(WIDGETS.split(', ').length);
  for (const w of loops) expect(w, w.tag).toEqual({ tag: w.tag, playing: false, loop: false });
});
