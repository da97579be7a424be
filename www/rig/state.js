// @ts-check
// The rig page's one state module: constants, the three force models' labels, the page state
// (rods, last statics, results, playback) and the runtime references (`rt`); formatting.
import { fixed } from '../dom.js';

export const MM = 1000;
export const DEG = 180 / Math.PI;

export const FF = {
  hinge: { label: 'Idealised hinges', short: 'hinges', color: 'var(--c-hinge)' },
  flexure: { label: 'Flexures, quasi-static', short: 'flexure q-s', color: 'var(--c-flexure)' },
  flexure_dynamic: { label: 'Flexures, dynamic', short: 'flexure dyn.', color: 'var(--c-flexdyn)' },
};
export const FF_ORDER = ['hinge', 'flexure', 'flexure_dynamic'];

export const TRAJ = {
  circle: (d) => ({ kind: 'circle', centre: d.circle_centre, radius: 0.025, period: 5 }),
  line: () => ({ kind: 'line', x: 1.0, amplitude: 0.2, period: 13 }),
};

/** The page's runtime references: the solver's defaults and parameters, the worker, timers. */
export const rt = {
  D: null, // rigDefaults()
  P: null, // params
  solveRaf: 0,
  worker: null,
  runId: 0,
};
export const state = {
  rods: [0.1341, 0.1001],
  last: null, // last good statics
  stale: false,
  view: null, // world box {x0, x1, y0, y1} of the main view (m)
  overlay: null, // {demand: [[x,y]], achieved: [[x,y]], color, i}
  results: {}, // key -> {result, ms, steps}
  order: [],
  trajKind: 'circle',
  run: null, // {id, keys}
  play: { playing: false, key: null, i: 0, t0: 0, simT0: 0, raf: 0 },
};
export const plots = {};

// ------------------------------------------------------------------ formatting

export const fmt = (/** @type {number} */ v, d = 2) => fixed(v, d);

/** A length in m, shown in the unit that suits it. */
export function fmtLen(m) {
  const a = Math.abs(m);
  if (!Number.isFinite(a)) return '–';
  if (a === 0) return '0';
  if (a >= 1e-3) return `${(m * 1e3).toPrecision(3)} mm`;
  if (a >= 1e-6) return `${(m * 1e6).toPrecision(3)} µm`;
  if (a >= 1e-9) return `${(m * 1e9).toPrecision(3)} nm`;
  return `${(m * 1e12).toPrecision(3)} pm`;
}

