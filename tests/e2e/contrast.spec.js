// WCAG AA text contrast in both colour schemes: every piece of text the widgets draw
// (HTML text and SVG <text>) against the background it sits on. The scheme comes from the
// reader's system, or from the host page's color-scheme where it names one, which wins over
// the system's.
import { test, expect } from '@playwright/test';
import { contrastFailures } from './contrast.js';

const TAGS = 'frontier-chaser, stopping-curve, ablation-table, disambiguation-detour, d-optimality, reference-run';

for (const [system, host] of [['light', null], ['dark', null], ['light', 'dark'], ['dark', 'light']]) {
  const scheme = host ?? system;
  test(`text contrast meets WCAG AA in the ${scheme} scheme${host ? `, set by the page on a ${system} system` : ''}`, async ({ page }) => {
    await page.emulateMedia({ colorScheme: system });
    await page.goto('/');
    await page.evaluate((tags) => Promise.all([...document.querySelectorAll(tags)].map((el) => el.whenReady())), TAGS);
    if (host) await page.evaluate((s) => { document.documentElement.style.colorScheme = s; }, host);
    await page.waitForTimeout(500);
    const schemes = await page.evaluate((tags) => [...document.querySelectorAll(tags)].map((el) => el.dataset.ch24Scheme), TAGS);
    expect(new Set(schemes)).toEqual(new Set([scheme]));
    const failures = await contrastFailures(page);
    expect(failures).toEqual([]);
  });
}
