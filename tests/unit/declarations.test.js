// The TypeScript declarations cover every element the widgets define.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';

const dir = new URL('../../widgets/', import.meta.url);

test('every defined custom element is declared in index.d.ts', () => {
  const defined = readdirSync(dir)
    .filter((f) => f.endsWith('.js'))
    .flatMap((f) => [...readFileSync(new URL(f, dir), 'utf8').matchAll(/customElements\.define\('([\w-]+)'/g)].map((m) => m[1]))
    .sort();
  const map = readFileSync(new URL('index.d.ts', dir), 'utf8').split('interface HTMLElementTagNameMap')[1];
  const declared = [...map.matchAll(/'([\w-]+)':/g)].map((m) => m[1]).sort();
  assert.deepEqual(declared, defined);
});

test('index.js exports every element module', () => {
  const index = readFileSync(new URL('index.js', dir), 'utf8');
  for (const f of readdirSync(dir).filter((f) => f.endsWith('.js'))) {
    if (!readFileSync(new URL(f, dir), 'utf8').includes('customElements.define(')) continue;
    assert.ok(index.includes(`'./${f}'`), `${f} is not exported from index.js`);
  }
});
