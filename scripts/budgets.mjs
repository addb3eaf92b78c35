// Measures the chapter page against its budgets and prints one line per budget.
// Run after `bash scripts/build.sh`:   node scripts/budgets.mjs [--json]
// Exit code 1 if a budget is exceeded.
//
//   wasm module, gzip          ≤ 275 KB
//   widget JavaScript, gzip    ≤ 48 KB   (all of dist/widgets/**/*.js, each gzipped)
//   first widget frame         ≤ 300 ms after the page's load event, on localhost
//   one decision, native       ≤ 60 µs (seed 1, utility, mid-run: examples/decision_timing.rs)
//   one decision in wasm       ≤ 1.25 × native (same machine, same run of this script: native
//                              timed just before and just after wasm, and averaged)
//   live ablation table        ≤ 250 ms (3 policies × 10 seeds in Web Workers, warm), so
//                              that it can follow the w_C slider while it moves
//   main-thread gap            ≤ 50 ms, the longest while those tables fill and the chaser
//                              replays to its step at each new w_C
import { readFileSync, readdirSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { spawn, execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { chromium } from '@playwright/test';

const DIST = 'dist';
const KB = 1024;
const results = [];
const budget = (name, value, limit, unit) => results.push({ name, value, limit, unit, ok: value <= limit });

const gz = (path) => gzipSync(readFileSync(path), { level: 9 }).length;
budget('wasm module (gzip)', gz(join(DIST, 'pkg', 'ch24_wasm_bg.wasm')) / KB, 275, 'KB');
// Every module the widgets load, the render modules in widgets/render/ included.
const widgetJs = readdirSync(join(DIST, 'widgets'), { recursive: true }).filter((f) => f.endsWith('.js'));
budget('widget JavaScript (gzip)', widgetJs.reduce((s, f) => s + gz(join(DIST, 'widgets', f)), 0) / KB, 48, 'KB');

const port = 8125;
const server = spawn('node', ['scripts/static-server.mjs', DIST, String(port)], { stdio: 'ignore' });
await new Promise((r) => setTimeout(r, 400));
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
});
try {
  const page = await browser.newPage();
  await page.addInitScript(() => {
    // The first widget to become ready, relative to the load event.
    window.__firstReady = new Promise((resolve) => {
      document.addEventListener('ready', () => resolve(performance.now()), { capture: true, once: true });
    });
    window.__load = new Promise((resolve) => addEventListener('load', () => resolve(performance.now())));
  });
  await page.goto(`http://127.0.0.1:${port}/`);
  const firstFrame = await page.evaluate(async () => {
    const [load, ready] = await Promise.all([window.__load, window.__firstReady]);
    // One more animation frame: the widget has drawn what it set up.
    await new Promise((r) => requestAnimationFrame(() => r()));
    return Math.max(0, ready - load);
  });
  budget('first widget frame after load', firstFrame, 300, 'ms');

  const { tableMs, maxGap } = await page.evaluate(async () => {
    const table = document.querySelector('ablation-table');
    table.scrollIntoView();
    await table.whenReady();
    const timeAt = async (wC) => {
      const next = table.nextTable(wC);
      document.getElementById('chaser').setAttribute('w-c', String(wC));
      return (await next).wallMs;
    };
    await timeAt(0.5); // warm: the workers have loaded their wasm
    // A timer every 16 ms while the five tables fill (and the chaser replays to its step at
    // each new w_C): the longest wait between two of its ticks is the main thread's longest gap.
    let last = performance.now();
    let maxGap = 0;
    const timer = setInterval(() => {
      const now = performance.now();
      maxGap = Math.max(maxGap, now - last);
      last = now;
    }, 16);
    const walls = [];
    for (const wC of [0.6, 1.2, 0.0, 2.0, 0.35]) walls.push(await timeAt(wC));
    clearInterval(timer);
    walls.sort((a, b) => a - b);
    return { tableMs: walls[2], maxGap };
  });
  budget('live ablation table (median of 5)', tableMs, 250, 'ms');
  budget('longest main-thread gap, table filling', maxGap, 50, 'ms');

  // The same mid-run decision as examples/decision_timing.rs: seed 1, utility, after 150 steps,
  // decided again and again on the one state on both sides. This machine's speed drifts from
  // minute to minute, so the native decision is timed just before and just after the wasm one,
  // and the ratio is taken to the mean of the two.
  execFileSync('cargo', ['build', '-q', '--release', '-p', 'ch24_explore', '--example', 'decision_timing']);
  const timing = join(process.env.CARGO_TARGET_DIR ?? 'target', 'release', 'examples', 'decision_timing');
  const nativeRound = () => Number(execFileSync(timing, ['200'], { encoding: 'utf8' }).trim());
  const before = nativeRound();
  const wasmDecision = await page.evaluate(async (repeats) => {
    const core = await import('./widgets/core.js').then((m) => m.loadCore());
    const run = new core.ExplorationRun(1, 'utility', 0.35);
    run.stepMany(150);
    // As natively: the cores run slower for the first tens of milliseconds after an idle
    // spell, so decide untimed for 0.3 s first.
    const warm = performance.now();
    while (performance.now() - warm < 300) run.decideCount();
    // performance.now() is coarsened in the browser (0.1 ms steps), so time rounds of 100
    // decisions: a round's median is then good to 1 µs a decision.
    const times = [];
    for (let i = 0; i < repeats / 100; i++) {
      const started = performance.now();
      for (let k = 0; k < 100; k++) run.decideCount();
      times.push((performance.now() - started) / 100);
    }
    run.free();
    times.sort((a, b) => a - b);
    return times[Math.floor(times.length / 2)];
  }, 2000);
  const after = nativeRound();
  const native = (before + after) / 2;
  budget('one decision, native', native, 0.060, 'ms');
  budget('one decision, wasm ÷ native', wasmDecision / native, 1.25, '×');
  results.at(-1).detail = `median ${wasmDecision.toFixed(3)} ms in wasm, ${native.toFixed(3)} ms native `
    + `(${before.toFixed(3)} just before, ${after.toFixed(3)} just after)`;
} finally {
  await browser.close();
  server.kill();
}

if (process.argv.includes('--json')) console.log(JSON.stringify(results, null, 2));
else for (const r of results) {
  const v = r.value.toFixed(r.unit === '×' || r.value < 1 ? 3 : 1);
  console.log(`${r.ok ? 'ok  ' : 'OVER'} ${r.name.padEnd(36)} ${v} ${r.unit} (budget ${r.limit} ${r.unit})${r.detail ? ` — ${r.detail}` : ''}`);
}
process.exit(results.every((r) => r.ok) ? 0 : 1);
