// Each widget lays out by the width it is given, not by the window's: set to every width from
// 320 to 1,200 px (step 40) inside a wide window, none breaks a number or a unit across lines,
// draws a label's parts over each other, or reaches outside its frame (layout.js says how each
// is read). The widgets' closed sections are opened first, so that they are read too.
import { test, expect } from '@playwright/test';
import { mkdirSync } from 'node:fs';
import { layoutProblems } from './layout.js';
import { WIDGET_TAGS as TAGS, holdStill } from './still.js';

const WIDTHS = Array.from({ length: 23 }, (_, i) => 320 + 40 * i);

test.beforeEach(async ({ page }) => {
  await page.setViewportSize({ width: 1300, height: 900 });
  await page.goto('/');
  await holdStill(page, { open: true });
});

for (const tag of TAGS) {
  test(`<${tag}> keeps its numbers whole and its parts apart at every width from 320 to 1,200 px`, async ({ page }) => {
    const el = page.locator(tag).first();
    const found = [];
    for (const width of WIDTHS) {
      const problems = await el.evaluate(async (node, w) => {
        node.style.width = `${w}px`;
        // Two frames: one for the resize observers to redraw, one for the layout after.
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        return null;
      }, width).then(() => el.evaluate(layoutProblems));
      if (problems.length) {
        found.push(...problems.map((p) => `${width} px: ${p}`));
        mkdirSync('/tmp/shots/layout', { recursive: true });
        await el.screenshot({ path: `/tmp/shots/layout/${tag}-${width}.png` });
      }
    }
    expect(found).toEqual([]);
  });
}
