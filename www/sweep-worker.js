// @ts-check
// Module worker for the load sweeps behind the page's plots: the current loads (and tendon
// tension) times λ on a grid, every model, warm-started along the sweep outward from the
// current equilibrium (λ = 1), so that each curve passes through the state on screen. It runs
// beside the drag solver's worker, never in its way; a newer request supersedes an older one
// at the next model boundary. No mechanics here beyond scaling the loads: the wasm `solve`.
// The first message is { type: 'init', module }: the page's compiled WebAssembly.Module (the
// wasm is fetched and compiled once per page, see wasm.js) or null (then fetched here).
import { modes, solve } from './pkg/flexlab.js';
import { startPackage, yieldNow } from './worker-start.js';

let latest = 0;
let ready = null;

function scaled(sc, lambda) {
  const s = structuredClone(sc);
  for (const l of s.loads ?? []) {
    l.force = [l.force[0] * lambda, l.force[1] * lambda];
    l.moment = (l.moment ?? 0) * lambda;
  }
  if (s.tendon) s.tendon.tension *= lambda;
  return s;
}

/**
 * The largest bending stress over the flexures and the smallest safety factor (yield / max),
 * null for flexures given by EI alone.
 * @returns {{ max: number, safety: number | null } | null}
 */
function stressOf(r) {
  let out = null;
  for (const s of r.segments ?? []) {
    const st = s.stress;
    if (!st) continue;
    out ??= { max: 0, safety: null };
    out.max = Math.max(out.max, st.max);
    if (st.safety_factor != null) out.safety = Math.min(out.safety ?? Infinity, st.safety_factor);
  }
  return out;
}

/** What the plots need of a result: tip, probe points and compliances, stability, stress. */
function slim(r) {
  return {
    tip: r.tip,
    stable: r.stable,
    message: r.message ?? null,
    probes: (r.probes ?? []).map((p) => ({ position: p.position, ellipse: p.ellipse })),
    stress: stressOf(r),
  };
}

function one(sc, prev) {
  try {
    const r = prev ? solve(sc, prev) : solve(sc);
    if (r && r.status === 'converged') return { ok: true, r };
    return { ok: false, error: r?.message || `status "${r?.status}"` };
  } catch (e) {
    return { ok: false, error: e?.message ?? String(e) };
  }
}

/**
 * The natural frequencies about a solved point (job.modes = how many; the vibration panel):
 * `modes` warm-started from that point's solve, so it finds the same equilibrium.
 * @returns {{ freqs: number[], modesMessage: string | null } | { modesError: string, modesField: string | null }}
 */
function freqsAt(sc, r, count) {
  try {
    const m = modes(sc, { count }, { model: r.model, state: r.state });
    return { freqs: Array.from(m.frequencies ?? []), modesMessage: m.message ?? null };
  } catch (e) {
    return { modesError: e?.message ?? String(e), modesField: e?.field ?? null };
  }
}

/**
 * job = { id, scenario, seed: {model, state} | undefined, modes: count | undefined }; lambdas
 * sorted, lambdas[i0] = 1.
 * -> points[i] = { ok, lambda, ...slim } | { ok: false, lambda, error }. A direction stops after
 * two failures in a row (past a fold or a limit the model cannot follow): the rest are gaps.
 */
function sweepModel(job, lambdas, i0) {
  const pts = new Array(lambdas.length).fill(null);
  const run = (from, to, step, prev0) => {
    let prev = prev0;
    let fails = 0;
    for (let i = from; i !== to; i += step) {
      if (fails >= 2) {
        pts[i] = { ok: false, lambda: lambdas[i], error: 'not followed past the last failure' };
        continue;
      }
      const sc = scaled(job.scenario, lambdas[i]);
      const o = one(sc, prev);
      if (o.ok) {
        pts[i] = { ok: true, lambda: lambdas[i], ...slim(o.r), ...(job.modes ? freqsAt(sc, o.r, job.modes) : {}) };
        prev = { model: o.r.model, state: o.r.state };
        fails = 0;
      } else {
        pts[i] = { ok: false, lambda: lambdas[i], error: o.error };
        fails++;
      }
    }
    return prev;
  };
  // λ = 1 from the shown equilibrium, then up, then down (each from λ = 1)
  const at1 = run(i0, i0 + 1, 1, job.seed);
  const start = pts[i0]?.ok ? at1 : job.seed;
  run(i0 + 1, lambdas.length, 1, start);
  run(i0 - 1, -1, -1, start);
  return pts;
}

self.onmessage = async (ev) => {
  if (ev.data?.type === 'init') {
    ready ??= startPackage(ev.data.module);
    return;
  }
  ready ??= startPackage(null);
  const { seq, jobs, lambdas, i0 } = ev.data;
  latest = seq;
  await ready;
  const t0 = performance.now();
  const out = {};
  const ms = {};
  for (const job of jobs) {
    await yieldNow();
    if (seq !== latest) {
      self.postMessage({ type: 'sweep', seq, cancelled: true });
      return;
    }
    const t = performance.now();
    out[job.id] = sweepModel(job, lambdas, i0);
    ms[job.id] = performance.now() - t;
  }
  self.postMessage({ type: 'sweep', seq, models: out, ms, totalMs: performance.now() - t0 });
};
