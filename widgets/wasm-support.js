// Whether this engine runs what the core's module needs: wasm's 128-bit SIMD (the module is built
// with simd128; Chromium 91, Firefox 89 and Safari 16.4 and later run it).

// The smallest module with a SIMD instruction: one function returning i8x16.splat(0).
const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 8, 1, 6, 0, 65, 0, 253, 15, 11,
]);

/** Throws a reader-facing error unless `validate` (WebAssembly's) accepts a SIMD module. */
export function requireWasmSimd(validate = (bytes) => WebAssembly.validate(bytes)) {
  if (!validate(SIMD_PROBE)) {
    throw new Error(
      "this browser's WebAssembly has no 128-bit SIMD, which the figures need "
        + '(Chrome or Edge 91, Firefox 89, Safari 16.4 and later have it)',
    );
  }
}
