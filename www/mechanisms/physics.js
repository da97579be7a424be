// @ts-check
// mechanisms.html: what a designer checks, as pure functions (no DOM). The flexures' stiffness
// from EI (the presets', the default) or from one rectangular section and material for every
// flexure; the bodies' masses for the vibration panel; the modes scenario.
//
// Units. The page solves non-dimensionally (lengths in L, forces in EI/L² of the reference
// flexure, EI = 1). The reference is the Steel system's (../units.js: paper 002's flexure,
// L = 30 mm, EI = 0.03088 N·m²), so a section is kept as width and thickness in L and E, σy in
// EI/L⁴ of that reference (38 123 Pa): the default section, 30 × 0.4 mm of 301 stainless,
// gives EI = 1 exactly. Masses are kept in kg (inertia in kg·m²): the modes scenario gives them
// to the solver in a mass unit of 1 kg (inertia / L², density × L³), so its frequencies are in
// 1 / T with T = √(1 kg · L / (EI/L²)), turned into Hz by HZ = 1 / T.
import { SYSTEMS, stressUnit } from '../units.js';

/** @typedef {import('./presets.js').Preset} Preset */
/**
 * @typedef {object} Stiffness
 * @property {'ei' | 'section'} from
 * @property {string} material     a materials() key or 'custom'
 * @property {number} width        L
 * @property {number} thickness    L
 * @property {number} E            EI/L⁴ of the reference
 * @property {number | null} yield EI/L⁴ of the reference
 * @property {number | null} density kg/m³
 */
/** @typedef {{m: number, J: number}} BodyMass  kg, kg·m² about the centre of mass */

export const LS = SYSTEMS.steel.solverLength; // m
export const EI_REF = SYSTEMS.steel.solverEI; // N·m²
export const SU = stressUnit(SYSTEMS.steel); // Pa per EI/L⁴
/** Hz per unit of the solver's frequency (masses in kg, lengths in L, forces in EI/L²) */
export const HZ = 1 / Math.sqrt(LS / (EI_REF / LS ** 2));

/** The default: EI from the presets; the section ready as 30 × 0.4 mm of 301 stainless. @returns {Stiffness} */
export const defaultStiffness = () => ({ from: 'ei', material: 'steel301', width: 0.03 / LS, thickness: 0.0004 / LS, E: 193e9 / SU, yield: 965e6 / SU, density: 7880 });

/** EI = E w t³/12 of a section (in EI of the reference). */
export const sectionEI = (/** @type {Stiffness} */ st) => (st.E * st.width * st.thickness ** 3) / 12;

/** A materials() preset (SI) as stiffness fields. @param {{E: number, yield: number | null, density: number | null}} m */
export const presetFields = (m) => ({ E: m.E / SU, yield: m.yield == null ? null : m.yield / SU, density: m.density ?? null });

const cache = { p: /** @type {Preset | null} */ (null), key: '', eff: /** @type {Preset | null} */ (null) };

/**
 * The preset as solved: with a section, every flexure's EI replaced by the section and material
 * (without the density: the statics do not need it), and the drag's force gain and any standing
 * moment scaled by the new EI (so that the stage still roughly follows the pointer). The same
 * object while the preset and the stiffness do not change.
 * @param {Preset} p @param {Stiffness} st @returns {Preset}
 */
export function effective(p, st) {
  if (st.from !== 'section') return p;
  const key = JSON.stringify([st.width, st.thickness, st.E, st.yield]);
  if (cache.p === p && cache.key === key && cache.eff) return cache.eff;
  const r = sectionEI(st);
  const section = { width: st.width, thickness: st.thickness };
  const material = { E: st.E, ...(st.yield != null ? { yield: st.yield } : {}) };
  /** @type {Preset} */
  const eff = {
    ...p, gain: p.gain * r, ...(p.moment ? { moment: p.moment * r } : {}),
    flexures: p.flexures.map((f) => ({ ...f, ei: r, section: { ...section }, material: { ...material } })),
  };
  Object.assign(cache, { p, key, eff });
  return eff;
}

// ---------------------------------------------------------------- masses

/** Grams per body of each preset (a plate of the size drawn; a driven body's mass does not matter). */
const GRAMS = {
  'fixed-guided': [10], parallelogram: [20], compound: [10, 20], folded: [10, 20], 'cross-axis': [20],
  'four-bar': [3, 2, 6], bistable: [2, 0],
};

/** Each body's centre of mass (body frame, L): the centre of its plate. */
export const comOf = (/** @type {Preset} */ p, /** @type {number} */ i) => {
  const o = p.outline[i];
  return o ? [(o.x0 + o.x1) / 2, (o.y0 + o.y1) / 2] : [0, 0];
};

/** The preset's default masses: GRAMS (10 g a body for an edited scenario), J of a uniform plate. @returns {BodyMass[]} */
export function defaultMasses(/** @type {Preset} */ p) {
  const g = /** @type {Record<string, number[]>} */ (GRAMS)[p.id] ?? p.bodies.map(() => 10);
  return p.bodies.map((_, i) => {
    const m = (g[i] ?? 10) / 1000;
    const o = p.outline[i];
    const w = o ? (o.x1 - o.x0) * LS : 0, h = o ? (o.y1 - o.y0) * LS : 0;
    return { m, J: (m * (w * w + h * h)) / 12 };
  });
}

/** The page's sentence on the default masses. */
export function massNote(/** @type {Preset} */ p) {
  const d = defaultMasses(p);
  const parts = d.map((b, i) => `${i === p.stage ? 'stage' : `body ${i}`} ${Number((b.m * 1000).toPrecision(3))} g`);
  return `the preset's masses (${parts.join(', ')}): each body a uniform plate of its drawn size (J = m(w² + h²)/12 about its centre, the centre of mass).`;
}

/**
 * The modes scenario of a solved scenario `sc` (non-dimensional): the bodies' masses (kg,
 * inertia / L², centre of mass in L), and the flexures' density (× L³: the mass unit is 1 kg)
 * when `flexureMass` and the section has one. `tiny` > 0 instead gives the flexures a vanishing
 * mass per length (tiny × the bodies' mass per L): for the discretised models' flexure motion
 * in a mode shape of massless flexures (the bodies' motion then equals the massless one's).
 * @param {any} sc @param {Preset} p @param {BodyMass[]} masses @param {Stiffness} st
 * @param {{flexureMass?: boolean, tiny?: number}} [o]
 */
export function modesScenario(sc, p, masses, st, o = {}) {
  const out = structuredClone(sc);
  delete out.probes;
  out.bodies = out.bodies.map((/** @type {any} */ b, /** @type {number} */ i) => ({
    ...b, mass: masses[i]?.m ?? 0, inertia: (masses[i]?.J ?? 0) / LS ** 2, com: comOf(p, i),
  }));
  const withDensity = o.flexureMass && st.from === 'section' && st.density != null;
  const total = masses.reduce((a, b) => a + (b?.m ?? 0), 0);
  for (const f of out.flexures) {
    if (withDensity) f.material = { ...f.material, density: /** @type {number} */ (st.density) * LS ** 3 };
    else if (o.tiny && total > 0) {
      if (f.material) f.material = { ...f.material, density: (o.tiny * total) / (st.width * st.thickness) };
      else f.mass_per_length = o.tiny * total;
    }
  }
  return out;
}

/** Does the modes scenario give the flexures a mass? */
export const flexureMassOn = (/** @type {Stiffness} */ st) => st.from === 'section' && st.density != null;
