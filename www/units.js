// @ts-check
// Unit systems and conversions. Only unit bookkeeping lives here, no mechanics.
//
// The page keeps its state non-dimensionally (lengths in L, forces in EI/L^2,
// moments in EI/L, compliances in L^3/EI = L per EI/L^2, bending stiffness in EI), where
// L and EI are those of a reference flexure. A unit system says what the reference flexure
// is in the solver's own consistent units and how quantities are shown to the user.

/** @typedef {{unit: string, factor: number, digits: number}} Quantity */

export const SYSTEMS = {
  nondim: {
    id: 'nondim',
    name: 'Non-dimensional',
    description: 'EI = L = 1 (lengths in L, forces in EI/L², moments in EI/L)',
    // flexure handed to the solver
    solverLength: 1,
    solverEI: 1,
    // display: value_shown = value_nondim * factor
    length: { unit: 'L', factor: 1, digits: 4 },
    force: { unit: 'EI/L²', factor: 1, digits: 4 },
    moment: { unit: 'EI/L', factor: 1, digits: 4 },
    compliance: { unit: 'L³/EI', factor: 1, digits: 4 },
    ei: { unit: 'EI', factor: 1, digits: 4 },
    // bending stress and modulus in the solver's force/length² (EI/L⁴); curvature in 1/L
    stress: { unit: 'EI/L⁴', factor: 1, digits: 4 },
    modulus: { unit: 'EI/L⁴', factor: 1, digits: 4 },
    curvature: { unit: '1/L', factor: 1, digits: 4 },
    axisUnit: 'L',
  },
  steel: {
    id: 'steel',
    name: 'Steel flexure (paper 002)',
    description: 'L = 30 mm, E = 193 GPa, I = 1.6·10⁻¹³ m⁴, EI = 0.03088 N·m²',
    // solver in SI: m, N, N·m
    solverLength: 0.03,
    solverEI: 193e9 * 1.6e-13, // 0.03088 N·m²
    length: { unit: 'mm', factor: 30, digits: 3 },
    force: { unit: 'N', factor: (193e9 * 1.6e-13) / (0.03 * 0.03), digits: 3 },
    moment: { unit: 'N·mm', factor: ((193e9 * 1.6e-13) / 0.03) * 1000, digits: 2 },
    compliance: { unit: 'mm/N', factor: ((0.03 ** 3) / (193e9 * 1.6e-13)) * 1000, digits: 4 },
    ei: { unit: 'N·mm²', factor: 193e9 * 1.6e-13 * 1e6, digits: 1 },
    // force/length² of the reference flexure, EI/L⁴ = 38 123 Pa
    stress: { unit: 'MPa', factor: (193e9 * 1.6e-13) / 0.03 ** 4 / 1e6, digits: 2 },
    modulus: { unit: 'GPa', factor: (193e9 * 1.6e-13) / 0.03 ** 4 / 1e9, digits: 2 },
    curvature: { unit: '1/mm', factor: 1 / 30, digits: 4 },
    axisUnit: 'mm',
  },
};

/** Force scale of the solver's units: EI/L^2 in solver units. */
function forceUnit(sys) { return sys.solverEI / (sys.solverLength * sys.solverLength); }
function momentUnit(sys) { return sys.solverEI / sys.solverLength; }
function complianceUnit(sys) { return sys.solverLength ** 3 / sys.solverEI; }
/** Stress (and modulus) scale of the solver's units: EI/L^4 in solver units (Pa in SI). */
export function stressUnit(sys) { return sys.solverEI / sys.solverLength ** 4; }

const pt2 = (p, Ls) => ({ segment: p.segment, at: [p.at[0] * Ls, p.at[1] * Ls] });

/**
 * A non-dimensional mechanism (see mechanism.js) -> a scenario in the solver's units for one
 * model. `extraProbes` (non-dimensional points) are appended after the mechanism's probes.
 */
export function mechToSolver(sys, mech, model, options, extraProbes = [], stiffness = null) {
  const Ls = sys.solverLength;
  const Fu = forceUnit(sys);
  const flex = (f) => (stiffness?.from === 'section'
    ? { length: f.length * Ls, ...sectionToSolver(sys, stiffness) }
    : { length: f.length * Ls, ei: f.ei * sys.solverEI });
  const sc = {
    model,
    base: { x: mech.base.x * Ls, y: mech.base.y * Ls, angle: mech.base.angle },
    segments: mech.segments.map((s) =>
      s.flexure
        ? { flexure: flex(s.flexure) }
        : { rigid: { length: s.rigid.length * Ls, angle: s.rigid.angle ?? 0 } }),
    loads: mech.loads.map((l) => ({
      ...pt2(l, Ls),
      force: [l.force[0] * Fu, l.force[1] * Fu],
      moment: l.moment * momentUnit(sys),
    })),
    probes: [...mech.probes, ...extraProbes].map((p) => pt2(p, Ls)),
  };
  if (mech.tendon) sc.tendon = { tension: mech.tendon.tension * Fu, route: mech.tendon.route.map((p) => pt2(p, Ls)) };
  if (options) sc.options = { ...options };
  return sc;
}

/**
 * The page's section and material (non-dimensional: width, thickness in L; E, yield in EI/L⁴
 * of the reference flexure; density as given) -> the solver's flexure fields, in its units.
 * @param {any} sys @param {{ width: number, thickness: number, E: number, yield: number | null, density: number | null }} st
 */
export function sectionToSolver(sys, st) {
  const Ls = sys.solverLength;
  const su = stressUnit(sys);
  /** @type {{ E: number, yield?: number, density?: number }} */
  const material = { E: st.E * su };
  if (st.yield != null) material.yield = st.yield * su;
  if (st.density != null) material.density = st.density;
  return { section: { width: st.width * Ls, thickness: st.thickness * Ls }, material };
}

const arr = (a) => (a == null ? [] : Array.from(a));
const poseNd = (p, Ls) => (p ? { x: p.x / Ls, y: p.y / Ls, angle: p.angle } : null);

/**
 * A solver result (solver units) -> the same data non-dimensionalised for drawing.
 * Only the fields the page uses are converted; the raw result is kept for warm start.
 */
export function resultToNondim(sys, r) {
  const Ls = sys.solverLength;
  const cu = complianceUnit(sys);
  const su = stressUnit(sys);
  const mu = momentUnit(sys);
  const segments = (r.segments ?? []).map((s) => ({
    kind: s.kind ?? 'flexure',
    start: poseNd(s.start, Ls),
    end: poseNd(s.end, Ls),
    shape: { x: arr(s.shape?.x).map((v) => v / Ls), y: arr(s.shape?.y).map((v) => v / Ls) },
    // bending along a flexure (stress only for a flexure given by section and material)
    stress: s.stress ? { max: s.stress.max / su, at: s.stress.at / Ls, safety_factor: s.stress.safety_factor ?? null } : null,
    profile: s.profile
      ? {
          s: arr(s.profile.s).map((v) => v / Ls),
          curvature: arr(s.profile.curvature).map((v) => v * Ls),
          moment: arr(s.profile.moment).map((v) => v / mu),
          stress: s.profile.stress ? arr(s.profile.stress).map((v) => v / su) : null,
        }
      : null,
  }));
  const probes = (r.probes ?? []).map((p) => ({
    position: p.position ? [p.position[0] / Ls, p.position[1] / Ls] : null,
    compliance: p.compliance ? p.compliance.map((row) => arr(row).map((v) => v / cu)) : null,
    ellipse: p.ellipse ? { major: p.ellipse.major / cu, minor: p.ellipse.minor / cu, angle: p.ellipse.angle } : null,
  }));
  const t = r.tendon;
  return {
    status: r.status,
    message: r.message ?? null,
    stable: r.stable,
    iterations: r.iterations,
    energy: r.energy / (sys.solverEI / Ls),
    segments,
    tip: poseNd(r.tip ?? r.segments?.[r.segments.length - 1]?.end, Ls),
    probes,
    tendon: t
      ? { tension: t.tension / forceUnit(sys), length: t.length / Ls, path: { x: arr(t.path?.x).map((v) => v / Ls), y: arr(t.path?.y).map((v) => v / Ls) } }
      : null,
  };
}

/** Number formatting with a fixed count of significant-ish decimals, no "-0". */
export function fmt(v, digits = 4) {
  if (v == null || Number.isNaN(v)) return '—';
  if (!Number.isFinite(v)) return v > 0 ? '∞' : '−∞';
  const a = Math.abs(v);
  let s;
  if (a !== 0 && (a >= 1e5 || a < 10 ** -(digits))) s = v.toExponential(Math.max(1, digits - 2));
  else s = v.toFixed(digits);
  if (/^-0(\.0*)?$/.test(s)) s = s.slice(1);
  return s.replace('-', '−');
}

/** Show a non-dimensional quantity of kind q ('length' | 'force' | 'moment' | 'compliance' | 'ei'). */
export function show(sys, q, vNondim, digits) {
  const d = sys[q];
  return fmt(vNondim * d.factor, digits ?? d.digits);
}

/** A value typed by the user (display units) -> non-dimensional. */
export function fromDisplay(sys, q, v) { return v / sys[q].factor; }
export function toDisplay(sys, q, vNondim) { return vNondim * sys[q].factor; }

/**
 * Parse a number typed by the user. Accepts "1.5", "-2e3", "1,5", "−1" (unicode minus),
 * "pi", "pi/2", "-3*pi/4". Returns {ok, value} or {ok:false, reason}.
 * A syntactically valid but non-finite value (e.g. "1e999") is returned as ok: the
 * solver decides whether it accepts it.
 */
export function parseNumber(text) {
  const t = String(text).trim().replace(/−/g, '-').replace(/,/g, '.').replace(/π/g, 'pi');
  if (t === '') return { ok: false, reason: 'is empty' };
  const num = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;
  if (num.test(t)) return { ok: true, value: Number(t) };
  if (/^[+-]?inf(inity)?$/i.test(t)) return { ok: true, value: t.startsWith('-') ? -Infinity : Infinity };
  // a*pi/b forms
  const m = /^([+-]?)(?:((?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)\s*\*?\s*)?pi(?:\s*\/\s*((?:\d+\.?\d*|\.\d+)))?$/i.exec(t);
  if (m) {
    const sign = m[1] === '-' ? -1 : 1;
    const a = m[2] ? Number(m[2]) : 1;
    const b = m[3] ? Number(m[3]) : 1;
    return { ok: true, value: (sign * a * Math.PI) / b };
  }
  return { ok: false, reason: `is not a number: "${String(text).trim()}"` };
}
