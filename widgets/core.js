// Loads the wasm core once per page, however many widgets ask for it.
import init, * as core from '../pkg/ch24_wasm.js';
import { requireWasmSimd } from './wasm-support.js';

let loading = null;

/** Resolves the initialised ch24_wasm module (rejects, saying why, where the engine cannot run it). */
export function loadCore() {
  loading ??= Promise.resolve()
    .then(() => requireWasmSimd())
    .then(() => init({ module_or_path: new URL('../pkg/ch24_wasm_bg.wasm', import.meta.url) }))
    .then(() => core);
  return loading;
}
