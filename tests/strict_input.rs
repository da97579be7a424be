//! Strict input (issue 32): every object the JS API reads rejects an unknown field, naming
//! its full path and the nearest known name, through the one mechanism of
//! `flexlab::scenario::strict` (here over serde_json; tests/wasm_strict.rs over the JS values).

use flexlab::scenario::strict::{self, fields_of};
use flexlab::scenario::{MechanismScenario, Scenario, Segment};
use serde::de::DeserializeOwned;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// Strictly parse `json` as a `T`; the error as "field: reason".
fn read<T: DeserializeOwned>(json: &str, root: &str) -> Result<T, String> {
    let mut de = serde_json::Deserializer::from_str(json);
    strict::deserialize(&mut de).map_err(|e| e.at(root).to_string())
}

fn rejects<T: DeserializeOwned + std::fmt::Debug>(json: &str, root: &str, expected: &str) {
    let e = read::<T>(json, root).expect_err(json);
    // serde_json adds the position to the reason
    let e = e.split(" at line ").next().unwrap();
    assert_eq!(e, expected, "{json}");
}

const FLEX: &str = r#"{ "flexure": { "length": 1, "ei": 1 } }"#;

fn chain(extra: &str) -> String {
    format!(r#"{{ "segments": [ {FLEX} ]{extra} }}"#)
}

#[test]
fn the_issue_typos_are_named_with_the_nearest_field() {
    rejects::<Scenario>(
        &chain(r#", "laods": [ { "segment": 0, "force": [0, 1] } ]"#),
        "",
        "laods: unknown field; did you mean loads?",
    );
    rejects::<Scenario>(
        r#"{ "segments": [ { "flexure": { "length": 1, "ei": 1, "EI": 5 } } ] }"#,
        "",
        "segments[0].flexure.EI: unknown field; did you mean ei?",
    );
    rejects::<Scenario>(
        &chain(r#", "modle": "scm""#),
        "",
        "modle: unknown field; did you mean model?",
    );
    rejects::<Scenario>(
        &chain(r#", "loads": [ { "segment": 0, "momnet": 3 } ]"#),
        "",
        "loads[0].momnet: unknown field; did you mean moment?",
    );
}

#[test]
fn every_object_of_the_chain_format_is_strict() {
    let cases = [
        (
            r#", "options": { "mode": 4 }"#,
            "options.mode: unknown field; did you mean modes?",
        ),
        (
            r#", "base": { "x": 0, "angel": 1 }"#,
            "base.angel: unknown field; did you mean angle?",
        ),
        (
            r#", "probes": [ { "segment": 0, "at": [0, 0], "side": 1 } ]"#,
            "probes[0].side: unknown field; expected one of segment, at",
        ),
        (
            r#", "tendon": { "tension": 1, "rout": [] }"#,
            "tendon.rout: unknown field; did you mean route?",
        ),
        (
            r#", "tendon": { "tension": 1, "route": [ { "segment": -1, "att": [0, 0] } ] }"#,
            "tendon.route[0].att: unknown field; did you mean at?",
        ),
    ];
    for (extra, expected) in cases {
        rejects::<Scenario>(&chain(extra), "", expected);
    }
    rejects::<Scenario>(
        r#"{ "segments": [ { "rigid": { "length": 1, "angle": 0, "lenght": 2 } } ] }"#,
        "",
        "segments[0].rigid.lenght: unknown field; did you mean length?",
    );
    rejects::<Scenario>(
        r#"{ "segments": [ { "flexure": { "length": 1, "section": { "width": 1, "thicknes": 1 }, "material": { "E": 1 } } } ] }"#,
        "",
        "segments[0].flexure.section.thicknes: unknown field; did you mean thickness?",
    );
    rejects::<Scenario>(
        r#"{ "segments": [ { "flexure": { "length": 1, "section": { "width": 1, "thickness": 1 }, "material": { "E": 1, "yeild": 2 } } } ] }"#,
        "",
        "segments[0].flexure.material.yeild: unknown field; did you mean yield?",
    );
    rejects::<Scenario>(
        r#"{ "segments": [ { "flexur": { "length": 1, "ei": 1 } } ] }"#,
        "",
        "segments[0]: unknown value; did you mean flexure?",
    );
}

#[test]
fn every_object_of_the_mechanism_format_is_strict() {
    let body = r#"{ "pose": { "x": 1, "y": 0, "angle": 0 }, "mass": 1 }"#;
    let flexure = r#"{ "length": 1, "ei": 1, "base": { "body": -1 }, "tip": { "body": 0 } }"#;
    let mech = |bodies: &str, flexures: &str, extra: &str| {
        format!(r#"{{ "bodies": [ {bodies} ], "flexures": [ {flexures} ]{extra} }}"#)
    };
    let ok = mech(
        body,
        flexure,
        r#", "drives": [ { "body": 0, "x": 1 } ], "loads": [ { "body": 0, "force": [0, 1] } ], "probes": [ { "body": 0 } ]"#,
    );
    read::<MechanismScenario>(&ok, "").expect("a well-formed mechanism");
    let cases = [
        (
            mech(body, flexure, r#", "drive": []"#),
            "drive: unknown field; did you mean drives?",
        ),
        (
            mech(r#"{ "pose": { "x": 1 }, "mas": 1 }"#, flexure, ""),
            "bodies[0].mas: unknown field; did you mean mass?",
        ),
        (
            mech(r#"{ "pose": { "x": 1, "anlge": 0 } }"#, flexure, ""),
            "bodies[0].pose.anlge: unknown field; did you mean angle?",
        ),
        (
            mech(
                body,
                r#"{ "length": 1, "ei": 1, "base": { "body": -1, "angl": 0 } }"#,
                "",
            ),
            "flexures[0].base.angl: unknown field; did you mean angle?",
        ),
        (
            mech(
                body,
                r#"{ "length": 1, "ei": 1, "base": { "body": -1 }, "tip": { "bdy": 0 } }"#,
                "",
            ),
            "flexures[0].tip.bdy: unknown field; did you mean body?",
        ),
        (
            mech(
                body,
                r#"{ "length": 1, "Ei": 1, "base": { "body": -1 } }"#,
                "",
            ),
            "flexures[0].Ei: unknown field; did you mean ei?",
        ),
        (
            mech(
                body,
                flexure,
                r#", "drives": [ { "body": 0, "angel": 1 } ]"#,
            ),
            "drives[0].angel: unknown field; did you mean angle?",
        ),
        (
            mech(
                body,
                flexure,
                r#", "loads": [ { "body": 0, "forse": [0, 1] } ]"#,
            ),
            "loads[0].forse: unknown field; did you mean force?",
        ),
        (
            mech(
                body,
                flexure,
                r#", "probes": [ { "body": 0, "ta": [0, 0] } ]"#,
            ),
            "probes[0].ta: unknown field; did you mean at?",
        ),
    ];
    for (json, expected) in cases {
        rejects::<MechanismScenario>(&json, "", expected);
    }
}

#[test]
fn options_and_rig_parameters_are_strict() {
    use flexlab::analysis::{EquilibriaOptions, PathOptions};
    use flexlab::rig::linkage::LinkageParams;
    use flexlab::rig::{RigParams, TrackOptions};
    use flexlab::scenario::modes::ModesOptions;
    rejects::<ModesOptions>(
        r#"{ "cout": 3 }"#,
        "options",
        "options.cout: unknown field; did you mean count?",
    );
    rejects::<PathOptions>(
        r#"{ "max": 1, "step": 10 }"#,
        "options",
        "options.step: unknown field; did you mean steps?",
    );
    rejects::<EquilibriaOptions>(
        r#"{ "maxangle": 1 }"#,
        "options",
        "options.maxangle: unknown field; did you mean max_angle?",
    );
    rejects::<RigParams>(
        r#"{ "flexure_EI": 1 }"#,
        "params",
        "params.flexure_EI: unknown field; did you mean flexure_ei?",
    );
    rejects::<LinkageParams>(
        r#"{ "clmap": 1 }"#,
        "params",
        "params.clmap: unknown field; did you mean clamp?",
    );
    rejects::<TrackOptions>(
        r#"{ "trajectory": { "kind": "circle", "centre": [1, 0], "radius": 0.02, "period": 5 }, "feedforward": "flexure", "sheme": "bdf2" }"#,
        "options",
        "options.sheme: unknown field; did you mean scheme?",
    );
    rejects::<TrackOptions>(
        r#"{ "trajectory": { "kind": "circle", "centre": [1, 0], "radius": 0.02, "period": 5 }, "feedforward": "flexure", "scheme": "bdf3" }"#,
        "options",
        "options.scheme: unknown value; did you mean bdf2?",
    );
    // an internally tagged enum is read whole by serde (`deny_unknown_fields` on it)
    rejects::<TrackOptions>(
        r#"{ "trajectory": { "kind": "circle", "centre": [1, 0], "radius": 0.02, "period": 5, "radios": 1 }, "feedforward": "flexure" }"#,
        "options",
        "options.trajectory.radios: unknown field; did you mean radius?",
    );
}

#[test]
fn well_formed_input_still_reads_alike() {
    let json = r#"{ "model": "scm", "options": { "modes": 4 }, "base": { "x": 1 },
        "segments": [ { "flexure": { "length": 1, "ei": 2 } }, { "rigid": { "length": 0.5 } } ],
        "loads": [ { "segment": 1, "at": [0.1, 0], "force": [0, 1], "moment": 0.5 } ],
        "probes": [ { "segment": 0 } ], "tendon": { "tension": 0.5, "route": [ { "segment": -1, "at": [0, 0.1] }, { "segment": 1 } ] } }"#;
    let strict: Scenario = read(json, "").unwrap();
    let plain: Scenario = serde_json::from_str(json).unwrap();
    assert_eq!(strict, plain);
    // a missing field is still named by its own path
    assert_eq!(
        read::<Scenario>(r#"{ "segments": [ { "flexure": { "ei": 1 } } ] }"#, "").unwrap_err(),
        "segments[0].flexure.length: missing field `length` at line 1 column 40"
    );
}

#[test]
fn fields_of_lists_what_the_derive_knows() {
    assert_eq!(
        fields_of::<Scenario>(None),
        ["model", "options", "base", "segments", "loads", "probes", "tendon", "gravity"]
    );
    assert_eq!(
        fields_of::<Segment>(Some("flexure")),
        ["length", "ei", "section", "material", "mass_per_length"]
    );
    assert_eq!(fields_of::<Segment>(Some("rigid")), ["length", "angle"]);
    assert!(fields_of::<f64>(None).is_empty());
}

/// The keys of a JSON object.
fn keys(v: &serde_json::Value) -> Vec<String> {
    v.as_object().unwrap().keys().cloned().collect()
}

#[test]
fn previous_results_are_strict_and_their_fields_are_the_results() {
    let s: Scenario = read(&chain(""), "").unwrap();
    let r = serde_json::to_value(flexlab::solve(&s, None).unwrap()).unwrap();
    let m: MechanismScenario = read(
        r#"{ "bodies": [ { "pose": { "x": 1 } } ], "flexures": [ { "length": 1, "ei": 1, "base": { "body": -1 }, "tip": { "body": 0 } } ] }"#,
        "",
    )
    .unwrap();
    let mr = serde_json::to_value(flexlab::scenario::solve_mechanism(&m, None).unwrap()).unwrap();
    let mut all: Vec<String> = keys(&r).into_iter().chain(keys(&mr)).collect();
    all.push("warm_only".into());
    all.sort();
    all.dedup();
    let mut known: Vec<String> = strict::PREVIOUS.iter().map(|s| s.to_string()).collect();
    known.sort();
    assert_eq!(all, known);
    let e = strict::check_keys("previous", ["model", "stat"], strict::PREVIOUS).unwrap_err();
    assert_eq!(
        e.to_string(),
        "previous: unknown field; did you mean state?".replace("previous:", "previous.stat:")
    );
    // the rig's previous is its statics result: the state's fields, shapes and linkage
    let rig = flexlab::rig::Rig::new(Default::default()).unwrap();
    let st = rig.statics(rig.nominal_rods(), None).unwrap();
    let mut k = keys(&serde_json::to_value(&st).unwrap());
    k.extend(["shapes".to_string(), "linkage".to_string()]);
    k.sort();
    let mut known: Vec<String> = strict::RIG_PREVIOUS.iter().map(|s| s.to_string()).collect();
    known.sort();
    assert_eq!(k, known);
}
