// Flexlab page: state, events and the solve/draw loop.
// The mechanics are in the wasm package; this file only moves numbers around.
import { SYSTEMS, loadToSolver, resultToNondim, fmt, show, fromDisplay, toDisplay, parseNumber } from './units.js';
import { PRESETS, DEFAULT_PRESET } from './presets.js';
import { createView, MODELS, FORCE_SCALE, clampToWorld } from './draw.js';
import { createSolver } from './solver.js';

const $ = (id) => document.getElementById(id);
const LOAD_KEYS = ['fx', 'fy', 'm'];
const INPUT_QUANTITY = { fx: 'force', fy: 'force', m: 'moment' };
const KEY_FORCE_STEP = 0.1; // EI/L² per arrow key press
const KEY_MOMENT_STEP = 0.05; // EI/L per PageUp/PageDown
const MAX_TRACK_STEP = 2; // EI/L² per frame while following the pointer

const state = {
  sys: SYSTEMS.nondim,
  load: { fx: 0, fy: 0, m: 0 }, // requested load, non-dimensional
  shownLoad: { fx: 0, fy: 0, m: 0 }, // load of the picture on screen
  visible: { exact: true, scm: true, cc: true },
  ellipseScale: 1, // probe force magnitude for the ellipses, EI/L²
  models: {}, // id -> { raw (for warm start), nd (for drawing), stale }
  cold: true, // next solve without warm start (after a preset or a unit switch)
  dirty: false,
  drag: null, // { pointerId, offset: {x, y} }
  track: null, // { target: {x, y}, framesLeft, fails }
  error: null, // { text, field, whole, reason }
  notes: [],
  inFlight: false, // a solve round is running in the worker
  ready: false,
  firstPicture: false,
};

// counters for the browser test: solve rounds must never exceed animation frames
const stats = { frames: 0, solveRounds: 0, solves: 0, lastSolveMs: 0, maxSolveMs: 0 };
window.flexlabDebug = { state, stats };

let view;
let rafId = 0;
// the solver client (module worker with a watchdog), created in main()
let solver = null;
const SOLVE_TIMEOUT_MS = 5000;

// ---------------------------------------------------------------- scenario / solve

function scenarioFor(modelId, load, sys) {
  const L = loadToSolver(sys, load);
  const sc = {
    model: modelId,
    segments: [{ flexure: { length: sys.solverLength, ei: sys.solverEI } }],
    loads: [{ segment: 0, at: [0, 0], force: [L.fx, L.fy], moment: L.m }],
    probes: [{ segment: 0, at: [0, 0] }],
  };
  if (modelId === 'scm') sc.options = { modes: 3 };
  return sc;
}

/** Which load input does a solver message point at? */
function fieldOfMessage(text) {
  if (/force\[0\]/.test(text)) return 'fx';
  if (/force\[1\]/.test(text)) return 'fy';
  if (/moment/.test(text)) return 'm';
  return null;
}

const finitePose = (t) => t && Number.isFinite(t.x) && Number.isFinite(t.y) && Number.isFinite(t.angle);

/**
 * Start one solve round (every model once) for state.load, warm-started from the last good
 * result of each model. The exact model goes first; if it fails the whole picture is kept.
 * At most one round is in flight; the frame loop starts the next one with the latest load.
 */
function startSolve() {
  stats.solveRounds++;
  const load = { ...state.load };
  const sys = state.sys;
  const cold = state.cold;
  state.cold = false;
  const jobs = MODELS.map((m) => ({
    id: m.id,
    scenario: scenarioFor(m.id, load, sys),
    previous: cold ? undefined : state.models[m.id]?.raw,
    critical: m.id === 'exact',
  }));
  stats.solves += jobs.length;
  const t0 = performance.now();
  state.inFlight = true;
  // a round that takes long gets a visible "solving…" badge
  const busyTimer = setTimeout(() => {
    state.busy = true;
    $('view').setAttribute('aria-busy', 'true');
    renderBadges();
  }, 250);
  solver
    .run(jobs)
    .then(
      (outcomes) => applyOutcomes(outcomes, load, sys),
      (e) => {
        // timeout (the worker has been restarted) or a broken worker: keep the picture
        const text = e?.message ?? String(e);
        for (const m of MODELS) {
          const en = state.models[m.id];
          if (en) Object.assign(en, { stale: true, staleReason: 'timed out' });
        }
        state.error = { text: `Exact: ${text}`, field: null, whole: true, reason: 'timed out' };
        state.cold = true;
        return false;
      },
    )
    .then((ok) => {
      stats.lastSolveMs = performance.now() - t0;
      stats.maxSolveMs = Math.max(stats.maxSolveMs, stats.lastSolveMs);
      state.inFlight = false;
      clearTimeout(busyTimer);
      state.busy = false;
      $('view').removeAttribute('aria-busy');
      if (state.track) state.track.fails = ok ? 0 : state.track.fails + 1;
      renderPanel();
      schedule();
    });
}

function applyOutcomes(outcomes, load, sys) {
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
      if (!finitePose(nd.tip)) {
        failure = 'the solver returned a non-finite tip pose';
        reason = 'not converged';
      }
    }
    if (failure) {
      if (reason === 'skipped') continue;
      failures.push({ model: m, text: failure, reason });
      markStale(m.id, reason);
      if (m.id === 'exact') {
        // keep the last good picture untouched: do not advance the approximate models either
        for (const x of MODELS) markStale(x.id, reason);
      }
      continue;
    }
    state.models[m.id] = { raw: o.result, nd, stale: false };
    if (o.result.message) notes.push({ model: m.short, text: o.result.message });
  }
  const exactOk = !failures.some((f) => f.model.id === 'exact');
  if (exactOk) state.shownLoad = load; // approximate models that failed keep an older, faded shape
  if (failures.length) {
    const text = failures.map((f) => `${f.model.short}: ${f.text}`).join(' · ');
    state.error = { text, field: fieldOfMessage(text), whole: !exactOk, reason: failures[0].reason };
  } else {
    state.error = null;
  }
  // group identical notes: "Exact, SCM-3: stepped off ..."
  const grouped = new Map();
  for (const n of notes) grouped.set(n.text, [...(grouped.get(n.text) ?? []), n.model]);
  state.notes = exactOk ? [...grouped].map(([text, who]) => `${who.join(', ')}: ${text}`) : state.notes;
  if (!state.firstPicture && exactOk) {
    state.firstPicture = true;
    document.body.dataset.ready = 'true';
  }
  return exactOk;
}

// ---------------------------------------------------------------- frame loop

function schedule() {
  if (!rafId) rafId = requestAnimationFrame(frame);
}

function frame() {
  rafId = 0;
  stats.frames++;
  if (!state.ready) return;
  if (!state.inFlight) {
    if (state.track) trackStep();
    if (state.dirty) {
      state.dirty = false;
      startSolve();
    }
  }
  render();
  if (!state.inFlight && (state.dirty || state.track)) schedule();
}

/**
 * While dragging: move the load so that the arrow head (exact tip + FORCE_SCALE·F) follows the
 * pointer. One Newton step per frame on head(F) = target, with the Jacobian C + s·I taken from
 * the exact model's tip compliance (falls back to a damped fixed-point step).
 */
function trackStep() {
  const tr = state.track;
  const exact = state.models.exact?.nd;
  if (!exact?.tip || tr.fails > 8) {
    state.track = null;
    return;
  }
  const s = FORCE_SCALE;
  const F = state.shownLoad;
  const rx = tr.target.x - (exact.tip.x + s * F.fx);
  const ry = tr.target.y - (exact.tip.y + s * F.fy);
  if (Math.hypot(rx, ry) < 2e-4) {
    if (!state.drag && --tr.framesLeft <= 0) state.track = null;
    return;
  }
  let dx;
  let dy;
  const C = exact.compliance;
  const ok = C && exact.stable !== false && C.flat().every(Number.isFinite);
  if (ok) {
    const a = C[0][0] + s, b = 0.5 * (C[0][1] + C[1][0]), d = C[1][1] + s;
    const det = a * d - b * b;
    if (det > 1e-12 && a > 0) {
      dx = (d * rx - b * ry) / det;
      dy = (a * ry - b * rx) / det;
    }
  }
  if (dx === undefined) {
    dx = (0.5 * rx) / s;
    dy = (0.5 * ry) / s;
  }
  const damp = 0.5 ** tr.fails;
  const n = Math.hypot(dx, dy) * damp;
  const lim = n > MAX_TRACK_STEP ? MAX_TRACK_STEP / n : 1;
  state.load.fx = F.fx + dx * damp * lim;
  state.load.fy = F.fy + dy * damp * lim;
  state.load.m = F.m;
  state.dirty = true;
  syncInputs();
  if (!state.drag) tr.framesLeft--;
  if (tr.framesLeft <= 0) state.track = null;
}

// ---------------------------------------------------------------- rendering

function headWorld() {
  const t = state.models.exact?.nd?.tip ?? { x: 1, y: 0 };
  return { x: t.x + FORCE_SCALE * state.shownLoad.fx, y: t.y + FORCE_SCALE * state.shownLoad.fy };
}

function render() {
  const sys = state.sys;
  const ex = state.models.exact?.nd;
  const L = state.shownLoad;
  const alpha = Math.hypot(L.fx, L.fy);
  view.render({
    sys,
    load: L,
    visible: state.visible,
    ellipseScale: state.ellipseScale,
    models: state.models,
    anchor: ex?.tip ?? { x: 1, y: 0 },
    anchorAngle: ex?.tip?.angle ?? 0,
    forceLabel: `α = ${fmt(alpha, 2)}`,
    momentLabel: `m = ${show(sys, 'moment', L.m, sys.id === 'nondim' ? 3 : 1)} ${sys.moment.unit}`,
    dragging: !!state.drag,
  });
}

function stateCell(entry) {
  if (!entry?.nd) return { icon: '⚠', text: 'no result', cls: 'bad' };
  if (entry.stale) return { icon: '⚠', text: `${entry.staleReason ?? 'failed'}, last good shown`, cls: 'bad' };
  if (entry.nd.stable === false) return { icon: '⚠', text: 'UNSTABLE', cls: 'bad' };
  return { icon: '✓', text: `stable · ${entry.nd.iterations ?? '?'} it`, cls: 'good' };
}

/** Short number for the error columns: fixed decimals, or a 2-digit mantissa when tiny. */
function compact(v, digits) {
  if (Number.isFinite(v) && v !== 0 && Math.abs(v) < 10 ** -digits) {
    return v.toExponential(1).replace('e', 'e').replace(/-/g, '−');
  }
  return fmt(v, digits);
}

function renderTable() {
  const sys = state.sys;
  const body = $('table-body');
  const ex = state.models.exact?.nd;
  for (const m of MODELS) {
    let row = $(`row-${m.id}`);
    if (!row) {
      row = document.createElement('tr');
      row.id = `row-${m.id}`;
      row.dataset.testid = `row-${m.id}`;
      row.innerHTML =
        `<th scope="row"><span class="swatch m-${m.id}" aria-hidden="true"></span>${m.short}</th>` +
        '<td data-col="x"></td><td data-col="y"></td><td data-col="angle"></td>' +
        '<td data-col="dr"></td><td data-col="dtheta"></td><td data-col="state"></td>';
      body.appendChild(row);
    }
    const e = state.models[m.id];
    const nd = e?.nd;
    const cells = Object.fromEntries([...row.querySelectorAll('td')].map((td) => [td.dataset.col, td]));
    const deg = (a) => fmt((a * 180) / Math.PI, 2);
    cells.x.textContent = nd?.tip ? show(sys, 'length', nd.tip.x) : '—';
    cells.y.textContent = nd?.tip ? show(sys, 'length', nd.tip.y) : '—';
    cells.angle.textContent = nd?.tip ? deg(nd.tip.angle) : '—';
    if (m.id === 'exact') {
      cells.dr.textContent = 'ref.';
      cells.dtheta.textContent = 'ref.';
    } else if (nd?.tip && ex?.tip) {
      const dr = Math.hypot(nd.tip.x - ex.tip.x, nd.tip.y - ex.tip.y);
      cells.dr.textContent = compact(toDisplay(sys, 'length', dr), sys.length.digits);
      cells.dr.title = `${fmt(dr * 100, 3)} % of L`;
      cells.dtheta.textContent = compact(((nd.tip.angle - ex.tip.angle) * 180) / Math.PI, 2);
    } else {
      cells.dr.textContent = '—';
      cells.dtheta.textContent = '—';
    }
    const st = stateCell(e);
    const stHtml = `<span class="st-icon" aria-hidden="true">${st.icon}</span> <span class="st-text">${st.text}</span>`;
    if (cells.state.innerHTML !== stHtml) cells.state.innerHTML = stHtml;
    cells.state.className = st.cls;
    cells.state.title = st.text;
    cells.state.setAttribute('aria-label', st.text);
    row.classList.toggle('hidden-model', !state.visible[m.id]);
    row.classList.toggle('flagged', st.cls === 'bad');
  }
}

function renderComplianceTable() {
  const sys = state.sys;
  const body = $('compliance-body');
  for (const m of MODELS) {
    let row = $(`crow-${m.id}`);
    if (!row) {
      row = document.createElement('tr');
      row.id = `crow-${m.id}`;
      row.innerHTML =
        `<th scope="row"><span class="swatch m-${m.id}" aria-hidden="true"></span>${m.short}</th>` +
        '<td data-col="major"></td><td data-col="minor"></td><td data-col="axis"></td>';
      body.appendChild(row);
    }
    const e = state.models[m.id]?.nd?.ellipse;
    const [c1, c2, c3] = row.querySelectorAll('td');
    const ok = e && Number.isFinite(e.major);
    c1.textContent = ok ? compact(toDisplay(sys, 'compliance', e.major), sys.compliance.digits) : '—';
    // an inextensible model has a rank-1 force→tip-position compliance: show round-off as 0
    const minor = ok && Math.abs(e.minor) < 1e-9 * Math.abs(e.major) ? 0 : e?.minor;
    c2.textContent = ok ? compact(toDisplay(sys, 'compliance', minor), sys.compliance.digits) : '—';
    c3.textContent = ok ? fmt((e.angle * 180) / Math.PI, 1) : '—';
    row.classList.toggle('hidden-model', !state.visible[m.id]);
    row.classList.toggle('flagged', !!state.models[m.id]?.stale);
  }
}

function renderBadges() {
  const out = [];
  if (state.busy) out.push('<span class="badge busy" data-testid="busy">solving…</span>');
  if (state.error?.whole) {
    const why = { 'not converged': 'no equilibrium found', 'timed out': 'solver timed out' }[state.error.reason] ?? 'load rejected';
    out.push(`<span class="badge bad">⚠ ${why}: last good picture shown</span>`);
  }
  for (const m of MODELS) {
    if (state.error?.whole) break;
    const e = state.models[m.id];
    if (!e?.nd) continue;
    if (e.stale) out.push(`<span class="badge bad">⚠ ${m.short}: ${e.staleReason ?? 'failed'}, last good shape</span>`);
    else if (e.nd.stable === false) out.push(`<span class="badge bad">⚠ ${m.short}: unstable equilibrium</span>`);
  }
  const ex = state.models.exact;
  if (ex?.nd && !ex.stale && ex.nd.stable !== false) out.unshift('<span class="badge good">exact: stable</span>');
  const html = out.join('');
  const box = $('badges');
  if (box.innerHTML !== html) box.innerHTML = html;
}

function renderPanel() {
  const sys = state.sys;
  const L = state.load;
  $('alpha').textContent = fmt(Math.hypot(L.fx, L.fy), 3);
  $('beta').textContent = fmt(L.m, 3);
  const msg = $('message');
  if (state.error) {
    msg.hidden = false;
    msg.textContent =
      (!state.error.whole
        ? 'Some models failed (their last good shapes are shown faded). '
        : state.error.reason === 'not converged'
          ? 'No equilibrium found for this load — showing the last good picture. '
          : state.error.reason === 'timed out'
            ? 'The solver took too long for this load — showing the last good picture. '
            : 'Solver rejected this load — showing the last good picture. ') +
      state.error.text;
  } else {
    msg.hidden = true;
    msg.textContent = '';
  }
  for (const k of LOAD_KEYS) {
    const inp = $(`in-${k}`);
    const invalid = inp.dataset.parseError === '1' || (state.error?.field === k);
    inp.setAttribute('aria-invalid', invalid ? 'true' : 'false');
  }
  $('note').textContent = (state.notes ?? []).join(' · ');
  renderTable();
  renderComplianceTable();
  renderBadges();
  for (const p of PRESETS) {
    const on = LOAD_KEYS.every((k) => state.load[k] === p.load[k]);
    $(`preset-${p.id}`).setAttribute('aria-pressed', on ? 'true' : 'false');
  }
  const h = view.handle;
  h.setAttribute(
    'aria-label',
    `Tip force handle: fx ${show(sys, 'force', state.shownLoad.fx)}, fy ${show(sys, 'force', state.shownLoad.fy)} ${sys.force.unit}`,
  );
}

// ---------------------------------------------------------------- inputs

function inputText(k) {
  const v = toDisplay(state.sys, INPUT_QUANTITY[k], state.load[k]);
  if (!Number.isFinite(v)) return String(v);
  return String(Number(v.toPrecision(9)));
}

/** Write the load into the inputs, except one the user is typing in. */
function syncInputs() {
  for (const k of LOAD_KEYS) {
    const inp = $(`in-${k}`);
    if (document.activeElement === inp && inp.dataset.editing === '1') continue;
    inp.value = inputText(k);
    delete inp.dataset.parseError;
  }
  const sl = $('m-slider');
  if (Number.isFinite(state.load.m)) sl.value = String(state.load.m);
  sl.setAttribute('aria-valuetext', `${show(state.sys, 'moment', state.load.m)} ${state.sys.moment.unit}`);
}

function requestSolve() {
  state.dirty = true;
  schedule();
}

function setLoad(partial, { cold = false } = {}) {
  Object.assign(state.load, partial);
  if (cold) state.cold = true;
  state.track = null;
  syncInputs();
  renderPanel();
  requestSolve();
}

let srTimer = 0;
function announce() {
  clearTimeout(srTimer);
  srTimer = setTimeout(() => {
    const s = state.sys;
    $('sr-status').textContent =
      `fx ${show(s, 'force', state.load.fx)}, fy ${show(s, 'force', state.load.fy)} ${s.force.unit}, ` +
      `m ${show(s, 'moment', state.load.m)} ${s.moment.unit}`;
  }, 400);
}

function wireInputs() {
  for (const k of LOAD_KEYS) {
    const inp = $(`in-${k}`);
    inp.addEventListener('input', () => {
      inp.dataset.editing = '1';
      const p = parseNumber(inp.value);
      if (p.ok) {
        delete inp.dataset.parseError;
        state.load[k] = fromDisplay(state.sys, INPUT_QUANTITY[k], p.value);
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
        state.error = { text: `${k} ${p.reason}`, field: k, whole: true };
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
        // the input event has usually applied it already: solve again only if it changed
        if (p.ok && !Object.is(v, state.load[k])) {
          state.load[k] = v;
          requestSolve();
        }
      } else if (ev.key === 'ArrowUp' || ev.key === 'ArrowDown') {
        ev.preventDefault();
        const step = (k === 'm' ? KEY_MOMENT_STEP : KEY_FORCE_STEP) * (ev.shiftKey ? 10 : ev.altKey ? 0.1 : 1);
        const cur = Number.isFinite(state.load[k]) ? state.load[k] : 0;
        state.load[k] = cur + (ev.key === 'ArrowUp' ? step : -step);
        delete inp.dataset.editing;
        inp.value = inputText(k);
        delete inp.dataset.parseError;
        state.track = null;
        syncInputs();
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
  sl.addEventListener('input', () => {
    state.load.m = Number(sl.value);
    state.track = null;
    syncInputs();
    renderPanel();
    requestSolve();
  });
}

function wireHandle() {
  const h = view.handle;
  h.addEventListener('pointerdown', (ev) => {
    if (ev.pointerType === 'mouse' && ev.button !== 0) return;
    const p = view.clientToWorld(ev.clientX, ev.clientY);
    if (!p) return;
    ev.preventDefault();
    h.focus({ preventScroll: true });
    h.setPointerCapture(ev.pointerId);
    const head = headWorld();
    state.drag = { pointerId: ev.pointerId, offset: { x: head.x - p.x, y: head.y - p.y } };
    state.track = { target: clampToWorld(head), framesLeft: 60, fails: 0 };
    schedule();
  });
  h.addEventListener('pointermove', (ev) => {
    if (!state.drag || ev.pointerId !== state.drag.pointerId) return;
    // coalesce: only remember where the pointer is; the frame loop solves once per frame
    const p = view.clientToWorld(ev.clientX, ev.clientY);
    if (!p) return;
    const target = clampToWorld({ x: p.x + state.drag.offset.x, y: p.y + state.drag.offset.y });
    if (!state.track) state.track = { target, framesLeft: 60, fails: 0 };
    state.track.target = target;
    state.track.fails = 0;
    schedule();
  });
  const end = (ev) => {
    if (!state.drag || ev.pointerId !== state.drag.pointerId) return;
    state.drag = null;
    if (state.track) state.track.framesLeft = 60;
    if (h.hasPointerCapture(ev.pointerId)) h.releasePointerCapture(ev.pointerId);
    announce();
    schedule();
  };
  h.addEventListener('pointerup', end);
  h.addEventListener('pointercancel', end);
  h.addEventListener('lostpointercapture', end);

  h.addEventListener('keydown', (ev) => {
    const mult = ev.shiftKey ? 10 : ev.altKey ? 0.1 : 1;
    const f = KEY_FORCE_STEP * mult;
    const base = { ...state.shownLoad };
    let next = null;
    switch (ev.key) {
      case 'ArrowLeft': next = { fx: base.fx - f }; break;
      case 'ArrowRight': next = { fx: base.fx + f }; break;
      case 'ArrowUp': next = { fy: base.fy + f }; break;
      case 'ArrowDown': next = { fy: base.fy - f }; break;
      case 'PageUp': case '+': next = { m: base.m + KEY_MOMENT_STEP * mult }; break;
      case 'PageDown': case '-': next = { m: base.m - KEY_MOMENT_STEP * mult }; break;
      case 'Home': next = { fx: 0, fy: 0, m: 0 }; break;
      default: return;
    }
    ev.preventDefault();
    state.load = { ...base, ...next };
    setLoad({});
    announce();
  });
  // scroll on the handle turns the moment (a dial)
  h.addEventListener('wheel', (ev) => {
    ev.preventDefault();
    const dir = ev.deltaY < 0 ? 1 : -1;
    const base = Number.isFinite(state.shownLoad.m) ? state.shownLoad.m : 0;
    setLoad({ m: base + dir * KEY_MOMENT_STEP * (ev.shiftKey ? 10 : 1) });
    announce();
  }, { passive: false });
}

function buildLegend() {
  const box = $('legend');
  for (const m of MODELS) {
    const label = document.createElement('label');
    label.className = `legend-item m-${m.id}`;
    label.innerHTML =
      `<input type="checkbox" id="toggle-${m.id}" data-testid="toggle-${m.id}" checked>` +
      `<svg class="legend-swatch" viewBox="0 0 32 12" aria-hidden="true"><line x1="1" y1="6" x2="31" y2="6" class="shape m-${m.id}"/></svg>` +
      `<span>${m.label}</span>`;
    box.appendChild(label);
    label.querySelector('input').addEventListener('change', (ev) => {
      state.visible[m.id] = ev.target.checked;
      renderPanel();
      schedule();
      render();
    });
  }
}

function buildPresets() {
  const box = $('presets');
  for (const p of PRESETS) {
    const b = document.createElement('button');
    b.type = 'button';
    b.id = `preset-${p.id}`;
    b.dataset.testid = `preset-${p.id}`;
    b.textContent = p.label;
    b.title = p.title;
    b.addEventListener('click', () => applyPreset(p));
    box.appendChild(b);
  }
}

function applyPreset(p) {
  state.load = { ...p.load };
  for (const k of LOAD_KEYS) delete $(`in-${k}`).dataset.editing;
  setLoad({}, { cold: true });
  announce();
}

function updateUnitLabels() {
  const sys = state.sys;
  document.querySelectorAll('[data-unit]').forEach((e) => {
    e.textContent = e.classList.contains('u') ? `[${sys[e.dataset.unit].unit}]` : sys[e.dataset.unit].unit;
  });
  $('system-desc').textContent = `${sys.name}: ${sys.description}.`;
  updateEllipseOut();
}

function updateEllipseOut() {
  const sys = state.sys;
  $('ellipse-scale-out').textContent = `|F| = ${show(sys, 'force', state.ellipseScale, sys.id === 'nondim' ? 2 : 2)} ${sys.force.unit}`;
  $('ellipse-scale').setAttribute('aria-valuetext', $('ellipse-scale-out').textContent);
}

function wireView() {
  document.querySelectorAll('input[name="units"]').forEach((r) => {
    r.addEventListener('change', () => {
      if (!r.checked) return;
      state.sys = SYSTEMS[r.value];
      for (const k of LOAD_KEYS) delete $(`in-${k}`).dataset.editing;
      updateUnitLabels();
      setLoad({}, { cold: true });
    });
  });
  const es = $('ellipse-scale');
  es.addEventListener('input', () => {
    state.ellipseScale = 10 ** Number(es.value);
    updateEllipseOut();
    schedule();
    render();
  });
}

// ---------------------------------------------------------------- start

async function main() {
  view = createView($('view'));
  buildLegend();
  buildPresets();
  wireInputs();
  wireHandle();
  wireView();
  updateUnitLabels();
  try {
    solver = await createSolver({ timeoutMs: SOLVE_TIMEOUT_MS });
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
  window.flexlabDebug.redraw = () => {
    renderPanel();
    render();
  };
  window.flexlabDebug.solver = solver;
  state.ready = true;
  applyPreset(PRESETS.find((x) => x.id === DEFAULT_PRESET));
}

main();
