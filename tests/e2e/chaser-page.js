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

/**
 * Plays the chaser at `speed` steps/s (with `attrs` set) once the ablation table below has
 * filled its first table, and times up to `frames` frames of its tick (steps + draw).
 * Resolves `{ n, median, p95, max, slam }` (ms; `slam` the SLAM readouts at the end, or null).
 */
export function timeFrames(page, { speed, attrs = {}, frames = 300 }) {
  return page.evaluate(async ([stepsPerSecond, attrs, frames]) => {
    const el = document.querySelector('#chaser');
    const table = document.querySelector('ablation-table');
    await Promise.all([el.whenReady(), table.whenReady()]);
    if (!table.table) await table.nextTable();
    el.setAttribute('speed', String(stepsPerSecond));
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    el.startRun();
    const times = [];
    const tick = el.tick.bind(el);
    el.tick = (dt) => {
      const t0 = performance.now();
      tick(dt);
      times.push(performance.now() - t0);
    };
    el.playing = true;
    while (times.length < frames && !el.run.isDone()) await new Promise((r) => requestAnimationFrame(r));
    el.playing = false;
    times.sort((a, b) => a - b);
    return {
      n: times.length, median: times[times.length >> 1], p95: times[Math.floor(times.length * 0.95)],
      max: times[times.length - 1], slam: el.slamReadouts(),
    };
  }, [speed, attrs, frames]);
}
