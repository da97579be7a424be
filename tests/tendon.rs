//! The tendon finger past the tension at which its eyelets meet (issue 15): the route
//! segments that close are held closed (a contact equilibrium), found in a few Newton steps;
//! below closure nothing changed.

mod common;

use common::parse;
use flexlab::{solve, Scenario, SolveResult};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// The page's "finger-closing" preset (www/presets.js) at tension `t`: pad loads (0, −0.05)
/// at both pads, the tendon 0.3 L above the centre line.
fn finger(model: &str, opts: &str, t: f64) -> Scenario {
    parse(&format!(
        r#"{{ "model": "{model}", "options": {opts},
  "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 3 }} }},
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 2.5 }} }} ],
  "loads":  [ {{ "segment": 1, "at": [-1.5, 0.3], "force": [0, -0.05], "moment": 0 }},
              {{ "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.05], "moment": 0 }} ],
  "tendon": {{ "tension": {t}, "route": [ {{ "segment": -1, "at": [-0.2, 0.3] }},
              {{ "segment": 1, "at": [-2.9, 0.3] }}, {{ "segment": 1, "at": [-0.1, 0.3] }},
              {{ "segment": 3, "at": [-2.4, 0.3] }} ] }},
  "probes": [ {{ "segment": 1, "at": [-1.5, 0.3] }}, {{ "segment": 3, "at": [-1.25, 0.3] }} ] }}"#
    ))
}

const MODELS: [(&str, &str); 4] = [
    ("scm", r#"{"modes": 3}"#),
    ("fem", r#"{"elements": 16}"#),
    ("prb3r", "{}"),
    ("fem", r#"{"elements": 4}"#),
];

/// Lengths of the tendon's route segments.
fn segments(r: &SolveResult) -> Vec<f64> {
    let p = &r.tendon.as_ref().unwrap().path;
    (1..p.x.len())
        .map(|k| (p.x[k] - p.x[k - 1]).hypot(p.y[k] - p.y[k - 1]))
        .collect()
}

/// At T = 10 both joints have closed (eyelets route[0]/route[1] and route[2]/route[3]
/// touch): a converged, stable contact equilibrium, reached from rest in few Newton steps,
/// with the closing named; more tension changes nothing (the closed finger is locked).
#[test]
fn the_finger_closes_fully_and_is_held_closed() {
    for (m, o) in MODELS {
        let r = solve(&finger(m, o, 10.0), None).unwrap();
        let msg = r.message.clone().unwrap_or_default();
        assert_eq!(r.status, "converged", "{m} {o}: {msg}");
        assert!(r.stable, "{m} {o}: {msg}");
        assert!(r.iterations < 200, "{m} {o}: {} iterations", r.iterations);
        assert!(
            msg.starts_with("closed: tendon.route[0] and tendon.route[1] meet at λ ≈ 0.")
                && msg.contains("tendon.route[2]–[3] with"),
            "{m} {o}: {msg}"
        );
        let s = segments(&r);
        assert!(s[0] < 1e-10 && s[2] < 1e-10, "{m} {o}: {s:?}");
        assert!((s[1] - 2.8).abs() < 1e-12);
        let more = solve(&finger(m, o, 12.0), Some(&r.state.q)).unwrap();
        assert_eq!(more.status, "converged");
        assert!(more.iterations < 5, "{m} {o}: {} warm", more.iterations);
        for (a, b) in [(r.tip.x, more.tip.x), (r.tip.y, more.tip.y)] {
            assert!((a - b).abs() < 1e-9, "{m} {o}: tip {a} vs {b}");
        }
    }
}

/// Between the first joint's closing and the second's, only route[0]/route[1] are held; the
/// force holding them is below the tension (else the eyelets would part).
#[test]
fn one_joint_closed_below_full_closure() {
    let r = solve(&finger("scm", r#"{"modes": 3}"#, 8.0), None).unwrap();
    let msg = r.message.clone().unwrap_or_default();
    assert_eq!(r.status, "converged", "{msg}");
    assert!(r.iterations < 200, "{} iterations", r.iterations);
    let s = segments(&r);
    assert!(s[0] < 1e-10 && s[2] > 0.01, "{s:?}");
    let f: f64 = msg
        .split("tendon.route[0]–[1] with ")
        .nth(1)
        .and_then(|t| t.split(' ').next())
        .and_then(|t| t.trim_end_matches([',', ')']).parse().ok())
        .unwrap_or_else(|| panic!("no holding force in {msg}"));
    assert!(f > 0.0 && f < 8.0, "holding force {f}");
}

/// A load path to T = 10 reaches the full load, every point converged.
#[test]
fn load_path_through_closure() {
    let v = finger("scm", r#"{"modes": 3}"#, 10.0).validate().unwrap();
    let p = flexlab::analysis::load_path(
        &v,
        &flexlab::analysis::PathOptions {
            max: 1.0,
            steps: 25.0,
        },
    )
    .unwrap();
    assert_eq!(p.message, None);
    assert_eq!(p.branches[0].points.len(), 26);
}

/// Below the closing tension the solutions are those of the solver before the contact was
/// modelled (commit d4a28d8, cold solves, printed by `examples/closure.rs`), to 1e-10.
#[test]
fn below_closure_nothing_changed() {
    let before = [
        (
            0,
            4.0,
            [-3.653206608998256, 2.505783019806063, 3.6709008464947734],
        ),
        (
            0,
            6.5,
            [-1.9600840138988542, -1.0250917355313347, 5.252537478491705],
        ),
        (
            1,
            4.0,
            [-3.658590745914731, 2.4825896797605465, 3.6774374152879883],
        ),
        (
            1,
            6.5,
            [-1.9432224806042444, -1.0346016291692754, 5.2623255314695285],
        ),
        (
            2,
            4.0,
            [-3.5973894140223406, 2.601281948143813, 3.650059094292354],
        ),
        (
            2,
            6.5,
            [-2.0458478780020832, -0.9809454243568632, 5.210540777933986],
        ),
        (
            3,
            4.0,
            [-3.710694579075956, 2.161755210732336, 3.768567719444202],
        ),
        (
            3,
            6.5,
            [-1.766166146144942, -1.0702363751687374, 5.354431190627066],
        ),
    ];
    for (i, t, tip) in before {
        let (m, o) = MODELS[i];
        let r = solve(&finger(m, o, t), None).unwrap();
        assert_eq!(r.status, "converged");
        for (a, b) in [r.tip.x, r.tip.y, r.tip.angle].iter().zip(tip) {
            assert!((a - b).abs() < 1e-10, "{m} {o} T = {t}: {a} vs {b}");
        }
    }
}
