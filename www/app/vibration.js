// @ts-check
// The vibration panel: the lowest natural frequencies of every shown discretised model about
// the equilibrium on screen (the package's `modes`, with each flexure's own mass ρ w t), the
// first frequency against the load factor λ of the load sweep (computed in the sweep worker,
// beside the sweep's solves), and a chosen mode animated about the equilibrium. The exact
// elastica treats flexures as massless: it has no frequencies here.
import { $, setProp, setText } from '../dom.js';
import { MODELS } from '../models.js';
import { linePlot } from '../plot.js';
import { plotTools } from '../plot-exports.js';
import { presetById } from '../presets.js';
import { mechToSolver } from '../units.js';
import { applyPreset } from './controls.js';
import { initWorker, wasmModule } from '../wasm.js';
import { renderPanel } from './panel.js';
import { setSelectedLoad } from './pads.js';
import { requestSolve, syncLoadInputs } from './inputs.js';
import { plotCurves, requestSweep } from './plots.js';
import { interacting, rt, state, ui } from './state.js';

/** The models with a mass matrix (the exact elastica's flexures are massless). */
export const MODAL = ['scm', 'cc', 'prb', 'prb3r', 'fem'];
export const MODE_COUNT = 3;
const NS = 'http://www.w3.org/2000/svg';

/** Is the panel open (the frequencies are computed only then)? */
export const vibrationOn = () => !!ui().vibration;

let plot = null;
const anim = { raf: 0, model: '', mode: 0, t0: 0, path: /** @type {SVGPathElement | null} */ (null), paths: /** @type {SVGPathElement[]} */ ([]) };

/**
 * What a frequency is shown as: Hz in SI; non-dimensional ω √(μL⁴/EI) otherwise (μ = ρ w t,
 * EI = E w t³/12 of the page's section, L = 1), so that an unloaded cantilever reads β₁² = 3.516.
 */
export function freqUnit() {
  if (state.sys.id !== 'nondim') return { label: 'f [Hz]', head: 'Hz', k: 1 };
  const st = ui().stiffness;
  const mu = (st.density ?? NaN) * st.width * st.thickness;
  const ei = (st.E * st.width * st.thickness ** 3) / 12;
  return { label: 'ω √(μL⁴/EI)', head: 'ω√(μL⁴/EI)', k: 2 * Math.PI * Math.sqrt(mu / ei) };
}

// ---------------------------------------------------------------- the modes worker

const work = { worker: /** @type {Worker | null} */ (null), seq: 0, pendingKey: '', key: '', results: /** @type {Record<string, any>} */ ({}), error: '' };

function startWorker() {
  try {
    const w = new Worker(new URL('../modes-worker.js', import.meta.url), { type: 'module' });
    w.addEventListener('message', (ev) => {
      const d = ev.data;
      if (d?.type === 'error') work.error = `the vibration worker could not start: ${d.message}`;
      if (d?.type !== 'modes' || d.seq !== work.seq) return;
      // (only the latest request is answered: its key is the one pending)
      const key = work.pendingKey;
      work.pendingKey = '';
      setBusy(false);
      if (d.cancelled) return;
      work.key = key;
      work.results = d.results;
      renderVibration();
    });
    w.addEventListener('error', (ev) => {
      ev.preventDefault?.();
      work.error = 'the vibration worker failed';
      work.pendingKey = '';
      setBusy(false);
      renderVibration();
    });
    wasmModule().then((m) => initWorker(w, m));
    work.worker = w;
  } catch (e) {
    work.error = `no worker for the vibration panel: ${e?.message ?? e}`;
  }
}

function setBusy(on) {
  const sec = $('vibration');
  const v = on ? 'true' : 'false';
  if (sec.getAttribute('aria-busy') !== v) sec.setAttribute('aria-busy', v);
  setText($('vib-status'), on ? 'computing the natural frequencies…' : '');
}

/** The jobs for the state on screen and their key (the equilibria and the section). */
function currentJobs() {
  const mm = state.shownMech;
  if (!mm) return { key: '', jobs: [] };
  const jobs = [];
  for (const id of MODAL) {
    const e = state.models[id];
    if (!ui().visible[id] || !e?.raw || e.stale) continue;
    const m = MODELS.find((x) => x.id === id);
    jobs.push({ id, scenario: mechToSolver(state.sys, mm, id, m?.options, [], ui().stiffness), previous: { model: e.raw.model, state: e.raw.state } });
  }
  return { key: JSON.stringify(jobs.map((j) => [j.id, j.scenario, Array.from(j.previous.state?.q ?? [])])), jobs };
}

/** Ask the worker for the modes of the state on screen (unless it has them, or is at it). */
function requestModes() {
  const { key, jobs } = currentJobs();
  if (!key || key === work.key || key === work.pendingKey) return;
  if (!work.worker) startWorker();
  if (!work.worker) return;
  work.pendingKey = key;
  work.seq++;
  work.worker.postMessage({ type: 'modes', seq: work.seq, count: MODE_COUNT, jobs });
  setBusy(true);
}

/** The modes about the state on screen of one model (null while they are computed). @param {string} id */
export function currentModes(id) {
  if (work.key !== currentJobs().key) return null;
  return work.results[id] ?? null;
}

/** Nothing asked of the modes worker is outstanding (for the tests). */
export const vibrationIdle = () => !vibrationOn() || !work.pendingKey;

/** The panel (after a full panel render: not during a drag). */
export function renderVibration() {
  const det = /** @type {HTMLDetailsElement} */ ($('vib-details'));
  if (det.open !== vibrationOn()) det.open = vibrationOn();
  if (!vibrationOn() || interacting()) return;
  requestModes();
  const fu = freqUnit();
  // the columns say what they hold: f₁ … in Hz, or the non-dimensional ω₁√(μL⁴/EI) …
  const nondim = state.sys.id === 'nondim';
  setText($('vib-unit'), nondim ? '√(μL⁴/EI)' : fu.head);
  const sym = nondim ? 'ω' : 'f';
  document.querySelectorAll('#vib-table thead .sym').forEach((el) => setText(el, sym));
  const body = $('vib-body');
  const msgs = new Set();
  for (const id of MODAL) {
    const m = MODELS.find((x) => x.id === id);
    let row = document.getElementById(`vib-row-${id}`);
    if (!row) {
      row = document.createElement('tr');
      row.id = `vib-row-${id}`;
      row.dataset.testid = `vib-row-${id}`;
      row.innerHTML = `<th scope="row"><span class="swatch m-${id}" aria-hidden="true"></span><span class="nm"></span></th>` +
        Array.from({ length: MODE_COUNT }, (_, i) => `<td data-col="f${i + 1}"></td>`).join('');
      body.append(row);
    }
    setText(row.querySelector('.nm'), m.short);
    const shown = ui().visible[id] && state.models[id]?.nd;
    setProp(row, 'hidden', !shown);
    if (!shown) continue;
    const cm = currentModes(id);
    [...row.querySelectorAll('td')].forEach((td, i) => {
      const f = cm?.freqs?.[i];
      setText(td, Number.isFinite(f) ? sig4(f * fu.k) : cm ? '—' : '…');
      td.dataset.value = Number.isFinite(f) ? String(f) : '';
    });
    if (cm?.error) msgs.add(cm.error.replace(/^segments\[\d+\]\.flexure\.[\w.]+: /, ''));
    else if (cm?.message && !cm.freqs.length) msgs.add(cm.message);
  }
  const noMass = ui().stiffness.from !== 'section' || ui().stiffness.density == null;
  const text = noMass
    ? 'No flexure mass: choose “section + material” under Section & material, with a density ρ.'
    : [work.error, ...msgs].filter(Boolean).join(' · ');
  setText($('vib-message'), text);
  setProp($('vib-message'), 'hidden', !text);
  renderModeControls();
  renderVibrationPlot();
}

const sig4 = (v) => (Math.abs(v) >= 1e4 || (v !== 0 && Math.abs(v) < 1e-3) ? v.toExponential(3).replace('e+', 'e') : v.toPrecision(4));

function renderModeControls() {
  const sel = /** @type {HTMLSelectElement} */ ($('vib-model'));
  const ids = MODAL.filter((id) => ui().visible[id] && currentModes(id)?.freqs?.length);
  const html = ids.map((id) => `<option value="${id}">${MODELS.find((m) => m.id === id)?.short}</option>`).join('');
  if (sel.dataset.html !== html) {
    const keep = sel.value;
    sel.innerHTML = html;
    sel.dataset.html = html;
    if (ids.includes(keep)) sel.value = keep;
  }
  const n = currentModes(sel.value)?.freqs?.length ?? 0;
  const ms = /** @type {HTMLSelectElement} */ ($('vib-mode'));
  [...ms.options].forEach((o, i) => setProp(o, 'disabled', i >= n));
  setProp($('vib-animate'), 'disabled', !ids.length);
}

/** The first frequency against λ (the load sweep's points), one curve per model. */
export function renderVibrationPlot() {
  if (!vibrationOn()) return;
  const cv = plotCurves({ withCurves: false });
  const data = cv?.data;
  const fu = freqUnit();
  const series = [];
  const points = [];
  for (const id of MODAL) {
    const m = MODELS.find((x) => x.id === id);
    const pts = data?.models?.[id];
    if (!ui().visible[id] || !pts) continue;
    const y = pts.map((p) => (p?.ok && Number.isFinite(p.freqs?.[0]) ? p.freqs[0] * fu.k : NaN));
    if (!y.some(Number.isFinite)) continue;
    series.push({ id: `${id}-f1`, label: m.short, x: data.lambdas, y, color: m.color, dash: m.line.dash || null, width: m.line.width, opacity: m.line.opacity, legend: false });
    const i0 = data.lambdas.indexOf(1);
    if (Number.isFinite(y[i0])) points.push({ x: 1, y: y[i0], color: m.color, shape: 'diamond', size: 4, title: `${m.short}, now: ${sig4(y[i0])}`, data: { model: id } });
  }
  // a straight flexure under an axial compressive tip force: Euler's buckling load π²EI/4L²
  const lc = eulerLambda();
  if (lc != null && series.length) {
    const top = Math.max(...series.flatMap((s) => s.y).filter(Number.isFinite)) * 1.08;
    series.push({ id: 'euler', label: 'P_cr', x: [lc, lc], y: [0, top], color: 'var(--muted, #777)', dash: '4 4', width: 1.2, opacity: 1, legend: false, annotation: true });
    points.push({ x: lc, y: top * 0.93, color: 'var(--muted, #777)', shape: 'triangle', size: 0.01, label: `P_cr: λ = ${lc.toFixed(3)}`, className: 'euler-mark', data: { lambda: lc } });
  }
  const spec = {
    title: 'First natural frequency against the load',
    xLabel: 'load factor λ (the loads on screen × λ)',
    yLabel: fu.label,
    series,
    points,
    legend: false,
    aspect: 0.5,
    minHeight: 200,
    maxHeight: 300,
    xDomain: [0, Math.max(1, ...(data?.lambdas ?? [1]))],
    yDomain: series.length ? [0, Math.max(...series.flatMap((s) => s.y).filter(Number.isFinite)) * 1.08 || 1] : undefined,
    testId: 'plot-f1',
    ariaLabel: 'The first natural frequency of each discretised model against the load factor λ of the load sweep',
    emptyText: !cv ? 'no picture yet' : !data ? 'no load to sweep (try the compressed cantilever)' : 'no frequencies (no flexure mass?)',
  };
  if (!plot) {
    plot = linePlot($('vib-plot'), spec);
    plotTools($('vib-plot'), 'flexlab-frequency');
  }
  else plot.update(spec);
}

/**
 * The load factor of Euler's buckling load P_cr = π²EI/4L² when the picture is one straight
 * flexure under an axial compressive tip force alone; else null.
 */
export function eulerLambda() {
  const mm = state.shownMech;
  if (!mm || mm.segments.length !== 1 || !mm.segments[0].flexure || mm.tendon || mm.base.angle !== 0) return null;
  const loads = mm.loads.filter((l) => l.force[0] || l.force[1] || l.moment);
  if (loads.length !== 1) return null;
  const l = loads[0];
  if (l.segment !== 0 || l.at[0] !== 0 || l.at[1] !== 0 || l.force[1] !== 0 || l.moment !== 0 || !(l.force[0] < 0)) return null;
  const st = ui().stiffness;
  const ei = st.from === 'section' ? (st.E * st.width * st.thickness ** 3) / 12 : mm.segments[0].flexure.ei;
  const L = mm.segments[0].flexure.length;
  return (Math.PI ** 2 * ei) / (4 * L * L) / -l.force[0];
}

// ---------------------------------------------------------------- mode animation

const reducedMotion = () => typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;

/** Points of the equilibrium shape ± a·s·mode, in the drawing's coordinates. */
function modeD(nd, mode, a) {
  let d = '';
  nd.segments.forEach((sg, j) => {
    const dm = mode.shape.segments[j];
    for (let i = 0; i < sg.shape.x.length; i++) {
      const x = sg.shape.x[i] + a * (dm?.x?.[i] ?? 0);
      const y = sg.shape.y[i] + a * (dm?.y?.[i] ?? 0);
      const [X, Y] = rt.view.toView(x, y);
      d += `${d ? 'L' : 'M'}${X.toFixed(1)} ${Y.toFixed(1)}`;
    }
  });
  return d;
}

export const animating = () => !!anim.model;

export function startAnimation() {
  stopAnimation();
  const id = /** @type {HTMLSelectElement} */ ($('vib-model')).value;
  const k = Number(/** @type {HTMLSelectElement} */ ($('vib-mode')).value) || 0;
  const cm = currentModes(id);
  const nd = state.models[id]?.nd;
  const mode = cm?.modes?.[k];
  if (!mode || !nd) return;
  const m = MODELS.find((x) => x.id === id);
  const W = ui().world.x1 - ui().world.x0;
  const a = 0.08 * W; // amplitude in the drawing: 8 % of the window
  const T = 1.6; // s per cycle on screen (the true period is 1/f)
  const mk = (cls) => {
    const p = /** @type {SVGPathElement} */ (document.createElementNS(NS, 'path'));
    p.setAttribute('class', `mode-anim ${cls}`);
    p.setAttribute('data-testid', cls);
    p.style.stroke = m.color;
    rt.view.overlay.append(p);
    return p;
  };
  anim.model = id;
  anim.mode = k;
  const b = $('vib-animate');
  b.setAttribute('aria-pressed', 'true');
  b.textContent = '■ Stop';
  const f = cm.freqs[k] * freqUnit().k;
  setText($('vib-anim-status'), `${m.short}, mode ${k + 1} (${sig4(f)} ${freqUnit().head}), amplitude exaggerated${reducedMotion() ? '; reduced motion: its two extremes, still' : ''}.`);
  if (reducedMotion()) {
    anim.paths = [mk('mode-static'), mk('mode-static')];
    anim.paths[0].setAttribute('d', modeD(nd, mode, a));
    anim.paths[1].setAttribute('d', modeD(nd, mode, -a));
    return;
  }
  anim.path = mk('mode-moving');
  anim.t0 = performance.now();
  const tick = (now) => {
    if (!anim.model || !anim.path) return;
    const s = Math.sin((2 * Math.PI * (now - anim.t0)) / 1000 / T);
    anim.path.setAttribute('d', modeD(nd, mode, a * s));
    anim.raf = requestAnimationFrame(tick);
  };
  anim.raf = requestAnimationFrame(tick);
}

export function stopAnimation() {
  if (!anim.model && !anim.path && !anim.paths.length) return;
  cancelAnimationFrame(anim.raf);
  anim.raf = 0;
  anim.model = '';
  anim.path?.remove();
  anim.path = null;
  for (const p of anim.paths) p.remove();
  anim.paths = [];
  const b = $('vib-animate');
  b.setAttribute('aria-pressed', 'false');
  b.textContent = '▶ Animate mode';
  setText($('vib-anim-status'), '');
}

/** A compressed cantilever (fx = −2 EI/L², below P_cr = π²/4 = 2.467): f₁ → 0 at λ = 1.234. */
function compressedCantilever() {
  applyPreset(presetById('unloaded'));
  setSelectedLoad({ fx: -2, fy: 0, m: 0 });
  ui().preset = null;
  if (ui().stiffness.from !== 'section' || ui().stiffness.density == null) {
    ui().stiffness.from = 'section';
    ui().stiffness.density ??= 7880;
  }
  ui().plots.lambdaMax = 1.5;
  state.cold = true;
  syncLoadInputs();
  renderPanel();
  requestSolve();
}

export function wireVibration() {
  Object.assign(window.flexlabDebug, { vibrationIdle });
  const det = /** @type {HTMLDetailsElement} */ ($('vib-details'));
  det.addEventListener('toggle', () => {
    if (ui().vibration === det.open) return;
    ui().vibration = det.open;
    if (!det.open) stopAnimation();
    rt.sweeper?.invalidate();
    requestSweep();
    renderVibration();
  });
  $('vib-animate').addEventListener('click', () => (animating() ? stopAnimation() : startAnimation()));
  $('vib-buckling').addEventListener('click', compressedCantilever);
  // any change of input ends the animation (the mode belongs to the equilibrium it was started on)
  const stopOn = (ev) => {
    const t = /** @type {HTMLElement} */ (ev.target);
    if (t?.closest?.('#vib-controls')) return;
    stopAnimation();
  };
  document.addEventListener('input', stopOn, true);
  document.addEventListener('change', stopOn, true);
  $('view').addEventListener('pointerdown', stopAnimation, true);
  $('view').addEventListener('keydown', stopAnimation, true);
}
