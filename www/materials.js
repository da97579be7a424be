// @ts-check
// The package's material presets for the pages' material pickers: loading them (materials(),
// SI), filling a <select> (plus "custom"), and a source note as HTML with the papers cited by
// author and year (`base` the page holding the reference list: '' on index.html). No page state.
import init, { materials } from './pkg/flexlab.js';
import { wasmModule } from './wasm.js';

/** @typedef {{ key: string, name: string, E: number, yield: number | null, density: number | null, polymer: boolean, source: string }} Material */

/** The presets, or [] when the package cannot load. @returns {Promise<Material[]>} */
export async function loadPresets() {
  try {
    await init({ module_or_path: (await wasmModule()) ?? undefined });
    return /** @type {Material[]} */ (materials());
  } catch {
    return [];
  }
}

/** Fill `sel` with the presets and "custom". @param {HTMLSelectElement} sel @param {Material[]} list */
export function fillMaterialSelect(sel, list) {
  sel.replaceChildren();
  for (const m of [...list, { key: 'custom', name: 'custom (E, σy, ρ below)' }]) {
    const o = document.createElement('option');
    o.value = m.key;
    o.textContent = m.name.replace(/paper (00[12])/g, '[$1]'); // (pages cite papers by author: lecture.test.mjs)
    sel.append(o);
  }
}

/** @param {string} t */
const escapeHtml = (t) => t.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** Plain text as HTML with "paper 001/002" as linked author–year citations. @param {string} text @param {string} base */
export const citeSources = (text, base = '') =>
  escapeHtml(text)
    .replace(/paper 001/g, `<a class="ref" href="${base}#ref-001">Odhner &amp; Dollar 2010</a> [001]`)
    .replace(/paper 002/g, `<a class="ref" href="${base}#ref-002">Bailey, Lusty &amp; Keogh 2018</a> [002]`);
