//! Strict input at the JS boundary (issue 32): every argument of the JS API rejects an
//! unknown field with an `Error` whose `field` is its full path and whose message suggests
//! the nearest known name, on the codec's fast path and the generic one alike. wasm32 only
//! (tests/wasm.rs includes it; tests/strict_input.rs is the native side).
#![cfg(target_arch = "wasm32")]

use flexlab::bindings::{
    equilibria, linkage_curve, load_path, modes, rig_statics, scenario_fast, solve, RigTracker,
};
use js_sys::{Reflect, JSON};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn js(json: &str) -> JsValue {
    JSON::parse(json).unwrap()
}

const NONE: JsValue = JsValue::UNDEFINED;

/// The rejection's `field` and message, checking it is a JS `Error` whose message starts
/// with its field.
fn rejected(r: Result<JsValue, JsValue>) -> (String, String) {
    let e = r.expect_err("should be rejected");
    let field = Reflect::get(&e, &"field".into())
        .ok()
        .and_then(|f| f.as_string())
        .expect("the error has a string `field`");
    let msg = String::from(e.dyn_into::<js_sys::Error>().expect("an Error").message());
    assert!(msg.starts_with(&format!("{field}: ")), "{msg}");
    (field, msg)
}

fn expect(r: Result<JsValue, JsValue>, message: &str) {
    let (field, msg) = rejected(r);
    assert_eq!(msg, message);
    assert_eq!(field, message.split(": ").next().unwrap());
}

const CHAIN: &str = r#""segments": [ { "flexure": { "length": 1, "ei": 1 } } ]"#;

#[wasm_bindgen_test]
fn the_issue_typos_are_rejected_with_the_nearest_field() {
    let cases = [
        (
            format!(
                r#"{{ {CHAIN}, "laods": [ {{ "segment": 0, "at": [0, 0], "force": [0, 1], "moment": 0 }} ] }}"#
            ),
            "laods: unknown field; did you mean loads?",
        ),
        (
            r#"{ "segments": [ { "flexure": { "length": 1, "ei": 1, "EI": 5 } } ] }"#.to_string(),
            "segments[0].flexure.EI: unknown field; did you mean ei?",
        ),
        (
            format!(r#"{{ "modle": "scm", {CHAIN} }}"#),
            "modle: unknown field; did you mean model?",
        ),
        (
            format!(
                r#"{{ {CHAIN}, "loads": [ {{ "segment": 0, "force": [0, 1], "momnet": 3 }} ] }}"#
            ),
            "loads[0].momnet: unknown field; did you mean moment?",
        ),
    ];
    for (json, message) in &cases {
        // the fast path declines, so the strict generic path names the field
        assert!(scenario_fast(&js(json)).is_none(), "{json}");
        expect(solve(js(json), NONE), message);
    }
}

#[wasm_bindgen_test]
fn every_object_kind_is_strict() {
    let cases = [
        (format!(r#"{{ {CHAIN}, "options": {{ "elemnts": 8 }} }}"#), "options.elemnts: unknown field; did you mean elements?"),
        (format!(r#"{{ {CHAIN}, "base": {{ "y": 1, "agnle": 0 }} }}"#), "base.agnle: unknown field; did you mean angle?"),
        (format!(r#"{{ {CHAIN}, "probes": [ {{ "segmnt": 0 }} ] }}"#), "probes[0].segmnt: unknown field; did you mean segment?"),
        (format!(r#"{{ {CHAIN}, "tendon": {{ "tension": 1, "route": [ {{ "segment": -1 }}, {{ "segment": 0, "at": [0, 0], "ta": 1 }} ] }} }}"#), "tendon.route[1].ta: unknown field; did you mean at?"),
        (format!(r#"{{ {CHAIN}, "tendon": {{ "tensoin": 1, "route": [] }} }}"#), "tendon.tensoin: unknown field; did you mean tension?"),
        (r#"{ "segments": [ { "rigid": { "length": 1, "angel": 0 } } ] }"#.to_string(), "segments[0].rigid.angel: unknown field; did you mean angle?"),
        (r#"{ "segments": [ { "flexure": { "length": 1, "section": { "width": 1, "thickness": 1, "depth": 2 }, "material": { "E": 1 } } } ] }"#.to_string(), "segments[0].flexure.section.depth: unknown field; expected one of width, thickness"),
        (r#"{ "segments": [ { "flexure": { "length": 1, "section": { "width": 1, "thickness": 1 }, "material": { "e": 1 } } } ] }"#.to_string(), "segments[0].flexure.material.e: unknown field; did you mean E?"),
        (r#"{ "bodies": [ { "pose": { "x": 1 }, "inertai": 1 } ], "flexures": [ { "length": 1, "ei": 1, "base": { "body": -1 }, "tip": { "body": 0 } } ] }"#.to_string(), "bodies[0].inertai: unknown field; did you mean inertia?"),
        (r#"{ "bodies": [ { "pose": { "x": 1 } } ], "flexures": [ { "length": 1, "ei": 1, "base": { "body": -1 }, "tip": { "body": 0 } } ], "drives": [ { "body": 0, "xx": 1 } ] }"#.to_string(), "drives[0].xx: unknown field; did you mean x?"),
    ];
    for (json, message) in &cases {
        expect(solve(js(json), NONE), message);
    }
}

#[wasm_bindgen_test]
fn options_and_previous_are_strict() {
    let chain = format!(
        r#"{{ "model": "scm", {CHAIN}, "loads": [ {{ "segment": 0, "force": [0, 0.5] }} ] }}"#
    );
    let good = solve(js(&chain), NONE).unwrap();
    // a whole previous result is fine; a typo in one is not
    solve(js(&chain), good.clone()).unwrap();
    expect(
        solve(
            js(&chain),
            js(r#"{ "model": "scm", "stat": { "q": [0, 0, 0] } }"#),
        ),
        "previous.stat: unknown field; did you mean state?",
    );
    expect(
        solve(
            js(&chain),
            js(r#"{ "model": "scm", "state": { "q": [0, 0, 0], "qq": 1 } }"#),
        ),
        "previous.state.qq: unknown field; did you mean q?",
    );
    expect(
        modes(js(&chain), js(r#"{ "cuont": 2 }"#), NONE),
        "options.cuont: unknown field; did you mean count?",
    );
    expect(
        load_path(js(&chain), js(r#"{ "max": 1, "stesp": 10 }"#)),
        "options.stesp: unknown field; did you mean steps?",
    );
    expect(
        equilibria(js(&chain), js(r#"{ "max_angel": 3 }"#)),
        "options.max_angel: unknown field; did you mean max_angle?",
    );
}

#[wasm_bindgen_test]
fn rig_parameters_are_strict() {
    let rods = js("[0.1, 0.1]");
    expect(
        rig_statics(js(r#"{ "flexure_lenght": 0.5 }"#), rods.clone(), NONE),
        "params.flexure_lenght: unknown field; did you mean flexure_length?",
    );
    expect(
        rig_statics(NONE, rods, js(r#"{ "unknows": [] }"#)),
        "previous.unknows: unknown field; did you mean unknowns?",
    );
    let track = r#"{ "trajectory": { "kind": "line", "x": 1, "amplitude": 0.01, "period": 5, "amplitdue": 1 }, "feedforward": "hinge" }"#;
    let e = RigTracker::new(NONE, js(track)).map(|_| JsValue::NULL);
    expect(
        e,
        "options.trajectory.amplitdue: unknown field; did you mean amplitude?",
    );
    expect(
        linkage_curve(NONE, js(r#"{ "form": 0.06 }"#)),
        "options.form: unknown field; did you mean from?",
    );
}
