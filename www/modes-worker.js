// @ts-check
// Module worker of the main page's vibration panel: the natural frequencies and mode shapes of
// every shown discretised model about the equilibrium on screen (the wasm `modes`, each warm-
// started from that model's solve), off the main thread (FEM-256 takes a few hundred ms). A
// newer request supersedes an older one at the next model boundary.
// Messages: { type: 'init', module } (the page's compiled WebAssembly.Module, or null), then
// { type: 'modes', seq, count, jobs: [{ id, scenario, previous }] } ->
// { type: 'modes', seq, results: { id: { freqs, modes, message, stable } | { freqs: [], error, field } }, ms }
import { modes } from './pkg/flexlab.js';
import { startPackage, yieldNow } from './worker-start.js';

let latest = 0;
/** @type {Promise<void> | null} */
let ready = null;


self.onmessage = async (ev) => {
  const d = ev.data;
  if (d?.type === 'init') {
    ready ??= startPackage(d.module);
    return;
  }
  if (d?.type !== 'modes') return;
  ready ??= startPackage(null);
  latest = d.seq;
  await ready;
  const t0 = performance.now();
  /** @type {Record<string, any>} */
  const results = {};
  for (const job of d.jobs) {
    await yieldNow();
    if (d.seq !== latest) {
      self.postMessage({ type: 'modes', seq: d.seq, cancelled: true });
      return;
    }
    const t = performance.now();
    try {
      const r = modes(job.scenario, { count: d.count }, job.previous ?? null);
      results[job.id] = { freqs: Array.from(r.frequencies ?? []), modes: r.modes, message: r.message ?? null, stable: r.stable };
    } catch (e) {
      results[job.id] = { freqs: [], modes: [], error: e?.message ?? String(e), field: e?.field ?? null };
    }
    results[job.id].ms = performance.now() - t;
  }
  self.postMessage({ type: 'modes', seq: d.seq, results, ms: performance.now() - t0 });
};
