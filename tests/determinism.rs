//! Determinism: native and wasm32 give the same numbers. The reference cases' results are
//! recorded natively in `tests/data/reference-results.json`; this test recomputes them and
//! asserts agreement to 1e-12 relative — natively (`cargo test`) and compiled to wasm32 under
//! Node (`make test-wasm`), so native and wasm agree with each other to 2e-12.
//!
//! Regenerate the record (natively) after a deliberate change of the numerics:
//! `FLEXLAB_UPDATE_REFERENCE=1 cargo test --test determinism`.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use flexlab::{solve, Scenario, SolveResult};
use serde_json::{json, Value};

const RECORD: &str = include_str!("data/reference-results.json");
const PATH: &str = "tests/data/reference-results.json";

fn single(model: &str, options: Value, force: [f64; 2], moment: f64) -> Value {
    json!({ "model": model, "options": options,
            "segments": [ { "flexure": { "length": 1.0, "ei": 1.0 } } ],
            "loads": [ { "segment": 0, "force": force, "moment": moment } ],
            "probes": [ { "segment": 0 } ] })
}

fn finger(model: &str) -> Value {
    json!({ "model": model, "options": { "modes": 3, "elements": 16 },
      "segments": [ { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 3 } },
                    { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 2.5 } } ],
      "loads": [ { "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.05], "moment": 0 } ],
      "tendon": { "tension": 1.5, "route": [ { "segment": -1, "at": [-0.2, 0.3] },
                  { "segment": 1, "at": [-2.9, 0.3] }, { "segment": 1, "at": [-0.1, 0.3] },
                  { "segment": 3, "at": [-2.4, 0.3] } ] },
      "probes": [ { "segment": 1, "at": [-1.5, 0.3] }, { "segment": 3, "at": [-1.25, 0.3] } ] })
}

/// (name, scenario): single flexures in every model at small, large and combined loads
/// (simple and multiple shooting for the exact elastica), a post-buckled axial case, and the
/// two-link finger in every model.
fn cases() -> Vec<(String, Value)> {
    let mut out = Vec::new();
    for (model, options) in [
        ("exact", json!({})),
        ("scm", json!({ "modes": 3 })),
        ("scm", json!({ "modes": 8 })),
        ("cc", json!({})),
        ("prb", json!({})),
        ("fem", json!({ "elements": 16 })),
    ] {
        for (load, force, moment) in [
            ("fy=1", [0.0, 1.0], 0.0),
            ("fy=20", [0.0, 20.0], 0.0),
            ("combined", [-1.0, 2.0], 0.5),
            ("axial post-buckled", [-3.4375929, 0.0], 0.0),
        ] {
            let tag = options.get("modes").or(options.get("elements"));
            let name = match tag {
                Some(t) => format!("{model}-{t} {load}"),
                None => format!("{model} {load}"),
            };
            out.push((name, single(model, options.clone(), force, moment)));
        }
    }
    out.push((
        "exact fy=200 (multiple shooting)".into(),
        single("exact", json!({}), [0.0, 200.0], 0.0),
    ));
    for model in ["exact", "scm", "cc", "prb", "fem"] {
        out.push((format!("finger {model}"), finger(model)));
    }
    out
}

/// The numbers compared: status, tip pose, tip compliance, base moment, energy, probes.
fn numbers(r: &SolveResult) -> Vec<f64> {
    let mut v = vec![
        f64::from(u8::from(r.status == "converged")),
        f64::from(u8::from(r.stable)),
        r.tip.x,
        r.tip.y,
        r.tip.angle,
        r.base_moment,
        r.energy,
    ];
    v.extend(r.tip_compliance.iter().flatten());
    for p in &r.probes {
        v.extend(p.position);
        v.extend(p.compliance.iter().flatten());
    }
    v
}

fn compute() -> Vec<(String, Vec<f64>)> {
    cases()
        .into_iter()
        .map(|(name, s)| {
            let s: Scenario = serde_json::from_value(s).unwrap();
            let r = solve(&s, None).unwrap();
            (name, numbers(&r))
        })
        .collect()
}

#[test]
fn reference_results_match_the_record() {
    let now = compute();
    #[cfg(not(target_arch = "wasm32"))]
    if std::env::var_os("FLEXLAB_UPDATE_REFERENCE").is_some() {
        let map: serde_json::Map<String, Value> =
            now.iter().map(|(k, v)| (k.clone(), json!(v))).collect();
        let text = serde_json::to_string_pretty(&Value::Object(map)).unwrap() + "\n";
        std::fs::write(PATH, text).unwrap();
        return;
    }
    let record: serde_json::Map<String, Value> = serde_json::from_str(RECORD).unwrap();
    assert_eq!(
        record.len(),
        now.len(),
        "{PATH} has other cases: regenerate it"
    );
    let mut worst = 0.0f64;
    for (name, got) in &now {
        let want: Vec<f64> = serde_json::from_value(record[name].clone())
            .unwrap_or_else(|_| panic!("{PATH} lacks {name}"));
        assert_eq!(want.len(), got.len(), "{name}");
        // Relative to the case's largest number of the same kind (poses and compliances),
        // so that components that vanish are compared at the scale of the others.
        let scale = want.iter().fold(1e-300f64, |m, x| m.max(x.abs()));
        for (i, (a, b)) in want.iter().zip(got).enumerate() {
            let d = (a - b).abs() / (a.abs().max(1e-3 * scale));
            worst = worst.max(d);
            assert!(
                d <= 1e-12,
                "{name}[{i}]: recorded {a:e}, now {b:e} (relative {d:e})"
            );
        }
    }
    println!(
        "determinism: {} cases, worst relative difference {worst:e}",
        now.len()
    );
}
