//! The exact chain under large loads (|F|L²/EI up to 1000 per flexure): it converges, stable,
//! in a bounded number of iterations (the SCM-8 seed and the exact chain's own work: shots
//! and multiple-shooting segment integrations), at SCM-12's equilibrium within SCM-12's
//! error. Before the flexures were solved under their tip wrenches with seeds matched by tip
//! angle, two unit flexures under a tip force 100 took 7725 iterations (the Newton seeded by
//! SCM-8 did not land, and the load path from rest took over).

mod common;

use common::{parse, CheckRow, Figure};
use flexlab::{solve, SolveResult};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// Most iterations of a cold exact solve here (measured at most 416, SCM-8's ≈ 80 and the
/// seed's single-flexure solves included — those were not counted when this bound was 400,
/// measured 359 —; 1876–7725 before the flexures were solved under their tip wrenches, at
/// tip forces 50–100).
const MAX_ITERATIONS: usize = 450;

fn solved(model: &str, segments: &str, loads: &str) -> SolveResult {
    let s = parse(&format!(
        r#"{{ "model": "{model}", "options": {{ "modes": 12 }}, "segments": [{segments}], "loads": [{loads}] }}"#
    ));
    solve(&s, None).unwrap()
}

/// Exact against SCM-12 on one chain: converged, stable, few iterations, the tip within
/// 10⁻⁸ (1 + α) of SCM-12's (α = |F| × reach + |m|; SCM-12's measured error here is at most
/// 4.4·10⁻⁹ α, and its bound in the README 4·10⁻⁶ (1 + α)).
fn check(name: &str, segments: &str, loads: &str, alpha: f64) -> usize {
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
    ex.iterations
}

/// The README's iteration counts (its "Slow corners" list), pinned natively (under wasm32 the
/// last bits of the libm differ, so a count may differ by a few: the ceilings above hold).
fn pin_iterations(id: &str, test: &str, figures: Vec<Figure>) {
    #[cfg(not(target_arch = "wasm32"))]
    CheckRow::prose(id, test, figures).check();
    #[cfg(target_arch = "wasm32")]
    let _ = (id, test, figures);
}

const FLEX: &str = r#"{ "flexure": { "length": 1, "ei": 1 } }"#;

/// Two unit flexures in series under a tip force across them, up to 1000 per flexure.
#[test]
fn two_flexures_under_large_tip_forces() {
    let mut counts = vec![];
    for f in [50.0, 100.0, 200.0, 1000.0] {
        let n = check(
            &format!("two flexures, tip force {f}"),
            &format!("{FLEX}, {FLEX}"),
            &format!(r#"{{ "segment": 1, "at": [0, 0], "force": [0, -{f}], "moment": 0 }}"#),
            2.0 * f,
        );
        counts.push(n as f64);
    }
    println!("two flexures: iterations {counts:?} at tip forces 50, 100, 200, 1000");
    pin_iterations(
        "exact-chain-iterations",
        "exact_chain_loads::two_flexures_under_large_tip_forces",
        vec![
            Figure::pin("iterations, two flexures, |F| = 100", counts[1], "88"),
            Figure::pin("iterations, two flexures, |F| = 1000", counts[3], "332"),
        ],
    );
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

/// The page's slack finger (flexure / phalanx 3 / flexure / phalanx 2.5, pad loads (0, −0.1)
/// and (0, −0.2), tendon through four eyelets) pulled from tension 0 to 4: near the fold at
/// T ≈ 2.85 both flexures are past their cantilever limits under their own tip wrenches
/// (held by the tendon). The exact model agrees with SCM-12 on the equilibrium and its stability, from
/// the SCM-8 seed (in shooting parameters where the wrenches do not fix the shapes) in few
/// iterations; in wrench parameters alone the seed did not land at T = 4 and the load path
/// took 10 989 iterations and judged the equilibrium unstable.
#[test]
fn the_slack_finger_pulled_agrees_with_scm() {
    let finger = |model: &str, t: f64| {
        parse(&format!(
            r#"{{ "model": "{model}", "options": {{ "modes": 12 }},
              "segments": [{FLEX}, {{ "rigid": {{ "length": 3, "angle": 0 }} }}, {FLEX},
                           {{ "rigid": {{ "length": 2.5, "angle": 0 }} }}],
              "loads": [{{ "segment": 1, "at": [-1.5, 0.3], "force": [0, -0.1], "moment": 0 }},
                        {{ "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.2], "moment": 0 }}],
              "tendon": {{ "tension": {t}, "route": [
                  {{ "segment": -1, "at": [-0.2, 0.3] }}, {{ "segment": 1, "at": [-2.9, 0.3] }},
                  {{ "segment": 1, "at": [-0.1, 0.3] }}, {{ "segment": 3, "at": [-2.4, 0.3] }}] }} }}"#
        ))
    };
    let mut at4 = 0;
    for t in [0.0, 1.0, 2.0, 3.0, 3.5, 4.0] {
        let ex = solve(&finger("exact", t), None).unwrap();
        at4 = ex.iterations;
        let scm = solve(&finger("scm", t), None).unwrap();
        assert_eq!(ex.status, "converged", "T = {t}: {:?}", ex.message);
        assert_eq!(ex.stable, scm.stable, "T = {t}: {:?}", ex.message);
        assert!(ex.stable, "T = {t}");
        assert!(
            ex.iterations <= 1000,
            "T = {t}: {} iterations",
            ex.iterations
        );
        let d = (ex.tip.x - scm.tip.x)
            .abs()
            .max((ex.tip.y - scm.tip.y).abs())
            .max((ex.tip.angle - scm.tip.angle).abs());
        assert!(d <= 1e-6, "T = {t}: tip off SCM-12 by {d:e}");
    }
    pin_iterations(
        "slack-finger-iterations",
        "exact_chain_loads::the_slack_finger_pulled_agrees_with_scm",
        vec![Figure::pin("iterations at T = 4", at4 as f64, "356")],
    );
}
