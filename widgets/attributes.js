// Attribute parsing for the chapter's widgets: pure functions, no DOM.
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
