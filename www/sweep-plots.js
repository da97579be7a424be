// @ts-check
// The three load-sweep plots of the main page (presentation only): tip (pad) deflection against
// the load, each model's error against the exact elastica, and the compliance (major / minor)
// at that point, with the state on screen marked. Drawn with the page's own SVG linePlot.
import { linePlot } from './plot.js';
import { MODELS } from './models.js';
import { fmt } from './units.js';


/** Log-axis window: the data's decades, at most 7 of them below the largest value. */
function logDomain(series, points) {
  const ys = [...series.flatMap((s) => s.y), ...points.map((p) => p.y)].filter((v) => Number.isFinite(v) && v > 0);
  if (!ys.length) return undefined;
  const hi = Math.max(...ys);
  const lo = Math.max(Math.min(...ys), hi * 1e-7);
  const e1 = Math.ceil(Math.log10(hi));
  let e0 = Math.floor(Math.log10(lo));
  if (e1 - e0 < 2) e0 = e1 - 2;
  return [10 ** e0, 10 ** e1];
}

/**
 * The load factor at which a model first yields along a sweep: the first point (λ ascending)
 * whose smallest safety factor (yield / max stress) is ≤ 1, interpolated linearly in σ/σy
 * from the point before it (if that one was followed too). Null if it never yields (or has
 * no yield stress).
 * @param {number[]} lambdas @param {any[]} pts
 * @returns {{ lambda: number, i: number, frac: number, bracketed: boolean } | null}
 */
export function firstYield(lambdas, pts) {
  let prev = null;
  for (let i = 0; i < pts.length; i++) {
    const sf = pts[i]?.ok ? pts[i].stress?.safety : null;
    if (sf == null || Number.isNaN(sf)) {
      prev = null;
      continue;
    }
    const r = sf === Infinity ? 0 : 1 / sf;
    if (r >= 1) {
      if (!prev) return { lambda: lambdas[i], i, frac: 1, bracketed: false };
      const frac = (1 - prev.r) / (r - prev.r);
      return { lambda: prev.lambda + frac * (lambdas[i] - prev.lambda), i, frac, bracketed: true };
    }
    prev = { lambda: lambdas[i], r };
  }
  return null;
}

/**
 * Derived curves (display units) from sweep data.
 * data = { sys, lambdas, xBase (display units at λ = 1), pad, p0: [x, y] (undeformed, nondim),
 *          models: { id: [ {ok, lambda, probes: [{position, ellipse}], stable} | {ok: false} ] } }
 * -> { x: [...], models: { id: { defl, err, major, minor, fail: {lambda, error} | null,
 *        yieldAt: {lambda, x (load, display), y (deflection there)} | null } } }
 */
export function curvesOf(data) {
  const { sys, lambdas, xBase, pad, p0 } = data;
  const L = sys.length.factor;
  const C = sys.compliance.factor;
  const x = lambdas.map((l) => l * xBase);
  const pos = (pt) => (pt?.ok ? pt.probes?.[pad]?.position : null);
  const ex = data.models.exact ?? [];
  const out = { x, models: {} };
  for (const [id, pts] of Object.entries(data.models)) {
    const defl = [], err = [], major = [], minor = [];
    let fail = null;
    pts.forEach((pt, i) => {
      const p = pos(pt);
      const e = pt?.ok ? pt.probes?.[pad]?.ellipse : null;
      defl.push(p ? Math.hypot(p[0] - p0[0], p[1] - p0[1]) * L : NaN);
      const q = pos(ex[i]);
      err.push(p && q && id !== 'exact' ? Math.hypot(p[0] - q[0], p[1] - q[1]) * L : NaN);
      const rank1 = e && Math.abs(e.minor) <= 1e-9 * Math.abs(e.major);
      major.push(e && Number.isFinite(e.major) ? e.major * C : NaN);
      minor.push(e && Number.isFinite(e.minor) ? (rank1 ? 0 : e.minor * C) : NaN);
      if (pt && !pt.ok && lambdas[i] > 1 && (!fail || lambdas[i] < fail.lambda)) fail = { lambda: lambdas[i], error: pt.error };
      if (pt && !pt.ok && lambdas[i] < 1 && !fail) fail = { lambda: lambdas[i], error: pt.error, below: true };
    });
    const fy = firstYield(lambdas, pts);
    let yieldAt = null;
    if (fy) {
      const a = fy.i > 0 ? defl[fy.i - 1] : NaN, b = defl[fy.i];
      yieldAt = { lambda: fy.lambda, x: fy.lambda * xBase, y: fy.bracketed && Number.isFinite(a) ? a + fy.frac * (b - a) : b, bracketed: fy.bracketed };
    }
    out.models[id] = { defl, err, major, minor, fail, yieldAt };
  }
  return out;
}

/** The plots section: create once, then update(data, current). */
export function createSweepPlots(root) {
  const boxes = {
    defl: root.querySelector('#plot-defl'),
    err: root.querySelector('#plot-err'),
    comp: root.querySelector('#plot-comp'),
  };
  const plots = {};
  const notes = root.querySelector('#sweep-notes');
  let last = null;
  let drawnWith = null; // what the plots were last drawn from (for moveMarks)
  /** @type {any[]} */
  let yieldPts = []; // the first-yield markers on the deflection plot (they move with the curves)

  /**
   * data: see curvesOf (or null: nothing to sweep, with data.empty text);
   * current: { x (display), models: { id: { defl, err, major, minor } } } for the markers;
   * labels: { x, length, compliance, pad };  visible: { id: bool }
   */
  function update({ data, current, labels, visible, emptyText, linear = null }) {
    const curves = data ? curvesOf(data) : null;
    last = { curves, current };
    const shown = MODELS.filter((m) => visible[m.id] && (curves?.models[m.id] || current?.models?.[m.id]));
    drawnWith = { data, curves, visible: { ...visible } };
    const series = (key, opts = {}) =>
      shown
        .filter((m) => curves?.models[m.id] && !(opts.skipExact && m.id === 'exact'))
        .map((m) => ({
          id: `${m.id}-${key}`,
          label: m.short,
          x: curves.x,
          y: curves.models[m.id][key],
          color: m.color,
          dash: opts.dash ?? (m.line.dash || null),
          width: opts.width ?? m.line.width,
          opacity: m.line.opacity,
          legend: false,
        }));
    const marks = (key, opts = {}) => marksOf(shown, current, key, opts);
    yieldPts = yieldMarks(shown, curves);
    const xs = [...(curves?.x ?? []), current?.x].filter(Number.isFinite);
    const xDomain = xs.length ? [0, Math.max(...xs) * 1.02 || 1] : [0, 1];
    const common = { xLabel: labels.x, xDomain, legend: false, aspect: 0.72, minHeight: 190, maxHeight: 300, emptyText };
    const errSeries = series('err', { skipExact: true });
    const errPoints = marks('err', { skipExact: true });
    const specs = {
      defl: {
        ...common,
        title: `Deflection at ${labels.pad}`,
        yLabel: `|Δr| [${labels.length}]`,
        ariaLabel: `Deflection of ${labels.pad} against ${labels.x}, one curve per model; the state on screen is marked`,
        series: [...series('defl'), ...linearSeries(curves, data, linear)],
        points: [...marks('defl'), ...yieldPts, ...linearLabel(curves, data, linear)],
        testId: 'plot-defl',
      },
      err: {
        ...common,
        title: 'Error against the exact elastica',
        yLabel: `|r − r_{exact}| [${labels.length}]`,
        yScale: 'log',
        ariaLabel: `Distance of each model's ${labels.pad} from the exact elastica's, against ${labels.x} (log scale)`,
        series: errSeries,
        points: errPoints,
        yDomain: logDomain(errSeries, errPoints),
        testId: 'plot-err',
      },
      comp: {
        ...common,
        title: `Compliance at ${labels.pad}`,
        yLabel: `C_{max} —, C_{min} - - [${labels.compliance}]`,
        ariaLabel: `Major (solid) and minor (dashed) compliance at ${labels.pad} against ${labels.x}, per model`,
        series: [...series('major', { dash: null }), ...series('minor', { dash: '5 4', width: 1.5 })],
        points: [...marks('major'), ...marks('minor')],
        testId: 'plot-comp',
      },
    };
    for (const k of Object.keys(specs)) {
      if (!plots[k]) plots[k] = linePlot(boxes[k], specs[k]);
      else plots[k].update(specs[k]);
    }
    // what the sweep could not follow
    const lines = [];
    if (curves) {
      for (const m of shown) {
        const f = curves.models[m.id]?.fail;
        if (!f) continue;
        const at = fmt(f.lambda * (data.xBase ?? 1), 3);
        lines.push(`${m.short}: ${f.below ? 'lost' : 'not followed'} ${f.below ? 'below' : 'beyond'} ${at} (${f.error})`);
      }
      if (yieldPts.length) lines.unshift('▲ = the first yield (largest stress = yield stress)');
    }
    const text = lines.join(' · ');
    if (notes.textContent !== text) notes.textContent = text;
  }

  /**
   * The state on screen moved, the curves did not: move the markers in place (cheap, no
   * redraw). Returns false if they must be redrawn (another model set, or off the axes).
   */
  function moveMarks({ data, current, visible }) {
    const d0 = drawnWith?.data;
    const same = d0 === data || (d0 && data && d0.models === data.models && d0.pad === data.pad && d0.xBase === data.xBase && d0.sys === data.sys);
    if (!drawnWith || !same || !plots.defl) return false;
    const { curves } = drawnWith;
    for (const m of MODELS) if (!!visible[m.id] !== !!drawnWith.visible[m.id]) return false;
    const shown = MODELS.filter((m) => visible[m.id] && (curves?.models[m.id] || current?.models?.[m.id]));
    const ok = plots.defl.updatePoints([...marksOf(shown, current, 'defl'), ...yieldPts])
      && plots.err.updatePoints(marksOf(shown, current, 'err', { skipExact: true }))
      && plots.comp.updatePoints([...marksOf(shown, current, 'major'), ...marksOf(shown, current, 'minor')]);
    if (ok) last = { curves, current };
    return ok;
  }

  return { update, moveMarks, get last() { return last; } };
}

/**
 * Linear theory's tip deflection on the deflection plot (app/linear.js): δ = λ·y1 over the
 * sweep's loads, thin and dotted, in the text colour.
 * @param {any} curves @param {any} data @param {{ y1: number, label: string } | null} linear
 */
function linearSeries(curves, data, linear) {
  const line = linearLine(curves, data, linear);
  return line ? [{ id: 'linear-defl', label: linear.label, ...line, color: 'var(--fg, #222)', dash: '2 3', width: 1.6, opacity: 0.9, legend: false }] : [];
}

/**
 * The line δ = λ·y1 from λ = 0, up to 1.1 × the largest deflection a model reaches (past it
 * linear theory is off the plot's scale, and that is where it fails).
 * @returns {{ x: number[], y: number[] } | null}
 */
function linearLine(curves, data, linear) {
  if (!linear || !curves || !data || !(linear.y1 > 0)) return null;
  const top = Math.max(...Object.values(curves.models).flatMap((m) => m.defl).filter(Number.isFinite));
  const lMax = data.lambdas[data.lambdas.length - 1];
  const lEnd = Number.isFinite(top) && top > 0 ? Math.min(lMax, (1.1 * top) / linear.y1) : lMax;
  const xOf = (l) => l * data.xBase;
  return { x: [0, xOf(lEnd / 2), xOf(lEnd)], y: [0, (lEnd / 2) * linear.y1, lEnd * linear.y1] };
}

/** The linear line's name, at its middle. @param {any} curves @param {any} data @param {any} linear */
function linearLabel(curves, data, linear) {
  const line = linearLine(curves, data, linear);
  if (!line) return [];
  return [{ x: line.x[1], y: line.y[1], color: 'var(--fg, #222)', shape: 'triangle', size: 0.01, label: linear.label, className: 'linear-mark', data: { y1: linear.y1 } }];
}

/** The first-yield markers (triangles) on the deflection curves, one per shown model that yields. */
function yieldMarks(shown, curves) {
  return shown
    .map((m) => ({ m, y: curves?.models[m.id]?.yieldAt }))
    .filter(({ y }) => y && Number.isFinite(y.x) && Number.isFinite(y.y))
    .map(({ m, y }) => ({
      x: y.x,
      y: y.y,
      color: m.color,
      shape: 'triangle',
      size: 5,
      className: 'yield-mark',
      title: `${m.short}: first yield at ${fmt(y.x, 4)} (λ = ${fmt(y.lambda, 3)})`,
      data: { model: m.id, lambda: y.lambda, x: y.x },
    }));
}

/** The markers of the state on screen, one per shown model, for one quantity. */
function marksOf(shown, current, key, opts = {}) {
  return shown
    .filter((m) => current?.models?.[m.id] && Number.isFinite(current.models[m.id][key]) && !(opts.skipExact && m.id === 'exact'))
    .map((m) => ({
      x: current.x,
      y: current.models[m.id][key],
      color: m.color,
      shape: m.id === 'exact' ? 'circle' : 'diamond',
      size: m.id === 'exact' ? 5 : 4,
      className: 'now',
      title: `${m.short}, now: ${fmt(current.models[m.id][key], 4)}`,
      data: { model: m.id, key, x: current.x, y: current.models[m.id][key] },
    }));
}
