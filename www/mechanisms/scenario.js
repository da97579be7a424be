// @ts-check
// mechanisms.html: from the page's state to the solver's mechanism scenario, and from a
// result to the readouts a flexure designer reads. Pure functions (no DOM); units are the
// non-dimensional ones of the presets (lengths in L, forces in EI/L², moments in EI/L,
// stiffness in EI/L³ for a force per length).
import { restHandle, worldPoint } from './presets.js';

/** @typedef {import('./presets.js').Preset} Preset */
/**
 * @typedef {object} DragState
 * @property {[number, number]} d      the drag offset from the handle's rest position (L)
 * @property {'force' | 'drive'} mode  a dead force gain·d, or the handle's preset.axis
 *                                     coordinate driven to rest + d (the other one free)
 * @property {number} [preload]        an axial preload on the stage at the handle, world x
 *                                     (EI/L²; presets with `preload` only): + tension
 */

/**
 * The scenario for one model. Force mode: a dead load gain·d at the handle. Drive mode: the
 * handle's world coordinate preset.axis prescribed. Always: the preset's held components (a
 * guide's angle) and a probe at the handle.
 */
export function scenarioFor(/** @type {Preset} */ p, /** @type {DragState} */ s, /** @type {string} */ model, /** @type {Record<string, number> | undefined} */ options, scale = 1) {
  const rest = restHandle(p);
  const d = [s.d[0] * scale, s.d[1] * scale];
  /** @type {Record<string, any>} */
  const drive = { body: p.stage, at: [...p.handle], ...p.hold };
  const loads = [];
  if (s.mode === 'drive') {
    drive[p.axis ? 'y' : 'x'] = rest[p.axis] + d[p.axis];
  } else {
    loads.push({ body: p.stage, at: [...p.handle], force: [p.gain * d[0], p.gain * d[1]], moment: 0 });
  }
  // (the stage's drive first: readouts take reactions[0]; then the preset's standing drive)
  // (a preset's imperfection: a small moment on the stage, e.g. the bistable beam's, which
  // lets a symmetric path turn onto the asymmetric branch instead of staying on the unstable one)
  if (p.moment) {
    if (loads.length) loads[0].moment = p.moment;
    else loads.push({ body: p.stage, at: [...p.handle], force: [0, 0], moment: p.moment });
  }
  // (an axial preload along the flexures: world x at the handle, kept in either mode)
  if (p.preload && s.preload) {
    if (loads.length) loads[0].force[0] += s.preload;
    else loads.push({ body: p.stage, at: [...p.handle], force: [s.preload, 0], moment: 0 });
  }
  const drives = Object.keys(drive).length > 2 ? [drive] : [];
  if (p.pre) drives.push({ ...p.pre, at: [...p.pre.at] });
  return {
    model,
    ...(options ? { options: { ...options } } : {}),
    bodies: p.bodies.map((b) => ({ pose: { ...b.pose } })),
    // (a section and material instead of EI: physics.js effective())
    flexures: p.flexures.map((f) => ({
      length: f.length, ...(f.section ? { section: { ...f.section }, material: { ...f.material } } : { ei: f.ei }),
      base: { ...f.base, at: [...f.base.at] }, ...(f.tip ? { tip: { ...f.tip } } : {}),
    })),
    loads,
    drives,
    probes: [{ body: p.stage, at: [...p.handle] }],
  };
}

/**
 * The same equilibrium under dead loads only: the drive replaced by its reaction (a load at
 * the handle), so that the probe's compliance is the stage's own (a held drive has none).
 * Null when there is no drive reaction to replace.
 */
export function releasedScenario(/** @type {Preset} */ p, /** @type {DragState} */ s, /** @type {string} */ model, /** @type {Record<string, number> | undefined} */ options, /** @type {any} */ driven) {
  const r = driven?.reactions?.[0];
  if (s.mode !== 'drive' || !r) return null;
  const sc = scenarioFor(p, { ...s, mode: 'force', d: [0, 0] }, model, options);
  const pre = p.preload ? s.preload ?? 0 : 0;
  sc.loads = [{ body: p.stage, at: [...p.handle], force: [r.force[0] + pre, r.force[1]], moment: p.moment ?? 0 }];
  return sc;
}

/** Does the scenario of drag state s drive the stage (reactions[0] its reaction)? */
export function hasStageDrive(/** @type {Preset} */ p, /** @type {DragState} */ s) {
  return s.mode === 'drive' || Object.keys(p.hold).length > 0;
}

/** The direction the readouts take the stiffness along: the drive's axis, or the force's
 * (the drag's), else the drive axis. @returns {[number, number]} */
export function direction(/** @type {Preset} */ p, /** @type {DragState} */ s) {
  const ax = /** @type {[number, number]} */ (p.axis ? [0, 1] : [1, 0]);
  if (s.mode === 'drive') return ax;
  const n = Math.hypot(s.d[0], s.d[1]);
  return n > 1e-9 ? [s.d[0] / n, s.d[1] / n] : ax;
}

/**
 * Readouts of one model's result: handle position and displacement, stage rotation, drive
 * reaction, stiffness 1/(uᵀ C u) along u, parasitic motion (guide: the handle's x motion, the
 * stage drop, and its rotation; pivot: the shift of the body origin, the pivot centre), energy,
 * stability. `compliance` is the 2×2 probe compliance to use (the
 * released solve's in drive mode).
 */
export function readouts(/** @type {Preset} */ p, /** @type {DragState} */ s, /** @type {any} */ r, /** @type {number[][] | null} */ compliance, /** @type {any} */ probe = null) {
  const pose = r.bodies[p.stage].pose;
  const rest = restHandle(p);
  const at = worldPoint(pose, p.handle);
  const u = direction(p, s);
  let stiffness = NaN;
  if (compliance) {
    const c = u[0] * (compliance[0][0] * u[0] + compliance[0][1] * u[1]) + u[1] * (compliance[1][0] * u[0] + compliance[1][1] * u[1]);
    // (negative where the stage is past a force maximum: the bistable beam's snap region)
    stiffness = Number.isFinite(c) && Math.abs(c) > 1e-300 ? 1 / c : NaN;
    if (probe && inextensibleAlong(probe, u)) stiffness = Infinity;
  }
  const reaction = s.mode === 'drive' && hasStageDrive(p, s) && r.reactions?.[0] ? r.reactions[0] : null;
  const rest0 = p.bodies[p.stage].pose;
  const out = {
    x: at[0], y: at[1], dx: at[0] - rest[0], dy: at[1] - rest[1],
    angle: pose.angle - rest0.angle,
    reaction: reaction ? /** @type {[number, number]} */ ([reaction.force[0], reaction.force[1]]) : null,
    load: s.mode === 'force' ? /** @type {[number, number]} */ ([p.gain * s.d[0], p.gain * s.d[1]]) : null,
    stiffness, u,
    /** @type {string} */ parasitic: '',
    axial: NaN,
    rotational: NaN,
    shift: NaN,
    energy: r.energy, stable: !!r.stable, status: r.status, message: r.message ?? '',
    /** per flexure: the largest bending stress {max, at, sf} (a section given), else null */
    stress: (r.flexures ?? []).map((/** @type {any} */ f) => (f.stress ? { max: f.stress.max, at: f.stress.at, sf: f.stress.safety_factor } : null)),
  };
  if (p.parasitic === 'bistable') {
    const pre = r.reactions?.[r.reactions.length - 1];
    out.axial = pre ? -pre.force[0] : NaN;
  } else if (p.parasitic === 'pivot') {
    // rotational stiffness from the translational one at the handle, radius r from the pivot
    // centre (the body origin at rest): k_θ = k r² for a drag across the radius
    out.shift = Math.hypot(pose.x - rest0.x, pose.y - rest0.y);
    out.rotational = stiffness * (p.handle[0] ** 2 + p.handle[1] ** 2);
  }
  out.parasitic = parasiticText(p, out);
  return out;
}

/**
 * Has the probe no compliance along unit direction u? The solver flags the directions of no
 * compliance (probe.inextensible: an inextensible flexure's axis, a residue of ~1e-30 left in
 * the compliance there); along u what compliance is left is that of the other principal
 * direction, major·(u·e)², and none when that is below the solver's NO_COMPLIANCE (1e-9) of
 * the major one.
 * @param {{inextensible?: number[][], ellipse?: {major: number, angle: number}}} probe @param {number[]} u
 */
export function inextensibleAlong(probe, u) {
  const dirs = probe.inextensible ?? [];
  if (dirs.length >= 2) return true;
  if (dirs.length === 0 || !probe.ellipse) return false;
  const e = [Math.cos(probe.ellipse.angle), Math.sin(probe.ellipse.angle)];
  const ue = u[0] * e[0] + u[1] * e[1];
  return ue * ue <= 1e-9;
}

/**
 * The parasitic-motion readout as text, in display units U (../mechanisms/units.js; default
 * non-dimensional). o: readouts().
 * @param {Preset} p
 * @param {any} o
 * @param {{show: (q: any, v: number) => string, k: {moment: number}, u: {rotational: string}} | null} [U]
 */
export function parasiticText(p, o, U = null) {
  const len = (/** @type {number} */ v) => (U ? U.show('length', v) : `${fmt(v)} L`);
  const force = (/** @type {number} */ v) => (U ? U.show('force', v) : `${fmt(v)} EI/L\u00b2`);
  if (p.parasitic === 'guide') return `\u0394x ${len(o.dx)}, \u03b8 ${fmt(o.angle)} rad`;
  if (p.parasitic === 'bistable') return `mid slope ${fmt(o.angle)} rad, axial force ${force(o.axial)}`;
  if (p.parasitic === 'pivot') return `centre shift ${len(o.shift)}; k\u03b8 \u2248 k r\u00b2 = ${U ? `${fmt(o.rotational * U.k.moment)} ${U.u.rotational}` : `${fmt(o.rotational)} EI/L`}`;
  return `\u03b8 ${fmt(o.angle)} rad`;
}

/** A number for the readouts: 4 significant digits, a true minus, '–' if not finite. */
export function fmt(/** @type {number} */ v, digits = 4) {
  if (!Number.isFinite(v)) return '–';
  if (v === 0) return '0';
  const a = Math.abs(v);
  const s = a >= 1e-3 && a < 1e5 ? v.toPrecision(digits) : v.toExponential(digits - 1);
  return String(Number(s) === 0 ? 0 : s).replace('-', '−');
}
