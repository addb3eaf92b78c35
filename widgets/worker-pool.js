// A few Web Workers, each with its own wasm core (widgets/core-worker.js), for batches
// that split into independent parts: the live ablation table gives each worker a share of
// every policy's seeds, so on a multi-core machine the workers finish together. The pool
// is created on first use and sized by the machine (at most `MAX_WORKERS`). Every batch of
// the widgets goes through it.
const MAX_WORKERS = 3;
const workers = [];
const pending = new Map();
let nextId = 0;
let turn = 0;

function spawn() {
  const worker = new Worker(new URL('./core-worker.js', import.meta.url), { type: 'module' });
  worker.onmessage = ({ data }) => {
    const job = pending.get(data.id);
    if (!job) return; // its pool was torn down after a failure; the job was already rejected
    pending.delete(data.id);
    if (data.error) job.reject(new Error(data.error));
    else job.resolve({ result: data.result, ms: data.ms });
  };
  worker.onerror = (e) => {
    // A worker that fails to start (or crashes) brings the pool down: every job still
    // waiting is rejected (their workers are terminated too), and the next call
    // spawns a fresh pool.
    for (const job of pending.values()) job.reject(new Error(e.message || 'a worker failed'));
    pending.clear();
    workers.splice(0, workers.length).forEach((w) => w.terminate());
  };
  return worker;
}

/** How many workers the pool runs: the machine's cores, capped. */
export function poolSize() {
  return Math.max(1, Math.min(MAX_WORKERS, navigator.hardwareConcurrency || 1));
}

/** Starts the pool's workers (each compiles its wasm core) ahead of the first job. */
export function warmPool() {
  while (workers.length < poolSize()) workers.push(spawn());
}

/** Calls the core's exported `fn(...args)` in the next worker of the pool; resolves `{ result, ms }`. */
export function runInPool(fn, ...args) {
  warmPool();
  const worker = workers[turn++ % workers.length];
  const id = nextId++;
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject, worker });
    worker.postMessage({ id, fn, args });
  });
}
