//! Su's pseudo-rigid-body 3R model (Su 2009) against the exact elastica, and through every
//! path a model takes: single flexure, chains with a tendon, load paths. Runs natively and
//! under Node (wasm32).

mod common;
use common::{CheckRow, Figure};
use flexlab::analysis::{load_path, PathOptions};
use flexlab::{
    solve, ExactElastica, Flexure, FlexureModel, PseudoRigidBody, PseudoRigidBody3R, Scenario,
    Status, TipLoad,
};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// Tip position error (units of L) and tip angle error (degrees) of `model` against the exact
/// elastica under a tip force perpendicular to the undeformed flexure, α = F L²/EI.
fn vertical_error(model: &dyn FlexureModel, alpha: f64) -> (f64, f64) {
    let f = Flexure::new(1.0, 1.0).unwrap();
    let load = [TipLoad::at_tip(0.0, -alpha, 0.0)];
    let exact = ExactElastica.equilibrium(&f, &load, None);
    let m = model.equilibrium(&f, &load, None);
    assert_eq!(exact.status, Status::Converged);
    assert_eq!(
        m.status,
        Status::Converged,
        "{} at α = {alpha}",
        model.name()
    );
    assert!(m.stable);
    let pos = (m.tip.x - exact.tip.x).hypot(m.tip.y - exact.tip.y);
    (pos, (m.tip.angle - exact.tip.angle).abs().to_degrees())
}

/// The issue's claim for Su's parameters: vertical tip loads up to α = 10 within about 2 % of
/// L in tip position and under 1° in tip angle, where the 1R model is degrees off in angle.
#[test]
fn vertical_tip_loads_match_the_elastica() {
    let (mut pos3, mut ang3, mut ang1) = (0.0f64, 0.0f64, 0.0f64);
    for i in 1..=40 {
        let alpha = 0.25 * i as f64;
        let (p, a) = vertical_error(&PseudoRigidBody3R, alpha);
        pos3 = pos3.max(p);
        ang3 = ang3.max(a);
        ang1 = ang1.max(vertical_error(&PseudoRigidBody, alpha).1);
    }
    println!(
        "α ≤ 10: PRB-3R max tip error {pos3:.4} L, {ang3:.3}°; PRB-1R max angle error {ang1:.2}°"
    );
    // The README's figures, at their digits (README "Models").
    CheckRow::prose(
        "prb3r-vertical",
        "prb3r::vertical_tip_loads_match_the_elastica",
        vec![
            Figure::pin("PRB-3R max tip position error, L", pos3, "0.0191"),
            Figure::pin("PRB-3R max tip angle error, deg", ang3, "0.721"),
            Figure::pin("PRB-1R max tip angle error, deg", ang1, "11.93"),
        ],
    )
    .check();
}

/// Small loads: the linear compliance of the spring chain, δ/F = Σ (L − xⱼ)²/Kⱼ and
/// θ/F = Σ (L − xⱼ)/Kⱼ with joints at xⱼ = 0.10, 0.45, 0.85 L, within 3 % of the beam's
/// L³/3EI and L²/2EI (Su's fit trades a little of it for the large range).
#[test]
fn small_loads_follow_the_spring_chain() {
    let f = Flexure::new(1.0, 1.0).unwrap();
    let e = PseudoRigidBody3R.equilibrium(&f, &[TipLoad::at_tip(0.0, 1e-6, 0.0)], None);
    let (d, t) = (e.tip.y / 1e-6, e.tip.angle / 1e-6);
    let (mut d_chain, mut t_chain) = (0.0, 0.0);
    for (x, k) in [0.10, 0.45, 0.85].iter().zip([3.51, 2.99, 2.58]) {
        d_chain += (1.0 - x) * (1.0 - x) / k;
        t_chain += (1.0 - x) / k;
    }
    println!("PRB-3R small-load tip: δ/F = {d:.5} (chain {d_chain:.5}, beam 1/3), θ/F = {t:.5} (chain {t_chain:.5}, beam 1/2)");
    assert!((d - d_chain).abs() < 1e-5 * d_chain, "δ/F {d} vs {d_chain}");
    assert!((t - t_chain).abs() < 1e-5 * t_chain, "θ/F {t} vs {t_chain}");
    assert!((d - 1.0 / 3.0).abs() < 0.03 / 3.0, "δ/F {d}");
    CheckRow::prose(
        "prb3r-small-load",
        "prb3r::small_loads_follow_the_spring_chain",
        vec![Figure::pin("PRB-3R small-load δ/F, L³/EI", d, "0.3407")],
    )
    .check();
    assert!((t - 0.5).abs() < 0.03 * 0.5, "θ/F {t}");
}

fn scenario(json: &str) -> Scenario {
    serde_json::from_str(json).unwrap()
}

/// A chain of two flexures with rigid links and a tendon solves with prb3r, closer to the
/// exact chain than the 1R model (the finger of paper 001, moderate to full curl).
#[test]
fn chains_with_a_tendon() {
    let body = |model: &str, tension: f64| {
        scenario(&format!(
            r#"{{ "model": "{model}", "segments": [
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 1 }} }},
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 1 }} }} ],
              "tendon": {{ "tension": {tension}, "route": [
                {{ "segment": -1, "at": [0, 0.2] }}, {{ "segment": 1, "at": [0, 0.2] }},
                {{ "segment": 3, "at": [0, 0.2] }} ] }} }}"#
        ))
    };
    for (tension, bound) in [(1.5, 0.02 * 4.0), (3.0, 0.1 * 4.0)] {
        let exact = solve(&body("exact", tension), None).unwrap();
        let err = |model: &str| {
            let r = solve(&body(model, tension), None).unwrap();
            assert_eq!(r.status, "converged", "{model} {:?}", r.message);
            assert_eq!(r.model, model);
            (r.tip.x - exact.tip.x).hypot(r.tip.y - exact.tip.y)
        };
        let (e3, e1) = (err("prb3r"), err("prb"));
        println!(
            "finger T = {tension}: exact tip angle {:.3} rad; tip error prb3r {e3:.4} L, prb {e1:.4} L",
            exact.tip.angle
        );
        assert!(e3 < bound, "prb3r tip error {e3} of a 4 L finger");
        assert!(e3 < e1, "prb3r {e3} vs prb {e1}");
    }
    let r = solve(&body("prb3r", 1.5), None).unwrap();
    assert_eq!(r.state.q.len(), 6);
    // Each flexure's drawn shape has the clamp, three joints and the tip.
    assert_eq!(r.segments[0].shape.x.len(), 5);
}

/// The load path of a vertical load: natural continuation, monotone, ending at the direct
/// solve.
#[test]
fn load_paths() {
    let s = scenario(
        r#"{ "model": "prb3r", "segments": [ { "flexure": { "length": 1, "ei": 1 } } ],
             "loads": [ { "segment": 0, "force": [0, 1] } ] }"#,
    );
    let v = s.validate().unwrap();
    let p = load_path(
        &v,
        &PathOptions {
            max: 5.0,
            steps: 20.0,
        },
    )
    .unwrap();
    assert_eq!(p.method, "natural");
    let pts = &p.branches[0].points;
    assert_eq!(pts.len(), 21);
    assert!(pts.windows(2).all(|w| w[1].y > w[0].y));
    let mut end = s.clone();
    end.loads[0].force = [0.0, 5.0];
    let direct = solve(&end, None).unwrap();
    let last = pts.last().unwrap();
    assert!(
        (last.y - direct.tip.y).abs() < 1e-9,
        "{} vs {}",
        last.y,
        direct.tip.y
    );
}
