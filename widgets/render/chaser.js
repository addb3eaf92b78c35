// Drawing for <frontier-chaser>: pure functions of plain data and a context (a canvas 2D
// context, or `h` for DOM rows), so that node can test them without a browser. The
// controls (sliders, selects, buttons) are controls/chaser.js's.
import { UNIT_SPACE, bits, fixed, metres, percent, plural } from '../format.js';

export const CELL_PX = 8; // backing-store pixels per map cell; CSS scales the canvas down

const centre = (c) => (c + 0.5) * CELL_PX;

/**
 * Unknown at p = ½, shading to free or occupied as the belief firms up: writes RGBA
 * bytes for each cell's log odds into `px` (an ImageData's data). `shown`, if given,
 * holds the log odds last shaded into `px` (NaN for none) and is brought up to date:
 * only the cells that changed are shaded again (a step changes a few hundred of 4800).
 */
export function shadeBelief(logOdds, px, { unknown, free, occupied }, shown = null) {
  for (let i = 0; i < logOdds.length; i++) {
    const l = logOdds[i];
    if (shown) {
      if (shown[i] === l) continue;
      shown[i] = l;
    }
    const p = 1 / (1 + Math.exp(-l));
    const end = p < 0.5 ? free : occupied;
    const t = Math.min(1, Math.abs(p - 0.5) * 2);
    const o = 4 * i;
    for (let c = 0; c < 3; c++) px[o + c] = unknown[c] + (end[c] - unknown[c]) * t;
    px[o + 3] = 255;
  }
}

/**
 * The map over the shaded cells: frontier cells, the remaining path, the candidates and
 * the robot. `scene` = { cells (an image of one pixel per cell), width (cells),
 * regionCells, regionIds, path ([x0, y0, x1, y1, …]), robot ([x, y]), heading,
 * candidates, highlight (candidate index or null), blacklisted (run.blacklisted()),
 * listedHighlight (index into blacklisted or null) }.
 */
export function drawMap(ctx, scene, theme) {
  const { width: w, candidates, highlight } = scene;
  ctx.imageSmoothingEnabled = false; // crisp cells, not a blur
  ctx.drawImage(scene.cells, 0, 0, ctx.canvas.width, ctx.canvas.height);

  // The region behind the highlighted candidate stands out, so the reader sees
  // which stretch of frontier its I was computed for. One path per colour: the cells
  // do not overlap, so this draws what a fill per cell would, at a fraction of the cost.
  const lit = highlight === null ? -1 : candidates[highlight]?.frontier ?? -1;
  ctx.globalAlpha = 0.85;
  for (const [colour, inLit] of [[theme.frontier, false], [theme.region, true]]) {
    ctx.beginPath();
    scene.regionCells.forEach((i, k) => {
      if ((scene.regionIds[k] === lit) === inLit) {
        ctx.rect((i % w) * CELL_PX + 1, Math.floor(i / w) * CELL_PX + 1, CELL_PX - 2, CELL_PX - 2);
      }
    });
    ctx.fillStyle = colour;
    ctx.fill();
  }
  ctx.globalAlpha = 1;

  const [rx, ry] = scene.robot.map(centre);
  const { path } = scene;
  if (path.length > 0) {
    ctx.strokeStyle = theme.robot;
    ctx.lineWidth = 2;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    ctx.moveTo(rx, ry);
    for (let k = 0; k < path.length; k += 2) ctx.lineTo(centre(path[k]), centre(path[k + 1]));
    ctx.stroke();
    ctx.setLineDash([]);
  }

  // The plain rings share one stroke; the chosen and the highlighted are drawn on top.
  const ring = (c, r) => {
    const [x, y] = c.target.map(centre);
    ctx.moveTo(x + r, y);
    ctx.arc(x, y, r, 0, 2 * Math.PI);
  };
  ctx.lineWidth = 2;
  ctx.strokeStyle = theme.candidate;
  ctx.beginPath();
  candidates.forEach((c, k) => {
    if (!c.chosen && k !== highlight) ring(c, 7);
  });
  ctx.stroke();
  candidates.forEach((c, k) => {
    if (!c.chosen && k !== highlight) return;
    const [x, y] = c.target.map(centre);
    ctx.lineWidth = k === highlight ? 4 : 2;
    ctx.strokeStyle = k === highlight ? theme.focus : theme.chosen;
    ctx.beginPath();
    ring(c, c.chosen ? 11 : 7);
    if (c.chosen) {
      // A cross-hair on the winner, so it reads without colour too.
      for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
        ctx.moveTo(x + 6 * dx, y + 6 * dy);
        ctx.lineTo(x + 15 * dx, y + 15 * dy);
      }
    }
    ctx.stroke();
  });

  // Grid rows grow downwards, as on the canvas, so the heading is drawn as is.
  const a = scene.heading;
  ctx.fillStyle = theme.robot;
  ctx.beginPath();
  ctx.arc(rx, ry, CELL_PX * 0.9, 0, 2 * Math.PI);
  ctx.fill();
  ctx.strokeStyle = theme.fg;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(rx, ry);
  ctx.lineTo(rx + Math.cos(a) * CELL_PX * 1.8, ry + Math.sin(a) * CELL_PX * 1.8);
  ctx.stroke();

  // Blacklisted targets, crossed out over everything (the robot may stand on one).
  (scene.blacklisted ?? []).forEach((l, k) => {
    const [x, y] = l.target.map(centre);
    const on = k === scene.listedHighlight;
    ctx.strokeStyle = on ? theme.focus : theme.fg;
    ctx.lineWidth = on ? 4 : 2.5;
    ctx.beginPath();
    for (const [dx, dy] of [[1, 1], [1, -1]]) {
      ctx.moveTo(x - 7 * dx, y - 7 * dy);
      ctx.lineTo(x + 7 * dx, y + 7 * dy);
    }
    ctx.stroke();
  });
}

/**
 * Bits per metre against distance, two lines from the run's points ({ distance_m,
 * recent_bits_per_metre, bits_per_metre }): the rate over the last metre of path, which
 * spikes when a room resolves at once, and, quieter, the run's average so far.
 */
export function drawSparkline(ctx, trace, theme) {
  const { width, height } = ctx.canvas;
  ctx.clearRect(0, 0, width, height);
  if (trace.length < 2) return;
  const maxD = Math.max(1, trace[trace.length - 1].distance_m);
  const keys = ['bits_per_metre', 'recent_bits_per_metre'];
  // Over the first couple of metres the rate is the first scan divided by almost
  // nothing; scale to what follows and let that start run off the top.
  let maxR = 1;
  const top = (p) => Math.max(...keys.map((k) => p[k]));
  for (const p of trace) if (p.distance_m >= 2) maxR = Math.max(maxR, top(p));
  if (maxR === 1) for (const p of trace) maxR = Math.max(maxR, top(p));
  const pad = 4;
  keys.forEach((key, line) => {
    ctx.strokeStyle = line ? theme.chosen : theme.muted;
    ctx.lineWidth = line ? 2 : 1.5;
    ctx.beginPath();
    trace.forEach((p, k) => {
      const x = pad + (p.distance_m / maxD) * (width - 2 * pad);
      const y = Math.max(0, height - pad - (p[key] / maxR) * (height - 2 * pad));
      if (k === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    });
    ctx.stroke();
  });
  ctx.fillStyle = theme.muted;
  ctx.font = '20px system-ui, sans-serif';
  ctx.textAlign = 'right';
  ctx.fillText(`${fixed(maxR, 0)}${UNIT_SPACE}b/m`, width - pad - 2, 22);
}

/** The candidate nearest the point (x, y) in cells, within a couple of cells of its marker; else null. */
export function candidateAt(candidates, x, y) {
  let best = null;
  let bestD = 2.5 ** 2;
  candidates.forEach((c, k) => {
    const d = (c.target[0] + 0.5 - x) ** 2 + (c.target[1] + 0.5 - y) ** 2;
    if (d < bestD) (bestD = d), (best = k);
  });
  return best;
}

/** Δ (the graph term), nats per degree of freedom: absent without a pose graph. */
export const graphGainText = (g, digits = 4) => fixed(g, digits);

/** A candidate's terms, `I 12.3 bits` (or `I = 12.3 bits` with `eq`), joined by `sep`. */
const figures = (c, sep, eq = ' ') => [
  `I${eq}${fixed(c.info_bits)}${UNIT_SPACE}bits`,
  `C${eq}${fixed(c.cost_m, 2)}${UNIT_SPACE}m`,
  ...(c.graph_gain == null ? [] : [`G${eq}${graphGainText(c.graph_gain)}${UNIT_SPACE}nats/dof`]),
  `U${eq}${fixed(c.utility, 2)}`,
].join(sep);

const what = (c) => (c.close_loop == null ? 'frontier' : `loop closure with node ${c.close_loop}`);

/** The tooltip over candidate `k`. */
export const tooltipText = (c, k) =>
  `#${k + 1}${c.chosen ? ' (chosen)' : ''}: ${what(c)}\n${figures(c, ' · ', ' = ')}`;

/** What the live region says when a decision is made. */
export const decisionText = (c) => (c.close_loop == null
  ? `Heading for frontier at ${c.target.join(', ')}: ${figures(c, ', ')}.`
  : `Going back to close the loop with node ${c.close_loop} at ${c.target.join(', ')}: ${figures(c, ', ')}.`);

/**
 * The candidate table's rows, built with `h`; `highlight(k | null)` is called when a row
 * gains or loses focus or the pointer. No candidates gives one row saying why.
 */
export function candidateRows(h, candidates, policy, highlight) {
  if (candidates.length === 0) {
    const why = policy === 'lawnmower'
      ? 'The lawnmower scores nothing: it follows a sweep written before it saw the map.'
      : 'No candidates.';
    return [h('tr', {}, h('td', { colspan: 6, class: 'empty', text: why }))];
  }
  return candidates.map((c, k) => h('tr', {
    tabindex: 0, 'data-k': k, class: c.chosen ? 'chosen' : null,
    'aria-label': `candidate ${k + 1}${c.chosen ? ', chosen' : ''}: ${what(c)}, target ${c.target.join(', ')}, ` +
      `${figures(c, ', ')}`,
    onfocus: () => highlight(k),
    onblur: () => highlight(null),
    onpointerenter: () => highlight(k),
    onpointerleave: () => highlight(null),
  },
  h('td', { text: c.chosen ? `${k + 1} ✓` : String(k + 1) }),
  h('td', { text: `${c.target[0]}, ${c.target[1]}` }),
  h('td', { class: 'info', text: fixed(c.info_bits) }),
  h('td', { class: 'cost', text: fixed(c.cost_m, 2) }),
  h('td', { class: 'graph', text: graphGainText(c.graph_gain, 3) }),
  h('td', { class: 'utility', text: fixed(c.utility, 2) })));
}

/** The SLAM readouts' text from run.slamReadouts() (null with ideal localization). */
export function slamReadoutTexts(r) {
  if (!r) return { trajectory: '—', mapError: '—', dopt: '—', closures: '—' };
  return {
    trajectory: metres(r.trajectory_error_m, 3),
    mapError: plural(r.map_error_cells, 'cell'),
    dopt: r.ln_d_opt === null ? '—' : fixed(r.ln_d_opt, 3),
    closures: String(r.loop_closures),
  };
}

/**
 * The pose graph over the map (run.graph(), metres; `resolution` metres per cell): the
 * true trajectory faint and dashed, odometry factors and nodes in the estimate's colour,
 * loop closures thick in the truth's, and the true robot as a ring.
 */
export function drawGraph(ctx, graph, resolution, theme) {
  if (!graph) return;
  const px = (m) => (m / resolution) * CELL_PX;
  const { nodes, factors, true_path: truePath, true_pose: truePose } = graph;
  ctx.save();
  ctx.globalAlpha = 0.45;
  ctx.strokeStyle = theme.truth;
  ctx.lineWidth = 1.5;
  ctx.setLineDash([3, 3]);
  ctx.beginPath();
  for (let k = 0; k < truePath.length; k += 2) {
    if (k === 0) ctx.moveTo(px(truePath[0]), px(truePath[1]));
    else ctx.lineTo(px(truePath[k]), px(truePath[k + 1]));
  }
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.globalAlpha = 0.9;
  for (const [loop, colour, width] of [[0, theme.graph, 1.5], [1, theme.truth, 3]]) {
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.beginPath();
    for (let k = 0; k < factors.length; k += 3) {
      if (factors[k + 2] !== loop) continue;
      const [a, b] = [3 * factors[k], 3 * factors[k + 1]];
      ctx.moveTo(px(nodes[a]), px(nodes[a + 1]));
      ctx.lineTo(px(nodes[b]), px(nodes[b + 1]));
    }
    ctx.stroke();
  }
  ctx.fillStyle = theme.graph;
  ctx.beginPath();
  for (let k = 0; k < nodes.length; k += 3) {
    ctx.moveTo(px(nodes[k]) + 2.5, px(nodes[k + 1]));
    ctx.arc(px(nodes[k]), px(nodes[k + 1]), 2.5, 0, 2 * Math.PI);
  }
  ctx.fill();
  ctx.globalAlpha = 1;
  ctx.strokeStyle = theme.truth;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.arc(px(truePose[0]), px(truePose[1]), CELL_PX * 0.9, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.restore();
}

/** The readouts' text for the run's latest trace point; `h0` is the initial entropy in bits. */
export function readoutTexts(last, h0) {
  return {
    distance: metres(last.distance_m, 2),
    entropy: bits(last.entropy_bits),
    cleared: bits(h0 - last.entropy_bits),
    resolved: percent(last.cells_resolved),
    rate: fixed(last.bits_per_metre),
    steps: String(last.step),
  };
}

/**
 * Why the run ended, in the core's words (`reasons` is widgetLimits().chaser.stop_reasons;
 * an unknown reason prints as it is), with what it leaves: the frontier regions still on
 * the map and the targets the blacklist gave up. `summary` is the run's summary.
 */
export function stopText(summary, reasons) {
  const reason = summary.stop_reason;
  const words = reasons.find((r) => r.value === reason)?.words ?? reason;
  const left = [];
  if (summary.frontiers_left > 0) left.push(`${plural(summary.frontiers_left, 'frontier region')} left`);
  if (summary.blacklisted > 0) left.push(`${plural(summary.blacklisted, 'target')} blacklisted`);
  return left.length ? `${words} (${left.join(', ')})` : words;
}

/** Why a target is on the blacklist: `l` is one of run.blacklisted(), `rule` the core's rule. */
export const listedText = (l, rule) =>
  `Blacklisted at decision ${l.decision}: chosen ${plural(l.choices, 'decision')} in a row while the known map ` +
  `${l.grew_cells < 0 ? 'shrank' : 'grew'} by ${plural(Math.abs(l.grew_cells), 'cell')} ` +
  `(the rule asks for ${rule.min_growth_cells} within ${rule.patience}).`;

/** Any CSS colour as [r, g, b], via a 1 × 1 2D context (the theme may use any syntax). */
function rgbOf(css, scratch) {
  scratch.clearRect(0, 0, 1, 1);
  scratch.fillStyle = '#000';
  scratch.fillStyle = css;
  scratch.fillRect(0, 0, 1, 1);
  return Array.from(scratch.getImageData(0, 0, 1, 1).data.slice(0, 3));
}

/** The drawing colours from the theme's custom properties; `css(name)` reads one. */
export function chaserTheme(css, scratch) {
  const rgb = (name) => rgbOf(css(name), scratch);
  return {
    unknown: rgb('--ch24-unknown'),
    free: rgb('--ch24-free'),
    occupied: rgb('--ch24-occupied'),
    frontier: css('--ch24-measurement'),
    region: css('--ch24-prior'), // the highlighted candidate's frontier region
    candidate: css('--ch24-prediction'),
    chosen: css('--ch24-posterior'),
    robot: css('--ch24-accent'),
    focus: css('--ch24-focus'),
    fg: css('--ch24-fg'),
    muted: css('--ch24-muted'),
    truth: css('--ch24-truth'),
    graph: css('--ch24-prior'),
  };
}

/**
 * The map, readouts, candidate table and sparkline, built with `h`; returns the root and
 * the parts the element updates.
 */
export function chaserView(h) {
  const canvas = h('canvas', { class: 'map', role: 'img', 'aria-label': 'Belief map of the apartment' });
  const tooltip = h('div', { class: 'tooltip', hidden: true, role: 'tooltip' });
  const candidateBody = h('tbody');
  const th = (text, attrs = {}) => h('th', { scope: 'col', text, ...attrs });
  // G (the graph term) has a column only while the run keeps a pose graph (`with-graph`).
  const candidateTable = h('table', { class: 'candidates' },
    h('caption', { text: 'Candidates of the current decision, best first' }),
    h('thead', {}, h('tr', {}, th('#'), th('target'), th('I (bits)'), th('C (m)'),
      th('G', { class: 'graph', title: 'predicted change in ln Dopt, nats per degree of freedom' }), th('U'))),
    candidateBody);
  const readout = {};
  const item = (key, label) => {
    readout[key] = h('output', { class: key });
    return h('span', {}, `${label} `, readout[key]);
  };
  const spark = h('canvas', { class: 'sparkline', width: 480, height: 96, role: 'img', 'aria-label': 'Bits cleared per metre over the last metre of path, and the run\'s average, against distance' });
  const stopLine = h('p', { class: 'stop-reason', hidden: true });
  const readouts = h('div', { class: 'readouts' },
    item('distance', 'distance'), item('entropy', 'H(m)'), item('cleared', 'cleared'),
    item('resolved', 'cells resolved'), item('rate', 'bits per metre'), item('steps', 'steps'));
  const root = h('div', { class: 'chaser-layout' },
    h('div', { class: 'main' }, h('div', { class: 'map-wrap' }, canvas, tooltip), readouts, stopLine),
    h('div', { class: 'side' }, h('div', { class: 'candidates-wrap' }, candidateTable),
      h('figure', { class: 'spark-figure' }, spark, h('figcaption', { text: 'bits per metre over the last metre (bold) and on average (thin), against distance' }))));
  return { root, canvas, tooltip, candidateBody, readout, spark, stopLine };
}

/** The list of blacklisted targets, one focusable row each with its reason. */
export function listedRows(h, listed, rule, highlight) {
  return listed.map((l, k) => h('li', {
    tabindex: 0, 'data-k': k, 'aria-label': `blacklisted target ${l.target.join(', ')}: ${listedText(l, rule)}`,
    onfocus: () => highlight(k), onblur: () => highlight(null),
    onpointerenter: () => highlight(k), onpointerleave: () => highlight(null),
  }, `✗ ${l.target.join(', ')}: ${listedText(l, rule)}`));
}

/**
 * Compare mode's chart, built with `svg`: cells resolved against distance, one line per run of
 * `comparison` (the core's `compareRuns`), and a ring where two curves cross.
 */
export function compareChart(svg, { runs, crossings }) {
  const [w, ht, pad] = [480, 200, 28];
  const maxD = Math.max(1, ...runs.map((r) => r.trace[r.trace.length - 1].distance_m));
  const x = (d) => pad + (d / maxD) * (w - 2 * pad);
  const y = (share) => ht - pad - share * (ht - 2 * pad);
  const at = (trace, d) => trace.filter((t) => t.distance_m <= d).at(-1)?.cells_resolved ?? 0;
  const lines = runs.map((r) => svg('polyline', {
    class: `compare-line ${r.policy}`, 'data-policy': r.policy,
    points: r.trace.map((t) => `${x(t.distance_m).toFixed(1)},${y(t.cells_resolved).toFixed(1)}`).join(' '),
  }, svg('title', {}, r.policy)));
  const rings = crossings.map((c) => svg('circle', {
    class: 'compare-crossing', cx: x(c.distance_m), r: 4,
    cy: y(at(runs.find((r) => r.policy === c.leader).trace, c.distance_m)),
  }, svg('title', {}, `${fixed(c.distance_m)} m: ${c.leader} ahead of ${c.other}`)));
  const text = (tx, ty, s, cls = 'compare-axis', anchor = 'start') => svg('text', { x: tx, y: ty, 'text-anchor': anchor, class: cls }, s);
  return svg('svg', { viewBox: `0 0 ${w} ${ht}`, role: 'img', 'aria-label': 'Cells resolved against distance, one line per policy' },
    svg('path', { class: 'compare-frame', d: `M${pad},${pad}V${ht - pad}H${w - pad}` }),
    text(pad, pad - 8, '100 % of cells'), text(w - pad, ht - 8, `${fixed(maxD, 0)}${UNIT_SPACE}m`, 'compare-axis', 'end'),
    ...runs.map((r, k) => text(w - pad, ht - pad - 8 - 16 * k, r.policy, `compare-label ${r.policy}`, 'end')),
    ...lines, ...rings);
}

/** The crossings in words, the first few. */
export const crossingsText = (crossings) => crossings.length === 0
  ? 'The curves never cross: one policy is ahead at every distance both drove.'
  : `The curves cross ${plural(crossings.length, 'time')}: at ${crossings.slice(0, 6).map((c) => `${metres(c.distance_m)} (${c.leader} ahead)`).join(', ')}${crossings.length > 6 ? ', …' : '.'}`;

/** One line per greed win (the core's `GreedWin`), a button that picks its seed and w_C. */
export const finderRows = (h, wins, pick) => wins.map((g) => h('li', {},
  h('button', { type: 'button', class: 'finder-pick', onclick: () => pick(g) }, `seed ${g.seed}, w_C ${g.w_c}`),
  ` nearest ahead from ${metres(g.from_m)}, by ${fixed(100 * (g.leader_resolved - g.other_resolved))} points at ${metres(g.largest_at_m)}`));
