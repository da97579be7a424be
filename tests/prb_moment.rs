//! PRB 1R under moments (issue 29 item 9): Howell's tip-force parameters bend a unit end
//! moment 0.444 rad where the beam bends 1.0, so the result says when a flexure's load lies
//! outside their range (a tip moment over 10 % of the base moment, `prb::TIP_MOMENT_SHARE`),
//! in a single flexure, a chain and a mechanism; a tip force alone gives no note. Runs
//! natively and under Node (wasm32).

use flexlab::scenario::{solve, solve_mechanism, MechanismScenario, Scenario};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn scenario(json: &str) -> Scenario {
    serde_json::from_str(json).unwrap()
}

fn single(model: &str, force: [f64; 2], moment: f64) -> Scenario {
    scenario(&format!(
        r#"{{ "model": "{model}", "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }} ],
  "loads": [ {{ "segment": 0, "force": [{}, {}], "moment": {moment} }} ] }}"#,
        force[0], force[1]
    ))
}

const NOTE: &str = "PRB is outside its parameters' range";

/// A unit moment on a unit flexure (EI = L = 1): the exact beam bends 1.0 rad (a circular
/// arc), PRB Θ = 1/(γ K_Θ) = 1/(0.85 × 2.65) = 0.444 rad, and says its parameters do not hold.
#[test]
fn pure_moment_bends_prb_0_444_and_it_says_so() {
    let ex = solve(&single("exact", [0.0, 0.0], 1.0), None).unwrap();
    assert!((ex.tip.angle - 1.0).abs() < 1e-9, "{}", ex.tip.angle);
    assert!(ex.message.as_deref().is_none_or(|m| !m.contains(NOTE)));
    let p = solve(&single("prb", [0.0, 0.0], 1.0), None).unwrap();
    assert_eq!(p.status, "converged");
    println!(
        "unit end moment: exact {:.6} rad, PRB {:.6} rad; PRB's message: {:?}",
        ex.tip.angle, p.tip.angle, p.message
    );
    assert!(
        (p.tip.angle - 1.0 / (0.85 * 2.65)).abs() < 1e-9,
        "{}",
        p.tip.angle
    );
    let m = p.message.unwrap();
    assert!(
        m.contains(NOTE) && m.contains("segment 0") && m.contains("100 %"),
        "{m}"
    );
}

/// A tip force alone (any direction within the fit): no note; the same force with a tip moment
/// of 0.2 × its base moment: a note.
#[test]
fn tip_force_alone_has_no_note() {
    for f in [[0.0, 1.0], [-1.0, 2.0], [3.0, 1.0]] {
        let p = solve(&single("prb", f, 0.0), None).unwrap();
        assert_eq!(p.status, "converged");
        assert!(
            p.message.as_deref().is_none_or(|m| !m.contains(NOTE)),
            "{f:?}: {:?}",
            p.message
        );
    }
    let p = solve(&single("prb", [0.0, 1.0], 0.2), None).unwrap();
    assert!(
        p.message.as_deref().is_some_and(|m| m.contains(NOTE)),
        "{:?}",
        p.message
    );
}

/// A chain of two flexures and a rigid link under a tip moment: every flexure carries it
/// whole, both are named in one note.
#[test]
fn chain_under_a_moment_names_its_flexures() {
    let s = scenario(
        r#"{ "model": "prb", "segments": [ { "flexure": { "length": 1, "ei": 1 } },
  { "rigid": { "length": 0.5 } }, { "flexure": { "length": 1, "ei": 1 } } ],
  "loads": [ { "segment": 2, "force": [0, 0], "moment": 0.5 } ] }"#,
    );
    let r = solve(&s, None).unwrap();
    assert_eq!(r.status, "converged");
    let m = r.message.unwrap();
    assert!(m.contains("at segment 0, segment 2:"), "{m}");
}

/// A mechanism: one PRB flexure holding a body under a moment (a note naming flexures[0]),
/// then under a force at the flexure's tip (none).
#[test]
fn mechanism_flexure_under_a_moment() {
    let mech = |force: [f64; 2], moment: f64| -> MechanismScenario {
        serde_json::from_str(&format!(
            r#"{{ "model": "prb", "bodies": [ {{ "pose": {{ "x": 1, "y": 0, "angle": 0 }} }} ],
  "flexures": [ {{ "length": 1, "ei": 1, "base": {{ "body": -1, "at": [0, 0], "angle": 0 }}, "tip": {{ "body": 0 }} }} ],
  "loads": [ {{ "body": 0, "at": [0, 0], "force": [{}, {}], "moment": {moment} }} ] }}"#,
            force[0], force[1]
        ))
        .unwrap()
    };
    let r = solve_mechanism(&mech([0.0, 0.0], 0.5), None).unwrap();
    assert_eq!(r.status, "converged", "{:?}", r.message);
    let m = r.message.unwrap_or_default();
    assert!(m.contains(NOTE) && m.contains("flexures[0]"), "{m}");
    let r = solve_mechanism(&mech([0.0, 0.5], 0.0), None).unwrap();
    assert!(
        r.message.as_deref().is_none_or(|m| !m.contains(NOTE)),
        "{:?}",
        r.message
    );
}
