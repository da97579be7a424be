// Module worker: runs the wasm solver off the main thread so that a slow solve never
// freezes the page (the page terminates and restarts this worker on a timeout).
import init, { solve, version } from './pkg/flexlab.js';
import { runJobs } from './solve-jobs.js';

const ready = init().then(
  () => self.postMessage({ type: 'ready', version: version() }),
  (e) => self.postMessage({ type: 'error', message: e?.message ?? String(e) }),
);

self.onmessage = async (ev) => {
  const { seq, jobs } = ev.data;
  await ready;
  const outcomes = runJobs(solve, jobs);
  self.postMessage({ type: 'result', seq, outcomes });
};
