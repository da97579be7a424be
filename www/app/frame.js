// @ts-check
// The frame loop: at most one solve round per animation frame, the drag tracking step, the
// drawing.
import { padLoad } from './pads.js';
import { rampStep } from './present.js';
import { flushDeferred } from './panel.js';
import { renderIfChanged } from './picture.js';
import { startSolve } from './solve.js';
import { interacting, mech, rt, state, stats, ui } from './state.js';
import * as M from '../mechanism.js';
import { TRACK_TOL, trackForce } from '../track.js';

// ---------------------------------------------------------------- frame loop

export function schedule() {
  if (!rt.rafId) rt.rafId = requestAnimationFrame(frame);
}

export function frame() {
  rt.rafId = 0;
  stats.frames++;
  if (!state.ready) return;
  if (!state.inFlight && rt.solver) {
    if (state.track) trackStep();
    rampStep();
    if (state.dirty) {
      state.dirty = false;
      startSolve();
    }
  }
  const t0 = performance.now();
  renderIfChanged();
  const rec = rt.undrawn;
  rt.undrawn = null;
  if (rec) rec.drawMs = performance.now() - t0;
  if (stats.firstShapeMs == null && state.models.exact?.nd && state.shownMech) {
    stats.firstShapeMs = performance.now();
    performance.mark?.('flexlab:first-shape');
  }
  if (state.followUp && !state.inFlight) {
    state.followUp = false;
    state.dirty = true;
  }
  if (!interacting()) flushDeferred();
  if (!state.inFlight && (state.dirty || state.track)) schedule();
}

/**
 * World position of a point in the picture (exact model), or of the undeformed chain.
 * @param {any} mm a mechanism (mechanism.js) @returns {any[]}
 */
export function pictureSegments(mm) {
  return state.models.exact?.nd?.segments ?? M.undeformedPoses(mm);
}

/**
 * One tracking step with the load's direction locked to the unit vector `d`: F = f d, the
 * arrow head's component along d brought to the pointer's (the pointer's offset across d is
 * ignored): a Newton step on f, (dᵀ C d + s) Δf = d · (target − h(F)), damped as trackForce's.
 * Returns null when there, else the next force (exactly along d).
 * @param {import('../track.js').TrackInput} p @param {number[]} d
 * @returns {number[] | null}
 */
export function trackAlong({ force, anchor, target, scale: s, compliance: C, stable, fails, width }, d) {
  const f = force[0] * d[0] + force[1] * d[1];
  const r = d[0] * (target.x - anchor[0] - s * f * d[0]) + d[1] * (target.y - anchor[1] - s * f * d[1]);
  if (Math.abs(r) < TRACK_TOL * width) return null;
  const cdd = C && stable !== false && C.flat().every(Number.isFinite)
    ? C[0][0] * d[0] * d[0] + (C[0][1] + C[1][0]) * d[0] * d[1] + C[1][1] * d[1] * d[1]
    : NaN;
  let df = cdd + s > 0 ? r / (cdd + s) : (0.5 * r) / s;
  df *= 0.5 ** fails;
  const maxStep = (0.16 * width) / s;
  if (Math.abs(df) > maxStep) df = Math.sign(df) * maxStep;
  return [(f + df) * d[0], (f + df) * d[1]];
}

/**
 * While dragging a pad handle: move its load so that the arrow head (exact point + s·F)
 * follows the pointer: one step of trackForce (track.js, shared with <flexlab-view>) per frame,
 * a Newton step on head(F) = target with the exact model's compliance at that point.
 */
export function trackStep() {
  const tr = state.track;
  const ex = state.models.exact?.nd;
  const mm = state.shownMech;
  const pads = mm ? M.padList(mm) : [];
  const pad = pads[tr.pad];
  if (!ex || !pad || tr.fails > 8) {
    state.track = null;
    return;
  }
  const s = ui().forceScale;
  const W = ui().world.x1 - ui().world.x0;
  const F = pad.load != null ? mm.loads[pad.load].force : [0, 0];
  const a = M.pointWorld(mm, ex.segments, pad.point);
  const probe = pad.probe != null ? ex.probes[pad.probe] : ex.extraProbes?.[pads.slice(0, tr.pad).filter((p) => p.probe == null).length];
  const input = { force: F, anchor: a, target: tr.target, scale: s, compliance: probe?.compliance, stable: ex.stable, fails: tr.fails, width: W };
  const next = tr.lockDir ? trackAlong(input, tr.lockDir) : trackForce(input);
  if (!next) {
    if (!state.drag && --tr.framesLeft <= 0) state.track = null;
    return;
  }
  const l = padLoad(mech(), tr.pad, true);
  // (rounded to a meaningful resolution: 1/200 of a key press at most, so that the fields
  // and the link do not show nine digits; the arrow head moves < 1e-5 of the window for it)
  const dec = Math.max(0, Math.ceil(-Math.log10(ui().forceStep / 200)));
  const r = (v) => Number(v.toFixed(Math.min(dec, 12)));
  l.force = [r(next[0]), r(next[1])];
  state.dirty = true;
  state.inputsStale = true; // the load fields follow with the panel (throttled while dragging)
  if (!state.drag) tr.framesLeft--;
  if (tr.framesLeft <= 0) state.track = null;
}

