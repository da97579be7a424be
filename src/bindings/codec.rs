//! Fast paths across the JS boundary for the hot call, `solve`: its result travels as one
//! array of numbers rebuilt into the JS object by a small JS function, and a well-formed
//! scenario as one array of numbers read by a small JS function (anything unusual takes the
//! generic serde-wasm-bindgen path instead, so errors and edge cases behave as there: an
//! unknown field too, so the strict path names it, `scenario::strict`). Both
//! are checked against the generic conversions in tests/wasm_api.rs.

use wasm_bindgen::prelude::*;

use crate::models::registry::NAMES;
use crate::scenario::strict::fields_of;
use crate::scenario::{Load, ModelOptions, Point, PoseIn, Scenario, Segment, TendonIn, MAX_ITEMS};

/// The strings of a result and of a scenario's `model` by their codes in the numbers, given
/// to the JS side once ([`tables`]); tests/wasm_api.rs checks the round trip. A model code of
/// −1: none given.
const STATUS: [&str; 2] = ["converged", "not_converged"];
const MODELS: [&str; NAMES.len()] = NAMES;
const KINDS: [&str; 2] = ["flexure", "rigid"];

#[wasm_bindgen(module = "/src/bindings/js/codec.js")]
extern "C" {
    fn flexlab_tables(
        status: js_sys::Array,
        models: js_sys::Array,
        kinds: js_sys::Array,
        fields: js_sys::Array,
    );
    fn flexlab_result(values: &[f64], message: Option<String>) -> JsValue;
    fn flexlab_flatten(scenario: &JsValue, max_items: u32) -> JsValue;
    fn flexlab_flatten_previous(previous: &JsValue) -> JsValue;
}

thread_local! {
    static TABLES_SET: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Gives the JS side its string tables, once.
fn tables() {
    if !TABLES_SET.with(|t| t.replace(true)) {
        let arr = |names: &[&str]| names.iter().map(|n| JsValue::from_str(n)).collect();
        // Strict input: the known fields of each object the fast path reads, in the order
        // codec.js takes them (it falls back to the strict generic path on any other key).
        let fields: js_sys::Array = [
            fields_of::<Scenario>(None),
            fields_of::<ModelOptions>(None),
            fields_of::<PoseIn>(None),
            fields_of::<Segment>(Some("flexure")),
            fields_of::<Segment>(Some("rigid")),
            fields_of::<Load>(None),
            fields_of::<Point>(None),
            fields_of::<TendonIn>(None),
        ]
        .iter()
        .map(|f| JsValue::from(arr(f)))
        .collect();
        flexlab_tables(arr(&STATUS), arr(&MODELS), arr(&KINDS), fields);
    }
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
    tables();
    Ok(flexlab_result(&values, r.message))
}

/// The generic conversion of a solve result (serde-wasm-bindgen): what `result_to_js` must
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
        match &s.stress {
            Some(st) => {
                v.extend_from_slice(&[1.0, st.max, st.at]);
                match st.safety_factor {
                    Some(f) => v.extend_from_slice(&[1.0, f]),
                    None => v.push(0.0),
                }
            }
            None => v.push(0.0),
        }
        match &s.profile {
            Some(p) => {
                v.extend_from_slice(&[1.0, p.s.len() as f64]);
                for a in [&p.s, &p.curvature, &p.moment] {
                    debug_assert_eq!(a.len(), p.s.len());
                    v.extend_from_slice(a);
                }
                match &p.stress {
                    Some(a) => {
                        v.push(1.0);
                        v.extend_from_slice(a);
                    }
                    None => v.push(0.0),
                }
            }
            None => v.push(0.0),
        }
    }
    pose(&mut v, &r.tip);
    v.push(r.base_moment);
    v.extend(r.tip_compliance.iter().flatten());
    v.push(r.probes.len() as f64);
    for p in &r.probes {
        v.extend_from_slice(&p.position);
        v.extend(p.compliance.iter().flatten());
        v.extend_from_slice(&[p.ellipse.major, p.ellipse.minor, p.ellipse.angle]);
        v.push(p.inextensible.len() as f64);
        v.extend(p.inextensible.iter().flatten());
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
    tables();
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
    tables();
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
                    ei: Some(r.num()?),
                    section: None,
                    material: None,
                    mass_per_length: None,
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
        gravity: None,
    })
}
