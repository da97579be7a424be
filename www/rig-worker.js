// @ts-check
// Module worker for the rig page: runs RigTracker trajectory runs off the main thread in
// chunks, posting progress, and stops between chunks when asked to cancel.
//
// in:  {type: 'run', id, params, runs: [{key, options}], chunk}
//      {type: 'cancel', id}
// out: {type: 'ready', version}
//      {type: 'progress', id, run, fraction (this run), overall (0..1)}
//      {type: 'run-done', id, run, key, result, ms}
//      {type: 'done', id}  |  {type: 'cancelled', id}  |  {type: 'error', id, message}

import init, { RigTracker, version } from './pkg/flexlab.js';

const ready = init().then(() => {
  postMessage({ type: 'ready', version: version() });
});

const cancelled = new Set();
let queue = Promise.resolve();

// Yield to the event loop so a 'cancel' message can be handled between chunks.
const tick = () => new Promise((resolve) => {
  const ch = new MessageChannel();
  ch.port1.onmessage = () => resolve();
  ch.port2.postMessage(0);
});

async function run(msg) {
  const { id, params = null, runs = [], chunk = 25 } = msg;
  await ready;
  for (let k = 0; k < runs.length; k++) {
    if (cancelled.has(id)) break;
    const { key, options } = runs[k];
    const t0 = performance.now();
    let tracker;
    try {
      tracker = new RigTracker(params, options);
      let last = 0;
      while (!tracker.done()) {
        if (cancelled.has(id)) break;
        const f = tracker.advance(chunk);
        const now = performance.now();
        if (now - last > 30 || tracker.done()) {
          postMessage({ type: 'progress', id, run: k, key, fraction: f, overall: (k + f) / runs.length });
          last = now;
        }
        await tick();
      }
      if (cancelled.has(id)) break;
      const result = tracker.result();
      postMessage({ type: 'run-done', id, run: k, key, result, steps: tracker.steps, ms: performance.now() - t0 });
    } catch (e) {
      postMessage({ type: 'error', id, run: k, key, message: String(e?.message ?? e) });
      tracker?.free();
      return;
    }
    tracker.free();
  }
  if (cancelled.has(id)) {
    cancelled.delete(id);
    postMessage({ type: 'cancelled', id });
  } else postMessage({ type: 'done', id });
}

self.onmessage = (ev) => {
  const msg = ev.data;
  if (msg?.type === 'cancel') cancelled.add(msg.id);
  else if (msg?.type === 'run') queue = queue.then(() => run(msg));
};

ready.catch((e) => postMessage({ type: 'error', id: null, message: `wasm init failed: ${e?.message ?? e}` }));
