// Drawing for <stopping-curve>: pure functions of plain data (the core's stoppingCurve
// chart) and a builder (`svg` from base.js in the page, a tree builder under node).
import { UNIT_SPACE, bits, fixed, metres, milliseconds, percent, roughMetres } from '../format.js';

/** The band whose range `above < ε ≤ up_to` holds ε (the core's bands cover every ε ≥ 0). */
export function pickStop(bands, epsilon) {
  const band = bands.find(
    (b) => (b.above == null || epsilon > b.above) && (b.up_to == null || epsilon <= b.up_to),
  );
  return band ? band.stop : bands[bands.length - 1].stop;
}

/** The readout sentence, in the chapter's terms but our own words. */
export function describeStop(stop, chart, epsilon) {
  const eps = `At ε = ${epsilon}${UNIT_SPACE}b/m`;
  if (stop.reason !== 'gain_rate') {
    return `${eps} the floor never fires: the run drives all ${roughMetres(chart.total_distance_m)} and ends `
      + `(${stop.reason.replace('_', ' ')}) with all ${bits(chart.full_cleared_bits)} it can clear.`;
  }
  return `${eps} the robot stops at ${roughMetres(stop.distance_m)} holding ${percent(stop.share, 0)} of the information; `
    + `the remaining ${roughMetres(stop.remaining_m)} would buy ${percent(stop.remaining_share, 0)}.`;
}

/** The status line under the figure once a run has been computed in `ms` milliseconds. */
export const runText = ({ seed, policy, w_c }, chart, ms) =>
  `seed ${seed}, ${policy}, w_C = ${w_c}: ${roughMetres(chart.total_distance_m)} `
  + `and ${bits(chart.full_cleared_bits)} with the floor off · computed in ${milliseconds(ms)}`;

/** Round tick step (1, 2 or 5 × 10^k) giving about `count` ticks over `span`. */
export function tickStep(span, count) {
  const raw = span / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((f) => f * mag).find((s) => s >= raw) ?? 10 * mag;
}

/** The figure's width and height for a container `clientWidth` px wide (0 before layout). */
export function figureSize(clientWidth) {
  const width = Math.max(300, Math.min(960, Math.round(clientWidth || 640)));
  return { width, height: width < 520 ? 300 : 340 };
}

/**
 * Plot areas and scales: the curve on top, the decisions' best I/C below it. `rateMax`
 * is the top of the rate panel (the slider's largest ε).
 */
export function geometry(chart, width, height, rateMax) {
  const left = 46, right = width - 14;
  const top = 22, bottom = height - 40;
  const split = top + Math.round((bottom - top) * 0.58);
  const rateTop = split + 34;
  // The distance axis ends on a round tick, so the last label sits at the edge.
  const step = tickStep(chart.total_distance_m || 1, width < 520 ? 4 : 8);
  // (A budget overshoot of a fraction of a cell does not earn a whole extra tick.)
  const maxX = Math.max(step, Math.ceil(chart.total_distance_m / step - 0.01) * step);
  // Rates crowd near zero; a square-root scale spreads the few b/m where floors bite.
  const yRate = (r) => bottom - Math.sqrt(Math.min(Math.max(r, 0), rateMax) / rateMax) * (bottom - rateTop);
  return {
    width, height, left, right, top, bottom, step, maxX, rateMax,
    curveBottom: split, rateTop,
    x: (m) => left + (m / maxX) * (right - left),
    y: (share) => split - share * (split - top),
    yRate,
  };
}

function axes(svg, g) {
  const out = [];
  const { step } = g;
  for (let m = 0; m <= g.maxX + 1e-9; m += step) {
    out.push(
      svg('line', { class: 'sc-grid', x1: g.x(m), x2: g.x(m), y1: g.top, y2: g.curveBottom }),
      svg('line', { class: 'sc-grid', x1: g.x(m), x2: g.x(m), y1: g.rateTop, y2: g.bottom }),
      svg('text', { class: 'sc-tick', x: g.x(m), y: g.bottom + 15, 'text-anchor': 'middle' }, `${m}`),
    );
  }
  for (const share of [0, 0.25, 0.5, 0.75, 1]) {
    out.push(
      svg('line', { class: 'sc-grid', x1: g.left, x2: g.right, y1: g.y(share), y2: g.y(share) }),
      svg('text', { class: 'sc-tick', x: g.left - 5, y: g.y(share) + 4, 'text-anchor': 'end' }, `${share * 100}%`),
    );
  }
  for (const r of [0, 2, 5, 10, 20, g.rateMax]) {
    out.push(svg('line', { class: 'sc-grid', x1: g.left, x2: g.right, y1: g.yRate(r), y2: g.yRate(r) }));
    out.push(svg('text', { class: 'sc-tick', x: g.left - 5, y: g.yRate(r) + 4, 'text-anchor': 'end' }, `${r}`));
  }
  out.push(
    svg('line', { class: 'sc-axis', x1: g.left, x2: g.right, y1: g.curveBottom, y2: g.curveBottom }),
    svg('line', { class: 'sc-axis', x1: g.left, x2: g.right, y1: g.bottom, y2: g.bottom }),
    svg('text', { class: 'sc-label', x: g.right, y: g.height - 6, 'text-anchor': 'end' }, 'distance driven (m)'),
    svg('text', { class: 'sc-label', x: g.left, y: g.top - 9 }, 'information cleared, share of the full run'),
    svg('text', { class: 'sc-label', x: g.left, y: g.rateTop - 9 }, 'best I/C at each decision, b/m (√ scale)'),
  );
  return out;
}

/** The curve, solid up to the stop and dashed beyond it: what the floor gives up. */
function curve(svg, g, points, stop) {
  // Path coordinates to a tenth of a pixel: finer is invisible and only lengthens `d`.
  const path = (pts) => pts.map((p, i) => `${i ? 'L' : 'M'}${g.x(p.distance_m).toFixed(1)},${g.y(p.share).toFixed(1)}`).join('');
  return [
    svg('path', { class: 'sc-curve-rest', d: path(points.slice(stop.point)) }),
    svg('path', { class: 'sc-curve', d: path(points.slice(0, stop.point + 1)) }),
  ];
}

/** Each decision's best rate; the floor fires at the first dot under the ε line. */
function rates(svg, g, decisions, stop, epsilon) {
  const dots = decisions.map((d) => {
    const fired = d.point === stop.point && stop.reason === 'gain_rate';
    const cls = `sc-rate${fired ? ' sc-rate-fired' : ''}`;
    const x = g.x(d.distance_m), y = g.yRate(d.best_rate);
    const tip = svg('title', {}, `${metres(d.distance_m)}: best I/C ${fixed(d.best_rate)}${UNIT_SPACE}b/m`);
    // Off the scale (above the slider's range): a triangle pointing up, not a clipped dot.
    return d.best_rate > g.rateMax
      ? svg('path', { class: cls, d: `M${x - 4},${y + 3}L${x + 4},${y + 3}L${x},${y - 4}Z` }, tip)
      : svg('circle', { class: cls, cx: x, cy: y, r: 2.5 }, tip);
  });
  const y = g.yRate(epsilon);
  return [
    ...dots,
    svg('line', { class: 'sc-eps', x1: g.left, x2: g.right, y1: y, y2: y }),
    svg('text', { class: 'sc-eps-label', x: g.right - 2, y: y - 4, 'text-anchor': 'end' }, `ε = ${epsilon}`),
  ];
}

/** The stop: a dot on the curve, guides to both axes and both panels, and its label. */
function marker(svg, g, stop) {
  const x = g.x(stop.distance_m), y = g.y(stop.share);
  const onRight = x > (g.left + g.right) / 2;
  return [
    svg('line', { class: 'sc-stop-line', x1: x, x2: x, y1: g.top, y2: g.curveBottom }),
    svg('line', { class: 'sc-stop-line', x1: x, x2: x, y1: g.rateTop, y2: g.bottom }),
    svg('line', { class: 'sc-stop-line', x1: g.left, x2: x, y1: y, y2: y }),
    svg('circle', { class: 'sc-stop', cx: x, cy: y, r: 5 }),
    svg('text', {
      class: 'sc-stop-label', x: onRight ? x - 8 : x + 8, y: Math.min(g.curveBottom - 6, y + 18),
      'text-anchor': onRight ? 'end' : 'start',
    }, `stop: ${roughMetres(stop.distance_m)}, ${percent(stop.share, 0)}`),
  ];
}

/**
 * The whole figure for the chart at ε = `epsilon`, stopping at `stop`: `{ viewBox,
 * children }` for an `<svg>` `width` × `height` px. `title` (the readout) names it
 * for assistive technology, under the id `titleId` the svg's aria-labelledby points to.
 */
export function stoppingFigure(svg, { chart, epsilon, stop, width, height, rateMax, title, titleId }) {
  const g = geometry(chart, width, height, rateMax);
  return {
    viewBox: `0 0 ${width} ${height}`,
    children: [
      svg('title', { id: titleId }, title),
      ...axes(svg, g),
      ...curve(svg, g, chart.points, stop),
      ...rates(svg, g, chart.decisions, stop, epsilon),
      ...marker(svg, g, stop),
    ],
  };
}
