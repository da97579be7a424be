// @ts-check
// Statics, live: the rods' lengths in, the equilibrium (rigStatics, warm-started) out.
import { $ } from '../dom.js';
import { rigModes, rigStatics } from '../pkg/flexlab.js';
import { draw } from './render.js';
import { stopPlay } from './runs.js';
import { DEG, MM, fmt, rt, state } from './state.js';

// ------------------------------------------------------------------ statics

export function setBadges() {
  const b = $('badges');
  const r = state.last;
  if (!r) { b.innerHTML = ''; return; }
  if (state.stale) b.innerHTML = '<span class="badge bad">no equilibrium: last good pose shown</span>';
  else if (!r.stable) b.innerHTML = '<span class="badge bad">unstable equilibrium</span>';
  else b.innerHTML = '';
}

export function readouts(r, ms) {
  $('out-x').textContent = fmt(r.end[0] * MM, 2);
  $('out-y').textContent = fmt(r.end[1] * MM, 2);
  $('out-t1').textContent = fmt(r.frames[0][2] * DEG, 3);
  $('out-t2').textContent = fmt(r.frames[2][2] * DEG, 3);
  $('out-bend2').textContent = fmt(r.flexure_tips[1][2] * DEG, 3);
  $('out-f1').textContent = fmt(r.forces[0], 2);
  $('out-f2').textContent = fmt(r.forces[1], 2);
  const st = $('out-stable');
  st.textContent = r.stable ? 'stable' : 'unstable';
  st.className = r.stable ? 'good' : 'bad';
  $('out-energy').textContent = fmt(r.energy * 1e3, 3);
  if (ms != null) $('out-ms').textContent = ms.toFixed(ms < 10 ? 2 : 1);
}

// The natural frequencies with the rods locked (rigModes: six perturbed static solves), once
// the rods have rested for MODES_IDLE ms: a drag stays at frame rate.
const MODES_IDLE = 150;
let modesTimer = 0;
function scheduleModes(/** @type {[number, number]} */ rods) {
  window.clearTimeout(modesTimer);
  const out = $('out-modes');
  out.textContent = '…';
  modesTimer = window.setTimeout(() => {
    try {
      const m = rigModes(rt.P, rods);
      out.textContent = m.frequencies.length ? m.frequencies.slice(0, 2).map((f) => fmt(f, 2)).join(', ') : '–';
    } catch (e) {
      out.textContent = '–';
      out.title = String(/** @type {any} */ (e)?.message ?? e);
    }
  }, MODES_IDLE);
}

export function solveNow() {
  const rods = /** @type {[number, number]} */ (state.rods.slice());
  const t0 = performance.now();
  let r = null;
  let err = null;
  try {
    r = rigStatics(rt.P, rods, state.last);
  } catch (e) {
    err = e;
    try {
      r = rigStatics(rt.P, rods, null); // cold start
      err = null;
    } catch (e2) {
      err = e2;
    }
  }
  const ms = performance.now() - t0;
  const box = $('rig-error');
  if (r) {
    state.last = r;
    state.stale = false;
    box.hidden = true;
    readouts(r, ms);
    scheduleModes(rods);
  } else {
    state.stale = true;
    box.hidden = false;
    box.textContent = `No equilibrium for l01 = ${fmt(rods[0] * MM, 1)} mm, l02 = ${fmt(rods[1] * MM, 1)} mm: ${err?.message ?? err}. The last good pose is shown.`;
  }
  setBadges();
  draw();
}

export function requestSolve() {
  if (!rt.solveRaf) rt.solveRaf = requestAnimationFrame(() => { rt.solveRaf = 0; solveNow(); });
}

export function setRods(rods, { fromUser = false, source = null } = {}) {
  state.rods = rods;
  for (const k of [0, 1]) {
    const mm = +(rods[k] * MM).toFixed(3);
    const range = $(`l0${k + 1}-range`);
    const num = $(`l0${k + 1}-num`);
    if (source !== range) range.value = String(mm);
    if (source !== num) { num.value = String(+mm.toFixed(1)); num.removeAttribute('aria-invalid'); }
  }
  if (fromUser) {
    stopPlay({ clearCursor: true });
    // the last run's trajectory is not of this pose: it goes (the plots keep the run)
    state.overlay = null;
    for (const k of [0, 1]) if (source !== $(`l0${k + 1}-num`)) fieldMessage(k, null);
  }
  requestSolve();
}

/** The message next to rod k's number box (null: none). @param {number} k @param {string | null} text */
export function fieldMessage(k, text) {
  const m = $(`l0${k + 1}-msg`);
  if (!m) return;
  m.hidden = !text;
  m.textContent = text ?? '';
}

export function bindRod(k) {
  const range = $(`l0${k + 1}-range`);
  const num = $(`l0${k + 1}-num`);
  // the box accepts what the slider can show: one range for both (rig.html's slider's)
  num.min = range.min;
  num.max = range.max;
  const name = `l0${k + 1}`;
  range.addEventListener('input', () => {
    const rods = state.rods.slice();
    rods[k] = Number(range.value) / MM;
    setRods(rods, { fromUser: true, source: range });
  });
  /** @param {boolean} commit  the edit is over (change): a rejected value reverts */
  const fromNum = (commit) => {
    const v = Number(num.value);
    const ok = num.value.trim() !== '' && Number.isFinite(v) && v >= Number(num.min) && v <= Number(num.max);
    if (!ok) {
      const kept = +(state.rods[k] * MM).toFixed(1);
      const why = num.value.trim() === '' || !Number.isFinite(v) ? 'is not a number' : `is outside ${num.min}–${num.max} mm`;
      if (commit) {
        fieldMessage(k, `${name} = ${num.value.trim() || '(empty)'} ${why}: kept ${kept} mm.`);
        num.value = String(kept);
        num.removeAttribute('aria-invalid');
      } else {
        num.setAttribute('aria-invalid', 'true');
        fieldMessage(k, `${name} ${why} (${num.min}–${num.max} mm); ${kept} mm is still used.`);
      }
      return;
    }
    num.setAttribute('aria-invalid', 'false');
    fieldMessage(k, null);
    const rods = state.rods.slice();
    rods[k] = v / MM;
    setRods(rods, { fromUser: true, source: num });
  };
  num.addEventListener('input', () => fromNum(false));
  num.addEventListener('change', () => fromNum(true));
}
