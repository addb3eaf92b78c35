// The widgets' stylesheets size and lay out by the widget, not by the page around it: a length
// in rem follows the host's root font (mdBook's is 62.5 %), vw/vh and a width @media query follow
// the window, not the column a book gives the widget. (tests/e2e/layout.spec.js checks the result
// at every width from 320 to 1,200 px.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';

const DIR = new URL('../../widgets/', import.meta.url);
const sheets = readdirSync(DIR).filter((f) => f.endsWith('.css'))
  .map((f) => [f, readFileSync(new URL(f, DIR), 'utf8').replace(/\/\*[\s\S]*?\*\//g, '')]);

test('every widget stylesheet is read', () => {
  assert.ok(sheets.length >= 6, sheets.map(([f]) => f).join());
});

test('no length in rem, vw or vh, and no @media query on the window\'s size', () => {
  const found = [];
  for (const [file, css] of sheets) {
    for (const m of css.matchAll(/[\d.]+(rem|vw|vh|vmin|vmax)\b/g)) found.push(`${file}: ${m[0]}`);
    for (const m of css.matchAll(/@media[^{]*\((?:min-|max-)?(?:width|height)\b/g)) found.push(`${file}: ${m[0]}`);
  }
  assert.deepEqual(found, []);
});

test('the frame is the container the widgets\' @container rules ask', () => {
  const base = sheets.find(([f]) => f === 'widgets.css')[1];
  assert.match(base, /\.frame\s*\{[^}]*container-type:\s*inline-size/);
  const queries = sheets.filter(([, css]) => css.includes('@container')).map(([f]) => f);
  assert.ok(queries.length >= 4, queries.join());
});
