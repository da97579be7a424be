// @ts-check
// The page state in the URL hash: encode / decode / validate. No DOM, no mechanics.
//
// Hash: "#s1=" + base64url(UTF-8 JSON of { ui, seed }), where `ui` is the page's whole UI state
// (app.js defaultUi(): scenario, model toggles, units, view window and scales, theme …) and
// `seed` the generalised coordinates of each model's shown equilibrium ({ exact: [q…], … }),
// so that a fresh tab warm-starts from the same branch and redraws exactly the same picture
// (a flexure past a fold has more than one stable shape under the same load).
// Anything read from a URL is hostile until checked: decodeHash() throws an Error with a plain
// message for anything the page cannot hold, and never returns a half-valid state.
import { normaliseMech } from './mechanism.js';

export const HASH_PREFIX = 's1=';
export const MAX_HASH_CHARS = 200000;
const MAX_ITEMS = 64; // segments, loads, probes, routing points
const MAX_Q = 4096;
const THEMES = ['auto', 'light', 'dark'];

// ---------------------------------------------------------------- base64url (UTF-8)

export function toBase64Url(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

export function fromBase64Url(s) {
  if (!/^[A-Za-z0-9_-]*$/.test(s)) throw new Error('the link is damaged (characters that are not base64url)');
  const b64 = s.replace(/-/g, '+').replace(/_/g, '/') + '==='.slice((s.length + 3) % 4);
  let bin;
  try {
    bin = atob(b64);
  } catch {
    throw new Error('the link is damaged (not valid base64url)');
  }
  const bytes = Uint8Array.from(bin, (c) => c.charCodeAt(0));
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new Error('the link is damaged (not UTF-8 text)');
  }
}

// ---------------------------------------------------------------- checks

const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const finite = (v) => typeof v === 'number' && Number.isFinite(v);

function positive(v, path, max = 1e9) {
  if (!finite(v) || !(v > 0) || v > max) throw new Error(`${path}: must be a positive number up to ${max}, got ${JSON.stringify(v)}`);
  return v;
}

/** Every number in a mechanism finite, lengths and EI positive, tension ≥ 0, sizes bounded. */
function checkMech(m) {
  for (const k of ['segments', 'loads', 'probes']) {
    if (m[k].length > MAX_ITEMS) throw new Error(`mech.${k}: at most ${MAX_ITEMS} allowed in a link, got ${m[k].length}`);
  }
  if (m.tendon && m.tendon.route.length > MAX_ITEMS) throw new Error(`mech.tendon.route: at most ${MAX_ITEMS} points`);
  const walk = (v, path) => {
    if (typeof v === 'number' && !Number.isFinite(v)) throw new Error(`${path}: must be a finite number`);
    if (v && typeof v === 'object') for (const [k, x] of Object.entries(v)) walk(x, Array.isArray(v) ? `${path}[${k}]` : `${path}.${k}`);
  };
  walk(m, 'mech');
  m.segments.forEach((s, i) => {
    const b = s.flexure ?? s.rigid;
    positive(b.length, `mech.segments[${i}].${s.flexure ? 'flexure' : 'rigid'}.length`, 1e6);
    if (s.flexure) positive(s.flexure.ei, `mech.segments[${i}].flexure.ei`, 1e12);
  });
  if (m.tendon && !(m.tendon.tension >= 0)) throw new Error('mech.tendon.tension: must be ≥ 0');
}

/** The section and material of a link: from 'ei' | 'section', positive sizes and modulus. */
function checkStiffness(st, d) {
  if (!isObj(st)) throw new Error('stiffness: must be an object');
  const out = { ...d };
  if ('from' in st) {
    if (st.from !== 'ei' && st.from !== 'section') throw new Error(`stiffness.from: must be "ei" or "section", got ${JSON.stringify(st.from)}`);
    out.from = st.from;
  }
  for (const k of ['width', 'thickness', 'E']) if (k in st) out[k] = positive(st[k], `stiffness.${k}`, 1e15);
  for (const k of ['yield', 'density']) if (k in st) out[k] = st[k] === null ? null : positive(st[k], `stiffness.${k}`, 1e15);
  if ('material' in st) {
    if (typeof st.material !== 'string' || !/^[a-z0-9_]{1,32}$/.test(st.material)) throw new Error('stiffness.material: must be a material key');
    out.material = st.material;
  }
  return out;
}

function checkWorld(w) {
  if (!isObj(w) || !['x0', 'x1', 'y0', 'y1'].every((k) => finite(w[k]))) throw new Error('world: must be {x0, x1, y0, y1} (finite numbers)');
  const W = w.x1 - w.x0, H = w.y1 - w.y0;
  if (!(W > 1e-6 && H > 1e-6 && W < 1e7 && H < 1e7)) throw new Error('world: empty or absurd window');
  return { x0: w.x0, x1: w.x1, y0: w.y0, y1: w.y1 };
}

/**
 * A decoded object -> { ui, notes } with every field checked, missing ones from `defaults`.
 * `known` = { presets: [ids], units: [ids], models: [ids] }. Throws Error(message).
 */
export function sanitiseUi(obj, defaults, known) {
  if (!isObj(obj)) throw new Error('the state must be a JSON object');
  const notes = [];
  const ui = structuredClone(defaults);
  if (obj.v !== undefined && obj.v !== 1) throw new Error(`state version ${JSON.stringify(obj.v)} is not one this page understands (1)`);
  for (const k of Object.keys(obj)) if (!(k in defaults)) notes.push(`unknown field "${k}" ignored`);
  if ('preset' in obj) {
    if (obj.preset !== null && !known.presets.includes(obj.preset)) notes.push(`unknown preset ${JSON.stringify(obj.preset)} ignored`);
    else ui.preset = obj.preset;
  }
  if ('units' in obj) {
    if (!known.units.includes(obj.units)) throw new Error(`units: must be one of ${known.units.join(', ')}, got ${JSON.stringify(obj.units)}`);
    ui.units = obj.units;
  }
  if ('mech' in obj) {
    const { mech } = normaliseMech(obj.mech);
    checkMech(mech);
    ui.mech = mech;
  }
  if ('visible' in obj) {
    if (!isObj(obj.visible)) throw new Error('visible: must be an object {model: true|false}');
    for (const id of known.models) if (id in obj.visible) ui.visible[id] = obj.visible[id] === true;
  }
  for (const k of ['ellipseScale', 'forceScale', 'forceStep', 'tensionMax']) if (k in obj) ui[k] = positive(obj[k], k);
  if ('world' in obj) ui.world = checkWorld(obj.world);
  if ('selected' in obj) {
    if (!Number.isInteger(obj.selected) || obj.selected < 0 || obj.selected > 4 * MAX_ITEMS) throw new Error('selected: must be a small integer ≥ 0');
    ui.selected = obj.selected;
  }
  if ('editPoints' in obj) ui.editPoints = obj.editPoints === true;
  if ('theme' in obj) {
    if (!THEMES.includes(obj.theme)) notes.push(`unknown theme ${JSON.stringify(obj.theme)} ignored`);
    else ui.theme = obj.theme;
  }
  if ('modelOptions' in obj) {
    const mo = obj.modelOptions;
    if (!isObj(mo)) throw new Error('modelOptions: must be an object');
    const int = (v, lo, hi, what) => {
      if (!Number.isInteger(v) || v < lo || v > hi) throw new Error(`${what}: must be a whole number from ${lo} to ${hi}`);
      return v;
    };
    ui.modelOptions = structuredClone(defaults.modelOptions);
    if (isObj(mo.scm) && 'modes' in mo.scm) ui.modelOptions.scm.modes = int(mo.scm.modes, 1, 12, 'modelOptions.scm.modes');
    if (isObj(mo.fem) && 'elements' in mo.fem) ui.modelOptions.fem.elements = int(mo.fem.elements, 1, 256, 'modelOptions.fem.elements');
  }
  if ('ellipses' in obj) {
    if (!['true', 'sqrt', 'off'].includes(obj.ellipses)) notes.push(`unknown ellipse display ${JSON.stringify(obj.ellipses)} ignored`);
    else ui.ellipses = obj.ellipses;
  }
  if ('stiffness' in obj) ui.stiffness = checkStiffness(obj.stiffness, defaults.stiffness);
  if ('stressColour' in obj) ui.stressColour = obj.stressColour === true;
  if ('vibration' in obj) ui.vibration = obj.vibration === true;
  if ('profileFlexure' in obj) {
    if (!Number.isInteger(obj.profileFlexure) || obj.profileFlexure < 0 || obj.profileFlexure >= MAX_ITEMS) throw new Error('profileFlexure: must be a small integer ≥ 0');
    ui.profileFlexure = obj.profileFlexure;
  }
  if ('plots' in obj) {
    if (!isObj(obj.plots)) throw new Error('plots: must be an object');
    ui.plots = { ...defaults.plots };
    if ('open' in obj.plots) ui.plots.open = obj.plots.open === true;
    if ('lambdaMax' in obj.plots) {
      const v = obj.plots.lambdaMax;
      if (!finite(v) || v < 1 || v > 4) throw new Error('plots.lambdaMax: must be a number in [1, 4]');
      ui.plots.lambdaMax = v;
    }
  }
  return { ui, notes };
}

/** seed = { model: [q…] } -> checked copy (unknown models and bad vectors dropped). */
export function sanitiseSeed(seed, models) {
  const out = {};
  if (!isObj(seed)) return out;
  for (const id of models) {
    const q = seed[id];
    if (Array.isArray(q) && q.length > 0 && q.length <= MAX_Q && q.every(finite)) out[id] = [...q];
  }
  return out;
}

// ---------------------------------------------------------------- hash text

const round = (v) => (Number.isFinite(v) ? Number(v.toPrecision(10)) : v);

/** { ui, seed } -> "s1=…" (without "#"). Returns null if the state holds a non-finite number. */
export function encodeState(ui, seed = {}) {
  let bad = false;
  const json = JSON.stringify({ ui, seed: Object.fromEntries(Object.entries(seed).map(([k, q]) => [k, q.map(round)])) }, (k, v) => {
    if (typeof v === 'number' && !Number.isFinite(v)) bad = true;
    return v;
  });
  return bad ? null : HASH_PREFIX + toBase64Url(json);
}

/**
 * location.hash -> null (no state in it) or { ui, seed, notes }; throws Error(message) for a
 * hash that claims to hold a state but does not hold a valid one.
 */
export function decodeHash(hash, defaults, known) {
  const h = String(hash ?? '').replace(/^#/, '');
  if (h === '') return null;
  if (h.length > MAX_HASH_CHARS) throw new Error(`the link is too long (${h.length} characters)`);
  if (!h.startsWith(HASH_PREFIX)) {
    if (/^s\d+=/.test(h)) throw new Error('the link was made by a different version of Flexlab');
    throw new Error('the link does not hold a Flexlab state (expected "#s1=…")');
  }
  const text = fromBase64Url(h.slice(HASH_PREFIX.length));
  let obj;
  try {
    obj = JSON.parse(text);
  } catch (e) {
    throw new Error(`the link is damaged (${e.message})`);
  }
  if (!isObj(obj) || !isObj(obj.ui)) throw new Error('the link is damaged (no "ui" object)');
  const { ui, notes } = sanitiseUi(obj.ui, defaults, known);
  return { ui, seed: sanitiseSeed(obj.seed, known.models), notes };
}
