// @ts-check
// The legend (model toggles), the presets, the units and the view options.
import { buildLinearToggle } from './linear.js';
import { $ } from '../dom.js';
import { MODELS } from '../models.js';
import { PRESETS, presetById } from '../presets.js';
import { SYSTEMS, show } from '../units.js';
import { schedule } from './frame.js';
import { announce, requestSolve, syncLoadInputs } from './inputs.js';
import { renderPanel } from './panel.js';
import { render } from './picture.js';
import { renderPlots } from './plots.js';
import { startSolve } from './solve.js';
import { LOAD_KEYS, MODEL_SETTINGS, keyStepFor, rt, state, ui } from './state.js';
import { fitView } from './world.js';
import * as M from '../mechanism.js';

// ---------------------------------------------------------------- legend, presets, view

export function buildLegend() {
  const box = $('legend');
  for (const m of MODELS) {
    const label = document.createElement('label');
    label.className = `legend-item m-${m.id}`;
    label.title = m.title;
    label.innerHTML =
      `<input type="checkbox" id="toggle-${m.id}" data-testid="toggle-${m.id}" checked>` +
      `<svg class="legend-swatch" viewBox="0 0 32 12" aria-hidden="true"><line x1="1" y1="6" x2="31" y2="6" class="shape m-${m.id}"/></svg>` +
      `<span class="legend-label">${m.label}</span>`;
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
  buildLinearToggle(() => {
    render();
    renderPlots();
  });
}

export function buildPresets() {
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

/**
 * now: solve at once (the page's start: the first picture), not at the next frame.
 * @param {any} p a preset of presets.js @param {{ now?: boolean }} [options]
 */
export function applyPreset(p, { now = false } = {}) {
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
    rt.view.setWorld(u.world);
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

export function updateUnitLabels() {
  const sys = state.sys;
  document.querySelectorAll('[data-unit]').forEach((/** @type {HTMLElement} */ e) => {
    e.textContent = e.classList.contains('u') ? `[${sys[e.dataset.unit].unit}]` : sys[e.dataset.unit].unit;
  });
  $('system-desc').textContent = `${sys.name}: ${sys.description}.`;
  $('editor-units').textContent =
    `Lengths and (u, v) in ${sys.length.unit}, EI in ${sys.ei.unit}, bend angles in degrees, forces in ${sys.force.unit}. ` +
    'Arrow keys in a field nudge it (Shift ×10).';
  updateEllipseOut();
}

export function updateEllipseOut() {
  const sys = state.sys;
  const v = ui().ellipseScale;
  $('ellipse-scale-out').textContent = `|F| = ${show(sys, 'force', v, v < 0.01 ? 4 : v < 0.1 ? 3 : 2)} ${sys.force.unit}`;
  $('ellipse-scale').setAttribute('aria-valuetext', $('ellipse-scale-out').textContent);
}

export function syncEllipseSlider() {
  $('ellipse-scale').value = String(Math.log10(ui().ellipseScale));
  updateEllipseOut();
}

/**
 * The model settings of the UI state into the models' definitions (the options every solve
 * and sweep sends, the labels every table, legend and plot shows) and the fields.
 */
export function applyModelOptions() {
  for (const [id, st] of Object.entries(MODEL_SETTINGS)) {
    const m = MODELS.find((x) => x.id === id);
    const n = ui().modelOptions[id][st.key];
    m.options = { [st.key]: n };
    m.short = m.label = st.label(n);
    m.title = st.title(n);
    const lab = document.querySelector(`.legend-item.m-${id} .legend-label`);
    if (lab && lab.textContent !== m.label) lab.textContent = m.label;
    const inp = /** @type {HTMLInputElement} */ ($(`opt-${id}`));
    if (inp && !(document.activeElement === inp && inp.dataset.editing === '1')) inp.value = String(n);
  }
  const o = ui().modelOptions;
  const foot = { 'foot-scm': `SCM-${o.scm.modes} = smooth curvature, ${o.scm.modes} mode${o.scm.modes === 1 ? '' : 's'}`, 'foot-fem': `FEM-${o.fem.elements} = ${o.fem.elements} element${o.fem.elements === 1 ? '' : 's'} per flexure` };
  for (const [fid, t] of Object.entries(foot)) if ($(fid) && $(fid).textContent !== t) $(fid).textContent = t;
  const sel = /** @type {HTMLSelectElement} */ ($('ellipse-mode'));
  if (sel && sel.value !== ui().ellipses) sel.value = ui().ellipses;
  renderEllipseHelp();
}

/** What the ellipses drawn are (under the View controls). */
export function renderEllipseHelp() {
  const t = {
    true: 'True scale: each ellipse is the displacement C·f of its probe point for every probe force f of the size set above.',
    sqrt: 'Square-root scale: the drawn radius is √(δ·L) for a displacement δ = C·f, so a thin ellipse\'s minor axis shows; the exact model\'s true axis ratio is printed next to it (and the drawn one).',
    off: 'Ellipses hidden (the compliance table still lists them).',
  }[ui().ellipses] ?? '';
  const e = $('ellipse-mode-help');
  if (e && e.textContent !== t) e.textContent = t;
}

export function wireView() {
  for (const [id, st] of Object.entries(MODEL_SETTINGS)) {
    const inp = /** @type {HTMLInputElement} */ ($(`opt-${id}`));
    const msg = $(`opt-${id}-msg`);
    inp.addEventListener('input', () => {
      inp.dataset.editing = '1';
    });
    inp.addEventListener('change', () => {
      delete inp.dataset.editing;
      const v = Number(inp.value);
      const ok = inp.value.trim() !== '' && Number.isInteger(v) && v >= st.min && v <= st.max;
      const cur = ui().modelOptions[id][st.key];
      if (!ok) {
        msg.hidden = false;
        msg.textContent = `${inp.value.trim() || '(empty)'} is not a whole number from ${st.min} to ${st.max}: kept ${cur}.`;
        inp.value = String(cur);
        return;
      }
      msg.hidden = true;
      msg.textContent = '';
      if (v === cur) return;
      ui().modelOptions[id][st.key] = v;
      applyModelOptions();
      state.cold = true;
      renderPanel();
      renderPlots();
      requestSolve();
      announce(`${st.label(v)}: solving`);
    });
  }
  $('ellipse-mode').addEventListener('change', (ev) => {
    const v = /** @type {HTMLSelectElement} */ (ev.target).value;
    if (!['true', 'sqrt', 'off'].includes(v)) return;
    ui().ellipses = v;
    renderEllipseHelp();
    render();
  });
  document.querySelectorAll('input[name="units"]').forEach((/** @type {HTMLInputElement} */ r) => {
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

