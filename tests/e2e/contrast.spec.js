// WCAG AA text contrast in both colour schemes: every piece of text the widgets draw
// (HTML text and SVG <text>) against the background it sits on. The scheme comes from the
// reader's system, or from the host page's color-scheme where it names one, which wins over
// the system's.
import { test, expect } from '@playwright/test';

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
    const failures = await page.evaluate(() => {
      const parse = (c) => {
        const m = c.match(/rgba?\(([^)]+)\)/);
        if (!m) return null;
        const [r, g, b, a = 1] = m[1].split(/[ ,/]+/).filter(Boolean).map(Number);
        return { r, g, b, a };
      };
      const lum = ({ r, g, b }) => {
        const f = (v) => { v /= 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
        return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
      };
      const parentOf = (el) => el.parentElement ?? el.getRootNode()?.host ?? null;
      const background = (el) => {
        for (let e = el; e; e = parentOf(e)) {
          const c = parse(getComputedStyle(e).backgroundColor);
          if (c && c.a > 0.5) return c;
        }
        return parse(getComputedStyle(document.body).backgroundColor) ?? { r: 255, g: 255, b: 255 };
      };
      const out = [];
      const visit = (root, host) => {
        for (const el of root.querySelectorAll('*')) {
          if (el.shadowRoot) visit(el.shadowRoot, el.localName);
          const own = [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
          if (!own || !host) continue;
          const style = getComputedStyle(el);
          if (style.visibility === 'hidden' || style.display === 'none' || el.closest('[hidden]')) continue;
          const rect = el.getBoundingClientRect();
          if (rect.width === 0 || rect.height === 0) continue;
          const isSvg = el instanceof SVGElement;
          const fg = parse(isSvg ? style.fill : style.color);
          if (!fg || fg.a === 0) continue;
          const bg = background(isSvg ? el.ownerSVGElement ?? el : el);
          const [l1, l2] = [lum(fg), lum(bg)].sort((a, b) => b - a);
          const ratio = (l1 + 0.05) / (l2 + 0.05);
          const size = parseFloat(style.fontSize);
          const large = size >= 24 || (size >= 18.66 && Number(style.fontWeight) >= 700);
          const need = large ? 3 : 4.5;
          if (ratio < need - 0.05) out.push(`${host} <${el.localName}> "${el.textContent.trim().slice(0, 24)}" ${ratio.toFixed(2)} < ${need}`);
        }
      };
      visit(document, null);
      return [...new Set(out)];
    });
    expect(failures).toEqual([]);
  });
}
