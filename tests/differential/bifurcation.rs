//! Near bifurcations (issue 26): the imperfection picks the side.
//!
//! Axial and near-axial loads on the unit cantilever, P from just above Euler's first
//! critical load π²/4 to past the third, 25π²/4, with transverse imperfections e = 10⁻¹²…10⁻¹
//! of P in both signs, with and without a tip moment; and a compressed two-flexure chain. On
//! the path from rest the deflection has the sign of the imperfection's work on the buckling
//! mode (here the sign of e, or of the moment when e = 0: both deflect the tip the same way in
//! the first mode), and every model must land on that side: the exact elastica, SCM-12,
//! FEM-64, SCM-8, FEM-32, CC, PRB-3R — and, every few loads, the collocation BVP solver (no
//! shooting) continued in λ. An exactly symmetric load buckles toward +y (the README's
//! convention). The short form (`make test`) runs 8 single-flexure and 4 chain loads; `make
//! fuzz` (`FLEXLAB_DIFF_SCALE=10`) runs 1 000 and 100.

use super::*;

/// Euler's first critical load of the unit cantilever, π²/4 (EI/L²).
const P1: f64 = std::f64::consts::PI * std::f64::consts::PI / 4.0;

/// Every model of the registry at the resolutions compared (label, model, options).
fn all_models() -> Vec<(&'static str, &'static str, Value)> {
    vec![
        ("exact", "exact", json!({})),
        ("SCM-12", "scm", json!({"modes": 12})),
        ("FEM-64", "fem", json!({"elements": 64})),
        ("SCM-8", "scm", json!({"modes": 8})),
        ("FEM-32", "fem", json!({"elements": 32})),
        ("CC", "cc", json!({})),
        ("PRB-3R", "prb3r", json!({})),
    ]
}

/// A near-axial load (P, e, m) and the side it selects (±1): P log-uniform over
/// [1.01, 30]·P₁ (the third critical load is 25 P₁), |e|/P log-uniform over [10⁻¹², 10⁻¹] of
/// random sign; half the loads have no moment, a quarter a moment of the same sign and size
/// class as e, a quarter a moment alone (e = 0).
fn near_axial(rng: &mut Rng) -> (f64, f64, f64, f64) {
    let p = P1 * (1.01f64.ln() + rng.range(0.0, (30.0f64 / 1.01).ln())).exp();
    let side = if rng.next() < 0.5 { -1.0 } else { 1.0 };
    let size = |rng: &mut Rng| p * 10f64.powf(rng.range(-12.0, -1.0));
    let kind = rng.next();
    let e = side * size(rng);
    let m = side * size(rng);
    match kind {
        k if k < 0.5 => (p, e, 0.0, side),
        k if k < 0.75 => (p, e, m, side),
        _ => (p, 0.0, m, side),
    }
}

/// The corpus size: `short` in `make test`, `long`·k/10 under `FLEXLAB_DIFF_SCALE=k > 1`.
fn corpus(short: usize, long: usize) -> usize {
    match scale() {
        1 => short,
        k => long * k / 10,
    }
}

/// Solve `scenario` in every model; a disagreement on the side (sign of the tip's y), or a
/// result not converged and stable, is recorded in `bad`. Returns the exact result.
fn sides(scenario: &Value, side: f64, what: &str, bad: &mut Vec<String>) -> SolveResult {
    let mut exact = None;
    let mut row = Vec::new();
    let mut wrong = false;
    for (label, model, options) in all_models() {
        let r = run(scenario, model, options);
        wrong |= r.status != "converged" || !r.stable || r.tip.y * side <= 0.0;
        row.push(format!("{label} {:+.4}", r.tip.y));
        if exact.is_none() {
            exact = Some(r);
        }
    }
    if wrong {
        bad.push(format!("{what}, side {side:+}: tip y {}", row.join(", ")));
    }
    exact.expect("exact ran")
}

/// The collocation BVP continued from the straight beam: in λ at an imperfection scaled up
/// to `big` (same direction, so the path from rest has no bifurcation on it), then at the full
/// axial load in the imperfection, geometrically from `big` down to the load's own (the branch
/// of one sign of the imperfection is connected down to it). One parameter t ∈ [0, 2] (λ = t,
/// then the factor big^(2 − t)), steps halved where the solver fails or the tip moves by more
/// than 0.1, each warm-started from the last. The tip pose reached, or `None` where the path
/// stalls (a fold on the way at the scaled-up imperfection).
fn collocation(p: f64, e: f64, m: f64) -> Option<[f64; 3]> {
    let opts = BvpOptions {
        tol: 1e-9,
        ..BvpOptions::default()
    };
    let size = e.abs().max(m.abs());
    let big = (0.01 * p).max(size) / size;
    let (mut s, mut y) = elastica_bvp::shape_guess(41, |_| 0.0, |_| 0.0);
    let (mut t, mut dt) = (0.0f64, 0.02f64);
    let mut last = [1.0f64, 0.0, 0.0];
    while t < 2.0 {
        let tt = (t + dt).min(2.0);
        let (lambda, factor) = if tt <= 1.0 {
            (tt, big)
        } else {
            (1.0, big.powf(2.0 - tt))
        };
        let load = elastica_bvp::TipLoadElastica {
            fx: -lambda * p,
            fy: lambda * factor * e,
            m: lambda * factor * m,
        };
        let out = bvp::solve_bvp(&load, &s, &y, &[], &opts);
        let tip = elastica_bvp::tip_pose(&out);
        let tip = [tip.x, tip.y, tip.angle];
        let step = tip
            .iter()
            .zip(&last)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        if out.converged() && step <= 0.1 {
            (t, last, s, y) = (tt, tip, out.x, out.y);
            dt = (dt * 1.5).min(0.02);
        } else {
            dt *= 0.5;
            if dt < 1e-7 {
                return None;
            }
        }
    }
    Some(last)
}

/// The issue's table: every model, the exact one first, on the side of the imperfection.
#[test]
fn the_issue_table_reads_one_sign_per_row() {
    let mut bad = Vec::new();
    for (p, e) in [(2.6, 2.6e-10), (3.0, 0.001), (3.0, 3e-6), (22.0, 2.2e-5)] {
        for sign in [1.0, -1.0] {
            let what = format!("P = {p}, e = {:e}", sign * e);
            sides(&one_flexure(-p, sign * e, 0.0), sign, &what, &mut bad);
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// An exactly symmetric load has no side of its own: every model buckles toward +y, past
/// the first critical load of each (CC's, 3 EI/L², is above Euler's) and past the third.
#[test]
fn an_exactly_axial_load_buckles_toward_plus_y() {
    let mut bad = Vec::new();
    for p in [3.5, 10.0, 26.0 * P1] {
        sides(
            &one_flexure(-p, 0.0, 0.0),
            1.0,
            &format!("P = {p}"),
            &mut bad,
        );
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// Random near-axial loads: every model on the imperfection's side, and the collocation
/// BVP continued to the same equilibrium as the exact model (to 1e-8 in the tip pose) on
/// every fourth load where its continuation does not stall (at least half of them).
#[test]
fn near_axial_loads_buckle_toward_the_imperfection_in_every_model() {
    let mut rng = Rng(2026);
    let mut bad = Vec::new();
    let n = corpus(8, 1000);
    let mut worst = 0.0f64;
    let (mut sampled, mut checked) = (0, 0);
    for i in 0..n {
        let (p, e, m, side) = near_axial(&mut rng);
        let what = format!("P = {p:.4}, e = {e:.3e}, m = {m:.3e}");
        let exact = sides(&one_flexure(-p, e, m), side, &what, &mut bad);
        if i % 4 == 0 {
            sampled += 1;
            let Some(tip) = collocation(p, e, m) else {
                continue;
            };
            checked += 1;
            let d = (tip[0] - exact.tip.x)
                .abs()
                .max((tip[1] - exact.tip.y).abs())
                .max((tip[2] - exact.tip.angle).abs());
            worst = worst.max(d);
            if d > 1e-8 {
                bad.push(format!(
                    "{what}: collocation tip {tip:?}, exact ({}, {}, {}): {d:.2e}",
                    exact.tip.x, exact.tip.y, exact.tip.angle
                ));
            }
        }
    }
    println!(
        "near-axial loads: {n}, every model on the imperfection's side in {} of {n}; collocation vs exact on {checked} of {sampled} sampled (the others' continuation stalls), worst {worst:.1e} L/rad",
        n - bad.len().min(n)
    );
    assert!(
        2 * checked >= sampled,
        "collocation checked only {checked} of {sampled}"
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// A compressed chain (flexure, rigid 0.5, flexure, rigid 0.5) under a near-axial tip load,
/// P over [0.6, 8] (past its first critical load, which is below 0.6): every model on the imperfection's
/// side.
#[test]
fn compressed_chains_buckle_toward_the_imperfection_in_every_model() {
    let mut rng = Rng(2627);
    let mut bad = Vec::new();
    let n = corpus(4, 100);
    for _ in 0..n {
        let p = (0.6f64.ln() + rng.range(0.0, (8.0f64 / 0.6).ln())).exp();
        let side = if rng.next() < 0.5 { -1.0 } else { 1.0 };
        let e = side * p * 10f64.powf(rng.range(-12.0, -1.0));
        let sc = json!({
            "segments": [{"flexure": {"length": 1, "ei": 1}}, {"rigid": {"length": 0.5}},
                         {"flexure": {"length": 1, "ei": 1}}, {"rigid": {"length": 0.5}}],
            "loads": [{"segment": 3, "force": [-p, e], "moment": 0}],
        });
        sides(
            &sc,
            side,
            &format!("chain, P = {p:.4}, e = {e:.3e}"),
            &mut bad,
        );
    }
    println!(
        "compressed chains: {n}, every model on the imperfection's side in {} of {n}",
        n - bad.len().min(n)
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
