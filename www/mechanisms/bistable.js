// @ts-check
// mechanisms.html: warm starts for a preset that no cold solve can start (preset.bootstrap: the
// bistable beam). A cold solve follows the drives from rest, and the straight inextensible
// clamped–clamped beam under end shortening has no first-order answer (its axial force is
// indeterminate: the solver reports not_converged at λ = 0 in every model). So the page
// reaches the pre-compressed beam in three steps:
//   1. cold: the right clamp held in y and angle only (x free), the middle driven up to the
//      height Y at which the end has slid in to 2L − δ (secant method on Y, a few solves);
//   2. the same equilibrium with the clamp's x prescribed there: the warm state of step 1
//      with one more drive reaction (x, zero) inserted, which Newton accepts at once;
//   3. warm, step by step: the middle moved to the drag (drive mode), or its drive replaced by
//      its reaction as a dead load (that reaction dropped from the state) which then goes to
//      the drag's load (force mode).
// Steps 2–3 write into the solver's `state.q` (z = body poses, welded flexures' tip wrenches,
// drive reactions in drive order and x, y, angle order; then each flexure's own state): the
// documented warm-start contract does not cover a change of the drives, so this is the one
// place that knows that layout. A solver that cold-starts this scenario makes all of it moot
// (prepare() tries a cold solve first).

/** Index in z of the first drive reaction: 3 per body, 3 per welded flexure. */
export function reactionBase(/** @type {any} */ scenario) {
  return 3 * scenario.bodies.length + 3 * scenario.flexures.filter((/** @type {any} */ f) => f.tip).length;
}

/** A warm start with `value` inserted at z index k (a new drive component). */
export function insertReaction(/** @type {{model: string, state: {q: number[]}}} */ w, /** @type {number} */ k, value = 0) {
  const q = w.state.q;
  return { model: w.model, state: { q: [...q.slice(0, k), value, ...q.slice(k)] } };
}

/** A warm start with the z entry k removed (a drive component dropped). */
export function dropReaction(/** @type {{model: string, state: {q: number[]}}} */ w, /** @type {number} */ k) {
  const q = w.state.q;
  return { model: w.model, state: { q: [...q.slice(0, k), ...q.slice(k + 1)] } };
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
  /** @returns {Promise<any>} */
  const one = async (/** @type {any} */ scenario, /** @type {any} */ previous) => {
    const [o] = await solver.run([{ id: 'prepare', scenario, previous }]);
    return o.ok ? { model: o.result.model, state: o.result.state, result: o.result } : null;
  };
  const cold = await one(target, null);
  if (cold) return cold;
  const pre = target.drives[target.drives.length - 1];
  const stage = target.drives.length > 1 ? target.drives[0] : null;
  const body = stage?.body ?? target.loads[0]?.body ?? 0;
  const at = stage?.at ?? target.loads[0]?.at ?? [0, 0];
  const rest = target.bodies[body].pose;
  const base = reactionBase(target);
  // the target's moment on the stage (an imperfection), kept all along
  const m = target.loads[0]?.moment ?? 0;
  const extra = m ? [{ body, at: [...at], force: [0, 0], moment: m }] : [];
  // 1. x free, the middle lifted to Y: the end slides in by about 1.2 Y²/L; Y found by the
  //    secant method so that the end arrives where the pre-compression puts it
  const free = (/** @type {number} */ Y) => ({ ...target, loads: extra, drives: [{ body, at: [...at], y: rest.y + Y }, { body: pre.body, at: [...pre.at], y: pre.y, angle: pre.angle }] });
  const slide = async (/** @type {number} */ Y) => {
    const s = await one(free(Y), null);
    return s ? { s, x: s.result.bodies[pre.body].pose.x } : null;
  };
  const restX = target.bodies[pre.body].pose.x;
  let Y0 = Math.sqrt(Math.max(restX - pre.x, 1e-6) / 1.2), Y1 = Y0 * 1.02;
  let a = await slide(Y0), b = await slide(Y1);
  for (let k = 0; a && b && k < 10 && Math.abs(b.x - pre.x) > 1e-12; k++) {
    const Yn = Y1 + ((pre.x - b.x) * (Y1 - Y0)) / (b.x - a.x || 1e-300);
    [Y0, a, Y1] = [Y1, b, Yn];
    b = await slide(Yn);
  }
  if (!b || Math.abs(b.x - pre.x) > 1e-9) return null;
  // 2. the clamp's x prescribed where it is (its reaction, zero, inserted after the middle's y)
  const midAt = (/** @type {number} */ y) => ({ body, at: [...at], y });
  const held = { ...target, loads: extra, drives: [midAt(rest.y + Y1), { ...pre }] };
  const w = await one(held, insertReaction(b.s, base + 1, 0));
  if (!w) return null;
  // 3. the middle's drive replaced by its reaction as a dead load (that reaction dropped from
  //    the state), the load then taken to the drag's (force mode) or to zero, the upper stable
  //    state, where the middle's drive comes back (its reaction, zero, inserted) and moves to
  //    the drag (drive mode)
  const f0 = w.result.reactions[0].force;
  const f1 = stage ? [0, 0] : (target.loads[0]?.force ?? [0, 0]);
  const load = (/** @type {number} */ t) => ({ body, at: [...at], force: [f0[0] + (f1[0] - f0[0]) * t, f0[1] + (f1[1] - f0[1]) * t], moment: m });
  const loaded = (/** @type {number} */ t) => ({ ...target, loads: [load(t)], drives: [{ ...pre }] });
  const w0 = await one(loaded(0), dropReaction(w, base));
  if (!w0) return null;
  const w1 = await approach(solver, loaded, w0);
  if (!w1 || !stage) return w1;
  const up = w1.result.bodies[body].pose;
  const y0 = up.y + Math.sin(up.angle) * at[0] + Math.cos(up.angle) * at[1];
  const driven = (/** @type {number} */ t) => ({ ...target, drives: [midAt(y0 + (stage.y - y0) * t), { ...pre }] });
  const w2 = await one(driven(0), insertReaction(w1, base, 0));
  if (!w2) return null;
  return approach(solver, driven, w2);
}

/**
 * From warm start w (the solution at t = 0) to t = 1 of scenarioAt(t), warm step by step:
 * the whole step, else halves, quarters, … (at most 40 solves). Resolves to the warm start at
 * t = 1 (with .result) or null.
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {(t: number) => any} scenarioAt
 * @param {any} w
 * @returns {Promise<any>}
 */
export async function approach(solver, scenarioAt, w, maxSolves = 40) {
  let t = 0, h = 1, n = 0;
  while (t < 1 && n < maxSolves) {
    const tn = Math.min(1, t + h);
    const [o] = await solver.run([{ id: 'approach', scenario: scenarioAt(tn), previous: { model: w.model, state: w.state } }]);
    n++;
    if (o.ok) {
      w = { model: o.result.model, state: o.result.state, result: o.result };
      t = tn;
      h = Math.min(1 - t, 2 * h) || 1;
    } else {
      h /= 2;
      if (h < 1 / 64) return null;
    }
  }
  return t >= 1 ? w : null;
}
