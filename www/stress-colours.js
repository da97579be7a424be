// @ts-check
// The stress colour map shared by the pages that colour flexures by their bending stress:
// viridis (matplotlib's, colour-blind safe), a "nice" top of the scale and the colour bar's
// markup (the main page's legend classes: .stress-legend-title, .stress-bar-wrap, .stress-bar,
// .stress-yield, .stress-ticks). No DOM access, no page state; the main page (app/stress.js) and
// the mechanisms page import it.

/** viridis (matplotlib), nine stops */
export const VIRIDIS = ['#440154', '#472d7b', '#3b528b', '#2c728e', '#21918c', '#28ae80', '#5ec962', '#addc30', '#fde725'];

/** @param {number} t in [0, 1] @returns {string} */
export function viridis(t) {
  const u = Math.min(1, Math.max(0, t)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(u));
  const f = u - i;
  const a = VIRIDIS[i], b = VIRIDIS[i + 1];
  const c = (/** @type {number} */ k) => Math.round(parseInt(a.slice(k, k + 2), 16) * (1 - f) + parseInt(b.slice(k, k + 2), 16) * f);
  return `rgb(${c(1)}, ${c(3)}, ${c(5)})`;
}

/** @param {number} v @returns {number} 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8 × 10ⁿ at or above v (0 for v ≤ 0) */
export function niceCeil(v) {
  if (!(v > 0) || !Number.isFinite(v)) return 0;
  const e = 10 ** Math.floor(Math.log10(v));
  for (const f of [1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10]) if (f * e >= v * (1 - 1e-12)) return f * e;
  return 10 * e;
}

/** @param {number} t */
const tickText = (t) => (t !== 0 && (t >= 1e5 || t < 1e-3) ? t.toExponential(1).replace('e+', 'e') : String(Number(t.toPrecision(3))));

/**
 * The colour bar's inner HTML. scale: {ratio: |σ|/σy (true) or |σ| in `unit`, top: the value at
 * the yellow end, unit}. The yield is marked at 1 on a ratio scale.
 * @param {{ratio: boolean, top: number, unit: string}} scale
 */
export function legendHTML(scale) {
  const ticks = scale.ratio && scale.top > 1 ? [0, 1, scale.top] : [0, scale.top / 2, scale.top];
  const grad = `linear-gradient(to right, ${VIRIDIS.join(', ')})`;
  const yieldAt = scale.ratio ? (1 / scale.top) * 100 : null;
  const label = scale.ratio ? '|σ| / σ<sub>y</sub>' : `|σ| [${scale.unit}]`;
  return `<span class="stress-legend-title">${label}</span>` +
    `<span class="stress-bar-wrap"><span class="stress-bar" style="background: ${grad}"></span>` +
    (yieldAt != null ? `<span class="stress-yield" style="left: ${yieldAt}%" title="yield"></span>` : '') +
    `<span class="stress-ticks">${ticks.map((t) => `<span style="left: ${(t / scale.top) * 100}%">${tickText(t)}${scale.ratio && t === 1 ? ' = yield' : ''}</span>`).join('')}</span></span>`;
}

/** The colour bar's accessible name. @param {{ratio: boolean, top: number, unit: string}} scale */
export const legendLabel = (scale) => `Stress colour scale: ${scale.ratio ? '|σ|/σy' : `|σ| in ${scale.unit}`} from 0 to ${Number(scale.top.toPrecision(3))}, dark blue to yellow`;
