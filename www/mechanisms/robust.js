// @ts-check
// mechanisms.html: one model's solve with fallbacks for a drag the solver does not reach in one
// go: after a failed warm start, from rest; then from rest at the drag scaled by 1 + 1e-4 (then
// 1 − 1e-3, 1 + 1e-2) and warm from there to the drag itself. (It was written for the exact
// model's wrench formulation, which stopped where a welded flexure passed its cantilever
// critical load — the parallelogram under 2.448 EI/L² off centre; the mixed formulation now
// passes it, and this is a fallback.) Every try is a round trip to the worker (a result
// warm-starts the next).

/**
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {string} id
 * @param {(scale: number) => any} scenarioAt   the scenario at the drag scaled by `scale`
 * @param {any} previous                         a warm start or null
 * @param {any} [first]                          the outcome of the first try, if already run
 * @returns {Promise<any>} the outcome (solve-jobs.js) of the last try
 */
export async function solveRobust(solver, id, scenarioAt, previous, first) {
  let out = first ?? (await solver.run([{ id, scenario: scenarioAt(1), previous }]))[0];
  if (out.ok || out.reason === 'input rejected') return out;
  if (previous) {
    out = (await solver.run([{ id, scenario: scenarioAt(1), previous: null }]))[0];
    if (out.ok) return out;
  }
  for (const f of [1 + 1e-4, 1 - 1e-3, 1 + 1e-2]) {
    const [near] = await solver.run([{ id, scenario: scenarioAt(f), previous: null }]);
    if (!near.ok) continue;
    const [o] = await solver.run([{ id, scenario: scenarioAt(1), previous: { model: near.result.model, state: near.result.state } }]);
    if (o.ok) return o;
  }
  return out;
}
