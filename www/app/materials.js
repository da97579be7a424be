// @ts-check
// The section and material of the flexures: "stiffness from" EI (the editor's, as before) or a
// rectangular section and a material (a preset of the package's materials() or custom). Kept
// non-dimensionally in ui.stiffness (units.js sectionToSolver turns it into the solver's
// section and material); shown in the units of the page.
import { $, setAttr, setProp, setText } from '../dom.js';
import { citeSources, fillMaterialSelect, loadPresets } from '../materials.js';
import { parseNumber, show, toDisplay, fromDisplay } from '../units.js';
import { requestSolve } from './inputs.js';
import { plainError, renderPanel } from './panel.js';
import { SI_STRESS, state, ui } from './state.js';

/** @typedef {import('../materials.js').Material} Material */

/** The package's material presets (SI), once loaded. @type {Material[]} */
export let MATERIALS = [];
let pkgOk = false;
/** Is the package initialised in the page (materials(), modes())? */
export const pkgReady = () => pkgOk;

/** The fields: key of ui.stiffness -> its display quantity (null: shown as given). */
const FIELDS = { width: 'length', thickness: 'length', E: 'modulus', yield: 'stress', density: null };
const OPTIONAL = new Set(['yield', 'density']);
const NAMES = { width: 'width w', thickness: 'thickness t', E: 'modulus E', yield: 'yield stress σy', density: 'density ρ' };

/** Load the presets (the package in the page, from the compiled module) and fill the select. */
export async function loadMaterials() {
  MATERIALS = await loadPresets();
  pkgOk = MATERIALS.length > 0;
  fillMaterialSelect(/** @type {HTMLSelectElement} */ ($('material')), MATERIALS);
  renderPanel();
}

export const materialByKey = (key) => MATERIALS.find((m) => m.key === key) ?? null;

/** A preset's values, non-dimensional (stresses in EI/L⁴ of the Steel system's reference). @param {Material} m */
const presetValues = (m) => ({ E: m.E / SI_STRESS, yield: m.yield == null ? null : m.yield / SI_STRESS, density: m.density ?? null });

/** @param {string} s */

/** The displayed text of one field. @param {string} k */
function fieldText(k) {
  const v = ui().stiffness[k];
  if (v == null) return '';
  const q = FIELDS[k];
  const d = q ? toDisplay(state.sys, q, v) : v;
  return Number.isFinite(d) ? String(Number(d.toPrecision(6))) : String(d);
}

/** The error of the last solve that names a section or material field: its key. @returns {string | null} */
export function stiffnessErrorKey() {
  const p = state.error?.path ?? '';
  const m = /flexure\.(?:section|material)\.(width|thickness|E|yield|density)$/.exec(p) ?? /flexure\.(section|material)$/.exec(p);
  if (!m) return null;
  return m[1] === 'section' ? 'thickness' : m[1] === 'material' ? 'E' : m[1];
}

export function renderStiffness() {
  const st = ui().stiffness;
  const sys = state.sys;
  const on = st.from === 'section';
  setProp(/** @type {HTMLInputElement} */ ($('stiff-ei')), 'checked', !on);
  setProp(/** @type {HTMLInputElement} */ ($('stiff-section')), 'checked', on);
  setProp($('stiff-fields'), 'hidden', !on);
  const errKey = on ? stiffnessErrorKey() : null;
  const msgs = [];
  for (const k of Object.keys(FIELDS)) {
    const inp = /** @type {HTMLInputElement} */ ($(`in-${k}`));
    if (!(document.activeElement === inp && inp.dataset.editing === '1')) {
      setProp(inp, 'value', fieldText(k));
      delete inp.dataset.parseError;
    }
    const bad = inp.dataset.parseError === '1';
    setAttr(inp, 'aria-invalid', bad || errKey === k ? 'true' : 'false');
    if (bad) msgs.push(`${inp.dataset.label ?? k} = “${inp.value.trim()}” is not a number; the last valid value is used.`);
    else if (errKey === k) {
      // the solver's words, its number (solver units) replaced by the value as entered
      const what = plainError(state.error.text).replace(/,?\s*got\s+\S+\s*$/, '');
      const unit = FIELDS[k] ? sys[FIELDS[k]].unit : 'kg/m³';
      msgs.push(`${NAMES[k]}: ${what} (entered ${fieldText(k)} ${unit}).`);
    } else if (on && k !== 'density' && st[k] != null && !(st[k] > 0 && Number.isFinite(st[k]))) {
      // (nothing derived from a modulus of 0: no “yield strain = Infinity”)
      setAttr(inp, 'aria-invalid', 'true');
      msgs.push(`${NAMES[k]} must be a positive, finite number (entered ${fieldText(k)}).`);
    }
  }
  setText($('stiff-msg'), msgs.join(' '));
  setProp($('stiff-msg'), 'hidden', !msgs.length);
  const sel = /** @type {HTMLSelectElement} */ ($('material'));
  const key = materialByKey(st.material) ? st.material : 'custom';
  if (sel.options.length && sel.value !== key) sel.value = key;
  const mat = materialByKey(key);
  const notes = [];
  if (mat?.polymer) notes.push('⚠ A polymer: the linear-elastic model is a first estimate (creep, strain-rate and temperature dependence and the anisotropy of printed parts are not modelled).');
  if (mat) notes.push(`Source: ${mat.source}.`);
  if (mat && sys.id === 'nondim') notes.push('Non-dimensional units: E and σy are in EI/L⁴ of the Steel system’s reference flexure (L = 30 mm, EI = 0.0309 N·m²).');
  const note = $('material-note');
  // (the sources cite the papers as the page does: author and year, linked to the references)
  const html = citeSources(notes.join(' '));
  if (note.dataset.html !== html) {
    note.innerHTML = html;
    note.dataset.html = html;
  }
  note.classList.toggle('polymer', !!mat?.polymer);
  const ei = (st.E * st.width * st.thickness ** 3) / 12;
  const eps = st.yield != null ? st.yield / st.E : null;
  const valid = ['E', 'width', 'thickness'].every((k) => st[k] > 0 && Number.isFinite(st[k])) && (eps == null || Number.isFinite(eps));
  setText($('stiff-derived'), on && valid
    ? `EI = E w t³/12 = ${show(sys, 'ei', ei)} ${sys.ei.unit}${sys.id === 'nondim' ? '' : ` (${(ei).toPrecision(3)} × the reference)`}` +
      (eps != null ? `; yield strain σy/E = ${eps.toPrecision(3)}` : '; no yield stress: no safety factor')
    : '');
}

/** @param {Partial<import('./state.js').Stiffness>} patch */
function setStiffness(patch) {
  Object.assign(ui().stiffness, patch);
  state.cold = true; // another flexure: from rest, like a typed load
  renderPanel();
  requestSolve();
}

export function wireStiffness() {
  for (const r of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('input[name="stiff-from"]'))) {
    r.addEventListener('change', () => {
      if (r.checked) setStiffness({ from: r.value === 'section' ? 'section' : 'ei' });
    });
  }
  const sel = /** @type {HTMLSelectElement} */ ($('material'));
  sel.addEventListener('change', () => {
    const m = materialByKey(sel.value);
    // (a preset replaces what is being typed)
    for (const k of Object.keys(FIELDS)) delete $(`in-${k}`).dataset.editing;
    setStiffness(m ? { material: m.key, ...presetValues(m) } : { material: 'custom' });
  });
  for (const [k, q] of Object.entries(FIELDS)) {
    const inp = /** @type {HTMLInputElement} */ ($(`in-${k}`));
    inp.dataset.label = { width: 'w', thickness: 't', E: 'E', yield: 'σy', density: 'ρ' }[k];
    inp.addEventListener('input', () => {
      inp.dataset.editing = '1';
      const text = inp.value.trim();
      if (text === '' && OPTIONAL.has(k)) {
        delete inp.dataset.parseError;
        setStiffness({ [k]: null, ...(k === 'density' ? {} : { material: 'custom' }) });
        return;
      }
      const p = parseNumber(text);
      if (!p.ok) {
        inp.dataset.parseError = '1';
        renderPanel();
        return;
      }
      delete inp.dataset.parseError;
      const v = q ? fromDisplay(state.sys, q, p.value) : p.value;
      setStiffness({ [k]: v, ...(k === 'E' || k === 'yield' || k === 'density' ? { material: 'custom' } : {}) });
    });
    const done = () => {
      if (inp.dataset.parseError === '1') return;
      delete inp.dataset.editing;
      renderStiffness();
    };
    inp.addEventListener('change', done);
    inp.addEventListener('blur', done);
    inp.addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter') done();
    });
  }
}
