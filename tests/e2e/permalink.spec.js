// Shared links: settings made with the controls land in the URL, a fresh page opened at
// that URL restores them, "Copy link" copies it, and a link of another version is ignored.
import { test, expect } from '@playwright/test';

const ready = (page) => page.evaluate(() => Promise.all(
  [...document.querySelectorAll('frontier-chaser, stopping-curve, disambiguation-detour, d-optimality')].map((el) => el.whenReady()),
));

test('a permalink round trip restores every widget\'s settings', async ({ page, context }) => {
  await page.goto('/');
  await ready(page);
  const chaser = page.locator('#chaser');
  await chaser.locator('select[name="policy"]').selectOption('nearest');
  await chaser.locator('input[name="w-c"]').fill('1.2');
  const detourNoise = page.locator('#detour input[type="range"]').first();
  await detourNoise.fill('0.2');
  await detourNoise.dispatchEvent('change');
  await page.locator('#stopping input[type="range"]').fill('6');
  await page.locator('#dopt').evaluate((el) => el.take('close_loop'));
  await expect.poll(() => page.url()).toContain('chaser.w-c=1.2');
  const url = page.url();
  expect(url).toMatch(/#v1&/);
  for (const part of ['chaser.policy=nearest', 'detour.noise=0.2', 'stopping.epsilon=6', 'dopt.branch=close_loop']) {
    expect(url).toContain(part);
  }

  const fresh = await context.newPage();
  await fresh.goto(url);
  await ready(fresh);
  await expect(fresh.locator('#chaser')).toHaveAttribute('w-c', '1.2');
  await expect(fresh.locator('#chaser select[name="policy"]')).toHaveValue('nearest');
  await expect(fresh.locator('#chaser input[name="w-c"]')).toHaveValue('1.2');
  await expect(fresh.locator('#detour')).toHaveAttribute('noise', '0.2');
  await expect(fresh.locator('#stopping')).toHaveAttribute('epsilon', '6');
  await expect(fresh.locator('#dopt')).toHaveAttribute('branch', 'close_loop');
});

test('Copy link puts the current settings on the clipboard', async ({ page, context, baseURL }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: baseURL });
  await page.goto('/');
  await ready(page);
  await page.locator('#chaser input[name="w-c"]').fill('0.8');
  await page.locator('#chaser button.copy-link').click();
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  expect(copied).toContain('#v1&');
  expect(copied).toContain('chaser.w-c=0.8');
});

test('a link with another format version is ignored, and a bad value in a link is reported', async ({ page }) => {
  await page.goto('/#v0&chaser.w-c=1.9');
  await ready(page);
  await expect(page.locator('#chaser')).toHaveAttribute('w-c', '0.35');
  await page.goto('/#v1&chaser.w-c=abc');
  await page.reload();
  await ready(page);
  await expect(page.locator('#chaser .messages')).toContainText('w-c="abc" is not a number');
});
