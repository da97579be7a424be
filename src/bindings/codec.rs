//! Fast paths across the JS boundary for the hot call, `solve`: its result travels as one
//! array of numbers rebuilt into the JS object by a small JS function, and a well-formed
//! scenario as one array of numbers read by a small JS function (anything unusual takes the
//! generic serde-wasm-bindgen path instead, so errors and edge cases behave as there). Both
//! are checked against the generic conversions in tests/wasm_api.rs.

use wasm_bindgen::prelude::*;

use crate::scenario::{Load, ModelOptions, Point, PoseIn, Scenario, Segment, TendonIn, MAX_ITEMS};

/// The strings of a result and of a scenario's `model` by their codes in the numbers; the
/// same tables as STATUS, MODELS and KINDS in the JS below (tests/wasm_api.rs checks the
/// round trip). A model code of −1: none given.
const STATUS: [&str; 2] = ["converged", "not_converged"];
const MODELS: [&str; 5] = ["exact", "scm", "cc", "prb", "fem"];
const KINDS: [&str; 2] = ["flexure", "rigid"];

#[wasm_bindgen(inline_js = r#"
// A solve result rebuilt from one array of numbers (see `encode` below, which
// writes them in this order): one boundary crossing instead of one per number and field.
// Strings travel as indices into these tables.
const STATUS = ['converged', 'not_converged'];
const MODELS = ['exact', 'scm', 'cc', 'prb', 'fem'];
const KINDS = ['flexure', 'rigid'];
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
    segments[i] = { kind, start, end, shape: shape() };
  }
  const tip = pose();
  const base_moment = v[o++];
  const tip_compliance = [[v[o++], v[o++], v[o++]], [v[o++], v[o++], v[o++]], [v[o++], v[o++], v[o++]]];
  const probes = new Array(v[o++]);
  for (let i = 0; i < probes.length; i++) {
    const position = [v[o++], v[o++]];
    const compliance = [[v[o++], v[o++]], [v[o++], v[o++]]];
    probes[i] = { position, compliance, ellipse: { major: v[o++], minor: v[o++], angle: v[o++] } };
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
const MODEL_CODES = Object.fromEntries(MODELS.map((m, i) => [m, i]));
const modelCode = (m) => (m === undefined || m === null ? -1 : typeof m === 'string' && Object.hasOwn(MODEL_CODES, m) ? MODEL_CODES[m] : undefined);

// A well-formed scenario as numbers (see `decode` below for the layout), or null when
// anything in it is unusual (then the generic path reads it, with its error messages). Read
// by name like serde-wasm-bindgen; a segment by its one own key; lists of at most maxItems.
export function flexlab_flatten(s, maxItems) {
  try {
    const out = [];
    const isObj = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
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
    const point = (p) => { index(p.segment); pair(p.at); };
    const code = modelCode(s.model);
    if (code === undefined) throw 0;
    out.push(code);
    const o = s.options;
    if (o === undefined || o === null) out.push(0);
    else {
      if (!isObj(o)) throw 0;
      out.push(1);
      opt(o.modes === null ? undefined : o.modes);
      opt(o.elements === null ? undefined : o.elements);
    }
    const b = s.base;
    if (b === undefined || b === null) out.push(0);
    else { if (!isObj(b)) throw 0; out.push(1); def(b.x); def(b.y); def(b.angle); }
    if (s.segments === undefined) throw 0;
    list(s.segments, (g) => {
      const keys = Object.keys(g);
      if (keys.length !== 1) throw 0;
      const body = g[keys[0]];
      if (!isObj(body)) throw 0;
      if (keys[0] === 'flexure') { out.push(0); num(body.length); num(body.ei); }
      else if (keys[0] === 'rigid') { out.push(1); num(body.length); def(body.angle); }
      else throw 0;
    });
    list(s.loads, (l) => { index(l.segment); pair(l.at); pair(l.force); def(l.moment); });
    list(s.probes, point);
    const t = s.tendon;
    if (t === undefined || t === null) out.push(0);
    else {
      if (!isObj(t) || t.route === undefined) throw 0;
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
export function flexlab_flatten_previous(p) {
  try {
    if (p === null || typeof p !== 'object' || Array.isArray(p)) return null;
    const code = modelCode(p.model);
    if (code === undefined) return null;
    const st = p.state;
    if (st === undefined || st === null) return new Float64Array([code, -1]);
    if (typeof st !== 'object' || Array.isArray(st)) return null;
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
"#)]
extern "C" {
    fn flexlab_result(values: &[f64], message: Option<String>) -> JsValue;
    fn flexlab_flatten(scenario: &JsValue, max_items: u32) -> JsValue;
    fn flexlab_flatten_previous(previous: &JsValue) -> JsValue;
}

/// A solve result as a JS object, built by [`flexlab_result`] from [`encode`]'s numbers (one
/// crossing instead of one per number and field).
pub(super) fn result_to_js(r: crate::scenario::SolveResult) -> Result<JsValue, JsError> {
    let values = encode(&r).ok_or_else(|| {
        JsError::new(&format!(
            "result: status {:?}, model {:?} or a segment kind is not in the conversion tables",
            r.status, r.model
        ))
    })?;
    Ok(flexlab_result(&values, r.message))
}

/// The generic conversion of a solve result (serde-wasm-bindgen): what [`result_to_js`] must
/// equal (tests/wasm_api.rs compares the two); not linked into the module otherwise.
pub fn result_via_serde(r: &crate::scenario::SolveResult) -> Result<JsValue, JsValue> {
    super::to_js(r)
}

/// The numbers of a solve result in the order [`flexlab_result`] reads them; `None` if a
/// string field is not in its tables.
fn encode(r: &crate::scenario::SolveResult) -> Option<Vec<f64>> {
    fn code(s: &str, table: &[&str]) -> Option<f64> {
        table.iter().position(|t| *t == s).map(|i| i as f64)
    }
    fn pose(v: &mut Vec<f64>, p: &crate::Pose) {
        v.extend_from_slice(&[p.x, p.y, p.angle]);
    }
    fn shape(v: &mut Vec<f64>, s: &crate::scenario::Shape) {
        debug_assert_eq!(s.x.len(), s.y.len());
        v.push(s.x.len() as f64);
        v.extend_from_slice(&s.x);
        v.extend_from_slice(&s.y);
    }
    let points: usize = r.segments.iter().map(|s| 2 * s.shape.x.len()).sum();
    let mut v = Vec::with_capacity(40 + 8 * r.segments.len() + points + 9 * r.probes.len());
    v.push(code(r.status, &STATUS)?);
    v.push(code(r.model, &MODELS)?);
    v.push(if r.stable { 1.0 } else { 0.0 });
    v.push(r.energy);
    v.push(r.iterations as f64);
    v.push(r.segments.len() as f64);
    for s in &r.segments {
        v.push(code(s.kind, &KINDS)?);
        pose(&mut v, &s.start);
        pose(&mut v, &s.end);
        shape(&mut v, &s.shape);
    }
    pose(&mut v, &r.tip);
    v.push(r.base_moment);
    v.extend(r.tip_compliance.iter().flatten());
    v.push(r.probes.len() as f64);
    for p in &r.probes {
        v.extend_from_slice(&p.position);
        v.extend(p.compliance.iter().flatten());
        v.extend_from_slice(&[p.ellipse.major, p.ellipse.minor, p.ellipse.angle]);
    }
    match &r.tendon {
        Some(t) => {
            v.extend_from_slice(&[1.0, t.tension, t.length]);
            shape(&mut v, &t.path);
        }
        None => v.push(0.0),
    }
    v.push(r.state.q.len() as f64);
    v.extend_from_slice(&r.state.q);
    Some(v)
}

/// A well-formed scenario read in one crossing (`flexlab_flatten`), or `None`: then the
/// caller takes the generic path ([`super::scenario_via_serde`]).
pub fn scenario_fast(scenario: &JsValue) -> Option<Scenario> {
    let v = flexlab_flatten(scenario, MAX_ITEMS as u32);
    if v.is_null() {
        return None;
    }
    decode(&js_sys::Float64Array::unchecked_from_js(v).to_vec())
}

/// The warm start of a previous result read in one crossing: `Some((model, q))`, or `None`
/// for the generic path.
pub(super) fn previous_fast(
    previous: &JsValue,
) -> Option<(Option<&'static str>, Option<Vec<f64>>)> {
    let v = flexlab_flatten_previous(previous);
    if v.is_null() {
        return None;
    }
    let v = js_sys::Float64Array::unchecked_from_js(v).to_vec();
    let model = model_of(*v.first()?)?;
    let q = (*v.get(1)? >= 0.0).then(|| v[2..].to_vec());
    Some((model, q))
}

/// `Some(None)` for −1, `Some(Some(name))` for a model code, `None` otherwise.
fn model_of(code: f64) -> Option<Option<&'static str>> {
    if code == -1.0 {
        Some(None)
    } else {
        MODELS
            .get(code as usize)
            .filter(|_| code >= 0.0)
            .map(|m| Some(*m))
    }
}

/// Reads `flexlab_flatten`'s numbers in order; `None` past the end.
struct Reader<'a>(std::slice::Iter<'a, f64>);

impl Reader<'_> {
    fn num(&mut self) -> Option<f64> {
        self.0.next().copied()
    }
    fn flag(&mut self) -> Option<bool> {
        self.num().map(|f| f == 1.0)
    }
    fn pair(&mut self) -> Option<[f64; 2]> {
        Some([self.num()?, self.num()?])
    }
    /// A list length (at most [`MAX_ITEMS`], as flattened).
    fn count(&mut self) -> Option<usize> {
        let n = self.num()?;
        ((0.0..=MAX_ITEMS as f64).contains(&n) && n.fract() == 0.0).then_some(n as usize)
    }
    fn point(&mut self) -> Option<Point> {
        Some(Point {
            segment: self.num()? as i64,
            at: self.pair()?,
        })
    }
    fn points(&mut self) -> Option<Vec<Point>> {
        (0..self.count()?).map(|_| self.point()).collect()
    }
}

/// The scenario from `flexlab_flatten`'s numbers: model code (−1 none); options flag
/// [, modes flag, modes, elements flag, elements]; base flag [, x, y, angle]; segments
/// count, each kind (0 flexure: length, ei; 1 rigid: length, angle); loads count, each
/// segment, at, force, moment; probes count, each segment, at; tendon flag [, tension,
/// route count, each segment, at]. `None` if the numbers do not fit the layout.
fn decode(v: &[f64]) -> Option<Scenario> {
    let mut r = Reader(v.iter());
    let model = model_of(r.num()?)?.map(str::to_string);
    let options = if r.flag()? {
        let modes = if r.flag()? { Some(r.num()?) } else { None };
        let elements = if r.flag()? { Some(r.num()?) } else { None };
        Some(ModelOptions { modes, elements })
    } else {
        None
    };
    let base = if r.flag()? {
        Some(PoseIn {
            x: r.num()?,
            y: r.num()?,
            angle: r.num()?,
        })
    } else {
        None
    };
    let segments = (0..r.count()?)
        .map(|_| {
            let kind = r.num()?;
            if kind == 0.0 {
                Some(Segment::Flexure {
                    length: r.num()?,
                    ei: r.num()?,
                })
            } else if kind == 1.0 {
                Some(Segment::Rigid {
                    length: r.num()?,
                    angle: r.num()?,
                })
            } else {
                None
            }
        })
        .collect::<Option<Vec<_>>>()?;
    let loads = (0..r.count()?)
        .map(|_| {
            Some(Load {
                segment: r.num()? as i64,
                at: r.pair()?,
                force: r.pair()?,
                moment: r.num()?,
            })
        })
        .collect::<Option<Vec<_>>>()?;
    let probes = r.points()?;
    let tendon = if r.flag()? {
        Some(TendonIn {
            tension: r.num()?,
            route: r.points()?,
        })
    } else {
        None
    };
    r.num().is_none().then_some(Scenario {
        model,
        options,
        base,
        segments,
        loads,
        probes,
        tendon,
    })
}
