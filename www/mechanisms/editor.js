// @ts-check
// mechanisms.html: the scenario editor's pure part (no DOM). The editable form of a preset is
// the solver's mechanism (bodies, flexures) plus what the page drags: the stage body, the
// handle on it and the axis a displacement drive prescribes, and the components always held
// (hold: {angle}). parseEditable() checks the structure and names the field of the first
// problem (Error.field, message "field: reason", like the solver's errors); numeric ranges the
// solver checks itself (a trial solve), and its Error.field is shown the same way.
// customPreset() derives the rest of a preset (plates, ground blocks, view, drag limit).
import { worldPoint } from './presets.js';

/** @typedef {import('./presets.js').Preset} Preset */

export class FieldError extends Error {
  constructor(/** @type {string} */ field, /** @type {string} */ reason) {
    super(`${field}: ${reason}`);
    this.field = field;
  }
}

const MAX = 16; // bodies, flexures
const isObj = (/** @type {any} */ v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const num = (/** @type {any} */ v, /** @type {string} */ f, dflt = undefined) => {
  if (v === undefined && dflt !== undefined) return dflt;
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new FieldError(f, `must be a finite number, got ${JSON.stringify(v) ?? 'nothing'}`);
  return v;
};
const pair = (/** @type {any} */ v, /** @type {string} */ f, /** @type {[number, number]} */ dflt) => {
  if (v === undefined) return /** @type {[number, number]} */ ([...dflt]);
  if (!Array.isArray(v) || v.length !== 2) throw new FieldError(f, `must be a pair [u, v], got ${JSON.stringify(v)}`);
  return /** @type {[number, number]} */ ([num(v[0], `${f}[0]`), num(v[1], `${f}[1]`)]);
};
const index = (/** @type {any} */ v, /** @type {string} */ f, /** @type {number} */ lo, /** @type {number} */ hi) => {
  if (!Number.isInteger(v) || v < lo || v > hi) throw new FieldError(f, `must be a whole number from ${lo} to ${hi}, got ${JSON.stringify(v) ?? 'nothing'}`);
  return v;
};

/** A preset -> the editable object. */
export function toEditable(/** @type {Preset} */ p) {
  return {
    bodies: p.bodies.map((b) => ({ pose: { ...b.pose } })),
    flexures: p.flexures.map((f) => ({ length: f.length, ei: f.ei, base: { body: f.base.body, at: [...f.base.at], angle: f.base.angle }, ...(f.tip ? { tip: { body: f.tip.body } } : {}) })),
    stage: p.stage,
    handle: [...p.handle],
    axis: p.axis ? 'y' : 'x',
    ...(Object.keys(p.hold).length ? { hold: { ...p.hold } } : {}),
  };
}

/**
 * JSON text -> the checked editable object. Throws FieldError (field "json" for a syntax error).
 * @returns {{bodies: {pose: {x: number, y: number, angle: number}}[], flexures: any[], stage: number, handle: [number, number], axis: 'x' | 'y', hold: {angle?: number}}}
 */
export function parseEditable(/** @type {string} */ text) {
  let o;
  try {
    o = JSON.parse(text);
  } catch (e) {
    throw new FieldError('json', `not valid JSON (${e?.message ?? e})`);
  }
  if (!isObj(o)) throw new FieldError('json', 'must be a JSON object {"bodies", "flexures", "stage", "handle", "axis"}');
  for (const k of Object.keys(o)) if (!['bodies', 'flexures', 'stage', 'handle', 'axis', 'hold'].includes(k)) throw new FieldError(k, 'unknown field (bodies, flexures, stage, handle, axis, hold)');
  if (!Array.isArray(o.bodies) || o.bodies.length < 1 || o.bodies.length > MAX) throw new FieldError('bodies', `must be an array of 1 to ${MAX} bodies {"pose": {"x", "y", "angle"}}`);
  const bodies = o.bodies.map((/** @type {any} */ b, /** @type {number} */ i) => {
    if (!isObj(b) || !isObj(b.pose)) throw new FieldError(`bodies[${i}].pose`, 'must be an object {"x", "y", "angle"}');
    return { pose: { x: num(b.pose.x, `bodies[${i}].pose.x`), y: num(b.pose.y, `bodies[${i}].pose.y`), angle: num(b.pose.angle, `bodies[${i}].pose.angle`, 0) } };
  });
  const nb = bodies.length;
  if (!Array.isArray(o.flexures) || o.flexures.length < 1 || o.flexures.length > MAX) throw new FieldError('flexures', `must be an array of 1 to ${MAX} flexures`);
  const flexures = o.flexures.map((/** @type {any} */ f, /** @type {number} */ i) => {
    const p = `flexures[${i}]`;
    if (!isObj(f)) throw new FieldError(p, 'must be an object {"length", "ei", "base", "tip"}');
    if (!isObj(f.base)) throw new FieldError(`${p}.base`, 'must be an object {"body", "at", "angle"}');
    const out = {
      length: num(f.length, `${p}.length`), ei: num(f.ei, `${p}.ei`),
      base: { body: index(f.base.body, `${p}.base.body`, -1, nb - 1), at: pair(f.base.at, `${p}.base.at`, [0, 0]), angle: num(f.base.angle, `${p}.base.angle`, 0) },
    };
    if (f.tip !== undefined) {
      if (!isObj(f.tip)) throw new FieldError(`${p}.tip`, 'must be an object {"body"} (or left out: a free end)');
      return { ...out, tip: { body: index(f.tip.body, `${p}.tip.body`, -1, nb - 1) } };
    }
    return out;
  });
  const stage = index(o.stage ?? 0, 'stage', 0, nb - 1);
  const handle = pair(o.handle, 'handle', [0, 0]);
  // a drawing that fits: every point within 20 flexure lengths of the origin (the solver
  // itself takes any size)
  const size = Math.max(...flexures.map((/** @type {any} */ f) => Math.abs(f.length)));
  const far = (/** @type {number[]} */ v, /** @type {string} */ f) => {
    if (size > 0 && Math.hypot(v[0], v[1]) > 20 * size) throw new FieldError(f, `lies more than 20 flexure lengths (${20 * size}) from the origin: the drawing cannot show it`);
  };
  bodies.forEach((/** @type {any} */ b, /** @type {number} */ i) => far([b.pose.x, b.pose.y], `bodies[${i}].pose`));
  flexures.forEach((/** @type {any} */ f, /** @type {number} */ i) => far(f.base.at, `flexures[${i}].base.at`));
  far(handle, 'handle');
  const axis = o.axis ?? 'y';
  if (axis !== 'x' && axis !== 'y') throw new FieldError('axis', `must be "x" or "y", got ${JSON.stringify(axis)}`);
  let hold = {};
  if (o.hold !== undefined) {
    if (!isObj(o.hold) || Object.keys(o.hold).some((k) => k !== 'angle')) throw new FieldError('hold', 'must be {} or {"angle": value}');
    hold = o.hold.angle === undefined ? {} : { angle: num(o.hold.angle, 'hold.angle') };
  }
  return { bodies, flexures, stage, handle, axis, hold };
}

/**
 * The editable object -> a preset (id "custom"): each body a plate around its welds and its
 * origin, ground blocks at the grounded flexure ends, the view around everything, the drag
 * limit and the force gain (≈ the stage's stiffness at the handle, `stiffness`, so that in
 * force mode the stage roughly follows the pointer) from the size of the mechanism.
 * @returns {Preset}
 */
export function customPreset(/** @type {ReturnType<typeof parseEditable>} */ e, stiffness = 1) {
  const poseOf = (/** @type {number} */ b) => (b < 0 ? { x: 0, y: 0, angle: 0 } : e.bodies[b].pose);
  const ends = e.flexures.map((f) => {
    const bp = poseOf(f.base.body);
    const a = worldPoint(bp, f.base.at);
    const ang = bp.angle + f.base.angle;
    return { a, b: /** @type {[number, number]} */ ([a[0] + f.length * Math.cos(ang), a[1] + f.length * Math.sin(ang)]) };
  });
  const size = Math.max(...e.flexures.map((f) => f.length));
  const pad = 0.06 * size;
  // a body's plate: its origin and its flexure ends in its own frame, padded
  const outline = e.bodies.map((b, i) => {
    const pts = [[0, 0]];
    const local = (/** @type {number[]} */ w) => {
      const c = Math.cos(b.pose.angle), s = Math.sin(b.pose.angle), dx = w[0] - b.pose.x, dy = w[1] - b.pose.y;
      return [c * dx + s * dy, -s * dx + c * dy];
    };
    e.flexures.forEach((f, k) => {
      if (f.base.body === i) pts.push(local(ends[k].a));
      if (f.tip?.body === i) pts.push(local(ends[k].b));
    });
    if (i === e.stage) pts.push(e.handle);
    const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
    return { x0: Math.min(...xs) - pad, y0: Math.min(...ys) - pad, x1: Math.max(...xs) + pad, y1: Math.max(...ys) + pad };
  });
  const ground = [];
  e.flexures.forEach((f, k) => {
    for (const [end, body] of [[ends[k].a, f.base.body], [ends[k].b, f.tip ? f.tip.body : 0]]) {
      if (body === -1) ground.push({ x0: end[0] - pad, y0: end[1] - pad, x1: end[0] + pad, y1: end[1] + pad });
    }
  });
  const all = ends.flatMap((s) => [s.a, s.b]).concat(e.bodies.map((b) => [b.pose.x, b.pose.y]));
  const drag = 0.35 * size;
  const xs = all.map((p) => p[0]), ys = all.map((p) => p[1]);
  const m = drag + 2 * pad;
  return {
    id: 'custom', label: 'Edited', note: 'The scenario from the editor below.',
    bodies: e.bodies, outline, flexures: e.flexures, ground, stage: e.stage, handle: e.handle,
    gain: Number.isFinite(stiffness) && stiffness > 0 ? stiffness : 1, hold: e.hold, axis: e.axis === 'y' ? 1 : 0, parasitic: 'guide',
    view: { x0: Math.min(...xs) - m, y0: Math.min(...ys) - m, x1: Math.max(...xs) + m, y1: Math.max(...ys) + m },
    drag, start: [0, 0],
  };
}
