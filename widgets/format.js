// How the widgets print the core's figures: each kind of figure is rounded here, once,
// so the same quantity reads the same in a table, a readout and a sentence.
//
// Decimals are the caller's (a table column keeps one precision, prose fewer); the
// rules below are not: what prints for a missing value, how a zero is signed, where
// the unit goes. The unit signs are the chapter's (m, bits, b/m, %), after a space, as SI
// writes them: a no-break space (UNIT_SPACE), so that a narrow column never sets a value on
// one line and its unit on the next.

/** The space between a number and its unit: U+00A0, which a line never breaks at. */
export const UNIT_SPACE = '\u00a0';

/** `x` to `digits` decimals; a missing or non-finite value (null, NaN, ±∞) prints as a dash. */
export const fixed = (x, digits = 1) => (Number.isFinite(x) ? x.toFixed(digits) : '—');

/**
 * As `fixed`, but a value that rounds to zero prints without a sign: `0.000`, never the
 * `-0.000` of a tiny negative (a utility or a mean return hovering at zero).
 */
export function fixedZero(x, digits = 1) {
  if (!Number.isFinite(x)) return fixed(x);
  const magnitude = Math.abs(x).toFixed(digits);
  return Number(magnitude) === 0 || x > 0 ? magnitude : `-${magnitude}`;
}

/** A change with its sign (`+`, `−`); one that rounds to zero is `±0`, never a rounding-noise `−0`. */
export function signed(x, digits) {
  const magnitude = Math.abs(x).toFixed(digits);
  if (Number(magnitude) === 0) return `±${magnitude}`;
  return `${x > 0 ? '+' : '−'}${magnitude}`;
}

/** Four decimals, or four significant digits for a value they would print as 0.0000. */
export const fixedSmall = (x) => (x !== 0 && Math.abs(x) < 1e-3 ? x.toPrecision(4) : x.toFixed(4));

/** A share (0–1) as a number of percent, without the sign: for a column whose heading or unit cell says %. */
export const percentOf = (share, digits = 1) => fixed(100 * share, digits);

/** A share (0–1) as a percentage: `97.5 %`. */
export const percent = (share, digits = 1) => `${percentOf(share, digits)}${UNIT_SPACE}%`;

/** A length in metres: `12.3 m`. */
export const metres = (m, digits = 1) => `${fixed(m, digits)}${UNIT_SPACE}m`;

/** A signed displacement in metres: `+1.50 m`, `−0.75 m`, `±0.00 m`. */
export const signedMetres = (m, digits = 2) => `${signed(m, digits)}${UNIT_SPACE}m`;

/**
 * A length for a sentence or a chart label, where a reader wants its size rather than
 * its last digit: one decimal under 10 m, whole metres from there on (`7.5 m`, `64 m`).
 */
export const roughMetres = (m) => metres(m, m < 10 ? 1 : 0);

/** Information in bits: `4800 bits`. */
export const bits = (b, digits = 0) => `${fixed(b, digits)}${UNIT_SPACE}bits`;

/** A time in milliseconds: `37 ms`. */
export const milliseconds = (t, digits = 0) => `${fixed(t, digits)}${UNIT_SPACE}ms`;

/** A time given in milliseconds, printed in seconds: `1.25 s`. */
export const seconds = (t, digits = 2) => `${fixed(t / 1000, digits)}${UNIT_SPACE}s`;

/** A count and its noun, plural unless it is one: `1 cell`, `3 cells`, `0 targets`. */
export const plural = (n, one) => `${n} ${one}${n === 1 ? '' : 's'}`;
