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

/// Transverse stiffness of a clamped–guided flexure (EI = L = 1) under axial load `p`
/// (tension > 0): beam-column theory, λ = √|p|; compression k = λ³ sin λ / (2(1 − cos λ) −
/// λ sin λ), zero at λ = π (the sway load π² EI/L²); tension k = λ³ sinh λ / (λ sinh λ −
/// 2(cosh λ − 1)); both 12 at p = 0.
fn clamped_guided(p: f64) -> f64 {
    let l = p.abs().sqrt();
    if l < 1e-4 {
        return 12.0 + 1.2 * p;
    }
    if p < 0.0 {
        l.powi(3) * l.sin() / (2.0 * (1.0 - l.cos()) - l * l.sin())
    } else {
        l.powi(3) * l.sinh() / (l * l.sinh() - 2.0 * (l.cosh() - 1.0))
    }
}

/// Axial preload on the parallelogram (issue 29 item 2): its transverse stiffness at the
/// straight state is that of two clamped–guided flexures, each under half the preload, falling
/// with compression to zero at the pair's sway load 2π² EI/L² and rising with tension. The
/// exact model against the closed form (to 3e-10 from 0.9 of the sway load in compression to
/// twice it in tension); FEM-16 within 3 % (2.6 % at 0.9 of the sway load, where the stiffness
/// is a difference of near-equal terms; 0.4 % unloaded: its 16 rigid elements).
#[test]
fn transverse_stiffness_against_axial_preload() {
    let sway = 2.0 * std::f64::consts::PI.powi(2);
    for model in ["exact", "fem"] {
        let mut worst: f64 = 0.0;
        for t in [-0.9, -0.5, -0.2, 0.0, 0.5, 1.0, 2.0] {
            let p = t * sway;
            let r = solve_mechanism(&parallelogram(model, [p, 0.0]), None).unwrap();
            assert_eq!(r.status, "converged", "{model} {t}: {:?}", r.message);
            assert!(
                r.stable,
                "{model}: straight and stable below the sway load ({t})"
            );
            let k = 1.0 / r.probes[0].compliance[1][1];
            let want = 2.0 * clamped_guided(p / 2.0);
            let err = (k - want).abs() / want;
            worst = worst.max(err);
            println!("{model}: preload {t:+.1} × 2π², k = {k:.6} (closed form {want:.6}, error {err:.1e})");
        }
        let bound = if model == "exact" { 1e-9 } else { 3e-2 };
        assert!(worst < bound, "{model}: {worst}");
    }
    // falls with compression, rises with tension
    assert!(2.0 * clamped_guided(-0.45 * sway) < 24.0 && 2.0 * clamped_guided(0.5 * sway) > 24.0);
    assert!(clamped_guided(-0.999 * sway / 2.0) < 0.01 * 12.0);
}
