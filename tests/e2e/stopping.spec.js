// <stopping-curve> and the live <ablation-table> on the served chapter page.
import { test, expect } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { savedFile } from './saved.js';
import { fileURLToPath } from 'node:url';
import { expectPicture } from './picture.js';
import { LIMITS } from './limits.js';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const SHOTS = '/tmp/shots';

/** The native example's `--json` rows for 10 seeds at `wC` (one Summary per line). */
function nativeRuns(wC) {
  const out = execFileSync(
    'cargo',
    ['run', '--release', '-q', '-p', 'ch24_explore', '--example', 'autonomous_explore', '--',
      '--seeds', '10', '--w-c', String(wC), '--json'],
    { cwd: ROOT, encoding: 'utf8', timeout: 600_000, maxBuffer: 1 << 24 },
  );
  return out.trim().split('\n').map((l) => JSON.parse(l));
}

// An independent aggregation of the native rows, formatted like the table's cells.
const median = (v) => {
  if (!v.length) return null;
  const s = [...v].sort((a, b) => a - b);
  const n = s.length;
  return n % 2 ? s[(n - 1) / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
};
const mean = (v) => v.reduce((a, b) => a + b, 0) / v.length;
// A value and its unit are joined by a no-break space, as the widgets print them (format.js).
const m = (x) => (x == null ? '—' : `${x.toFixed(1)}\u00a0m`);
function expectedCells(runs, policy) {
  const rs = runs.filter((r) => r.policy === policy);
  const reached = rs.filter((r) => r.reached_target).map((r) => r.distance_to_target_m);
  return [
    `${reached.length} / ${rs.length}`,
    m(median(reached)),
    m(mean(rs.map((r) => r.total_distance_m))),
    `${Math.round(mean(rs.map((r) => r.final_entropy_bits)))}\u00a0b`,
    `${(100 * mean(rs.map((r) => r.cells_resolved))).toFixed(1)}%`,
    mean(rs.map((r) => r.bits_per_metre)).toFixed(1),
  ];
}

const FIELDS = ['policy', 'seed', 'w_c', 'reached_target', 'distance_to_target_m', 'total_distance_m',
  'final_entropy_bits', 'cells_resolved', 'bits_per_metre', 'stop_reason', 'digest'];

async function tableCells(page) {
  return page.locator('ablation-table tbody tr').evaluateAll((rows) =>
    rows.map((r) => ({ policy: r.dataset.policy, cells: [...r.querySelectorAll('td')].map((td) => td.textContent) })));
}

/** Sets the chaser's w-c and resolves the table that follows it, with its timings. */
async function followWc(page, wC) {
  return page.evaluate(async (value) => {
    const table = document.querySelector('ablation-table');
    const next = table.nextTable(value);
    document.getElementById('chaser').setAttribute('w-c', String(value));
    const { w_c, ms, wallMs, table: result } = await next;
    return { w_c, ms, wallMs, runs: result.runs };
  }, wC);
}

test.describe('stopping curve', () => {
  test('the curve saves as CSV and JSON, equal to the native --stopping-csv and --stopping-json', async ({ page }) => {
    test.setTimeout(300_000);
    const native = (flag) => execFileSync('cargo', ['run', '--release', '-q', '-p', 'ch24_explore', '--example',
      'autonomous_explore', '--', flag], { cwd: ROOT, encoding: 'utf8', timeout: 240_000 });
    await page.goto('/');
    const widget = page.locator('stopping-curve');
    await widget.scrollIntoViewIfNeeded();
    await expect(widget.locator('circle.sc-stop')).toHaveCount(1);
    const saved = (ext) => savedFile(page, widget.locator(`button.save-${ext}`), new RegExp(`^stopping-curve.*\\.${ext}$`));
    const csv = await saved('csv');
    expect(csv).toBe(native('--stopping-csv'));
    expect(csv.split('\r\n')[0]).toBe('distance_m,cleared_bits,share');
    expect(JSON.parse(await saved('json'))).toEqual(JSON.parse(native('--stopping-json')));
  });

  test('renders, and its stop readout follows the ε slider from the keyboard', async ({ page }) => {
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto('/');
    const widget = page.locator('stopping-curve');
    await widget.scrollIntoViewIfNeeded();
    const readout = widget.locator('.sc-readout');
    await expect(readout).toContainText('At ε = 4 b/m');
    await expect(widget.locator('path.sc-curve')).toHaveAttribute('d', /^M[\d.]+,[\d.]+L/);
    await expect(widget.locator('circle.sc-stop')).toHaveCount(1);
    expect(await widget.locator('circle.sc-rate').count()).toBeGreaterThan(3);
    const before = await readout.textContent();

    const slider = widget.locator('input[type=range]');
    await slider.focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowLeft'); // 4 → 2 b/m
    await expect(widget.locator('output.sc-eps-value')).toHaveText('2.0');
    await expect(readout).toContainText('At ε = 2 b/m');
    expect(await readout.textContent()).not.toBe(before);
    // The permalink carries ε.
    expect(await page.evaluate(() => location.hash)).toContain('stopping.epsilon=2');
    expect(errors).toEqual([]);
  });

  test('a higher floor stops earlier, holding less', async ({ page }) => {
    await page.goto('/');
    const stops = await page.evaluate(async () => {
      const el = document.getElementById('stopping');
      await el.whenReady();
      const at = (eps) => new Promise((resolve) => {
        el.addEventListener('stop', (e) => resolve({ ...e.detail.stop, text: el.shadowRoot.querySelector('.sc-readout').textContent }), { once: true });
        el.setAttribute('epsilon', String(eps));
      });
      await new Promise((r) => (el.chart ? r() : el.addEventListener('stop', r, { once: true })));
      return { low: await at(2), high: await at(8), off: await at(0) };
    });
    expect(stops.high.distance_m).toBeLessThan(stops.low.distance_m);
    expect(stops.high.share).toBeLessThan(stops.low.share);
    expect(stops.low.reason).toBe('gain_rate');
    expect(stops.low.text).toMatch(/stops at [\d.]+\sm holding \d+\s% of the information; the remaining [\d.]+\sm would buy \d+\s%/);
    expect(stops.off.share).toBe(1);
    expect(stops.off.text).toContain('the floor never fires');
  });

  test('bad attributes get a clamp note or a clear message, never a blank figure', async ({ page }) => {
    const { epsilon, seed } = LIMITS.chaser;
    await page.goto('/');
    for (const [attrs, expected] of [
      [{ epsilon: 'abc' }, `epsilon="abc" is not a number; using ${epsilon.default}.`],
      [{ epsilon: '-3' }, `epsilon="-3" is outside ${epsilon.min}–${epsilon.max}; clamped to ${epsilon.min}.`],
      [{ seed: '1e99' }, `seed="1e99" is outside ${seed.min}–${seed.max}; clamped to ${seed.max}.`],
    ]) {
      const got = await page.evaluate(async (a) => {
        const el = document.createElement('stopping-curve');
        for (const [k, v] of Object.entries(a)) el.setAttribute(k, v);
        document.querySelector('main').append(el);
        await el.whenReady();
        await new Promise((r) => (el.chart ? r() : el.addEventListener('stop', r, { once: true })));
        const out = {
          messages: el.shadowRoot.querySelector('.messages').textContent,
          readout: el.shadowRoot.querySelector('.sc-readout').textContent,
          state: el.state,
        };
        el.remove();
        return out;
      }, attrs);
      expect(got.messages).toContain(expected);
      expect(got.readout).toMatch(/^At ε = /);
      expect(got.state).toBe('ready');
    }
  });
});

test.describe('live ablation table', () => {
  test.setTimeout(600_000);

  test('equals the native autonomous_explore --json figures, following the chaser\'s w-c', async ({ page }) => {
    await page.goto('/');
    const table = page.locator('ablation-table');
    await table.scrollIntoViewIfNeeded();
    for (const wC of [0.35, 1.2]) {
      const native = nativeRuns(wC);
      expect(native).toHaveLength(30);
      const live = await followWc(page, wC);
      expect(live.w_c).toBe(wC);
      console.log(`live table at w_C = ${wC}: ${live.wallMs.toFixed(0)} ms wall, longest share ${live.ms.toFixed(0)} ms`);
      expect(live.runs).toHaveLength(30);
      for (const [i, row] of native.entries()) {
        const got = Object.fromEntries(FIELDS.map((f) => [f, live.runs[i][f] ?? null]));
        const want = Object.fromEntries(FIELDS.map((f) => [f, row[f]]));
        expect(got, `${row.policy} seed ${row.seed}`).toEqual(want);
      }
      const shown = await tableCells(page);
      expect(shown.map((r) => r.policy)).toEqual(['lawnmower', 'nearest', 'utility']);
      for (const { policy, cells } of shown) expect(cells, policy).toEqual(expectedCells(native, policy));
      await expect(table.locator('tbody th').last()).toContainText(`= ${wC})`);
      await expect(table.locator('.at-status')).toContainText(/30 runs computed in [\d.]+\ss in \d Web Workers?/);
    }
  });

  test('the table saves as CSV and JSON, equal to the native --csv and --table-json', async ({ page }) => {
    test.setTimeout(300_000);
    const native = (flag) => execFileSync('cargo', ['run', '--release', '-q', '-p', 'ch24_explore', '--example',
      'autonomous_explore', '--', flag, '--w-c', '0.6'], { cwd: ROOT, encoding: 'utf8', timeout: 240_000 });
    await page.goto('/');
    const table = page.locator('ablation-table');
    await table.scrollIntoViewIfNeeded();
    await page.evaluate(() => document.querySelector('ablation-table').whenReady());
    await followWc(page, 0.6);
    const saved = (ext) => savedFile(page, table.locator(`button.save-${ext}`), new RegExp(`^ablation-table.*\\.${ext}$`));
    const csv = await saved('csv');
    expect(csv).toBe(native('--csv'));
    expect(csv.split('\r\n')).toHaveLength(5); // the header, a row per policy, the last line's end
    expect(JSON.parse(await saved('json'))).toEqual(JSON.parse(native('--table-json')));
  });

  test('computes off the main thread: timers keep firing while the table fills', async ({ page }) => {
    await page.goto('/');
    await page.locator('ablation-table').scrollIntoViewIfNeeded();
    await page.evaluate(() => document.querySelector('ablation-table').whenReady());
    await followWc(page, 0.35); // warm: the workers have loaded their wasm
    const measure = (wC) => page.evaluate(async (value) => {
      const table = document.querySelector('ablation-table');
      let last = performance.now();
      let maxGap = 0;
      let ticks = 0;
      const timer = setInterval(() => {
        const now = performance.now();
        maxGap = Math.max(maxGap, now - last);
        last = now;
        ticks++;
      }, 16);
      const next = table.nextTable(value);
      document.getElementById('chaser').setAttribute('w-c', String(value));
      const { ms, wallMs } = await next;
      clearInterval(timer);
      return { wC: value, ms, wallMs, maxGap, ticks };
    }, wC);
    const runs = [];
    for (const wC of [0.6, 1.2, 0.0, 2.0, 0.35]) runs.push(await measure(wC));
    for (const r of runs) {
      console.log(`live table at w_C = ${r.wC}: ${r.wallMs.toFixed(0)} ms wall (longest share ${r.ms.toFixed(0)} ms), `
        + `${r.ticks} timer ticks, longest main-thread gap ${r.maxGap.toFixed(0)} ms`);
      expect(r.maxGap).toBeLessThan(200); // the page never froze
      expect(r.ticks).toBeGreaterThan(r.wallMs / 16 / 3);
    }
    // Native, same machine, same moment: what the load on the machine costs.
    const native = execFileSync('cargo', ['run', '--release', '-q', '-p', 'ch24_explore', '--example',
      'autonomous_explore', '--', '--seeds', '10'], { cwd: ROOT, encoding: 'utf8', timeout: 600_000 });
    console.log(`native: ${native.match(/30 runs in [\d.]+ s/)?.[0]}`);
    // The ≤ 1 s budget is a measurement, not a pass/fail here (a loaded CI machine would
    // turn it into a flake): scripts/budgets.mjs reports the live table's time.
    const walls = runs.map((r) => r.wallMs).sort((a, b) => a - b);
    console.log(`live table median wall time ${walls[Math.floor(walls.length / 2)].toFixed(0)} ms`);
  });

  test('a moving slider is followed: each batch starts from the newest w_C, and the last is the slider\'s', async ({ page }) => {
    await page.goto('/');
    await page.evaluate(() => document.querySelector('ablation-table').whenReady());
    const got = await page.evaluate(async () => {
      const table = document.querySelector('ablation-table');
      const chaser = document.getElementById('chaser');
      const seen = [];
      table.addEventListener('computed', (e) => seen.push(e.detail.w_c));
      if (!table.table) await table.nextTable(); // the first table at page load
      seen.length = 0;
      const started = [];
      table.addEventListener('computing', (e) => started.push(e.detail.w_c));
      const values = [0.5, 0.8, 1.1, 1.4];
      for (const v of values) {
        chaser.setAttribute('w-c', String(v));
        await new Promise((r) => setTimeout(r, 40)); // a drag: far quicker than a batch
      }
      const last = table.table?.w_c === 1.4 ? table.table : await table.nextTable(1.4);
      await new Promise((r) => setTimeout(r, 500));
      return { seen, started, last: last.w_c, busy: table.classList.contains('computing') };
    });
    // The first move starts a batch at once (no wait for the slider to settle), and that
    // table is shown although the slider has moved on.
    expect(got.started[0]).toBe(0.5);
    expect(got.seen[0]).toBe(0.5);
    // Every batch that started was shown, none dropped.
    expect(got.started).toEqual(got.seen);
    // Later batches start from the newest value: each table is for a value the slider
    // passed, in the slider's order, none twice, and the last is where it stopped.
    expect(got.seen.at(-1)).toBe(1.4);
    expect(got.seen.every((v, i) => [0.5, 0.8, 1.1, 1.4].includes(v) && (i === 0 || v > got.seen[i - 1]))).toBe(true);
    expect(got.last).toBe(1.4);
    expect(got.busy).toBe(false);
  });

  test('dragging the chaser\'s w_C slider: tables land while it moves, and the last is where it stopped', async ({ page }) => {
    await page.goto('/');
    await page.evaluate(() => document.querySelector('ablation-table').whenReady());
    await page.evaluate(async () => {
      const table = document.querySelector('ablation-table');
      if (!table.table) await table.nextTable(); // the first table at page load
      window.__tables = [];
      window.__released = false;
      table.addEventListener('computed', (e) => {
        const entry = { w_c: e.detail.w_c, during: !window.__released };
        window.__tables.push(entry);
        // Once the widget has gone on to the next batch: is the table that landed legible?
        queueMicrotask(() => {
          entry.next = table.classList.contains('computing');
          entry.dimmed = table.matches('.computing:not(.following)');
        });
      });
    });
    const slider = page.locator('frontier-chaser input[name="w-c"]');
    await slider.scrollIntoViewIfNeeded();
    const box = await slider.boundingBox();
    const y = box.y + box.height / 2;
    // A drag from the left end to three quarters, longer than a batch takes.
    await page.mouse.move(box.x + 4, y);
    await page.mouse.down();
    const passed = new Set();
    // About 3.5 s: several batches even on a loaded machine.
    for (let k = 0; k <= 40; k++) {
      await page.mouse.move(box.x + 4 + (k / 40) * 0.75 * (box.width - 8), y);
      await page.waitForTimeout(80);
      passed.add(Number(await slider.inputValue()));
    }
    await page.evaluate(() => { window.__released = true; });
    await page.mouse.up();
    const final = Number(await slider.inputValue());
    // The table for where it stopped (already shown, on a machine quicker than the drag).
    const last = await page.evaluate((v) => {
      const table = document.querySelector('ablation-table');
      return table.table?.w_c === v ? table.table : table.nextTable(v);
    }, final);
    const tables = await page.evaluate(() => window.__tables);
    // The table followed the drag: at least one table landed before the release, each for
    // a value the slider passed, in the drag's order, and the last one is the slider's.
    expect(tables.filter((t) => t.during).length).toBeGreaterThan(0);
    // A table that lands while the next batch computes is not dimmed: it is the one to read.
    for (const t of tables.filter((x) => x.next)) expect(t.dimmed).toBe(false);
    expect(tables.some((t) => t.next)).toBe(true);
    expect(tables.every((t, i) => passed.has(t.w_c) && (i === 0 || t.w_c > tables[i - 1].w_c))).toBe(true);
    expect(last.w_c).toBe(final);
    await expect(page.locator('ablation-table tbody th').last()).toContainText(`= ${final})`);
  });

  test('a table moved in the page before its first batch still fills, and follows the chaser', async ({ page }) => {
    await page.goto('/');
    const got = await page.evaluate(async () => {
      const table = document.querySelector('ablation-table');
      await table.whenReady();
      const parent = table.parentElement;
      table.remove(); // before the first batch has started
      parent.append(table);
      const first = table.table ?? (await table.nextTable()).table;
      const next = table.nextTable(1.2);
      document.getElementById('chaser').setAttribute('w-c', '1.2');
      return { first: first.runs.length, followed: (await next).w_c };
    });
    expect(got).toEqual({ first: 30, followed: 1.2 });
  });

  test('a malformed w-c on the chaser is named in the table, which uses the default', async ({ page }) => {
    await page.goto('/');
    const got = await page.evaluate(async () => {
      const table = document.querySelector('ablation-table');
      await table.whenReady();
      if (!table.table) await table.nextTable(); // the first table at page load (0.35)
      // Away from the default first, so that the default's table is the malformed value's.
      const away = table.nextTable(1.2);
      document.getElementById('chaser').setAttribute('w-c', '1.2');
      await away;
      const next = table.nextTable();
      document.getElementById('chaser').setAttribute('w-c', 'abc');
      const { w_c } = await next;
      return { w_c, note: table.shadowRoot.querySelector('.at-note').textContent };
    });
    expect(got.w_c).toBe(0.35);
    expect(got.note).toContain('w-c="abc" is not a number; using 0.35. (on #chaser)');
  });

  test('without JavaScript the table still says what it would show', async ({ browser, baseURL }) => {
    const context = await browser.newContext({ javaScriptEnabled: false });
    const page = await context.newPage();
    await page.goto(baseURL);
    await expect(page.locator('ablation-table .no-js')).toBeVisible();
    await context.close();
  });
});

test('at desktop and phone widths, light and dark, the curve, its stop and the table are drawn inside the figure (screenshots kept)', async ({ page }) => {
  mkdirSync(SHOTS, { recursive: true });
  const policies = LIMITS.chaser.policy.values;
  for (const scheme of ['light', 'dark']) {
    for (const width of [1200, 390]) {
      const where = `${width} px ${scheme}`;
      await page.emulateMedia({ colorScheme: scheme });
      await page.setViewportSize({ width, height: 900 });
      await page.goto('/');
      const drawn = await page.evaluate(async () => {
        const table = document.querySelector('ablation-table');
        const curve = document.getElementById('stopping');
        await Promise.all([curve.whenReady(), table.whenReady()]);
        await Promise.all([
          table.table ? null : table.nextTable(),
          curve.chart ? null : new Promise((r) => curve.addEventListener('stop', r, { once: true })),
        ]);
        const root = curve.shadowRoot;
        const [, , w, h] = root.querySelector('svg.sc-chart').getAttribute('viewBox').split(/\s+/).map(Number);
        const d = ['path.sc-curve', 'path.sc-curve-rest'].map((css) => root.querySelector(css).getAttribute('d')).join(' ');
        const stop = root.querySelector('circle.sc-stop');
        return {
          w, h, d, stop: stop && [Number(stop.getAttribute('cx')), Number(stop.getAttribute('cy'))],
          rows: [...table.shadowRoot.querySelectorAll('tbody tr')].map((r) => r.dataset.policy),
        };
      });
      // The curve (to the stop, and the rest): many points, every one inside the chart; the stop too.
      expect(drawn.d, where).toMatch(/^M[\d.]+,[\d.]+L/);
      const xy = drawn.d.match(/-?[\d.]+/g).map(Number);
      expect(xy.length, where).toBeGreaterThan(20);
      for (let k = 0; k < xy.length; k += 2) {
        expect(xy[k], where).toBeGreaterThanOrEqual(0);
        expect(xy[k], where).toBeLessThanOrEqual(drawn.w);
        expect(xy[k + 1], where).toBeGreaterThanOrEqual(0);
        expect(xy[k + 1], where).toBeLessThanOrEqual(drawn.h);
      }
      expect(drawn.stop, where).not.toBeNull();
      expect(drawn.stop[0], where).toBeLessThanOrEqual(drawn.w);
      expect(drawn.stop[1], where).toBeLessThanOrEqual(drawn.h);
      // The table: one row per policy, in the core's order.
      expect(drawn.rows, where).toEqual(policies);
      await expectPicture(page, '#stopping', scheme);
      await expectPicture(page, 'ablation-table', scheme);
      await page.locator('#stopping-curve-figure').screenshot({ path: `${SHOTS}/stopping-curve-${width}-${scheme}.png` });
      await page.locator('ablation-table').screenshot({ path: `${SHOTS}/stopping-table-${width}-${scheme}.png` });
    }
  }
});
