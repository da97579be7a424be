// The main page's one state module: the UI state (serialisable: what a link holds), the derived
// and transient state (results, drags, errors), the runtime references (`rt`) and the debug
// counters the browser tests read (window.flexlabDebug). Every other app/ module imports it.
// @ts-check
import { MODELS } from '../models.js';
import { DEFAULT_PRESET, presetById } from '../presets.js';
import { storedTheme } from '../theme.js';
import { SYSTEMS, stressUnit } from '../units.js';
import * as M from '../mechanism.js';

/**
 * @typedef {object} UiState  the serialisable UI state (a link holds it: share.js)
 * @property {number} v
 * @property {string | null} preset  the preset shown (null: a custom mechanism)
 * @property {string} units  a key of units.js SYSTEMS
 * @property {any} mech  the requested mechanism, non-dimensional (mechanism.js)
 * @property {Record<string, boolean>} visible  model id -> shown
 * @property {number} ellipseScale  probe force magnitude for the ellipses, EI/L²
 * @property {number} forceScale  arrow length, L per EI/L²
 * @property {number} forceStep  EI/L² per arrow key press
 * @property {number} tensionMax
 * @property {{ x0: number, x1: number, y0: number, y1: number }} world  the world window, in L
 * @property {number} selected  the selected pad
 * @property {boolean} editPoints
 * @property {string} theme  'auto' | 'light' | 'dark'
 * @property {{ open: boolean, lambdaMax: number }} plots
 * @property {{ scm: { modes: number }, fem: { elements: number } }} modelOptions  SCM modes, FEM elements
 * @property {string} ellipses  'true' (true scale) | 'sqrt' (square-root scale) | 'off'
 * @property {Stiffness} stiffness  every flexure's EI from the editor, or from a section and material
 * @property {boolean} stressColour  colour the shapes by bending stress
 * @property {number} profileFlexure  the flexure of the curvature / moment / stress plot
 * @property {boolean} vibration  the vibration panel is open
 */
/**
 * @typedef {object} Stiffness  non-dimensional (lengths in L, stresses in EI/L⁴ of the reference)
 * @property {'ei' | 'section'} from
 * @property {number} width
 * @property {number} thickness
 * @property {string} material  a key of materials() or 'custom'
 * @property {number} E
 * @property {number | null} yield
 * @property {number | null} density  kg/m³ (as given)
 */
/**
 * @typedef {object} ModelEntry  one model's last result
 * @property {any} raw  the solver's result (its state is the warm start of the next solve)
 * @property {any} nd  the result, non-dimensional (drawing, tables)
 * @property {string} key  units + structure it was solved for
 * @property {boolean} stale
 * @property {string} [staleReason]
 * @property {boolean} outdated
 * @property {number} ms
 */

/**
 * The page's runtime references and timers (set by the modules that own them; one object so
 * that every module reads and writes the same ones).
 */
export const rt = {
  view: null, // the drawing (draw.js createView)
  editor: null, // the mechanism editor (editor.js)
  themeSelect: null,
  solver: null, // solver.js, once started
  rafId: 0, // the pending animation frame of the frame loop
  undrawn: null, // the log record of the last result handled and not drawn yet
  srTimer: 0, // screen-reader announcement (debounced)
  hashTimer: 0, // the link in the URL (debounced)
  lastHash: null,
  exportMod: null, // export.js, loaded on first use
  curvesOf: null, // from sweep-plots.js, once loaded
  sweeper: null, // sweep.js
  plots: null, // sweep-plots.js createSweepPlots
  plotsRaf: 0,
  plotsTimer: 0,
  plotsLast: -1e9,
  plotsDeferred: false, // off screen during a drag: redrawn when it ends
  labelsDue: false, // the handles' accessible labels are updated in the next drawing (panel.js)
};

export const LOAD_KEYS = ['fx', 'fy', 'm'];
/** The model settings the page offers: option, label, bounds (the solver's: src/scm.rs, src/fem.rs). */
export const MODEL_SETTINGS = {
  scm: { key: 'modes', min: 1, max: 12, label: (n) => `SCM-${n}`, title: (n) => `Smooth curvature model, ${n} curvature mode${n === 1 ? '' : 's'} per flexure (paper 001)` },
  fem: { key: 'elements', min: 1, max: 256, label: (n) => `FEM-${n}`, title: (n) => `${n} rigid element${n === 1 ? '' : 's'} with rotational springs per flexure` },
};
export const INPUT_QUANTITY = { fx: 'force', fy: 'force', m: 'moment' };
export const SOLVE_TIMEOUT_MS = 5000;

/** The Steel system's stress unit (EI/L⁴ of paper 002's flexure) in Pa: materials in SI -> the page's. */
export const SI_STRESS = stressUnit(SYSTEMS.steel);
/**
 * The default section and material: paper 002's flexure (30 × 0.4 mm, stainless 301), which is
 * the reference flexure of both unit systems (EI = 1, L = 1 non-dimensional).
 * @returns {Stiffness}
 */
export const defaultStiffness = () => ({
  from: 'ei', width: 1, thickness: 0.4 / 30, material: 'steel301', E: 193e9 / SI_STRESS, yield: 965e6 / SI_STRESS, density: 7880,
});

/**
 * The whole UI state, serialisable (JSON): what a URL hash would hold. Everything else in
 * `state` is derived or transient (results, drags, errors).
 */
export function defaultUi() {
  const p = presetById(DEFAULT_PRESET);
  return {
    v: 1,
    preset: p.id,
    units: 'nondim',
    mech: p.mech(),
    visible: Object.fromEntries(MODELS.map((m) => [m.id, true])),
    ellipseScale: p.view.ellipseScale, // probe force magnitude for the ellipses, EI/L²
    forceScale: p.view.forceScale, // arrow length, L per EI/L²
    forceStep: keyStepFor(p.view), // EI/L² per arrow key press
    tensionMax: p.view.tensionMax,
    world: { ...p.view.world }, // the fixed world window, in L
    selected: 0, // selected pad (load panel, keyboard)
    editPoints: false, // drag routing points and probes instead of loads
    theme: storedTheme(), // 'auto' (system) | 'light' | 'dark'
    plots: { open: true, lambdaMax: 1.5 }, // load sweep: λ ∈ [0, lambdaMax] times the current loads
    modelOptions: { scm: { modes: 3 }, fem: { elements: 16 } }, // the SCM and FEM variants solved
    ellipses: 'true', // compliance ellipses: 'true' scale | 'sqrt' scale | 'off'
    stiffness: defaultStiffness(), // EI from the editor ('ei') or from a section and material
    stressColour: false, // the shapes coloured by bending stress
    profileFlexure: 0, // the flexure of the plot along s
    vibration: false, // the vibration panel open (its frequencies computed)
  };
}

/** @param {{ world: { x0: number, x1: number }, forceScale: number }} view @returns {number} */
export function keyStepFor(view) {
  return M.niceStep((0.008 * (view.world.x1 - view.world.x0)) / view.forceScale);
}

/**
 * The page state: the UI state (`ui`) and what is derived from it or transient.
 */
export const state = {
  /** @type {UiState} */
  ui: defaultUi(),
  sys: SYSTEMS.nondim,
  /** @type {any} */
  shownMech: null, // mechanism of the picture on screen (last good exact solve)
  /** @type {Record<string, ModelEntry>} */
  models: {}, // id -> { raw (warm start), nd (drawing), key, stale, staleReason, outdated, ms }
  cold: true, // next solve without warm start (preset, units, structure)
  dirty: false,
  drag: null, // { kind: 'pad'|'route'|'probe', index, pointerId, offset, frame }
  track: null, // { pad, target: {x, y}, framesLeft, fails }
  error: null, // { text, path, whole, reason }
  /** @type {{ model: string, short: string, text: string }[]} */
  notes: [], // the solver's notes on the state on screen, one per model (solve.js modelNotes)
  /** @type {any} */
  solvedMech: null, // the mechanism of the last good round (what a snap-through is measured from)
  editNote: null,
  inFlight: false,
  ready: false,
  firstPicture: false,
  fitPending: null, // 'fit' (fit + scales) after the next good solve
  expandPending: false, // grow the window after an interaction if the shape left it
  busy: false,
  seed: null, // { key, q: {model: [q…]} } from a link: warm start of the next cold solve
  fromLink: false, // the state on screen came from the URL
  quickDone: false, // the page's first round (the exact model alone) was posted
  followUp: false, // the other models after the first picture, next frame
  sliding: false, // a slider is being dragged with a pointer
  inputsStale: false, // the load fields wait for the panel (throttled while dragging)
};

// counters for the browser test: solve rounds must never exceed animation frames.
// `log`: the last LOG_CAP solve rounds, one record each: { seq, t (posted, ms since navigation),
// models: {id: worker solve ms}, solveMs (their sum), roundTripMs (posted -> handled),
// handleMs (result handling on the main thread: outcomes, panel, plots request), panel (the
// panel was updated: 'full' | 'partial' | null), drawMs (JS of the frame that drew it), ok }.
// `panelRenders` / `plotRenders` count the DOM updates of the panel (tables, editor) and plots.
export const LOG_CAP = 1024;
export const stats = {
  frames: 0, solveRounds: 0, solves: 0, lastSolveMs: 0, maxSolveMs: 0, lastRoundModels: 0, roundMs: [],
  log: [], panelRenders: 0, plotRenders: 0, firstShapeMs: null,
};
window.flexlabDebug = { state, stats };
export const logRound = (rec) => {
  if (stats.log.length >= LOG_CAP) stats.log.shift();
  stats.log.push(rec);
};

// `?plots=0` turns the load-sweep plots off (no sweep worker): for measuring the core path
export const PLOTS_ON = new URLSearchParams(location.search).get('plots') !== '0';

export const ui = () => state.ui;
export const mech = () => state.ui.mech;

// ---------------------------------------------------------------- what a drag frame updates
//
// While the user drags (a pointer on a handle, or the handle still catching up with it), the
// drawing follows at frame rate; the panel (tables, load fields, editor) at most every
// PANEL_DRAG_INTERVAL_MS and the load-sweep plots at most every PLOTS_DRAG_INTERVAL_MS; the
// tables and the editor off screen when the drag pauses (DRAG_PAUSE_MS), the plots and the
// editor's scenario JSON not until it ends. When it ends everything is updated.
export const PANEL_DRAG_INTERVAL_MS = 100;
// the tables and the editor off screen follow a drag when it pauses: no result for this long
export const DRAG_PAUSE_MS = 200;
export const PLOTS_DRAG_INTERVAL_MS = 250;
export const interacting = () => !!(state.drag || state.track || state.sliding);

