// @ts-check
// The load and tendon fields and sliders, edits of the mechanism, screen-reader announcements.
import { $, setAttr, setProp } from '../dom.js';
import { fromDisplay, parseNumber, show, toDisplay } from '../units.js';
import { schedule } from './frame.js';
import { selectedLoadValues, setSelectedLoad } from './pads.js';
import { panelUpdate, renderPanel, renderTendon, wireSliding } from './panel.js';
import { render } from './picture.js';
import { renderPlots } from './plots.js';
import { INPUT_QUANTITY, LOAD_KEYS, mech, rt, state, ui } from './state.js';
import { expandView } from './world.js';

// ---------------------------------------------------------------- inputs

/** @param {string} k 'fx' | 'fy' | 'm' @returns {string} */
export function inputText(k) {
  const v = toDisplay(state.sys, INPUT_QUANTITY[k], selectedLoadValues()[k]);
  if (!Number.isFinite(v)) return String(v);
  // non-dimensional: the value itself (drags are rounded already); converted to other units,
  // six significant digits (1 EI/L² is 34.3111 N of the steel flexure, not 34.3111111)
  return String(Number(v.toPrecision(state.sys.id === 'nondim' ? 9 : 6)));
}

/** Write the selected load into the inputs, except one the user is typing in. */
export function syncLoadInputs() {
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
export function interactionEnded() {
  state.expandPending = true;
  if (!state.inFlight && !state.dirty && !state.track && !state.fitPending && !state.drag && state.firstPicture) {
    state.expandPending = false;
    expandView();
    renderPanel();
    render();
  }
}

export function requestSolve() {
  state.dirty = true;
  schedule();
}

/**
 * Apply an edit to the requested mechanism and solve it.
 * @param {(mech: any) => (string | void)} mutate  changes the requested mechanism; may return a note
 * @param {{ structural?: boolean, fit?: boolean, cold?: boolean }} [options]
 */
export function edit(mutate, { structural = false, fit = false, cold = false } = {}) {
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

/** @param {string} [text] (default: the selected load) */
export function announce(text) {
  clearTimeout(rt.srTimer);
  rt.srTimer = setTimeout(() => {
    const s = state.sys;
    const L = selectedLoadValues();
    $('sr-status').textContent =
      text ??
      `fx ${show(s, 'force', L.fx)}, fy ${show(s, 'force', L.fy)} ${s.force.unit}, m ${show(s, 'moment', L.m)} ${s.moment.unit}`;
  }, 400);
}

export function wireLoadInputs() {
  for (const k of LOAD_KEYS) {
    const inp = $(`in-${k}`);
    inp.addEventListener('input', () => {
      inp.dataset.editing = '1';
      const p = parseNumber(inp.value);
      if (p.ok) {
        delete inp.dataset.parseError;
        setSelectedLoad({ [k]: fromDisplay(state.sys, INPUT_QUANTITY[k], p.value) });
        state.track = null;
        // a typed load is solved cold: the equilibrium reached by loading from rest, the same
        // as a drag to it or its link when that path has no fold (not the branch on screen)
        state.cold = true;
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
          state.cold = true; // typed: from rest (see the input handler)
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

/** @param {number} i */
export function selectPad(i) {
  if (ui().selected === i) return;
  ui().selected = i;
  for (const k of LOAD_KEYS) delete $(`in-${k}`).dataset.editing;
  syncLoadInputs();
  renderPanel();
  render();
  renderPlots();
}

export function wireTendon() {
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
    state.cold = true; // a typed tension: from rest, like a typed load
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

