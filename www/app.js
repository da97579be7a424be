// Flexlab page: state, events and the solve/draw loop.
// The mechanics are in the wasm package; this file only moves numbers around.
import init, { solve, version } from './pkg/flexlab.js';
import { SYSTEMS, loadToSolver, resultToNondim, fmt, show, fromDisplay, toDisplay, parseNumber } from './units.js';
import { PRESETS, DEFAULT_PRESET } from './presets.js';
import { createView, MODELS, FORCE_SCALE, clampToWorld } from './draw.js';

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
  error: null, // { text, field }
  ready: false,
};

// counters for the browser test: solve rounds must never exceed animation frames
const stats = { frames: 0, solveRounds: 0, solves: 0 };
window.flexlabDebug = { state, stats };

let view;
let rafId = 0;

// ---------------------------------------------------------------- scenario / solve

function scenarioFor(modelId, load) {
  const L = loadToSolver(state.sys, load);
  const sc = {
    model: modelId,
    segments: [{ flexure: { length: state.sys.solverLength, ei: state.sys.solverEI } }],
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

/** Solve every model once for state.load. Exact first: if it fails, the whole picture is kept. */
function solveAll() {
  stats.solveRounds++;
  const load = { ...state.load };
  const cold = state.cold;
  state.cold = false;
  const failures = [];
  const notes = [];
  for (const m of MODELS) {
    const prev = cold ? undefined : state.models[m.id]?.raw;
    let r;
    let failure = null;
    try {
      stats.solves++;
      r = prev ? solve(scenarioFor(m.id, load), prev) : solve(scenarioFor(m.id, load));
      if (!r || r.status !== 'converged') failure = r?.message || `status "${r?.status}"`;
    } catch (e) {
      failure = e?.message ?? String(e);
    }
    let nd = null;
    if (!failure) {
      nd = resultToNondim(state.sys, r);
      if (!finitePose(nd.tip)) failure = 'the solver returned a non-finite tip pose';
    }
    if (failure) {
      failures.push({ model: m, text: failure });
      if (state.models[m.id]) state.models[m.id].stale = true;
      if (m.id === 'exact') {
        // keep the last good picture untouched: do not advance the approximate models either
        for (const o of MODELS) if (state.models[o.id]) state.models[o.id].stale = true;
        break;
      }
      continue;
    }
    state.models[m.id] = { raw: r, nd, stale: false };
    if (r.message) notes.push({ model: m.short, text: r.message });
  }
  const exactOk = !failures.some((f) => f.model.id === 'exact');
  if (exactOk) {
    state.shownLoad = load;
    // approximate models that failed now show an older load
  }
  if (failures.length) {
    const text = failures.map((f) => `${f.model.short}: ${f.text}`).join(' · ');
    state.error = { text, field: fieldOfMessage(text), whole: !exactOk };
  } else {
    state.error = null;
  }
  // group identical notes: "Exact, SCM-3: stepped off ..."
  const grouped = new Map();
  for (const n of notes) grouped.set(n.text, [...(grouped.get(n.text) ?? []), n.model]);
  state.notes = [...grouped].map(([text, who]) => `${who.join(', ')}: ${text}`);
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
  if (state.track) trackStep();
  if (state.dirty) {
    state.dirty = false;
    const ok = solveAll();
    if (state.track) state.track.fails = ok ? 0 : state.track.fails + 1;
    renderPanel();
  }
  render();
  if (state.dirty || state.track) schedule();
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
  if (entry.stale) return { icon: '⚠', text: 'not converged, last good shown', cls: 'bad' };
  if (entry.nd.stable === false) return { icon: '⚠', text: 'UNSTABLE', cls: 'bad' };
  return { icon: '✓', text: `stable · ${entry.nd.iterations ?? '?'} it`, cls: 'good' };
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
      cells.dr.textContent = `${show(sys, 'length', dr)}`;
      cells.dr.title = `${fmt(dr * 100, 2)} % of L`;
      cells.dtheta.textContent = deg(nd.tip.angle - ex.tip.angle);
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

function renderBadges() {
  const out = [];
  for (const m of MODELS) {
    const e = state.models[m.id];
    if (!e?.nd) continue;
    if (e.stale) out.push(`<span class="badge bad">⚠ ${m.short}: not converged, last good shape</span>`);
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
      (state.error.whole ? 'Solver rejected this load — showing the last good picture. ' : 'Partly failed. ') +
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
  renderBadges();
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
        if (p.ok) {
          state.load[k] = fromDisplay(state.sys, INPUT_QUANTITY[k], p.value);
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
    await init();
  } catch (e) {
    const msg = $('message');
    msg.hidden = false;
    msg.textContent = `Could not load the solver package (www/pkg): ${e?.message ?? e}. Run \`make build\`.`;
    $('version').textContent = 'not loaded';
    return;
  }
  $('version').textContent = `flexlab ${version()}`;
  state.ready = true;
  const p = PRESETS.find((x) => x.id === DEFAULT_PRESET);
  applyPreset(p);
  // the first picture is drawn synchronously so there is never an empty view
  state.dirty = false;
  solveAll();
  renderPanel();
  render();
  document.body.dataset.ready = 'true';
}

main();
