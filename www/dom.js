// @ts-check
// DOM and number-formatting helpers shared by the pages (main, rig, analysis).

/** The element with this id (the pages' ids are fixed: see the HTML). @returns {any} */
export const $ = (/** @type {string} */ id) => document.getElementById(id);

// DOM writes only when the value changes: an unchanged write is still a mutation (style,
// layout, paint, and for form controls Chromium's autofill re-scans every field of the page)
export const setText = (/** @type {Element} */ e, /** @type {string} */ t) => {
  if (e.textContent !== t) e.textContent = t;
};
export const setAttr = (/** @type {Element} */ e, /** @type {string} */ k, /** @type {string} */ v) => {
  if (e.getAttribute(k) !== v) e.setAttribute(k, v);
};
export const setProp = (/** @type {any} */ e, /** @type {string} */ k, /** @type {any} */ v) => {
  if (e[k] !== v) e[k] = v;
};

/** `v` with `d` decimals and a true minus sign; '–' when not finite (rig and analysis pages). */
export function fixed(/** @type {number} */ v, d = 2) {
  if (!Number.isFinite(v)) return '–';
  return v.toFixed(d).replace('-', '−');
}
