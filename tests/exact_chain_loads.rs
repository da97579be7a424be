//! The exact chain under large loads (|F|L²/EI up to 1000 per flexure): it converges, stable,
//! in a bounded number of iterations (the SCM-8 seed and the exact chain's own work: shots
//! and multiple-shooting segment integrations), at SCM-12's equilibrium within SCM-12's
//! error. Before the flexures were solved under their tip wrenches with seeds matched by tip
//! angle, two unit flexures under a tip force 100 took 7725 iterations (the Newton seeded by
//! SCM-8 did not land, and the load path from rest took over).

mod common;

use common::parse;
use flexlab::{solve, SolveResult};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// Most iterations of a cold exact solve here (measured at most 359, SCM-8's ≈ 80
/// included; 1876–7725 before at tip forces 50–100).
const MAX_ITERATIONS: usize = 400;

fn solved(model: &str, segments: &str, loads: &str) -> SolveResult {
    let s = parse(&format!(
        r#"{{ "model": "{model}", "options": {{ "modes": 12 }}, "segments": [{segments}], "loads": [{loads}] }}"#
    ));
    solve(&s, None).unwrap()
}

/// Exact against SCM-12 on one chain: converged, stable, few iterations, the tip within
/// 10⁻⁸ (1 + α) of SCM-12's (α = |F| × reach + |m|; SCM-12's measured error here is at most
/// 4.4·10⁻⁹ α, and its bound in the README 4·10⁻⁶ (1 + α)).
fn check(name: &str, segments: &str, loads: &str, alpha: f64) {
    let ex = solved("exact", segments, loads);
    let scm = solved("scm", segments, loads);
    assert_eq!(ex.status, "converged", "{name}: {:?}", ex.message);
    assert!(ex.stable && scm.stable, "{name}");
    assert!(
        ex.iterations <= MAX_ITERATIONS,
        "{name}: {} iterations",
        ex.iterations
    );
    let d = (ex.tip.x - scm.tip.x)
        .abs()
        .max((ex.tip.y - scm.tip.y).abs())
        .max((ex.tip.angle - scm.tip.angle).abs());
    assert!(d <= 1e-8 * (1.0 + alpha), "{name}: tip off SCM-12 by {d:e}");
}

const FLEX: &str = r#"{ "flexure": { "length": 1, "ei": 1 } }"#;

/// Two unit flexures in series under a tip force across them, up to 1000 per flexure.
#[test]
fn two_flexures_under_large_tip_forces() {
    for f in [50.0, 100.0, 200.0, 1000.0] {
        check(
            &format!("two flexures, tip force {f}"),
            &format!("{FLEX}, {FLEX}"),
            &format!(r#"{{ "segment": 1, "at": [0, 0], "force": [0, -{f}], "moment": 0 }}"#),
            2.0 * f,
        );
    }
}

/// A flexure, a bent rigid link and a flexure, under an oblique force and a moment.
#[test]
fn flexures_with_a_rigid_link_and_a_moment() {
    for f in [100.0, 1000.0] {
        let c = f / 2f64.sqrt();
        check(
            &format!("flexure, rigid, flexure, force {f}"),
            &format!(r#"{FLEX}, {{ "rigid": {{ "length": 0.5, "angle": 0.3 }} }}, {FLEX}"#),
            &format!(r#"{{ "segment": 2, "at": [0, 0], "force": [{c}, -{c}], "moment": 5 }}"#),
            2.5 * f + 5.0,
        );
    }
}
