//! Load paths and several shapes through the scenario API. Runs natively and under Node.

mod common;

use common::{fixed, CheckRow, Figure};
use flexlab::analysis::{equilibria, load_path, EquilibriaOptions, PathOptions};
use flexlab::Scenario;
use std::f64::consts::PI;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn single(model: &str, force: [f64; 2], moment: f64) -> Scenario {
    serde_json::from_str(&format!(
        r#"{{ "model": "{model}", "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }} ],
             "loads": [ {{ "segment": 0, "force": [{}, {}], "moment": {moment} }} ] }}"#,
        force[0], force[1]
    ))
    .unwrap()
}

/// The Bisshopp–Drucker curve: every arclength point is an equilibrium (agrees with a direct
/// solve at its λ) and the tip deflection grows monotonically.
#[test]
fn vertical_load_path_matches_direct_solves() {
    let v = single("exact", [0.0, 1.0], 0.0).validate().unwrap();
    let p = load_path(
        &v,
        &PathOptions {
            max: 10.0,
            steps: 40.0,
        },
    )
    .unwrap();
    assert_eq!(p.method, "arclength");
    assert_eq!(p.branches.len(), 1);
    let pts = &p.branches[0].points;
    assert!(pts.len() > 10 && pts.last().unwrap().lambda >= 10.0);
    for w in pts.windows(2) {
        assert!(w[1].y > w[0].y && w[1].lambda > w[0].lambda);
    }
    for q in pts.iter().step_by(5) {
        let r = v.scaled(q.lambda).solve(None);
        assert!(
            (r.tip.x - q.x).abs() < 1e-8 && (r.tip.y - q.y).abs() < 1e-8,
            "λ={}",
            q.lambda
        );
        assert!(q.stable);
    }
}

/// Tip angle against axial compression: the straight branch bifurcates at π²/4, where the
/// stable post-buckled branches (both sides) start; the straight branch is unstable beyond.
#[test]
fn axial_load_bifurcates_at_the_euler_load() {
    let v = single("exact", [-1.0, 0.0], 0.0).validate().unwrap();
    let p = load_path(
        &v,
        &PathOptions {
            max: 8.0,
            steps: 40.0,
        },
    )
    .unwrap();
    assert_eq!(p.bifurcations.len(), 1);
    let lb = p.bifurcations[0].lambda;
    println!("bifurcation at λ = {lb:.12} (π²/4 = {:.12})", PI * PI / 4.0);
    // Euler's load π²EI/4L² for the unit cantilever, asserted at the README's precision
    // (9 decimals: within half a unit of the last).
    let euler = PI * PI / 4.0;
    CheckRow {
        id: "axial-bifurcation",
        check: "axial load path bifurcation",
        result: format!(
            "λ = {} (π²/4 = {})",
            fixed(lb, 9, false),
            fixed(euler, 9, false)
        ),
        paper: "—",
        test: "analysis::axial_load_bifurcates_at_the_euler_load",
        figures: vec![Figure::new(
            "bifurcation λ",
            lb,
            fixed(lb, 9, false),
            Some(euler - 5e-10),
            Some(euler + 5e-10),
        )],
        mentions: vec![],
    }
    .write();
    assert!((lb - euler).abs() < 5e-10, "λ = {lb}");
    let primary = &p.branches[0];
    assert!(primary.points.iter().all(|q| q.angle.abs() < 1e-12));
    assert!(primary
        .points
        .iter()
        .filter(|q| q.lambda > lb + 1e-6)
        .all(|q| !q.stable));
    assert!(primary
        .points
        .iter()
        .filter(|q| q.lambda < lb - 1e-6)
        .all(|q| q.stable));
    let sec: Vec<_> = p
        .branches
        .iter()
        .filter(|b| b.kind == "secondary")
        .collect();
    assert_eq!(sec.len(), 2);
    for b in sec {
        let last = b.points.last().unwrap();
        assert!(last.lambda >= 8.0 && last.angle.abs() > 1.5);
        assert!(b
            .points
            .iter()
            .skip(2)
            .all(|q| q.stable && q.lambda >= lb - 1e-9));
    }
}

/// Other models follow the stable solution by natural continuation.
#[test]
fn natural_paths_for_the_other_models() {
    for m in flexlab::models::registry::NAMES
        .into_iter()
        .filter(|m| *m != "exact")
    {
        let v = single(m, [0.0, 1.0], 0.0).validate().unwrap();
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
        assert_eq!(pts.len(), 21, "{m}");
        assert!(pts.windows(2).all(|w| w[1].y > w[0].y), "{m}");
    }
}

#[test]
fn equilibria_through_the_scenario() {
    let v = single("exact", [-10.0, 0.0], 0.0).validate().unwrap();
    let r = equilibria(&v, &EquilibriaOptions::default()).unwrap();
    assert!(r.complete);
    assert_eq!(r.equilibria.len(), 3);
    assert_eq!(r.equilibria.iter().filter(|e| e.stable).count(), 2);
    assert!(r.equilibria.iter().all(|e| e.shape.x.len() > 10));
    let bad = load_path(
        &v,
        &PathOptions {
            max: -1.0,
            steps: 10.0,
        },
    )
    .unwrap_err()
    .to_string();
    assert!(bad.starts_with("options.max"), "{bad}");
}

/// `loadPath`'s `folds`: a combined load whose branch from the straight beam folds at
/// λ = 0.7370 of it (the cold solve's message in `tests/models_vs_known_solutions.rs`, found
/// by the follow rule, an algorithm separate from this arclength continuation): the path's
/// first fold lies within one continuation step of it (closer with more steps), λ does not
/// pass it before the fold, and the branch is stable before it. Natural continuation (other
/// models) reports no folds.
#[test]
fn load_path_reports_folds() {
    let v = single("exact", [-2.207, -17.067], 8.663)
        .validate()
        .unwrap();
    let fold_at = |steps: f64| {
        let p = load_path(&v, &PathOptions { max: 1.0, steps }).unwrap();
        assert_eq!(p.method, "arclength");
        assert!(!p.folds.is_empty(), "no fold reported");
        let f = p.folds[0];
        let primary = &p.branches[0];
        let before: Vec<_> = primary
            .points
            .iter()
            .take_while(|q| q.lambda < f.lambda - 1.0 / steps)
            .collect();
        assert!(before.len() > 2 && before.iter().all(|q| q.stable));
        assert!(
            before.windows(2).all(|w| w[1].lambda > w[0].lambda),
            "λ increases up to the fold"
        );
        println!(
            "{steps} steps: folds at λ = {:?}",
            p.folds.iter().map(|f| f.lambda).collect::<Vec<_>>()
        );
        f.lambda
    };
    let (coarse, fine) = (fold_at(60.0), fold_at(480.0));
    assert!((coarse - 0.7370).abs() < 1.0 / 60.0, "fold at λ = {coarse}");
    assert!((fine - 0.7370).abs() < 1.0 / 480.0, "fold at λ = {fine}");
    let natural = load_path(
        &single("scm", [-2.207, -17.067], 8.663).validate().unwrap(),
        &PathOptions {
            max: 1.0,
            steps: 20.0,
        },
    )
    .unwrap();
    assert_eq!(natural.method, "natural");
    assert!(natural.folds.is_empty() && natural.bifurcations.is_empty());
}

/// A natural load path stops after three consecutive failed steps and says where: the finger
/// at T = 10 in the exact model, which has no contact state for eyelets that meet (no stable
/// equilibrium found beyond λ ≈ 0.60; the discretised models hold the eyelets together there,
/// tests/tendon.rs).
#[test]
fn natural_path_stops_after_consecutive_failures() {
    let s: Scenario = serde_json::from_str(
        r#"{ "model": "exact",
  "segments": [ { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 3 } },
                { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 2.5 } } ],
  "loads":  [ { "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.5] } ],
  "tendon": { "tension": 10, "route": [ { "segment": -1, "at": [-0.2, 0.3] },
              { "segment": 1, "at": [-2.9, 0.3] }, { "segment": 1, "at": [-0.1, 0.3] },
              { "segment": 3, "at": [-2.4, 0.3] } ] } }"#,
    )
    .unwrap();
    let v = s.validate().unwrap();
    let p = load_path(
        &v,
        &PathOptions {
            max: 1.0,
            steps: 25.0,
        },
    )
    .unwrap();
    let pts = &p.branches[0].points;
    let last = pts.last().unwrap().lambda;
    assert!((0.55..0.65).contains(&last), "{last}");
    // stopped three grid steps past the last converged point, not at λ = 1
    let msg = p.message.as_deref().unwrap();
    assert!(
        msg.starts_with(
            "stopped at λ = 0.7200: 3 steps in a row did not converge (last converged λ = 0.6000)"
        ),
        "{msg}"
    );
    // below the fold the path is complete and every point is stable
    assert_eq!(pts.len(), 16);
    assert!(pts.iter().all(|q| q.stable));
    // a path that converges throughout has no message
    let low: Scenario = serde_json::from_str(
        &serde_json::to_string(&s)
            .unwrap()
            .replace("\"tension\":10.0", "\"tension\":2.0"),
    )
    .unwrap();
    let q = load_path(
        &low.validate().unwrap(),
        &PathOptions {
            max: 1.0,
            steps: 10.0,
        },
    )
    .unwrap();
    assert_eq!(q.branches[0].points.len(), 11);
    assert!(q.message.is_none());
}
