// index.d.ts types every result with the core's generated declarations, never `unknown`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';

const dir = new URL('../../widgets/', import.meta.url);
const declarations = readFileSync(new URL('index.d.ts', dir), 'utf8');

test('no declaration in index.d.ts is left as unknown or any', () => {
  const code = declarations.replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, '');
  assert.deepEqual(code.match(/\b(unknown|any)\b/g) ?? [], []);
});

test('every generated type index.d.ts imports is a file cargo test wrote', () => {
  const imports = [...declarations.matchAll(/from '\.\/generated\/(\w+)'/g)].map((m) => m[1]);
  assert.ok(imports.length > 20, `${imports.length} imports`);
  for (const name of imports) {
    const file = new URL(`generated/${name}.ts`, dir);
    assert.ok(existsSync(file), `widgets/generated/${name}.ts is missing`);
    assert.match(readFileSync(file, 'utf8'), new RegExp(`export type ${name} =`));
  }
});
