// @ts-check
// Presentation mode: a load ramp (every load and the tendon tension from zero to the values set
// and back, solved warm along the way), the drawing full screen with large type, and the
// keyboard shortcuts with their help overlay (`?`).
import { $ } from '../dom.js';
import { schedule } from './frame.js';
import { announce, requestSolve, syncLoadInputs } from './inputs.js';
import { renderPanel } from './panel.js';
import { mech, state } from './state.js';
import { presenting, setPresenting, wirePresenting } from './presenting.js';
import * as M from '../mechanism.js';

export const RAMP_MS = 2500; // zero to the values set, and as long back

/** @type {{ target: any, t0: number, raf: number } | null} */
let ramp = null;

/** Is the ramp playing? */
export const ramping = () => !!ramp;

/**
 * One step of the ramp (the frame loop calls it before it solves): the loads at λ(t), a
 * triangle 0 → 1 → 0 over 2·RAMP_MS; at its end the loads set are put back (solved cold, like
 * a typed load).
 */
export function rampStep() {
  if (!ramp) return;
  const t = (performance.now() - ramp.t0) / RAMP_MS;
  if (t >= 2) {
    stopRamp();
    return;
  }
  const lam = t <= 1 ? t : 2 - t;
  setScaled(ramp.target, lam);
  state.dirty = true;
}

/** @param {any} target the mechanism with the loads set @param {number} lam */
function setScaled(target, lam) {
  const m = mech();
  m.loads.forEach((l, i) => {
    const g = target.loads[i];
    if (!g) return;
    l.force = [g.force[0] * lam, g.force[1] * lam];
    l.moment = g.moment * lam;
  });
  if (m.tendon && target.tendon) m.tendon.tension = target.tendon.tension * lam;
  state.inputsStale = true;
}

export function startRamp() {
  if (ramp || !state.shownMech) return;
  const target = M.clone(mech());
  const some = target.loads.some((l) => l.force[0] || l.force[1] || l.moment) || (target.tendon?.tension ?? 0) > 0;
  if (!some) {
    announce('No load to ramp: set a load first');
    return;
  }
  ramp = { target, t0: performance.now(), raf: 0 };
  state.drag = null;
  state.track = null;
  state.sliding = true; // an interaction: the panel and the plots follow throttled
  setScaled(target, 0);
  state.cold = true; // from rest, then warm along the ramp
  renderPlayButton();
  const tick = () => {
    if (!ramp) return;
    schedule();
    ramp.raf = requestAnimationFrame(tick);
  };
  tick();
  announce('Load ramp: from zero to the load set and back');
}

export function stopRamp() {
  if (!ramp) return;
  cancelAnimationFrame(ramp.raf);
  setScaled(ramp.target, 1);
  ramp = null;
  state.sliding = false;
  state.cold = true; // the load set, as if typed
  syncLoadInputs();
  renderPlayButton();
  renderPanel();
  requestSolve();
  schedule();
}

function renderPlayButton() {
  const b = $('play-ramp');
  b.textContent = ramp ? '■ Stop' : '▶ Play load ramp';
  b.setAttribute('aria-pressed', ramp ? 'true' : 'false');
}

/**
 * Full screen: the presentation layout (presenting.js), the drawing, the key numbers and one
 * plot; where the browser refuses full screen, the same layout over the window.
 */
export function toggleFullscreen() {
  const fig = $('figure');
  if (document.fullscreenElement) document.exitFullscreen?.();
  else if (presenting()) {
    setPresenting(false);
    renderFullscreenButton(false);
  }
  else if (!fig.requestFullscreen) windowed();
  else fig.requestFullscreen().catch(() => windowed());
}

function windowed() {
  $('figure').classList.add('windowed');
  setPresenting(true);
  renderFullscreenButton(true);
  announce('Full screen is not available here: the presentation layout over the window (F or Esc to leave)');
}

/** @param {boolean} on */
function renderFullscreenButton(on) {
  $('fullscreen').setAttribute('aria-pressed', on ? 'true' : 'false');
  $('fullscreen').textContent = on ? '⤡ Exit full screen' : '⤢ Full screen';
}

/** Is the key event meant for a field (typing), not for the page's shortcuts? @param {KeyboardEvent} ev */
const typing = (ev) => {
  const t = /** @type {HTMLElement} */ (ev.target);
  return !!t.closest?.('input, textarea, select, [contenteditable="true"]') || ev.ctrlKey || ev.metaKey || ev.altKey;
};

export function toggleHelp(open = undefined) {
  const d = /** @type {HTMLDialogElement} */ ($('help'));
  const show = open ?? !d.open;
  if (show && !d.open) d.showModal();
  else if (!show && d.open) d.close();
}

export function wirePresentation() {
  $('play-ramp').addEventListener('click', () => (ramp ? stopRamp() : startRamp()));
  // a hand on the drawing takes over from the ramp
  $('view').addEventListener('pointerdown', () => stopRamp(), { capture: true });
  $('fullscreen').addEventListener('click', toggleFullscreen);
  $('help-open').addEventListener('click', () => toggleHelp(true));
  $('help-close').addEventListener('click', () => toggleHelp(false));
  document.addEventListener('fullscreenchange', () => {
    const on = document.fullscreenElement === $('figure');
    setPresenting(on);
    renderFullscreenButton(on);
  });
  wirePresenting();
  document.addEventListener('keydown', (ev) => {
    if (typing(ev)) return;
    const onHandle = !!(/** @type {HTMLElement} */ (ev.target).closest?.('.handle'));
    if (ev.key === '?') {
      ev.preventDefault();
      toggleHelp();
    } else if ((ev.key === 'f' || ev.key === 'F') && !onHandle) {
      ev.preventDefault();
      toggleFullscreen();
    } else if ((ev.key === 'p' || ev.key === 'P' || (ev.key === ' ' && !onHandle && /** @type {HTMLElement} */ (ev.target) === document.body))) {
      ev.preventDefault();
      if (ramp) stopRamp();
      else startRamp();
    } else if (ev.key === 'Escape' && ramp) {
      stopRamp();
    } else if (ev.key === 'Escape' && presenting() && !document.fullscreenElement) {
      setPresenting(false);
      renderFullscreenButton(false);
    }
  });
}
