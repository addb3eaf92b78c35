// Attribute schemas and parsing for the chapter's widgets: pure functions, no DOM.
//
// A schema maps each attribute to a spec:
//   { type: 'int' | 'number', min, max, default }
//   { type: 'enum', values: [...], default }
//   { type: 'bool', default }
// parseAttributes never throws. An out-of-range number is clamped and noted;
// a malformed value falls back to the default and is reported as an error, so
// the widget can say what was wrong instead of showing a blank box.

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

function parseNumber(name, raw, spec) {
  const text = raw.trim();
  if (!NUMBER.test(text)) {
    return { error: `${name}="${raw}" is not a number; using ${spec.default}.` };
  }
  let value = Number(text);
  if (spec.type === 'int' && !Number.isInteger(value) && Math.abs(value) < 2 ** 53) {
    return { error: `${name}="${raw}" is not a whole number; using ${spec.default}.` };
  }
  if (value < spec.min || value > spec.max) {
    const clamped = Math.min(spec.max, Math.max(spec.min, value));
    return { value: clamped, note: `${name}="${raw}" is outside ${spec.min}–${spec.max}; clamped to ${clamped}.` };
  }
  return { value };
}

function parseOne(name, raw, spec) {
  switch (spec.type) {
    case 'int':
    case 'number':
      return parseNumber(name, raw, spec);
    case 'enum':
      return spec.values.includes(raw.trim())
        ? { value: raw.trim() }
        : { error: `${name}="${raw}" is not one of ${spec.values.join(', ')}; using ${spec.default}.` };
    case 'bool':
      // Present means true, as for HTML's own boolean attributes; "false" is honoured too.
      return { value: raw.trim().toLowerCase() !== 'false' };
    default:
      return { error: `${name}: unknown attribute type ${spec.type}` };
  }
}

/**
 * @param {Record<string, object>} schema
 * @param {(name: string) => string | null} read  attribute getter
 * @returns {{ values: Record<string, any>, notes: string[], errors: string[] }}
 */
export function parseAttributes(schema, read) {
  const values = {};
  const notes = [];
  const errors = [];
  for (const [name, spec] of Object.entries(schema)) {
    const raw = read(name);
    if (raw === null || raw === undefined) {
      values[name] = spec.default;
      continue;
    }
    const { value, note, error } = parseOne(name, raw, spec);
    values[name] = error ? spec.default : value;
    if (note) notes.push(note);
    if (error) errors.push(error);
  }
  return { values, notes, errors };
}

/** Clamp a control's value into its range; NaN falls back to `fallback`. */
export function clampNumber(value, min, max, fallback) {
  const x = Number(value);
  if (!Number.isFinite(x)) return fallback;
  return Math.min(max, Math.max(min, x));
}

// Each widget's attributes. A string names the spec in the core's `widgetLimits()`
// (`chaser.w_c` is limits.chaser.w_c), so that every range, default, enum and seed bound
// the core owns is read from it; an object is a spec the page owns (the core has no
// notion of animation speed).
const SPEED = { type: 'number', min: 1, max: 200, default: 30, step: 1 };
const OFF = { type: 'bool', default: false };

// The Frontier Chaser's failure modes and remedies, its localization and its sensor: attribute → [its spec in
// widgetLimits().chaser.robustness, the field of the core's `Robustness`, which is what
// ExplorationRun, ablationRow and ablationRuns take as `options`].
const ROBUSTNESS_ATTRIBUTES = {
  windows: ['windows', 'windows'],
  inflation: ['inflation', 'inflation'],
  blacklist: ['blacklist', 'blacklist'],
  'd-min': ['d_min', 'd_min_m'],
  hysteresis: ['hysteresis', 'hysteresis_bits'],
  'split-cells': ['split_cells', 'split_cells'],
  localization: ['localization', 'localization'],
  'w-g': ['w_g', 'w_g'],
  range: ['range', 'range_m'],
  fov: ['fov', 'fov_deg'],
  beams: ['beams', 'beams'],
};
export const ROBUSTNESS_NAMES = Object.keys(ROBUSTNESS_ATTRIBUTES);
const ROBUSTNESS = Object.fromEntries(Object.entries(ROBUSTNESS_ATTRIBUTES)
  .map(([attr, [spec]]) => [attr, `chaser.robustness.${spec}`]));

/** The core's `Robustness` options from parsed attribute values. */
export function robustnessOf(values) {
  return Object.fromEntries(Object.entries(ROBUSTNESS_ATTRIBUTES).map(([attr, [, field]]) => [field, values[attr]]));
}

export const ATTRIBUTES = {
  'frontier-chaser': {
    seed: 'chaser.seed', policy: 'chaser.policy', 'w-c': 'chaser.w_c', speed: SPEED, autoplay: OFF, ...ROBUSTNESS,
  },
  'stopping-curve': { seed: 'chaser.seed', policy: 'chaser.policy', 'w-c': 'chaser.w_c', epsilon: 'chaser.epsilon' },
  'ablation-table': { 'w-c': 'chaser.w_c', seeds: 'chaser.seeds', ...ROBUSTNESS },
  'reference-run': { seed: 'chaser.seed', steps: 'chaser.reference_steps' },
  'disambiguation-detour': {
    noise: 'detour.noise', policy: 'detour.policy', layout: 'detour.layout', seed: 'detour.seed', trials: 'detour.trials',
  },
  'd-optimality': {
    seed: 'dopt.seed',
    'odometry-sigma': 'dopt.odometry_sigma_xy',
    'odometry-sigma-theta': 'dopt.odometry_sigma_theta',
    'loop-sigma': 'dopt.loop_sigma_xy',
    'loop-sigma-theta': 'dopt.loop_sigma_theta',
    branch: 'dopt.branch',
  },
};

/** The schema of `attributes` (one entry of ATTRIBUTES) with the core's specs from `limits`. */
export function schemaFrom(attributes, limits) {
  const schema = {};
  for (const [name, spec] of Object.entries(attributes)) {
    if (typeof spec !== 'string') schema[name] = spec;
    else {
      schema[name] = spec.split('.').reduce((o, k) => o?.[k], limits);
      if (!schema[name]?.type) throw new Error(`the core's widgetLimits() has no ${spec} (for ${name})`);
    }
  }
  return schema;
}
