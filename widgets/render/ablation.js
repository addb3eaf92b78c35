// Drawing for <ablation-table>: pure functions of plain data (the core's ablation table)
// and a builder (`h` from base.js in the page, a tree builder under node).
import { UNIT_SPACE, fixed, percentOf, seconds } from '../format.js';

/** The settings that differ from the chapter's run (`defaults`), for the caption. */
export function settingsText(o, defaults) {
  const parts = [];
  if (o.windows !== defaults.windows) parts.push(o.windows ? 'with windows' : 'without windows');
  if (o.inflation !== defaults.inflation) parts.push(`inflation ${o.inflation}`);
  if (o.blacklist !== defaults.blacklist) parts.push(o.blacklist ? 'blacklist on' : 'blacklist off');
  if (o.d_min_m !== defaults.d_min_m) parts.push(`d_min ${o.d_min_m}${UNIT_SPACE}m`);
  if (o.hysteresis_bits !== defaults.hysteresis_bits) parts.push(`hysteresis ${o.hysteresis_bits}${UNIT_SPACE}bits`);
  if (o.split_cells !== defaults.split_cells) parts.push(`regions split over ${o.split_cells} cells`);
  if (o.localization === 'slam') parts.push(`SLAM with odometry drift, w_G = ${o.w_g} for utility`);
  if (o.range_m !== defaults.range_m || o.fov_deg !== defaults.fov_deg || o.beams !== defaults.beams) {
    parts.push(`a sensor of ${o.range_m}${UNIT_SPACE}m over ${o.fov_deg}° with ${o.beams} beams`);
  }
  return parts.join(', ');
}

const w = (h, sub) => [h('var', {}, 'w'), h('sub', {}, sub)];
const detail = (h, ...parts) => h('span', { class: 'long' }, ...parts);
const LABELS = {
  lawnmower: (h) => ['lawnmower', detail(h, ' (scripted sweep)')],
  nearest: (h) => ['nearest', detail(h, ' frontier (', ...w(h, 'I'), ' = 0)')],
  utility: (h, w_c) => ['utility', detail(h, ' (', ...w(h, 'I'), ' = 1, ', ...w(h, 'C'), ` = ${w_c})`)],
};

/**
 * The table's cells for one row, in the chapter's column order: each a list of children.
 * A number's unit is a span of its own, which moves to the heading on phone widths
 * (ablation-table.css); a distance no run reached is a dash.
 */
export function rowCells(h, row) {
  const withUnit = (text, unit) => [text, h('span', { class: 'unit' }, unit)];
  const distance = (m) => (m == null ? ['—'] : withUnit(fixed(m), `${UNIT_SPACE}m`));
  return [
    [`${row.reached} / ${row.runs}`],
    distance(row.median_distance_to_target_m),
    distance(row.mean_total_distance_m),
    withUnit(fixed(row.mean_final_entropy_bits, 0), `${UNIT_SPACE}b`),
    withUnit(percentOf(row.mean_cells_resolved), '%'),
    [fixed(row.mean_bits_per_metre)],
  ];
}

/** One row per policy, in the table's order, headed by the policy's label at the table's w_C. */
export const tableRows = (h, table) => table.rows.map((row) =>
  h('tr', { 'data-policy': row.policy },
    h('th', { scope: 'row' }, LABELS[row.policy](h, table.w_c)),
    rowCells(h, row).map((c) => h('td', {}, ...c))));

/** The caption's children: seeds per policy, the table's w_C and `settings` (settingsText) if any. */
export const captionParts = (h, table, settings) => [
  `${table.runs.length / table.rows.length} seeds per policy at `,
  h('var', {}, 'w'), h('sub', {}, 'C'), ` = ${table.w_c}`, settings ? `, ${settings}` : '',
];

/** The status line once a table has landed: its runs, the wall-clock time and the workers. */
export const statusText = (runs, wallMs, workers) =>
  `${runs} runs computed in ${seconds(wallMs)} in ${workers} Web Worker${workers > 1 ? 's' : ''}`;

/** The chapter's H(m), the map's entropy, as the heading writes it. */
const hm = (h) => ['final ', h('var', {}, 'H'), '(', h('var', {}, 'm'), ')'];

/**
 * The table's frame, built with `h`: a scrolling box holding the table, its (empty)
 * caption, its head and its (empty) body. Each heading has a long form and a short one
 * for phone widths (ablation-table.css picks).
 */
export function tableView(h) {
  const caption = h('caption', {});
  const body = h('tbody', {});
  const head = [
    ['policy', 'policy'],
    ['runs reaching 4000 of 4800\u00a0bits', 'reach 4000\u00a0b'],
    ['median distance to 4000\u00a0bits', 'median m to 4000\u00a0b'],
    ['total distance', 'total m'],
    [hm(h), [...hm(h), `${UNIT_SPACE}b`]],
    ['cells resolved', 'cells %'],
    ['bits per metre', 'b/m'],
  ].map(([long, short]) => [h('span', { class: 'long' }, long), h('span', { class: 'short', 'aria-hidden': 'true' }, short)]);
  const table = h('table', { class: 'at-table' }, caption,
    h('thead', {}, h('tr', {}, head.map((c) => h('th', { scope: 'col' }, c)))), body);
  return { root: h('div', { class: 'at-scroll', tabindex: '0' }, table), table, caption, body };
}

/**
 * The table's figure, built with `svg`: cells resolved against metres driven, for each row its
 * runs' median and, shaded, the band between their quartiles (the core's `row.band`).
 */
export function bandFigure(svg, table) {
  const [w, ht, pad] = [480, 180, 26];
  const metres = Math.max(1, ...table.rows.map((r) => r.band.median.length - 1));
  const x = (k) => (pad + (k / metres) * (w - 2 * pad)).toFixed(1);
  const y = (share) => (ht - pad - share * (ht - 2 * pad)).toFixed(1);
  const line = (v) => v.map((s, k) => `${x(k)},${y(s)}`).join(' ');
  const parts = table.rows.flatMap(({ policy, band }) => [
    svg('polygon', { class: `at-band ${policy}`, points: `${line(band.upper_quartile)} ${line(band.lower_quartile).split(' ').reverse().join(' ')}` }),
    svg('polyline', { class: `at-median ${policy}`, 'data-policy': policy, points: line(band.median) }, svg('title', {}, `${policy}: median`)),
  ]);
  const text = (tx, ty, s, cls, anchor = 'start') => svg('text', { x: tx, y: ty, 'text-anchor': anchor, class: cls }, s);
  return svg('svg', { viewBox: `0 0 ${w} ${ht}`, class: 'at-figure', role: 'img',
    'aria-label': 'Cells resolved against metres driven: each policy’s median over its seeds, and the band between the quartiles' },
  svg('path', { class: 'at-frame', d: `M${pad},${pad}V${ht - pad}H${w - pad}` }),
  text(pad, pad - 8, '100 % of cells', 'at-axis'), text(w - pad, ht - 8, `${metres}${UNIT_SPACE}m`, 'at-axis', 'end'),
  ...table.rows.map((r, k) => text(w - pad, ht - pad - 8 - 15 * k, r.policy, `at-label ${r.policy}`, 'end')),
  ...parts);
}
