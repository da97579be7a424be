// @ts-check
// mechanisms.html: warm starts for a preset that no cold solve from rest reaches the way the
// page needs (preset.bootstrap: the bistable beam). A cold solve follows the drives from rest
// together, which for the clamped–clamped beam both shortened and driven at its middle can
// land on a higher buckling mode. So the page reaches the pre-compressed beam in two steps:
//   1. cold: the right clamp driven in (the pre drive) with a small lift on the middle (and
//      the preset's imperfection moment): the solver starts the straight beam by nudging it
//      along the lift and finds the upper buckled state;
//   2. warm, step by step (`warm_only` solves, shorter steps where one fails or passes a
//      bifurcation without stepping off it): the middle driven to the drag (drive mode), or
//      the lift taken to the drag's load (force mode).
// A solution's state carries over to other drives on the same bodies and flexures (the
// solver keeps the poses and tip wrenches and starts new reactions at zero), so no state is
// edited here.

/** Index in z of the first drive reaction (kept for callers; the state is not edited). */
export function reactionBase(/** @type {any} */ scenario) {
  return 3 * scenario.bodies.length + 3 * scenario.flexures.filter((/** @type {any} */ f) => f.tip).length;
}

/** The warm start for a scenario with one more drive component: the same (the solver adapts it). */
export function insertReaction(/** @type {{model: string, state: {q: number[]}}} */ w, /** @type {number} */ _k, _value = 0) {
  return { model: w.model, state: w.state };
}

/** The warm start for a scenario with one drive component fewer: the same (the solver adapts it). */
export function dropReaction(/** @type {{model: string, state: {q: number[]}}} */ w, /** @type {number} */ _k) {
  return { model: w.model, state: w.state };
}

/**
 * A warm start for `target` (a scenario of a bootstrap preset: drives [stage drive?, pre]), or
 * null. solver.run: solve-jobs.js. The middle's drive, if any, is drives[0] with y only.
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {any} target
 * @returns {Promise<any>}  {model, state, result} or null
 */
export async function prepare(solver, target) {
  /** @returns {Promise<any>} */
  const one = async (/** @type {any} */ scenario, /** @type {any} */ previous) => {
    const [o] = await solver.run([{ id: 'prepare', scenario, previous }]);
    return o.ok ? { model: o.result.model, state: o.result.state, result: o.result } : null;
  };
  const pre = target.drives[target.drives.length - 1];
  const stage = target.drives.length > 1 ? target.drives[0] : null;
  const body = stage?.body ?? target.loads[0]?.body ?? 0;
  const at = stage?.at ?? target.loads[0]?.at ?? [0, 0];
  // the target's moment on the stage (an imperfection), kept all along
  const m = target.loads[0]?.moment ?? 0;
  const LIFT = 0.01;
  const lift = { body, at: [...at], force: [0, LIFT], moment: m };
  // 1. the upper buckled state
  const up = await one({ ...target, loads: [lift], drives: [{ ...pre }] }, null);
  if (!up) return null;
  if (!stage) {
    // 2. force mode: the lift taken to the drag's load
    const f1 = target.loads[0]?.force ?? [0, 0];
    const loaded = (/** @type {number} */ t) => ({ ...target, loads: [{ ...lift, force: [f1[0] * t, LIFT + (f1[1] - LIFT) * t] }], drives: [{ ...pre }] });
    return approach(solver, loaded, up);
  }
  // 2. drive mode: the middle driven from where the lift left it to the drag, its lift gone
  const p0 = up.result.bodies[body].pose;
  const y0 = p0.y + Math.sin(p0.angle) * at[0] + Math.cos(p0.angle) * at[1];
  const driven = (/** @type {number} */ t) => ({ ...target, drives: [{ body, at: [...at], y: y0 + (stage.y - y0) * t }, { ...pre }] });
  return approach(solver, driven, up);
}

/**
 * From warm start w (the solution at t = 0) to t = 1 of scenarioAt(t), step by step with
 * `warm_only` solves (Newton from the last point alone): the whole step, else halves,
 * quarters, … A step that changes the stability verdict without stepping off (the solver's
 * message) has passed a bifurcation: it is shortened too, until the solver steps off the
 * unstable branch there (or the step is 1/64 of the way). At most maxSolves solves. Resolves
 * to the warm start at t = 1 (with .result) or null.
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {(t: number) => any} scenarioAt
 * @param {any} w
 * @returns {Promise<any>}
 */
export async function approach(solver, scenarioAt, w, maxSolves = 40) {
  let t = 0, h = 1, n = 0;
  let stable = w.result ? !!w.result.stable : true;
  while (t < 1 && n < maxSolves) {
    const tn = Math.min(1, t + h);
    const [o] = await solver.run([{ id: 'approach', scenario: scenarioAt(tn), previous: { model: w.model, state: w.state, warm_only: true } }]);
    n++;
    const steppedOff = o.ok && /stepped off/.test(o.result.message ?? '');
    if (o.ok && (!!o.result.stable === stable || steppedOff || h <= 1 / 64)) {
      w = { model: o.result.model, state: o.result.state, result: o.result };
      stable = !!o.result.stable;
      t = tn;
      h = Math.min(1 - t, 2 * h) || 1;
    } else {
      h /= 2;
      if (h < 1 / 64) return null;
    }
  }
  return t >= 1 ? w : null;
}
