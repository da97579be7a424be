//! The JS boundary under Node: conversions, every error path, and that the module keeps
//! working after bad calls. wasm32 only (run by `make test` through wasm-bindgen-test-runner).
#![cfg(target_arch = "wasm32")]

use flexlab::bindings::{solve, version};
use js_sys::{Array, Reflect, JSON};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn js(json: &str) -> JsValue {
    JSON::parse(json).unwrap()
}

fn get(v: &JsValue, path: &[&str]) -> JsValue {
    let mut cur = v.clone();
    for p in path {
        cur = if let Ok(i) = p.parse::<u32>() {
            Reflect::get_u32(&cur, i).unwrap()
        } else {
            Reflect::get(&cur, &JsValue::from_str(p)).unwrap()
        };
    }
    cur
}

fn num(v: &JsValue, path: &[&str]) -> f64 {
    get(v, path)
        .as_f64()
        .unwrap_or_else(|| panic!("{path:?} is not a number"))
}

const GOOD: &str = r#"{ "model": "exact", "options": { "modes": 3 },
  "segments": [ { "flexure": { "length": 1.0, "ei": 1.0 } } ],
  "loads": [ { "segment": 0, "at": [0, 0], "force": [0.0, 1.0], "moment": 0.0 } ],
  "probes": [ { "segment": 0, "at": [0, 0] } ] }"#;

/// The message of a rejected `solve`, after checking that the error is a JS `Error` whose
/// `field` property names the path its message starts with.
fn error_message(scenario: JsValue, previous: JsValue) -> String {
    let v = solve(scenario, previous).expect_err("should be rejected");
    message_with_field(v)
}

fn message_with_field(v: JsValue) -> String {
    let field = Reflect::get(&v, &"field".into())
        .ok()
        .and_then(|f| f.as_string())
        .expect("the error has a string `field`");
    let err: js_sys::Error = v.dyn_into().expect("a JS Error");
    let msg = String::from(err.message());
    assert!(
        msg.starts_with(&format!("{field}: ")),
        "field {field:?} is not the start of {msg:?}"
    );
    msg
}

#[wasm_bindgen_test]
fn result_has_the_contract_shape() {
    let r = solve(js(GOOD), JsValue::UNDEFINED).unwrap();
    assert_eq!(get(&r, &["status"]).as_string().unwrap(), "converged");
    assert_eq!(get(&r, &["stable"]).as_bool(), Some(true));
    for k in ["x", "y", "angle"] {
        assert!(num(&r, &["segments", "0", "end", k]).is_finite());
    }
    let xs = get(&r, &["segments", "0", "shape", "x"]);
    assert!(Array::is_array(&xs));
    assert!(Array::from(&xs).length() > 10);
    let pos = get(&r, &["probes", "0", "position"]);
    assert_eq!(Array::from(&pos).length(), 2);
    let c = get(&r, &["probes", "0", "compliance"]);
    assert_eq!(Array::from(&c).length(), 2);
    assert!(num(&r, &["probes", "0", "compliance", "1", "1"]) > 0.0);
    assert!(
        num(&r, &["probes", "0", "ellipse", "major"])
            >= num(&r, &["probes", "0", "ellipse", "minor"])
    );
    let a = num(&r, &["probes", "0", "ellipse", "angle"]);
    assert!(a > -std::f64::consts::FRAC_PI_2 && a <= std::f64::consts::FRAC_PI_2);
    assert_eq!(Array::from(&get(&r, &["tip_compliance"])).length(), 3);
    assert!(num(&r, &["energy"]) > 0.0);
    assert!(num(&r, &["tip", "y"]) > 0.0);
}

#[wasm_bindgen_test]
fn warm_start_from_previous_result() {
    let r1 = solve(js(GOOD), JsValue::UNDEFINED).unwrap();
    let s2 = js(&GOOD.replace("[0.0, 1.0]", "[0.0, 1.05]"));
    let cold = solve(s2.clone(), JsValue::NULL).unwrap();
    let warm = solve(s2, r1).unwrap();
    assert!((num(&cold, &["tip", "y"]) - num(&warm, &["tip", "y"])).abs() < 1e-10);
    assert!(num(&warm, &["iterations"]) < num(&cold, &["iterations"]));
}

#[wasm_bindgen_test]
fn every_error_names_its_field_and_the_module_survives() {
    let cases: &[(&str, &str)] = &[
        (
            r#"{ "model": "bogus", "segments": [ { "flexure": { "length": 1, "ei": 1 } } ] }"#,
            "model",
        ),
        (
            r#"{ "segments": [ { "flexure": { "length": -1, "ei": 1 } } ] }"#,
            "segments[0].flexure.length",
        ),
        (
            r#"{ "segments": [ { "flexure": { "length": 1, "ei": 0 } } ] }"#,
            "segments[0].flexure.ei",
        ),
        (
            r#"{ "segments": [ { "flexure": { "ei": 1 } } ] }"#,
            "length",
        ),
        (
            r#"{ "segments": [ { "flexure": { "length": "a", "ei": 1 } } ] }"#,
            "segments[0].flexure.length",
        ),
        (
            r#"{ "segments": [ { "flexure": { "length": 1, "ei": 1 } } ], "loads": [ { "segment": 5, "force": [0, 1] } ] }"#,
            "loads[0].segment",
        ),
        (
            r#"{ "segments": [ { "flexure": { "length": 1, "ei": 1 } } ], "loads": [ { "segment": 0, "force": [0] } ] }"#,
            "loads[0].force",
        ),
        (
            r#"{ "segments": [ { "flexure": { "length": 1, "ei": 1 } } ], "probes": [ { "segment": 1 } ] }"#,
            "probes[0].segment",
        ),
        (
            r#"{ "model": "scm", "options": { "modes": 2.5 }, "segments": [ { "flexure": { "length": 1, "ei": 1 } } ] }"#,
            "options.modes",
        ),
        (r#"{ "segments": [] }"#, "segments"),
        (r#"{ "loads": [] }"#, "segments"),
    ];
    for _ in 0..3 {
        for (json, field) in cases {
            let e = solve(js(json), JsValue::UNDEFINED).expect_err("should be rejected");
            let f = Reflect::get(&e, &"field".into())
                .ok()
                .and_then(|f| f.as_string());
            assert!(
                f.as_deref().is_some_and(|f| f.contains(field)),
                "{json}: field {f:?} does not name {field}"
            );
            let msg = message_with_field(e);
            assert!(
                msg.contains(field),
                "{json}: message {msg:?} does not name {field}"
            );
        }
        // Non-finite numbers cannot be written in JSON: build them in JS.
        let s = js(GOOD);
        Reflect::set(
            &get(&s, &["loads", "0"]),
            &"moment".into(),
            &JsValue::from_f64(f64::NAN),
        )
        .unwrap();
        assert!(error_message(s, JsValue::UNDEFINED).starts_with("loads[0].moment"));
        let s = js(GOOD);
        Reflect::set(
            &get(&s, &["segments", "0", "flexure"]),
            &"length".into(),
            &JsValue::from_f64(f64::INFINITY),
        )
        .unwrap();
        assert!(error_message(s, JsValue::UNDEFINED).starts_with("segments[0].flexure.length"));
        assert!(error_message(JsValue::from_str("x"), JsValue::UNDEFINED).starts_with("scenario"));
        assert!(error_message(JsValue::NULL, JsValue::UNDEFINED).starts_with("scenario"));
        assert!(
            error_message(js(GOOD), js(r#"{ "state": { "q": "zz" } }"#)).starts_with("previous")
        );
        // Still works.
        let r = solve(js(GOOD), JsValue::UNDEFINED).unwrap();
        assert_eq!(get(&r, &["status"]).as_string().unwrap(), "converged");
    }
    assert!(!version().is_empty());
}

const FINGER: &str = r#"{ "model": "scm", "options": { "modes": 3, "elements": 16 },
  "base": { "x": 0, "y": 0, "angle": 0 },
  "segments": [ { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 3 } },
                { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 2.5 } } ],
  "loads":  [ { "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.2], "moment": 0 } ],
  "tendon": { "tension": 0.5, "route": [ { "segment": -1, "at": [-0.2, 0.3] },
              { "segment": 1, "at": [-2.9, 0.3] }, { "segment": 1, "at": [-0.1, 0.3] },
              { "segment": 3, "at": [-2.4, 0.3] } ] },
  "probes": [ { "segment": 1, "at": [-1.5, 0.3] }, { "segment": 3, "at": [-1.25, 0.3] } ] }"#;

#[wasm_bindgen_test]
fn chain_fields_for_every_model() {
    for m in flexlab::models::registry::NAMES {
        let r = solve(
            js(&FINGER.replace(r#""model": "scm""#, &format!(r#""model": "{m}""#))),
            JsValue::UNDEFINED,
        )
        .unwrap();
        assert_eq!(
            get(&r, &["status"]).as_string().unwrap(),
            "converged",
            "{m}"
        );
        assert_eq!(get(&r, &["model"]).as_string().unwrap(), m);
        assert_eq!(Array::from(&get(&r, &["segments"])).length(), 4);
        assert_eq!(
            get(&r, &["segments", "1", "kind"]).as_string().unwrap(),
            "rigid"
        );
        assert_eq!(Array::from(&get(&r, &["probes"])).length(), 2);
        assert!(num(&r, &["tendon", "length"]) > 0.0);
        assert_eq!(Array::from(&get(&r, &["tendon", "path", "x"])).length(), 4);
        assert!(num(&r, &["probes", "1", "ellipse", "major"]) > 0.0);
        // Warm start from the previous result.
        let again = solve(
            js(&FINGER.replace(r#""model": "scm""#, &format!(r#""model": "{m}""#))),
            r,
        )
        .unwrap();
        assert_eq!(get(&again, &["status"]).as_string().unwrap(), "converged");
    }
}

#[wasm_bindgen_test]
fn chain_errors_name_their_field() {
    let cases: &[(&str, &str, &str)] = &[
        (r#""tension": 0.5"#, r#""tension": -1"#, "tendon.tension"),
        (r#""tension": 0.5"#, r#""tension": "big""#, "tendon.tension"),
        (
            r#"{ "segment": 1, "at": [-2.9, 0.3] }"#,
            r#"{ "segment": 9, "at": [-2.9, 0.3] }"#,
            "tendon.route[1].segment",
        ),
        (
            r#""segment": 3, "at": [-1.25, 0.3], "force""#,
            r#""segment": 4, "at": [-1.25, 0.3], "force""#,
            "loads[0].segment",
        ),
        (
            r#"{ "segment": 1, "at": [-1.5, 0.3] }"#,
            r#"{ "segment": 7, "at": [-1.5, 0.3] }"#,
            "probes[0].segment",
        ),
        (r#""elements": 16"#, r#""elements": 0"#, "__fem__"),
        (
            r#"{ "rigid": { "length": 3 } }"#,
            r#"{ "rigid": { "length": -3 } }"#,
            "segments[1].rigid.length",
        ),
        (
            r#"{ "rigid": { "length": 3 } }"#,
            r#"{ "hinge": { "length": 3 } }"#,
            "segments[1]",
        ),
    ];
    for (from, to, field) in cases {
        let mut json = FINGER.replace(from, to);
        let mut field = *field;
        if field == "__fem__" {
            json = json.replace(r#""model": "scm""#, r#""model": "fem""#);
            field = "options.elements";
        }
        let msg = error_message(js(&json), JsValue::UNDEFINED);
        assert!(
            msg.contains(field),
            "{to}: message {msg:?} does not name {field}"
        );
    }
    // An empty route.
    let s = js(FINGER);
    Reflect::set(&get(&s, &["tendon"]), &"route".into(), &Array::new()).unwrap();
    assert!(error_message(s, JsValue::UNDEFINED).starts_with("tendon.route"));
    // Non-finite tension, built in JS.
    let s = js(FINGER);
    Reflect::set(
        &get(&s, &["tendon"]),
        &"tension".into(),
        &JsValue::from_f64(f64::NAN),
    )
    .unwrap();
    assert!(error_message(s, JsValue::UNDEFINED).starts_with("tendon.tension"));
    let r = solve(js(FINGER), JsValue::UNDEFINED).unwrap();
    assert_eq!(get(&r, &["status"]).as_string().unwrap(), "converged");
}

#[wasm_bindgen_test]
fn analyses_and_rig_through_the_boundary() {
    use flexlab::bindings::{equilibria, load_path, rig_defaults, rig_statics, RigTracker};
    let single = r#"{ "segments": [ { "flexure": { "length": 1, "ei": 1 } } ],
                     "loads": [ { "segment": 0, "force": [-10, 0] } ] }"#;
    let e = equilibria(js(single), JsValue::UNDEFINED).unwrap();
    assert_eq!(Array::from(&get(&e, &["equilibria"])).length(), 3);
    let p = load_path(js(single), js(r#"{ "max": 0.5, "steps": 20 }"#)).unwrap();
    let lb = num(&p, &["bifurcations", "0", "lambda"]);
    assert!(
        (10.0 * lb - std::f64::consts::PI.powi(2) / 4.0).abs() < 1e-6,
        "{lb}"
    );
    let msg = error_message_of(load_path(js(single), js(r#"{ "max": -1 }"#)));
    assert!(msg.starts_with("options.max"), "{msg}");
    let msg = error_message_of(equilibria(js(FINGER), JsValue::UNDEFINED));
    assert!(msg.starts_with("segments"), "{msg}");

    let d = rig_defaults().unwrap();
    let nominal = get(&d, &["nominal_rods"]);
    let s = rig_statics(JsValue::NULL, nominal.clone(), JsValue::UNDEFINED).unwrap();
    assert!(num(&s, &["end", "0"]) > 1.0);
    assert!(num(&s, &["forces", "0"]) > 100.0);
    assert!(Array::from(&get(&s, &["shapes", "0", "x"])).length() > 10);
    let again = rig_statics(JsValue::NULL, nominal, s.clone()).unwrap();
    assert!((num(&again, &["end", "1"]) - num(&s, &["end", "1"])).abs() < 1e-9);
    let msg = error_message_of(rig_statics(JsValue::NULL, js("[0.1]"), JsValue::UNDEFINED));
    assert!(msg.starts_with("rods"), "{msg}");
    let opts = js(
        r#"{ "trajectory": { "kind": "circle", "centre": [1.0, 0.0], "radius": 0.025, "period": 5 },
                      "dt": 0.25, "feedforward": "hinge", "simulation": "static" }"#,
    );
    let mut t = RigTracker::new(JsValue::NULL, opts).unwrap();
    assert_eq!(t.steps(), 20);
    while !t.done() {
        t.advance(5);
    }
    let r = t.result().unwrap();
    assert_eq!(Array::from(&get(&r, &["t"])).length(), 21);
    assert!(num(&r, &["max_error", "1"]) > 5e-3);
    let bad = js(r#"{ "trajectory": { "kind": "spiral" }, "feedforward": "hinge" }"#);
    let msg = RigTracker::new(JsValue::NULL, bad)
        .err()
        .map(message_with_field);
    assert!(msg.unwrap().starts_with("options"));
}

fn error_message_of(r: Result<JsValue, JsValue>) -> String {
    message_with_field(r.expect_err("should be rejected"))
}

/// Deep equality of two JS values: same keys in the same order, numbers by `Object.is`
/// (NaN equals NaN, 0 and −0 differ), same array lengths.
fn same(a: &JsValue, b: &JsValue, path: &str) -> Result<(), String> {
    if Array::is_array(a) || Array::is_array(b) {
        let (a, b) = (Array::from(a), Array::from(b));
        if a.length() != b.length() {
            return Err(format!("{path}: lengths {} vs {}", a.length(), b.length()));
        }
        for i in 0..a.length() {
            same(&a.get(i), &b.get(i), &format!("{path}[{i}]"))?;
        }
        return Ok(());
    }
    if a.is_object() && b.is_object() {
        let (ka, kb) = (
            js_sys::Object::keys(a.unchecked_ref::<js_sys::Object>()),
            js_sys::Object::keys(b.unchecked_ref::<js_sys::Object>()),
        );
        let (ka, kb): (Vec<String>, Vec<String>) = (
            ka.iter().filter_map(|k| k.as_string()).collect(),
            kb.iter().filter_map(|k| k.as_string()).collect(),
        );
        if ka != kb {
            return Err(format!("{path}: keys {ka:?} vs {kb:?}"));
        }
        for k in &ka {
            let key = JsValue::from_str(k);
            same(
                &Reflect::get(a, &key).unwrap(),
                &Reflect::get(b, &key).unwrap(),
                &format!("{path}.{k}"),
            )?;
        }
        return Ok(());
    }
    if js_sys::Object::is(a, b) {
        Ok(())
    } else {
        Err(format!("{path}: {a:?} vs {b:?}"))
    }
}

/// `solve` builds its result from one array of numbers (bindings::encode / flexlab_result):
/// it must equal the generic serde-wasm-bindgen conversion exactly, for every model, chains
/// with tendons, probes, and results that did not converge (NaN fields).
#[wasm_bindgen_test]
fn fast_result_conversion_equals_the_generic_one() {
    let finger = |model: &str, t: f64| {
        format!(
            r#"{{"model":"{model}","options":{{"modes":3,"elements":16}},"segments":[{{"flexure":{{"length":1,"ei":1}}}},{{"rigid":{{"length":3}}}},{{"flexure":{{"length":1,"ei":1}}}},{{"rigid":{{"length":2.5,"angle":0.1}}}}],"loads":[{{"segment":3,"at":[-1.25,0.3],"force":[0,-0.05],"moment":0}}],"tendon":{{"tension":{t},"route":[{{"segment":-1,"at":[-0.2,0.3]}},{{"segment":1,"at":[-2.9,0.3]}},{{"segment":1,"at":[-0.1,0.3]}},{{"segment":3,"at":[-2.4,0.3]}}]}},"probes":[{{"segment":1,"at":[-1.5,0.3]}},{{"segment":3,"at":[-1.25,0.3]}}]}}"#
        )
    };
    let mut cases: Vec<String> = Vec::new();
    for model in flexlab::models::registry::NAMES {
        cases.push(GOOD.replace("\"exact\"", &format!("\"{model}\"")));
        cases.push(finger(model, 1.5));
    }
    // past the models' reach: not converged, NaN compliances, a message
    cases.push(finger("exact", 15.0));
    cases.push(r#"{"model":"scm","segments":[{"flexure":{"length":1,"ei":1}}],"loads":[{"segment":0,"force":[-30,0.001],"moment":0}]}"#.into());
    cases.push(r#"{"segments":[{"flexure":{"length":2,"ei":3}}],"base":{"x":1,"y":-1,"angle":0.5},"loads":[{"segment":-1,"force":[1,1]}],"probes":[]}"#.into());
    // section and material: stress with and without a yield stress (and zero stress: Infinity)
    let strip = r#"{"length":0.03,"section":{"width":0.03,"thickness":0.0004},"material":{"E":193e9,"yield":965e6}}"#;
    let no_yield =
        r#"{"length":0.03,"section":{"width":0.03,"thickness":0.0004},"material":{"E":193e9}}"#;
    for model in flexlab::models::registry::NAMES {
        cases.push(format!(r#"{{"model":"{model}","segments":[{{"flexure":{strip}}},{{"rigid":{{"length":0.01}}}},{{"flexure":{no_yield}}}],"loads":[{{"segment":2,"force":[0,-0.5],"moment":0.01}}]}}"#));
    }
    cases.push(format!(r#"{{"segments":[{{"flexure":{strip}}}]}}"#));
    for json in &cases {
        let fast = solve(js(json), JsValue::UNDEFINED).unwrap();
        let s: flexlab::Scenario = serde_json::from_str(json).unwrap();
        let r = s.validate().unwrap().solve(None);
        let generic = flexlab::bindings::result_via_serde(&r).unwrap();
        if let Err(e) = same(&fast, &generic, "result") {
            panic!("{e}\nscenario {json}");
        }
    }
}

/// A well-formed scenario is read in one crossing (bindings::scenario_fast); it must give
/// exactly the generic reading, and leave everything unusual to the generic path (None).
#[wasm_bindgen_test]
fn fast_scenario_reading_equals_the_generic_one() {
    use flexlab::bindings::{scenario_fast, scenario_via_serde};
    let route = r#"[{"segment":-1,"at":[-0.2,0.3]},{"segment":1},{"segment":3,"at":[-2.4,0.3]}]"#;
    let fine = [
        GOOD.to_string(),
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}]}"#.into(),
        r#"{"model":null,"options":null,"base":null,"tendon":null,"segments":[{"flexure":{"length":1,"ei":2}}]}"#.into(),
        r#"{"model":"fem","options":{"elements":8,"modes":null},"base":{"y":2},"segments":[{"rigid":{"length":0.5}},{"flexure":{"length":1,"ei":1}}],"loads":[{"segment":-1},{"segment":1,"force":[1,-2],"moment":0.3}],"probes":[{"segment":0,"at":[0.1,-0.2]}]}"#.into(),
        format!(r#"{{"model":"scm","options":{{"modes":5}},"segments":[{{"flexure":{{"length":1,"ei":1}}}},{{"rigid":{{"length":3,"angle":-0.2}}}},{{"flexure":{{"length":1,"ei":1}}}},{{"rigid":{{"length":2.5}}}}],"tendon":{{"tension":1.5,"route":{route}}}}}"#),
        // NaN/∞ are read as numbers (validation names them); -0 and big integers too
        r#"{"segments":[{"flexure":{"length":1e308,"ei":-0}}],"loads":[{"segment":0,"force":[1e-300,-5e-324]}]}"#.into(),
    ];
    for json in &fine {
        let fast = scenario_fast(&js(json)).unwrap_or_else(|| panic!("fast path declined {json}"));
        let generic = scenario_via_serde(js(json)).unwrap();
        assert_eq!(fast, generic, "{json}");
    }
    // an unknown key (strict input): the fast path declines, the generic one names it
    let extra = r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"extra":[1,2,3]}"#;
    assert!(
        scenario_fast(&js(extra)).is_none(),
        "fast path took an unknown key"
    );
    let msg = message_with_field(scenario_via_serde(js(extra)).unwrap_err());
    assert!(msg.starts_with("extra: unknown field"), "{msg}");
    let with_nan = js(
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"loads":[{"segment":0,"force":[0,1]}]}"#,
    );
    let f = get(&with_nan, &["loads", "0", "force"]);
    Reflect::set(&f, &JsValue::from(1), &JsValue::from_f64(f64::NAN)).unwrap();
    let fast = scenario_fast(&with_nan).unwrap();
    assert!(fast.loads[0].force[1].is_nan());
    // unusual input: left to the generic path (which gives the error messages)
    let unusual = [
        r#"{"model":"nope","segments":[{"flexure":{"length":1,"ei":1}}]}"#,
        r#"{"model":3,"segments":[{"flexure":{"length":1,"ei":1}}]}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1},"rigid":{"length":1}}]}"#,
        r#"{"segments":[{"beam":{"length":1}}]}"#,
        r#"{"segments":[{"flexure":{"length":"1","ei":1}}]}"#,
        r#"{"segments":[{"flexure":{"length":1}}]}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1,"section":{"width":1,"thickness":0.1}}}]}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1,"material":{"E":1}}}]}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"loads":[{"segment":0.5}]}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"loads":[{"segment":0,"at":null}]}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"loads":[{"segment":0,"at":[1,2,3]}]}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"loads":null}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"base":{"x":null}}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"options":{"modes":"3"}}"#,
        r#"{"segments":[{"flexure":{"length":1,"ei":1}}],"tendon":{"tension":1}}"#,
        r#"{"segments":{"0":{"flexure":{"length":1,"ei":1}}}}"#,
        r#"{"loads":[]}"#,
    ];
    for json in unusual {
        assert!(scenario_fast(&js(json)).is_none(), "fast path took {json}");
    }
    // more than 64 entries: the generic path (and validation) reports it
    let many = format!(
        r#"{{"segments":[{}]}}"#,
        vec![r#"{"flexure":{"length":1,"ei":1}}"#; 65].join(",")
    );
    assert!(scenario_fast(&js(&many)).is_none());
    // and through `solve`: the same results either way, warm starts included
    let r1 = solve(js(GOOD), JsValue::UNDEFINED).unwrap();
    let r2 = solve(js(GOOD), r1.clone()).unwrap();
    let slim = js(&format!(
        r#"{{"model":"exact","state":{{"q":{}}}}}"#,
        JSON::stringify(&get(&r1, &["state", "q"]))
            .unwrap()
            .as_string()
            .unwrap()
    ));
    let r3 = solve(js(GOOD), slim).unwrap();
    same(&r2, &r3, "warm").unwrap();
}

const PARALLELOGRAM: &str = r#"{ "model": "exact",
  "bodies": [ { "pose": { "x": 1, "y": 0.25, "angle": 0 } } ],
  "flexures": [
    { "length": 1, "ei": 1, "base": { "body": -1, "at": [0, 0], "angle": 0 }, "tip": { "body": 0 } },
    { "length": 1, "ei": 1, "base": { "body": -1, "at": [0, 0.5], "angle": 0 }, "tip": { "body": 0 } } ],
  "drives": [ { "body": 0, "at": [0, 0], "y": 0.35 } ],
  "probes": [ { "body": 0, "at": [0, 0] } ] }"#;

/// A mechanism (object with `flexures`) goes through `solve` with the mechanism result: the
/// drive holds the stage at y = 0.35, the reaction is the stage force, warm starts from the
/// previous result repeat it, and every model solves it.
#[wasm_bindgen_test]
fn mechanisms_through_solve() {
    let r = solve(js(PARALLELOGRAM), JsValue::UNDEFINED).unwrap();
    assert_eq!(get(&r, &["status"]).as_string().unwrap(), "converged");
    assert!((num(&r, &["bodies", "0", "pose", "y"]) - 0.35).abs() < 1e-12);
    let fy = num(&r, &["reactions", "0", "force", "1"]);
    assert!(
        fy > 0.1 * 24.0 * 0.9 && fy < 0.1 * 24.0 * 1.2,
        "stage force {fy}"
    );
    assert_eq!(
        get(&r, &["flexures"]).dyn_into::<Array>().unwrap().length(),
        2
    );
    assert!(num(&r, &["probes", "0", "compliance", "0", "0"]).is_finite());
    let again = solve(js(PARALLELOGRAM), r.clone()).unwrap();
    assert!((num(&again, &["reactions", "0", "force", "1"]) - fy).abs() < 1e-9 * fy);
    assert!(num(&again, &["iterations"]) < num(&r, &["iterations"]));
    for m in ["scm", "fem", "prb3r"] {
        let s = PARALLELOGRAM.replace(r#""model": "exact""#, &format!(r#""model": "{m}""#));
        let r = solve(js(&s), JsValue::UNDEFINED).unwrap();
        assert_eq!(
            get(&r, &["status"]).as_string().unwrap(),
            "converged",
            "{m}"
        );
        assert_eq!(get(&r, &["model"]).as_string().unwrap(), m);
    }
}

/// Bad mechanisms are rejected with the field named.
#[wasm_bindgen_test]
fn mechanism_errors_name_the_field() {
    for (bad, field) in [
        (
            PARALLELOGRAM.replace(r#""tip": { "body": 0 } } ]"#, r#""tip": { "body": 3 } } ]"#),
            "flexures[1].tip.body",
        ),
        (
            PARALLELOGRAM.replace(
                r#""drives": [ { "body": 0,"#,
                r#""drives": [ { "body": -1,"#,
            ),
            "drives[0].body",
        ),
        (
            PARALLELOGRAM.replace(
                r#""length": 1, "ei": 1, "base": { "body": -1, "at": [0, 0.5]"#,
                r#""length": -1, "ei": 1, "base": { "body": -1, "at": [0, 0.5]"#,
            ),
            "flexures[1].length",
        ),
    ] {
        let msg = error_message(js(&bad), JsValue::UNDEFINED);
        assert!(msg.starts_with(field), "{msg}");
    }
}
