// @ts-check
// The fast paths of `solve` across the wasm boundary (src/bindings/codec.rs): a result rebuilt
// from one array of numbers (`encode` in codec.rs writes them in this order), a well-formed
// scenario and a previous result's warm start read into one array of numbers (`decode` reads
// them). One crossing instead of one per number and field. Strings travel as indices into
// the tables below, set once by the core from its own (the model registry's names).

/** @type {string[]} */ let STATUS = [];
/** @type {string[]} */ let MODELS = [];
/** @type {string[]} */ let KINDS = [];
/** @type {Record<string, number>} */ let MODEL_CODES = {};
// Strict input: the known fields of the scenario, options, base, flexure, rigid, load, point
// and tendon objects (from the core's types); any other key sends a scenario to the generic
// path, which names it.
/** @type {Set<string>[]} */ let FIELDS = [];

/**
 * The string tables and field lists, from the core (called once before the first use).
 * @param {string[]} status @param {string[]} models @param {string[]} kinds @param {string[][]} fields
 */
export function flexlab_tables(status, models, kinds, fields) {
  FIELDS = fields.map((f) => new Set(f));
  STATUS = status;
  MODELS = models;
  KINDS = kinds;
  MODEL_CODES = Object.fromEntries(MODELS.map((m, i) => [m, i]));
}

/**
 * A solve result from `encode`'s numbers.
 * @param {Float64Array} v @param {string | undefined} message
 */
export function flexlab_result(v, message) {
  let o = 0;
  const pose = () => ({ x: v[o++], y: v[o++], angle: v[o++] });
  const shape = () => {
    const n = v[o++];
    const x = new Array(n), y = new Array(n);
    for (let i = 0; i < n; i++) { x[i] = v[o + i]; y[i] = v[o + n + i]; }
    o += 2 * n;
    return { x, y };
  };
  const status = STATUS[v[o++]];
  const model = MODELS[v[o++]];
  const stable = v[o++] === 1;
  const energy = v[o++];
  const iterations = v[o++];
  const segments = new Array(v[o++]);
  for (let i = 0; i < segments.length; i++) {
    const kind = KINDS[v[o++]];
    const start = pose();
    const end = pose();
    const sh = shape();
    let stress = null;
    if (v[o++] === 1) {
      const max = v[o++];
      const at = v[o++];
      stress = { max, at, safety_factor: v[o++] === 1 ? v[o++] : null };
    }
    let profile = null;
    if (v[o++] === 1) {
      const n = v[o++];
      const arr = () => { const a = new Array(n); for (let k = 0; k < n; k++) a[k] = v[o + k]; o += n; return a; };
      const s = arr();
      const curvature = arr();
      const moment = arr();
      profile = { s, curvature, moment, stress: v[o++] === 1 ? arr() : null };
    }
    segments[i] = { kind, start, end, shape: sh, stress, profile };
  }
  const tip = pose();
  const base_moment = v[o++];
  const tip_compliance = [[v[o++], v[o++], v[o++]], [v[o++], v[o++], v[o++]], [v[o++], v[o++], v[o++]]];
  const probes = new Array(v[o++]);
  for (let i = 0; i < probes.length; i++) {
    const position = [v[o++], v[o++]];
    const compliance = [[v[o++], v[o++]], [v[o++], v[o++]]];
    const ellipse = { major: v[o++], minor: v[o++], angle: v[o++] };
    const inextensible = new Array(v[o++]);
    for (let k = 0; k < inextensible.length; k++) inextensible[k] = [v[o++], v[o++]];
    probes[i] = { position, compliance, ellipse, inextensible };
  }
  let tendon = null;
  if (v[o++] === 1) {
    const tension = v[o++];
    const length = v[o++];
    tendon = { tension, length, path: shape() };
  }
  const q = new Array(v[o++]);
  for (let i = 0; i < q.length; i++) q[i] = v[o++];
  return { status, message: message ?? null, model, stable, energy, iterations, segments, tip, base_moment, tip_compliance, probes, tendon, state: { q } };
}

// The code of a scenario's or previous result's `model` (−1: none), or undefined for
// anything else.
/** @param {unknown} m @returns {number | undefined} */
const modelCode = (m) => (m === undefined || m === null ? -1 : typeof m === 'string' && Object.hasOwn(MODEL_CODES, m) ? MODEL_CODES[m] : undefined);

// A well-formed scenario as numbers (see `decode` below for the layout), or null when
// anything in it is unusual (then the generic path reads it, with its error messages). Read
// by name like serde-wasm-bindgen; a segment by its one own key; lists of at most maxItems.
/** @param {any} s @param {number} maxItems @returns {Float64Array | null} */
export function flexlab_flatten(s, maxItems) {
  try {
    const out = [];
    const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
    const [SCENARIO, OPTIONS, BASE, FLEXURE, RIGID, LOAD, POINT, TENDON] = FIELDS;
    /** Only known keys (else the strict generic path names the other one). */
    const only = (o, known) => { for (const k of Object.keys(o)) if (!known.has(k)) throw 0; };
    const num = (v) => { if (typeof v !== 'number') throw 0; out.push(v); };
    const opt = (v) => { if (v === undefined) out.push(0); else { out.push(1); num(v); } };
    const def = (v) => { if (v === undefined) out.push(0); else num(v); };
    const pair = (v) => {
      if (v === undefined) { out.push(0, 0); return; }
      if (!Array.isArray(v) || v.length !== 2) throw 0;
      num(v[0]); num(v[1]);
    };
    const index = (v) => { if (!Number.isSafeInteger(v)) throw 0; out.push(v); };
    const list = (v, each) => {
      if (v === undefined) { out.push(0); return; }
      if (!Array.isArray(v) || v.length > maxItems) throw 0;
      out.push(v.length);
      for (let i = 0; i < v.length; i++) { if (!isObj(v[i])) throw 0; each(v[i]); }
    };
    const point = (p) => { only(p, POINT); index(p.segment); pair(p.at); };
    only(s, SCENARIO);
    const code = modelCode(s.model);
    if (code === undefined) throw 0;
    out.push(code);
    const o = s.options;
    if (o === undefined || o === null) out.push(0);
    else {
      if (!isObj(o)) throw 0;
      only(o, OPTIONS);
      out.push(1);
      opt(o.modes === null ? undefined : o.modes);
      opt(o.elements === null ? undefined : o.elements);
    }
    const b = s.base;
    if (b === undefined || b === null) out.push(0);
    else { if (!isObj(b)) throw 0; only(b, BASE); out.push(1); def(b.x); def(b.y); def(b.angle); }
    if (s.segments === undefined) throw 0;
    // Gravity (the flexures' weight): the generic path.
    if (s.gravity !== undefined && s.gravity !== null) throw 0;
    list(s.segments, (g) => {
      const keys = Object.keys(g);
      if (keys.length !== 1) throw 0;
      const body = g[keys[0]];
      if (!isObj(body)) throw 0;
      if (keys[0] === 'flexure') {
        // A section, material or mass (instead of, or beside, ei): the generic path.
        if (body.section !== undefined || body.material !== undefined
          || body.mass_per_length !== undefined) throw 0;
        only(body, FLEXURE);
        out.push(0); num(body.length); num(body.ei);
      }
      else if (keys[0] === 'rigid') { only(body, RIGID); out.push(1); num(body.length); def(body.angle); }
      else throw 0;
    });
    list(s.loads, (l) => { only(l, LOAD); index(l.segment); pair(l.at); pair(l.force); def(l.moment); });
    list(s.probes, point);
    const t = s.tendon;
    if (t === undefined || t === null) out.push(0);
    else {
      if (!isObj(t) || t.route === undefined) throw 0;
      only(t, TENDON);
      out.push(1);
      num(t.tension);
      list(t.route, point);
    }
    return new Float64Array(out);
  } catch {
    return null;
  }
}

// The warm-start part of a previous result, {model, state: {q}}, as [model code, q...], or
// null when unusual (then the generic path reads it).
/** @param {any} p @returns {Float64Array | null} */
export function flexlab_flatten_previous(p) {
  try {
    if (p === null || typeof p !== 'object' || Array.isArray(p)) return null;
    const code = modelCode(p.model);
    if (code === undefined) return null;
    const st = p.state;
    if (st === undefined || st === null) return new Float64Array([code, -1]);
    if (typeof st !== 'object' || Array.isArray(st)) return null;
    // strict input: a state of other fields goes to the generic path, which names them
    for (const k of Object.keys(st)) if (k !== 'q') return null;
    const q = st.q;
    if (!Array.isArray(q) || q.length > 4096) return null;
    const out = new Float64Array(q.length + 2);
    out[0] = code;
    out[1] = q.length;
    for (let i = 0; i < q.length; i++) {
      if (typeof q[i] !== 'number') return null;
      out[i + 2] = q[i];
    }
    return out;
  } catch {
    return null;
  }
}
