// @ts-check
// Module worker for the analysis page: `equilibria` and `loadPath` off the main thread.
// Requests on the same `channel` supersede each other: only the newest waiting one is run.
//
// in:  {id, channel, type: 'equilibria', scenario, options}
//      {id, channel, type: 'loadPaths', jobs: [{key, scenario, options} | {key, grid: {scenario, lambdas}}]}
//      (a grid job solves the scenario with its loads times each λ, warm-started: {lambda, x, y, angle, stable})
// out: {id, channel, ok: true, result, ms} | {id, channel, ok: false, message}
//      {type: 'ready', version}

import init, { equilibria, loadPath, solve, version } from './pkg/flexlab.js';

const ready = init().then(() => postMessage({ type: 'ready', version: version() }));
const pending = new Map(); // channel -> newest request
let busy = false;

function handle(msg) {
  const t0 = performance.now();
  try {
    let result;
    if (msg.type === 'equilibria') {
      result = equilibria(msg.scenario, msg.options ?? {});
    } else if (msg.type === 'loadPaths') {
      result = {};
      for (const job of msg.jobs) {
        const t1 = performance.now();
        try {
          if (job.grid) result[job.key] = { ok: true, points: solveGrid(job.grid), ms: performance.now() - t1 };
          else result[job.key] = { ok: true, path: loadPath(job.scenario, job.options ?? {}), ms: performance.now() - t1 };
        } catch (e) {
          result[job.key] = { ok: false, message: String(e?.message ?? e), ms: performance.now() - t1 };
        }
      }
    } else throw new Error(`unknown request type ${msg.type}`);
    postMessage({ id: msg.id, channel: msg.channel, ok: true, result, ms: performance.now() - t0 });
  } catch (e) {
    postMessage({ id: msg.id, channel: msg.channel, ok: false, message: String(e?.message ?? e), ms: performance.now() - t0 });
  }
}

function solveGrid({ scenario, lambdas }) {
  const sc = structuredClone(scenario);
  let prev;
  return lambdas.map((lambda) => {
    sc.loads = scenario.loads.map((l) => ({ ...l, force: [l.force[0] * lambda, l.force[1] * lambda], moment: (l.moment ?? 0) * lambda }));
    const r = solve(sc, prev);
    prev = r;
    return { lambda, x: r.tip.x, y: r.tip.y, angle: r.tip.angle, stable: r.stable };
  });
}

async function pump() {
  if (busy) return;
  busy = true;
  await ready;
  while (pending.size) {
    const [channel, msg] = pending.entries().next().value;
    pending.delete(channel);
    handle(msg);
    // let newer requests arrive before the next one is picked
    await new Promise((r) => setTimeout(r, 0));
  }
  busy = false;
}

self.onmessage = (ev) => {
  const msg = ev.data;
  if (!msg || !msg.type) return;
  pending.set(msg.channel ?? msg.type, msg);
  pump();
};

ready.catch((e) => postMessage({ type: 'error', message: `wasm init failed: ${e?.message ?? e}` }));
