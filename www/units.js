// Unit systems and conversions. Only unit bookkeeping lives here, no mechanics.
//
// The page keeps its state non-dimensionally (lengths in L, forces in EI/L^2,
// moments in EI/L, compliances in L^3/EI = L per EI/L^2). A unit system says
// what flexure is handed to the solver (in the solver's own consistent units)
// and how quantities are shown to the user.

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
    // grid spacing in display units
    gridMajor: 0.5,
    gridMinor: 0.1,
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
    gridMajor: 10,
    gridMinor: 2,
    axisUnit: 'mm',
  },
};

/** Force scale of the solver's units: EI/L^2 in solver units. */
function forceUnit(sys) { return sys.solverEI / (sys.solverLength * sys.solverLength); }
function momentUnit(sys) { return sys.solverEI / sys.solverLength; }
function complianceUnit(sys) { return sys.solverLength ** 3 / sys.solverEI; }

/** Non-dimensional load -> the load in the solver's units. */
export function loadToSolver(sys, load) {
  return {
    fx: load.fx * forceUnit(sys),
    fy: load.fy * forceUnit(sys),
    m: load.m * momentUnit(sys),
  };
}

const arr = (a) => (a == null ? [] : Array.from(a));

/**
 * A solver result (solver units) -> the same data non-dimensionalised for drawing.
 * Only the fields the page uses are converted; the raw result is kept for warm start.
 */
export function resultToNondim(sys, r) {
  const Ls = sys.solverLength;
  const cu = complianceUnit(sys);
  const seg = (r.segments ?? [])[r.segments.length - 1];
  const shapes = (r.segments ?? []).map((s) => ({
    x: arr(s.shape?.x).map((v) => v / Ls),
    y: arr(s.shape?.y).map((v) => v / Ls),
  }));
  const tip = r.tip ?? seg?.end;
  const probe = (r.probes ?? [])[0];
  let compliance = null;
  let ellipse = null;
  if (probe) {
    if (probe.compliance) compliance = probe.compliance.map((row) => arr(row).map((v) => v * (1 / cu)));
    if (probe.ellipse) {
      ellipse = {
        major: probe.ellipse.major / cu,
        minor: probe.ellipse.minor / cu,
        angle: probe.ellipse.angle,
      };
    }
  }
  return {
    status: r.status,
    message: r.message ?? null,
    stable: r.stable,
    iterations: r.iterations,
    energy: r.energy / (sys.solverEI / Ls),
    shapes,
    tip: tip ? { x: tip.x / Ls, y: tip.y / Ls, angle: tip.angle } : null,
    compliance,
    ellipse,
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

/** Show a non-dimensional quantity of kind q ('length' | 'force' | 'moment' | 'compliance'). */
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
