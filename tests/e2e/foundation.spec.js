import { test, expect } from '@playwright/test';
import { golden, field } from './golden.js';

test('the page shows the native reference digest, computed in wasm', async ({ page }) => {
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  const out = page.locator('reference-run output[data-digest]');
  await expect(out).toHaveText(/^[0-9a-f]{16}$/);
  const expected = golden('foundation.txt').find((g) => g.name === 'reference_walk/seed=24/steps=1000');
  await expect(out).toHaveText(expected.digest);
  expect(errors).toEqual([]);
});

test('every golden reference digest is reproduced in the page', async ({ page }) => {
  await page.goto('/');
  for (const { name, digest } of golden('foundation.txt')) {
    const got = await page.evaluate(
      async ([seed, steps]) => {
        const el = document.createElement('reference-run');
        el.setAttribute('seed', seed);
        el.setAttribute('steps', steps);
        document.body.append(el);
        await el.whenReady();
        return el.digest;
      },
      [field(name, 'seed'), field(name, 'steps')],
    );
    expect(got, name).toBe(digest);
  }
});

test('a malformed attribute is reported inside the widget, not a blank box', async ({ page }) => {
  await page.goto('/');
  const text = await page.evaluate(async () => {
    const el = document.createElement('reference-run');
    el.setAttribute('seed', 'abc');
    el.setAttribute('steps', '-3');
    document.body.append(el);
    await el.whenReady();
    return el.shadowRoot.querySelector('.messages').textContent;
  });
  expect(text).toContain('seed="abc" is not a number');
  expect(text).toContain('clamped to 1');
});
