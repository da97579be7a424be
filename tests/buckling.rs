//! `buckling(scenario, {count})` (issue 26): critical load factors of a chain's loads about the
//! path from rest, against Euler's cantilever P_n = ((2n − 1)π/2)² EI/L², and the discretised
//! models converging to it.

mod common;

use common::{sci, CheckRow, Figure};
use flexlab::scenario::buckling::{BucklingOptions, BucklingResult};
use flexlab::Scenario;
use serde_json::{json, Value};

fn cantilever(model: &str, options: Value) -> Scenario {
    serde_json::from_value(json!({
        "segments": [{"flexure": {"length": 1, "ei": 1}}],
        "loads": [{"segment": 0, "force": [-1, 0], "moment": 0}],
        "model": model, "options": options,
    }))
    .expect("scenario")
}

fn buckling(s: &Scenario, count: f64) -> BucklingResult {
    s.validate()
        .expect("valid")
        .buckling(&BucklingOptions { count })
        .expect("buckling")
}

/// Euler's cantilever: the n-th critical load ((2n − 1)π/2)² EI/L².
fn euler(n: usize) -> f64 {
    let k = (2 * n - 1) as f64 * std::f64::consts::FRAC_PI_2;
    k * k
}

/// The largest relative error of the first three critical loads.
fn worst(r: &BucklingResult) -> f64 {
    assert_eq!(r.factors.len(), 3, "{r:?}");
    (1..=3)
        .map(|n| (r.factors[n - 1] / euler(n) - 1.0).abs())
        .fold(0.0, f64::max)
}

/// `v` rounded up at its second significant digit (the bound a "within" figure asserts).
fn ceil2(v: f64) -> f64 {
    let e = 10f64.powi(v.log10().floor() as i32 - 1);
    (v / e).ceil() * e
}

/// Euler's first three critical loads: SCM-12 to 10⁻⁶, FEM converging at second order
/// (measured 2.00 from 32 to 64 elements), and the modes' shapes and signs.
#[test]
fn euler_cantilever_critical_loads_converge_to_the_exact_ones() {
    let scm = worst(&buckling(&cantilever("scm", json!({"modes": 12})), 3.0));
    let fem: Vec<f64> = [16, 32, 64]
        .iter()
        .map(|n| worst(&buckling(&cantilever("fem", json!({"elements": n})), 3.0)))
        .collect();
    let order = (fem[1] / fem[2]).log2();
    CheckRow {
        id: "buckling-euler-cantilever",
        check: "buckling: Euler cantilever λₙ = ((2n−1)π/2)², n = 1…3",
        result: format!(
            "SCM-12 within {}, FEM-64 within {} (order {:.2})",
            sci(ceil2(scm), 2),
            sci(ceil2(fem[2]), 2),
            order
        ),
        paper: "—",
        test: "buckling::euler_cantilever_critical_loads_converge_to_the_exact_ones",
        figures: vec![
            Figure::new(
                "SCM-12 max relative error",
                scm,
                sci(ceil2(scm), 2),
                None,
                Some(ceil2(scm)),
            ),
            Figure::new(
                "FEM-64 max relative error",
                fem[2],
                sci(ceil2(fem[2]), 2),
                None,
                Some(ceil2(fem[2])),
            ),
            Figure::new(
                "FEM order",
                order,
                format!("{order:.2}"),
                Some(1.995),
                Some(2.005),
            ),
        ],
        mentions: vec![],
    }
    .write();
    assert!(scm < 1e-6, "SCM-12 {scm:e}");
    assert!(
        fem[2] < 2e-3 && (order - 2.0).abs() < 0.005,
        "FEM {fem:?}, order {order}"
    );
    // The first mode is Euler's 1 − cos(πs/2): the tip moves by 1 in +y, the midpoint by
    // 1 − cos(π/4).
    let r = buckling(&cantilever("scm", json!({"modes": 12})), 1.0);
    let m = &r.modes[0].shape.segments[0];
    let (tx, ty) = (*m.x.last().unwrap(), *m.y.last().unwrap());
    assert!(
        tx.abs() < 1e-9 && (ty - 1.0).abs() < 1e-9,
        "tip ({tx}, {ty})"
    );
    let mid = m.y[m.y.len() / 2];
    assert!(
        (mid - (1.0 - std::f64::consts::FRAC_PI_4.cos())).abs() < 1e-3,
        "mid {mid}"
    );
}

/// A load in tension has no critical load in the scanned range; CC and PRB have one degree of
/// freedom (one critical load: 3 and 2.65 EI/L², their own).
#[test]
fn fewer_critical_loads_are_reported_with_a_message() {
    let s: Scenario = serde_json::from_value(json!({
        "segments": [{"flexure": {"length": 1, "ei": 1}}],
        "loads": [{"segment": 0, "force": [1, 0], "moment": 0}], "model": "fem",
    }))
    .unwrap();
    let r = buckling(&s, 2.0);
    assert!(r.factors.is_empty() && r.message.is_some(), "{r:?}");
    let r = buckling(&cantilever("cc", json!({})), 3.0);
    assert_eq!(r.factors.len(), 1, "{r:?}");
    assert!((r.factors[0] - 3.0).abs() < 1e-9 && r.message.is_some());
}

/// A compressed chain (flexure, rigid 0.5, flexure, rigid 0.5) buckles where the path from
/// rest leaves the straight line: the cold solve just below λ₁ is straight, just above bent.
#[test]
fn a_chain_buckles_at_its_first_critical_load() {
    let chain = |p: f64| -> Scenario {
        serde_json::from_value(json!({
            "segments": [{"flexure": {"length": 1, "ei": 1}}, {"rigid": {"length": 0.5}},
                         {"flexure": {"length": 1, "ei": 1}}, {"rigid": {"length": 0.5}}],
            "loads": [{"segment": 3, "force": [-p, 0], "moment": 0}], "model": "scm",
            "options": {"modes": 12},
        }))
        .unwrap()
    };
    let l1 = buckling(&chain(1.0), 1.0).factors[0];
    let below = flexlab::solve(&chain(0.99 * l1), None).unwrap();
    let above = flexlab::solve(&chain(1.02 * l1), None).unwrap();
    assert!(below.tip.y.abs() < 1e-9, "{l1}: below {:?}", below.tip);
    assert!(above.tip.y > 0.05, "{l1}: above {:?}", above.tip);
}

/// `count` must be an integer in 1…64, the model a discretised one; unknown option fields are
/// refused.
#[test]
fn options_are_validated() {
    let v = cantilever("fem", json!({})).validate().unwrap();
    for c in [0.0, 1.5, 65.0, f64::NAN] {
        let e = v.buckling(&BucklingOptions { count: c }).unwrap_err();
        assert!(e.to_string().contains("options.count"), "{e}");
    }
    let e = cantilever("exact", json!({}))
        .validate()
        .unwrap()
        .buckling(&BucklingOptions::default())
        .unwrap_err();
    assert!(e.to_string().contains("model"), "{e}");
    assert!(serde_json::from_value::<BucklingOptions>(json!({"cont": 3})).is_err());
    assert_eq!(
        serde_json::from_value::<BucklingOptions>(json!({})).unwrap(),
        BucklingOptions::default()
    );
}

#[test]
#[ignore = "prints every discretised model's first three critical loads"]
fn euler_cantilever_in_every_discretised_model() {
    for elements in [8, 16, 32, 64] {
        let r = buckling(&cantilever("fem", json!({"elements": elements})), 3.0);
        println!("FEM-{elements}: {:?}, worst {:.3e}", r.factors, worst(&r));
    }
    for modes in [4, 6, 8, 12] {
        let r = buckling(&cantilever("scm", json!({"modes": modes})), 3.0);
        println!("SCM-{modes}: {:?}, worst {:.3e}", r.factors, worst(&r));
    }
    for m in ["cc", "prb", "prb3r"] {
        let r = buckling(&cantilever(m, json!({})), 3.0);
        println!("{m}: {:?} {:?}", r.factors, r.message);
    }
}
