// @ts-check
// The linkage curve (Fig. 7) and the result plots and table of the runs.
import { $ } from '../dom.js';
import { linkageCurve } from '../pkg/flexlab.js';
import { linePlot } from '../plot.js';
import { plotTools } from '../plot-exports.js';
import { draw } from './render.js';
import { setOverlay } from './runs.js';
import { FF, MM, fmtLen, plots, state } from './state.js';

// ------------------------------------------------------------------ linkage (Fig. 7)

/** The single flexure driven through its linkage: θf and FA against l0 (paper 002 Fig. 7). */
export function drawLinkage() {
  let curve;
  try {
    curve = linkageCurve(null, { from: 0.0566, to: 0.1666, steps: 44 });
  } catch (e) {
    $('plot-link-angle').textContent = `Linkage curve failed: ${e.message}`;
    return;
  }
  const l0 = curve.map((c) => c.extension * MM);
  linePlot($('plot-link-angle'), {
    title: 'Tip angle θf against rod extension l0 (Fig. 7a)', xLabel: 'l0 (mm)', yLabel: 'θf (deg)',
    series: [{ id: 'theta', label: 'flexure model', x: l0, y: curve.map((c) => (c.tip_angle * 180) / Math.PI), color: '#1f6feb', width: 2.2 }],
  });
  linePlot($('plot-link-force'), {
    title: 'Actuator force FA against rod extension l0 (Fig. 7b)', xLabel: 'l0 (mm)', yLabel: 'FA (N)',
    series: [{ id: 'force', label: 'flexure model', x: l0, y: curve.map((c) => c.force), color: '#d1242f', width: 2.2 }],
  });
  plotTools($('plot-link-angle'), 'flexlab-rig-link-angle');
  plotTools($('plot-link-force'), 'flexlab-rig-link-force');
}

// ------------------------------------------------------------------ result plots

export function tableRow(key, r) {
  const res = r.result;
  const cell = (m, col) => `<td data-col="${col}" data-m="${m}">${fmtLen(m)}</td>`;
  return `<tr data-ff="${key}"><th scope="row"><span class="swatch" style="background:${FF[key].color}"></span>${FF[key].short}</th>`
    + `${cell(res.max_error[0], 'max-dx')}${cell(res.max_error[1], 'max-dy')}${cell(Math.hypot(res.rms_error[0], res.rms_error[1]), 'rms')}`
    + `<td class="col-time">${(r.ms / 1000).toFixed(2)} s</td></tr>`;
}

export function showResults() {
  const keys = state.order.filter((k) => state.results[k]);
  if (!keys.length) return;
  $('traj-results').hidden = false;
  document.querySelector('#err-table tbody').innerHTML = keys.map((k) => tableRow(k, state.results[k])).join('');

  // Play selector.
  const sel = $('play-run');
  const prev = sel.value;
  sel.innerHTML = keys.map((k) => `<option value="${k}">${FF[k].label}</option>`).join('');
  if (keys.includes(prev)) sel.value = prev;
  const first = state.results[keys[0]].result;
  const ts = $('time');
  ts.max = String(first.t.length - 1);
  if (Number(ts.value) > first.t.length - 1) ts.value = '0';
  drawPlots();
  setOverlay(sel.value, null);
  draw();
}

export function plotSpec(keys, pick, { title, yLabel, log = false }) {
  return {
    title,
    xLabel: 't (s)',
    yLabel,
    yScale: log ? 'log' : 'linear',
    series: keys.map((k) => {
      const res = state.results[k].result;
      return { id: k, label: FF[k].label, x: res.t, y: pick(res).map((v) => (log ? Math.abs(v) : v)), color: FF[k].color, width: k === 'hinge' ? 2 : 2.2, dash: k === 'flexure_dynamic' ? '6 4' : false };
    }),
  };
}

export function drawPlots() {
  const keys = state.order.filter((k) => state.results[k]);
  const log = $('log-err').checked;
  const put = (id, spec) => {
    if (plots[id]) plots[id].update(spec);
    else {
      plots[id] = linePlot($(id), spec);
      plotTools($(id), `flexlab-rig-${id.replace(/^plot-/, '')}`);
    }
  };
  put('plot-dx', plotSpec(keys, (r) => r.error.map((e) => e[0] * MM), { title: 'Δx(t): end-point error in x', yLabel: log ? '|Δx| (mm)' : 'Δx (mm)', log }));
  put('plot-dy', plotSpec(keys, (r) => r.error.map((e) => e[1] * MM), { title: 'Δy(t): end-point error in y', yLabel: log ? '|Δy| (mm)' : 'Δy (mm)', log }));

  const first = state.results[keys[0]].result;
  const circle = state.trajKind === 'circle';
  put('plot-path', {
    title: 'End-point path: demanded and achieved',
    xLabel: 'x (mm)',
    yLabel: 'y (mm)',
    equal: circle,
    maxHeight: 380,
    series: [
      { id: 'demand', label: 'demand', x: first.demand.map((q) => q[0] * MM), y: first.demand.map((q) => q[1] * MM), color: 'var(--c-demand)', dash: '5 4', width: 1.4 },
      ...keys.map((k) => {
        const res = state.results[k].result;
        return { id: k, label: FF[k].label, x: res.end.map((q) => q[0] * MM), y: res.end.map((q) => q[1] * MM), color: FF[k].color, width: 2, dash: k === 'flexure_dynamic' ? '6 4' : false };
      }),
    ],
  });
  put('plot-l01', plotSpec(keys, (r) => r.rods.map((q) => q[0] * MM), { title: 'Rod extension l01(t) (feedforward)', yLabel: 'l01 (mm)' }));
  put('plot-l02', plotSpec(keys, (r) => r.rods.map((q) => q[1] * MM), { title: 'Rod extension l02(t) (feedforward)', yLabel: 'l02 (mm)' }));
  put('plot-forces', {
    title: 'Actuator forces FA1 (solid), FA2 (dashed)',
    xLabel: 't (s)',
    yLabel: 'F (N)',
    series: keys.flatMap((k) => {
      const res = state.results[k].result;
      return [
        { id: `${k}-1`, label: `${FF[k].short}: FA1`, x: res.t, y: res.forces.map((f) => f[0]), color: FF[k].color, width: 2 },
        { id: `${k}-2`, label: `${FF[k].short}: FA2`, x: res.t, y: res.forces.map((f) => f[1]), color: FF[k].color, width: 1.6, dash: true },
      ];
    }),
  });
  updateCursors();
}

export function updateCursors() {
  const i = state.overlay?.i;
  for (const id of ['plot-dx', 'plot-dy', 'plot-l01', 'plot-l02', 'plot-forces']) {
    const p = plots[id];
    if (!p) continue;
    const svg = p.element.querySelector('svg');
    let c = svg.querySelector('.t-cursor');
    if (i == null) { c?.remove(); continue; }
    const key = state.overlay.key;
    const t = state.results[key]?.result.t[i];
    if (t == null || !p.scale) continue;
    if (!c) {
      c = document.createElementNS('http://www.w3.org/2000/svg', 'line');
      c.setAttribute('class', 't-cursor');
      c.style.stroke = 'var(--muted)';
      c.style.strokeWidth = '1px';
      svg.appendChild(c);
    }
    const X = p.scale.sx(t);
    c.setAttribute('x1', X);
    c.setAttribute('x2', X);
    c.setAttribute('y1', p.scale.top);
    c.setAttribute('y2', p.scale.top + p.scale.ph);
  }
}

