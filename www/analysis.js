// @ts-check
// Analysis page: "same load, different shapes" (every equilibrium of one flexure under a dead
// tip load, paper 002 Fig. 4) and load paths (tip pose against load for each model). The
// solver runs in analysis-worker.js; plots via plot.js. Non-dimensional: EI = L = 1.

import { linePlot } from './plot.js';
import { plotTools } from './plot-exports.js';
import { initPageTheme } from './theme.js';
import { MODELS as BASE_MODELS } from './models.js';
import { $, fixed } from './dom.js';

initPageTheme();

const DEG = 180 / Math.PI;
// Paper 002's flexure, for the load in SI units.
const PAPER = { L: 0.03, EI: 193e9 * 1.6e-13 };

// The models' label, colour, width and dash: models.js (the plots' short form).
const MODELS = Object.fromEntries(BASE_MODELS.map((m) => [m.id, {
  label: m.family, color: m.color, width: m.line.width, dash: m.line.dash || undefined, opacity: m.line.opacity,
}]));
const MODEL_ORDER = BASE_MODELS.map((m) => m.id);
const SHAPE_COLORS = [1, 2, 3, 4, 5, 6, 7, 8].map((i) => `var(--s${i})`);

const PRESETS = [
  { id: 'fx10', label: 'f<sub>x</sub> = −10 (3 shapes)', load: [-10, 0, 0] },
  { id: 'fx25', label: 'f<sub>x</sub> = −25 (5 shapes)', load: [-25, 0, 0] },
  { id: 'fy5m3', label: 'f<sub>y</sub> = 5, m = −3 (3 shapes)', load: [0, 5, -3] },
  { id: 'fig4a', label: 'Fig. 4 style: f<sub>y</sub> = 10, m = −2', load: [0, 10, -2] },
  { id: 'fig4b', label: 'Fig. 4 style: f<sub>y</sub> = 15, m = 1', load: [0, 15, 1] },
  { id: 'fig4c', label: 'Fig. 4 style: f<sub>y</sub> = 8, m = −4', load: [0, 8, -4] },
  { id: 'rect', label: 'rectangular elastica (f<sub>x</sub> = −3.44)', load: [-3.4375929, 0, 0] },
  { id: 'moment', label: 'pure moment m = 5', load: [0, 0, 5] },
];

const worker = new Worker(new URL('./analysis-worker.js', import.meta.url), { type: 'module' });
// the page's counters and timers (one object, no module-level lets)
/** @type {{ reqId: number, eqTimer: number, pathTimer: number, eqLoad: number[] | null }} */
const rt = { reqId: 0, eqTimer: 0, pathTimer: 0, eqLoad: null }; // eqLoad: the load of the newest equilibria request
const latest = { eq: 0, paths: 0 };
const plots = {};

// (no “−0.000”: a value that rounds to zero is shown unsigned)
const fmt = (/** @type {number} */ v, d = 3) => fixed(Math.abs(v) < 0.5 * 10 ** -d ? 0 : v, d);

function put(id, spec) {
  if (plots[id]) plots[id].update(spec);
  else {
    plots[id] = linePlot($(id), spec);
    plotTools($(id), `flexlab-${id.replace(/^plot-/, '')}`);
  }
}

const scenario = (fx, fy, m, model = 'exact', options) => ({
  model,
  ...(options ? { options } : {}),
  segments: [{ flexure: { length: 1, ei: 1 } }],
  loads: [{ segment: 0, at: [0, 0], force: [fx, fy], moment: m }],
});

// ------------------------------------------------------------------ same load, different shapes

function readLoad() {
  const vals = ['fx', 'fy', 'm', 'max-angle'].map((id) => {
    const inp = $(id);
    const v = Number(inp.value);
    const ok = inp.value.trim() !== '' && Number.isFinite(v) && (id !== 'max-angle' || (v > 0 && v <= 30));
    inp.setAttribute('aria-invalid', ok ? 'false' : 'true');
    return ok ? v : null;
  });
  return vals.includes(null) ? null : vals;
}

/** The load fields' problems in plain words. @returns {string[]} */
function loadProblems() {
  const names = { fx: 'fx', fy: 'fy', m: 'm', 'max-angle': 'The max angle' };
  const out = [];
  for (const id of ['fx', 'fy', 'm', 'max-angle']) {
    const inp = /** @type {HTMLInputElement} */ ($(id));
    if (inp.getAttribute('aria-invalid') !== 'true') continue;
    out.push(id === 'max-angle'
      ? `${names[id]} must be a number above 0 and at most 30 rad.`
      : `${names[id]} must be a finite number (got “${inp.value.trim() || 'nothing'}”).`);
  }
  return out;
}

function showAlpha(fx, fy, m) {
  $('alpha').textContent = fmt(Math.hypot(fx, fy), 3);
  const F = PAPER.EI / PAPER.L ** 2;
  const M = PAPER.EI / PAPER.L;
  $('si-load').textContent = `· on the 30 mm steel flexure of Bailey, Lusty & Keogh 2018 [002]: Fx = ${fmt(fx * F, 1)} N, Fy = ${fmt(fy * F, 1)} N, m = ${fmt(m * M, 3)} N·m`;
}

function requestEquilibria() {
  clearTimeout(rt.eqTimer);
  rt.eqTimer = setTimeout(sendEquilibria, 120);
}

function sendEquilibria() {
  const l = readLoad();
  for (const b of document.querySelectorAll('#presets button')) {
    const p = PRESETS.find((q) => q.id === /** @type {HTMLElement} */ (b).dataset.preset);
    b.setAttribute('aria-pressed', l && p.load.every((v, i) => Math.abs(v - l[i]) < 1e-9) ? 'true' : 'false');
  }
  if (!l) {
    // an older request's answer must not replace the message, and what is shown is of the
    // last valid load: marked stale until a valid one is solved
    latest.eq = ++rt.reqId;
    $('eq-busy').hidden = true;
    $('shapes-section').setAttribute('aria-busy', 'false');
    $('shapes-section').classList.add('stale');
    $('eq-error').hidden = false;
    $('eq-error').textContent = `${loadProblems().join(' ')} The shapes and the list below are still those of the last valid load.`;
    return;
  }
  $('shapes-section').classList.remove('stale');
  const [fx, fy, m, maxAngle] = l;
  showAlpha(fx, fy, m);
  const id = ++rt.reqId;
  latest.eq = id;
  $('shapes-section').setAttribute('aria-busy', 'true');
  $('eq-busy').hidden = false;
  rt.eqLoad = l;
  worker.postMessage({ id, channel: 'eq', type: 'equilibria', scenario: scenario(fx, fy, m), options: { max_angle: maxAngle }, load: l });
}

function dashFor(stable) { return stable ? false : '7 5'; }

// ------------------------------------------------------------------ linear theory (switchable)
// Small-deflection beam theory beside the exact shapes: w(s) = f_y s²(3 − s)/6 + m s²/2
// (EI = L = 1; f_x does nothing in linear theory), and the line y = f_y L³/3EI on the vertical
// load's tip-deflection plot, drawn up to y = 1.05 L (no inextensible tip goes further).
const linearOn = () => /** @type {HTMLInputElement} */ ($('linear')).checked;
const LINEAR_STYLE = { color: 'var(--fg)', dash: '2 3', width: 1.8, opacity: 0.9 };
/** @param {number} fy @param {number} m */
function linearShape(fy, m) {
  const x = Array.from({ length: 41 }, (_, i) => i / 40);
  return { id: 'linear-shape', label: 'linear theory', x, y: x.map((t) => (fy * t * t * (3 - t)) / 6 + (m * t * t) / 2), ...LINEAR_STYLE, annotation: true };
}
/** @param {number} vmax the largest α plotted */
function linearVy(vmax) {
  const a = Math.min(vmax, 3.15);
  return { id: 'linear-vy', label: 'linear: y = FL³/3EI', x: [0, a / 2, a], y: [0, a / 6, a / 3], ...LINEAR_STYLE };
}
const last = { eq: /** @type {any} */ (null), paths: /** @type {any} */ (null), meta: /** @type {any} */ (null) };

function showEquilibria(msg) {
  if (msg.id !== latest.eq) return;
  last.eq = msg;
  $('shapes-section').setAttribute('aria-busy', 'false');
  $('eq-busy').hidden = true;
  const err = $('eq-error');
  if (!msg.ok) {
    err.hidden = false;
    err.textContent = msg.message;
    return;
  }
  err.hidden = true;
  const res = msg.result;
  const eqs = [...res.equilibria].sort((a, b) => a.energy - b.energy);
  /** @type {any[]} */
  const series = eqs.map((e, i) => ({
    id: `eq-${i}-${e.stable ? 'stable' : 'unstable'}`,
    label: `#${i + 1} ${e.stable ? 'stable' : 'unstable'}`,
    x: e.shape.x,
    y: e.shape.y,
    color: SHAPE_COLORS[i % SHAPE_COLORS.length],
    width: e.stable ? 2.8 : 2,
    dash: dashFor(e.stable),
  }));
  // the load: an arrow at each tip along the force (0.3 L long, whatever its size)
  const [lfx, lfy, lm] = rt.eqLoad ?? [0, 0, 0];
  const Fn = Math.hypot(lfx, lfy);
  if (Fn > 0) {
    const ux = lfx / Fn, uy = lfy / Fn, A = 0.3, H = 0.07;
    const ax = [], ay = [];
    for (const e of eqs) {
      const x1 = e.tip.x + A * ux, y1 = e.tip.y + A * uy;
      ax.push(e.tip.x, x1, NaN, x1 - H * (ux + 0.5 * uy), x1, x1 - H * (ux - 0.5 * uy), NaN);
      ay.push(e.tip.y, y1, NaN, y1 - H * (uy - 0.5 * ux), y1, y1 - H * (uy + 0.5 * ux), NaN);
    }
    if (linearOn() && (lfy || lm)) series.push(linearShape(lfy, lm));
    series.push({ id: 'load-arrow', label: `load f = (${fmt(lfx, 2)}, ${fmt(lfy, 2)})${lm ? `, m = ${fmt(lm, 2)}` : ''}`, x: ax, y: ay, color: 'var(--c-force, var(--fg))', width: 2.2, dash: false, annotation: true });
  }
  put('eq-plot', {
    title: `Equilibrium shapes under f = (${fmt(lfx, 2)}, ${fmt(lfy, 2)}), m = ${fmt(lm, 2)} (arrows: the force at each tip)`,
    xLabel: 'x / L',
    yLabel: 'y / L',
    equal: true,
    maxHeight: 460,
    minHeight: 220,
    xDomain: [-1.1, 1.1],
    yDomain: [-1.1, 1.1],
    series,
    legend: false,
    emptyText: 'no equilibrium within the angle bound',
    points: [
      { x: 0, y: 0, shape: 'square', size: 4, color: 'var(--fg)', title: 'clamped base' },
      ...eqs.map((e, i) => ({ x: e.tip.x, y: e.tip.y, color: SHAPE_COLORS[i % SHAPE_COLORS.length], size: 3.5, label: `${i + 1}` })),
    ],
    ariaLabel: `${eqs.length} equilibrium shapes: ${eqs.filter((e) => e.stable).length} stable, ${eqs.filter((e) => !e.stable).length} unstable`,
  });
  const nS = eqs.filter((e) => e.stable).length;
  $('eq-summary').textContent = `(${eqs.length}: ${nS} stable, ${eqs.length - nS} unstable${res.complete ? '' : '; search incomplete'} · ${msg.ms.toFixed(0)} ms)`;
  $('eq-list').innerHTML = eqs.map((e, i) => {
    const c = SHAPE_COLORS[i % SHAPE_COLORS.length];
    const dash = e.stable ? '' : ' stroke-dasharray="6 4"';
    return `<li data-stable="${e.stable}"><svg viewBox="0 0 28 12" aria-hidden="true"><line x1="1" y1="6" x2="27" y2="6" style="stroke:${c};stroke-width:${e.stable ? 3 : 2}px"${dash}/></svg>`
      + `<span class="st ${e.stable ? 'good' : 'bad'}">#${i + 1} ${e.stable ? 'stable' : 'unstable'}</span>`
      + `<span>U = ${fmt(e.energy, 3)}</span><span>θ<sub>tip</sub> = ${fmt(e.tip.angle * DEG, 1)}°</span>`
      + `<span>tip (${fmt(e.tip.x, 3)}, ${fmt(e.tip.y, 3)})</span><span>max |θ| = ${fmt(e.max_angle * DEG, 1)}°</span>`
      + `<span>M<sub>base</sub> = ${fmt(e.base_moment, 3)}</span></li>`;
  }).join('') || '<li>No equilibrium with |θ(s)| within the bound: raise the max angle.</li>';
  if (res.message) {
    err.hidden = false;
    err.textContent = res.message;
  }
}

// ------------------------------------------------------------------ load paths

function modelOptions(key) {
  if (key === 'scm') return { modes: Math.round(Number($('scm-modes').value)) };
  if (key === 'fem') return { elements: Math.round(Number($('fem-elements').value)) };
  return undefined;
}

function selectedModels() {
  return MODEL_ORDER.filter((k) => /** @type {HTMLInputElement} */ (document.querySelector(`input[name="model"][value="${k}"]`)).checked);
}

function requestPaths() {
  clearTimeout(rt.pathTimer);
  rt.pathTimer = setTimeout(sendPaths, 200);
}

function num(id, lo, hi, integer = false) {
  const inp = $(id);
  const v = Number(inp.value);
  const ok = inp.value.trim() !== '' && Number.isFinite(v) && v >= lo && v <= hi && (!integer || Number.isInteger(v));
  inp.setAttribute('aria-invalid', ok ? 'false' : 'true');
  return ok ? v : null;
}

function sendPaths() {
  const vmax = num('vmax', 0.1, 100);
  const amax = num('amax', 0.1, 100);
  const steps = num('steps', 4, 400);
  const modes = num('scm-modes', 1, 12, true);
  const elements = num('fem-elements', 1, 256, true);
  const problems = [
    vmax == null && 'The vertical load range must be a number from 0.1 to 100.',
    amax == null && 'The axial load range must be a number from 0.1 to 100.',
    steps == null && 'Steps must be a number from 4 to 400.',
    modes == null && `SCM modes must be a whole number from 1 to 12 (got “${/** @type {HTMLInputElement} */ ($('scm-modes')).value.trim() || 'nothing'}”).`,
    elements == null && `FEM elements must be a whole number from 1 to 256 (got “${/** @type {HTMLInputElement} */ ($('fem-elements')).value.trim() || 'nothing'}”).`,
  ].filter(Boolean);
  if (problems.length) {
    // an older request's answer must not wipe the message; the plots are of the last valid inputs
    latest.paths = ++rt.reqId;
    $('paths-busy').hidden = true;
    $('paths-section').setAttribute('aria-busy', 'false');
    $('paths-section').classList.add('stale');
    $('paths-error').hidden = false;
    $('paths-error').textContent = `${problems.join(' ')} The plots are still those of the last valid inputs.`;
    return;
  }
  $('paths-section').classList.remove('stale');
  const models = selectedModels();
  const n = Math.round(steps);
  /** @type {object[]} */
  const jobs = [{ key: 'vgrid:exact', grid: { scenario: scenario(0, 1, 0), lambdas: Array.from({ length: n }, (_, i) => ((i + 1) * vmax) / n) } }];
  for (const k of models) {
    const opt = modelOptions(k);
    jobs.push({ key: `v:${k}`, scenario: scenario(0, 1, 0, k, opt), options: { max: vmax, steps: Math.round(steps) } });
    jobs.push({ key: `a:${k}`, scenario: scenario(-1, 0, 0, k, opt), options: { max: amax, steps: Math.round(steps) } });
  }
  const id = ++rt.reqId;
  latest.paths = id;
  $('paths-section').setAttribute('aria-busy', 'true');
  $('paths-busy').hidden = false;
  worker.postMessage({ id, channel: 'paths', type: 'loadPaths', jobs, meta: { vmax, amax, models } });
  pendingMeta.set(id, { vmax, amax, models });
  // the last request sent and the last answered (an older one included): states a test can await
  document.body.dataset.pathsSent = String(id);
}
const pendingMeta = new Map();

/** Split a branch into runs of equal stability (sharing the switch point), as series. */
function branchSeries(points, fy, base) {
  const out = [];
  let run = [];
  let st = null;
  for (const p of points) {
    if (st !== null && p.stable !== st) {
      run.push(p);
      out.push({ stable: st, pts: run });
      run = [p];
    } else run.push(p);
    st = p.stable;
  }
  if (run.length) out.push({ stable: st, pts: run });
  return out.map((r, i) => ({
    ...base,
    id: `${base.id}-${i}-${r.stable ? 'stable' : 'unstable'}`,
    x: r.pts.map((p) => p.lambda),
    y: r.pts.map(fy),
    dash: r.stable ? base.dash ?? false : '5 4',
    opacity: r.stable ? base.opacity : 0.9,
    legend: false,
  }));
}

/** Linear interpolation of y(λ) on a branch sorted by λ. */
function interp(xs, ys, x) {
  if (x < xs[0] || x > xs[xs.length - 1]) return NaN;
  let lo = 0;
  let hi = xs.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= x) lo = mid; else hi = mid;
  }
  const t = xs[hi] === xs[lo] ? 0 : (x - xs[lo]) / (xs[hi] - xs[lo]);
  return ys[lo] + t * (ys[hi] - ys[lo]);
}

function showPaths(msg, meta = pendingMeta.get(msg.id)) {
  if (msg.id !== latest.paths || !meta) return;
  pendingMeta.clear();
  Object.assign(last, { paths: msg, meta });
  $('paths-section').setAttribute('aria-busy', 'false');
  $('paths-busy').hidden = true;
  const err = $('paths-error');
  if (!msg.ok) { err.hidden = false; err.textContent = msg.message; return; }
  const R = msg.result;
  const failed = Object.entries(R).filter(([, v]) => !v.ok).map(([k, v]) => `${k}: ${v.message}`);
  err.hidden = !failed.length;
  err.textContent = failed.join(' · ');
  const models = meta.models.filter((k) => R[`v:${k}`]?.ok);

  // (1) vertical load.
  const legendSeries = models.map((k) => ({ id: `legend-${k}`, label: MODELS[k].label, x: [], y: [], color: MODELS[k].color, width: MODELS[k].width, dash: MODELS[k].dash, opacity: MODELS[k].opacity }));
  const vSeries = (f) => [
    ...legendSeries,
    ...models.flatMap((k) => R[`v:${k}`].path.branches.flatMap((b, j) => branchSeries(b.points, f, { id: `v-${k}-${j}`, color: MODELS[k].color, width: MODELS[k].width, dash: MODELS[k].dash, opacity: MODELS[k].opacity }))),
  ];
  const common = { xLabel: 'α = f_y L²/EI', xDomain: [0, meta.vmax], minHeight: 220, aspect: 0.6 };
  put('plot-vy', { ...common, title: 'Tip deflection y/L', yLabel: 'y / L', series: [...vSeries((p) => p.y), ...(linearOn() ? [linearVy(meta.vmax)] : [])] });
  put('plot-vx', { ...common, title: 'Tip shortening 1 − x/L', yLabel: '1 − x / L', series: vSeries((p) => 1 - p.x) });
  put('plot-vangle', { ...common, title: 'Tip angle', yLabel: 'θ_{tip} (°)', series: vSeries((p) => p.angle * DEG) });

  // Error against exact, from exact solves at the natural-continuation load steps (the
  // arclength points of the exact path sit elsewhere; interpolating them would add its own error).
  const ex = R['vgrid:exact']?.ok ? R['vgrid:exact'].points : null;
  if (ex) {
    const xs = ex.map((p) => p.lambda);
    const exx = ex.map((p) => p.x);
    const exy = ex.map((p) => p.y);
    const near = (l) => {
      const i = xs.findIndex((x) => Math.abs(x - l) < 1e-9 * Math.max(1, l));
      return i >= 0 ? [exx[i], exy[i]] : [interp(xs, exx, l), interp(xs, exy, l)];
    };
    const errSeries = models.filter((k) => k !== 'exact').map((k) => {
      const pts = R[`v:${k}`].path.branches[0].points.filter((p) => p.lambda > 0);
      return {
        id: `verr-${k}`,
        label: MODELS[k].label,
        x: pts.map((p) => p.lambda),
        y: pts.map((p) => { const e = near(p.lambda); return Math.hypot(p.x - e[0], p.y - e[1]); }),
        color: MODELS[k].color,
        width: MODELS[k].width,
        dash: MODELS[k].dash,
      };
    });
    put('plot-verr', { ...common, title: 'Tip position error against exact', yLabel: '|Δp| / L', yScale: 'log', series: errSeries, emptyText: 'tick another model' });
  }

  // (2) axial compression.
  const ax = R['a:exact']?.ok ? R['a:exact'].path : null;
  const aSeries = (f) => {
    const s = [...legendSeries];
    if (ax) {
      ax.branches.forEach((b, j) => s.push(...branchSeries(b.points, f, { id: `a-exact-${b.kind}-${j}`, color: MODELS.exact.color, width: MODELS.exact.width * (b.kind === 'primary' ? 1 : 0.8), opacity: MODELS.exact.opacity })));
    }
    for (const k of models.filter((q) => q !== 'exact')) {
      const p = R[`a:${k}`];
      if (!p?.ok) continue;
      p.path.branches.forEach((b, j) => s.push(...branchSeries(b.points, f, { id: `a-${k}-${j}`, color: MODELS[k].color, width: MODELS[k].width, dash: MODELS[k].dash, opacity: MODELS[k].opacity })));
    }
    return s;
  };
  const bifs = ax ? ax.bifurcations : [];
  const bifLabel = (l) => {
    const n = Math.round(Math.sqrt((4 * l) / (Math.PI * Math.PI)));
    const tag = n === 1 ? 'π²/4' : `${n * n}π²/4`;
    return Math.abs(l - (n * n * Math.PI * Math.PI) / 4) < 1e-3 ? `λ = ${tag} = ${l.toFixed(3)}` : `λ = ${l.toFixed(3)}`;
  };
  const bifPoints = (f) => bifs.map((b) => ({
    x: b.lambda, y: f(b), shape: 'diamond', size: 5.5, color: 'var(--fg)', className: 'bifurcation',
    label: bifLabel(b.lambda), title: `bifurcation at λ = ${b.lambda.toFixed(4)}`, data: { lambda: b.lambda.toFixed(6) },
  }));
  const foldPoints = (f) => (ax?.folds ?? []).map((b) => ({
    x: b.lambda, y: f(b), shape: 'triangle', size: 5, color: 'var(--bad)', className: 'fold', label: `fold λ = ${b.lambda.toFixed(3)}`, data: { lambda: b.lambda.toFixed(6) },
  }));
  const axCommon = { xLabel: 'λ = −f_x L²/EI', xDomain: [0, meta.amax], minHeight: 240, aspect: 0.62 };
  put('plot-axial', {
    ...axCommon,
    title: 'Tip angle under axial compression',
    yLabel: 'θ_{tip} (°)',
    series: aSeries((p) => p.angle * DEG),
    points: [...bifPoints((p) => p.angle * DEG), ...foldPoints((p) => p.angle * DEG)],
  });
  put('plot-axial-x', {
    ...axCommon,
    title: 'Tip x/L under axial compression',
    yLabel: 'x / L',
    series: aSeries((p) => p.x),
    points: [...bifPoints((p) => p.x), ...foldPoints((p) => p.x)],
  });
  const times = Object.entries(R).filter(([k]) => !k.startsWith('vgrid')).map(([k, v]) => `${k.replace('v:', 'vertical ').replace('a:', 'axial ')} ${v.ms.toFixed(0)} ms`);
  $('paths-timing').textContent = `Solid: stable; dashed (thin): unstable. ◆ bifurcation of the exact model. Computed in ${msg.ms.toFixed(0)} ms (${times.join(', ')}). Exact: ${ax?.method ?? '?'} continuation.`;
}

// ------------------------------------------------------------------ start

worker.onmessage = (ev) => {
  const msg = ev.data;
  if (msg.type === 'ready') { document.documentElement.dataset.flexlab = msg.version; return; }
  if (msg.type === 'error') {
    for (const id of ['eq-error', 'paths-error']) { $(id).hidden = false; $(id).textContent = msg.message; }
    return;
  }
  if (msg.channel === 'eq') showEquilibria(msg);
  else if (msg.channel === 'paths') {
    showPaths(msg);
    document.body.dataset.pathsAnswered = String(msg.id);
  }
  if ($('eq-busy').hidden && $('paths-busy').hidden) document.body.dataset.ready = 'true';
};
worker.onerror = (e) => {
  for (const id of ['eq-error', 'paths-error']) { $(id).hidden = false; $(id).textContent = `Worker error: ${e.message ?? e}`; }
};

const presets = $('presets');
for (const p of PRESETS) {
  const b = document.createElement('button');
  b.type = 'button';
  b.dataset.preset = p.id;
  b.dataset.testid = `preset-${p.id}`;
  b.innerHTML = p.label;
  b.setAttribute('aria-pressed', 'false');
  b.addEventListener('click', () => {
    [$('fx').value, $('fy').value, $('m').value] = p.load.map(String);
    sendEquilibria();
  });
  presets.appendChild(b);
}
for (const id of ['fx', 'fy', 'm', 'max-angle']) $(id).addEventListener('input', requestEquilibria);
for (const inp of document.querySelectorAll('#paths-form input:not(#linear)')) inp.addEventListener('input', requestPaths);
$('linear').addEventListener('change', () => {
  if (last.eq) showEquilibria(last.eq);
  if (last.paths) showPaths(last.paths, last.meta);
});
sendEquilibria();
sendPaths();
