// @ts-check
// mechanisms.html: presets of closed-loop flexure mechanisms, dragged by a dead force or by a
// displacement drive, every model that can close a loop overlaid. Solves run in the solver
// worker (solver.js): one round at a time, the latest drag position only (positions that
// arrive while a round runs are dropped), each model warm-started from its previous result;
// the picture is redrawn on requestAnimationFrame. A failed solve keeps the last good picture
// and says why next to the table.
import { createSolver, TimeoutError } from '../solver.js';
import { MODELS, installModelCss } from '../models.js';
import { initPageTheme } from '../theme.js';
import { $, setText } from '../dom.js';
import { PRESETS, presetById, restHandle, worldPoint, inTravel } from './presets.js';
import { scenarioFor, releasedScenario, readouts, fmt } from './scenario.js';
import { drawScene, nice } from './draw.js';
import { createSweep } from './sweep.js';
import { renderTable } from './table.js';
import { solveRobust } from './robust.js';
import { bootstrapSolve, beyondReach, sideOf, dropReaction, reactionBase } from './bistable.js';
import { encodeLink, decodeLink } from './link.js';
import { toCSV, download } from '../export.js';
import { formatJSON } from '../mechanism.js';
import { toEditable, parseEditable, customPreset, FieldError } from './editor.js';
import { displayUnits } from './units.js';
import { defaultStiffness, effective, defaultMasses, massNote, presetFields, sectionEI, SU, HZ, LS } from './physics.js';
import { createVibration } from './vibration.js';
import { createPreloadPlot } from './preload.js';
import { legendHTML, legendLabel, niceCeil } from '../stress-colours.js';
import { parseNumber } from '../units.js';
import { citeSources, fillMaterialSelect, loadPresets } from '../materials.js';

installModelCss();
initPageTheme();

// One generalised coordinate per flexure (constant curvature, Howell's one-pivot PRB) cannot
// meet a weld at both ends: the solver answers not_converged for a closed loop.
const ONE_COORDINATE = new Set(['cc', 'prb']);
const REASON = 'one coordinate per flexure cannot close a loop';
const STEP = 0.01; // L per arrow key (Shift: 5 ×)

const state = {
  units: /** @type {'nondim' | 'steel'} */ ('nondim'),
  preset: PRESETS[1],
  /** @type {import('./scenario.js').DragState} */
  s: { d: [...PRESETS[1].start], mode: 'force' },
  /** @type {Record<string, boolean>} */
  on: Object.fromEntries(MODELS.map((m) => [m.id, !ONE_COORDINATE.has(m.id) && m.id !== 'fem'])),
  /** the flexures' stiffness: EI (the presets') or one section and material (physics.js) */
  stiff: defaultStiffness(),
  /** the bodies' masses (kg, kg·m²), or null: the preset's defaults */
  /** @type {import('./physics.js').BodyMass[] | null} */
  masses: null,
  /** colour the flexures by stress */
  colour: false,
};
/** The preset as solved (a section: physics.js effective). */
const eff = () => effective(state.preset, state.stiff);
/** The bodies' masses now. */
const masses = () => (state.masses && state.masses.length === state.preset.bodies.length ? state.masses : defaultMasses(state.preset));
/** per model: { result, released, readout, error } of the current preset */
/** @type {Record<string, any>} */
let results = {};
/** warm starts: `${preset}|${model}|${kind}` → {model, state} */
/** @type {Record<string, any>} */
const warm = {};
/** the drag state each warm start was solved at */
/** @type {Record<string, import('./scenario.js').DragState>} */
const warmS = {};
let lastError = '';

const active = () => MODELS.filter((m) => !ONE_COORDINATE.has(m.id) && (m.id === 'exact' || state.on[m.id]));
const keyOf = (/** @type {string} */ model, /** @type {string} */ kind) => `${state.preset.id}|${model}|${kind}`;
const kindOf = (/** @type {import('./scenario.js').DragState} */ s) => s.mode;

// ------------------------------------------------------------------ solving

const solver = await createSolver({ timeoutMs: 8000 });
const sweep = createSweep(solver, $('fd-plot'), (st) => {
  $('fd-plot').dataset.state = st.startsWith('failed') ? 'failed' : st.startsWith('done') ? 'done' : st;
  setText($('fd-note'), st.startsWith('failed')
    ? `The sweep stopped (${st.slice(8)}); the curve shows what was solved before.`
    : st.startsWith('done: ') ? `${fdNote()} ${st.slice(6)}.` : fdNote());
}, () => results.exact);
const preloadPlot = createPreloadPlot(solver, $('preload-plot'), (st) => { $('preload-plot').dataset.state = st.startsWith('failed') ? 'failed' : st; });
/** The preload field and plot for preset p (hidden for a preset without a preload). */
function renderPreload(/** @type {any} */ p) {
  const on = !!p.preload;
  $('preload-box').hidden = !on;
  $('preload-section').hidden = !on;
  if (!on) { state.s.preload = 0; preloadPlot.clear(); return; }
  setText($('preload-sway'), fmt(p.preload.sway, 4));
  /** @type {HTMLInputElement} */ ($('preload')).value = String(state.s.preload ?? 0);
  preloadPlot.start(presetById(p.id) ?? p, state.s.preload ?? 0);
}
$('preload').addEventListener('change', () => {
  const inp = /** @type {HTMLInputElement} */ ($('preload'));
  const p = state.preset, r = parseNumber(inp.value);
  const sway = p.preload?.sway ?? Infinity;
  const why = !r.ok ? `P ${r.reason}` : !Number.isFinite(r.value) ? 'P must be finite'
    : r.value <= -sway ? `a compression of ${fmt(-r.value)} EI/L² is past the sway load ${fmt(sway)} EI/L²: the straight stage buckles sideways (enter less than that)`
      : r.value > 10 * sway ? `P must be at most ${fmt(10 * sway)} EI/L² (10 × the sway load)` : '';
  const msg = $('preload-msg');
  msg.hidden = !why;
  setText(msg, why);
  inp.setAttribute('aria-invalid', String(!!why));
  if (why || !r.ok) return;
  state.s.preload = r.value;
  preloadPlot.start(presetById(p.id) ?? p, r.value);
  frame();
  request();
});

function fdNote() {
  return state.preset.bootstrap
    ? 'The exact beam driven at its middle from the upper stable state to the lower one (48 warm steps): the drive\u2019s reaction f\u1d67 against the middle\u2019s y. Solid: stable with positive stiffness; dashed: negative stiffness, where a dead force would snap through.'
    : 'Stable equilibria solid, unstable or negative-stiffness parts dashed. Drive mode: the drive\u2019s reaction along the drag against the handle\u2019s displacement along it; force mode: the dead load.';
}

// the vibration panel: about each model's equilibrium on screen (drive mode: the released one)
const vib = createVibration(() => {
  const e = eff();
  const entries = [];
  for (const m of active()) {
    const r = results[m.id];
    if (!r?.result || r.error) continue;
    const released = r.s.mode === 'drive';
    const res = released ? r.released : r.result;
    if (!res) continue;
    const scenario = released ? releasedScenario(e, r.s, m.id, m.options, r.result) : scenarioFor(e, r.s, m.id, m.options);
    if (!scenario) continue;
    entries.push({ id: m.id, scenario, previous: { model: res.model, state: res.state }, result: res });
  }
  return entries.length ? { p: state.preset, st: state.stiff, masses: masses(), entries } : null;
}, () => /** @type {SVGSVGElement} */ (/** @type {unknown} */ ($('svg'))));

let wanted = 0, done = 0, busy = false;
let sweepTimer = 0;

function request() {
  wanted++;
  vib?.stop(); // (a mode belongs to the equilibrium it was started on)
  sweep.cancel();
  clearTimeout(sweepTimer);
  pump();
}

async function pump() {
  if (busy || done === wanted) return;
  busy = true;
  const ticket = wanted;
  // ("Solving…" only for a slow round: a quick one would make it flicker under a drag)
  const slow = window.setTimeout(() => $('busy').classList.add('on'), 400);
  try {
    await round({ preset: eff(), s: structuredClone(state.s), models: active() });
  } catch (e) {
    lastError = e instanceof TimeoutError ? 'The solve took longer than 8 s and was stopped; the picture is the last one solved.' : `The solver failed: ${e?.message ?? e}`;
  } finally {
    busy = false;
    done = ticket;
    clearTimeout(slow);
    $('busy').classList.remove('on');
  }
  if (done !== wanted) pump();
  else {
    frame();
    writeHash();
    sweepTimer = window.setTimeout(() => sweep.start(eff(), structuredClone(state.s)), 250);
    vib.update();
  }
}

/** One round: every active model at this drag; in drive mode then the released solves. */
async function round(/** @type {{preset: any, s: any, models: any[]}} */ snap) {
  const { preset: p, s, models } = snap;
  const kind = kindOf(s);
  const jobs = models.map((m) => ({ id: m.id, scenario: scenarioFor(p, s, m.id, m.options), previous: warm[keyOf(m.id, kind)] ?? null }));
  /** @type {any[]} */
  let outs;
  if (p.bootstrap) {
    // no cold solve starts this preset: a warm start prepared the first time (bistable.js),
    // then from the last equilibrium, in smaller steps of the drag if the whole step fails
    outs = [];
    for (let i = 0; i < jobs.length; i++) {
      const m = models[i], key = keyOf(m.id, kind);
      const from = warmS[key];
      const at = from ? (/** @type {number} */ t) => scenarioFor(p, { ...s, d: [from.d[0] + (s.d[0] - from.d[0]) * t, from.d[1] + (s.d[1] - from.d[1]) * t] }, m.id, m.options) : null;
      // (past a fold no equilibrium is near the last one: prepared on the far side, a snap)
      const { w, snapped, reach } = p === eff() ? await bootstrapSolve(solver, at, jobs[i].scenario, jobs[i].previous, results[m.id]?.result ?? null, p.stage) : { w: null, snapped: 0, reach: NaN };
      // (the snap is told while the beam stays on the side it snapped to)
      const rm = (results[m.id] ??= {});
      if (w) rm.snapped = snapped || (rm.snapped && sideOf(w.result, p.stage) === rm.snapped ? rm.snapped : 0);
      outs.push(w ? { id: m.id, ok: true, result: w.result } : { id: m.id, ok: false, reason: 'not converged', error: beyondReach(jobs[i].scenario, reach) });
    }
  } else {
    outs = await solver.run(jobs);
    for (let i = 0; i < outs.length; i++) {
      if (outs[i].ok || p !== eff()) continue;
      const m = models[i];
      outs[i] = await solveRobust(solver, m.id, (f) => scenarioFor(p, s, m.id, m.options, f), jobs[i].previous, outs[i]);
    }
  }
  if (p !== eff()) return;
  const errors = [];
  for (const o of outs) {
    const r = (results[o.id] ??= {});
    if (o.ok) {
      r.result = o.result; r.error = ''; r.s = s;
      warm[keyOf(o.id, kind)] = { model: o.result.model, state: o.result.state };
      warmS[keyOf(o.id, kind)] = s;
      if (s.mode !== 'drive') r.released = o.result;
    } else {
      r.error = o.error;
      errors.push(`${MODELS.find((m) => m.id === o.id)?.short ?? o.id}: ${o.error}`);
    }
  }
  if (s.mode === 'drive') {
    // (a bootstrap preset's released solve starts from its driven one: the same z without the
    // stage drive's reaction; it converges at once)
    const relWarm = (/** @type {any} */ o, /** @type {any} */ sc) => p.bootstrap && sc
      ? dropReaction({ model: o.result.model, state: o.result.state }, reactionBase(sc))
      : warm[keyOf(o.id, 'released')] ?? warm[keyOf(o.id, 'force')] ?? null;
    const rel = outs.filter((o) => o.ok).map((o) => {
      const scenario = releasedScenario(p, s, o.id, models.find((m) => m.id === o.id)?.options, o.result);
      return { id: o.id, scenario, previous: relWarm(o, scenario) };
    });
    const routs = rel.length ? await solver.run(rel) : [];
    if (p !== eff()) return;
    for (const o of routs) {
      results[o.id].released = o.ok ? o.result : null;
      if (o.ok) warm[keyOf(o.id, 'released')] = { model: o.result.model, state: o.result.state };
    }
  }
  for (const m of models) {
    const r = results[m.id];
    if (!r?.result) continue;
    const C = r.released?.probes?.[0]?.compliance ?? null;
    r.readout = readouts(p, r.s, r.result, C, r.released?.probes?.[0] ?? null);
  }
  lastError = errors.length ? `Not converged — ${errors.join('; ')}. The drawing keeps the last equilibrium found.` : '';
}

// ------------------------------------------------------------------ drawing

let raf = 0;
let lastTable = '';
let svgBox = { width: 0, height: 0 };
new ResizeObserver((es) => {
  const { width, height } = es[0].contentRect;
  if (width && (Math.round(width) !== svgBox.width || Math.round(height) !== svgBox.height)) {
    svgBox = { width: Math.round(width), height: Math.round(height) };
    frame();
  }
}).observe($('svg'));
function frame() {
  if (!raf) raf = requestAnimationFrame(() => { raf = 0; draw(); });
}

function draw() {
  const p = eff(), s = state.s;
  const rest = restHandle(p);
  const models = active().filter((m) => results[m.id]?.result).map((m) => {
    const r = results[m.id];
    const pr = r.released?.probes?.[0];
    return { def: m, result: r.result, stale: !!r.error, ellipse: pr?.ellipse ?? null, probeAt: pr ? worldPoint(r.result.bodies[p.stage].pose, p.handle) : null };
  });
  const ex = results.exact?.result ? results.exact : null;
  const stageAt = ex ? worldPoint(ex.result.bodies[p.stage].pose, p.handle) : rest;
  let handle = [rest[0] + s.d[0], rest[1] + s.d[1]];
  if (s.mode === 'drive') handle = p.axis ? [stageAt[0], handle[1]] : [handle[0], stageAt[1]];
  /** @type {{at: number[], v: number[], label: string} | null} */
  let arrow = null;
  const f = s.mode === 'force' ? [p.gain * s.d[0], p.gain * s.d[1]] : ex?.readout?.reaction;
  const U = displayUnits(state.units);
  if (f) arrow = { at: stageAt, v: [f[0] / p.gain, f[1] / p.gain], label: U.show('force', Math.hypot(f[0], f[1]), 3) };
  const major = models.find((m) => m.ellipse)?.ellipse?.major ?? 0;
  const ellipseScale = major > 0 ? nice(0.22 / major) : 1;
  const scale = stressScale(models, U);
  drawScene($('svg'), { preset: p, models, mode: s.mode, arrow, handle, ellipseScale, box: svgBox, stress: scale });
  vib?.reattach();
  renderLegend(scale, U);
  setText($('ellipse-note'), major > 0
    ? `Compliance ellipses at the handle (stage free, drive released): 1 L³/EI drawn as ${fmt(ellipseScale, 3)} L.`
    : '');
  const kL = U.k.length, kF = U.k.force;
  setText($('offset'), `Δ = (${fmt(s.d[0] * kL, 3)}, ${fmt(s.d[1] * kL, 3)}) ${U.u.length}` + (s.mode === 'force' ? `, force (${fmt(p.gain * s.d[0] * kF, 3)}, ${fmt(p.gain * s.d[1] * kF, 3)}) ${U.u.force}` : ''));
  // (the table only when a solve or the model choice changed it)
  const tableKey = `${done}|${active().map((m) => m.id).join()}|${state.preset.id}|${state.units}|${JSON.stringify(state.stiff)}`;
  if (tableKey !== lastTable) {
    lastTable = tableKey;
    renderTable($('tbody'), active(), results, s, p, U);
    renderStressWarning();
    setText($('table-units'), state.units === 'nondim'
      ? '(EI = L = 1: lengths in L, forces in EI/L², stiffness in EI/L³, energy in EI/L)'
      : `(steel flexures, each preset's L = 30 mm, EI = 0.03088 N·m²: lengths in ${U.u.length}, forces in ${U.u.force}, stiffness in ${U.u.stiffness}, energy in ${U.u.moment})`);
    sweep.units(U);
  }
  const err = $('error');
  err.hidden = !lastError;
  setText(err, lastError);
  renderSnap();
  if (models.length && document.body.dataset.ready !== 'true') document.body.dataset.ready = 'true';
  $('view').dataset.mode = s.mode;
  $('view').dataset.solved = String(done);
}

/** The snap-through note: the models whose last solve jumped to the far stable state. */
function renderSnap() {
  const snapped = active().filter((m) => results[m.id]?.snapped && !results[m.id]?.error);
  const box = $('snap-note');
  box.hidden = !snapped.length;
  box.dataset.models = snapped.map((m) => m.id).join(' ');
  if (snapped.length) {
    const side = results[snapped[0].id].snapped > 0 ? 'upper' : 'lower';
    setText(box, `Snapped through (${snapped.map((m) => m.short).join(', ')}): past the fold no equilibrium is near the last one, so the beam jumped to the ${side} stable state (the force–displacement plot marks both folds).`);
  }
}

// ------------------------------------------------------------------ stress

/**
 * The colour scale of the flexures (null: colouring off or no stresses): |σ|/σy from 0 to
 * max(1, the largest) with a yield stress, else |σ| in the units shown.
 * @param {any[]} models @param {import('./units.js').DisplayUnits} U
 */
function stressScale(models, U) {
  if (!state.colour || state.stiff.from !== 'section') return null;
  let hi = 0;
  for (const m of models) for (const f of m.result.flexures ?? []) if (f.stress && Number.isFinite(f.stress.max)) hi = Math.max(hi, f.stress.max);
  if (!(hi > 0)) return null;
  const y = state.stiff.yield;
  if (y != null && y > 0) return { ratio: true, top: Math.max(1, niceCeil(hi / y)), unit: '', toValue: (/** @type {number} */ v) => v / y };
  const k = U.k.stress;
  return { ratio: false, top: niceCeil(hi * k) || 1, unit: U.u.stress, toValue: (/** @type {number} */ v) => v * k };
}

function renderLegend(/** @type {any} */ scale, /** @type {import('./units.js').DisplayUnits} */ U) {
  const box = $('stress-legend');
  box.hidden = !scale;
  const help = state.colour && state.stiff.from !== 'section'
    ? 'Stress needs a section and a material: choose “Section + material” above.'
    : state.colour ? 'Each model’s flexures coloured by the bending stress |σ| = |M| c/I along them (viridis: dark = low, yellow = high); the dash patterns still tell the models apart.' : '';
  setText($('stress-colour-help'), help);
  if (!scale) return;
  const key = JSON.stringify([scale.ratio, scale.top, scale.unit, U.id]);
  if (box.dataset.key === key) return;
  box.dataset.key = key;
  box.innerHTML = legendHTML(scale);
  box.setAttribute('aria-label', legendLabel(scale));
}

/** The warning under the table: every model and flexure with a safety factor below 1. */
function renderStressWarning() {
  const low = [];
  for (const m of active()) {
    const o = results[m.id]?.readout;
    if (!o || results[m.id].error) continue;
    (o.stress ?? []).forEach((/** @type {any} */ x, /** @type {number} */ i) => {
      if (x?.sf != null && x.sf < 1) low.push(`${m.short}${o.stress.length > 1 ? ` flexure ${i + 1}` : ''} (${fmt(x.sf, 2)})`);
    });
  }
  const w = $('stress-warning');
  w.hidden = !low.length;
  setText(w, low.length ? `⚠ Yielded: safety factor below 1 — ${low.join(', ')}. The bending stress exceeds the yield stress; the linear-elastic results are no longer valid there.` : '');
}

// the section and material panel: values kept non-dimensionally (physics.js), shown in the units
/** @type {import('../materials.js').Material[]} */
let MATERIALS = [];
const FIELDS = /** @type {const} */ ({ width: 'length', thickness: 'length', E: 'modulus', yield: 'stress', density: null });
const OPTIONAL = new Set(['yield', 'density']);
const factor = (/** @type {'length' | 'modulus' | 'stress' | null} */ q) => (q ? displayUnits(state.units).k[q] : 1);

async function loadMaterials() {
  MATERIALS = await loadPresets();
  fillMaterialSelect(/** @type {HTMLSelectElement} */ ($('material')), MATERIALS);
  renderStiff();
}

function renderStiff() {
  const st = state.stiff, U = displayUnits(state.units);
  const on = st.from === 'section';
  /** @type {HTMLInputElement} */ ($('stiff-ei')).checked = !on;
  /** @type {HTMLInputElement} */ ($('stiff-section')).checked = on;
  $('stiff-fields').hidden = !on;
  for (const u of /** @type {NodeListOf<HTMLElement>} */ (document.querySelectorAll('#stiff-fields .u[data-q]'))) {
    setText(u, `(${U.u[/** @type {'length' | 'modulus' | 'stress'} */ (u.dataset.q)]})`);
  }
  for (const [k, q] of Object.entries(FIELDS)) {
    const inp = /** @type {HTMLInputElement} */ ($(`in-${k}`));
    if (document.activeElement === inp && inp.dataset.editing === '1') continue;
    const v = /** @type {any} */ (st)[k];
    inp.value = v == null ? '' : String(Number((v * factor(q)).toPrecision(6)));
    inp.removeAttribute('aria-invalid');
  }
  const sel = /** @type {HTMLSelectElement} */ ($('material'));
  const mat = MATERIALS.find((m) => m.key === st.material) ?? null;
  if (sel.options.length) sel.value = mat ? mat.key : 'custom';
  const notes = [];
  if (mat?.polymer) notes.push('⚠ A polymer: the linear-elastic model is a first estimate (creep, strain rate, temperature and the anisotropy of printed parts are not modelled).');
  if (mat) notes.push(`Source: ${mat.source}.`);
  if (state.units === 'nondim') notes.push('Non-dimensional units: w, t in L, E and σy in EI/L⁴ of the steel reference flexure (L = 30 mm, EI = 0.0309 N·m²).');
  const html = citeSources(notes.join(' '), 'index.html');
  const note = $('material-note');
  if (note.dataset.html !== html) { note.innerHTML = html; note.dataset.html = html; }
  note.classList.toggle('polymer', !!mat?.polymer);
  const ei = sectionEI(st);
  setText($('stiff-derived'), on
    ? `EI = E w t³/12 = ${fmt(ei, 4)} × the preset's (${fmt(ei * 0.03088e6, 4)} N·mm² at the steel scale)` + (st.yield != null ? `; yield strain σy/E = ${(st.yield / st.E).toPrecision(3)}.` : '; no yield stress: no safety factor.')
    : '');
  /** @type {HTMLInputElement} */ ($('stress-colour')).checked = state.colour;
}

/** @param {Partial<import('./physics.js').Stiffness>} patch */
function setStiff(patch) {
  Object.assign(state.stiff, patch);
  renderStiff();
  lastTable = '';
  frame();
  request();
}

for (const r of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('input[name="stiff-from"]'))) {
  r.addEventListener('change', () => { if (r.checked) setStiff({ from: r.value === 'section' ? 'section' : 'ei' }); });
}
$('material').addEventListener('change', () => {
  const m = MATERIALS.find((x) => x.key === /** @type {HTMLSelectElement} */ ($('material')).value);
  for (const k of Object.keys(FIELDS)) delete $(`in-${k}`).dataset.editing;
  setStiff(m ? { material: m.key, ...presetFields(m) } : { material: 'custom' });
});
for (const [k, q] of Object.entries(FIELDS)) {
  const inp = /** @type {HTMLInputElement} */ ($(`in-${k}`));
  inp.addEventListener('input', () => {
    inp.dataset.editing = '1';
    const text = inp.value.trim();
    const custom = k === 'E' || k === 'yield' || k === 'density' ? { material: 'custom' } : {};
    let bad = '';
    if (text === '' && OPTIONAL.has(k)) { setStiffMsg(inp, ''); setStiff({ [k]: null, ...custom }); return; }
    const p = parseNumber(text);
    if (!p.ok || !Number.isFinite(p.value)) bad = `“${text}” is not a number`;
    else if (!(p.value > 0)) bad = 'must be > 0';
    setStiffMsg(inp, bad ? `${inp.labels?.[0]?.textContent?.trim() ?? k}: ${bad}; the last valid value is used.` : '');
    if (bad) return;
    setStiff({ [k]: p.value / factor(q), ...custom });
  });
  const doneEdit = () => { if (inp.getAttribute('aria-invalid') !== 'true') { delete inp.dataset.editing; renderStiff(); } };
  inp.addEventListener('change', doneEdit);
  inp.addEventListener('blur', doneEdit);
}
function setStiffMsg(/** @type {HTMLInputElement} */ inp, /** @type {string} */ text) {
  if (text) inp.setAttribute('aria-invalid', 'true'); else inp.removeAttribute('aria-invalid');
  const box = $('stiff-msg');
  box.hidden = !text;
  setText(box, text);
}
$('stress-colour').addEventListener('change', () => {
  state.colour = /** @type {HTMLInputElement} */ ($('stress-colour')).checked;
  renderStiff();
  frame();
  writeHash();
});

// ------------------------------------------------------------------ masses (the vibration panel)

function renderMasses() {
  const p = state.preset, ms = masses();
  setText($('vib-mass-note'), massNote(p));
  const rows = p.bodies.map((_, i) => {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = i === p.stage ? `Stage (body ${i})` : `Body ${i}`;
    tr.append(th);
    for (const [k, scale, label] of /** @type {[ 'm' | 'J', number, string][]} */ ([['m', 1000, 'mass (g)'], ['J', 1e9, 'inertia (g·mm²)']])) {
      const td = document.createElement('td');
      const inp = document.createElement('input');
      inp.id = `mass-${k}-${i}`;
      inp.dataset.testid = `mass-${k}-${i}`;
      inp.inputMode = 'decimal';
      inp.autocomplete = 'off';
      inp.className = 'mass-in';
      inp.setAttribute('aria-label', `${th.textContent}: ${label}`);
      inp.value = String(Number((ms[i][k] * scale).toPrecision(4)));
      inp.addEventListener('input', () => {
        const v = parseNumber(inp.value);
        const bad = !v.ok || !Number.isFinite(v.value) || v.value < 0;
        if (bad) inp.setAttribute('aria-invalid', 'true'); else inp.removeAttribute('aria-invalid');
        const box = $('mass-msg');
        box.hidden = !bad;
        setText(box, bad ? `${th.textContent}, ${label}: “${inp.value.trim()}” must be a number ≥ 0; the last valid value is used.` : '');
        if (bad) return;
        const next = masses().map((b) => ({ ...b }));
        next[i][k] = v.value / scale;
        state.masses = next;
        vib.stop();
        vib.update();
        writeHash();
      });
      td.append(inp);
      tr.append(td);
    }
    return tr;
  });
  $('mass-body').replaceChildren(...rows);
}
$('mass-reset').addEventListener('click', () => {
  state.masses = null;
  renderMasses();
  vib.stop();
  vib.update();
  writeHash();
});

// ------------------------------------------------------------------ controls

function setDrag(/** @type {number[]} */ d) {
  const p = state.preset;
  const n = Math.hypot(d[0], d[1]);
  const k = n > p.drag ? p.drag / n : 1;
  state.s.d = inTravel(p, state.s.mode, [d[0] * k, d[1] * k]);
  frame();
  request();
}

/** @type {import('./presets.js').Preset | null} */
let custom = null; // the editor's scenario, once applied

function choosePreset(/** @type {string} */ id, /** @type {[number, number] | null} */ d = null) {
  const p = id === 'custom' ? custom : presetById(id);
  if (!p) return;
  if (p !== custom) {
    /** @type {HTMLTextAreaElement} */ ($('scenario-text')).value = formatJSON(toEditable(p));
    editorError(null);
  }
  state.preset = p;
  if (state.masses && state.masses.length !== p.bodies.length) state.masses = null;
  results = {};
  lastError = '';
  state.s.d = inTravel(p, state.s.mode, d ? [d[0], d[1]] : [...p.start]);
  for (const b of $('presets').querySelectorAll('button')) b.setAttribute('aria-pressed', String(b.dataset.preset === id));
  setText($('preset-note'), p.note);
  setText($('fd-title'), p.bootstrap
    ? 'Force–displacement (exact and FEM-16, the middle driven from the upper stable state to the lower one)'
    : 'Force–displacement (exact, drag from rest to now in 25 steps)');
  setText($('fd-note'), fdNote());
  modeHint();
  renderMasses();
  sweep.clear();
  state.s.preload = 0;
  renderPreload(p);
  request();
}

for (const p of PRESETS) {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = p.label;
  b.dataset.preset = p.id;
  b.dataset.testid = `preset-${p.id}`;
  b.setAttribute('aria-pressed', 'false');
  b.addEventListener('click', () => { state.masses = null; choosePreset(p.id); });
  $('presets').appendChild(b);
}

for (const m of MODELS) {
  const off = ONE_COORDINATE.has(m.id);
  const lab = document.createElement('label');
  lab.className = `check${off ? ' off' : ''}`;
  const inp = document.createElement('input');
  inp.type = 'checkbox';
  inp.id = `model-${m.id}`;
  inp.dataset.testid = `model-${m.id}`;
  inp.checked = !off && state.on[m.id];
  inp.disabled = off || m.id === 'exact';
  lab.htmlFor = inp.id;
  lab.title = off ? `${m.title}: ${REASON}` : m.title;
  const sw = document.createElement('span');
  sw.className = `swatch m-${m.id}`;
  sw.setAttribute('aria-hidden', 'true');
  lab.append(inp, sw, document.createTextNode(m.short + (m.id === 'exact' ? ' (reference)' : off ? ` — ${REASON}` : '')));
  if (off) inp.setAttribute('aria-describedby', 'one-coordinate');
  inp.addEventListener('change', () => { state.on[m.id] = inp.checked; frame(); request(); });
  $('models').appendChild(lab);
}

function modeHint() {
  setText($('mode-hint'), state.s.mode === 'drive'
    ? `The drag prescribes the handle\u2019s ${state.preset.axis ? 'y' : 'x'} (a displacement drive; the other direction is left free: the flexures are inextensible, so prescribing both asks for a position the stage cannot reach). The arrow is the drive\u2019s reaction on the stage.${state.preset.travel ? ' The drive travels from the upper stable state to the lower one: past them the inextensible beam stiffens without bound.' : ''}`
    : 'The drag sets a dead force on the stage at the handle (the arrow), proportional to the offset.');
}
$('drive').addEventListener('change', () => {
  state.s.mode = $('drive').checked ? 'drive' : 'force';
  state.s.d = inTravel(state.preset, state.s.mode, state.s.d);
  for (const r of Object.values(results)) r.snapped = 0;
  modeHint();
  frame();
  request();
});
$('reset').addEventListener('click', () => setDrag([0, 0]));

// drag: relative to where the pointer went down, from the handle or the stage
const view = $('view');
/** @type {{id: number, start: number[], d0: number[]} | null} */
let dragging = null;
const svgPoint = (/** @type {PointerEvent} */ e) => {
  const svg = /** @type {SVGSVGElement} */ ($('svg'));
  const m = svg.getScreenCTM();
  if (!m) return [0, 0];
  const pt = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
  return [pt.x / 360, -pt.y / 360]; // (the drawing's scale: draw.js, PX)
};
view.addEventListener('pointerdown', (/** @type {PointerEvent} */ e) => {
  const t = /** @type {Element} */ (e.target);
  if (!t.closest?.('.handle-g, .body.stage')) return;
  e.preventDefault();
  view.focus({ preventScroll: true });
  dragging = { id: e.pointerId, start: svgPoint(e), d0: [...state.s.d] };
  view.setPointerCapture(e.pointerId);
  view.classList.add('dragging');
});
view.addEventListener('pointermove', (/** @type {PointerEvent} */ e) => {
  if (!dragging || e.pointerId !== dragging.id) return;
  const q = svgPoint(e);
  setDrag([dragging.d0[0] + q[0] - dragging.start[0], dragging.d0[1] + q[1] - dragging.start[1]]);
});
const endDrag = (/** @type {PointerEvent} */ e) => {
  if (!dragging || e.pointerId !== dragging.id) return;
  dragging = null;
  view.classList.remove('dragging');
};
view.addEventListener('pointerup', endDrag);
view.addEventListener('pointercancel', endDrag);
view.addEventListener('keydown', (/** @type {KeyboardEvent} */ e) => {
  const k = e.shiftKey ? 5 * STEP : STEP;
  /** @type {Record<string, number[]>} */
  const moves = { ArrowLeft: [-k, 0], ArrowRight: [k, 0], ArrowUp: [0, k], ArrowDown: [0, -k] };
  if (e.key === 'Home') { e.preventDefault(); setDrag([0, 0]); return; }
  const mv = moves[e.key];
  if (!mv) return;
  e.preventDefault();
  setDrag([state.s.d[0] + mv[0], state.s.d[1] + mv[1]]);
});

// for the browser tests and the curious: the page's state and last results
/** @type {any} */ (window).flexlabMechanisms = {
  state, setDrag, request, get results() { return results; }, get solved() { return done === wanted && !busy; }, vibration: vib, HZ,
};

// ------------------------------------------------------------------ units

function setUnits(/** @type {string} */ id) {
  state.units = id === 'steel' ? 'steel' : 'nondim';
  for (const r of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('input[name="units"]'))) r.checked = r.value === state.units;
  renderStiff();
  vib.stop();
  frame();
}
for (const r of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('input[name="units"]'))) {
  r.addEventListener('change', () => { if (r.checked) { setUnits(r.value); writeHash(); } });
}

// ------------------------------------------------------------------ the editor

function editorError(/** @type {{message: string, field?: string} | null} */ e) {
  const box = $('editor-error');
  box.hidden = !e;
  setText(box, e ? e.message : '');
  box.dataset.field = e?.field ?? '';
  $('scenario-text').setAttribute('aria-invalid', String(!!e));
}

/** Check the editor's JSON, try it at rest (the solver checks the numbers and names the field), adopt it. */
async function applyEditor() {
  let e;
  try {
    e = parseEditable(/** @type {HTMLTextAreaElement} */ ($('scenario-text')).value);
  } catch (err) {
    editorError(err instanceof FieldError ? { message: err.message, field: err.field } : { message: String(err?.message ?? err) });
    return false;
  }
  const trial = customPreset(e);
  let o;
  try {
    [o] = await solver.run([{ id: 'trial', scenario: scenarioFor(trial, { d: [0, 0], mode: 'force' }, 'exact', undefined), previous: null }]);
  } catch (err) {
    editorError({ message: err instanceof TimeoutError ? 'The trial solve at rest took longer than 8 s and was stopped.' : `The solver failed: ${err?.message ?? err}` });
    return false;
  }
  if (!o.ok) {
    editorError({ message: o.reason === 'input rejected' ? o.error : `Not solvable at rest: ${o.error}`, field: o.field });
    return false;
  }
  const C = o.result.probes?.[0]?.compliance;
  const u = trial.axis ? [0, 1] : [1, 0];
  const c = C ? u[0] * (C[0][0] * u[0] + C[0][1] * u[1]) + u[1] * (C[1][0] * u[0] + C[1][1] * u[1]) : NaN;
  custom = customPreset(e, c > 0 ? Math.min(1e6, 1 / c) : 1);
  // (the warm starts of an earlier edited scenario belong to another mechanism)
  for (const k of Object.keys(warm)) if (k.startsWith('custom|')) { delete warm[k]; delete warmS[k]; }
  for (const b of $('presets').querySelectorAll('button')) b.setAttribute('aria-pressed', 'false');
  editorError(null);
  choosePreset('custom');
  return true;
}
$('apply').addEventListener('click', () => { applyEditor(); });
$('revert').addEventListener('click', () => {
  const p = state.preset.id === 'custom' ? PRESETS[1] : state.preset;
  choosePreset(p.id);
});

// ------------------------------------------------------------------ link and exports

const KNOWN = { presets: new Map(PRESETS.map((p) => [p.id, p.drag])), models: MODELS.filter((m) => !ONE_COORDINATE.has(m.id) && m.id !== 'exact').map((m) => m.id) };
let lastHash = '';
const linkState = () => ({
  units: state.units,
  preset: state.preset.id, mode: state.s.mode, d: state.s.d, on: Object.fromEntries(KNOWN.models.map((id) => [id, !!state.on[id]])),
  ...(state.preset.id === 'custom' ? { custom: toEditable(state.preset) } : {}),
  ...(state.stiff.from === 'section' ? { mat: { material: state.stiff.material, width: state.stiff.width, thickness: state.stiff.thickness, E: state.stiff.E, yield: state.stiff.yield, density: state.stiff.density } } : {}),
  ...(state.masses ? { mass: state.masses.map((b) => /** @type {[number, number]} */ ([b.m, b.J])) } : {}),
  ...(state.colour ? { sc: true } : {}),
});

/** The hash follows the state (history.replaceState: no new history entries). */
function writeHash() {
  const h = encodeLink(linkState());
  lastHash = h;
  if (location.hash.slice(1) === h) return;
  try {
    history.replaceState(history.state, '', `${location.pathname}${location.search}#${h}`);
  } catch {
    // a sandboxed frame may refuse: Copy link still shows the link
  }
}

function linkMessage(/** @type {string} */ text) {
  const el = $('link-message');
  el.hidden = !text;
  setText(el, text);
}

/** Adopt the state in location.hash: true if one was adopted (else the defaults, and why). */
function restoreFromHash() {
  let got;
  try {
    got = decodeLink(location.hash, KNOWN);
  } catch (e) {
    linkMessage(`This link could not be opened: ${e?.message ?? e}. Showing the default preset instead.`);
    return false;
  }
  if (!got) return false;
  const { state: ls, notes } = got;
  lastHash = location.hash.slice(1);
  state.s.mode = ls.mode;
  setUnits(ls.units ?? 'nondim');
  /** @type {HTMLInputElement} */ ($('drive')).checked = ls.mode === 'drive';
  for (const id of KNOWN.models) {
    if (id in ls.on) state.on[id] = ls.on[id];
    const inp = /** @type {HTMLInputElement | null} */ (document.getElementById(`model-${id}`));
    if (inp) inp.checked = state.on[id];
  }
  Object.assign(state.stiff, ls.mat ? { from: 'section', ...ls.mat } : { from: 'ei' });
  state.colour = !!ls.sc;
  state.masses = ls.mass ? ls.mass.map((b) => ({ m: b[0], J: b[1] })) : null;
  renderStiff();
  linkMessage(notes.length ? `Link opened; ${notes.join('; ')}.` : '');
  if (ls.custom) {
    // an edited scenario: through the editor (its trial solve), then the drag
    /** @type {HTMLTextAreaElement} */ ($('scenario-text')).value = formatJSON(ls.custom);
    /** @type {HTMLDetailsElement} */ ($('editor-box')).open = true;
    applyEditor().then((ok) => {
      if (ok) { setDrag(ls.d); return; }
      linkMessage(`This link's edited scenario could not be solved: ${$('editor-error').textContent}. Showing the default preset instead.`);
      choosePreset(PRESETS[1].id);
    });
  } else choosePreset(ls.preset, ls.d);
  if (ls.mass && ls.mass.length !== state.preset.bodies.length && ls.preset !== 'custom') linkMessage(`Link opened; its ${ls.mass.length} body masses do not fit the preset's ${state.preset.bodies.length} bodies: the preset's masses are used.`);
  modeHint();
  return true;
}

window.addEventListener('hashchange', () => {
  if (location.hash.slice(1) === lastHash) return;
  if (!restoreFromHash()) choosePreset(state.preset.id);
});

$('copy-link').addEventListener('click', async () => {
  writeHash();
  const url = `${location.origin}${location.pathname}${location.search}#${lastHash}`;
  const field = /** @type {HTMLInputElement} */ ($('link-field'));
  field.value = url;
  $('link-box').hidden = false;
  let ok = false;
  try {
    if (navigator.clipboard?.writeText) { await navigator.clipboard.writeText(url); ok = true; }
  } catch { ok = false; }
  if (!ok) { field.focus(); field.select(); }
  setText($('share-status'), ok ? 'Link copied.' : 'Copy the link from the field above.');
});

/** The readouts of every model shown, as rows (numbers, not formatted text). */
function readoutRows() {
  return active().map((m) => {
    const r = results[m.id], o = r?.readout;
    const f = o ? (o.reaction ?? o.load) : null;
    return [
      m.id, r?.error ? 'not converged' : o ? 'converged' : 'solving', o ? String(o.stable) : '',
      o?.x, o?.y, o?.dx, o?.dy, o?.angle, f?.[0], f?.[1], o?.reaction ? 'reaction' : o ? 'load' : '',
      o?.stiffness, o?.u?.[0], o?.u?.[1], o?.parasitic ?? '', o?.axial, o?.energy, r?.error || o?.message || '',
      ...worstStress(o?.stress ?? []),
    ];
  });
}

/** [σmax (Pa at the steel scale), its flexure (1-based), s there (L), the lowest safety factor] over the flexures. */
function worstStress(/** @type {any[]} */ st) {
  let k = -1;
  st.forEach((x, i) => { if (x && (k < 0 || x.max > st[k].max)) k = i; });
  if (k < 0) return ['', '', '', ''];
  const sfs = st.map((x) => x?.sf).filter((v) => v != null);
  return [st[k].max * SU, k + 1, st[k].at, sfs.length ? Math.min(...sfs) : ''];
}

/** The section and material as SI at the steel scale (L = 30 mm). */
const stiffSI = () => (state.stiff.from === 'section'
  ? { from: 'section', material: state.stiff.material, width_m: state.stiff.width * LS, thickness_m: state.stiff.thickness * LS, E_Pa: state.stiff.E * SU, yield_Pa: state.stiff.yield == null ? null : state.stiff.yield * SU, density_kg_m3: state.stiff.density, EI_relative: sectionEI(state.stiff) }
  : { from: 'ei' });

function curveData() {
  const c = $('fd-plot').dataset.curve;
  try { return c ? JSON.parse(c) : null; } catch { return null; }
}

$('export-csv').addEventListener('click', () => {
  const p = state.preset, s = state.s;
  const sections = [{
    title: 'Readouts (one row per model)',
    header: ['model', 'status', 'stable', 'handle_x_L', 'handle_y_L', 'dx_L', 'dy_L', 'rotation_rad', 'fx_EI/L2', 'fy_EI/L2', 'force_kind', 'stiffness_EI/L3', 'ux', 'uy', 'parasitic', 'axial_force_EI/L2', 'energy_EI/L', 'message', 'stress_max_Pa', 'stress_max_flexure', 'stress_max_at_L', 'safety_factor_min'],
    rows: readoutRows(),
  }];
  if (state.stiff.from === 'section') {
    sections.push({
      title: 'Bending stress per flexure (Pa at the steel scale, L = 30 mm; s from the flexure base in L)',
      header: ['model', 'flexure', 'stress_max_Pa', 'at_s_L', 'safety_factor'],
      rows: active().flatMap((m) => (results[m.id]?.readout?.stress ?? []).map((/** @type {any} */ x, /** @type {number} */ i) => [m.id, i + 1, x ? x.max * SU : '', x?.at ?? '', x?.sf ?? ''])),
    });
  }
  const fq = vib.frequencies();
  if (Object.keys(fq).length) {
    sections.push({
      title: 'Natural frequencies (Hz at the steel scale; the exact model with massless flexures)',
      header: ['model', 'f1_Hz', 'f2_Hz', 'f3_Hz', 'flexure_mass', 'note'],
      rows: Object.entries(fq).map(([id, f]) => [id, f?.hz?.[0] ?? '', f?.hz?.[1] ?? '', f?.hz?.[2] ?? '', f ? String(f.flexureMass) : '', f?.error ?? f?.message ?? (f ? '' : 'not computed (the vibration panel is closed or busy)')]),
    });
  }
  const c = curveData();
  if (c) {
    const curves = c.x ? { exact: c } : c;
    for (const [id, cv] of Object.entries(curves)) {
      sections.push({
        title: `Force–displacement, ${id} (${p.bootstrap ? 'x = mid-point y (L), y = drive reaction f_y' : 'x = handle displacement along the drag (L), y = force along it'} (EI/L²))`,
        header: ['x', 'force', 'stable', 'solid'],
        rows: cv.x.map((/** @type {number} */ x, /** @type {number} */ i) => [x, cv.y[i], String(cv.stable?.[i] ?? ''), String(cv.solid?.[i] ?? '')]),
      });
    }
  }
  const text = toCSV([
    'Flexlab stages & pivots (mechanisms.html)', `preset ${p.id}: ${p.label}`, `mode ${s.mode}, drag offset (${s.d[0]}, ${s.d[1]}) L`,
    'units: EI = L = 1 (lengths in L, forces in EI/L², stiffness in EI/L³, energy in EI/L)',
    `flexures: ${state.stiff.from === 'section' ? `section ${state.stiff.width * LS * 1000} × ${state.stiff.thickness * LS * 1000} mm, ${state.stiff.material}, E ${state.stiff.E * SU} Pa, yield ${state.stiff.yield == null ? 'none' : `${state.stiff.yield * SU} Pa`}, density ${state.stiff.density ?? 'none'} kg/m³ (EI = ${sectionEI(state.stiff)} × the preset's)` : 'EI from the preset'}`,
    `body masses (kg; inertia kg·m² about the centre of mass): ${masses().map((b, i) => `body ${i} ${b.m} / ${b.J}`).join(', ')}${state.masses ? '' : ' (the preset\u2019s defaults)'}`,
    `link #${encodeLink(linkState())}`,
  ], sections);
  download(new Blob([text], { type: 'text/csv' }), `flexlab-${p.id}.csv`);
  setText($('share-status'), 'CSV written.');
});

$('export-json').addEventListener('click', () => {
  const p = state.preset, s = state.s;
  const models = Object.fromEntries(active().map((m) => {
    const r = results[m.id];
    return [m.id, { scenario: scenarioFor(eff(), s, m.id, m.options), result: r?.result ?? null, released: r?.released ?? null, readout: r?.readout ?? null, error: r?.error || null }];
  }));
  const out = {
    flexlab: 'mechanisms.html', version: solver.version, link: `#${encodeLink(linkState())}`, state: linkState(), preset: p, models, curve: curveData(),
    stiffness: stiffSI(), masses: masses(),
    vibration: { hz_per_unit: HZ, note: 'modes(scenario): masses in kg, lengths in L = 30 mm, forces in EI/L²; frequency × hz_per_unit = Hz', jobs: vib.jobs(), frequencies_hz: vib.frequencies() },
  };
  download(new Blob([JSON.stringify(out, null, 1)], { type: 'application/json' }), `flexlab-${p.id}.json`);
  setText($('share-status'), 'JSON written.');
});

modeHint();
loadMaterials();
renderStiff();
if (!restoreFromHash()) choosePreset(state.preset.id);
