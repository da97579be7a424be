//! A mechanism stage's stiffness as a lecturer reads it (issue 29 item 2): a direction with
//! no compliance (the inextensible flexures' axis) is flagged in the probe result rather than
//! left as a rounding residue whose inverse is a stiffness of ±1e30. Runs natively and under
//! Node (wasm32).

use flexlab::scenario::{solve_mechanism, MechanismScenario, NO_COMPLIANCE};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// The parallelogram of unit flexures 0.5 L apart, a force `[fx, fy]` on the stage, a probe
/// at the stage's origin, solved by `model`.
fn parallelogram(model: &str, force: [f64; 2]) -> MechanismScenario {
    let opts = match model {
        "scm" => r#", "options": { "modes": 3 }"#,
        "fem" => r#", "options": { "elements": 16 }"#,
        _ => "",
    };
    serde_json::from_str(&format!(
        r#"{{ "model": "{model}"{opts},
  "bodies": [ {{ "pose": {{ "x": 1, "y": 0.25, "angle": 0 }} }} ],
  "flexures": [
    {{ "length": 1, "ei": 1, "base": {{ "body": -1, "at": [0, 0], "angle": 0 }}, "tip": {{ "body": 0 }} }},
    {{ "length": 1, "ei": 1, "base": {{ "body": -1, "at": [0, 0.5], "angle": 0 }}, "tip": {{ "body": 0 }} }} ],
  "loads": [ {{ "body": 0, "at": [0, 0], "force": [{}, {}], "moment": 0 }} ],
  "probes": [ {{ "body": 0, "at": [0, 0] }} ] }}"#,
        force[0], force[1]
    ))
    .unwrap()
}

/// Pushed along its flexures (straight, unbent), the parallelogram has no compliance along
/// them: every model flags x as inextensible (the residue left in c_xx is ~1e-31, of either
/// sign), and keeps a transverse stiffness below the unloaded 24 EI/L³ (the push softens it). Bent by a transverse load the flexures
/// have a real (small) axial compliance (exact 1.236e-6 L³/EI at fy = 1): nothing is flagged,
/// but in SCM-3, whose modes leave none.
#[test]
fn parallelogram_pushed_along_its_flexures_is_inextensible() {
    for model in ["exact", "scm", "prb3r", "fem"] {
        let r = solve_mechanism(&parallelogram(model, [-1.0, 0.0]), None).unwrap();
        assert_eq!(r.status, "converged", "{model}: {:?}", r.message);
        let p = &r.probes[0];
        let cxx = p.compliance[0][0];
        println!(
            "{model}: pushed along, c_xx = {cxx:.3e} (1/c = {:.3e}), c_yy = {:.6}, inextensible {:?}",
            1.0 / cxx,
            p.compliance[1][1],
            p.inextensible
        );
        assert!(
            cxx.abs() < NO_COMPLIANCE * p.compliance[1][1],
            "{model}: {cxx}"
        );
        assert_eq!(p.inextensible.len(), 1, "{model}: {:?}", p.inextensible);
        let d = p.inextensible[0];
        assert!(
            (d[0].abs() - 1.0).abs() < 1e-12 && d[1].abs() < 1e-9,
            "{model}: {d:?}"
        );
        // the transverse stiffness: below the unloaded 24 EI/L³ (the axial push softens it)
        let k = 1.0 / p.compliance[1][1];
        assert!(k > 15.0 && k < 24.0, "{model}: {k}");
        let bent = solve_mechanism(&parallelogram(model, [0.0, 1.0]), None).unwrap();
        let q = &bent.probes[0];
        println!(
            "{model}: bent (fy = 1), c_xx = {:.3e}, ellipse {:?}, inextensible {:?}",
            q.compliance[0][0], q.ellipse, q.inextensible
        );
        if model == "scm" {
            // SCM-3: its three modes give the bent parallelogram no axial compliance at all
            // (the stage's rotation stays 0 to 5e-16; SCM-6 has the exact model's 1.236e-6)
            assert_eq!(q.inextensible.len(), 1, "{model}: {:?}", q.inextensible);
        } else {
            assert!(q.inextensible.is_empty(), "{model}: {:?}", q.inextensible);
            assert!(q.ellipse.minor > NO_COMPLIANCE * q.ellipse.major);
        }
    }
}
