// Loads the wasm core once per page, however many widgets ask for it.
import init, * as core from '../pkg/ch24_wasm.js';

let loading = null;

/** Resolves the initialised ch24_wasm module. */
export function loadCore() {
  loading ??= init({ module_or_path: new URL('../pkg/ch24_wasm_bg.wasm', import.meta.url) }).then(
    () => core,
  );
  return loading;
}

/**
 * Calls the core's exported function `fn(...args)` in a Web Worker, so that a long batch
 * never blocks scrolling or input. Resolves `{ result, ms }`. Arguments and results must be
 * structured-clonable (numbers, strings, plain objects).
 */
export { runInPool as runInWorker } from './worker-pool.js';
