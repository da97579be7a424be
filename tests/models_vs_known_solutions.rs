//! Closed forms and the papers' numbers, for every model. These run natively and, compiled to
//! wasm32, under Node (wasm-bindgen-test), so the numbers users get in the browser are tested.

#![allow(clippy::needless_range_loop)]

mod common;

use common::{elliptic_ke, sci, unit, CheckRow, Figure};
use flexlab::{Ellipse, ExactElastica, Flexure, FlexureModel, SmoothCurvature, Status, TipLoad};
use std::f64::consts::FRAC_PI_2;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn models() -> Vec<(&'static str, Box<dyn FlexureModel>)> {
    vec![
        ("exact", Box::new(ExactElastica)),
        ("scm", Box::new(SmoothCurvature::new(3).unwrap())),
        ("cc", Box::new(SmoothCurvature::constant_curvature())),
    ]
}

#[test]
fn elliptic_integrals_are_right() {
    let (k, e) = elliptic_ke(std::f64::consts::FRAC_1_SQRT_2);
    assert!((k - 1.854_074_677_301_372).abs() < 1e-14, "{k}");
    assert!((e - 1.350_643_881_047_675).abs() < 1e-14, "{e}");
}

/// Small-load limit: tip deflection P L³/3EI and slope P L²/2EI (exact and SCM reproduce the
/// linear beam, whose curvature is linear in s); constant curvature gives P L³/4EI.
#[test]
fn small_load_limit_in_si_units() {
    let f = Flexure::new(0.03, 193e9 * 1.6e-13).unwrap();
    let p = 1e-3 * f.force_scale();
    let lin = p * 0.03f64.powi(3) / (3.0 * f.ei());
    for (name, m) in models() {
        let eq = m.equilibrium(&f, &[TipLoad::at_tip(0.0, p, 0.0)], None);
        assert_eq!(eq.status, Status::Converged, "{name}");
        assert!(eq.stable, "{name}");
        let expect = if name == "cc" { 0.75 * lin } else { lin };
        // Geometric nonlinearity at α = 1e-3 is O(α²) relative.
        assert!(
            (eq.tip.y / expect - 1.0).abs() < 1e-5,
            "{name}: {} vs {expect}",
            eq.tip.y
        );
        if name != "cc" {
            let c_lin = 0.03f64.powi(3) / (3.0 * f.ei());
            assert!(
                (eq.tip_compliance[(1, 1)] / c_lin - 1.0).abs() < 1e-5,
                "{name}"
            );
            let slope = p * 0.03f64.powi(2) / (2.0 * f.ei());
            assert!((eq.tip.angle / slope - 1.0).abs() < 1e-5, "{name}");
        }
    }
}

/// A pure tip moment bends every model into the exact circular arc θ = mL/EI.
#[test]
fn pure_moment_is_an_arc() {
    for theta in [0.3, FRAC_PI_2, 3.0, 5.5] {
        for (name, m) in models() {
            let eq = m.equilibrium(&unit(), &[TipLoad::at_tip(0.0, 0.0, theta)], None);
            assert_eq!(eq.status, Status::Converged, "{name} θ={theta}");
            assert!(eq.stable, "{name} θ={theta}");
            let (x, y) = (theta.sin() / theta, (1.0 - theta.cos()) / theta);
            let err = (eq.tip.x - x)
                .abs()
                .max((eq.tip.y - y).abs())
                .max((eq.tip.angle - theta).abs());
            assert!(err < 1e-10, "{name} θ={theta}: error {err:e}");
            assert!(
                (eq.energy - 0.5 * theta * theta).abs() < 1e-10,
                "{name}: energy {}",
                eq.energy
            );
            assert!(
                (eq.base_moment - theta).abs() < 1e-9,
                "{name}: base moment {}",
                eq.base_moment
            );
        }
    }
}

/// Bernoulli's rectangular elastica: f L²/EI = −K(1/√2)² bends the tip to 90°, with
/// x/L = 2E/K − 1 and y/L = 2k/K (K, E by the AGM in `tests/common`, independent of the
/// solver). The exact model's error is asserted at the README's figure (2.6·10⁻¹¹); the
/// paper's SCM claim (paper 001, after eq. 18): 0.26 % in x, 0.02 % in y, 0.07° in angle,
/// asserted at the paper's precision (half a unit of its last digit either side).
#[test]
fn rectangular_elastica() {
    let k = std::f64::consts::FRAC_1_SQRT_2;
    let (kk, ee) = elliptic_ke(k);
    let load = -kk * kk;
    // Bernoulli's load to the 10 digits of the literature (Timoshenko & Gere: 3.4376).
    assert!((load + 3.437_592_909).abs() < 5e-10);
    let (x, y) = (2.0 * ee / kk - 1.0, 2.0 * k / kk);
    let loads = [TipLoad::at_tip(load, 0.0, 0.0)];
    let exact = ExactElastica.equilibrium(&unit(), &loads, None);
    assert_eq!(exact.status, Status::Converged);
    assert!(exact.stable);
    let err = (exact.tip.x - x)
        .abs()
        .max((exact.tip.y - y).abs())
        .max((exact.tip.angle - FRAC_PI_2).abs());
    println!(
        "exact rectangular elastica: tip ({:.12}, {:.12}, {:.12}), max error {err:.2e}",
        exact.tip.x, exact.tip.y, exact.tip.angle
    );
    // The README's 2.6·10⁻¹¹, rounded up at its last digit; the same bound holds under
    // wasm32 (its libm differs from the native one in the last bits).
    let bound = 2.65e-11;
    CheckRow {
        id: "exact-rectangular-elastica",
        check: "exact, rectangular elastica vs closed form",
        result: format!("{} max error", sci(err, 2)),
        paper: "—",
        test: "models_vs_known_solutions::rectangular_elastica",
        figures: vec![
            Figure::new("max tip error", err, sci(err, 2), None, Some(bound)),
            Figure::max("max tip error, one digit", err, "3·10⁻¹¹"),
        ],
        mentions: vec![],
    }
    .check();
    assert!(err < bound, "exact error {err:e}");

    let scm = SmoothCurvature::new(3)
        .unwrap()
        .equilibrium(&unit(), &loads, None);
    assert!(scm.stable);
    let ex = 100.0 * (scm.tip.x / x - 1.0);
    let ey = 100.0 * (scm.tip.y / y - 1.0);
    let ea = (scm.tip.angle - FRAC_PI_2).to_degrees();
    println!("SCM-3 rectangular elastica: x {ex:+.4} %, y {ey:+.4} %, angle {ea:+.4} deg (paper: 0.26 %, 0.02 %, 0.07 deg)");
    // The paper's figures at their precision: |error| rounds to 0.26 %, 0.02 %, 0.07°.
    let paper = |v: f64, claim: f64, half: f64| (claim - half..claim + half).contains(&v.abs());
    CheckRow {
        id: "scm3-rectangular-elastica",
        check: "SCM-3, rectangular elastica",
        result: "x +0.257 %, y −0.021 %, angle −0.066°".into(),
        paper: "0.26 %, 0.02 %, 0.07°",
        test: "models_vs_known_solutions::rectangular_elastica",
        figures: vec![
            Figure::pin("x error %", ex, "+0.257"),
            Figure::pin("y error %", ey, "−0.021"),
            Figure::pin("angle error deg", ea, "−0.066"),
        ],
        mentions: vec![],
    }
    .check();
    assert!(paper(ex, 0.26, 0.005) && ex > 0.0, "x error {ex} %");
    assert!(paper(ey, 0.02, 0.005) && ey < 0.0, "y error {ey} %");
    assert!(paper(ea, 0.07, 0.005) && ea < 0.0, "angle error {ea} deg");
}

/// Paper 001 Fig. 6: a pure moment bends the tip to 90°. The paper: SCM-3's tip compliance
/// in the direction of maximum compliance is within 0.15 % of FEM (here: of the exact one);
/// constant curvature is 24 % low there (asserted at that precision: −24.5 … −23.5 %) and has
/// no compliance across it.
#[test]
fn pure_moment_tip_compliance() {
    let loads = [TipLoad::at_tip(0.0, 0.0, FRAC_PI_2)];
    let ell = |m: &dyn FlexureModel| {
        Ellipse::of(
            &m.equilibrium(&unit(), &loads, None)
                .point_compliance([0.0, 0.0]),
        )
    };
    let exact = ell(&ExactElastica);
    let scm = ell(&SmoothCurvature::new(3).unwrap());
    let cc = ell(&SmoothCurvature::constant_curvature());
    let d_scm = 100.0 * (scm.major / exact.major - 1.0);
    let d_cc = 100.0 * (cc.major / exact.major - 1.0);
    println!(
        "90 deg pure moment, max compliance: exact {:.6}, SCM-3 {:.6} ({d_scm:+.3} %), CC {:.6} ({d_cc:+.2} %); minor: exact {:.3e}, SCM-3 {:.3e}, CC {:.1e}",
        exact.major, scm.major, cc.major, exact.minor, scm.minor, cc.minor
    );
    let test = "models_vs_known_solutions::pure_moment_tip_compliance";
    CheckRow {
        id: "pure-moment-scm3",
        check: "90° pure moment, max tip compliance, SCM-3 vs exact",
        result: "−0.019 %".into(),
        paper: "within 0.15 % of FEM",
        test,
        figures: vec![Figure::pin("SCM-3 / exact − 1, %", d_scm, "−0.019")],
        mentions: vec![],
    }
    .check();
    CheckRow {
        id: "pure-moment-cc",
        check: "90° pure moment, max tip compliance, CC vs exact",
        result: "−24.3 %".into(),
        paper: "24 % low",
        test,
        figures: vec![Figure::pin("CC / exact − 1, %", d_cc, "−24.3")],
        mentions: vec![],
    }
    .check();
    assert!(d_scm.abs() < 0.15, "SCM-3 {d_scm} %");
    assert!((-24.5..-23.5).contains(&d_cc), "CC {d_cc} %");
    assert!(cc.minor.abs() < 1e-12 * cc.major);
    assert!((scm.minor / exact.minor - 1.0).abs() < 0.01);
}

/// The exact compliance (from the variational equations) agrees with central differences of
/// the exact solver, and is symmetric (Maxwell–Betti).
#[test]
fn exact_compliance_matches_finite_differences() {
    let base = [0.7, 1.9, 0.4];
    let eq = exact_at(base);
    let fd = fd_tip_compliance(base, 1e-5);
    for j in 0..3 {
        for i in 0..3 {
            assert!(
                (eq.tip_compliance[(i, j)] - fd[i][j]).abs() < 1e-7,
                "C[{i}{j}] {} vs fd {}",
                eq.tip_compliance[(i, j)],
                fd[i][j]
            );
        }
    }
    let c = eq.tip_compliance;
    assert!(
        (c - c.transpose()).amax() < 1e-9 * c.amax(),
        "asymmetric: {c}"
    );
}

/// Past the buckling load π²EI/4L² the straight beam is unstable: every model steps off to a
/// stable buckled shape, to +y with no transverse load and to the side of a transverse load.
#[test]
fn buckling_steps_off_to_a_stable_shape() {
    let f = unit();
    let pcr = f.buckling_load();
    for (name, m) in models() {
        let below = m.equilibrium(&f, &[TipLoad::at_tip(-0.9 * pcr, 0.0, 0.0)], None);
        assert!(
            below.stable && below.tip.y.abs() < 1e-9,
            "{name}: {:?}",
            below.tip
        );
        let above = m.equilibrium(&f, &[TipLoad::at_tip(-1.3 * pcr, 0.0, 0.0)], None);
        assert!(above.stable, "{name}");
        assert!(above.tip.y > 0.05, "{name}: {:?}", above.tip);
        let down = m.equilibrium(&f, &[TipLoad::at_tip(-1.3 * pcr, -1e-9, 0.0)], None);
        assert!(down.stable && down.tip.y < -0.05, "{name}: {:?}", down.tip);
        // A transverse load large enough to matter: same side.
        let side = m.equilibrium(&f, &[TipLoad::at_tip(-1.3 * pcr, -0.01, 0.0)], None);
        assert!(side.stable && side.tip.y < -0.05, "{name}: {:?}", side.tip);
    }
}

/// A warm start from a nearby solution gives the same equilibrium as a cold solve.
#[test]
fn warm_start_matches_cold() {
    for (name, m) in models() {
        let loads = [TipLoad::at_tip(-1.0, 3.0, 0.2)];
        let cold = m.equilibrium(&unit(), &loads, None);
        let prev = m.equilibrium(&unit(), &[TipLoad::at_tip(-0.95, 2.9, 0.2)], None);
        let warm = m.equilibrium(&unit(), &loads, Some(&prev.state));
        let d = (cold.tip.x - warm.tip.x)
            .abs()
            .max((cold.tip.y - warm.tip.y).abs());
        assert!(d < 1e-10, "{name}: {d}");
        assert!(
            warm.iterations < cold.iterations,
            "{name}: warm {} cold {}",
            warm.iterations,
            cold.iterations
        );
    }
}

/// Convergence of the SCM to the exact elastica as modes are added (vertical load α = 3):
/// the error falls with every mode, and is asserted at the README's figures for N = 2 and
/// N = 8 (2.7·10⁻³ and 9·10⁻¹², each rounded up at its last digit).
#[test]
fn scm_converges_with_modes() {
    let loads = [TipLoad::at_tip(0.0, 3.0, 0.0)];
    let exact = ExactElastica.equilibrium(&unit(), &loads, None);
    let mut errs = Vec::new();
    for n in 2..=8 {
        let s = SmoothCurvature::new(n)
            .unwrap()
            .equilibrium(&unit(), &loads, None);
        let e = (s.tip.x - exact.tip.x).hypot(s.tip.y - exact.tip.y);
        println!("SCM-{n} tip error at alpha = 3: {e:.3e}");
        errs.push(e);
    }
    let (e2, e8) = (errs[0], errs[6]);
    CheckRow {
        id: "scm-modes-alpha3",
        check: "SCM-N tip error at α = 3",
        result: format!("{} (N=2) … {} (N=8)", sci(e2, 2), sci(e8, 1)),
        paper: "—",
        test: "models_vs_known_solutions::scm_converges_with_modes",
        figures: vec![
            Figure::new("SCM-2 tip error", e2, sci(e2, 2), None, Some(2.75e-3)),
            Figure::new("SCM-8 tip error", e8, sci(e8, 1), None, Some(9.5e-12)),
        ],
        mentions: vec![],
    }
    .write();
    for n in 1..errs.len() {
        assert!(errs[n] < errs[n - 1], "modes {}: {errs:?}", n + 2);
    }
    assert!(e2 < 2.75e-3, "SCM-2 error {e2}");
    assert!(e8 < 9.5e-12, "SCM-8 error {e8}");
}

/// Large loads (multiple shooting): the exact solution satisfies the elastica's first
/// integral. Vertical load α: κ₀² = 2α sin θ_L and x_L = √(2 sin θ_L / α); axial compression
/// P: κ₀² = 2P(1 − cos θ_L), on the stable folded-back branch.
#[test]
fn large_loads_satisfy_the_first_integral() {
    for alpha in [12.0, 100.0, 1e3, 1e4] {
        let eq = ExactElastica.equilibrium(&unit(), &[TipLoad::at_tip(0.0, alpha, 0.0)], None);
        assert_eq!(eq.status, Status::Converged, "α={alpha}");
        assert!(eq.stable, "α={alpha}");
        let s = eq.tip.angle.sin();
        let k0 = eq.base_moment;
        assert!(
            (k0 * k0 / (2.0 * alpha * s) - 1.0).abs() < 1e-9,
            "α={alpha}: κ₀ {k0}"
        );
        assert!(
            (eq.tip.x / (2.0 * s / alpha).sqrt() - 1.0).abs() < 1e-8,
            "α={alpha}: x {}",
            eq.tip.x
        );
        let c = eq.tip_compliance;
        assert!(
            (c - c.transpose()).amax() < 1e-8 * c.amax(),
            "α={alpha}: {c}"
        );
    }
    for p in [30.0, 1000.0] {
        let eq = ExactElastica.equilibrium(&unit(), &[TipLoad::at_tip(-p, 0.0, 0.0)], None);
        assert!(eq.stable, "P={p}: {:?}", eq.message);
        assert!(eq.tip.angle > 3.0 && eq.tip.y > 0.0, "P={p}: {:?}", eq.tip);
        let k0 = eq.base_moment;
        assert!(
            (k0 * k0 / (2.0 * p * (1.0 - eq.tip.angle.cos())) - 1.0).abs() < 1e-9,
            "P={p}"
        );
    }
}

/// Past the ODE's simple-shooting range the compliance agrees with finite differences of
/// full solves, both on the closed-form simple-shooting path (|F| ≤ 100, state = [κ₀]) and
/// on the multiple-shooting path beyond it.
#[test]
fn large_load_compliance_matches_finite_differences() {
    for (base, multiple) in [([5.0, 40.0, 1.0], false), ([20.0, 150.0, 2.0], true)] {
        let eq = exact_at(base);
        assert_eq!(eq.status, Status::Converged, "{base:?}");
        assert_eq!(eq.state.len() > 1, multiple, "{base:?}: path taken");
        let fd = fd_tip_compliance(base, 1e-4);
        for j in 0..3 {
            for i in 0..3 {
                assert!(
                    (eq.tip_compliance[(i, j)] - fd[i][j]).abs() < 1e-7 * (1.0 + fd[i][j].abs()),
                    "{base:?}: C[{i}{j}] {} vs {}",
                    eq.tip_compliance[(i, j)],
                    fd[i][j]
                );
            }
        }
    }
}

/// Closed-form simple shooting and multiple shooting agree where both apply
/// (9 < |F| ≤ 100): same branch, same tip to 1e-10, same compliance to 1e-8.
#[test]
fn closed_simple_shooting_agrees_with_multiple_shooting() {
    for w in [
        [0.0, 10.0, 0.0],
        [0.0, 20.0, 0.0],
        [-30.0, 5.0, 0.0],
        [5.0, 40.0, 1.0],
        [0.0, -95.0, 3.0],
    ] {
        let single = exact_at(w);
        let many =
            ExactElastica.multiple_shooting(&unit(), &[TipLoad::at_tip(w[0], w[1], w[2])], None);
        assert_eq!(single.state.len(), 1, "{w:?}: expected simple shooting");
        assert_eq!(many.status, Status::Converged, "{w:?}");
        let d = (single.tip.x - many.tip.x)
            .abs()
            .max((single.tip.y - many.tip.y).abs())
            .max((single.tip.angle - many.tip.angle).abs());
        assert!(
            d < 1e-10,
            "{w:?}: tips differ by {d:e}: {:?} vs {:?}",
            single.tip,
            many.tip
        );
        let dc = (single.tip_compliance - many.tip_compliance).amax();
        assert!(
            dc < 1e-8 * (1.0 + many.tip_compliance.amax()),
            "{w:?}: compliance differs by {dc:e}"
        );
    }
    // A load whose branch from the straight beam folds (at 73.7 % of it): both methods
    // jump to the same nearest stable equilibrium and say so.
    let w = [-2.207, -17.067, 8.663];
    let single = exact_at(w);
    let many = ExactElastica.multiple_shooting(&unit(), &[TipLoad::at_tip(w[0], w[1], w[2])], None);
    assert!(
        single.stable && single.state.len() == 1,
        "{:?}",
        single.message
    );
    assert!(
        single
            .message
            .as_deref()
            .is_some_and(|m| m.contains("fold") && m.contains("λ = 0.7370")),
        "{:?}",
        single.message
    );
    let d = (single.tip.x - many.tip.x)
        .abs()
        .max((single.tip.y - many.tip.y).abs());
    assert!(d < 1e-10, "fold jump: tips differ by {d:e}");
    // Compression far past buckling with a small positive end moment: the load path from
    // the straight beam buckles the way the moment bends it (θ > 0) and stays on that
    // stable branch (folded back past θ = π).
    let eq = exact_at([-60.0, 0.0, 0.5]);
    assert!(
        eq.stable && eq.tip.angle > 3.0 && eq.tip.y > 0.0,
        "{:?}",
        eq.tip
    );
}

/// The exact equilibrium of the unit flexure under tip wrench w = (fx, fy, m).
fn exact_at(w: [f64; 3]) -> flexlab::Equilibrium {
    ExactElastica.equilibrium(&unit(), &[TipLoad::at_tip(w[0], w[1], w[2])], None)
}

/// Central differences of the exact tip pose (x, y, angle) in the tip wrench at `base`:
/// fd[i][j] = ∂pose_i/∂w_j.
fn fd_tip_compliance(base: [f64; 3], h: f64) -> [[f64; 3]; 3] {
    let mut fd = [[0.0; 3]; 3];
    for j in 0..3 {
        let mut wp = base;
        let mut wm = base;
        wp[j] += h;
        wm[j] -= h;
        let (p, m) = (exact_at(wp).tip, exact_at(wm).tip);
        fd[0][j] = (p.x - m.x) / (2.0 * h);
        fd[1][j] = (p.y - m.y) / (2.0 * h);
        fd[2][j] = (p.angle - m.angle) / (2.0 * h);
    }
    fd
}
