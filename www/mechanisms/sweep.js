// @ts-check
// mechanisms.html: the force–displacement plot. The exact model is solved along the drag from
// rest to the current offset in STEPS steps, each warm-started from the one before (one solve
// per round trip to the worker, so that the page's interactive solves go first: a new drag
// cancels the sweep after its current step). Plotted: the force along the drag direction u
// (the drive's reaction in drive mode, the dead load in force mode) against the handle's
// displacement along u; stable equilibria solid, unstable dashed.
import { linePlot } from '../plot.js';
import { modelById } from '../models.js';
import { scenarioFor, direction, readouts } from './scenario.js';
import { solveRobust } from './robust.js';
import { prepare, approach } from './bistable.js';

export const STEPS = 25;
export const FULL_STEPS = 48;

const r6 = (/** @type {number} */ v) => (Number.isFinite(v) ? +v.toPrecision(6) : null);

/**
 * Solid or dashed per point: stable as the solver says (drives held) AND positive stiffness
 * along the curve (the force rising with the displacement; a falling force is unstable under
 * force control: the snap region).
 */
function marks(/** @type {number[]} */ xs, /** @type {number[]} */ ys, /** @type {boolean[]} */ st) {
  const n = xs.length;
  return st.map((v, i) => {
    const a = Math.max(0, i - 1), b = Math.min(n - 1, i + 1);
    const k = (ys[b] - ys[a]) / (xs[b] - xs[a]);
    return v && !(Number.isFinite(k) && k < 0);
  });
}

/**
 * The folds of a force–displacement curve under force control: its largest and its smallest
 * force (where a dead load past them has no equilibrium nearby and the beam snaps), each an
 * interior extremum of the solved points (none at an end of the curve).
 * @returns {{x: number, y: number}[]}
 */
export function foldsOf(/** @type {number[]} */ xs, /** @type {number[]} */ ys) {
  const idx = ys.map((_, i) => i).filter((i) => Number.isFinite(ys[i]) && Number.isFinite(xs[i]));
  if (idx.length < 3) return [];
  const out = [];
  for (const pick of [Math.max, Math.min]) {
    const v = pick(...idx.map((i) => ys[i]));
    const i = idx.find((j) => ys[j] === v);
    if (i !== undefined && i !== idx[0] && i !== idx[idx.length - 1]) out.push({ x: xs[i], y: ys[i] });
  }
  return out;
}

/** A dashed segment covers a non-solid point and joins its solid neighbours. */
const dashed = (/** @type {boolean[]} */ st, /** @type {number} */ i) => !st[i] || (i > 0 && !st[i - 1]) || (i + 1 < st.length && !st[i + 1]);

/**
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {HTMLElement} container
 * @param {(state: string) => void} onState  'running' | 'done' | 'failed: …'
 * @param {() => any} [results]  the page's exact result now ({readout}), for the "now" marker
 */
export function createSweep(solver, container, onState = () => {}, results = undefined) {
  const exact = modelById('exact');
  let token = 0;
  // display units: the curves are kept non-dimensional, drawn scaled; the last drawing is
  // redrawn when the units change
  /** @type {import('./units.js').DisplayUnits | null} */
  let U = null;
  /** @type {(() => void) | null} */
  let redraw = null;
  const kx = () => U?.k.length ?? 1, ky = () => U?.k.force ?? 1;
  const ux = () => U?.u.length ?? 'L', uy = () => U?.u.force ?? 'EI/L\u00b2';
  function units(/** @type {import('./units.js').DisplayUnits} */ u) {
    if (U?.id === u.id) return;
    U = u;
    redraw?.();
  }
  const plot = linePlot(container, emptySpec());

  function emptySpec() {
    return {
      xLabel: `handle displacement along the drag (${ux()})`, yLabel: `force along the drag (${uy()})`,
      ariaLabel: 'Force against displacement along the drag, exact model', series: [], legend: false, height: 240,
    };
  }

  function cancel() { token++; }


  /** @type {{id: string, curves: Record<string, {xs: number[], ys: number[], st: boolean[], missed: number}>, missed: number} | null} */
  let curve = null; // a bootstrap preset's whole curve (independent of the drag)

  /** Sweep preset p with drag state s (a snapshot). */
  async function start(/** @type {any} */ p, /** @type {any} */ s) {
    if (p.bootstrap) return startFull(p, s);
    const my = ++token;
    const u = direction(p, s);
    const xs = [0], ys = [0], st = [true];
    let previous = null;
    onState('running');
    let missed = 0, run = 0;
    for (let k = 1; k <= STEPS; k++) {
      const t = k / STEPS;
      let out;
      try {
        out = await solveRobust(solver, `sweep-${k}`, (f) => scenarioFor(p, s, 'exact', undefined, t * f), previous);
      } catch (e) {
        if (my === token) onState(`failed: ${e?.message ?? e}`);
        return;
      }
      if (my !== token) return;
      if (!out.ok) {
        // a gap in the curve; three misses in a row: stop there
        missed++;
        xs.push(NaN); ys.push(NaN); st.push(true);
        if (++run >= 3) {
          draw(xs, ys, st);
          onState(`failed: at step ${k} of ${STEPS}: ${out.error}`);
          return;
        }
        continue;
      }
      run = 0;
      const r = out.result;
      previous = { model: r.model, state: r.state };
      const ro = readouts(p, s, r, null);
      const f = s.mode === 'drive' ? (ro.reaction ?? [0, 0]) : [p.gain * s.d[0] * t, p.gain * s.d[1] * t];
      xs.push(ro.dx * u[0] + ro.dy * u[1]);
      ys.push(f[0] * u[0] + f[1] * u[1]);
      st.push(!!r.stable);
    }
    container.dataset.missed = String(missed);
    if (my !== token) return;
    draw(xs, ys, st);
    onState(missed ? `done: ${missed} step${missed > 1 ? 's' : ''} not converged (gaps in the curve)` : 'done');
  }

  /**
   * A bootstrap preset (the bistable beam): the drive from the upper stable state (d = 0)
   * through to the lower one (d = −2·home), FULL_STEPS warm steps (a step that fails is
   * retried in halves, then left as a gap), for the exact elastica and for FEM-16 (drawn as
   * well, for comparison). Past the bifurcation just below the upper state the beam leaves
   * the symmetric branch for the antisymmetric one (bistable.js approach: the solver steps off
   * where the symmetric branch turns unstable). Solved once per preset; a later start only
   * moves the "now" marker. Plotted against the handle's y.
   */
  async function startFull(/** @type {any} */ p, /** @type {any} */ s) {
    const my = ++token;
    const now = () => {
      const ro = results?.()?.readout;
      const f = s.mode === 'drive' ? ro?.reaction?.[1] : p.gain * s.d[1];
      return ro && Number.isFinite(f) ? { x: ro.y, y: f } : null;
    };
    const finish = () => {
      const c = /** @type {NonNullable<typeof curve>} */ (curve);
      drawFull(c.curves, now());
      container.dataset.missed = String(c.missed);
      onState(c.missed ? `done: The exact model missed ${c.missed} of ${FULL_STEPS} steps (gaps in its curve)` : 'done');
    };
    if (curve?.id === p.id) { finish(); return; }
    onState('running');
    const span = -2 * p.home[1];
    /** @type {Record<string, {xs: number[], ys: number[], st: boolean[], missed: number}>} */
    const curves = {};
    for (const id of ['exact', 'fem']) {
      const def = modelById(id);
      const at = (/** @type {number} */ dy) => scenarioFor(p, { mode: 'drive', d: [0, dy] }, id, def?.options);
      let w;
      try {
        w = await prepare(solver, at(0));
      } catch (e) {
        if (my === token) onState(`failed: ${e?.message ?? e}`);
        return;
      }
      if (my !== token) return;
      const c = (curves[id] = { xs: [], ys: [], st: [], missed: 0 });
      const push = (/** @type {any} */ r) => {
        const ro = readouts(p, { mode: 'drive', d: [0, 0] }, r, null);
        c.xs.push(ro.y); c.ys.push(r.reactions[0].force[1]); c.st.push(!!r.stable);
      };
      if (!w) { c.missed = FULL_STEPS; continue; }
      push(w.result);
      let lastT = 0;
      for (let k = 1; k <= FULL_STEPS; k++) {
        const t = k / FULL_STEPS;
        let n;
        try {
          n = await approach(solver, (u) => at(span * (lastT + (t - lastT) * u)), w, 10);
        } catch (e) {
          if (my === token) onState(`failed: ${e?.message ?? e}`);
          return;
        }
        if (my !== token) return;
        if (!n) { c.missed++; c.xs.push(NaN); c.ys.push(NaN); c.st.push(true); continue; }
        w = n; lastT = t;
        push(n.result);
      }
    }
    curve = { id: p.id, curves, missed: curves.exact.missed };
    finish();
  }

  /** The bistable curves: each model's stable part solid, the rest dashed (its colour). */
  function drawFull(/** @type {Record<string, {xs: number[], ys: number[], st: boolean[]}>} */ curves, /** @type {any} */ nowPoint) {
    redraw = () => drawFull(curves, nowPoint);
    const series = [];
    for (const [id, c] of Object.entries(curves)) {
      const def = modelById(id);
      const color = def?.color ?? 'currentColor';
      const st = marks(c.xs, c.ys, c.st);
      series.push(
        { id: `${id}-stable`, label: `${def?.short ?? id}: stable`, x: c.xs.map((x) => x * kx()), y: c.ys.map((y, i) => (st[i] ? y * ky() : NaN)), color, width: id === 'exact' ? 3 : 2 },
        { id: `${id}-unstable`, label: `${def?.short ?? id}: negative stiffness or unstable`, x: c.xs.map((x) => x * kx()), y: c.ys.map((y, i) => (dashed(st, i) ? y * ky() : NaN)), color, width: id === 'exact' ? 2.5 : 1.6, dash: '6 4' },
      );
    }
    const ex = curves.exact;
    const folds = foldsOf(ex.xs, ex.ys);
    const color = modelById('exact')?.color ?? 'currentColor';
    plot.update({
      ...emptySpec(), xLabel: `mid-point y (${ux()})`, yLabel: `drive reaction f\u1d67 (${uy()})`, series, legend: true,
      ariaLabel: `Force against the mid-point position of the bistable beam, exact and FEM-16; folds (force control snaps) at f = ${folds.map((f) => f.y.toPrecision(3)).join(' and ')}`,
      points: [
        ...folds.map((f) => ({ x: f.x * kx(), y: f.y * ky(), label: `fold: snaps ${f.y > 0 ? 'down' : 'up'}`, color })),
        ...(nowPoint ? [{ x: nowPoint.x * kx(), y: nowPoint.y * ky(), label: 'now', color }] : []),
      ],
    });
    container.dataset.folds = JSON.stringify(folds.map((f) => ({ x: r6(f.x), y: r6(f.y) })));
    container.dataset.points = String(ex.xs.filter((x) => Number.isFinite(x)).length);
    container.dataset.unstable = String(marks(ex.xs, ex.ys, ex.st).filter((v, i) => !v && Number.isFinite(ex.xs[i])).length);
    container.dataset.curve = JSON.stringify(Object.fromEntries(Object.entries(curves).map(([id, c]) => [id, { x: c.xs.map(r6), y: c.ys.map(r6), stable: c.st, solid: marks(c.xs, c.ys, c.st) }])));
  }

  function draw(/** @type {number[]} */ xs, /** @type {number[]} */ ys, /** @type {boolean[]} */ st) {
    redraw = () => draw(xs, ys, st);
    const n = xs.length;
    const X = xs.map((x) => x * kx()), Y = ys.map((y) => y * ky());
    st = marks(xs, ys, st);
    const stable = ys.map((y, i) => (st[i] ? y : NaN));
    const unstable = ys.map((y, i) => (dashed(st, i) ? y : NaN));
    const color = exact?.color ?? 'currentColor';
    const series = [
      { id: 'stable', label: 'stable', x: X, y: stable.map((y) => y * ky()), color, width: 2.5 },
      { id: 'unstable', label: 'unstable or negative stiffness (snaps under force control)', x: X, y: unstable.map((y) => y * ky()), color, width: 2, dash: '6 4' },
    ];
    plot.update({
      ...emptySpec(), series, legend: true,
      points: [{ x: X[n - 1], y: Y[n - 1], label: 'now', color }],
    });
    container.dataset.points = String(xs.filter((x) => Number.isFinite(x)).length);
    container.dataset.unstable = String(st.filter((v) => !v).length);
    container.dataset.curve = JSON.stringify({ x: xs.map(r6), y: ys.map(r6), solid: st });
  }

  function clear() {
    cancel();
    redraw = null;
    plot.update(emptySpec());
    container.dataset.points = '0';
    onState('idle');
  }

  return { start, cancel, clear, units };
}
