// Flexlab page: state, events and the solve/draw loop.
// The mechanics are in the wasm package; this file only moves numbers around.
import { SYSTEMS, mechToSolver, resultToNondim, fmt, show, fromDisplay, toDisplay, parseNumber } from './units.js';
import { PRESETS, DEFAULT_PRESET, presetById } from './presets.js';
import { createView, clampToWorld, ASPECT, VB_W, VB_H } from './draw.js';
import { MODELS } from './models.js';
import { createSolver } from './solver.js';
// the package, for the first picture's one solve in the page (the worker does every other)
import * as pagePkg from './pkg/flexlab.js';
import { createEditor, getPath } from './editor.js';
import { renderTipTable, renderComplianceTable } from './tables.js';
import * as M from './mechanism.js';
import { encodeState, decodeHash } from './share.js';
import { applyTheme, storedTheme, wireThemeSelect, effectiveTheme } from './theme.js';
// not needed for the first picture, loaded after it (dynamic import): the exports
// (export.js), the load-sweep plots and their worker (sweep-plots.js, plot.js, sweep.js)
let exportMod = null;
const loadExport = async () => (exportMod ??= await import('./export.js'));
let curvesOf = null; // from sweep-plots.js, once loaded

const $ = (id) => document.getElementById(id);
// DOM writes only when the value changes: an unchanged write is still a mutation (style,
// layout, paint, and for form controls Chromium's autofill re-scans every field of the page)
const setText = (e, t) => {
  if (e.textContent !== t) e.textContent = t;
};
const setAttr = (e, k, v) => {
  if (e.getAttribute(k) !== v) e.setAttribute(k, v);
};
const setProp = (e, k, v) => {
  if (e[k] !== v) e[k] = v;
};
const LOAD_KEYS = ['fx', 'fy', 'm'];
const INPUT_QUANTITY = { fx: 'force', fy: 'force', m: 'moment' };
const SOLVE_TIMEOUT_MS = 5000;

/**
 * The whole UI state, serialisable (JSON): what a URL hash would hold. Everything else in
 * `state` is derived or transient (results, drags, errors).
 */
function defaultUi() {
  const p = presetById(DEFAULT_PRESET);
  return {
    v: 1,
    preset: p.id,
    units: 'nondim',
    mech: p.mech(),
    visible: Object.fromEntries(MODELS.map((m) => [m.id, true])),
    ellipseScale: p.view.ellipseScale, // probe force magnitude for the ellipses, EI/L²
    forceScale: p.view.forceScale, // arrow length, L per EI/L²
    forceStep: keyStepFor(p.view), // EI/L² per arrow key press
    tensionMax: p.view.tensionMax,
    world: { ...p.view.world }, // the fixed world window, in L
    selected: 0, // selected pad (load panel, keyboard)
    editPoints: false, // drag routing points and probes instead of loads
    theme: storedTheme(), // 'auto' (system) | 'light' | 'dark'
    plots: { open: true, lambdaMax: 1.5 }, // load sweep: λ ∈ [0, lambdaMax] times the current loads
  };
}

function keyStepFor(view) {
  return M.niceStep((0.008 * (view.world.x1 - view.world.x0)) / view.forceScale);
}

const state = {
  ui: defaultUi(),
  sys: SYSTEMS.nondim,
  shownMech: null, // mechanism of the picture on screen (last good exact solve)
  models: {}, // id -> { raw (warm start), nd (drawing), key, stale, staleReason, outdated, ms }
  cold: true, // next solve without warm start (preset, units, structure)
  dirty: false,
  drag: null, // { kind: 'pad'|'route'|'probe', index, pointerId, offset, frame }
  track: null, // { pad, target: {x, y}, framesLeft, fails }
  error: null, // { text, path, whole, reason }
  notes: [],
  editNote: null,
  inFlight: false,
  ready: false,
  firstPicture: false,
  fitPending: null, // 'fit' (fit + scales) after the next good solve
  expandPending: false, // grow the window after an interaction if the shape left it
  busy: false,
  seed: null, // { key, q: {model: [q…]} } from a link: warm start of the next cold solve
  fromLink: false, // the state on screen came from the URL
};

// counters for the browser test: solve rounds must never exceed animation frames.
// `log`: the last LOG_CAP solve rounds, one record each: { seq, t (posted, ms since navigation),
// models: {id: worker solve ms}, solveMs (their sum), roundTripMs (posted -> handled),
// handleMs (result handling on the main thread: outcomes, panel, plots request), panel (the
// panel was updated: 'full' | 'partial' | null), drawMs (JS of the frame that drew it), ok }.
// `panelRenders` / `plotRenders` count the DOM updates of the panel (tables, editor) and plots.
const LOG_CAP = 1024;
const stats = {
  frames: 0, solveRounds: 0, solves: 0, lastSolveMs: 0, maxSolveMs: 0, lastRoundModels: 0, roundMs: [],
  log: [], panelRenders: 0, plotRenders: 0, firstShapeMs: null,
};
window.flexlabDebug = { state, stats };
const logRound = (rec) => {
  if (stats.log.length >= LOG_CAP) stats.log.shift();
  stats.log.push(rec);
};
let undrawn = null; // the log record of the last result handled and not drawn yet

// `?plots=0` turns the load-sweep plots off (no sweep worker): for measuring the core path
const PLOTS_ON = new URLSearchParams(location.search).get('plots') !== '0';

let view;
let editor;
let themeSelect = null;
let rafId = 0;
let solver = null;


const ui = () => state.ui;
const mech = () => state.ui.mech;

// ---------------------------------------------------------------- what a drag frame updates
//
// While the user drags (a pointer on a handle, or the handle still catching up with it), the
// drawing follows at frame rate; the panel (tables, load fields, editor) at most every
// PANEL_DRAG_INTERVAL_MS and the load-sweep plots at most every PLOTS_DRAG_INTERVAL_MS, and a
// part that is off screen not at all until the drag ends. When it ends everything is updated.
const PANEL_DRAG_INTERVAL_MS = 100;
const PLOTS_DRAG_INTERVAL_MS = 250;
const interacting = () => !!(state.drag || state.track || state.sliding);

/** A slider dragged with a pointer is an interaction too (until the pointer lets go). */
function wireSliding(sl) {
  sl.addEventListener('pointerdown', () => {
    state.sliding = true;
  });
  const end = () => {
    if (!state.sliding) return;
    state.sliding = false;
    schedule(); // the frame loop brings the deferred parts up to date
  };
  for (const t of ['pointerup', 'pointercancel', 'change', 'blur']) sl.addEventListener(t, end);
}
const panel = { timer: 0, last: -1e9, pending: false, partial: false };
const onScreen = new Map(); // element id -> intersects the viewport (IntersectionObserver)
const visibleNow = (id) => onScreen.get(id) !== false;

function observeVisibility(ids) {
  if (typeof IntersectionObserver !== 'function') return;
  const io = new IntersectionObserver((entries) => {
    for (const e of entries) {
      const was = visibleNow(e.target.id);
      onScreen.set(e.target.id, e.isIntersecting);
      // scrolled into view mid-drag: bring it up to date
      if (e.isIntersecting && !was && interacting()) {
        if (e.target.id === 'plots') {
          if (sweep.deferred) requestSweep();
          renderPlots();
        } else panelUpdate();
      }
    }
  });
  for (const id of ids) if ($(id)) io.observe($(id));
}

/** After a solve result: the panel now, or (dragging) throttled. Returns what was rendered. */
function panelUpdate() {
  if (!interacting()) {
    renderPanel();
    return 'full';
  }
  panel.pending = true;
  if (panel.timer) return null;
  const wait = panel.last + PANEL_DRAG_INTERVAL_MS - performance.now();
  if (wait > 0) {
    panel.timer = setTimeout(() => {
      panel.timer = 0;
      if (panel.pending) panelUpdate();
    }, wait);
    return null;
  }
  renderPanel({ lazy: true });
  return 'partial';
}

/** The drag is over: whatever waited is brought up to date (called from the frame loop). */
function flushDeferred() {
  if (panel.pending || panel.partial || state.inputsStale) {
    if (state.inputsStale) syncLoadInputs();
    renderPanel();
  }
  if (plotsDeferred) renderPlots();
  if (sweep.deferred) requestSweep();
}

// ---------------------------------------------------------------- pads (load handles)

const isTip = (mm, p) => p.segment === mm.segments.length - 1 && p.at[0] === 0 && p.at[1] === 0;

function padName(mm, pad, i) {
  if (isTip(mm, pad.point) && mm.probes.length <= 1 && mm.loads.length <= 1) return 'Tip';
  if (pad.probe != null) return `Pad ${pad.probe + 1}`;
  return `Load ${pad.load + 1}`;
}

function pointText(mm, p) {
  const s = state.sys;
  const where = p.segment < 0 ? 'base' : `segment ${p.segment}`;
  return `${where} at (${show(s, 'length', p.at[0], 3)}, ${show(s, 'length', p.at[1], 3)}) ${s.length.unit}`;
}

/** The load of pad i in mech (created, zero, if the pad has none yet). */
function padLoad(mm, i, create) {
  const pad = M.padList(mm)[i];
  if (!pad) return null;
  if (pad.load != null) return mm.loads[pad.load];
  if (!create) return null;
  const l = { segment: pad.point.segment, at: [...pad.point.at], force: [0, 0], moment: 0 };
  mm.loads.push(l);
  return l;
}

function selectedLoadValues() {
  const l = padLoad(mech(), ui().selected, false);
  return { fx: l ? l.force[0] : 0, fy: l ? l.force[1] : 0, m: l ? l.moment : 0 };
}

function setSelectedLoad(partial) {
  const l = padLoad(mech(), ui().selected, true);
  if (!l) return;
  if ('fx' in partial) l.force[0] = partial.fx;
  if ('fy' in partial) l.force[1] = partial.fy;
  if ('m' in partial) l.moment = partial.m;
}

// ---------------------------------------------------------------- solve

const modelKey = () => `${state.sys.id}|${M.structureKey(mech())}`;

/**
 * Start one solve round (every shown model once, the exact always, first) for the requested
 * mechanism, warm-started from the last good result of each model. If the exact model fails
 * the whole picture is kept. At most one round is in flight; the frame loop starts the next.
 */
function startSolve() {
  stats.solveRounds++;
  const mm = M.clone(mech());
  const sys = state.sys;
  const key = modelKey();
  const cold = state.cold;
  state.cold = false;
  const extra = M.padList(mm).filter((p) => p.probe == null).map((p) => ({ segment: p.point.segment, at: [...p.point.at] }));
  // a state restored from a link starts from the equilibria it was saved with (same branch)
  const seed = cold && state.seed?.key === key ? state.seed.q : null;
  state.seed = null;
  // the page's first round solves the exact model alone (the cheap critical one: the first
  // picture), the next frame the other models (the exact one warm, at once)
  const quick = !state.firstPicture && !seed && !state.quickDone;
  state.quickDone = true;
  const jobs = MODELS.filter((m) => m.id === 'exact' || (!quick && ui().visible[m.id])).map((m) => {
    const e = state.models[m.id];
    const warm = !cold && e?.raw && e.key === key && !e.outdated;
    return {
      id: m.id,
      scenario: mechToSolver(sys, mm, m.id, m.options, extra),
      previous: warm ? { model: e.raw.model, state: e.raw.state } : seed?.[m.id] ? { model: m.id, state: { q: seed[m.id] } } : undefined,
      critical: m.id === 'exact',
    };
  });
  stats.solves += jobs.length;
  stats.lastRoundModels = jobs.length;
  const t0 = performance.now();
  const rec = { seq: stats.solveRounds, t: t0, models: {}, solveMs: 0, roundTripMs: null, handleMs: null, panel: null, drawMs: null, ok: false };
  let h0 = 0;
  state.inFlight = true;
  const busyTimer = setTimeout(() => {
    state.busy = true;
    $('view').setAttribute('aria-busy', 'true');
    renderBadges();
  }, 250);
  solver
    .run(jobs, { inPage: quick && !state.fromLink })
    .then(
      (outcomes) => {
        h0 = performance.now();
        for (const o of outcomes) {
          rec.models[o.id] = o.ms;
          rec.solveMs += o.ms || 0;
        }
        return applyOutcomes(outcomes, mm, sys, key, quick);
      },
      (e) => {
        h0 = performance.now();
        // timeout (the worker has been restarted) or a broken worker: keep the picture
        const text = e?.message ?? String(e);
        for (const m of MODELS) {
          const en = state.models[m.id];
          if (en) Object.assign(en, { stale: true, staleReason: 'timed out' });
        }
        state.error = { text: `Exact: ${text}`, path: null, whole: true, reason: 'timed out' };
        state.cold = true;
        if (!state.firstPicture && state.fromLink) linkFailed(`the link's scenario could not be solved (${text})`);
        return false;
      },
    )
    .then((ok) => {
      stats.lastSolveMs = performance.now() - t0;
      stats.maxSolveMs = Math.max(stats.maxSolveMs, stats.lastSolveMs);
      stats.roundMs.push(Math.round(stats.lastSolveMs * 100) / 100);
      if (stats.roundMs.length > 240) stats.roundMs.shift();
      state.inFlight = false;
      clearTimeout(busyTimer);
      state.busy = false;
      $('view').removeAttribute('aria-busy');
      if (state.track) state.track.fails = ok ? 0 : state.track.fails + 1;
      // the first round was the exact model alone (the first picture): the others right
      // after it is drawn (the frame loop starts them in the next frame)
      if (quick && ok) state.followUp = true;
      // (the first picture's panel waits for the other models, right after: a cheaper first frame)
      rec.panel = quick && ok ? null : panelUpdate();
      if (interacting()) movePlotMarks();
      else renderPlots();
      schedule();
      rec.ok = !!ok;
      rec.roundTripMs = performance.now() - t0;
      rec.handleMs = performance.now() - h0;
      logRound(rec);
      undrawn = rec;
    });
}

const pathOf = (text) => /^([A-Za-z_][\w.[\]]*): /.exec(text)?.[1] ?? null;

function applyOutcomes(outcomes, mm, sys, key, quick = false) {
  if (sys !== state.sys) return true; // units switched meanwhile: a new cold solve is queued
  const failures = [];
  const notes = [];
  const markStale = (id, reason) => {
    const e = state.models[id];
    if (e) Object.assign(e, { stale: true, staleReason: reason });
  };
  for (const o of outcomes) {
    const m = MODELS.find((x) => x.id === o.id);
    let failure = o.ok ? null : o.error;
    let reason = o.reason;
    let nd = null;
    if (o.ok) {
      nd = resultToNondim(sys, o.result);
      const t = nd.tip;
      if (!t || ![t.x, t.y, t.angle].every(Number.isFinite)) {
        failure = 'the solver returned a non-finite tip pose';
        reason = 'not converged';
      }
    }
    if (failure) {
      if (reason === 'skipped') continue;
      failures.push({ model: m, text: failure, reason });
      markStale(m.id, reason);
      if (m.id === 'exact') for (const x of MODELS) markStale(x.id, reason);
      continue;
    }
    // the probes the page added at load points that are not probes (drag tracking, plots)
    nd.extraProbes = nd.probes.slice(mm.probes.length);
    nd.probes = nd.probes.slice(0, mm.probes.length);
    state.models[m.id] = { raw: o.result, nd, key, stale: false, outdated: false, ms: o.ms };
    if (o.result.message) notes.push({ model: m.short, text: o.result.message });
  }
  const exactOk = !failures.some((f) => f.model.id === 'exact');
  if (exactOk) {
    state.shownMech = mm;
    for (const m of MODELS) {
      if (!ui().visible[m.id] && state.models[m.id]) state.models[m.id].outdated = true;
    }
  }
  if (failures.length) {
    const text = failures.map((f) => `${f.model.short}: ${f.text}`).join(' · ');
    state.error = { text, path: pathOf(failures[0].text), whole: !exactOk, reason: failures[0].reason };
  } else {
    state.error = null;
  }
  const grouped = new Map();
  for (const n of notes) grouped.set(n.text, [...(grouped.get(n.text) ?? []), n.model]);
  if (exactOk) state.notes = [...grouped].map(([text, who]) => `${who.join(', ')}: ${text}`);
  if (exactOk && !state.drag) {
    if (state.fitPending) {
      fitView({ scales: state.fitPending === 'fit+scales' });
      state.fitPending = null;
    } else if (state.expandPending) {
      expandView();
      state.expandPending = false;
    }
  }
  if (!state.firstPicture && exactOk) state.firstPicture = true;
  // ready (for the tests): the first picture with every shown model
  if (exactOk && !quick && document.body.dataset.ready !== 'true') document.body.dataset.ready = 'true';
  if (exactOk && !quick) requestSweep();
  else if (!state.firstPicture && state.fromLink) linkFailed(`the link's scenario could not be solved (${failures[0]?.text ?? 'no result'})`);
  return exactOk;
}

// ---------------------------------------------------------------- the world window

function contentBox() {
  const mm = state.shownMech ?? mech();
  const pts = [];
  for (const p of M.undeformedPoses(mm)) pts.push([p.start.x, p.start.y], [p.end.x, p.end.y]);
  for (const m of MODELS) {
    const nd = state.models[m.id]?.nd;
    if (!nd || !ui().visible[m.id] || state.models[m.id].stale) continue;
    for (const s of nd.segments) s.shape.x.forEach((x, i) => pts.push([x, s.shape.y[i]]));
  }
  const ex = state.models.exact?.nd;
  if (ex?.tendon) ex.tendon.path.x.forEach((x, i) => pts.push([x, ex.tendon.path.y[i]]));
  if (ex) for (const p of mm.probes) { const w = M.pointWorld(mm, ex.segments, p); if (w) pts.push(w); }
  return M.bbox(pts);
}

function setWorld(win) {
  ui().world = win;
  view.setWorld(win);
}

/** Fit the window to the mechanism; with scales, also pick arrow, key-step and ellipse scales. */
function fitView({ scales = false } = {}) {
  const box = contentBox();
  if (!box) return;
  const W0 = ui().world.x1 - ui().world.x0;
  const win = M.fitWindow(box, ASPECT, 0.12);
  const W = win.x1 - win.x0;
  const ex = state.models.exact?.nd;
  const maj = Math.max(0, ...(ex?.probes ?? []).map((p) => Math.abs(p.ellipse?.major ?? 0)).filter(Number.isFinite));
  if (scales && maj > 0) {
    ui().ellipseScale = M.niceStep((0.15 * W) / maj);
    ui().forceStep = M.niceStep((0.01 * W) / maj);
    ui().forceScale = Number(((0.008 * W) / ui().forceStep).toPrecision(3));
    syncEllipseSlider();
  } else {
    // keep the arrows the same size on screen
    ui().forceScale = Number((ui().forceScale * (W / W0)).toPrecision(3));
  }
  setWorld(win);
}

/** Largest major compliance over the probes of the shown models. */
function maxMajor() {
  let m = 0;
  for (const x of MODELS) {
    if (!ui().visible[x.id]) continue;
    for (const p of state.models[x.id]?.nd?.probes ?? []) {
      const v = Math.abs(p.ellipse?.major ?? 0);
      if (Number.isFinite(v)) m = Math.max(m, v);
    }
  }
  return m;
}

/**
 * After an interaction: grow the window (never shrink) if the shapes left it, and shrink the
 * ellipse scale if an ellipse became larger than the window (e.g. a new probe at a fingertip).
 */
function expandView() {
  const W = ui().world.x1 - ui().world.x0;
  const maj = maxMajor();
  if (maj * ui().ellipseScale > 0.6 * W) {
    ui().ellipseScale = M.niceStep((0.15 * W) / maj);
    syncEllipseSlider();
    state.editNote = [state.editNote, 'ellipse size reduced to fit the view'].filter(Boolean).join('; ');
  }
  const box = contentBox();
  const w = ui().world;
  const tol = 1e-3 * (w.x1 - w.x0);
  if (!box || M.contains(w, box, tol)) return;
  const u = { x0: Math.min(w.x0, box.x0), x1: Math.max(w.x1, box.x1), y0: Math.min(w.y0, box.y0), y1: Math.max(w.y1, box.y1) };
  setWorld(M.fitWindow(u, ASPECT, 0.04));
}

// ---------------------------------------------------------------- frame loop

function schedule() {
  if (!rafId) rafId = requestAnimationFrame(frame);
}

function frame() {
  rafId = 0;
  stats.frames++;
  if (!state.ready) return;
  if (!state.inFlight && solver) {
    if (state.track) trackStep();
    if (state.dirty) {
      state.dirty = false;
      startSolve();
    }
  }
  const t0 = performance.now();
  render();
  const rec = undrawn;
  undrawn = null;
  if (rec) rec.drawMs = performance.now() - t0;
  if (stats.firstShapeMs == null && state.models.exact?.nd && state.shownMech) {
    stats.firstShapeMs = performance.now();
    performance.mark?.('flexlab:first-shape');
  }
  if (state.followUp && !state.inFlight) {
    state.followUp = false;
    state.dirty = true;
  }
  if (!interacting()) flushDeferred();
  if (!state.inFlight && (state.dirty || state.track)) schedule();
}

/** World position of a point in the picture (exact model), or of the undeformed chain. */
function pictureSegments(mm) {
  return state.models.exact?.nd?.segments ?? M.undeformedPoses(mm);
}

/**
 * While dragging a pad handle: move its load so that the arrow head (exact point + s·F)
 * follows the pointer. One Newton step per frame on head(F) = target with the Jacobian C + s·I,
 * C the exact model's compliance at that point (a damped fixed-point step as a fallback).
 */
function trackStep() {
  const tr = state.track;
  const ex = state.models.exact?.nd;
  const mm = state.shownMech;
  const pads = mm ? M.padList(mm) : [];
  const pad = pads[tr.pad];
  if (!ex || !pad || tr.fails > 8) {
    state.track = null;
    return;
  }
  const s = ui().forceScale;
  const W = ui().world.x1 - ui().world.x0;
  const F = pad.load != null ? mm.loads[pad.load].force : [0, 0];
  const a = M.pointWorld(mm, ex.segments, pad.point);
  const rx = tr.target.x - (a[0] + s * F[0]);
  const ry = tr.target.y - (a[1] + s * F[1]);
  if (Math.hypot(rx, ry) < 8e-5 * W) {
    if (!state.drag && --tr.framesLeft <= 0) state.track = null;
    return;
  }
  const probe = pad.probe != null ? ex.probes[pad.probe] : ex.extraProbes?.[pads.slice(0, tr.pad).filter((p) => p.probe == null).length];
  const C = probe?.compliance;
  let dx;
  let dy;
  if (C && ex.stable !== false && C.flat().every(Number.isFinite)) {
    const A = C[0][0] + s, b = 0.5 * (C[0][1] + C[1][0]), d = C[1][1] + s;
    const det = A * d - b * b;
    if (det > 1e-12 * (A * d) && A > 0) {
      dx = (d * rx - b * ry) / det;
      dy = (A * ry - b * rx) / det;
    }
  }
  if (dx === undefined) {
    dx = (0.5 * rx) / s;
    dy = (0.5 * ry) / s;
  }
  const damp = 0.5 ** tr.fails;
  const n = Math.hypot(dx, dy) * damp;
  const maxStep = (0.16 * W) / s;
  const lim = n > maxStep ? maxStep / n : 1;
  const l = padLoad(mech(), tr.pad, true);
  l.force = [F[0] + dx * damp * lim, F[1] + dy * damp * lim];
  state.dirty = true;
  state.inputsStale = true; // the load fields follow with the panel (throttled while dragging)
  if (!state.drag) tr.framesLeft--;
  if (tr.framesLeft <= 0) state.track = null;
}

// ---------------------------------------------------------------- rendering

function padsForView(mm, segs) {
  const sys = state.sys;
  const pads = M.padList(mm);
  const single = pads.length === 1;
  return pads.map((pad, i) => {
    const f = M.frameOf(mm, segs, pad.point.segment);
    const anchor = f ? M.framePoint(f, pad.point.at) : [0, 0];
    const load = pad.load != null ? mm.loads[pad.load] : null;
    const F = load ? Math.hypot(load.force[0], load.force[1]) : 0;
    const name = padName(mm, pad, i);
    const tip = isTip(mm, pad.point);
    const fx = load ? load.force[0] : 0, fy = load ? load.force[1] : 0;
    return {
      anchor,
      angle: f?.angle ?? 0,
      load,
      selected: i === ui().selected && !single,
      id: tip && name === 'Tip' ? 'tip-handle' : `pad-handle-${i}`,
      forceLabel: single ? `α = ${fmt(F, 2)}` : `${name}: ${show(sys, 'force', F, sys.id === 'nondim' ? 3 : 2)}`,
      momentLabel: `m = ${show(sys, 'moment', load?.moment ?? 0, sys.id === 'nondim' ? 3 : 1)} ${sys.moment.unit}`,
      label:
        `${name === 'Tip' ? 'Tip' : name} force handle` +
        `${pad.probe != null && name !== 'Tip' ? ` (${pointText(mm, pad.point)})` : ''}: ` +
        `fx ${show(sys, 'force', fx)}, fy ${show(sys, 'force', fy)} ${sys.force.unit}`,
    };
  });
}

function render() {
  const mm = state.shownMech ?? mech();
  const segs = pictureSegments(mm);
  const ex = state.models.exact?.nd;
  const route = (mm.tendon?.route ?? []).map((p) => M.pointWorld(mm, segs, p));
  const probes = mm.probes.map((p) => M.pointWorld(mm, segs, p));
  view.render({
    sys: state.sys,
    mech: mm,
    undeformed: M.undeformedPoses(mm),
    visible: ui().visible,
    ellipseScale: ui().ellipseScale,
    forceScale: ui().forceScale,
    momentRange: 20 * Math.PI * ui().forceStep,
    models: state.models,
    pads: padsForView(mm, segs),
    editPoints: ui().editPoints && !!ex,
    route,
    probes,
    pointLabels: {
      route: (mm.tendon?.route ?? []).map((p, i) => `Tendon routing point ${i + 1} (${pointText(mm, p)})`),
      probe: mm.probes.map((p, i) => `Probe ${i + 1} (${pointText(mm, p)})`),
    },
    drag: state.drag,
  });
  scheduleHash();
}

function renderBadges() {
  const out = [];
  if (state.busy) out.push('<span class="badge busy" data-testid="busy">solving…</span>');
  if (state.error?.whole) {
    const why = { 'not converged': 'no equilibrium found', 'timed out': 'solver timed out' }[state.error.reason] ?? 'input rejected';
    out.push(`<span class="badge bad">⚠ ${why}: last good picture shown</span>`);
  }
  for (const m of MODELS) {
    if (state.error?.whole) break;
    const e = state.models[m.id];
    if (!e?.nd || !ui().visible[m.id]) continue;
    if (e.stale) out.push(`<span class="badge bad">⚠ ${m.short}: ${e.staleReason ?? 'failed'}, last good shape</span>`);
    else if (e.nd.stable === false) out.push(`<span class="badge bad">⚠ ${m.short}: unstable equilibrium</span>`);
  }
  const ex = state.models.exact;
  if (ex?.nd && !ex.stale && ex.nd.stable !== false) out.unshift('<span class="badge good">exact: stable</span>');
  const html = out.join('');
  const box = $('badges');
  if (box.innerHTML !== html) box.innerHTML = html;
}

function probeLabels(mm) {
  const pads = M.padList(mm);
  return mm.probes.map((p, j) => {
    const hasLoad = pads[j]?.load != null;
    return `Probe ${j + 1} · ${pointText(mm, p)}${hasLoad ? ' · loaded pad' : ''}`;
  });
}

/**
 * The panel: load readouts, messages, tables, pad select, tendon, editor. `lazy` (during a
 * drag): the tables and the editor only if they are on screen (the rest waits for the end).
 */
function renderPanel({ lazy = false, light = false } = {}) {
  clearTimeout(panel.timer);
  panel.timer = 0;
  panel.pending = false;
  panel.last = performance.now();
  stats.panelRenders++;
  const skipTables = light || (lazy && !visibleNow('results'));
  const skipEditor = light || (lazy && !visibleNow('editor'));
  panel.partial = lazy; // e.g. the preset buttons wait for the end of the drag
  if (lazy && state.inputsStale) syncLoadInputs();
  const sys = state.sys;
  const L = selectedLoadValues();
  setText($('alpha'), fmt(Math.hypot(L.fx, L.fy), 3));
  setText($('beta'), fmt(L.m, 3));
  const msg = $('message');
  if (state.error) {
    setProp(msg, 'hidden', false);
    const lead = !state.error.whole
      ? 'Some models failed (their last good shapes are shown faded). '
      : state.error.reason === 'not converged'
        ? 'No equilibrium found — showing the last good picture. '
        : state.error.reason === 'timed out'
          ? 'The solver took too long — showing the last good picture. '
          : state.error.reason === 'parse'
            ? ''
            : 'Solver rejected the input — showing the last good picture. ';
    setText(msg, lead + state.error.text);
  } else {
    setProp(msg, 'hidden', true);
    setText(msg, '');
  }
  editor.jsonSolverError(state.error?.whole && state.error.reason === 'input rejected' ? state.error.text : null);
  // the load panel inputs point at the selected pad's load
  const selLoad = M.padList(mech())[ui().selected];
  const li = selLoad?.load;
  const paths = { fx: li != null ? `loads[${li}].force[0]` : '', fy: li != null ? `loads[${li}].force[1]` : '', m: li != null ? `loads[${li}].moment` : '' };
  const errPath = state.error?.path ?? null;
  for (const k of LOAD_KEYS) {
    const inp = $(`in-${k}`);
    setAttr(inp, 'data-path', paths[k]);
    const invalid = inp.dataset.parseError === '1' || (errPath && paths[k] && errPath === paths[k]);
    setAttr(inp, 'aria-invalid', invalid ? 'true' : 'false');
  }
  const tIn = $('in-tension');
  setAttr(tIn, 'aria-invalid', tIn.dataset.parseError === '1' || errPath === 'tendon.tension' ? 'true' : 'false');
  setText($('note'), [state.editNote, ...(state.notes ?? [])].filter(Boolean).join(' · '));
  if (!skipTables) {
    renderTipTable($('table-body'), { sys, models: state.models, visible: ui().visible });
    const mm = state.shownMech ?? mech();
    renderComplianceTable($('compliance-body'), { sys, models: state.models, visible: ui().visible, probeLabels: probeLabels(mm) });
  }
  renderBadges();
  if (!lazy) renderPresetsPressed(); // a drag changes no preset button
  renderKeyStep();
  renderPadSelect();
  renderTendon();
  if (!skipEditor) editor.render(mech(), sys, errPath);
}

function renderKeyStep() {
  const sys = state.sys;
  const v = show(sys, 'force', ui().forceStep, 4);
  const t = `, ±${v.includes('.') && !v.includes('e') ? v.replace(/0+$/, '').replace(/\.$/, '') : v} ${sys.force.unit} per press`;
  if ($('key-step').textContent !== t) $('key-step').textContent = t;
}

function renderPresetsPressed() {
  const cur = JSON.stringify(mech());
  for (const p of PRESETS) {
    const on = JSON.stringify(p.mech()) === cur;
    const b = $(`preset-${p.id}`);
    if (b.getAttribute('aria-pressed') !== String(on)) b.setAttribute('aria-pressed', on ? 'true' : 'false');
  }
}

function renderPadSelect() {
  const mm = mech();
  const pads = M.padList(mm);
  if (ui().selected >= pads.length) ui().selected = Math.max(0, pads.length - 1);
  const sel = $('load-target');
  const html = pads
    .map((p, i) => `<option value="${i}">${padName(mm, p, i)} (${p.point.segment < 0 ? 'base' : `segment ${p.point.segment}`})</option>`)
    .join('');
  if (sel.dataset.html !== html) {
    sel.innerHTML = html;
    sel.dataset.html = html;
  }
  // (setting a select's value, even unchanged, makes Chromium's autofill re-scan the page)
  setProp(sel, 'value', String(ui().selected));
  const name = pads[ui().selected] ? padName(mm, pads[ui().selected], ui().selected) : null;
  setText($('load-title'), !name ? 'Loads' : name === 'Tip' ? 'Tip load' : `Load at ${name.toLowerCase()}`);
  setProp($('pad-select-field'), 'hidden', pads.length <= 1);
  const none = pads.length === 0;
  for (const k of LOAD_KEYS) setProp($(`in-${k}`), 'disabled', none);
  setProp($('m-slider'), 'disabled', none);
}

function renderTendon() {
  const t = mech().tendon;
  const sys = state.sys;
  const sl = $('tension-slider');
  const inp = $('in-tension');
  setProp($('no-tendon'), 'hidden', !!t);
  setProp($('tension-help'), 'hidden', !t);
  setProp($('tension-fields'), 'hidden', !t);
  const max = Math.max(ui().tensionMax, t?.tension ?? 0);
  if (sl.max !== String(max)) sl.max = String(max);
  if (t && Number.isFinite(t.tension) && document.activeElement !== sl) setProp(sl, 'value', String(t.tension));
  setAttr(sl, 'aria-valuetext', t ? `${show(sys, 'force', t.tension)} ${sys.force.unit}` : 'no tendon');
  if (!(document.activeElement === inp && inp.dataset.editing === '1')) {
    const v = t ? String(Number(toDisplay(sys, 'force', t.tension).toPrecision(7))) : '';
    if (inp.value !== v) inp.value = v;
    delete inp.dataset.parseError;
  }
}

// ---------------------------------------------------------------- inputs

function inputText(k) {
  const v = toDisplay(state.sys, INPUT_QUANTITY[k], selectedLoadValues()[k]);
  if (!Number.isFinite(v)) return String(v);
  return String(Number(v.toPrecision(9)));
}

/** Write the selected load into the inputs, except one the user is typing in. */
function syncLoadInputs() {
  state.inputsStale = false;
  const L = selectedLoadValues();
  for (const k of LOAD_KEYS) {
    const inp = $(`in-${k}`);
    if (document.activeElement === inp && inp.dataset.editing === '1') continue;
    setProp(inp, 'value', inputText(k));
    delete inp.dataset.parseError;
  }
  const sl = $('m-slider');
  const range = 20 * Math.PI * ui().forceStep;
  if (sl.max !== String(range)) {
    sl.min = String(-range);
    sl.max = String(range);
    sl.step = String(range / 1250);
  }
  if (Number.isFinite(L.m)) setProp(sl, 'value', String(L.m));
  setAttr(sl, 'aria-valuetext', `${show(state.sys, 'moment', L.m)} ${state.sys.moment.unit}`);
}

/**
 * An interaction (drag, slider, typed value) has ended: once the picture is up to date, grow
 * the window if the mechanism left it. Never re-solves by itself.
 */
function interactionEnded() {
  state.expandPending = true;
  if (!state.inFlight && !state.dirty && !state.track && !state.fitPending && !state.drag && state.firstPicture) {
    state.expandPending = false;
    expandView();
    renderPanel();
    render();
  }
}

function requestSolve() {
  state.dirty = true;
  schedule();
}

/** Apply an edit to the requested mechanism and solve it. */
function edit(mutate, { structural = false, fit = false, cold = false } = {}) {
  const note = mutate(mech());
  state.editNote = typeof note === 'string' ? note : null;
  if (structural || cold) state.cold = true;
  // a structural edit makes it a custom mechanism: the next preset brings its own view
  if (structural || fit) ui().preset = null;
  if (fit) state.fitPending = 'fit+scales';
  else state.expandPending = true;
  state.track = null;
  syncLoadInputs();
  renderPanel();
  requestSolve();
}

let srTimer = 0;
function announce(text) {
  clearTimeout(srTimer);
  srTimer = setTimeout(() => {
    const s = state.sys;
    const L = selectedLoadValues();
    $('sr-status').textContent =
      text ??
      `fx ${show(s, 'force', L.fx)}, fy ${show(s, 'force', L.fy)} ${s.force.unit}, m ${show(s, 'moment', L.m)} ${s.moment.unit}`;
  }, 400);
}

function wireLoadInputs() {
  for (const k of LOAD_KEYS) {
    const inp = $(`in-${k}`);
    inp.addEventListener('input', () => {
      inp.dataset.editing = '1';
      const p = parseNumber(inp.value);
      if (p.ok) {
        delete inp.dataset.parseError;
        setSelectedLoad({ [k]: fromDisplay(state.sys, INPUT_QUANTITY[k], p.value) });
        state.track = null;
        requestSolve();
      } else {
        inp.dataset.parseError = '1';
      }
      renderPanel();
    });
    const commit = () => {
      const p = parseNumber(inp.value);
      if (!p.ok) {
        inp.dataset.parseError = '1';
        state.error = { text: `${k} ${p.reason}`, path: null, whole: true, reason: 'parse' };
        renderPanel();
        return;
      }
      delete inp.dataset.editing;
    };
    inp.addEventListener('change', commit);
    inp.addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter') {
        commit();
        const p = parseNumber(inp.value);
        const v = p.ok ? fromDisplay(state.sys, INPUT_QUANTITY[k], p.value) : NaN;
        if (p.ok && !Object.is(v, selectedLoadValues()[k])) {
          setSelectedLoad({ [k]: v });
          requestSolve();
        }
        interactionEnded();
      } else if (ev.key === 'ArrowUp' || ev.key === 'ArrowDown') {
        ev.preventDefault();
        const base = k === 'm' ? ui().forceStep / 2 : ui().forceStep;
        const step = base * (ev.shiftKey ? 10 : ev.altKey ? 0.1 : 1);
        const cur = Number.isFinite(selectedLoadValues()[k]) ? selectedLoadValues()[k] : 0;
        setSelectedLoad({ [k]: cur + (ev.key === 'ArrowUp' ? step : -step) });
        delete inp.dataset.editing;
        inp.value = inputText(k);
        delete inp.dataset.parseError;
        state.track = null;
        state.expandPending = true;
        syncLoadInputs();
        requestSolve();
      }
    });
    inp.addEventListener('blur', () => {
      if (inp.dataset.parseError !== '1') {
        delete inp.dataset.editing;
        inp.value = inputText(k);
      }
    });
  }
  const sl = $('m-slider');
  wireSliding(sl);
  sl.addEventListener('input', () => {
    setSelectedLoad({ m: Number(sl.value) });
    state.track = null;
    syncLoadInputs();
    panelUpdate();
    requestSolve();
  });
  sl.addEventListener('change', interactionEnded);
  $('load-target').addEventListener('change', (ev) => {
    selectPad(Number(ev.target.value));
  });
}

function selectPad(i) {
  if (ui().selected === i) return;
  ui().selected = i;
  for (const k of LOAD_KEYS) delete $(`in-${k}`).dataset.editing;
  syncLoadInputs();
  renderPanel();
  render();
  renderPlots();
}

function wireTendon() {
  const sl = $('tension-slider');
  wireSliding(sl);
  sl.addEventListener('input', () => {
    if (!mech().tendon) return;
    mech().tendon.tension = Number(sl.value);
    state.track = null;
    renderTendon();
    requestSolve();
  });
  sl.addEventListener('change', () => {
    interactionEnded();
    announce(`tendon tension ${show(state.sys, 'force', mech().tendon?.tension ?? 0)} ${state.sys.force.unit}`);
  });
  const inp = $('in-tension');
  inp.addEventListener('input', () => {
    inp.dataset.editing = '1';
    const p = parseNumber(inp.value);
    if (!p.ok || !mech().tendon) {
      inp.dataset.parseError = '1';
      renderPanel();
      return;
    }
    delete inp.dataset.parseError;
    mech().tendon.tension = fromDisplay(state.sys, 'force', p.value);
    requestSolve();
    renderPanel();
  });
  inp.addEventListener('keydown', (ev) => {
    if (ev.key === 'Enter') {
      delete inp.dataset.editing;
      interactionEnded();
    } else if ((ev.key === 'ArrowUp' || ev.key === 'ArrowDown') && mech().tendon) {
      ev.preventDefault();
      const step = 0.05 * (ev.shiftKey ? 10 : ev.altKey ? 0.1 : 1);
      const t = mech().tendon;
      t.tension = Math.max(0, Number((t.tension + (ev.key === 'ArrowUp' ? step : -step)).toPrecision(10)));
      delete inp.dataset.editing;
      state.expandPending = true;
      renderTendon();
      requestSolve();
    }
  });
  inp.addEventListener('blur', () => {
    if (inp.dataset.parseError !== '1') delete inp.dataset.editing;
    renderTendon();
  });
}

// ---------------------------------------------------------------- handles on the drawing

function handleOf(ev) {
  const h = ev.target.closest?.('.handle');
  return h && $('view').contains(h) ? h : null;
}

/** Are the pads of the picture those of the requested mechanism (same points, same order)? */
function samePads() {
  const a = M.padList(state.shownMech), b = M.padList(mech());
  return a.length === b.length && a.every((p, i) => M.samePoint(p.point, b[i].point));
}

function padHead(i) {
  const mm = state.shownMech;
  const ex = state.models.exact?.nd;
  const pad = M.padList(mm)[i];
  const a = M.pointWorld(mm, ex.segments, pad.point);
  const F = pad.load != null ? mm.loads[pad.load].force : [0, 0];
  return { x: a[0] + ui().forceScale * F[0], y: a[1] + ui().forceScale * F[1] };
}

/** The point list and index behind a route/probe handle, in the requested mechanism. */
function editablePoint(kind, i) {
  return kind === 'route' ? mech().tendon?.route[i] : mech().probes[i];
}

/** Move a route point / probe to local coordinates `at` (a probe's load moves with it). */
function movePoint(kind, i, at) {
  const p = editablePoint(kind, i);
  if (!p) return;
  const before = { segment: p.segment, at: [...p.at] };
  p.at = [M.round4(at[0]), M.round4(at[1])];
  if (kind === 'probe') for (const l of mech().loads) if (M.samePoint(l, before)) l.at = [...p.at];
  requestSolve();
}

function wireHandles() {
  const svg = $('view');
  svg.addEventListener('pointerdown', (ev) => {
    const h = handleOf(ev);
    if (!h || (ev.pointerType === 'mouse' && ev.button !== 0)) return;
    const p = view.clientToWorld(ev.clientX, ev.clientY);
    if (!p || !state.models.exact?.nd || !state.shownMech) return;
    ev.preventDefault();
    h.focus({ preventScroll: true });
    h.setPointerCapture(ev.pointerId);
    const kind = h.dataset.kind;
    const i = Number(h.dataset.index);
    if (kind === 'pad' && !samePads()) return; // the picture is of another mechanism (its last solve failed)
    if (kind === 'pad') {
      selectPad(i);
      const head = padHead(i);
      state.drag = { kind, index: i, pointerId: ev.pointerId, offset: { x: head.x - p.x, y: head.y - p.y } };
      state.track = { pad: i, target: clampToWorld(ui().world, head), framesLeft: 60, fails: 0 };
    } else {
      const pt = kind === 'route' ? state.shownMech.tendon?.route[i] : state.shownMech.probes[i];
      if (!pt) return;
      const f = M.frameOf(state.shownMech, state.models.exact.nd.segments, pt.segment);
      const w = M.framePoint(f, pt.at);
      // the point's frame is frozen for the drag: the point follows the pointer in it
      state.drag = { kind, index: i, pointerId: ev.pointerId, offset: { x: w[0] - p.x, y: w[1] - p.y }, frame: { ...f } };
    }
    schedule();
  });
  svg.addEventListener('pointermove', (ev) => {
    const d = state.drag;
    if (!d || ev.pointerId !== d.pointerId) return;
    // (the drawing does not move during a drag: no layout forced per pointer move)
    const p = view.clientToWorld(ev.clientX, ev.clientY, { cached: true });
    if (!p) return;
    const target = clampToWorld(ui().world, { x: p.x + d.offset.x, y: p.y + d.offset.y });
    if (d.kind === 'pad') {
      // coalesce: only remember where the pointer is; the frame loop solves once per frame
      if (!state.track) state.track = { pad: d.index, target, framesLeft: 60, fails: 0 };
      state.track.target = target;
      state.track.fails = 0;
      schedule();
    } else {
      movePoint(d.kind, d.index, M.toLocal(d.frame, [target.x, target.y]));
    }
  });
  const end = (ev) => {
    const d = state.drag;
    if (!d || ev.pointerId !== d.pointerId) return;
    state.drag = null;
    if (state.track) state.track.framesLeft = 60;
    const h = handleOf(ev) ?? ev.target;
    if (h.hasPointerCapture?.(ev.pointerId)) h.releasePointerCapture(ev.pointerId);
    announce();
    interactionEnded();
    schedule();
  };
  svg.addEventListener('pointerup', end);
  svg.addEventListener('pointercancel', end);
  svg.addEventListener('lostpointercapture', end);

  svg.addEventListener('focusin', (ev) => {
    const h = handleOf(ev);
    if (h?.dataset.kind === 'pad') selectPad(Number(h.dataset.index));
  });

  svg.addEventListener('keydown', (ev) => {
    const h = handleOf(ev);
    if (!h || !state.shownMech) return;
    const mult = ev.shiftKey ? 10 : ev.altKey ? 0.1 : 1;
    const i = Number(h.dataset.index);
    if (h.dataset.kind !== 'pad') {
      const pt = editablePoint(h.dataset.kind, i);
      const f = M.frameOf(state.shownMech, state.models.exact?.nd?.segments ?? [], pt?.segment ?? -1);
      if (!pt || !f) return;
      const st = 0.004 * (ui().world.x1 - ui().world.x0) * mult;
      const dxy = { ArrowLeft: [-st, 0], ArrowRight: [st, 0], ArrowUp: [0, st], ArrowDown: [0, -st] }[ev.key];
      if (!dxy) return;
      ev.preventDefault();
      const w = M.framePoint(f, pt.at);
      movePoint(h.dataset.kind, i, M.toLocal(f, [w[0] + dxy[0], w[1] + dxy[1]]));
      state.expandPending = true;
      return;
    }
    selectPad(i);
    const f = ui().forceStep * mult;
    const pad = M.padList(state.shownMech)[i];
    const shown = pad?.load != null ? state.shownMech.loads[pad.load] : { force: [0, 0], moment: 0 };
    // quick presses add up (from the load requested); after a failed request, from the picture
    const req = selectedLoadValues();
    const fromReq = !state.error?.whole && samePads() && [req.fx, req.fy, req.m].every(Number.isFinite);
    const base = fromReq ? req : { fx: shown.force[0], fy: shown.force[1], m: shown.moment };
    let next = null;
    switch (ev.key) {
      case 'ArrowLeft': next = { fx: base.fx - f }; break;
      case 'ArrowRight': next = { fx: base.fx + f }; break;
      case 'ArrowUp': next = { fy: base.fy + f }; break;
      case 'ArrowDown': next = { fy: base.fy - f }; break;
      case 'PageUp': case '+': next = { m: base.m + (ui().forceStep / 2) * mult }; break;
      case 'PageDown': case '-': next = { m: base.m - (ui().forceStep / 2) * mult }; break;
      case 'Home': next = { fx: 0, fy: 0, m: 0 }; break;
      default: return;
    }
    ev.preventDefault();
    setSelectedLoad({ ...base, ...next });
    state.track = null;
    state.expandPending = true;
    syncLoadInputs();
    renderPanel();
    requestSolve();
    announce();
  });
  // scroll on a pad handle turns its moment (a dial)
  svg.addEventListener('wheel', (ev) => {
    const h = handleOf(ev);
    if (!h || h.dataset.kind !== 'pad') return;
    ev.preventDefault();
    selectPad(Number(h.dataset.index));
    const cur = selectedLoadValues().m;
    setSelectedLoad({ m: (Number.isFinite(cur) ? cur : 0) + (ev.deltaY < 0 ? 1 : -1) * (ui().forceStep / 2) * (ev.shiftKey ? 10 : 1) });
    syncLoadInputs();
    renderPanel();
    requestSolve();
    announce();
  }, { passive: false });
}

// ---------------------------------------------------------------- legend, presets, view

function buildLegend() {
  const box = $('legend');
  for (const m of MODELS) {
    const label = document.createElement('label');
    label.className = `legend-item m-${m.id}`;
    label.title = m.title;
    label.innerHTML =
      `<input type="checkbox" id="toggle-${m.id}" data-testid="toggle-${m.id}" checked>` +
      `<svg class="legend-swatch" viewBox="0 0 32 12" aria-hidden="true"><line x1="1" y1="6" x2="31" y2="6" class="shape m-${m.id}"/></svg>` +
      `<span>${m.label}</span>`;
    box.appendChild(label);
    const cb = label.querySelector('input');
    if (m.id === 'exact') cb.title = 'The exact model is always solved (it is the reference); this only hides it';
    cb.addEventListener('change', () => {
      ui().visible[m.id] = cb.checked;
      if (cb.checked) requestSolve();
      renderPanel();
      render();
      renderPlots();
    });
  }
}

function buildPresets() {
  const box = $('presets');
  const groups = [['single', 'Single flexure'], ['finger', 'Finger mechanisms']];
  for (const [family, title] of groups) {
    const g = document.createElement('div');
    g.className = 'preset-group';
    g.setAttribute('role', 'group');
    g.setAttribute('aria-label', title);
    g.innerHTML = `<h3>${title}</h3>`;
    for (const p of PRESETS.filter((x) => x.family === family)) {
      const b = document.createElement('button');
      b.type = 'button';
      b.id = `preset-${p.id}`;
      b.dataset.testid = `preset-${p.id}`;
      b.textContent = p.label;
      b.title = p.title;
      b.addEventListener('click', () => applyPreset(p));
      g.appendChild(b);
    }
    box.appendChild(g);
  }
}

/** now: solve at once (the page's start: the first picture), not at the next frame. */
function applyPreset(p, { now = false } = {}) {
  const prev = presetById(ui().preset);
  const u = ui();
  const sameFamily = prev && prev.family === p.family && p.family === 'single';
  u.preset = p.id;
  u.mech = p.mech();
  if (!sameFamily) {
    // a new family: its own window and scales; within the single-flexure family keep the view
    u.world = { ...p.view.world };
    u.forceScale = p.view.forceScale;
    u.ellipseScale = p.view.ellipseScale;
    u.forceStep = keyStepFor(p.view);
    u.tensionMax = p.view.tensionMax;
    u.selected = p.family === 'single' ? 0 : M.padList(u.mech).length - 1;
    view.setWorld(u.world);
    syncEllipseSlider();
  }
  state.fitPending = null;
  state.expandPending = false;
  state.editNote = null;
  for (const k of LOAD_KEYS) delete $(`in-${k}`).dataset.editing;
  state.cold = true;
  state.track = null;
  state.drag = null; // a preset chosen mid-drag ends the drag
  syncLoadInputs();
  if (now && !state.inFlight) {
    // the page's start: post the first solve at once; the tables and the editor are built
    // with the results of the next round, after the first picture (a cheaper first frame)
    state.dirty = false;
    startSolve();
    renderPanel({ light: true });
    schedule(); // the grid, the clamp and the undeformed chain drawn while the worker solves
  } else {
    renderPanel();
    requestSolve();
  }
  announce(`${p.label}`);
}

function updateUnitLabels() {
  const sys = state.sys;
  document.querySelectorAll('[data-unit]').forEach((e) => {
    e.textContent = e.classList.contains('u') ? `[${sys[e.dataset.unit].unit}]` : sys[e.dataset.unit].unit;
  });
  $('system-desc').textContent = `${sys.name}: ${sys.description}.`;
  $('editor-units').textContent =
    `Lengths and (u, v) in ${sys.length.unit}, EI in ${sys.ei.unit}, bend angles in degrees, forces in ${sys.force.unit}. ` +
    'Arrow keys in a field nudge it (Shift ×10).';
  updateEllipseOut();
}

function updateEllipseOut() {
  const sys = state.sys;
  const v = ui().ellipseScale;
  $('ellipse-scale-out').textContent = `|F| = ${show(sys, 'force', v, v < 0.01 ? 4 : v < 0.1 ? 3 : 2)} ${sys.force.unit}`;
  $('ellipse-scale').setAttribute('aria-valuetext', $('ellipse-scale-out').textContent);
}

function syncEllipseSlider() {
  $('ellipse-scale').value = String(Math.log10(ui().ellipseScale));
  updateEllipseOut();
}

function wireView() {
  document.querySelectorAll('input[name="units"]').forEach((r) => {
    r.addEventListener('change', () => {
      if (!r.checked) return;
      ui().units = r.value;
      state.sys = SYSTEMS[r.value];
      for (const k of LOAD_KEYS) delete $(`in-${k}`).dataset.editing;
      updateUnitLabels();
      state.cold = true;
      syncLoadInputs();
      renderPanel();
      requestSolve();
    });
  });
  const es = $('ellipse-scale');
  es.addEventListener('input', () => {
    ui().ellipseScale = Number((10 ** Number(es.value)).toPrecision(4));
    updateEllipseOut();
    render();
  });
  $('fit-view').addEventListener('click', () => {
    fitView();
    render();
  });
  const ep = $('edit-points');
  ep.addEventListener('change', () => {
    ui().editPoints = ep.checked;
    $('point-help').hidden = !ep.checked;
    $('handle-help').hidden = ep.checked;
    render();
  });
}

// ---------------------------------------------------------------- UI state (serialisable)

/** A JSON-able copy of the whole UI state. */
function getUiState() {
  return M.clone(state.ui);
}

/**
 * Adopt a UI state (e.g. from the URL hash); throws on a mechanism the page cannot hold.
 * `seed` ({model: [q…]}): the equilibria to start the first solve from (a link's branch).
 */
function setUiState(u, seed = null) {
  const d = defaultUi();
  const { mech: mm } = M.normaliseMech(u.mech ?? d.mech);
  const next = { ...d, ...u, mech: mm, visible: { ...d.visible, ...(u.visible ?? {}) }, plots: { ...d.plots, ...(u.plots ?? {}) } };
  if (!SYSTEMS[next.units]) next.units = 'nondim';
  // a drag or a typed value in progress belongs to the old state
  state.drag = null;
  state.track = null;
  state.error = null;
  state.editNote = null;
  state.fitPending = null;
  state.expandPending = false;
  for (const k of LOAD_KEYS) delete $(`in-${k}`).dataset.editing;
  state.ui = next;
  state.sys = SYSTEMS[next.units];
  state.seed = seed ? { key: `${state.sys.id}|${M.structureKey(next.mech)}`, q: seed } : null;
  applyTheme(next.theme, { remember: !state.fromLink });
  themeSelect?.set(next.theme);
  $('point-help').hidden = !next.editPoints;
  $('handle-help').hidden = !!next.editPoints;
  $(`units-${next.units}`).checked = true;
  for (const m of MODELS) $(`toggle-${m.id}`).checked = !!next.visible[m.id];
  $('edit-points').checked = !!next.editPoints;
  view.setWorld(next.world);
  updateUnitLabels();
  syncEllipseSlider();
  state.cold = true;
  syncLoadInputs();
  renderPanel();
  renderPlots();
  requestSolve();
}

// ---------------------------------------------------------------- the link (URL hash)

const KNOWN = { presets: PRESETS.map((p) => p.id), units: Object.keys(SYSTEMS), models: MODELS.map((m) => m.id) };
let hashTimer = 0;
let lastHash = null;

/** Generalised coordinates of every model's equilibrium on screen (for the link). */
function seedOf() {
  const key = modelKey();
  const out = {};
  for (const m of MODELS) {
    const e = state.models[m.id];
    const q = e?.raw?.state?.q;
    if (e && !e.stale && !e.outdated && e.key === key && q && q.length) out[m.id] = Array.from(q);
  }
  return out;
}

function linkHash() {
  return encodeState(ui(), seedOf());
}

/** Debounced: the hash follows the state (history.replaceState, no new history entries). */
function scheduleHash() {
  if (hashTimer || !state.firstPicture) return;
  hashTimer = setTimeout(writeHash, 300);
}

function writeHash(force = false) {
  clearTimeout(hashTimer);
  hashTimer = 0;
  if (!force && (state.dirty || state.inFlight || state.track || state.drag)) {
    scheduleHash();
    return;
  }
  if (state.error?.whole && !force) return; // the request cannot be solved: keep the last good link
  const h = linkHash();
  if (!h) return;
  lastHash = h;
  if (location.hash.slice(1) === h) return;
  try {
    history.replaceState(history.state, '', `${location.pathname}${location.search}#${h}`);
  } catch {
    // a sandboxed frame may refuse: the link button still shows the link
  }
}

function linkMessage(text, kind = 'bad') {
  const el = $('link-message');
  el.hidden = !text;
  el.classList.toggle('note-box', kind !== 'bad');
  el.querySelector('.text').textContent = text ?? '';
}

/** Adopt the state in location.hash, if any. Returns true if one was adopted. */
function restoreFromHash() {
  let d;
  try {
    d = decodeHash(location.hash, defaultUi(), KNOWN);
  } catch (e) {
    linkFailed(e?.message ?? String(e));
    return false;
  }
  if (!d) return false;
  lastHash = location.hash.slice(1);
  state.fromLink = true;
  setUiState(d.ui, d.seed);
  linkMessage(d.notes.length ? `Link opened; ${d.notes.join('; ')}.` : null, 'note');
  announce('State restored from the link');
  return true;
}

function linkFailed(reason) {
  state.fromLink = false;
  linkMessage(`This link could not be opened: ${reason}. Showing the default preset instead.`);
  setUiState(defaultUi());
}

async function copyLink() {
  writeHash(true);
  const h = lastHash ?? linkHash();
  const url = `${location.origin}${location.pathname}${location.search}${h ? `#${h}` : ''}`;
  const field = $('link-field');
  field.value = url;
  $('link-box').hidden = false;
  let ok = false;
  try {
    if (navigator.clipboard?.writeText) {
      await navigator.clipboard.writeText(url);
      ok = true;
    }
  } catch {
    ok = false;
  }
  if (!ok) {
    field.focus();
    field.select();
    try {
      ok = document.execCommand('copy');
    } catch {
      ok = false;
    }
  }
  $('share-status').textContent = ok
    ? 'Link copied: it opens this picture (scenario, models, units, view) in a fresh tab.'
    : 'Copy the link below (it is selected: Ctrl+C / ⌘C).';
  return url;
}

// ---------------------------------------------------------------- exports

/** JSON.stringify that writes typed arrays as arrays. */
const jsonText = (v, indent) => JSON.stringify(v, (k, x) => (ArrayBuffer.isView(x) ? Array.from(x) : x), indent);

function exportBase() {
  const stamp = new Date().toISOString().replace(/\..*$/, '').replace(/[-:]/g, '').replace('T', '-');
  return `flexlab-${ui().preset ?? 'custom'}-${stamp}`;
}

function exportMeta() {
  writeHash(true);
  return {
    flexlab: solver?.version ?? null,
    exported: new Date().toISOString(),
    units: { id: state.sys.id, name: state.sys.name, description: state.sys.description },
    link: lastHash ? `${location.origin}${location.pathname}#${lastHash}` : null,
    ui: getUiState(),
  };
}

/** The drawing as standalone SVG text (theme colours resolved, a legend, the state in metadata). */
async function drawingSvg() {
  const { standaloneSvg } = await loadExport();
  const svg = $('view');
  return standaloneSvg(svg, {
    metadata: exportMeta(),
    drop: '.handles',
    decorate: (clone) => {
      const NS = 'http://www.w3.org/2000/svg';
      const g = document.createElementNS(NS, 'g');
      g.setAttribute('id', 'export-legend');
      const shown = MODELS.filter((m) => ui().visible[m.id] && state.models[m.id]?.nd);
      const fg = getComputedStyle(svg).color;
      const bg = getComputedStyle(svg.querySelector('.bg')).fill;
      const box = document.createElementNS(NS, 'rect');
      // bottom left, above the x tick labels (the top left holds the y axis name)
      const top = VB_H - 44 - (14 + 26 * shown.length);
      Object.entries({ x: 46, y: top, width: 250, height: 14 + 26 * shown.length, rx: 6 }).forEach(([k, v]) => box.setAttribute(k, v));
      box.setAttribute('style', `fill:${bg};fill-opacity:0.9;stroke:${fg};stroke-opacity:0.3`);
      g.appendChild(box);
      shown.forEach((m, i) => {
        const cs = getComputedStyle($(`shape-${m.id}`));
        const y = top + 20 + 26 * i;
        const line = document.createElementNS(NS, 'line');
        Object.entries({ x1: 58, x2: 118, y1: y, y2: y }).forEach(([k, v]) => line.setAttribute(k, v));
        line.setAttribute('style', `stroke:${cs.stroke};stroke-width:${cs.strokeWidth};stroke-dasharray:${cs.strokeDasharray};fill:none;stroke-linecap:round`);
        const t = document.createElementNS(NS, 'text');
        t.setAttribute('x', 130);
        t.setAttribute('y', y + 6);
        t.setAttribute('style', `fill:${fg};font:17px system-ui, sans-serif`);
        t.textContent = `${m.label}${state.models[m.id].stale ? ' (last good)' : ''}`;
        g.append(line, t);
      });
      clone.appendChild(g);
    },
  });
}

async function exportPng() {
  const text = await drawingSvg();
  const { svgToPng, download } = await loadExport();
  const bg = getComputedStyle($('view').querySelector('.bg')).fill;
  const blob = await svgToPng(text, { width: VB_W, height: VB_H, scale: 2, bg, text: jsonText(exportMeta()) });
  download(blob, `${exportBase()}.png`);
}

/** Results in the units shown: tip poses, segment poses, shapes, probe compliances, sweep curves. */
function exportTables() {
  const sys = state.sys;
  const L = (v) => toDisplay(sys, 'length', v);
  const Cu = (v) => toDisplay(sys, 'compliance', v);
  const deg = (a) => (a * 180) / Math.PI;
  const lu = sys.length.unit, cu = sys.compliance.unit;
  const mm = state.shownMech ?? mech();
  const ex = state.models.exact?.nd;
  const shown = MODELS.filter((m) => state.models[m.id]?.nd);
  const tips = [], poses = [], shapes = [], comps = [], loads = [];
  for (const m of shown) {
    const e = state.models[m.id];
    const nd = e.nd;
    const t = nd.tip;
    const dr = ex?.tip && t ? Math.hypot(t.x - ex.tip.x, t.y - ex.tip.y) : NaN;
    tips.push([m.id, e.stale ? `stale (${e.staleReason})` : nd.status, nd.stable, L(t?.x), L(t?.y), deg(t?.angle), L(dr), deg(t.angle - (ex?.tip?.angle ?? NaN)), nd.iterations, nd.message ?? '']);
    nd.segments.forEach((sg, i) => {
      poses.push([m.id, i, sg.kind, L(sg.start?.x), L(sg.start?.y), deg(sg.start?.angle), L(sg.end?.x), L(sg.end?.y), deg(sg.end?.angle)]);
      sg.shape.x.forEach((x, k) => shapes.push([m.id, i, sg.kind, k, L(x), L(sg.shape.y[k])]));
    });
    nd.probes.forEach((p, j) => {
      const c = p.compliance ?? [[NaN, NaN], [NaN, NaN]];
      comps.push([m.id, j, L(p.position?.[0]), L(p.position?.[1]), Cu(c[0][0]), Cu(c[0][1]), Cu(c[1][0]), Cu(c[1][1]), Cu(p.ellipse?.major), Cu(p.ellipse?.minor), deg(p.ellipse?.angle)]);
    });
  }
  mm.loads.forEach((l, i) => loads.push([i, l.segment, L(l.at[0]), L(l.at[1]), toDisplay(sys, 'force', l.force[0]), toDisplay(sys, 'force', l.force[1]), toDisplay(sys, 'moment', l.moment)]));
  const sections = [
    { title: 'Loads (on the mechanism drawn)', header: ['load', 'segment', `u [${lu}]`, `v [${lu}]`, `fx [${sys.force.unit}]`, `fy [${sys.force.unit}]`, `m [${sys.moment.unit}]`], rows: loads },
    { title: 'Tip poses (end of the last segment)', header: ['model', 'status', 'stable', `x_tip [${lu}]`, `y_tip [${lu}]`, 'theta_tip [deg]', `dr_vs_exact [${lu}]`, 'dtheta_vs_exact [deg]', 'iterations', 'message'], rows: tips },
    { title: 'Segment poses', header: ['model', 'segment', 'kind', `x_start [${lu}]`, `y_start [${lu}]`, 'angle_start [deg]', `x_end [${lu}]`, `y_end [${lu}]`, 'angle_end [deg]'], rows: poses },
    { title: 'Probe compliances (C = J K^-1 J^T, paper 001 eq. 24)', header: ['model', 'probe', `x [${lu}]`, `y [${lu}]`, `c_xx [${cu}]`, `c_xy [${cu}]`, `c_yx [${cu}]`, `c_yy [${cu}]`, `major [${cu}]`, `minor [${cu}]`, 'major_axis [deg]'], rows: comps },
  ];
  const cv = plotCurves();
  if (cv) {
    const rows = [];
    for (const [id, c] of Object.entries(cv.curves.models)) {
      cv.curves.x.forEach((x, i) => rows.push([id, cv.lambdas[i], x, c.defl[i], c.err[i], c.major[i], c.minor[i]]));
    }
    sections.push({
      title: `Load sweep at ${cv.labels.pad}: loads x lambda; x = ${cv.labels.x}; empty = no equilibrium followed`,
      header: ['model', 'lambda', 'load', `deflection [${lu}]`, `error_vs_exact [${lu}]`, `c_major [${cu}]`, `c_minor [${cu}]`],
      rows,
    });
  }
  sections.push({ title: 'Shapes (points along each segment)', header: ['model', 'segment', 'kind', 'i', `x [${lu}]`, `y [${lu}]`], rows: shapes });
  return sections;
}

async function exportCsv() {
  const { toCSV, download } = await loadExport();
  const meta = exportMeta();
  const text = toCSV(
    [`Flexlab ${meta.flexlab} export, ${meta.exported}`, `units: ${state.sys.name} (${state.sys.description})`, `link: ${meta.link ?? ''}`],
    exportTables(),
  );
  download(new Blob([text], { type: 'text/csv' }), `${exportBase()}.csv`);
  return text;
}

function exportJsonData() {
  const meta = exportMeta();
  const mm = state.shownMech ?? mech();
  const results = {};
  for (const m of MODELS) {
    const e = state.models[m.id];
    if (!e?.raw) continue;
    results[m.id] = { stale: !!e.stale, staleReason: e.staleReason ?? null, hidden: !ui().visible[m.id], ms: e.ms, ...e.raw };
  }
  const cv = plotCurves();
  return {
    format: 'flexlab-export',
    formatVersion: 1,
    ...meta,
    note: 'scenario and results are in the solver units of the chosen system (non-dimensional: L = EI = 1; steel: m, N, N·m); curves in the units shown',
    scenario: mechToSolver(state.sys, mm, 'exact', undefined, []),
    results,
    curves: cv ? { pad: cv.labels.pad, x: cv.labels.x, lengthUnit: state.sys.length.unit, complianceUnit: state.sys.compliance.unit, lambda: cv.lambdas, load: cv.curves.x, models: cv.curves.models } : null,
  };
}

async function exportJson() {
  const { download } = await loadExport();
  const text = jsonText(exportJsonData(), 1);
  download(new Blob([text], { type: 'application/json' }), `${exportBase()}.json`);
  return text;
}

function wireShare() {
  $('copy-link').addEventListener('click', () => { copyLink(); });
  $('link-field').addEventListener('focus', (ev) => ev.target.select());
  const guard = (f, what) => async () => {
    try {
      await f();
      $('share-status').textContent = `${what} exported.`;
    } catch (e) {
      $('share-status').textContent = `${what} export failed: ${e?.message ?? e}`;
    }
  };
  $('export-svg').addEventListener('click', guard(async () => {
    const text = await drawingSvg();
    (await loadExport()).download(new Blob([text], { type: 'image/svg+xml' }), `${exportBase()}.svg`);
  }, 'SVG'));
  $('export-png').addEventListener('click', guard(exportPng, 'PNG'));
  $('export-csv').addEventListener('click', guard(exportCsv, 'CSV'));
  $('export-json').addEventListener('click', guard(exportJson, 'JSON'));
  $('link-message').querySelector('button').addEventListener('click', () => linkMessage(null));
  $('sweep-max').addEventListener('change', (ev) => {
    const v = Number(ev.target.value);
    if (!(v >= 1 && v <= 4)) return;
    ui().plots.lambdaMax = v;
    requestSweep();
    renderPlots();
    scheduleHash();
  });
  window.addEventListener('hashchange', () => {
    if (location.hash.slice(1) === lastHash) return;
    restoreFromHash();
  });
}

// ---------------------------------------------------------------- load sweep and its plots

let sweeper = null;
let plots = null;
const plotsLoad = { started: false, failed: false };

/** The plots and their sweep worker, after the first picture (then a sweep of the picture). */
function loadPlots() {
  if (!PLOTS_ON || plotsLoad.started) return;
  plotsLoad.started = true;
  Promise.all([import('./sweep-plots.js'), import('./sweep.js')]).then(
    ([sp, sw]) => {
      curvesOf = sp.curvesOf;
      plots = sp.createSweepPlots($('plots'));
      try {
        sweeper = sw.createSweeper({ onResult: onSweep, onState: onSweepState });
      } catch {
        plotsLoad.failed = true; // no workers: the plots stay empty, the page works
      }
      if (sweeper) requestSweep();
      renderPlots();
    },
    () => {
      plotsLoad.failed = true;
    },
  );
}
const sweep = { data: null, busy: false, error: null, busyTimer: 0, lastMs: null, count: 0, lastStart: -1e9, deferTimer: 0, deferred: false, lastEnd: -1e9 };
const SWEEP_PER_UNIT = 16; // λ grid points per unit of λ
// while dragging, a sweep at most this often: the sweep worker shares the cores with the drag's solves
const SWEEP_DRAG_INTERVAL_MS = 250;

const hasLoad = (mm) => mm.loads.some((l) => l.force[0] || l.force[1] || l.moment) || (mm.tendon?.tension ?? 0) > 0;

/** The sweep's x axis for the selected pad: what grows with λ, in display units at λ = 1. */
function sweepAxis(mm, padIdx) {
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

function lambdaGrid() {
  const n = Math.max(SWEEP_PER_UNIT, Math.round(SWEEP_PER_UNIT * ui().plots.lambdaMax));
  return { lambdas: Array.from({ length: n + 1 }, (_, i) => i / SWEEP_PER_UNIT), i0: SWEEP_PER_UNIT };
}

/** After a good solve round: sweep the loads of the picture (latest request wins). */
function requestSweep() {
  const mm = state.shownMech;
  if (!sweeper) {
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
  if ((state.drag || state.track) && (wait > 0 || sweeper.busy)) {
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
  const key = JSON.stringify([sys.id, mm, lambdas.length, models.map((m) => m.id)]);
  const jobs = models.map((m) => {
    const e = state.models[m.id];
    const ok = e?.raw && !e.stale && !e.outdated;
    return {
      id: m.id,
      scenario: mechToSolver(sys, { ...mm, probes: pads }, m.id, m.options),
      seed: ok ? { model: e.raw.model, state: e.raw.state } : undefined,
    };
  });
  if (sweeper.request({ key, jobs, lambdas, i0, meta: { mm, sys, padsKey: JSON.stringify(pads) } })) sweep.lastStart = performance.now();
}

function onSweep(d, req) {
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

function onSweepState(busy) {
  sweep.busy = busy;
  clearTimeout(sweep.busyTimer);
  const sec = $('plots');
  if (busy) {
    sweep.busyTimer = setTimeout(() => {
      // not during a drag: sweeps follow one another there, and the fading would repaint the plots
      if (interacting()) return;
      sec.setAttribute('aria-busy', 'true');
      $('sweep-status').textContent = 'updating…';
    }, 200);
  } else {
    if (sec.getAttribute('aria-busy') !== 'false') sec.setAttribute('aria-busy', 'false');
    const t = sweep.error ? `Load sweep failed: ${sweep.error}` : '';
    if ($('sweep-status').textContent !== t) $('sweep-status').textContent = t;
  }
}

/** A pad's point in a result (nd): a probe, or one of the points added for load pads. */
function padPoint(nd, pads, i) {
  const pad = pads[i];
  if (!nd || !pad) return null;
  if (pad.probe != null) return nd.probes?.[pad.probe] ?? null;
  return nd.extraProbes?.[pads.slice(0, i).filter((p) => p.probe == null).length] ?? null;
}

/** Everything the plots show: curves (display units), the current state, labels. */
function plotCurves({ withCurves = true } = {}) {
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
  const curves = data && withCurves && curvesOf ? curvesOf(data) : null;
  return { data, curves, current: cur, labels, lambdas: data?.lambdas ?? [] };
}

/**
 * After a solve during a drag: the plots' markers follow in place (at most every
 * PANEL_DRAG_INTERVAL_MS, like the tables: three small SVGs repainted every frame would cost
 * the drawing its frames), else a (throttled) redraw.
 */
const marks = { timer: 0, last: -1e9 };
function movePlotMarks() {
  if (!plots || marks.timer) return;
  // off screen: nothing to move (redrawn when the drag ends, or when scrolled into view)
  if (!visibleNow('plots')) {
    plotsDeferred = true;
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
  if (!plots.moveMarks({ data: cv?.data ?? null, current: cv?.current ?? null, visible: ui().visible })) renderPlots();
}

let plotsRaf = 0;
let plotsTimer = 0;
let plotsLast = -1e9;
let plotsDeferred = false; // off screen during a drag: redrawn when it ends
/** Redraw the plots (at most once per frame; while dragging, a few times per second). */
function renderPlots() {
  if (!plots || plotsRaf) return;
  if (interacting()) {
    if (!visibleNow('plots')) {
      plotsDeferred = true;
      return;
    }
    if (plotsTimer) return;
    const wait = plotsLast + PLOTS_DRAG_INTERVAL_MS - performance.now();
    if (wait > 0) {
      plotsTimer = setTimeout(() => {
        plotsTimer = 0;
        renderPlots();
      }, wait);
      return;
    }
  }
  clearTimeout(plotsTimer);
  plotsTimer = 0;
  plotsDeferred = false;
  plotsRaf = requestAnimationFrame(() => {
    plotsRaf = 0;
    plotsLast = performance.now();
    stats.plotRenders++;
    const mm = state.shownMech;
    const cv = plotCurves();
    const emptyText = !mm ? 'no picture yet' : !hasLoad(mm) ? 'no load: nothing to sweep' : sweep.error ? 'sweep failed' : 'computing…';
    plots.update({
      data: cv?.data ?? null,
      current: cv?.current ?? null,
      labels: cv?.labels ?? { x: 'load', length: state.sys.length.unit, compliance: state.sys.compliance.unit, pad: 'the tip' },
      visible: ui().visible,
      emptyText,
    });
    const lm = ui().plots.lambdaMax;
    $('sweep-desc').textContent = `(the loads on screen${mm?.tendon ? ' and the tendon tension' : ''} × λ, λ from 0 to ${lm}; ◆● = now)`;
    const sel = $('sweep-max');
    if (sel.value !== String(lm)) sel.value = String(lm);
  });
}

// ---------------------------------------------------------------- start

async function main() {
  // the solver first (index.html has started its worker): it gets ready while the page is built
  // (the first round in the page when it is the default picture, not a link's: see solver.js)
  const solverP = createSolver({ timeoutMs: SOLVE_TIMEOUT_MS, pageFirst: location.hash ? null : pagePkg });
  solverP.catch(() => {});
  view = createView($('view'));
  view.setWorld(ui().world);
  editor = createEditor($('editor'), {
    change: (mutate, opts) => edit(mutate, opts),
    applyJSON: (mm) => {
      edit((m) => {
        Object.assign(m, mm);
        return 'Scenario applied';
      }, { structural: true, fit: true });
      ui().selected = Math.min(ui().selected, Math.max(0, M.padList(mech()).length - 1));
    },
    parseError: (text) => {
      state.error = { text, path: null, whole: true, reason: 'parse' };
      renderPanel();
    },
  });
  buildLegend();
  buildPresets();
  wireLoadInputs();
  wireTendon();
  wireHandles();
  wireView();
  wireShare();
  applyTheme(ui().theme, { remember: false });
  themeSelect = wireThemeSelect($('theme'), (t) => {
    ui().theme = t;
    scheduleHash();
    announce(`${t === 'auto' ? `system theme (${effectiveTheme(t)})` : `${t} theme`}`);
  });
  observeVisibility(['results', 'editor', 'plots']);
  if (!PLOTS_ON) $('plots').hidden = true;
  updateUnitLabels();
  syncEllipseSlider();
  try {
    solver = await solverP;
  } catch (e) {
    const msg = $('message');
    msg.hidden = false;
    msg.textContent = `Could not load the solver package (www/pkg): ${e?.message ?? e}. Run \`make build\`.`;
    $('version').textContent = 'not loaded';
    document.body.dataset.ready = 'error';
    return;
  }
  $('version').textContent = `flexlab ${solver.version}`;
  $('version').title = solver.inWorker ? 'solving in a web worker' : 'solving in the page';
  Object.assign(window.flexlabDebug, {
    redraw: () => {
      renderPanel();
      render();
    },
    solver,
    getUiState,
    setUiState,
    getPath,
    sweep,
    sweepIdle: () => !PLOTS_ON || plotsLoad.failed || (!!sweeper && !sweeper.busy && !plotsRaf && !plotsTimer && !plotsDeferred && !sweep.deferTimer && !sweep.deferred),
    plotCurves,
    linkHash: () => (writeHash(true), lastHash),
    copyLink,
    exportSvgText: drawingSvg, // (async: export.js loads on first use)
    exportCsvText: async () => (await loadExport()).toCSV([], exportTables()),
    exportJsonData,
  });
  state.ready = true;
  if (!restoreFromHash()) applyPreset(presetById(DEFAULT_PRESET), { now: true });
}

main();
