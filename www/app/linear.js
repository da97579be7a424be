// @ts-check
// Linear (small-deflection) beam theory beside the large-deflection models, switched in the
// legend: for one flexure clamped at the base under a tip force and moment, the
// Euler–Bernoulli cantilever
//   w(s) = P s² (3L − s) / 6EI + M s² / 2EI,   w(L) = PL³/3EI + ML²/2EI,
// P the force across the clamp's axis (the axial part does nothing in linear theory), drawn
// over the shapes (thin, grey, dotted) and, on the deflection plot, the line δ = λ w(L).
import { $ } from '../dom.js';
import { toDisplay } from '../units.js';
import { rt, state, ui } from './state.js';
import * as M from '../mechanism.js';

const NS = 'http://www.w3.org/2000/svg';
let on = false;
/** Is the linear-theory overlay shown? */
export const linearOn = () => on;

/**
 * The linear theory of the mechanism, non-dimensional, or null where it has no closed form
 * here (more than one segment, a rigid one, a tendon, a load not at the tip).
 * @param {any} mm a mechanism (mechanism.js)
 * @returns {{ L: number, ei: number, P: number, M: number, tip: number, shape: (n: number) => number[][] } | null}
 */
export function linearTheory(mm) {
  if (!mm || mm.segments.length !== 1 || !mm.segments[0].flexure || (mm.tendon?.tension ?? 0) > 0) return null;
  const loads = mm.loads.filter((l) => l.force[0] || l.force[1] || l.moment);
  if (loads.some((l) => l.segment !== 0 || l.at[0] !== 0 || l.at[1] !== 0)) return null;
  const st = ui().stiffness;
  const f = mm.segments[0].flexure;
  const ei = st.from === 'section' ? (st.E * st.width * st.thickness ** 3) / 12 : f.ei;
  const L = f.length;
  if (!(ei > 0 && L > 0 && Number.isFinite(ei))) return null;
  const b = mm.base, c = Math.cos(b.angle), s = Math.sin(b.angle);
  const fx = loads.reduce((a, l) => a + l.force[0], 0), fy = loads.reduce((a, l) => a + l.force[1], 0);
  const M = loads.reduce((a, l) => a + l.moment, 0);
  const P = -fx * s + fy * c;
  const w = (x) => (P * x * x * (3 * L - x)) / (6 * ei) + (M * x * x) / (2 * ei);
  return {
    L, ei, P, M,
    tip: w(L),
    shape: (n) => Array.from({ length: n + 1 }, (_, i) => {
      const x = (i / n) * L;
      return [b.x + x * c - w(x) * s, b.y + x * s + w(x) * c];
    }),
  };
}

/**
 * The deflection plot's line: |w(L)| at λ = 1 in display length units, when the plot is of the
 * tip (the selected pad); else null.
 * @param {any} mm
 */
export function linearPlotLine(mm) {
  if (!on || !mm) return null;
  const pads = M.padList(mm);
  const pt = pads[Math.min(ui().selected, pads.length - 1)]?.point;
  if (!pt || pt.segment !== 0 || pt.at[0] !== 0 || pt.at[1] !== 0) return null;
  const lt = linearTheory(mm);
  if (!lt || !(lt.P || lt.M)) return null;
  return { y1: Math.abs(toDisplay(state.sys, 'length', lt.tip)), label: lt.M && !lt.P ? 'linear: ML²/2EI' : lt.P && !lt.M ? 'linear: FL³/3EI' : 'linear: FL³/3EI + ML²/2EI' };
}

let path = /** @type {SVGPathElement | null} */ (null);

/** Draw (or hide) the small-deflection shape over the drawing. @param {any} mm */
export function renderLinear(mm) {
  const lt = on ? linearTheory(mm) : null;
  if (!path && !lt) return;
  if (!path) {
    path = /** @type {SVGPathElement} */ (document.createElementNS(NS, 'path'));
    path.setAttribute('class', 'linear-shape');
    path.setAttribute('data-testid', 'linear-shape');
    rt.view.overlay.append(path);
  }
  if (!lt) {
    path.setAttribute('d', '');
    path.style.display = 'none';
    return;
  }
  path.style.display = '';
  const pts = lt.shape(48).map(([x, y]) => rt.view.toView(x, y));
  path.setAttribute('d', `M${pts.map((p) => `${p[0].toFixed(2)},${p[1].toFixed(2)}`).join('L')}`);
  path.dataset.tip = String(lt.tip);
}

/** The legend's switch. @param {() => void} redraw */
export function buildLinearToggle(redraw) {
  const label = document.createElement('label');
  label.className = 'legend-item linear-item';
  label.title = 'Linear (small-deflection) beam theory: w(s) = Fs²(3L − s)/6EI + Ms²/2EI for one flexure under a tip load, and δ = FL³/3EI + ML²/2EI on the deflection plot';
  label.innerHTML =
    '<input type="checkbox" id="toggle-linear" data-testid="toggle-linear">' +
    '<svg class="legend-swatch" viewBox="0 0 32 12" aria-hidden="true"><line x1="1" y1="6" x2="31" y2="6" class="linear-shape"/></svg>' +
    '<span class="legend-label">Linear theory</span>';
  $('legend').appendChild(label);
  const cb = /** @type {HTMLInputElement} */ (label.querySelector('input'));
  cb.addEventListener('change', () => {
    on = cb.checked;
    redraw();
  });
}
