// @ts-check
// One solve round: a list of jobs run in order with the wasm `solve`. Shared by the solver
// worker and the in-page fallback. No mechanics here: it only calls the package.

/**
 * jobs: [{ id, scenario, previous, critical }]
 * Returns outcomes in job order: { id, ok: true, result, ms } or { id, ok: false, error, reason, field?, ms }.
 * reason: 'input rejected' (solve threw) | 'not converged' (status not "converged").
 * After a failing `critical` job the remaining jobs are skipped (outcome reason 'skipped').
 */
export function runJobs(solve, jobs) {
  const out = [];
  let stop = false;
  for (const job of jobs) {
    if (stop) {
      out.push({ id: job.id, ok: false, reason: 'skipped', error: 'skipped', ms: 0 });
      continue;
    }
    const t0 = performance.now();
    /** @type {{ id: string, ok: boolean, result?: any, reason?: string, error?: string, field?: string, ms?: number }} */
    let o;
    try {
      const r = job.previous ? solve(job.scenario, job.previous) : solve(job.scenario);
      if (r && r.status === 'converged') o = { id: job.id, ok: true, result: r };
      else o = { id: job.id, ok: false, reason: 'not converged', error: r?.message || `status "${r?.status}"` };
    } catch (e) {
      // (the solver's error may name the offending path: `field`, e.g. segments[0].flexure.length)
      o = { id: job.id, ok: false, reason: 'input rejected', error: e?.message ?? String(e) };
      if (typeof e?.field === 'string' && e.field) o.field = e.field;
    }
    o.ms = performance.now() - t0;
    out.push(o);
    if (!o.ok && job.critical) stop = true;
  }
  return out;
}
