// index.d.ts types every result with generated declarations (the core's and the bindings'), never `unknown`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, readFileSync } from 'node:fs';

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

const generated = new URL('generated/', dir);
const generatedNames = () =>
  readdirSync(generated).filter((f) => f.endsWith('.ts')).map((f) => f.slice(0, -3));

test('no shape cargo test generates is declared again by hand in index.d.ts', () => {
  const code = declarations.replace(/\/\*[\s\S]*?\*\/|\/\/.*$/gm, '');
  // Shapes only: an element class may share a core type's name (`StoppingCurve`).
  const declared = [...code.matchAll(/\b(?:interface|type)\s+(\w+)\b/g)].map((m) => m[1]);
  const names = new Set(generatedNames());
  assert.deepEqual(declared.filter((name) => names.has(name)), []);
});

test("the bindings' shapes are among the generated files index.d.ts imports", () => {
  const imports = new Set([...declarations.matchAll(/from '\.\/generated\/(\w+)'/g)].map((m) => m[1]));
  // What ch24_wasm's explorer.rs and dopt.rs serialise for ExplorationRun and DOptScenario.
  for (const name of ['ChaserGraph', 'FrontierDecision', 'FrontierCandidate', 'DOptGraph', 'DOptNode',
    'DOptBranchView', 'DOptScenarioSummary', 'G2oCriteria']) {
    assert.ok(imports.has(name), `index.d.ts does not import ${name}`);
  }
});

test("every core type a generated file names with import('./X').X is a generated file exporting X", () => {
  for (const name of generatedNames()) {
    const text = readFileSync(new URL(`${name}.ts`, generated), 'utf8');
    for (const [, file, type] of text.matchAll(/import\("\.\/(\w+)"\)\.(\w+)/g)) {
      assert.equal(type, file, `${name}.ts: import("./${file}").${type}`);
      const target = new URL(`${file}.ts`, generated);
      assert.ok(existsSync(target), `${name}.ts names ${file}.ts, which is missing`);
      assert.match(readFileSync(target, 'utf8'), new RegExp(`export type ${type} =`), `${name}.ts → ${file}.ts`);
    }
  }
});
