// What a screenshot of a widget shows, checked rather than only kept: the widget took the
// scheme's palette (its data-ch24-scheme, a dark frame with light text or the reverse), and at
// the viewport's width it stays inside the page and nothing in its frame spills sideways.
import { expect } from '@playwright/test';

/** Relative luminance (0 black … 1 white) of a computed `rgb(…)` / `rgba(…)` colour. */
export const luminance = (css) => {
  const [r, g, b] = css.match(/[\d.]+/g).slice(0, 3).map(Number)
    .map((c) => c / 255)
    .map((c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4));
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
};

const look = (page, selector) => page.evaluate((selector) => {
  const el = document.querySelector(selector);
  const frame = el.shadowRoot.querySelector('.frame');
  const style = getComputedStyle(frame);
  const box = el.getBoundingClientRect();
  return {
    scheme: el.dataset.ch24Scheme,
    background: style.backgroundColor,
    text: style.color,
    left: box.left,
    right: box.right,
    viewport: document.documentElement.clientWidth,
    spill: frame.scrollWidth - frame.clientWidth,
  };
}, selector);

/** The element `selector` is drawn in the palette of `scheme`. */
export async function expectPalette(page, selector, scheme) {
  const got = await look(page, selector);
  expect(got.scheme, selector).toBe(scheme);
  const [bg, fg] = [luminance(got.background), luminance(got.text)];
  if (scheme === 'dark') {
    expect(bg, `${selector} background ${got.background}`).toBeLessThan(0.1);
    expect(fg, `${selector} text ${got.text}`).toBeGreaterThan(0.5);
  } else {
    expect(bg, `${selector} background ${got.background}`).toBeGreaterThan(0.8);
    expect(fg, `${selector} text ${got.text}`).toBeLessThan(0.1);
  }
}

/** The element `selector` lies inside the viewport's width, and its frame holds its content. */
export async function expectInside(page, selector) {
  const got = await look(page, selector);
  expect(got.left, selector).toBeGreaterThanOrEqual(0);
  expect(got.right, selector).toBeLessThanOrEqual(got.viewport);
  expect(got.spill, `${selector}: content wider than its frame`).toBeLessThanOrEqual(0);
}

/** Both: the picture's palette, and everything in it on the page. */
export async function expectPicture(page, selector, scheme) {
  await expectPalette(page, selector, scheme);
  await expectInside(page, selector);
}
