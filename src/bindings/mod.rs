//! The WebAssembly boundary: every `#[wasm_bindgen]` export lives here. Thin: conversion
//! through serde (with one-crossing fast paths for `solve`'s scenario and result in
//! `codec.rs`), errors as JS `Error`s whose `field` property names the offending input path,
//! everything else in the core.

use serde::Deserialize;
use wasm_bindgen::prelude::*;

use crate::scenario::{strict, Scenario, State};

mod codec;
use codec::result_to_js;
pub use codec::{result_via_serde, scenario_fast};

/// The generic reading of a scenario argument (serde-wasm-bindgen, after the bounded walk):
/// what [`scenario_fast`] must equal where it applies (tests/wasm_api.rs).
pub fn scenario_via_serde(scenario: JsValue) -> Result<Scenario, JsValue> {
    from_js(scenario, "")
}

// TypeScript declarations of the scenario and result types, generated from the Rust types by
// ts-rs (tests/ts_types.rs, `--features ts`), included in the package's `.d.ts`.
#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = include_str!("../../ts/flexlab-types.d.ts");

/// The crate version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// The part of a previous result used for warm starts.
#[derive(Deserialize)]
struct Previous {
    #[serde(default)]
    model: Option<String>,
    #[serde(default)]
    state: Option<State>,
    /// Mechanisms: Newton from `state` alone, a step of a sweep (no continuation from rest).
    #[serde(default)]
    warm_only: bool,
}

// A bounded walk over a JS value before it is deserialized: at most `maxValues` values and
// `maxDepth` levels (so no cycles: one is named when the depth runs out on it). It bounds
// the work of the deserializer (and of the value's description in an error message)
// whatever the input: deeply nested, shared or enormous.
#[wasm_bindgen(module = "/src/bindings/js/check.js")]
extern "C" {
    #[wasm_bindgen(catch)]
    fn flexlab_check(value: &JsValue, max_values: u32, max_depth: u32) -> Result<JsValue, JsValue>;
}

/// Most values (numbers, strings, array entries, object fields) read from one argument.
const MAX_VALUES: u32 = 50_000;
/// Deepest nesting read from one argument (the formats nest six levels at most).
const MAX_DEPTH: u32 = 32;

/// Deserialize an argument strictly (serde-wasm-bindgen through `scenario::strict`: unknown
/// fields are errors), after the bounded walk `flexlab_check` (which also drops
/// undefined-valued fields, as JS treats them as absent), with the path of the first bad
/// field in the error.
fn from_js<T: for<'de> Deserialize<'de>>(value: JsValue, root: &str) -> Result<T, JsValue> {
    let name = if root.is_empty() { "scenario" } else { root };
    let value = match flexlab_check(&value, MAX_VALUES, MAX_DEPTH) {
        Ok(v) => v,
        Err(e) => {
            let why = js_sys::Reflect::get(&e, &"message".into())
                .ok()
                .and_then(|m| m.as_string())
                .unwrap_or_else(|| "could not be read".into());
            return Err(field_error(&format!("{name}: {why}")));
        }
    };
    let de = serde_wasm_bindgen::Deserializer::from(value);
    strict::deserialize(de).map_err(|e| {
        let field = strict::join(root, &e.path);
        field_error(&format!("{field}: {}", plain(&e.reason)))
    })
}

/// A small object with only `keys` of `value` (e.g. the warm-start part of a previous
/// result), so that the rest is never read or converted.
/// Strict input: `value`'s own keys must all be in `known` (`scenario::strict`).
fn slim(value: &JsValue, keys: &[&str], root: &str, known: &[&str]) -> Result<JsValue, JsValue> {
    if !value.is_object() {
        return Err(field_error(&format!("{root}: expected an object")));
    }
    check_keys(value, root, known)?;
    let out = js_sys::Object::new();
    for k in keys {
        let k = JsValue::from_str(k);
        let v = js_sys::Reflect::get(value, &k)
            .map_err(|_| field_error(&format!("{root}: could not be read")))?;
        if !v.is_undefined() {
            let _ = js_sys::Reflect::set(&out, &k, &v);
        }
    }
    Ok(out.into())
}

/// Strict input for an object read by name (a previous result): its own keys must all be in
/// `known`, else the error names the first other one and the nearest known name.
fn check_keys(value: &JsValue, root: &str, known: &[&str]) -> Result<(), JsValue> {
    let keys: Vec<String> = js_sys::Object::keys(value.unchecked_ref::<js_sys::Object>())
        .iter()
        .filter_map(|k| k.as_string())
        .collect();
    strict::check_keys(root, keys.iter().map(String::as_str), known)
        .map_err(|e| field_error(&e.to_string()))
}

/// Deserializer messages in plain words: "invalid type: unit value, expected f64" becomes
/// "must be a number, got null".
fn plain(msg: &str) -> String {
    let msg = msg.trim_start_matches("Error: ");
    if msg.contains("called on non-object") {
        // serde-wasm-bindgen reading a list or record from a primitive
        return "must be an array or an object, got a value of another type".into();
    }
    if let Some(rest) = msg.strip_prefix("invalid type: ") {
        if let Some((got, expected)) = rest.split_once(", expected ") {
            // serde-wasm-bindgen prints other JS values in full ("JsValue(Object({...}))"):
            // name their kind instead.
            let got = if got.starts_with("JsValue(Object(") {
                "an object".to_string()
            } else if got.starts_with("JsValue([") {
                "an array".to_string()
            } else if got.starts_with("JsValue(") {
                "a value of another type".to_string()
            } else {
                got.replace("unit value", "null")
                    .replace("floating point", "number")
            };
            let expected = match expected {
                "f64" | "i64" | "u64" | "f32" => "a number",
                e if e.starts_with("a sequence") || e.starts_with("an array") => "an array",
                e => e,
            };
            return format!("must be {expected}, got {}", clip(&got));
        }
    }
    clip(msg)
}

/// At most 200 characters of a message part (a long string given where a number belongs).
fn clip(s: &str) -> String {
    match s.char_indices().nth(200) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s.to_string(),
    }
}

/// A JS `Error` for `message`, with a `field` property naming the offending input path when
/// the message starts with one (`segments[0].flexure.length: must be > 0, got -1` →
/// `field = "segments[0].flexure.length"`), so that callers need not parse the text.
fn field_error(message: &str) -> JsValue {
    let error = js_sys::Error::new(message);
    if let Some((field, _)) = message.split_once(": ") {
        if !field.is_empty() && !field.contains(' ') {
            let _ = js_sys::Reflect::set(&error, &"field".into(), &field.into());
        }
    }
    error.into()
}

// The TypeScript of `solve`: one overload per format (ts/solve.d.ts).
#[wasm_bindgen(typescript_custom_section)]
const SOLVE_TYPES: &str = include_str!("../../ts/solve.d.ts");

/// Solve a scenario: a serial chain (`segments`) or a mechanism (`flexures`, with `bodies`,
/// `drives`; see the README for both formats). `previous`, optional, is an earlier result of
/// the same scenario shape, used as a warm start.
#[wasm_bindgen(skip_typescript)]
pub fn solve(scenario: JsValue, previous: JsValue) -> Result<JsValue, JsValue> {
    if is_mechanism(&scenario) {
        return solve_mechanism(scenario, previous);
    }
    let validated = validate(scenario)?;
    let warm = chain_previous(&previous, &validated)?;
    result_to_js(validated.solve(warm.as_deref())).map_err(JsValue::from)
}

/// A chain's warm start from `previous`: its `state.q` when it is a result of the same model.
fn chain_previous(
    previous: &JsValue,
    validated: &crate::scenario::Validated,
) -> Result<Option<Vec<f64>>, JsValue> {
    if previous.is_undefined() || previous.is_null() {
        return Ok(None);
    }
    if previous.is_object() {
        check_keys(previous, "previous", strict::PREVIOUS)?;
    }
    let (model, q) = match codec::previous_fast(previous) {
        Some((model, q)) => (model.map(str::to_string), q),
        None => {
            let p: Previous = from_js(
                slim(previous, &["model", "state"], "previous", strict::PREVIOUS)?,
                "previous",
            )?;
            (p.model, p.state.map(|s| s.q))
        }
    };
    Ok(q.filter(|_| {
        model
            .as_deref()
            .is_none_or(|m| m == validated.model().name())
    }))
}

/// A mechanism scenario: an object with `flexures` and no `segments`.
fn is_mechanism(scenario: &JsValue) -> bool {
    scenario.is_object()
        && !js_sys::Array::is_array(scenario)
        && js_sys::Reflect::has(scenario, &"flexures".into()).unwrap_or(false)
        && !js_sys::Reflect::has(scenario, &"segments".into()).unwrap_or(false)
}

/// `solve` for the mechanism format (the generic serde path both ways).
fn solve_mechanism(scenario: JsValue, previous: JsValue) -> Result<JsValue, JsValue> {
    let s: crate::scenario::MechanismScenario = from_js(scenario, "")?;
    let validated = s.validate().map_err(|e| field_error(&e.to_string()))?;
    let warm = mechanism_previous(&previous, &validated)?;
    to_js(&match warm {
        Some((q, true)) => validated.step(&q),
        Some((q, false)) => validated.solve(Some(&q)),
        None => validated.solve(None),
    })
}

/// A mechanism's warm start from `previous` (an earlier result of the same model, else none)
/// and its `warm_only` flag.
fn mechanism_previous(
    previous: &JsValue,
    validated: &crate::scenario::mechanism::ValidatedMechanism,
) -> Result<Option<(Vec<f64>, bool)>, JsValue> {
    if previous.is_undefined() || previous.is_null() {
        return Ok(None);
    }
    let p: Previous = from_js(
        slim(
            previous,
            &["model", "state", "warm_only"],
            "previous",
            strict::PREVIOUS,
        )?,
        "previous",
    )?;
    let same = p
        .model
        .as_deref()
        .is_none_or(|m| m == validated.model().name());
    Ok(p.state.filter(|_| same).map(|s| (s.q, p.warm_only)))
}

/// A scenario argument read (the fast path for a well-formed one, else the generic one with
/// its error messages) and validated.
fn validate(scenario: JsValue) -> Result<crate::scenario::Validated, JsValue> {
    if !scenario.is_object() || js_sys::Array::is_array(&scenario) {
        return Err(field_error("scenario: expected an object"));
    }
    let scenario: Scenario = match codec::scenario_fast(&scenario) {
        Some(s) => s,
        None => from_js(scenario, "")?,
    };
    scenario.validate().map_err(|e| field_error(&e.to_string()))
}

fn options<T: for<'de> Deserialize<'de> + Default>(options: JsValue) -> Result<T, JsValue> {
    if options.is_undefined() || options.is_null() {
        Ok(T::default())
    } else {
        from_js(options, "options")
    }
}

fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let ser = serde_wasm_bindgen::Serializer::new()
        .serialize_maps_as_objects(true)
        .serialize_missing_as_null(true);
    value
        .serialize(&ser)
        .map_err(|e| field_error(&format!("result: {e}")))
}

/// Every equilibrium of a single-flexure scenario under its load (exact elastica), each
/// with its stability: `{complete, message, equilibria: [{stable, energy, tip, base_moment,
/// max_angle, shape}]}`. `options.max_angle` (rad, default 2π) bounds |θ(s)|.
#[wasm_bindgen(unchecked_return_type = "EquilibriaResult")]
pub fn equilibria(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "EquilibriaOptions | null")] options: JsValue,
) -> Result<JsValue, JsValue> {
    let v = validate(scenario)?;
    let opts: crate::analysis::EquilibriaOptions = self::options(options)?;
    let r = crate::analysis::equilibria(&v, &opts).map_err(|e| field_error(&e.to_string()))?;
    to_js(&r)
}

/// Natural frequencies and mode shapes about the equilibrium `solve` finds, of a mechanism
/// (`bodies` with `mass`, `inertia`, `com`; massless flexures) or of a chain whose flexures
/// carry their own mass (`mass_per_length`, or `material.density` with a `section`; models
/// scm, cc, fem, prb, prb3r): `{status, message, stable, frequencies, modes: [{frequency,
/// shape: {bodies: [{x, y, angle}], segments: [{x, y}]}}]}`. `options.count` (1…64, default
/// 6); `previous` warm-starts the equilibrium as in `solve`.
#[wasm_bindgen(unchecked_return_type = "ModesResult")]
pub fn modes(
    #[wasm_bindgen(unchecked_param_type = "Scenario | MechanismScenario")] scenario: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "ModesOptions | null")] options: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = "{ model?: string | null; state?: State | null } | null"
    )]
    previous: JsValue,
) -> Result<JsValue, JsValue> {
    let opts: crate::scenario::modes::ModesOptions = self::options(options)?;
    if !is_mechanism(&scenario) {
        let v = validate(scenario)?;
        let warm = chain_previous(&previous, &v)?;
        let r = v
            .modes(&opts, warm.as_deref())
            .map_err(|e| field_error(&e.to_string()))?;
        return to_js(&r);
    }
    let s: crate::scenario::MechanismScenario = from_js(scenario, "")?;
    let v = s.validate().map_err(|e| field_error(&e.to_string()))?;
    let warm = mechanism_previous(&previous, &v)?.map(|(q, _)| q);
    let r = v
        .modes(&opts, warm.as_deref())
        .map_err(|e| field_error(&e.to_string()))?;
    to_js(&r)
}

/// The critical load factors of a chain's loads and tendon tension about the path from rest,
/// with their buckling modes (discretised models): `{status, message, factors, modes:
/// [{factor, shape: {bodies, segments: [{x, y}], flexures}}]}`. `options.count` (1…64,
/// default 3).
#[wasm_bindgen(unchecked_return_type = "BucklingResult")]
pub fn buckling(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "BucklingOptions | null")] options: JsValue,
) -> Result<JsValue, JsValue> {
    let opts: crate::scenario::buckling::BucklingOptions = self::options(options)?;
    let v = validate(scenario)?;
    let r = v.buckling(&opts).map_err(|e| field_error(&e.to_string()))?;
    to_js(&r)
}

/// The named material presets (SI: Pa, kg/m³) with their sources: `[{key, name, E, yield,
/// density, polymer, source}]`; a flexure's `material` takes `{E, yield, density}` from one.
#[wasm_bindgen(unchecked_return_type = "MaterialPreset[]")]
pub fn materials() -> Result<JsValue, JsValue> {
    to_js(&crate::scenario::materials::materials())
}

/// The load path of a scenario as its loads (and tendon tension) grow, λ ∈ [0, options.max]:
/// `{model, method, branches: [{kind, points: [{lambda, x, y, angle, stable}]}],
/// bifurcations, folds}`. Options: `max` (default 1), `steps` (default 60).
#[wasm_bindgen(js_name = loadPath, skip_typescript)]
pub fn load_path(scenario: JsValue, options: JsValue) -> Result<JsValue, JsValue> {
    if is_mechanism(&scenario) {
        let s: crate::scenario::MechanismScenario = from_js(scenario, "")?;
        let v = s.validate().map_err(|e| field_error(&e.to_string()))?;
        let opts: crate::analysis::PathOptions = self::options(options)?;
        let r = crate::analysis::mechanism::mechanism_path(&v, &opts)
            .map_err(|e| field_error(&e.to_string()))?;
        return to_js(&r);
    }
    let v = validate(scenario)?;
    let opts: crate::analysis::PathOptions = self::options(options)?;
    let r = crate::analysis::load_path(&v, &opts).map_err(|e| field_error(&e.to_string()))?;
    to_js(&r)
}

/// The rig's default parameters (paper 002 Table 1), its nominal rod extensions (both
/// flexures straight without gravity) and the centre used for the circular trajectory:
/// `{params, nominal_rods, circle_centre}` (SI units).
#[wasm_bindgen(
    js_name = rigDefaults,
    unchecked_return_type = "{ params: RigParams; nominal_rods: [number, number]; circle_centre: [number, number] }"
)]
pub fn rig_defaults() -> Result<JsValue, JsValue> {
    let rig = crate::rig::Rig::new(crate::rig::RigParams::default())
        .map_err(|e| field_error(&e.to_string()))?;
    #[derive(serde::Serialize)]
    struct Defaults {
        params: crate::rig::RigParams,
        nominal_rods: [f64; 2],
        circle_centre: [f64; 2],
    }
    to_js(&Defaults {
        params: rig.params,
        nominal_rods: rig.nominal_rods(),
        circle_centre: crate::rig::CIRCLE_CENTRE,
    })
}

fn rig_from(params: JsValue) -> Result<crate::rig::Rig, JsValue> {
    let p: crate::rig::RigParams = if params.is_undefined() || params.is_null() {
        Default::default()
    } else {
        from_js(params, "params")?
    };
    crate::rig::Rig::new(p).map_err(|e| field_error(&e.to_string()))
}

/// The error when the rig has no static pose at the given rods.
const NO_STATICS: &str =
    "rods: no static equilibrium found for these rod extensions (out of the linkage's reach?)";

/// Rod extensions [l01, l02] (m), finite, each error naming `rods[i]`.
fn rods_from(rods: JsValue) -> Result<[f64; 2], JsValue> {
    let rods: [f64; 2] = from_js(rods, "rods")?;
    for (i, r) in rods.iter().enumerate() {
        if !r.is_finite() {
            return Err(field_error(&format!(
                "rods[{i}]: must be a finite number, got {r}"
            )));
        }
    }
    Ok(rods)
}

/// The rig's natural frequencies (Hz, ascending) about the static pose at rod extensions
/// `rods` (m) with the rods locked: the Table-1 masses and inertias on massless exact
/// flexures (paper 002 §6 measures 13–14 Hz): `{frequencies, rods}`.
#[wasm_bindgen(
    js_name = rigModes,
    unchecked_return_type = "{ frequencies: number[]; rods: [number, number] }"
)]
pub fn rig_modes(
    #[wasm_bindgen(unchecked_param_type = "Partial<RigParams> | null | undefined")] params: JsValue,
    #[wasm_bindgen(unchecked_param_type = "[number, number]")] rods: JsValue,
) -> Result<JsValue, JsValue> {
    let rig = rig_from(params)?;
    let rods = rods_from(rods)?;
    let state = rig
        .statics(rods, None)
        .ok_or_else(|| field_error(NO_STATICS))?;
    let frequencies = crate::rig::rig_modes(&rig, &state).ok_or_else(|| {
        field_error("rods: the pose's perturbed solves failed (a kinematic singularity?)")
    })?;
    #[derive(serde::Serialize)]
    struct Out {
        frequencies: Vec<f64>,
        rods: [f64; 2],
    }
    to_js(&Out { frequencies, rods })
}

/// Static pose of the double flexure–rigid-body system for rod extensions `rods` = [l01, l02]
/// (m), warm-started from `previous` (an earlier result) when given. Returns the state with
/// `shapes` (both flexures' centre lines) and `linkage` (rod ends R1, R2 and attachment
/// points P1, P2), all world coordinates in m.
#[wasm_bindgen(
    js_name = rigStatics,
    unchecked_return_type = "RigState & { shapes: [Shape, Shape]; linkage: [[number, number], [number, number], [number, number], [number, number]] }"
)]
pub fn rig_statics(
    #[wasm_bindgen(unchecked_param_type = "Partial<RigParams> | null | undefined")] params: JsValue,
    #[wasm_bindgen(unchecked_param_type = "[number, number]")] rods: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "{ unknowns?: number[] } | null")]
    previous: JsValue,
) -> Result<JsValue, JsValue> {
    let rig = rig_from(params)?;
    let rods = rods_from(rods)?;
    #[derive(Deserialize)]
    struct Prev {
        #[serde(default)]
        unknowns: Vec<f64>,
    }
    let warm = if previous.is_undefined() || previous.is_null() {
        None
    } else {
        let p = slim(&previous, &["unknowns"], "previous", strict::RIG_PREVIOUS)?;
        Some(from_js::<Prev>(p, "previous")?.unknowns)
    };
    let state = rig
        .statics(rods, warm.as_deref())
        .or_else(|| rig.statics(rods, None))
        .ok_or_else(|| field_error(NO_STATICS))?;
    #[derive(serde::Serialize)]
    struct Out<'a> {
        #[serde(flatten)]
        state: &'a crate::rig::RigState,
        shapes: [crate::scenario::Shape; 2],
        linkage: [[f64; 2]; 4],
    }
    let shapes = rig.flexure_shapes(&state).map(|s| crate::scenario::Shape {
        x: s.iter().map(|p| p[0]).collect(),
        y: s.iter().map(|p| p[1]).collect(),
    });
    to_js(&Out {
        state: &state,
        shapes,
        linkage: rig.linkage_points(&state),
    })
}

/// A tracking run of the rig (paper 002 Section 5) advanced in chunks, so a page can show
/// progress: feedforward rod extensions from a model, and the flexure system driven by them.
#[wasm_bindgen(js_name = RigTracker)]
pub struct RigTracker {
    inner: crate::rig::Tracker,
}

#[wasm_bindgen(js_class = RigTracker)]
impl RigTracker {
    /// `new RigTracker(params | null, options)`; options: `{trajectory: {kind: "circle",
    /// centre, radius, period} | {kind: "line", x, amplitude, period}, dt, scheme: "bdf2" |
    /// "trapezoidal", feedforward: "flexure" | "flexure_dynamic" | "hinge", simulation:
    /// "dynamic" | "static"}`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Partial<RigParams> | null | undefined")]
        params: JsValue,
        #[wasm_bindgen(unchecked_param_type = "TrackOptions")] options: JsValue,
    ) -> Result<RigTracker, JsValue> {
        let p: crate::rig::RigParams = if params.is_undefined() || params.is_null() {
            Default::default()
        } else {
            from_js(params, "params")?
        };
        let opts: crate::rig::TrackOptions = from_js(options, "options")?;
        let inner = crate::rig::Tracker::new(p, opts).map_err(|e| field_error(&e.to_string()))?;
        Ok(RigTracker { inner })
    }

    /// Advance up to `steps` time steps; returns the fraction done (0..1).
    pub fn advance(&mut self, steps: u32) -> f64 {
        self.inner.advance(steps as usize)
    }

    /// The run has finished (or stopped early; see `result().message`).
    pub fn done(&self) -> bool {
        self.inner.done()
    }

    /// Number of time steps in the run.
    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> u32 {
        self.inner.steps() as u32
    }

    /// Results so far: `{t, demand, rods, end, error, forces, max_error, rms_error, message}`.
    #[wasm_bindgen(unchecked_return_type = "Tracking")]
    pub fn result(&self) -> Result<JsValue, JsValue> {
        to_js(self.inner.result())
    }
}

/// The model curves of paper 002 Fig. 7: the single flexure driven through its actuator
/// linkage, for rod extensions `options.from`..`options.to` (m, default 56.6–166.6 mm) in
/// `options.steps` steps: `[{extension, force, tip_angle, link_angle}]` (SI units).
#[wasm_bindgen(js_name = linkageCurve, unchecked_return_type = "LinkageState[]")]
pub fn linkage_curve(
    #[wasm_bindgen(unchecked_optional_param_type = "Partial<LinkageParams> | null")]
    params: JsValue,
    #[wasm_bindgen(
        unchecked_optional_param_type = "{ from?: number; to?: number; steps?: number } | null"
    )]
    options: JsValue,
) -> Result<JsValue, JsValue> {
    let p: crate::rig::linkage::LinkageParams = if params.is_undefined() || params.is_null() {
        Default::default()
    } else {
        from_js(params, "params")?
    };
    #[derive(Deserialize)]
    #[serde(default)]
    struct Opts {
        from: f64,
        to: f64,
        steps: f64,
    }
    impl Default for Opts {
        fn default() -> Self {
            Self {
                from: 0.0566,
                to: 0.1666,
                steps: 22.0,
            }
        }
    }
    let o: Opts = if options.is_undefined() || options.is_null() {
        Opts::default()
    } else {
        from_js(options, "options")?
    };
    if !(o.from.is_finite() && o.to.is_finite() && o.to > o.from) {
        return Err(field_error(
            "options.to: must be a finite extension above options.from",
        ));
    }
    if !(o.steps.is_finite() && (2.0..=1000.0).contains(&o.steps)) {
        return Err(field_error(&format!(
            "options.steps: must be from 2 to 1000, got {}",
            o.steps
        )));
    }
    let lk = crate::rig::linkage::Linkage::new(p).map_err(|e| field_error(&e.to_string()))?;
    to_js(&lk.curve(o.from, o.to, o.steps as usize))
}
