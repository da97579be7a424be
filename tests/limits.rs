//! Loads past what a model can follow: the result says so. Validity warnings for the
//! discretised models (SCM truncation, coarse FEM, PRB past Howell's range), and the
//! snap-through message when the equilibrium followed from a previous result ends at a fold.

use flexlab::{solve, Scenario, SolveResult};

fn single(model: &str, fx: f64, fy: f64) -> Scenario {
    serde_json::from_str(&format!(
        r#"{{ "model": "{model}", "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }} ],
             "loads": [ {{ "segment": 0, "force": [{fx}, {fy}] }} ] }}"#
    ))
    .unwrap()
}

fn message(r: &SolveResult) -> &str {
    r.message.as_deref().unwrap_or("")
}

#[test]
fn validity_warnings_appear_only_past_each_models_range() {
    for (model, small, large, words) in [
        ("scm", 1.0, 20.0, "SCM-3 is past its range"),
        ("fem", 1.0, 20.0, "FEM-16 is coarse"),
        ("prb", 1.0, 20.0, "PRB is past its range"),
    ] {
        let r = solve(&single(model, 0.0, small), None).unwrap();
        assert_eq!(r.status, "converged");
        assert!(
            r.message.is_none(),
            "{model} at α = {small}: {:?}",
            r.message
        );
        let r = solve(&single(model, 0.0, large), None).unwrap();
        assert_eq!(
            r.status, "converged",
            "{model}: still an equilibrium of the model"
        );
        assert!(
            message(&r).contains(words),
            "{model} at α = {large}: {:?}",
            r.message
        );
    }
    // More modes move the limit: SCM-8 at α = 20 is fine.
    let mut s = single("scm", 0.0, 20.0);
    s.options = Some(serde_json::from_str(r#"{ "modes": 8 }"#).unwrap());
    assert!(solve(&s, None).unwrap().message.is_none());
    // The exact elastica never warns about its own validity.
    assert!(solve(&single("exact", 0.0, 20.0), None)
        .unwrap()
        .message
        .is_none());
}

#[test]
fn chains_carry_the_warning_of_any_flexure() {
    let s: Scenario = serde_json::from_str(
        r#"{ "model": "scm", "segments": [ { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 1 } },
              { "flexure": { "length": 1, "ei": 1 } } ],
             "loads": [ { "segment": 2, "force": [0, 15] } ] }"#,
    )
    .unwrap();
    let r = solve(&s, None).unwrap();
    assert!(
        message(&r).contains("SCM-3 is past its range"),
        "{:?}",
        r.message
    );
}

/// A buckled flexure (axial compression past π²/4) with a small transverse force that is
/// swept from up to down, each step warm-started from the last: the up-bent branch ends at a
/// fold, the shape snaps to the down-bent branch, and the result says so.
#[test]
fn sweeping_past_a_fold_reports_the_snap_through() {
    for model in ["exact", "scm", "fem"] {
        let mut prev: Option<Vec<f64>> = None;
        let mut snapped_at = None;
        let mut last_y = f64::NAN;
        for k in 0..=60 {
            let fy = 0.2 - 0.01 * k as f64;
            let r = solve(&single(model, -2.7, fy), prev.as_deref()).unwrap();
            assert_eq!(r.status, "converged", "{model} fy = {fy}");
            assert!(
                r.stable,
                "{model} fy = {fy}: a stable equilibrium is returned"
            );
            if k > 0 && last_y > 0.0 && r.tip.y < 0.0 {
                assert!(
                    message(&r).contains("snap-through"),
                    "{model}: y jumped {last_y} -> {} at fy = {fy} without saying so: {:?}",
                    r.tip.y,
                    r.message
                );
                snapped_at = Some(fy);
            } else if k > 0 {
                assert!(
                    !message(&r).contains("snap-through"),
                    "{model} fy = {fy}: {:?}",
                    r.message
                );
            }
            last_y = r.tip.y;
            prev = Some(r.state.q);
        }
        // The up-bent branch survives past fy = 0 (hysteresis), then snaps.
        let at = snapped_at.unwrap_or_else(|| panic!("{model}: never snapped"));
        assert!(
            at < -0.005,
            "{model}: snapped at fy = {at}, before the branch ended"
        );
    }
}
