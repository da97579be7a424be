// @ts-check
// The load sweep (a worker: sweep.js) and its three plots (sweep-plots.js), loaded after the
// first picture.
import { $, setText } from '../dom.js';
import { MODELS } from '../models.js';
import { mechToSolver, toDisplay } from '../units.js';
import { padName } from './pads.js';
import { visibleNow } from './panel.js';
import { linearPlotLine } from './linear.js';
import { plotTools } from '../plot-exports.js';
import { PANEL_DRAG_INTERVAL_MS, PLOTS_DRAG_INTERVAL_MS, PLOTS_ON, interacting, rt, state, stats, ui } from './state.js';
import { renderStressTable } from './stress.js';
import { MODAL, MODE_COUNT, eulerLambda, renderVibrationPlot, vibrationOn } from './vibration.js';
import * as M from '../mechanism.js';

// ---------------------------------------------------------------- load sweep and its plots

export const plotsLoad = { started: false, failed: false };

/** The plots and their sweep worker, after the first picture (then a sweep of the picture). */
export function loadPlots() {
  if (!PLOTS_ON || plotsLoad.started) return;
  plotsLoad.started = true;
  Promise.all([import('../sweep-plots.js'), import('../sweep.js')]).then(
    ([sp, sw]) => {
      rt.curvesOf = sp.curvesOf;
      rt.plots = sp.createSweepPlots($('plots'));
      for (const [id, name] of [['plot-defl', 'deflection'], ['plot-err', 'error'], ['plot-comp', 'compliance']]) plotTools($(id), `flexlab-${name}`);
      try {
        rt.sweeper = sw.createSweeper({ onResult: onSweep, onState: onSweepState });
      } catch {
        plotsLoad.failed = true; // no workers: the plots stay empty, the page works
      }
      if (rt.sweeper) requestSweep();
      renderPlots();
    },
    () => {
      plotsLoad.failed = true;
    },
  );
}
export const sweep = { data: null, busy: false, error: null, busyTimer: 0, lastMs: null, count: 0, lastStart: -1e9, deferTimer: 0, deferred: false, lastEnd: -1e9 };
export const SWEEP_PER_UNIT = 16; // λ grid points per unit of λ
// while dragging, a sweep at most this often: the sweep worker shares the cores with the drag's solves
export const SWEEP_DRAG_INTERVAL_MS = 250;

export const hasLoad = (mm) => mm.loads.some((l) => l.force[0] || l.force[1] || l.moment) || (mm.tendon?.tension ?? 0) > 0;

/** The sweep's x axis for the selected pad: what grows with λ, in display units at λ = 1. */
export function sweepAxis(mm, padIdx) {
  const sys = state.sys;
  const pads = M.padList(mm);
  const pad = pads[padIdx];
  const name = pad ? padName(mm, pad, padIdx).toLowerCase() : '';
  const T = mm.tendon?.tension ?? 0;
  if (mm.tendon && T > 0) return { value: toDisplay(sys, 'force', T), label: `tendon tension T [${sys.force.unit}]` };
  const l = pad?.load != null ? mm.loads[pad.load] : null;
  const F = l ? Math.hypot(l.force[0], l.force[1]) : 0;
  const unit = M.isUnitFlexure(mm) && sys.id === 'nondim';
  if (F > 0) return { value: toDisplay(sys, 'force', F), label: unit ? 'α = |F|L²/EI' : `|F| at the ${name} [${sys.force.unit}]` };
  const m = l ? Math.abs(l.moment) : 0;
  if (m > 0) return { value: toDisplay(sys, 'moment', m), label: unit ? '|m|L/EI' : `|m| at the ${name} [${sys.moment.unit}]` };
  return { value: 1, label: 'load factor λ' };
}

/**
 * The sweep's load factors: SWEEP_PER_UNIT a unit up to the λ set, and, with the vibration
 * panel open and Euler's buckling load λ_cr on the plot, refined just below it (λ_cr (1 − d),
 * d = 3 %, 1 %, 0.3 %, 0.1 %), where f₁ ∝ √(1 − λ/λ_cr) falls to 0 faster than the grid.
 * @returns {{ lambdas: number[], i0: number }} i0: the index of λ = 1
 */
export function lambdaGrid() {
  const max = ui().plots.lambdaMax;
  const n = Math.max(SWEEP_PER_UNIT, Math.round(SWEEP_PER_UNIT * max));
  const lambdas = Array.from({ length: n + 1 }, (_, i) => i / SWEEP_PER_UNIT);
  const lc = vibrationOn() ? eulerLambda() : null;
  if (lc != null && lc < lambdas[n]) {
    for (const d of [0.03, 0.01, 0.003, 0.001]) {
      const l = lc * (1 - d);
      if (lambdas.every((x) => Math.abs(x - l) > 1e-3 / SWEEP_PER_UNIT)) lambdas.push(l);
    }
    lambdas.sort((a, b) => a - b);
  }
  return { lambdas, i0: lambdas.indexOf(1) };
}

/** After a good solve round: sweep the loads of the picture (latest request wins). */
export function requestSweep() {
  const mm = state.shownMech;
  if (!rt.sweeper) {
    loadPlots();
    return;
  }
  if (!mm || !ui().plots.open) return;
  clearTimeout(sweep.deferTimer);
  sweep.deferTimer = 0;
  sweep.deferred = false;
  // plots off screen during a drag: no sweep (it would take a core from the drag) until it ends
  if (interacting() && !visibleNow('plots')) {
    sweep.deferred = true;
    return;
  }
  // (and at most half the time of one core: after a sweep, a pause as long as it took)
  const wait = Math.max(sweep.lastStart + SWEEP_DRAG_INTERVAL_MS, sweep.lastEnd + (sweep.lastMs ?? 0)) - performance.now();
  if ((state.drag || state.track) && (wait > 0 || rt.sweeper.busy)) {
    sweep.deferTimer = setTimeout(() => {
      sweep.deferTimer = 0;
      requestSweep();
    }, Math.max(wait, 40));
    return;
  }
  if (!hasLoad(mm)) {
    sweep.data = null;
    return;
  }
  const sys = state.sys;
  const pads = M.padList(mm).map((p) => ({ segment: p.point.segment, at: [...p.point.at] }));
  const models = MODELS.filter((m) => m.id === 'exact' || ui().visible[m.id]);
  const { lambdas, i0 } = lambdaGrid();
  const key = JSON.stringify([sys.id, mm, lambdas.length, models.map((m) => m.id), ui().modelOptions, ui().stiffness, vibrationOn()]);
  const jobs = models.map((m) => {
    const e = state.models[m.id];
    const ok = e?.raw && !e.stale && !e.outdated;
    return {
      id: m.id,
      scenario: mechToSolver(sys, { ...mm, probes: pads }, m.id, m.options, [], ui().stiffness),
      seed: ok ? { model: e.raw.model, state: e.raw.state } : undefined,
      // the natural frequencies at every point (the vibration panel open)
      // (FEM above 64 elements left out: its eigenproblem takes ~0.4 s a point at 256)
      modes: vibrationOn() && MODAL.includes(m.id) && !(m.id === 'fem' && ui().modelOptions.fem.elements > 64) ? MODE_COUNT : undefined,
    };
  });
  if (rt.sweeper.request({ key, jobs, lambdas, i0, meta: { mm, sys, padsKey: JSON.stringify(pads) } })) sweep.lastStart = performance.now();
}

export function onSweep(d, req) {
  if (!d) {
    sweep.error = req.error;
    renderPlots();
    return;
  }
  sweep.error = null;
  sweep.count++;
  sweep.lastMs = d.totalMs;
  sweep.lastEnd = performance.now();
  const sys = req.meta.sys;
  const Ls = sys.solverLength;
  const cu = sys.solverLength ** 3 / sys.solverEI;
  const models = {};
  for (const [id, pts] of Object.entries(d.models)) {
    models[id] = pts.map((p) =>
      p?.ok
        ? {
            ...p,
            probes: p.probes.map((q) => ({
              position: q.position ? [q.position[0] / Ls, q.position[1] / Ls] : null,
              ellipse: q.ellipse ? { major: q.ellipse.major / cu, minor: q.ellipse.minor / cu, angle: q.ellipse.angle } : null,
            })),
          }
        : p);
  }
  sweep.data = { mm: req.meta.mm, sys, padsKey: req.meta.padsKey, lambdas: req.lambdas, models, ms: d.ms };
  renderPlots();
}

/** @param {boolean} busy */
export function onSweepState(busy) {
  sweep.busy = busy;
  clearTimeout(sweep.busyTimer);
  const sec = $('plots');
  if (busy) {
    sweep.busyTimer = setTimeout(() => {
      // not during a drag: sweeps follow one another there, and the fading would repaint the plots
      if (interacting()) return;
      sec.setAttribute('aria-busy', 'true');
      $('sweep-status').textContent = 'updating…';
      if (vibrationOn()) {
        $('vibration').setAttribute('aria-busy', 'true');
        $('vib-status').textContent = 'computing the frequencies along the load sweep…';
      }
    }, 200);
  } else {
    if (sec.getAttribute('aria-busy') !== 'false') sec.setAttribute('aria-busy', 'false');
    if ($('vibration').getAttribute('aria-busy') !== 'false') $('vibration').setAttribute('aria-busy', 'false');
    if ($('vib-status').textContent) $('vib-status').textContent = '';
    const t = sweep.error ? `Load sweep failed: ${sweep.error}` : '';
    if ($('sweep-status').textContent !== t) $('sweep-status').textContent = t;
  }
}

/** A pad's point in a result (nd): a probe, or one of the points added for load pads. */
export function padPoint(nd, pads, i) {
  const pad = pads[i];
  if (!nd || !pad) return null;
  if (pad.probe != null) return nd.probes?.[pad.probe] ?? null;
  return nd.extraProbes?.[pads.slice(0, i).filter((p) => p.probe == null).length] ?? null;
}

/**
 * Everything the plots show: curves (display units), the current state, labels.
 * @param {{ withCurves?: boolean }} [options]
 */
export function plotCurves({ withCurves = true } = {}) {
  const mm = state.shownMech;
  if (!mm) return null;
  const sys = state.sys;
  const pads = M.padList(mm);
  if (!pads.length) return null;
  const pi = Math.min(ui().selected, pads.length - 1);
  const padsKey = JSON.stringify(pads.map((p) => ({ segment: p.point.segment, at: [...p.point.at] })));
  const name = padName(mm, pads[pi], pi).toLowerCase();
  const axisNow = sweepAxis(mm, pi);
  const p0 = M.pointWorld(mm, M.undeformedPoses(mm), pads[pi].point);
  const labels = { x: axisNow.label, length: sys.length.unit, compliance: sys.compliance.unit, pad: `the ${name}` };
  const sd = sweep.data;
  let data = null;
  if (sd && sd.sys === sys && sd.padsKey === padsKey && hasLoad(mm)) {
    const ax = sweepAxis(sd.mm, pi);
    if (ax.label === axisNow.label) data = { sys, lambdas: sd.lambdas, xBase: ax.value, pad: pi, p0, models: sd.models };
  }
  const L = sys.length.factor, C = sys.compliance.factor;
  const cur = { x: hasLoad(mm) ? axisNow.value : NaN, models: {} };
  const exP = padPoint(state.models.exact?.nd, pads, pi)?.position;
  for (const m of MODELS) {
    const e = state.models[m.id];
    if (!e?.nd || e.stale || !ui().visible[m.id]) continue;
    const pp = padPoint(e.nd, pads, pi);
    const p = pp?.position;
    if (!p) continue;
    const el = pp.ellipse;
    const rank1 = el && Math.abs(el.minor) <= 1e-9 * Math.abs(el.major);
    cur.models[m.id] = {
      defl: Math.hypot(p[0] - p0[0], p[1] - p0[1]) * L,
      err: exP && m.id !== 'exact' ? Math.hypot(p[0] - exP[0], p[1] - exP[1]) * L : NaN,
      major: el ? el.major * C : NaN,
      minor: el ? (rank1 ? 0 : el.minor * C) : NaN,
    };
  }
  // during a drag the curves are those of the last sweep (a few per second): the markers show
  // that sweep's state (its λ = 1 point, the state it was started from) so that they stay on
  // their curves; once the drag ends, the state on screen (and a new sweep through it)
  if (data && interacting()) {
    const i0 = data.lambdas.indexOf(1);
    const fromSweep = sweepCurrent(data, i0, pi, p0, L, C);
    if (fromSweep) Object.assign(cur, fromSweep);
  }
  const curves = data && withCurves && rt.curvesOf ? rt.curvesOf(data) : null;
  return { data, curves, current: cur, labels, lambdas: data?.lambdas ?? [] };
}

/**
 * The markers of a sweep's own state (λ = 1, index i0), in display units; null if the sweep has
 * no exact point there.
 * @param {any} data  plotCurves' data (sweep, display factors) @param {number} i0
 * @param {number} pi  the pad @param {number[]} p0  its undeformed point
 * @param {number} L  length factor @param {number} C  compliance factor
 * @returns {{ x: number, models: Record<string, any> } | null}
 */
export function sweepCurrent(data, i0, pi, p0, L, C) {
  if (data.lambdas[i0] !== 1) return null;
  const at = (id) => {
    const pt = data.models[id]?.[i0];
    return pt?.ok ? pt.probes?.[pi] ?? null : null;
  };
  const exP = at('exact')?.position;
  if (!exP) return null;
  /** @type {Record<string, any>} */
  const models = {};
  for (const id of Object.keys(data.models)) {
    if (!ui().visible[id]) continue;
    const q = at(id);
    const p = q?.position;
    if (!p) continue;
    const el = q.ellipse;
    const rank1 = el && Math.abs(el.minor) <= 1e-9 * Math.abs(el.major);
    models[id] = {
      defl: Math.hypot(p[0] - p0[0], p[1] - p0[1]) * L,
      err: id !== 'exact' ? Math.hypot(p[0] - exP[0], p[1] - exP[1]) * L : NaN,
      major: el ? el.major * C : NaN,
      minor: el ? (rank1 ? 0 : el.minor * C) : NaN,
    };
  }
  return { x: data.xBase, models };
}

/**
 * After a solve during a drag: the plots' markers follow in place (at most every
 * PANEL_DRAG_INTERVAL_MS, like the tables: three small SVGs repainted every frame would cost
 * the drawing its frames), else a (throttled) redraw.
 */
export const marks = { timer: 0, last: -1e9 };
export function movePlotMarks() {
  if (!rt.plots || marks.timer) return;
  // off screen: nothing to move (redrawn when the drag ends, or when scrolled into view)
  if (!visibleNow('plots')) {
    rt.plotsDeferred = true;
    return;
  }
  const wait = marks.last + PANEL_DRAG_INTERVAL_MS - performance.now();
  if (wait > 0) {
    marks.timer = setTimeout(() => {
      marks.timer = 0;
      if (interacting()) movePlotMarks();
    }, wait);
    return;
  }
  marks.last = performance.now();
  const cv = plotCurves({ withCurves: false });
  if (!rt.plots.moveMarks({ data: cv?.data ?? null, current: cv?.current ?? null, visible: ui().visible })) renderPlots();
}

/** Redraw the plots (at most once per frame; while dragging, a few times per second). */
export function renderPlots() {
  if (!rt.plots || rt.plotsRaf) return;
  if (interacting()) {
    if (!visibleNow('plots')) {
      rt.plotsDeferred = true;
      return;
    }
    if (rt.plotsTimer) return;
    const wait = rt.plotsLast + PLOTS_DRAG_INTERVAL_MS - performance.now();
    if (wait > 0) {
      rt.plotsTimer = setTimeout(() => {
        rt.plotsTimer = 0;
        renderPlots();
      }, wait);
      return;
    }
  }
  clearTimeout(rt.plotsTimer);
  rt.plotsTimer = 0;
  rt.plotsDeferred = false;
  rt.plotsRaf = requestAnimationFrame(() => {
    rt.plotsRaf = 0;
    rt.plotsLast = performance.now();
    stats.plotRenders++;
    const mm = state.shownMech;
    const cv = plotCurves();
    const emptyText = !mm ? 'no picture yet' : !hasLoad(mm) ? 'no load: nothing to sweep' : sweep.error ? 'sweep failed' : 'computing…';
    rt.plots.update({
      data: cv?.data ?? null,
      current: cv?.current ?? null,
      labels: cv?.labels ?? { x: 'load', length: state.sys.length.unit, compliance: state.sys.compliance.unit, pad: 'the tip' },
      visible: ui().visible,
      emptyText,
      linear: linearPlotLine(mm),
    });
    setText($('stress-yield-unit'), cv?.labels ? `(${cv.labels.x})` : '');
    renderStressTable();
    renderVibrationPlot();
    const lm = ui().plots.lambdaMax;
    $('sweep-desc').textContent = `(the loads on screen${mm?.tendon ? ' and the tendon tension' : ''} × λ, λ from 0 to ${lm}; ◆● = now)`;
    const sel = $('sweep-max');
    if (sel.value !== String(lm)) sel.value = String(lm);
  });
}

