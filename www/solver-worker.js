// @ts-check
// Module worker: runs the wasm solver off the main thread so that a slow solve never
// freezes the page (the page terminates and restarts this worker on a timeout).
// The page's first message is { type: 'init', module }: the compiled WebAssembly.Module of the
// package (compiled once by the page, see wasm.js) or null (then the package is fetched here).
// Jobs posted before the package is ready wait for it.
import { solve, version } from './pkg/flexlab.js';
import { startPackage } from './worker-start.js';
import { runJobs } from './solve-jobs.js';

let ready = null;

const start = (module) => startPackage(module, () => ({ version: version() }));

self.onmessage = async (ev) => {
  if (ev.data?.type === 'init') {
    ready ??= start(ev.data.module);
    return;
  }
  ready ??= start(null); // a client that sends no init
  const { seq, jobs } = ev.data;
  await ready;
  // test hook (tests/browser/page.test.mjs, the watchdog): a job { hangMs } keeps this worker busy
  // that long without answering, as a solve that hangs would; the page's watchdog (solver.js)
  // terminates the worker and starts a new one
  const hang = jobs.find((j) => Number(j?.hangMs) > 0);
  if (hang) {
    const t = performance.now();
    while (performance.now() - t < hang.hangMs);
  }
  const outcomes = runJobs(solve, hang ? jobs.filter((j) => j !== hang) : jobs);
  self.postMessage({ type: 'result', seq, outcomes });
};
