// @ts-check
// What <flexlab-view> says about its drawing besides the shapes: the models on another
// equilibrium branch than the exact one (tables.js's rule, the main page's), a dragged handle
// held at a fold of the equilibrium path, and compliance ellipses too large for the view,
// drawn clipped and labelled instead of as a line across it.
import { otherBranch, restTip } from '../tables.js';

/** An ellipse's semi-axis is at most this fraction of the view's width (else clipped, labelled). */
export const ELLIPSE_MAX = 0.22;

/**
 * The drawn semi-axes of a probe's compliance ellipse (world units) and whether it was clipped.
 * @param {{ major: number, minor: number }} e  the ellipse (compliances, non-dimensional)
 * @param {number} scale  world length per unit compliance @param {number} width  the view's world width
 * @param {number} k  world units per CSS px
 */
export function ellipseAxes(e, scale, width, k) {
  const cap = ELLIPSE_MAX * width;
  const a = Math.abs(e.major) * scale, c = Math.abs(e.minor) * scale;
  const clipped = !(a <= cap);
  const f = clipped ? cap / a : 1;
  return { rx: clipped ? cap : a, ry: Math.min(Math.max(c * f, 0.6 * k), cap), clipped };
}

/**
 * Labels of the shown models whose equilibrium is on another branch than the exact model's
 * (the exact one drawn, the chain's rest pose for the rule); none without an exact result.
 * @param {{ key: string, id: string, label: string }[]} models @param {Record<string, any>} nd
 * @param {any} mech  the non-dimensional mechanism
 */
export function offBranch(models, nd, mech) {
  const ex = models.find((m) => m.id === 'exact' && nd[m.key]);
  if (!ex) return [];
  const rest = restTip(mech);
  return models.filter((m) => m !== ex && nd[m.key] && otherBranch(nd[m.key], nd[ex.key], rest)).map((m) => m.label);
}

/**
 * The element's status line: a handle held at a fold (`fold`: the tracked model's label, or
 * null), models on another branch, clipped ellipses.
 * @param {string | null} fold @param {string[]} branch @param {boolean} clipped @param {string} ref
 */
export function statusText(fold, branch, clipped, ref) {
  const out = [];
  if (fold) out.push(`Past a fold of ${fold}: no equilibrium reaches the pointer; the handle stays at the nearest.`);
  if (branch.length) out.push(`≠ ${branch.join(', ')}: on another branch than ${ref}.`);
  if (clipped) out.push('Ellipse off scale (near a fold): clipped, dashed, with its value.');
  return out.join(' ');
}

/**
 * Mark the readout rows (tr[data-model]) of the models on another branch: "≠" after the name.
 * @param {HTMLElement} readout @param {{ key: string, label: string }[]} models @param {string[]} branch
 */
export function markBranchRows(readout, models, branch) {
  for (const tr of readout.querySelectorAll('tbody tr')) {
    const m = models.find((q) => q.key === /** @type {HTMLElement} */ (tr).dataset.model);
    if (!m || !branch.includes(m.label) || !tr.firstElementChild) continue;
    tr.classList.add('branch');
    tr.firstElementChild.textContent = `${m.label} ≠`;
    tr.setAttribute('title', 'on another branch than exact');
  }
}
