// @ts-check
// The panel (load readouts, messages, tables, pad select, tendon, editor) and what a drag
// frame updates: the panel throttled, parts off screen deferred until the drag ends.
import { $, setAttr, setProp, setText } from '../dom.js';
import { PRESETS } from '../presets.js';
import { renderComplianceTable, renderTipTable, restTip } from '../tables.js';
import { fmt, show, toDisplay } from '../units.js';
import { schedule } from './frame.js';
import { syncLoadInputs } from './inputs.js';
import { padName, selectedLoadValues } from './pads.js';
import { probeLabels, renderBadges } from './picture.js';
import { renderPlots, requestSweep, sweep } from './plots.js';
import { DRAG_PAUSE_MS, LOAD_KEYS, PANEL_DRAG_INTERVAL_MS, interacting, mech, rt, state, stats, ui } from './state.js';
import { renderStiffness } from './materials.js';
import { renderProfile } from './profile-plot.js';
import { renderStressTable } from './stress.js';
import { renderVibration } from './vibration.js';
import * as M from '../mechanism.js';

/**
 * A slider dragged with a pointer is an interaction too (until the pointer lets go).
 * @param {HTMLInputElement} sl
 */
export function wireSliding(sl) {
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
/**
 * The panel's throttling while dragging: `timer` / `last` the 10 Hz updates, `offscreen` the
 * tables or the editor skipped because they were off screen, `pauseTimer` their update when the
 * drag pauses.
 */
export const panel = { timer: 0, last: -1e9, pending: false, partial: false, offscreen: false, pauseTimer: 0 };
export const onScreen = new Map(); // part ('results' | 'editor' | 'plots') -> intersects the viewport
export const visibleNow = (id) => onScreen.get(id) !== false;

/**
 * Watch which parts are on screen (IntersectionObserver).
 * @param {Record<string, Element | null>} parts part name -> the element that shows it
 */
export function observeVisibility(parts) {
  if (typeof IntersectionObserver !== 'function') return;
  const names = new Map(Object.entries(parts).filter(([, e]) => e).map(([k, e]) => [e, k]));
  const io = new IntersectionObserver((entries) => {
    for (const e of entries) {
      const id = names.get(e.target) ?? e.target.id;
      const was = visibleNow(id);
      onScreen.set(id, e.isIntersecting);
      // scrolled into view mid-drag: bring it up to date
      if (e.isIntersecting && !was && interacting()) {
        if (id === 'plots') {
          if (sweep.deferred) requestSweep();
          renderPlots();
        } else panelUpdate();
      }
    }
  });
  for (const e of names.keys()) io.observe(e);
}

/** After a solve result: the panel now, or (dragging) throttled. Returns what was rendered. */
export function panelUpdate() {
  if (!interacting()) {
    renderPanel();
    return 'full';
  }
  // the off-screen parts: once no result has come for DRAG_PAUSE_MS (the pointer rests)
  clearTimeout(panel.pauseTimer);
  panel.pauseTimer = setTimeout(() => {
    panel.pauseTimer = 0;
    if (interacting() && panel.offscreen) renderPanel({ lazy: true, offscreen: true });
  }, DRAG_PAUSE_MS);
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
export function flushDeferred() {
  if (panel.pending || panel.partial || state.inputsStale) {
    if (state.inputsStale) syncLoadInputs();
    renderPanel();
  }
  if (rt.plotsDeferred) renderPlots();
  if (sweep.deferred) requestSweep();
}

/**
 * The panel: load readouts, messages, tables, pad select, tendon, editor, the handles'
 * accessible labels. `lazy` (during a drag, at most every PANEL_DRAG_INTERVAL_MS): all of it
 * but the preset buttons and the editor's scenario JSON (they wait for the end of the drag),
 * and the tables and the editor when off screen (they wait for a pause of the drag, its end, or
 * scrolling into view; `offscreen`: now, the pause has come). Their updates, laid out and
 * painted though not seen, were most of a drag's long frames.
 * @param {{ lazy?: boolean, light?: boolean, offscreen?: boolean }} [options]
 */
export function renderPanel({ lazy = false, light = false, offscreen = false } = {}) {
  clearTimeout(panel.timer);
  panel.timer = 0;
  panel.pending = false;
  panel.last = performance.now();
  stats.panelRenders++;
  const wait = lazy && !offscreen;
  const skipTables = light || (wait && !visibleNow('results'));
  const skipEditor = light || (wait && !visibleNow('editor'));
  panel.offscreen = !light && (skipTables || skipEditor);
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
  rt.editor.jsonSolverError(state.error?.whole && state.error.reason === 'input rejected' ? state.error.text : null);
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
  // the problem in plain words next to the load fields
  const fieldMsgs = [];
  for (const k of LOAD_KEYS) {
    const inp = $(`in-${k}`);
    if (inp.dataset.parseError === '1') fieldMsgs.push(`${k} = “${inp.value.trim()}” is not a number; the last valid value is used.`);
    else if (errPath && paths[k] && errPath === paths[k]) fieldMsgs.push(`${k}: ${plainError(state.error.text)}`);
  }
  if (errPath === 'tendon.tension') fieldMsgs.push(`tension: ${plainError(state.error.text)}`);
  const lm = $('load-msg');
  setText(lm, fieldMsgs.join(' '));
  setProp(lm, 'hidden', !fieldMsgs.length);
  const tIn = $('in-tension');
  setAttr(tIn, 'aria-invalid', tIn.dataset.parseError === '1' || errPath === 'tendon.tension' ? 'true' : 'false');
  renderNotes();
  renderStiffness();
  if (!skipTables) {
    const mm = state.shownMech ?? mech();
    renderTipTable($('table-body'), { sys, models: state.models, visible: ui().visible, rest: restTip(mm) });
    renderComplianceTable($('compliance-body'), { sys, models: state.models, visible: ui().visible, probeLabels: probeLabels(mm) });
    renderStressTable();
    renderProfile();
    if (!lazy) renderVibration();
  }
  renderBadges();
  if (!lazy) renderPresetsPressed(); // a drag changes no preset button
  renderKeyStep();
  renderPadSelect();
  renderTendon();
  // (on screen during a drag: its fields, not the scenario JSON, which follows when it ends)
  if (!skipEditor) rt.editor.render(mech(), sys, errPath, { lazy });
  // the handles' accessible labels follow with the panel (not at frame rate: picture.js)
  rt.labelsDue = true;
  if (interacting()) schedule();
}

/**
 * The notes under the drawing: the last edit's, then one compact line per model whose full
 * text opens on demand (a <details>). Rebuilt only when the text changes.
 */
export function renderNotes() {
  const box = $('note');
  const notes = state.notes ?? [];
  const key = JSON.stringify([state.editNote, notes]);
  if (box.dataset.key === key) return;
  box.dataset.key = key;
  box.replaceChildren();
  if (state.editNote) {
    const p = document.createElement('p');
    p.className = 'edit-note';
    p.textContent = state.editNote;
    box.append(p);
  }
  for (const n of notes) {
    const d = document.createElement('details');
    d.className = 'model-note';
    d.dataset.model = n.model;
    const s = document.createElement('summary');
    const b = document.createElement('b');
    b.textContent = `${n.model}: `;
    s.append(b, n.short);
    const p = document.createElement('p');
    p.textContent = n.text;
    d.append(s, p);
    box.append(d);
  }
}

/** A solver message without its model and path prefixes ("Exact: loads[0].force[1]: …"). @param {string} t */
export const plainError = (t) => String(t).replace(/^[A-Za-z0-9-]+: /, '').replace(/^[A-Za-z_][\w.[\]]*: /, '');

export function renderKeyStep() {
  const sys = state.sys;
  const v = show(sys, 'force', ui().forceStep, 4);
  const t = `, ±${v.includes('.') && !v.includes('e') ? v.replace(/0+$/, '').replace(/\.$/, '') : v} ${sys.force.unit} per press`;
  if ($('key-step').textContent !== t) $('key-step').textContent = t;
}

export function renderPresetsPressed() {
  const cur = JSON.stringify(mech());
  for (const p of PRESETS) {
    const on = JSON.stringify(p.mech()) === cur;
    const b = $(`preset-${p.id}`);
    if (b.getAttribute('aria-pressed') !== String(on)) b.setAttribute('aria-pressed', on ? 'true' : 'false');
  }
}

export function renderPadSelect() {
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

export function renderTendon() {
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

