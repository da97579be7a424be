// @ts-check
// The mechanism presets of mechanisms.html, non-dimensional (EI = L = 1 for the unit flexure):
// pure data, no DOM, no mechanics. Each preset is the solver's mechanism format (bodies,
// flexures) plus what the page needs to draw and drive it:
//
//   outline[i]  body i's plate in its own frame: {x0, y0, x1, y1} (a rounded rectangle)
//   ground      ground blocks in the world: [{x0, y0, x1, y1}] (hatched)
//   stage       the body the user drags; handle: the point of it (body frame) that is dragged
//   gain        force per unit drag in force mode (≈ the linear stiffness at the handle, so that
//               the stage roughly follows the pointer): force = gain · (pointer − rest handle)
//   hold        components always prescribed on the stage (e.g. angle 0: fixed-guided)
//   axis        the handle coordinate a displacement drive prescribes: 0 (x) or 1 (y). Only one:
//               the flexures are inextensible, so the other direction is (to first order) not
//               free at all and prescribing both asks for a position the stage cannot reach
//   parasitic   which parasitic motion the readouts report: 'guide' (drop Δx and rotation of a
//               translating stage), 'pivot' (shift of the pivot centre, the body origin) or 'none'
//   view        world window drawn: {x0, y0, x1, y1}
//   drag        the largest drag offset allowed (|d| ≤ drag, in L)
//   pre         (optional) a drive always applied, whatever the drag: the bistable beam's
//               pre-compression (its right clamp driven to x = 2L − δ, y = 0, angle 0)
//   home        (optional) the handle's reference offset from its rest point (L): the drag
//               offset d is taken from rest + home (the bistable beam: its upper stable state)
//   moment      (optional) a small moment on the stage (imperfection: the bistable beam's
//               symmetric path would otherwise go on past the bifurcation, unstable)
//   travel      (optional) [lo, hi]: the drive's range of the axis coordinate's offset in drive
//               mode (the bistable beam: from its upper stable state to the lower one; past them
//               the inextensible beam stiffens without bound and no model can be driven there)
//   bootstrap   (optional) cold solves cannot start this preset from rest (the straight
//               inextensible beam under end shortening has an indeterminate axial force):
//               the page prepares a warm start (bistable.js)

/**
 * @typedef {{x: number, y: number, angle: number}} Pose
 * @typedef {{x0: number, y0: number, x1: number, y1: number}} Box
 * @typedef {{length: number, ei: number, base: {body: number, at: [number, number], angle: number}, tip?: {body: number},
 *   section?: {width: number, thickness: number}, material?: {E: number, yield?: number}}} Flexure  (section, material: physics.js effective())
 * @typedef {object} Preset
 * @property {string} id
 * @property {string} label
 * @property {string} note          one sentence: what it is and what to read
 * @property {{pose: Pose}[]} bodies
 * @property {Box[]} outline
 * @property {Flexure[]} flexures
 * @property {Box[]} ground
 * @property {number} stage
 * @property {[number, number]} handle
 * @property {number} gain
 * @property {{angle?: number}} hold
 * @property {0 | 1} axis
 * @property {'guide' | 'pivot' | 'none' | 'bistable'} parasitic
 * @property {Box} view
 * @property {number} drag
 * @property {[number, number]} start   the initial drag offset
 * @property {{body: number, at: [number, number], x?: number, y?: number, angle?: number}} [pre]
 * @property {[number, number]} [home]
 * @property {boolean} [bootstrap]
 * @property {[number, number]} [travel]  drive mode: the range of d[axis] (L)
 * @property {number} [delta]          the bistable beam's pre-compression δ (L)
 * @property {{sway: number}} [preload] an axial preload field on the page (presets whose flexures
 *                                     run along world x): the stage's sway load (EI/L²)
 * @property {number} [moment]         a small moment always applied to the stage (EI/L): an
 *                                     imperfection that picks the asymmetric branch
 */

const unit = { length: 1, ei: 1 };
// The bistable beam: two flexures (2L in all) clamped at both ends, the right clamp pushed in by
// DELTA; small-deflection buckled amplitude of the mid-point (mode 1 of the clamped–clamped
// beam of length 2L): sqrt(8 δ L)/π.
const DELTA = 0.1;
export const BISTABLE_AMPLITUDE = 0.2802; // L: the exact elastica's upper stable state (small-deflection sqrt(8 δ L)/π = 0.2847)
const Q = Math.PI / 4;
const H = 0.5 / Math.SQRT2; // cross-axis pivot: the flexures cross at their midpoints, at the origin

/** @type {Preset[]} */
export const PRESETS = [
  {
    id: 'fixed-guided',
    label: 'Fixed-guided beam',
    note: 'One flexure clamped at the wall, its end held at zero rotation (a guide): small-deflection stiffness 12 EI/L³, end shortening (3/5) δ²/L.',
    bodies: [{ pose: { x: 1, y: 0, angle: 0 } }],
    outline: [{ x0: 0, y0: -0.12, x1: 0.14, y1: 0.12 }],
    flexures: [{ ...unit, base: { body: -1, at: [0, 0], angle: 0 }, tip: { body: 0 } }],
    ground: [{ x0: -0.14, y0: -0.25, x1: 0, y1: 0.25 }],
    stage: 0, handle: [0.07, 0], gain: 12, hold: { angle: 0 }, axis: 1, parasitic: 'guide',
    view: { x0: -0.3, y0: -0.65, x1: 1.55, y1: 0.65 }, drag: 0.45, start: [0, 0.15],
    preload: { sway: Math.PI ** 2 },
  },
  {
    id: 'parallelogram',
    label: 'Parallelogram',
    note: 'Two parallel flexures carry a stage: it translates (transverse stiffness 24 EI/L³) with a parasitic drop ≈ (3/5) δ²/L.',
    bodies: [{ pose: { x: 1, y: 0.25, angle: 0 } }],
    outline: [{ x0: 0, y0: -0.34, x1: 0.16, y1: 0.34 }],
    flexures: [
      { ...unit, base: { body: -1, at: [0, 0], angle: 0 }, tip: { body: 0 } },
      { ...unit, base: { body: -1, at: [0, 0.5], angle: 0 }, tip: { body: 0 } },
    ],
    ground: [{ x0: -0.14, y0: -0.15, x1: 0, y1: 0.65 }],
    stage: 0, handle: [0.08, 0], gain: 24, hold: {}, axis: 1, parasitic: 'guide',
    view: { x0: -0.3, y0: -0.6, x1: 1.55, y1: 1.1 }, drag: 0.45, start: [0, 0.15],
    preload: { sway: 2 * Math.PI ** 2 },
  },
  {
    id: 'compound',
    label: 'Parallelograms in series',
    note: 'Two parallelograms in series, both pointing away from the ground (an intermediate body, then the stage): twice the travel, half the stiffness (12 EI/L³), and the drops add ≈ 2 × (3/5)(δ/2)²/L. The folded (compound) design cancels them.',
    bodies: [{ pose: { x: 1, y: 0.25, angle: 0 } }, { pose: { x: 2.12, y: 0.25, angle: 0 } }],
    outline: [{ x0: 0, y0: -0.34, x1: 0.12, y1: 0.34 }, { x0: 0, y0: -0.34, x1: 0.16, y1: 0.34 }],
    flexures: [
      { ...unit, base: { body: -1, at: [0, 0], angle: 0 }, tip: { body: 0 } },
      { ...unit, base: { body: -1, at: [0, 0.5], angle: 0 }, tip: { body: 0 } },
      { ...unit, base: { body: 0, at: [0.12, -0.25], angle: 0 }, tip: { body: 1 } },
      { ...unit, base: { body: 0, at: [0.12, 0.25], angle: 0 }, tip: { body: 1 } },
    ],
    ground: [{ x0: -0.14, y0: -0.15, x1: 0, y1: 0.65 }],
    stage: 1, handle: [0.08, 0], gain: 12, hold: {}, axis: 1, parasitic: 'guide',
    view: { x0: -0.3, y0: -0.85, x1: 2.5, y1: 1.35 }, drag: 0.75, start: [0, 0.12],
    preload: { sway: 2 * Math.PI ** 2 },
  },
  {
    id: 'folded',
    label: 'Compound (folded) parallelogram',
    note: 'The outer parallelogram carries an intermediate body away from the ground, the inner one folds back from it to the stage: 12 EI/L³ like two in series, but the intermediate body\u2019s drop and the stage\u2019s pull towards it cancel, so the stage moves straight (Δx ≈ 0 to first order in δ²).',
    bodies: [{ pose: { x: 1, y: 0, angle: 0 } }, { pose: { x: 0, y: 0, angle: 0 } }],
    outline: [{ x0: 0, y0: -1.05, x1: 0.12, y1: 1.05 }, { x0: -0.16, y0: -0.32, x1: 0, y1: 0.32 }],
    flexures: [
      { ...unit, base: { body: -1, at: [0, -0.95], angle: 0 }, tip: { body: 0 } },
      { ...unit, base: { body: -1, at: [0, 0.95], angle: 0 }, tip: { body: 0 } },
      { ...unit, base: { body: 0, at: [0, -0.25], angle: Math.PI }, tip: { body: 1 } },
      { ...unit, base: { body: 0, at: [0, 0.25], angle: Math.PI }, tip: { body: 1 } },
    ],
    ground: [{ x0: -0.14, y0: 0.82, x1: 0, y1: 1.1 }, { x0: -0.14, y0: -1.1, x1: 0, y1: -0.82 }],
    stage: 1, handle: [-0.08, 0], gain: 12, hold: {}, axis: 1, parasitic: 'guide',
    view: { x0: -0.75, y0: -1.45, x1: 1.65, y1: 1.45 }, drag: 0.45, start: [0, 0.12],
    preload: { sway: 2 * Math.PI ** 2 },
  },
  {
    id: 'cross-axis',
    label: 'Cross-axis pivot',
    note: 'Two flexures crossing at their midpoints at ±45° hold a plate: it rotates about the crossing point (2 EI/L) with a small centre shift.',
    bodies: [{ pose: { x: 0, y: 0, angle: 0 } }],
    outline: [{ x0: -0.6, y0: H, x1: 0.6, y1: H + 0.14 }],
    flexures: [
      { ...unit, base: { body: -1, at: [-H, -H], angle: Q }, tip: { body: 0 } },
      { ...unit, base: { body: -1, at: [H, -H], angle: 3 * Q }, tip: { body: 0 } },
    ],
    ground: [{ x0: -0.6, y0: -H - 0.14, x1: 0.6, y1: -H }],
    stage: 0, handle: [0, H + 0.07], gain: 2 / (H + 0.07) ** 2, hold: {}, axis: 0, parasitic: 'pivot',
    view: { x0: -1.0, y0: -0.6, x1: 1.0, y1: 1.0 }, drag: 0.35, start: [-0.1, 0],
  },
  {
    id: 'four-bar',
    label: 'Compliant four-bar',
    note: 'Two links on short flexural pivots (0.1 L) at the ground and at the coupler: a lumped-compliance four-bar; the coupler swings and tilts.',
    bodies: [
      { pose: { x: 0, y: 0.1, angle: Math.PI / 2 } },          // crank, along its length
      { pose: { x: 1.2, y: 0.1, angle: Math.PI / 2 } },        // rocker
      { pose: { x: 0.6, y: 0.85, angle: Math.atan2(-0.3, 1.2) } }, // coupler
    ],
    outline: [
      { x0: 0, y0: -0.04, x1: 0.8, y1: 0.04 },
      { x0: 0, y0: -0.04, x1: 0.5, y1: 0.04 },
      { x0: -0.62, y0: -0.05, x1: 0.62, y1: 0.05 },
    ],
    flexures: [
      { length: 0.1, ei: 1, base: { body: -1, at: [0, 0], angle: Math.PI / 2 }, tip: { body: 0 } },
      { length: 0.1, ei: 1, base: { body: -1, at: [1.2, 0], angle: Math.PI / 2 }, tip: { body: 1 } },
      { length: 0.1, ei: 1, base: { body: 0, at: [0.8, 0], angle: 0 }, tip: { body: 2 } },
      { length: 0.1, ei: 1, base: { body: 1, at: [0.5, 0], angle: 0 }, tip: { body: 2 } },
    ],
    ground: [{ x0: -0.25, y0: -0.14, x1: 1.45, y1: 0 }],
    stage: 2, handle: [0, 0], gain: 80, hold: {}, axis: 0, parasitic: 'none',
    view: { x0: -0.75, y0: -0.3, x1: 1.95, y1: 1.35 }, drag: 0.5, start: [0.15, 0],
  },
  {
    id: 'bistable',
    label: 'Bistable beam',
    note: `A clamped–clamped beam (two flexures, 2L) pre-compressed by δ = ${DELTA} L buckles up; driving its middle down passes through the S-shaped (second-mode) snap region with negative stiffness to the lower stable state. Force control would snap.`,
    bodies: [{ pose: { x: 1, y: 0, angle: 0 } }, { pose: { x: 2, y: 0, angle: 0 } }],
    outline: [{ x0: -0.05, y0: -0.05, x1: 0.05, y1: 0.05 }, { x0: 0, y0: -0.2, x1: 0.14, y1: 0.2 }],
    flexures: [
      { ...unit, base: { body: -1, at: [0, 0], angle: 0 }, tip: { body: 0 } },
      { ...unit, base: { body: 0, at: [0, 0], angle: 0 }, tip: { body: 1 } },
    ],
    ground: [{ x0: -0.14, y0: -0.25, x1: 0, y1: 0.25 }],
    stage: 0, handle: [0, 0], gain: 15, hold: {}, axis: 1, parasitic: 'bistable',
    view: { x0: -0.3, y0: -0.75, x1: 2.35, y1: 0.75 }, drag: 2 * BISTABLE_AMPLITUDE + 0.05, start: [0, 0],
    pre: { body: 1, at: [0, 0], x: 2 - DELTA, y: 0, angle: 0 }, home: [0, BISTABLE_AMPLITUDE], bootstrap: true, delta: DELTA, moment: 0.01,
    travel: [-2 * BISTABLE_AMPLITUDE, 0],
  },
];

/** The drag offset d kept within the preset's drive travel in drive mode. @returns {[number, number]} */
export function inTravel(/** @type {Preset} */ p, /** @type {string} */ mode, /** @type {number[]} */ d) {
  const out = /** @type {[number, number]} */ ([d[0], d[1]]);
  if (mode === 'drive' && p.travel) out[p.axis] = Math.min(p.travel[1], Math.max(p.travel[0], out[p.axis]));
  return out;
}

/** @param {string} id */
export const presetById = (id) => PRESETS.find((p) => p.id === id);

/** A body point (body frame) in the world at the body's pose. @returns {[number, number]} */
export function worldPoint(/** @type {Pose} */ pose, /** @type {[number, number]} */ at) {
  const c = Math.cos(pose.angle), s = Math.sin(pose.angle);
  return [pose.x + c * at[0] - s * at[1], pose.y + s * at[0] + c * at[1]];
}

/** The handle's rest position in the world. */
export function restHandle(/** @type {Preset} */ p) {
  const w = worldPoint(p.bodies[p.stage].pose, p.handle);
  return /** @type {[number, number]} */ (p.home ? [w[0] + p.home[0], w[1] + p.home[1]] : w);
}
