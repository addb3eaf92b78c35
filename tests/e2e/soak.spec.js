// An accelerated hour of autoplay in every widget, with the JS heap and the wasm
// heap measured before and after. A widget that leaks a handle, a listener or a
// growing array per step shows here as growth that a long-open tab would feel.
import { test, expect } from '@playwright/test';

test.setTimeout(180_000);

async function heapAfterGc(cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  return (await cdp.send('Runtime.getHeapUsage')).usedSize;
}

/** Brings the widget back to one fixed state (`settle`), then reads both heaps. */
async function measure(page, cdp, tag, settle) {
  await page.evaluate(settle, tag);
  const js = await heapAfterGc(cdp);
  const { live, pages } = await page.evaluate(async () => {
    const core = await import('./widgets/core.js').then((m) => m.loadCore());
    return { live: core.liveHeapBytes(), pages: core.wasmMemory().buffer.byteLength / 65536 };
  });
  return { js, live, pages };
}

/**
 * Runs `soak(el, rounds)` in the page twice: half as long to warm up (every seed the soak
 * cycles through has then been seen once), then to measure.
 */
async function soakTwice(page, tag, { soak, settle }, rounds) {
  const cdp = await page.context().newCDPSession(page);
  await page.locator(tag).first().scrollIntoViewIfNeeded();
  await page.evaluate((t) => document.querySelector(t).whenReady(), tag);
  await page.evaluate(soak, { tag, rounds: Math.ceil(rounds / 2) });
  const before = await measure(page, cdp, tag, settle);
  const work = await page.evaluate(soak, { tag, rounds });
  const after = await measure(page, cdp, tag, settle);
  const state = await page.evaluate((t) => document.querySelector(t).state, tag);
  return { before, after, work, state };
}

function report(name, { before, after, work }) {
  const mb = (x) => (x / 2 ** 20).toFixed(2);
  console.log(
    `[soak] ${name}: ${JSON.stringify(work)}; JS heap ${mb(before.js)} → ${mb(after.js)} MB, ` +
      `wasm heap ${before.live} → ${after.live} live bytes in ${before.pages} → ${after.pages} pages`,
  );
}

function expectFlat({ before, after, state }) {
  expect(state).toBe('ready');
  // Flat: less than 2 MB of JS heap, and back in the same state the wasm heap holds
  // exactly the bytes it held before. (Its 64 KiB pages may still grow by one now and
  // then: that is where the allocator's free lists happen to fall, not a leak.)
  expect(after.js - before.js).toBeLessThan(2 * 2 ** 20);
  expect(after.live).toBe(before.live);
}

const chaser = {
  soak: async ({ tag, rounds }) => {
    const el = document.querySelector(tag);
    el.playing = false; // drive the frames ourselves, as fast as they go
    let steps = 0;
    let runs = 0;
    while (steps < rounds) {
      if (el.run.isDone()) {
        el.setAttribute('seed', String(1 + (runs % 50)));
        runs += 1;
      }
      steps += el.stepBy(50);
      el.draw();
    }
    return { steps, runs };
  },
  settle: (tag) => {
    const el = document.querySelector(tag);
    el.setAttribute('seed', '1');
    el.startRun();
  },
};

const detour = {
  soak: async ({ tag, rounds }) => {
    const el = document.querySelector(tag);
    let steps = 0;
    let episodes = 0;
    while (steps < rounds) {
      if (el.stepOnce() === undefined) {
        el.reset();
        episodes += 1;
      } else steps += 1;
    }
    return { steps, episodes };
  },
  settle: (tag) => document.querySelector(tag).reset(),
};

const stopping = {
  soak: async ({ tag, rounds }) => {
    const el = document.querySelector(tag);
    for (let i = 0; i < rounds; i++) el.setEpsilon((i * 0.5) % 30);
    return { moves: rounds };
  },
  settle: (tag) => document.querySelector(tag).setEpsilon(0),
};

test('frontier chaser: an hour of autoplay at 30 steps/s (108 000 steps) keeps memory flat', async ({ page }) => {
  await page.goto('/');
  const result = await soakTwice(page, 'frontier-chaser', chaser, 108_000);
  report('frontier-chaser', result);
  expectFlat(result);
});

test('disambiguation detour: an hour of episodes keeps memory flat', async ({ page }) => {
  await page.goto('/');
  // One animated step every half second.
  const result = await soakTwice(page, 'disambiguation-detour', detour, 7_200);
  report('disambiguation-detour', result);
  expectFlat(result);
});

test('stopping curve: an hour of slider moves keeps memory flat', async ({ page }) => {
  await page.goto('/');
  const result = await soakTwice(page, 'stopping-curve', stopping, 3_600);
  report('stopping-curve', result);
  expectFlat(result);
});
