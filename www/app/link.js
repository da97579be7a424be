// @ts-check
// The UI state in and out (getUiState / setUiState) and the link: the state in the URL hash.
import { $ } from '../dom.js';
import { MODELS } from '../models.js';
import { PRESETS } from '../presets.js';
import { decodeHash, encodeState } from '../share.js';
import { applyTheme } from '../theme.js';
import { SYSTEMS } from '../units.js';
import { applyModelOptions, syncEllipseSlider, updateUnitLabels } from './controls.js';
import { announce, requestSolve, syncLoadInputs } from './inputs.js';
import { renderPanel } from './panel.js';
import { renderPlots } from './plots.js';
import { modelKey } from './solve.js';
import { LOAD_KEYS, defaultUi, rt, state, ui } from './state.js';
import * as M from '../mechanism.js';

// ---------------------------------------------------------------- UI state (serialisable)

/** A JSON-able copy of the whole UI state. */
export function getUiState() {
  return M.clone(state.ui);
}

/**
 * Adopt a UI state (e.g. from the URL hash); throws on a mechanism the page cannot hold.
 * `seed` ({model: [q…]}): the equilibria to start the first solve from (a link's branch).
 * @param {Partial<import('./state.js').UiState>} u @param {any} [seed]
 */
export function setUiState(u, seed = null) {
  const d = defaultUi();
  const { mech: mm } = M.normaliseMech(u.mech ?? d.mech);
  const next = { ...d, ...u, mech: mm, visible: { ...d.visible, ...(u.visible ?? {}) }, plots: { ...d.plots, ...(u.plots ?? {}) }, stiffness: { ...d.stiffness, ...(u.stiffness ?? {}) } };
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
  next.modelOptions = { scm: { ...d.modelOptions.scm, ...(u.modelOptions?.scm ?? {}) }, fem: { ...d.modelOptions.fem, ...(u.modelOptions?.fem ?? {}) } };
  applyModelOptions();
  state.seed = seed ? { key: modelKey(), q: seed } : null;
  applyTheme(next.theme, { remember: !state.fromLink });
  rt.themeSelect?.set(next.theme);
  $('point-help').hidden = !next.editPoints;
  $('handle-help').hidden = !!next.editPoints;
  $(`units-${next.units}`).checked = true;
  for (const m of MODELS) $(`toggle-${m.id}`).checked = !!next.visible[m.id];
  $('edit-points').checked = !!next.editPoints;
  rt.view.setWorld(next.world);
  updateUnitLabels();
  syncEllipseSlider();
  state.cold = true;
  syncLoadInputs();
  renderPanel();
  renderPlots();
  requestSolve();
}

// ---------------------------------------------------------------- the link (URL hash)

export const KNOWN = { presets: PRESETS.map((p) => p.id), units: Object.keys(SYSTEMS), models: MODELS.map((m) => m.id) };

/** Generalised coordinates of every model's equilibrium on screen (for the link). */
export function seedOf() {
  const key = modelKey();
  const out = {};
  for (const m of MODELS) {
    const e = state.models[m.id];
    const q = e?.raw?.state?.q;
    if (e && !e.stale && !e.outdated && e.key === key && q && q.length) out[m.id] = Array.from(q);
  }
  return out;
}

export function linkHash() {
  return encodeState(ui(), seedOf());
}

/** Debounced: the hash follows the state (history.replaceState, no new history entries). */
export function scheduleHash() {
  if (rt.hashTimer || !state.firstPicture) return;
  rt.hashTimer = setTimeout(writeHash, 300);
}

/** @param {boolean} [force] */
export function writeHash(force = false) {
  clearTimeout(rt.hashTimer);
  rt.hashTimer = 0;
  if (!force && (state.dirty || state.inFlight || state.track || state.drag)) {
    scheduleHash();
    return;
  }
  if (state.error?.whole && !force) return; // the request cannot be solved: keep the last good link
  const h = linkHash();
  if (!h) return;
  rt.lastHash = h;
  if (location.hash.slice(1) === h) return;
  try {
    history.replaceState(history.state, '', `${location.pathname}${location.search}#${h}`);
  } catch {
    // a sandboxed frame may refuse: the link button still shows the link
  }
}

/** @param {string | null} text @param {'bad' | 'note'} [kind] */
export function linkMessage(text, kind = 'bad') {
  const el = $('link-message');
  el.hidden = !text;
  el.classList.toggle('note-box', kind !== 'bad');
  el.querySelector('.text').textContent = text ?? '';
}

/** Adopt the state in location.hash, if any. Returns true if one was adopted. */
export function restoreFromHash() {
  let d;
  try {
    d = decodeHash(location.hash, defaultUi(), KNOWN);
  } catch (e) {
    linkFailed(e?.message ?? String(e));
    return false;
  }
  if (!d) return false;
  rt.lastHash = location.hash.slice(1);
  state.fromLink = true;
  setUiState(d.ui, d.seed);
  linkMessage(d.notes.length ? `Link opened; ${d.notes.join('; ')}.` : null, 'note');
  announce('State restored from the link');
  return true;
}

/** @param {string} reason */
export function linkFailed(reason) {
  state.fromLink = false;
  linkMessage(`This link could not be opened: ${reason}. Showing the default preset instead.`);
  setUiState(defaultUi());
}

export async function copyLink() {
  writeHash(true);
  const h = rt.lastHash ?? linkHash();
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

