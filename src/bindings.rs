//! The WebAssembly boundary: every `#[wasm_bindgen]` export lives here. Thin: conversion
//! through serde, errors as `JsError` naming the field, everything else in the core.

use serde::Deserialize;
use wasm_bindgen::prelude::*;

use crate::scenario::{Scenario, State};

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
}

fn from_js<T: for<'de> Deserialize<'de>>(value: JsValue, root: &str) -> Result<T, JsError> {
    let de = serde_wasm_bindgen::Deserializer::from(value);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." {
            root.to_string()
        } else if root.is_empty() {
            path
        } else {
            format!("{root}.{path}")
        };
        JsError::new(&format!("{field}: {}", e.into_inner()))
    })
}

/// Solve a scenario (see the README for the format). `previous`, optional, is an earlier
/// result of the same scenario shape, used as a warm start.
#[wasm_bindgen]
pub fn solve(scenario: JsValue, previous: JsValue) -> Result<JsValue, JsError> {
    if !scenario.is_object() {
        return Err(JsError::new("scenario: expected an object"));
    }
    let scenario: Scenario = from_js(scenario, "")?;
    let validated = scenario
        .validate()
        .map_err(|e| JsError::new(&e.to_string()))?;
    let warm = if previous.is_undefined() || previous.is_null() {
        None
    } else {
        let p: Previous = from_js(previous, "previous")?;
        p.state
            .filter(|_| {
                p.model
                    .as_deref()
                    .is_none_or(|m| m == validated.model().name())
            })
            .map(|s| s.q)
    };
    to_js(&validated.solve(warm.as_deref()))
}

fn validate(scenario: JsValue) -> Result<crate::scenario::Validated, JsError> {
    if !scenario.is_object() {
        return Err(JsError::new("scenario: expected an object"));
    }
    let scenario: Scenario = from_js(scenario, "")?;
    scenario
        .validate()
        .map_err(|e| JsError::new(&e.to_string()))
}

fn options<T: for<'de> Deserialize<'de> + Default>(options: JsValue) -> Result<T, JsError> {
    if options.is_undefined() || options.is_null() {
        Ok(T::default())
    } else {
        from_js(options, "options")
    }
}

fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsError> {
    let ser = serde_wasm_bindgen::Serializer::new()
        .serialize_maps_as_objects(true)
        .serialize_missing_as_null(true);
    value
        .serialize(&ser)
        .map_err(|e| JsError::new(&format!("result: {e}")))
}

/// Every equilibrium of a single-flexure scenario under its load (exact elastica), each
/// with its stability: `{complete, message, equilibria: [{stable, energy, tip, base_moment,
/// max_angle, shape}]}`. `options.max_angle` (rad, default 2π) bounds |θ(s)|.
#[wasm_bindgen]
pub fn equilibria(scenario: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let v = validate(scenario)?;
    let opts: crate::analysis::EquilibriaOptions = self::options(options)?;
    let r = crate::analysis::equilibria(&v, &opts).map_err(|e| JsError::new(&e.to_string()))?;
    to_js(&r)
}

/// The load path of a scenario as its loads (and tendon tension) grow, λ ∈ [0, options.max]:
/// `{model, method, branches: [{kind, points: [{lambda, x, y, angle, stable}]}],
/// bifurcations, folds}`. Options: `max` (default 1), `steps` (default 60).
#[wasm_bindgen(js_name = loadPath)]
pub fn load_path(scenario: JsValue, options: JsValue) -> Result<JsValue, JsError> {
    let v = validate(scenario)?;
    let opts: crate::analysis::PathOptions = self::options(options)?;
    let r = crate::analysis::load_path(&v, &opts).map_err(|e| JsError::new(&e.to_string()))?;
    to_js(&r)
}
