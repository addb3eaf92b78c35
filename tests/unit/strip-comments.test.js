// The shipped widgets lose their whole-line comments and nothing else.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { stripComments } from '../../scripts/strip-comments.mjs';

const dir = new URL('../../widgets/', import.meta.url);
const code = (s) => s.split('\n').filter((l) => !/^\s*(\/\/|\/\*|\*)/.test(l));

test('comment lines and blocks go; code, trailing comments and templates stay', () => {
  const src = [
    '// a header',
    '/**',
    ' * A doc block.',
    ' */',
    'const a = 1; // why a is 1',
    '  /* one line */',
    'const t = `',
    '// inside a template',
    '`;',
  ].join('\n');
  assert.equal(stripComments(src), ['const a = 1; // why a is 1', 'const t = `', '// inside a template', '`;'].join('\n'));
});

test('code after a comment block on the same line is refused, not silently dropped', () => {
  assert.throws(() => stripComments('/* note */ const a = 1;'), /code after a comment/);
  assert.throws(() => stripComments('/**\n * x\n */ const a = 1;'), /code after a comment block/);
});

test("every widget module keeps each of its code lines, in order", () => {
  for (const f of readdirSync(dir, { recursive: true }).filter((f) => f.endsWith('.js'))) {
    const src = readFileSync(new URL(f, dir), 'utf8');
    assert.deepEqual(code(stripComments(src, f)), code(src), f);
  }
});
