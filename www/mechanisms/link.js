// @ts-check
// mechanisms.html: the page state in the URL hash, "#m1=" + base64url(UTF-8 JSON of
// {v: 1, preset, mode, d, on, units?, custom?, mat?, mass?, sc?}) (the base64url of ../share.js;
// mat, mass and sc: the section and material, the bodies' masses, the stress colouring). No DOM. Anything read from a
// URL is hostile until checked: decodeLink() throws an Error with a plain message for a hash
// that claims to hold a state but does not hold a valid one, and never returns a half-valid
// state; unknown fields and models are ignored with a note.
import { toBase64Url, fromBase64Url } from '../share.js';
import { parseEditable, customPreset, FieldError } from './editor.js';

export const LINK_PREFIX = 'm1=';
const MAX_CHARS = 20000;

/**
 * @typedef {object} LinkState
 * @property {string} preset
 * @property {'force' | 'drive'} mode
 * @property {[number, number]} d
 * @property {Record<string, boolean>} on
 * @property {'nondim' | 'steel'} [units]
 * @property {any} [custom]   the editor's scenario (preset "custom"): editor.js's editable form
 * @property {{material: string, width: number, thickness: number, E: number, yield: number | null, density: number | null}} [mat]
 *           a section and material for every flexure (physics.js Stiffness, non-dimensional); absent: EI
 * @property {[number, number][]} [mass]  the bodies' [mass kg, inertia kg·m²]; absent: the preset's
 * @property {boolean} [sc]    stress colouring on
 */

const isObj = (/** @type {any} */ v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const finite = (/** @type {any} */ v) => typeof v === 'number' && Number.isFinite(v);
const r10 = (/** @type {number} */ v) => Number(v.toPrecision(10));

/** The state -> "m1=…" (without "#"). */
export function encodeLink(/** @type {LinkState} */ s) {
  const mat = s.mat ? { material: s.mat.material, width: r10(s.mat.width), thickness: r10(s.mat.thickness), E: r10(s.mat.E), yield: s.mat.yield == null ? null : r10(s.mat.yield), density: s.mat.density == null ? null : r10(s.mat.density) } : null;
  return LINK_PREFIX + toBase64Url(JSON.stringify({
    v: 1, ...(s.units && s.units !== 'nondim' ? { units: s.units } : {}), preset: s.preset, mode: s.mode, d: [r10(s.d[0]), r10(s.d[1])], on: s.on,
    ...(s.custom ? { custom: s.custom } : {}), ...(mat ? { mat } : {}), ...(s.mass ? { mass: s.mass.map((b) => [r10(b[0]), r10(b[1])]) } : {}), ...(s.sc ? { sc: true } : {}),
  }));
}

/** The link's section and material, checked (throws Error naming the field). */
function readMat(/** @type {any} */ m) {
  if (!isObj(m)) throw new Error('mat: must be an object {material, width, thickness, E, yield, density}');
  if (typeof m.material !== 'string' || m.material.length > 40) throw new Error('mat.material: must be a material key');
  for (const k of ['width', 'thickness', 'E']) if (!finite(m[k]) || !(m[k] > 0)) throw new Error(`mat.${k}: must be a number > 0`);
  for (const k of ['yield', 'density']) if (m[k] != null && (!finite(m[k]) || !(m[k] > 0))) throw new Error(`mat.${k}: must be a number > 0 or null`);
  return { material: m.material, width: m.width, thickness: m.thickness, E: m.E, yield: m.yield ?? null, density: m.density ?? null };
}

/** The link's body masses, checked. @returns {[number, number][]} */
function readMass(/** @type {any} */ m) {
  if (!Array.isArray(m) || m.length > 64) throw new Error('mass: must be a list of [mass, inertia] per body');
  return m.map((b, i) => {
    if (!Array.isArray(b) || b.length !== 2 || !b.every((v) => finite(v) && v >= 0)) throw new Error(`mass[${i}]: must be [mass, inertia], numbers ≥ 0`);
    return /** @type {[number, number]} */ ([b[0], b[1]]);
  });
}

/**
 * location.hash -> null (no state in it) or {state, notes}. known = {presets: Map id -> drag
 * limit, models: [ids]}. Throws Error(message).
 * @param {string} hash
 * @param {{presets: Map<string, number>, models: string[]}} known
 * @returns {{state: LinkState, notes: string[]} | null}
 */
export function decodeLink(hash, known) {
  const h = String(hash ?? '').replace(/^#/, '');
  if (h === '') return null;
  if (h.length > MAX_CHARS) throw new Error(`the link is too long (${h.length} characters)`);
  if (!h.startsWith(LINK_PREFIX)) {
    if (/^[ms]\d+=/.test(h)) throw new Error('the link was made by a different page or version of Flexlab');
    throw new Error('the link does not hold a state of this page (expected "#m1=…")');
  }
  const text = fromBase64Url(h.slice(LINK_PREFIX.length));
  let o;
  try {
    o = JSON.parse(text);
  } catch (e) {
    throw new Error(`the link is damaged (${e?.message ?? e})`);
  }
  if (!isObj(o)) throw new Error('the link is damaged (not a JSON object)');
  if (o.v !== 1) throw new Error(`state version ${JSON.stringify(o.v)} is not one this page understands (1)`);
  const notes = [];
  for (const k of Object.keys(o)) if (!['v', 'units', 'preset', 'mode', 'd', 'on', 'custom', 'mat', 'mass', 'sc'].includes(k)) notes.push(`unknown field "${k}" ignored`);
  let custom;
  if (o.preset === 'custom') {
    if (!isObj(o.custom)) throw new Error('custom: the edited scenario is missing');
    try {
      custom = parseEditable(JSON.stringify(o.custom));
    } catch (e) {
      throw new Error(e instanceof FieldError ? `custom.${e.message}` : `custom: ${e?.message ?? e}`);
    }
  } else if (typeof o.preset !== 'string' || !known.presets.has(o.preset)) throw new Error(`preset: unknown preset ${JSON.stringify(o.preset)}`);
  if (o.mode !== 'force' && o.mode !== 'drive') throw new Error(`mode: must be "force" or "drive", got ${JSON.stringify(o.mode)}`);
  if (!Array.isArray(o.d) || o.d.length !== 2 || !o.d.every(finite)) throw new Error('d: must be a pair of finite numbers [dx, dy]');
  const lim = custom ? customPreset(custom).drag : /** @type {number} */ (known.presets.get(o.preset));
  const n = Math.hypot(o.d[0], o.d[1]);
  const k = n > lim ? lim / n : 1;
  if (k < 1) notes.push(`the drag offset was cut to the preset's limit (${lim.toFixed(3)} L)`);
  /** @type {Record<string, boolean>} */
  const on = {};
  if (o.on !== undefined) {
    if (!isObj(o.on)) throw new Error('on: must be an object {model: true | false}');
    for (const [id, v] of Object.entries(o.on)) {
      if (!known.models.includes(id)) notes.push(`unknown model "${id}" ignored`);
      else if (typeof v !== 'boolean') throw new Error(`on.${id}: must be true or false`);
      else on[id] = v;
    }
  }
  if (o.units !== undefined && o.units !== 'nondim' && o.units !== 'steel') throw new Error(`units: must be "nondim" or "steel", got ${JSON.stringify(o.units)}`);
  const mat = o.mat !== undefined ? readMat(o.mat) : undefined;
  const mass = o.mass !== undefined ? readMass(o.mass) : undefined;
  if (o.sc !== undefined && typeof o.sc !== 'boolean') throw new Error('sc: must be true or false');
  return { state: { units: o.units ?? 'nondim', preset: o.preset, mode: o.mode, d: [o.d[0] * k, o.d[1] * k], on, ...(custom ? { custom } : {}), ...(mat ? { mat } : {}), ...(mass ? { mass } : {}), ...(o.sc ? { sc: true } : {}) }, notes };
}
