// @ts-check
// Along one flexure: curvature, bending moment and stress against the arc length s from its
// base, every shown model overlaid in its colour and line style (www/models.js); the flexure
// chosen with a select when the mechanism has more than one. The same arrays go to the CSV
// export (profileSections). Presentation only: the numbers are the solver's `profile`.
import { $, setProp } from '../dom.js';
import { MODELS } from '../models.js';
import { linePlot } from '../plot.js';
import { plotTools } from '../plot-exports.js';
import { toDisplay } from '../units.js';
import { visibleNow } from './panel.js';
import { PLOTS_DRAG_INTERVAL_MS, interacting, state, ui } from './state.js';

/** @type {Record<string, any>} */
const plots = {};
const sched = { raf: 0, timer: 0, last: -1e9 };

/** The flexures of a result, in order (their profiles). @param {any} nd */
export const flexuresOf = (nd) => (nd?.segments ?? []).filter((s) => s.kind === 'flexure');

/** The shown models' profiles of flexure k, in display units. @param {number} k */
export function profileData(k) {
  const sys = state.sys;
  const out = [];
  for (const m of MODELS) {
    const e = state.models[m.id];
    if (!ui().visible[m.id] || !e?.nd) continue;
    const p = flexuresOf(e.nd)[k]?.profile;
    if (!p) continue;
    out.push({
      m,
      stale: !!e.stale,
      s: p.s.map((v) => toDisplay(sys, 'length', v)),
      curvature: p.curvature.map((v) => toDisplay(sys, 'curvature', v)),
      moment: p.moment.map((v) => toDisplay(sys, 'moment', v)),
      stress: p.stress ? p.stress.map((v) => toDisplay(sys, 'stress', v)) : null,
    });
  }
  return out;
}

/** Redraw the three plots (once per frame at most; a few times per second while dragging). */
export function renderProfile() {
  if (sched.raf) return;
  if (interacting()) {
    if (!visibleNow('results')) return;
    if (sched.timer) return;
    const wait = sched.last + PLOTS_DRAG_INTERVAL_MS - performance.now();
    if (wait > 0) {
      sched.timer = setTimeout(() => {
        sched.timer = 0;
        renderProfile();
      }, wait);
      return;
    }
  }
  sched.raf = requestAnimationFrame(() => {
    sched.raf = 0;
    sched.last = performance.now();
    draw();
  });
}

/** The flexure shown: the one chosen, or the last there is (the choice is kept for a link). @param {number} n */
const shownFlexure = (n) => Math.max(0, Math.min(ui().profileFlexure, n - 1));

function renderSelect(n) {
  const sel = /** @type {HTMLSelectElement} */ ($('profile-flexure'));
  const html = Array.from({ length: n }, (_, i) => `<option value="${i}">flexure ${i + 1}${i === 0 ? ' (at the base)' : ''}</option>`).join('');
  if (sel.dataset.html !== html) {
    sel.innerHTML = html;
    sel.dataset.html = html;
  }
  setProp(sel, 'value', String(shownFlexure(n)));
  setProp($('profile-flexure-field'), 'hidden', n <= 1);
}

function draw() {
  const sys = state.sys;
  const mm = state.shownMech;
  const n = mm ? mm.segments.filter((s) => s.flexure).length : 0;
  renderSelect(n);
  const k = shownFlexure(n);
  const data = profileData(k);
  const lu = sys.length.unit;
  const series = (key) =>
    data.filter((d) => d[key]).map((d) => ({
      id: `${d.m.id}-${key}`,
      label: d.m.short,
      x: d.s,
      y: d[key],
      color: d.m.color,
      dash: d.m.line.dash || null,
      width: d.m.line.width,
      opacity: d.stale ? 0.4 : d.m.line.opacity,
      legend: false,
    }));
  const L = mm ? toDisplay(sys, 'length', mm.segments.filter((s) => s.flexure)[k]?.flexure.length ?? 1) : 1;
  const common = { xLabel: `s [${lu}]`, xDomain: [0, L], legend: false, aspect: 0.72, minHeight: 180, maxHeight: 280 };
  const st = ui().stiffness;
  /** @type {any[]} */
  const stressSeries = series('stress');
  if (stressSeries.length && st.from === 'section' && st.yield != null) {
    const y = toDisplay(sys, 'stress', st.yield);
    stressSeries.push({ id: 'yield', label: 'σy', x: [0, L], y: [y, y], color: 'var(--bad, #c00)', dash: '6 4', width: 1.5, opacity: 1, legend: false, annotation: true });
  }
  const which = n > 1 ? `flexure ${k + 1}` : 'the flexure';
  const specs = {
    curvature: { ...common, title: 'Curvature κ', yLabel: `κ [${sys.curvature.unit}]`, series: series('curvature'), testId: 'plot-curvature',
      ariaLabel: `Curvature along ${which} against the arc length, one curve per model`, emptyText: 'no result' },
    moment: { ...common, title: 'Bending moment M = EI κ', yLabel: `M [${sys.moment.unit}]`, series: series('moment'), testId: 'plot-moment',
      ariaLabel: `Bending moment along ${which} against the arc length, one curve per model`, emptyText: 'no result' },
    stress: { ...common, title: 'Bending stress |σ| = |M| c/I', yLabel: `|σ| [${sys.stress.unit}]`, series: stressSeries, testId: 'plot-stress',
      yDomain: stressSeries.length ? [0, Math.max(...stressSeries.flatMap((s) => s.y).filter(Number.isFinite)) * 1.08 || 1] : undefined,
      ariaLabel: `Outer-fibre bending stress along ${which} against the arc length, one curve per model${st.yield != null ? '; the dashed line is the yield stress' : ''}`,
      emptyText: st.from === 'section' ? 'no result' : 'EI only: no stress' },
  };
  for (const [key, spec] of Object.entries(specs)) {
    if (!plots[key]) {
      plots[key] = linePlot($(`profile-${key}`), spec);
      plotTools($(`profile-${key}`), `flexlab-${key}`);
    }
    else plots[key].update(spec);
  }
}

/** The profiles for the CSV export: one section per flexure, four columns per model. */
export function profileSections() {
  const sys = state.sys;
  const mm = state.shownMech;
  const n = mm ? mm.segments.filter((s) => s.flexure).length : 0;
  const out = [];
  for (let k = 0; k < n; k++) {
    const data = profileData(k);
    if (!data.length) continue;
    const header = data.flatMap((d) => [`s_${d.m.id} [${sys.length.unit}]`, `curvature_${d.m.id} [${sys.curvature.unit}]`, `moment_${d.m.id} [${sys.moment.unit}]`, `stress_${d.m.id} [${sys.stress.unit}]`]);
    const rows = [];
    const len = Math.max(...data.map((d) => d.s.length));
    for (let i = 0; i < len; i++) rows.push(data.flatMap((d) => [d.s[i] ?? '', d.curvature[i] ?? '', d.moment[i] ?? '', d.stress ? d.stress[i] ?? '' : '']));
    out.push({ title: `Profile along flexure ${k + 1} (arc length s from its base; curvature, moment EI*kappa, outer-fibre stress |M|c/I; empty = not given)`, header, rows });
  }
  return out;
}

export function wireProfile() {
  $('profile-flexure').addEventListener('change', (ev) => {
    ui().profileFlexure = Number(/** @type {HTMLSelectElement} */ (ev.target).value) || 0;
    renderProfile();
  });
}
