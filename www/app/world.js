// @ts-check
// The world window of the drawing: fit it to the mechanism, grow it when the shape leaves it.
import { ASPECT } from '../draw.js';
import { MODELS } from '../models.js';
import { syncEllipseSlider } from './controls.js';
import { mech, rt, state, ui } from './state.js';
import * as M from '../mechanism.js';

// ---------------------------------------------------------------- the world window

export function contentBox() {
  const mm = state.shownMech ?? mech();
  const pts = [];
  for (const p of M.undeformedPoses(mm)) pts.push([p.start.x, p.start.y], [p.end.x, p.end.y]);
  for (const m of MODELS) {
    const nd = state.models[m.id]?.nd;
    if (!nd || !ui().visible[m.id] || state.models[m.id].stale) continue;
    for (const s of nd.segments) s.shape.x.forEach((x, i) => pts.push([x, s.shape.y[i]]));
  }
  const ex = state.models.exact?.nd;
  if (ex?.tendon) ex.tendon.path.x.forEach((x, i) => pts.push([x, ex.tendon.path.y[i]]));
  if (ex) for (const p of mm.probes) { const w = M.pointWorld(mm, ex.segments, p); if (w) pts.push(w); }
  return M.bbox(pts);
}

/** @param {{ x0: number, x1: number, y0: number, y1: number }} win */
export function setWorld(win) {
  ui().world = win;
  rt.view.setWorld(win);
}

/**
 * Fit the window to the mechanism; with scales, also pick arrow, key-step and ellipse scales.
 * @param {{ scales?: boolean }} [options]
 */
export function fitView({ scales = false } = {}) {
  const box = contentBox();
  if (!box) return;
  const W0 = ui().world.x1 - ui().world.x0;
  const win = M.fitWindow(box, ASPECT, 0.12);
  const W = win.x1 - win.x0;
  const ex = state.models.exact?.nd;
  const maj = Math.max(0, ...(ex?.probes ?? []).map((p) => Math.abs(p.ellipse?.major ?? 0)).filter(Number.isFinite));
  if (scales && maj > 0) {
    ui().ellipseScale = M.niceStep((0.15 * W) / maj);
    ui().forceStep = M.niceStep((0.01 * W) / maj);
    ui().forceScale = Number(((0.008 * W) / ui().forceStep).toPrecision(3));
    syncEllipseSlider();
  } else {
    // keep the arrows the same size on screen
    ui().forceScale = Number((ui().forceScale * (W / W0)).toPrecision(3));
  }
  setWorld(win);
}

/** Largest major compliance over the probes of the shown models. */
export function maxMajor() {
  let m = 0;
  for (const x of MODELS) {
    if (!ui().visible[x.id]) continue;
    for (const p of state.models[x.id]?.nd?.probes ?? []) {
      const v = Math.abs(p.ellipse?.major ?? 0);
      if (Number.isFinite(v)) m = Math.max(m, v);
    }
  }
  return m;
}

/**
 * After an interaction: grow the window (never shrink) if the shapes left it, and shrink the
 * ellipse scale if an ellipse became larger than the window (e.g. a new probe at a fingertip).
 */
export function expandView() {
  const W = ui().world.x1 - ui().world.x0;
  const maj = maxMajor();
  if (maj * ui().ellipseScale > 0.6 * W) {
    ui().ellipseScale = M.niceStep((0.15 * W) / maj);
    syncEllipseSlider();
    state.editNote = [state.editNote, 'ellipse size reduced to fit the view'].filter(Boolean).join('; ');
  }
  const box = contentBox();
  const w = ui().world;
  const tol = 1e-3 * (w.x1 - w.x0);
  if (!box || M.contains(w, box, tol)) return;
  const u = { x0: Math.min(w.x0, box.x0), x1: Math.max(w.x1, box.x1), y0: Math.min(w.y0, box.y0), y1: Math.max(w.y1, box.y1) };
  setWorld(M.fitWindow(u, ASPECT, 0.04));
}

