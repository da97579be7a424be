// @ts-check
// The handles on the drawing: pointer drags (load pads, routing points, probes), keyboard and
// wheel.
import { $ } from '../dom.js';
import { clampToWorld } from '../draw.js';
import { schedule } from './frame.js';
import { announce, interactionEnded, requestSolve, selectPad, syncLoadInputs } from './inputs.js';
import { selectedLoadValues, setSelectedLoad } from './pads.js';
import { renderPanel } from './panel.js';
import { mech, rt, state, ui } from './state.js';
import * as M from '../mechanism.js';

// ---------------------------------------------------------------- handles on the drawing

/** @param {any} ev a DOM event @returns {HTMLElement | null} the handle it is on */
export function handleOf(ev) {
  const h = ev.target.closest?.('.handle');
  return h && $('view').contains(h) ? h : null;
}

/** Are the pads of the picture those of the requested mechanism (same points, same order)? */
export function samePads() {
  const a = M.padList(state.shownMech), b = M.padList(mech());
  return a.length === b.length && a.every((p, i) => M.samePoint(p.point, b[i].point));
}

/** @param {number} i a pad index @returns {{ x: number, y: number }} */
export function padHead(i) {
  const mm = state.shownMech;
  const ex = state.models.exact?.nd;
  const pad = M.padList(mm)[i];
  const a = M.pointWorld(mm, ex.segments, pad.point);
  const F = pad.load != null ? mm.loads[pad.load].force : [0, 0];
  return { x: a[0] + ui().forceScale * F[0], y: a[1] + ui().forceScale * F[1] };
}

/**
 * The point list and index behind a route/probe handle, in the requested mechanism.
 * @param {string} kind 'route' | 'probe' @param {number} i
 */
export function editablePoint(kind, i) {
  return kind === 'route' ? mech().tendon?.route[i] : mech().probes[i];
}

/**
 * Move a route point / probe to local coordinates `at` (a probe's load moves with it).
 * @param {string} kind 'route' | 'probe' @param {number} i @param {number[]} at
 */
export function movePoint(kind, i, at) {
  const p = editablePoint(kind, i);
  if (!p) return;
  const before = { segment: p.segment, at: [...p.at] };
  p.at = [M.round4(at[0]), M.round4(at[1])];
  if (kind === 'probe') for (const l of mech().loads) if (M.samePoint(l, before)) l.at = [...p.at];
  requestSolve();
}

/** Is the "lock the load's direction" toggle on? */
export const axisLockOn = () => !!(/** @type {HTMLInputElement | null} */ (document.getElementById('axis-lock'))?.checked);

/**
 * The direction a locked drag keeps: the pad's load's (a unit vector); with no load yet, the
 * axis (±x or ±y) nearest the pointer's way from the handle; null until the pointer has moved.
 * @param {number} i a pad index @param {{ x: number, y: number }} target @returns {number[] | null}
 */
export function lockDirection(i, target) {
  const mm = state.shownMech;
  const pad = M.padList(mm)[i];
  const F = pad?.load != null ? mm.loads[pad.load].force : [0, 0];
  const n = Math.hypot(F[0], F[1]);
  if (n > 0) return [F[0] / n, F[1] / n];
  const h = padHead(i);
  const dx = target.x - h.x, dy = target.y - h.y;
  if (Math.hypot(dx, dy) < 1e-3 * (ui().world.x1 - ui().world.x0)) return null;
  return Math.abs(dx) >= Math.abs(dy) ? [Math.sign(dx), 0] : [0, Math.sign(dy)];
}

export function wireHandles() {
  const svg = $('view');
  svg.addEventListener('pointerdown', (ev) => {
    const h = handleOf(ev);
    if (!h || (ev.pointerType === 'mouse' && ev.button !== 0)) return;
    const p = rt.view.clientToWorld(ev.clientX, ev.clientY);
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
    const p = rt.view.clientToWorld(ev.clientX, ev.clientY, { cached: true });
    if (!p) return;
    const target = clampToWorld(ui().world, { x: p.x + d.offset.x, y: p.y + d.offset.y });
    if (d.kind === 'pad') {
      // the axis lock (Shift held, or the toggle): the load keeps its direction
      if (ev.shiftKey || axisLockOn()) d.lockDir ??= lockDirection(d.index, target);
      else d.lockDir = null;
      // coalesce: only remember where the pointer is; the frame loop solves once per frame
      if (!state.track) state.track = { pad: d.index, target, framesLeft: 60, fails: 0 };
      state.track.target = target;
      state.track.lockDir = d.lockDir ?? null;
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
    // Home (back to rest) is solved cold; an arrow-key nudge follows from the picture (warm)
    if (ev.key === 'Home') state.cold = true;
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

