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

let worker = null;
let nextId = 0;
const pending = new Map();

/**
 * Calls the core's exported function `fn(...args)` in a shared Web Worker, so that a
 * long batch never blocks scrolling or input. Resolves `{ result, ms }`.
 * Arguments and results must be structured-clonable (numbers, strings, plain objects).
 */
export function runInWorker(fn, ...args) {
  if (!worker) {
    worker = new Worker(new URL('./core-worker.js', import.meta.url), { type: 'module' });
    worker.onmessage = ({ data }) => {
      const job = pending.get(data.id);
      pending.delete(data.id);
      if (data.error) job.reject(new Error(data.error));
      else job.resolve({ result: data.result, ms: data.ms });
    };
    worker.onerror = (e) => {
      for (const job of pending.values()) job.reject(new Error(e.message || 'the worker failed'));
      pending.clear();
      worker = null;
    };
  }
  const id = nextId++;
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject });
    worker.postMessage({ id, fn, args });
  });
}
