// @ts-check
// theme="auto" (the default): light or dark as the host page looks, not only as the system
// setting. The element takes the first opaque background among its ancestors (luminance < 0.35:
// dark); a page that paints none is as its root's color-scheme says (dark only: dark; "light
// dark": the system setting; none: light, the browser's white canvas). So a light-only host
// (Sphinx alabaster) stays light under a dark system setting, and the common theme switches
// (furo body[data-theme], Docusaurus html[data-theme], JupyterLab body[data-jp-theme-light],
// VitePress html.dark, MkDocs Material body[data-md-color-scheme]) are followed through the
// background they set. Re-checked when the root's or body's attributes change and when the
// system setting changes (one observer for every element of the page).

/** Relative luminance (0 black … 1 white) of a computed rgb()/rgba() colour, or null when (nearly) transparent. */
function luminance(css) {
  const v = (css.match(/[\d.]+/g) ?? []).map(Number);
  if (v.length < 3 || (v.length >= 4 && v[3] < 0.5)) return null;
  const [r, g, b] = v.slice(0, 3).map((x) => {
    const c = x / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  });
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

/**
 * 'light' or 'dark': how the page behind `el` looks.
 * @param {Element} el
 * @returns {'light' | 'dark'}
 */
export function hostScheme(el) {
  /** @type {Element | null} */
  let p = el.parentElement ?? /** @type {any} */ (el.getRootNode()).host ?? null;
  while (p) {
    const l = luminance(getComputedStyle(p).backgroundColor);
    if (l != null) return l < 0.35 ? 'dark' : 'light';
    p = p.parentElement ?? /** @type {any} */ (p.getRootNode()).host ?? null;
  }
  const cs = getComputedStyle(document.documentElement).colorScheme || '';
  if (/dark/.test(cs) && !/light/.test(cs)) return 'dark';
  if (/dark/.test(cs)) return matchMedia('(prefers-color-scheme: dark)').matches ? 'dark' : 'light';
  return 'light';
}

/** @type {Set<{ themeChanged: () => void }>} */
const watchers = new Set();
let observing = false;

function notify() {
  for (const w of watchers) w.themeChanged();
}

/**
 * Call `w.themeChanged()` whenever the host's theme may have changed; returns the unwatch.
 * @param {{ themeChanged: () => void }} w
 */
export function watchHostTheme(w) {
  watchers.add(w);
  if (!observing) {
    observing = true;
    const mo = new MutationObserver(() => requestAnimationFrame(notify));
    const opts = { attributes: true, attributeFilter: ['class', 'style', 'data-theme', 'data-jp-theme-light', 'data-jp-theme-name', 'data-md-color-scheme', 'data-bs-theme'] };
    mo.observe(document.documentElement, opts);
    const body = () => document.body && mo.observe(document.body, opts);
    if (document.body) body();
    else addEventListener('DOMContentLoaded', body, { once: true });
    matchMedia('(prefers-color-scheme: dark)').addEventListener('change', notify);
  }
  return () => watchers.delete(w);
}
