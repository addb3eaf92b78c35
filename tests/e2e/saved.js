// What a widget's Save button gives: the downloaded file's text, after checking its name.
import { expect } from '@playwright/test';
import { readFileSync } from 'node:fs';

/** Clicks `button` (a locator) and returns the saved file's text; its name must be `name` (or match it). */
export async function savedFile(page, button, name) {
  const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
  if (typeof name === 'string') expect(download.suggestedFilename()).toBe(name);
  else expect(download.suggestedFilename()).toMatch(name);
  return readFileSync(await download.path(), 'utf8');
}
