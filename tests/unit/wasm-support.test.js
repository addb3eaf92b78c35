import { test } from 'node:test';
import assert from 'node:assert/strict';
import { requireWasmSimd } from '../../widgets/wasm-support.js';

test('an engine with wasm SIMD passes the probe', () => {
  // Node's V8 has had it since Node 16.4.
  assert.doesNotThrow(() => requireWasmSimd());
});

test('an engine without it gets an error that names the browsers that have it', () => {
  let probed = null;
  assert.throws(
    () => requireWasmSimd((bytes) => { probed = bytes; return false; }),
    /no 128-bit SIMD.*Safari 16\.4/,
  );
  // What was probed is a whole module: wasm's magic number and version 1.
  assert.deepEqual([...probed.slice(0, 8)], [0, 97, 115, 109, 1, 0, 0, 0]);
});
