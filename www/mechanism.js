// @ts-check
// The mechanism: a planar serial chain from a clamped base — the scenario of the wasm
// `solve()` without `model` and `options` — kept non-dimensionally (lengths in L, forces in
// EI/L², moments in EI/L, stiffness in EI of the reference flexure). Pure functions, no DOM,
// no mechanics: geometry of the undeformed chain and of points in segment frames only.
//
// mech = {
//   base: { x, y, angle },
//   segments: [ { flexure: { length, ei } } | { rigid: { length, angle } } ],
//   loads:  [ { segment, at: [u, v], force: [fx, fy], moment } ],
//   probes: [ { segment, at: [u, v] } ],
//   tendon: { tension, route: [ { segment, at } ] } | null,
// }
// A point {segment, at: [u, v]} is fixed in the frame at the END of that segment (u along its
// end tangent, v to its left); segment −1 is the base (world frame).

export const BASE = -1;

// structuredClone keeps non-finite numbers (a typed 1e999 must reach the solver, which rejects it)
export const clone = (m) => structuredClone(m);

export const isFlexure = (s) => !!s.flexure;
export const segLength = (s) => (s.flexure ? s.flexure.length : s.rigid.length);

/** The single flexure of length L = 1 with a tip load and a tip probe. */
export function singleFlexure({ fx = 0, fy = 0, m = 0 } = {}) {
  return {
    base: { x: 0, y: 0, angle: 0 },
    segments: [{ flexure: { length: 1, ei: 1 } }],
    loads: [{ segment: 0, at: [0, 0], force: [fx, fy], moment: m }],
    probes: [{ segment: 0, at: [0, 0] }],
    tendon: null,
  };
}

/** Is this mechanism the one-flexure chain the single-flexure presets use (any load)? */
export function isUnitFlexure(mech) {
  const s = mech.segments;
  return (
    s.length === 1 && s[0].flexure && s[0].flexure.length === 1 && s[0].flexure.ei === 1 &&
    !mech.tendon && mech.base.x === 0 && mech.base.y === 0 && mech.base.angle === 0 &&
    mech.probes.length === 1 && samePoint(mech.probes[0], { segment: 0, at: [0, 0] }) &&
    mech.loads.length === 1 && samePoint(mech.loads[0], { segment: 0, at: [0, 0] })
  );
}

export const samePoint = (a, b) =>
  a.segment === b.segment && Math.abs(a.at[0] - b.at[0]) < 1e-12 && Math.abs(a.at[1] - b.at[1]) < 1e-12;

/** What the warm start depends on: the kinds of the segments (the model is added by the caller). */
export const structureKey = (mech) => mech.segments.map((s) => (s.flexure ? 'f' : 'r')).join('');

/**
 * A tendon route for a chain: from the base just behind the clamp, through both ends of every
 * rigid link (at height v), anchored near the start of the last rigid link.
 */
export function defaultRoute(segments, v = 0.3) {
  const route = [{ segment: BASE, at: [-0.2, v] }];
  const rigid = segments.map((s, i) => (s.rigid ? i : -1)).filter((i) => i >= 0);
  rigid.forEach((i, k) => {
    const L = segments[i].rigid.length;
    route.push({ segment: i, at: [round4(-L + Math.min(0.1, L / 2)), v] });
    if (k < rigid.length - 1) route.push({ segment: i, at: [round4(-Math.min(0.1, L / 2)), v] });
  });
  if (route.length < 2) route.push({ segment: segments.length - 1, at: [0, v] });
  return route;
}

export const round4 = (v) => Math.round(v * 1e4) / 1e4;

// ---------------------------------------------------------------- geometry

/** Pose {x, y, angle} + local (u, v) -> world [x, y]. */
export function framePoint(f, at) {
  const c = Math.cos(f.angle), s = Math.sin(f.angle);
  return [f.x + c * at[0] - s * at[1], f.y + s * at[0] + c * at[1]];
}

/** World [x, y] -> local (u, v) in pose f. */
export function toLocal(f, p) {
  const c = Math.cos(f.angle), s = Math.sin(f.angle);
  const dx = p[0] - f.x, dy = p[1] - f.y;
  return [c * dx + s * dy, -s * dx + c * dy];
}

/** Start and end poses of every segment of the undeformed (straight) chain. */
export function undeformedPoses(mech) {
  let p = { ...mech.base };
  return mech.segments.map((s) => {
    const a = p.angle + (s.rigid ? s.rigid.angle ?? 0 : 0);
    const L = segLength(s);
    const start = p;
    const end = { x: p.x + L * Math.cos(a), y: p.y + L * Math.sin(a), angle: a };
    p = end;
    return { start, end };
  });
}

/** The frame of a point's segment: base for −1, else that segment's end pose. */
export function frameOf(mech, segments, seg) {
  if (seg < 0) return mech.base;
  return segments[seg]?.end ?? null;
}

/** World position of a point given the segments' poses ([{end}], e.g. a result's segments). */
export function pointWorld(mech, segments, point) {
  const f = frameOf(mech, segments, point.segment);
  return f ? framePoint(f, point.at) : null;
}

/**
 * The draggable pads: every probe (with the load at the same point, if any), then every load
 * that is not at a probe. Order is stable when a load is created at a probe.
 * -> [{ probe: j | null, load: i | null, point: {segment, at} }]
 */
export function padList(mech) {
  const used = new Set();
  const pads = mech.probes.map((p, j) => {
    const i = mech.loads.findIndex((l, k) => !used.has(k) && samePoint(l, p));
    if (i >= 0) used.add(i);
    return { probe: j, load: i >= 0 ? i : null, point: p };
  });
  mech.loads.forEach((l, i) => {
    if (!used.has(i)) pads.push({ probe: null, load: i, point: l });
  });
  return pads;
}

/**
 * Remove segment i. Loads, probes and routing points on it are removed, those on later
 * segments renumbered; a tendon left with fewer than two points is removed.
 * -> { mech, removed: { loads, probes, route, tendon } }
 */
export function removeSegment(mech0, i) {
  const mech = clone(mech0);
  const removed = { loads: 0, probes: 0, route: 0, tendon: false };
  mech.segments.splice(i, 1);
  const keep = (list, key) =>
    list.filter((p) => {
      if (p.segment === i) {
        removed[key]++;
        return false;
      }
      if (p.segment > i) p.segment--;
      return true;
    });
  mech.loads = keep(mech.loads, 'loads');
  mech.probes = keep(mech.probes, 'probes');
  if (mech.tendon) {
    mech.tendon.route = keep(mech.tendon.route, 'route');
    if (mech.tendon.route.length < 2) {
      mech.tendon = null;
      removed.tendon = true;
    }
  }
  return { mech, removed };
}

// ---------------------------------------------------------------- validation (structure only)

const isNum = (v) => typeof v === 'number' && !Number.isNaN(v);
const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);

class MechError extends Error {}

function num(v, path, dflt) {
  if (v === undefined && dflt !== undefined) return dflt;
  if (!isNum(v)) throw new MechError(`${path}: must be a number, got ${JSON.stringify(v) ?? 'nothing'}`);
  return v;
}

function pair(v, path, dflt) {
  if (v === undefined && dflt !== undefined) return [...dflt];
  if (!Array.isArray(v) || v.length !== 2) throw new MechError(`${path}: must be a pair [a, b], got ${JSON.stringify(v) ?? 'nothing'}`);
  return [num(v[0], `${path}[0]`), num(v[1], `${path}[1]`)];
}

function point(v, path, nseg) {
  if (!isObj(v)) throw new MechError(`${path}: must be an object {"segment": i, "at": [u, v]}`);
  const seg = num(v.segment, `${path}.segment`);
  if (!Number.isInteger(seg) || seg < -1 || seg >= nseg) {
    throw new MechError(`${path}.segment: segment index ${seg} is out of range (−1 for the base, 0..${nseg - 1} for segments)`);
  }
  return { segment: seg, at: pair(v.at, `${path}.at`, [0, 0]) };
}

function list(v, path) {
  if (v === undefined || v === null) return [];
  if (!Array.isArray(v)) throw new MechError(`${path}: must be an array`);
  return v;
}

const KNOWN = new Set(['base', 'segments', 'loads', 'probes', 'tendon']);

/**
 * A parsed scenario object -> { mech, notes } in the canonical form above, or throws an
 * Error("path: reason") for anything the page cannot hold (wrong types, bad indices).
 * Numeric ranges (length > 0, tension ≥ 0, …) are left to the solver, which names the field.
 */
export function normaliseMech(obj) {
  if (!isObj(obj)) throw new MechError('scenario: must be a JSON object { "segments": [...], ... }');
  const notes = [];
  for (const k of Object.keys(obj)) {
    if (k === 'model' || k === 'options') notes.push(`"${k}" ignored (the page solves every model)`);
    else if (!KNOWN.has(k)) notes.push(`unknown field "${k}" ignored`);
  }
  const b = obj.base === undefined ? {} : obj.base;
  if (!isObj(b)) throw new MechError('base: must be an object {"x", "y", "angle"}');
  const base = { x: num(b.x, 'base.x', 0), y: num(b.y, 'base.y', 0), angle: num(b.angle, 'base.angle', 0) };
  if (!Array.isArray(obj.segments)) throw new MechError('segments: must be an array of {"flexure": {...}} or {"rigid": {...}}');
  if (obj.segments.length === 0) throw new MechError('segments: must contain at least one segment');
  const segments = obj.segments.map((s, i) => {
    const p = `segments[${i}]`;
    if (!isObj(s)) throw new MechError(`${p}: must be {"flexure": {"length", "ei"}} or {"rigid": {"length", "angle"}}`);
    const kinds = Object.keys(s);
    if (kinds.length !== 1 || !['flexure', 'rigid'].includes(kinds[0])) {
      throw new MechError(`${p}: must have exactly one key, "flexure" or "rigid", got ${JSON.stringify(kinds)}`);
    }
    const body = s[kinds[0]];
    if (!isObj(body)) throw new MechError(`${p}.${kinds[0]}: must be an object`);
    if (s.flexure) return { flexure: { length: num(body.length, `${p}.flexure.length`), ei: num(body.ei, `${p}.flexure.ei`) } };
    return { rigid: { length: num(body.length, `${p}.rigid.length`), angle: num(body.angle, `${p}.rigid.angle`, 0) } };
  });
  const n = segments.length;
  const loads = list(obj.loads, 'loads').map((l, i) => {
    const p = point(l, `loads[${i}]`, n);
    return { ...p, force: pair(l.force, `loads[${i}].force`, [0, 0]), moment: num(l.moment, `loads[${i}].moment`, 0) };
  });
  const probes = list(obj.probes, 'probes').map((pr, i) => point(pr, `probes[${i}]`, n));
  let tendon = null;
  if (obj.tendon !== undefined && obj.tendon !== null) {
    if (!isObj(obj.tendon)) throw new MechError('tendon: must be an object {"tension", "route"} or null');
    tendon = {
      tension: num(obj.tendon.tension, 'tendon.tension'),
      route: list(obj.tendon.route, 'tendon.route').map((pr, i) => point(pr, `tendon.route[${i}]`, n)),
    };
  }
  return { mech: { base, segments, loads, probes, tendon }, notes };
}

/** JSON text -> { mech, notes }, or throws with a message that says where the syntax error is. */
export function parseMechJSON(text) {
  let obj;
  try {
    obj = JSON.parse(text);
  } catch (e) {
    const m = /position (\d+)/.exec(e.message);
    let where = '';
    if (m && !/line \d+/.test(e.message)) {
      const pos = Number(m[1]);
      const before = text.slice(0, pos).split('\n');
      where = ` (line ${before.length}, column ${before[before.length - 1].length + 1})`;
    }
    throw new MechError(`JSON syntax error: ${e.message}${where}`);
  }
  return normaliseMech(obj);
}

// ---------------------------------------------------------------- JSON text

const depth = (v) => (v && typeof v === 'object' ? 1 + Math.max(0, ...Object.values(v).map(depth)) : 0);

/** Pretty JSON: objects and arrays up to two levels deep (a point, a load) on one line. */
export function formatJSON(value, indent = '') {
  const flat = JSON.stringify(value);
  if (flat === undefined) return 'null';
  if (value === null || typeof value !== 'object') return flat;
  const inline = flat.replace(/,/g, ', ').replace(/":/g, '": ');
  if (depth(value) <= 2 && inline.length + indent.length <= 96) return inline;
  const inner = indent + '  ';
  if (Array.isArray(value)) {
    if (value.length === 0) return '[]';
    return `[\n${value.map((v) => inner + formatJSON(v, inner)).join(',\n')}\n${indent}]`;
  }
  const entries = Object.entries(value);
  if (entries.length === 0) return '{}';
  return `{\n${entries.map(([k, v]) => `${inner}${JSON.stringify(k)}: ${formatJSON(v, inner)}`).join(',\n')}\n${indent}}`;
}

// ---------------------------------------------------------------- view window

/** Bounding box of points [[x, y], ...] (null if none). */
export function bbox(points) {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const [x, y] of points) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
  }
  return x0 <= x1 ? { x0, x1, y0, y1 } : null;
}

/** A world window around a box, padded, with width/height = aspect. */
export function fitWindow(box, aspect, pad = 0.12) {
  const w0 = Math.max(box.x1 - box.x0, 1e-3), h0 = Math.max(box.y1 - box.y0, 1e-3);
  const m = pad * Math.max(w0, h0);
  let x0 = box.x0 - m, x1 = box.x1 + m, y0 = box.y0 - m, y1 = box.y1 + m;
  const w = x1 - x0, h = y1 - y0;
  if (w / h < aspect) {
    const dw = h * aspect - w;
    x0 -= dw / 2; x1 += dw / 2;
  } else {
    const dh = w / aspect - h;
    y0 -= dh / 2; y1 += dh / 2;
  }
  const r = (v) => Math.round(v * 1000) / 1000;
  return { x0: r(x0), x1: r(x1), y0: r(y0), y1: r(y1) };
}

export const contains = (win, box, tol = 0) =>
  box.x0 >= win.x0 - tol && box.x1 <= win.x1 + tol && box.y0 >= win.y0 - tol && box.y1 <= win.y1 + tol;

/** The largest of 1, 2, 5 × 10^k not above v. */
export function niceStep(v) {
  const e = 10 ** Math.floor(Math.log10(v));
  const f = v / e;
  return (f >= 5 ? 5 : f >= 2 ? 2 : 1) * e;
}
