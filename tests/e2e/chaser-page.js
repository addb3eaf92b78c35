// The served page's <frontier-chaser id="chaser">, for the specs that drive it.
import { ROBUSTNESS_ATTRIBUTES } from './golden.js';

export const chaser = (page) => page.locator('#chaser');
export const shadow = (page, css) => chaser(page).locator(css);

/**
 * Stops the autoplay and starts seed/policy/w_C afresh, at the first decision; `attrs`
 * are more attributes to set (the robustness panel's), the others cleared to defaults.
 */
export async function fresh(page, { seed = 1, policy = 'utility', wc = 0.35, attrs = {} } = {}) {
  await page.evaluate(async ([seed, policy, wc, attrs, clear]) => {
    const el = document.querySelector('#chaser');
    await el.whenReady();
    el.playing = false;
    for (const name of clear) el.removeAttribute(name);
    el.setAttribute('seed', seed);
    el.setAttribute('policy', policy);
    el.setAttribute('w-c', wc);
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    el.startRun();
  }, [seed, policy, wc, attrs, ROBUSTNESS_ATTRIBUTES]);
}
