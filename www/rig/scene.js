// @ts-check
// The rig's geometry: the scene (bodies, flexures, actuators, labels) from a statics result.
import { rt } from './state.js';

// ------------------------------------------------------------------ geometry

export const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
/** Point at (u, v) in the frame [x, y, θ]. */
export function at(frame, u, v) {
  const c = Math.cos(frame[2]);
  const s = Math.sin(frame[2]);
  return [frame[0] + u * c - v * s, frame[1] + u * s + v * c];
}
/** Rectangle u ∈ [u0, u1], v ∈ [v0, v1] in `frame`, as 4 world points. */
export function rect(frame, u0, u1, v0, v1) {
  return [at(frame, u0, v0), at(frame, u1, v0), at(frame, u1, v1), at(frame, u0, v1)];
}

/**
 * The scene for a statics result, as primitives in world coordinates (m). Widths given as
 * `w` are in metres with a floor in px (`minPx`) so thin parts stay visible at any zoom.
 */
export function buildScene(r) {
  const p = rt.P;
  const base0 = [0, 0, 0];
  const base1 = r.frames[1]; // flexure 2 base (on body 1)
  const body1 = r.frames[0]; // flexure 1 tip = start of body 1
  const body2 = r.frames[2]; // flexure 2 tip = start of body 2
  const L1 = p.clamp[0] + p.body_length[0];
  const L2 = p.clamp[1] + p.body_length[1];
  const hc = 0.013; // clamp half height
  const hb = 0.0095; // profile half height
  const hh = 0.009; // actuator housing half height
  const housing = 0.11; // housing length (schematic)
  const items = [];
  const poly = (pts, cls, extra = {}) => items.push({ t: 'poly', pts, cls, ...extra });
  const line = (a, b, cls, w, minPx, extra = {}) => items.push({ t: 'line', a, b, cls, w, minPx, ...extra });
  const circle = (c, r0, cls, minPx, extra = {}) => items.push({ t: 'circle', c, r: r0, cls, minPx, ...extra });

  // Ground: a post holding flexure 1's clamp, and a base under actuator 1.
  const post = rect(base0, -p.clamp[0] - 0.014, -p.clamp[0], -0.045, 0.032);
  poly(post, 'clamp');
  items.push({ t: 'hatch', a: at(base0, -p.clamp[0] - 0.014, -0.045), b: at(base0, -p.clamp[0] - 0.014, 0.032), side: -1, cls: 'ground' });
  poly(rect(base0, -p.clamp[0], 0, -hc, hc), 'clamp');
  const h1a = p.rod_offset[0] - housing;
  const h1b = p.rod_offset[0];
  items.push({ t: 'hatch', a: at(base0, h1a - 0.01, -p.lv[0] - hh - 0.004), b: at(base0, h1b + 0.01, -p.lv[0] - hh - 0.004), side: 1, cls: 'ground' });
  poly(rect(base0, h1a, h1b, -p.lv[0] - hh, -p.lv[0] + hh), 'housing');

  // Actuator 2's housing rides on body 1, hung from its profile by two struts.
  const h2a = p.rod_offset[1] - housing;
  const h2b = p.rod_offset[1];
  for (const u of [h2a + 0.015, h2b - 0.015]) line(at(base1, u, -p.lv[1] + hh), at(base1, u, -hb), 'bracket', 0.006, 2, { moving: true });

  // Body 1: clamp, profile, clamp for flexure 2, and the bracket down to its link pin P1.
  poly(rect(body1, p.clamp[0], L1 - p.clamp[1], -hb, hb), 'body', { moving: true, label: 'body 1' });
  poly(rect(body1, 0, p.clamp[0], -hc, hc), 'clamp', { moving: true });
  poly(rect(body1, L1 - p.clamp[1], L1, -hc, hc), 'clamp', { moving: true });
  const P1 = r.linkage[2];
  line(at(body1, p.clamp[0] - p.l2[0], -hc), P1, 'bracket', 0.007, 2.5, { moving: true });
  poly(rect(base1, h2a, h2b, -p.lv[1] - hh, -p.lv[1] + hh), 'housing', { moving: true });

  // Body 2.
  poly(rect(body2, p.clamp[1], L2, -hb, hb), 'body', { moving: true, label: 'body 2' });
  poly(rect(body2, 0, p.clamp[1], -hc, hc), 'clamp', { moving: true });
  const P2 = r.linkage[3];
  line(at(body2, p.clamp[1] - p.l2[1], -hc), P2, 'bracket', 0.007, 2.5, { moving: true });

  // Flexures (centre lines from the solver) and their undeformed reference lines.
  items.push({ t: 'path', pts: [at(base0, 0, 0), at(base0, p.flexure_length, 0)], cls: 'undeformed', minPx: 1, inset: true });
  items.push({ t: 'path', pts: [at(base1, 0, 0), at(base1, p.flexure_length, 0)], cls: 'undeformed', minPx: 1, inset: true, moving: true });
  for (const s of r.shapes) {
    items.push({ t: 'path', pts: s.x.map((x, i) => [x, s.y[i]]), cls: 'flexure', w: 0.0012, minPx: 2.5, moving: true });
  }

  // Actuators: rods (to R) and links (R → P), with pins.
  const R1 = r.linkage[0];
  const R2 = r.linkage[1];
  line(at(base0, p.rod_offset[0], -p.lv[0]), R1, 'rod', 0.005, 3);
  line(at(base1, p.rod_offset[1], -p.lv[1]), R2, 'rod', 0.005, 3, { moving: true });
  line(R1, P1, 'link', 0.005, 2.5, { moving: true });
  line(R2, P2, 'link', 0.005, 2.5, { moving: true });
  for (const q of [R1, P1, R2, P2]) circle(q, 0.004, 'pin', 2.8, { moving: true });

  // Centres of mass.
  for (const [k, f] of [[0, body1], [1, body2]]) {
    items.push({ t: 'com', c: at(f, p.com_along[k], -p.com_below[k]), r: 0.009, minPx: 5, moving: true });
  }

  // End point.
  items.push({ t: 'end', c: [r.end[0], r.end[1]], moving: true });

  // Labels: `view` 'main' or 'inset'.
  const label = (q, text, cls, anchor, dx, dy, view, moving = true) => items.push({ t: 'text', at: q, text, cls, anchor, dx, dy, view, moving });
  label(at(base0, h1a, -p.lv[0] - hh - 0.012), 'actuator 1', 'label small', 'start', 0, 12, 'main', false);
  label(at(base1, h2a, -p.lv[1] - hh - 0.012), 'actuator 2', 'label small', 'start', 0, 12, 'main');
  label(at(body1, L1 * 0.5, hb + 0.03), 'body 1', 'label small', 'middle', 0, 4, 'main');
  label(at(body2, L2 * 0.55, hb + 0.03), 'body 2', 'label small', 'middle', 0, 4, 'main');
  label(r.end, 'end', 'label', 'end', -4, -10, 'main');
  label(R1, 'R₁', 'label small', 'middle', 0, -9, 'inset');
  label(P1, 'P₁', 'label small', 'start', 8, 4, 'inset');
  label(R2, 'R₂', 'label small', 'middle', 0, -9, 'inset');
  label(P2, 'P₂', 'label small', 'start', 8, 4, 'inset');
  return items;
}

/** World bounding box of the scene (plus overlay), m. */
export function sceneBox(items, overlay) {
  let x0 = Infinity; let x1 = -Infinity; let y0 = Infinity; let y1 = -Infinity;
  const take = (q) => {
    if (q[0] < x0) x0 = q[0];
    if (q[0] > x1) x1 = q[0];
    if (q[1] < y0) y0 = q[1];
    if (q[1] > y1) y1 = q[1];
  };
  for (const it of items) {
    if (it.pts) it.pts.forEach(take);
    if (it.a) { take(it.a); take(it.b); }
    if (it.c) take(it.c);
  }
  if (overlay) overlay.demand.forEach(take);
  return { x0, x1, y0, y1 };
}

