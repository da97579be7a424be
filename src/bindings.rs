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
    let result = validated.solve(warm.as_deref());
    let ser = serde_wasm_bindgen::Serializer::new()
        .serialize_maps_as_objects(true)
        .serialize_missing_as_null(true);
    serde::Serialize::serialize(&result, &ser).map_err(|e| JsError::new(&format!("result: {e}")))
}
