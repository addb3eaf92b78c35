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

/**
 * What the chaser's map canvas shows now, read back from its pixels (after a fresh draw):
 * `unknown`, the share of cells the belief leaves at p = ½ whose corner pixel is the theme's
 * unknown colour; `unknownLum` and `freeLum`, the mean luminance of those corners and of the
 * corners of cells believed free (p < 0.1); `robot`, the share of the robot's disc (sampled
 * behind its heading line) in the theme's robot colour; `graph`, with a pose graph (SLAM),
 * its node count and the share of the nodes' centres in the overlay's colour (`drawn`), and
 * its loop closures clear of the nodes and the share of them in the truth's colour (`loopsDrawn`),
 * else null; `crossed`, the share of blacklisted targets whose centre (where the cross's two
 * strokes meet) is in the cross's colour (null with none listed).
 */
export function mapPixels(page) {
  return page.evaluate(() => {
    const el = document.querySelector('#chaser');
    el.draw();
    const { canvas } = el;
    const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    const at = (x, y) => {
      const o = 4 * (Math.round(y) * canvas.width + Math.round(x));
      return [data[o], data[o + 1], data[o + 2]];
    };
    const scratch = document.createElement('canvas').getContext('2d', { willReadFrequently: true });
    const rgb = (css) => {
      scratch.fillStyle = css;
      scratch.fillRect(0, 0, 1, 1);
      return [...scratch.getImageData(0, 0, 1, 1).data.slice(0, 3)];
    };
    const near = (a, b, d = 2) => a.every((v, i) => Math.abs(v - b[i]) <= d);
    const lum = (c) => (0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]) / 255;
    const w = el.run.width;
    const px = canvas.width / w;
    const logOdds = el.logOdds();
    const unknown = [];
    const free = [];
    logOdds.forEach((l, i) => {
      const corner = at((i % w) * px, Math.floor(i / w) * px);
      if (l === 0) unknown.push(corner);
      else if (l < -Math.log(9)) free.push(corner);
    });
    const style = getComputedStyle(el);
    const unknownRgb = rgb(style.getPropertyValue('--ch24-unknown').trim());
    const robotRgb = rgb(el.theme.robot);
    const [rx, ry] = el.run.robotCell().map((c) => (c + 0.5) * px);
    const back = el.run.pose().heading + Math.PI;
    const disc = [2, 3, 4, 5].map((r) => at(rx + r * Math.cos(back), ry + r * Math.sin(back)));
    const mean = (cs) => cs.reduce((s, c) => s + lum(c), 0) / cs.length;
    const g = el.run.graph();
    let graph = null;
    if (g) {
      // Node k at (x, y) metres is drawn at x / resolution cells, px backing pixels a cell.
      // Drawn at 0.9 opacity: within 22 of the colour over any cell, not the robot's blue.
      const share = (cs, css) => cs.filter((c) => near(c, rgb(css), 22)).length / cs.length;
      const m = (v) => (v / el.run.resolution) * px;
      const xy = [];
      for (let k = 0; k < g.nodes.length; k += 3) xy.push([m(g.nodes[k]), m(g.nodes[k + 1])]);
      const centres = xy.map(([x, y]) => at(x, y));
      const clear = (x, y) => Math.min(...xy.map(([nx, ny]) => Math.hypot(x - nx, y - ny)));
      // A loop closure is sampled at the point of its segment farthest from every node (the
      // nodes are drawn over it); one that lies under the nodes all along is not counted.
      const loops = [];
      for (let k = 0; k < g.factors.length; k += 3) {
        if (g.factors[k + 2] !== 1) continue;
        const [[ax, ay], [bx, by]] = [xy[g.factors[k]], xy[g.factors[k + 1]]];
        const samples = [1, 2, 3, 4, 5, 6, 7, 8, 9].map((t) => [ax + (bx - ax) * t / 10, ay + (by - ay) * t / 10]);
        const [x, y] = samples.reduce((best, p) => (clear(...p) > clear(...best) ? p : best));
        if (clear(x, y) > 4) loops.push(at(x, y));
      }
      graph = {
        nodes: centres.length, drawn: share(centres, el.theme.graph),
        loops: loops.length, loopsDrawn: loops.length ? share(loops, el.theme.truth) : null,
      };
    }
    const listed = el.listed ?? [];
    const cross = (k) => rgb(k === el.listedHighlight ? el.theme.focus : el.theme.fg);
    const crossed = listed.length
      ? listed.filter((l, k) => near(at(...l.target.map((c) => (c + 0.5) * px)), cross(k), 40)).length / listed.length
      : null;
    return {
      graph,
      crossed,
      cells: { unknown: unknown.length, free: free.length },
      unknown: unknown.filter((c) => near(c, unknownRgb)).length / unknown.length,
      unknownLum: mean(unknown),
      freeLum: mean(free),
      robot: disc.filter((c) => near(c, robotRgb, 8)).length / disc.length,
    };
  });
}
