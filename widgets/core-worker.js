// A Web Worker with its own copy of the wasm core, for batches (trial runs, the live
// ablation table) that would otherwise block the page. It calls one exported core
// function per message and posts back its result or its error.
import init, * as core from '../pkg/ch24_wasm.js';

const ready = init({ module_or_path: new URL('../pkg/ch24_wasm_bg.wasm', import.meta.url) });

self.onmessage = async ({ data: { id, fn, args } }) => {
  try {
    await ready;
    if (typeof core[fn] !== 'function') throw new Error(`the core has no function ${fn}`);
    const started = performance.now();
    const result = core[fn](...args);
    self.postMessage({ id, result, ms: performance.now() - started });
  } catch (err) {
    const panic = core.takePanicMessage?.();
    self.postMessage({ id, error: panic ? `the simulation panicked: ${panic}` : String(err?.message ?? err) });
  }
};
