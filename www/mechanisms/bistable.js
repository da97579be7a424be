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
 * `side` +1 starts from the upper buckled state (the preset's home), −1 from the lower one
 * (its mirror image: the lift pointing down).
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {any} target
 * @param {1 | -1} [side]
 * @param {{reach?: number}} [info]  set: |y| of the buckled state prepared (the model's stable state)
 * @returns {Promise<any>}  {model, state, result} or null
 */
export async function prepare(solver, target, side = 1, info = {}) {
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
  const LIFT = 0.01 * side;
  const lift = { body, at: [...at], force: [0, LIFT], moment: m };
  // 1. the upper buckled state
  const up = await one({ ...target, loads: [lift], drives: [{ ...pre }] }, null);
  if (!up) return null;
  info.reach = Math.abs(up.result.bodies[body].pose.y);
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
 * The buckled side (+1 up, −1 down) to prepare `target` from first: under a drive of the
 * middle, the side of the driven y (the middle of the span is y = 0); under a dead force, the
 * side the beam was on (`previous`): it stays there while an equilibrium is there.
 * @param {any} target @param {1 | -1} previous @returns {1 | -1}
 */
export function firstSide(target, previous) {
  const stage = target.drives.length > 1 ? target.drives[0] : null;
  return stage && stage.y !== 0 ? (stage.y > 0 ? 1 : -1) : previous;
}

/**
 * The warm start for `target` when none follows from the last equilibrium (bootstrap presets):
 * prepared from the buckled state on the first side (firstSide), then from the other one.
 * Past a fold of the path (force control past the largest force; a drive past the end of the
 * second-mode branch, where the imperfection makes that branch fold back) no equilibrium is
 * near the last one: the descent from there under the new load ends in the far stable state
 * (the cold-solve rule), which is the state prepared from the far side. Resolves to {model,
 * state, result, side} or null.
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {any} target
 * @param {1 | -1} previous  the side of the last equilibrium
 * @param {{reach?: number}} [info]  prepare's
 */
export async function prepareEitherSide(solver, target, previous, info = {}) {
  const first = firstSide(target, previous);
  for (const side of [first, /** @type {1 | -1} */ (-first)]) {
    const w = await prepare(solver, target, side, info);
    if (w) return { ...w, side };
  }
  return null;
}

/** The side (+1 up, −1 down) a bootstrap preset's solved middle is on: the sign of the stage's y. */
export const sideOf = (/** @type {any} */ result, /** @type {number} */ stage) => (result.bodies[stage].pose.y < 0 ? -1 : 1);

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

/**
 * One model's solve of a bootstrap preset at the drag: from the last equilibrium (warm start
 * `previous`, solved at t = 0 of scenarioAt) step by step (approach), else prepared from
 * either side (prepareEitherSide: the side of the last equilibrium first under a dead force).
 * `snapped` is the side (+1 up, −1 down) the beam jumped to when it ends on the other side of
 * the span from the last equilibrium without a path from it (past a fold: a snap-through),
 * else 0; `reach` |y| of the model's stable state where one was prepared (a drive beyond it
 * has no equilibrium: past its stable states the inextensible beam stiffens without bound).
 * Resolves to {w, snapped, reach} (w null: no equilibrium reached).
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {((t: number) => any) | null} scenarioAt  null: no last equilibrium
 * @param {any} target  the scenario at the drag
 * @param {any} previous  the last equilibrium's warm start {model, state} or null
 * @param {any} last  the last equilibrium's result or null
 * @param {number} stage  the stage body (its y gives the side)
 */
export async function bootstrapSolve(solver, scenarioAt, target, previous, last, stage) {
  const w = previous && scenarioAt ? await approach(solver, scenarioAt, previous, 8) : null;
  if (w) return { w, snapped: 0, reach: NaN };
  const was = last ? sideOf(last, stage) : 1;
  /** @type {{reach?: number}} */
  const info = {};
  const p = await prepareEitherSide(solver, target, was, info);
  return { w: p, snapped: p && last && p.side !== was ? p.side : 0, reach: info.reach ?? NaN };
}

/**
 * The error for a model of a bootstrap preset that reached no equilibrium at `target`: a drive
 * of the middle beyond the model's stable state (`reach`, |y|) says why (the middle of two
 * inextensible flexures between clamps 2L − δ apart cannot go far past it: the force grows
 * without bound toward the straight V at √(1 − (1 − δ/2)²) L).
 */
export function beyondReach(/** @type {any} */ target, /** @type {number} */ reach) {
  const stage = target.drives.length > 1 ? target.drives[0] : null;
  if (stage && Number.isFinite(reach) && Math.abs(stage.y) > reach) {
    return `the middle cannot be driven to y = ${stage.y.toFixed(4).replace('-', '\u2212')} L in this model: its stable states are at y = \u00b1${reach.toFixed(4)} L, and past them the inextensible beam stiffens without bound`;
  }
  return 'no equilibrium reached from the last one or from the prepared pre-compressed beam';
}
