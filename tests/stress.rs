//! Bending stress along flexures given by section and material (issue 14): σ = M c / I
//! (Euler–Bernoulli, c = t/2, I = w t³/12) against closed forms on the paper-002 flexure in SI
//! (30 mm long, 30 mm wide, 0.4 mm thick, grade 301 full-hard stainless, E = 193 GPa: paper
//! 002, Sections 3 and 5; I = 1.6e-13 m⁴), the discretised models converging to the exact
//! elastica's stress, chains and mechanisms, and the errors. Runs natively and under Node
//! (wasm32).

mod common;
use common::{CheckRow, Figure};
use flexlab::scenario::{solve, solve_mechanism, MechanismScenario, Scenario, SolveResult};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const L: f64 = 0.030;
const W: f64 = 0.030;
const T: f64 = 0.4e-3;
const E: f64 = 193e9;
const YIELD: f64 = 965e6;
const I: f64 = W * T * T * T / 12.0;
const EI: f64 = E * I;
const C: f64 = T / 2.0;

fn paper_flexure() -> String {
    format!(
        r#"{{ "length": {L}, "section": {{ "width": {W}, "thickness": {T} }}, "material": {{ "E": {E}, "yield": {YIELD}, "density": 7880 }} }}"#
    )
}

fn scenario(model: &str, options: &str, force: [f64; 2], moment: f64) -> Scenario {
    let json = format!(
        r#"{{ "model": "{model}", "options": {{ {options} }}, "segments": [ {{ "flexure": {} }} ],
             "loads": [ {{ "segment": 0, "force": [{}, {}], "moment": {moment} }} ] }}"#,
        paper_flexure(),
        force[0],
        force[1]
    );
    serde_json::from_str(&json).unwrap()
}

fn run(model: &str, options: &str, force: [f64; 2], moment: f64) -> SolveResult {
    let r = solve(&scenario(model, options, force, moment), None).unwrap();
    assert_eq!(r.status, "converged", "{model}: {:?}", r.message);
    r
}

#[test]
fn paper_flexure_section_gives_its_ei() {
    assert!((I - 1.6e-13).abs() < 1e-26, "{I}");
    // The same load on `ei` and on the section: the same tip.
    let by_section = run("exact", "", [0.0, 1.0], 0.0);
    let json = format!(
        r#"{{ "segments": [ {{ "flexure": {{ "length": {L}, "ei": {EI} }} }} ],
             "loads": [ {{ "segment": 0, "force": [0, 1] }} ] }}"#
    );
    let by_ei = solve(&serde_json::from_str(&json).unwrap(), None).unwrap();
    assert_eq!(by_section.tip, by_ei.tip);
    // Without a section: curvature and moment, but no stress.
    let seg = &by_ei.segments[0];
    assert!(seg.stress.is_none());
    let p = seg.profile.as_ref().unwrap();
    assert!(p.stress.is_none());
    assert_eq!(p.s.len(), seg.shape.x.len());
    assert!((p.moment[0] - by_ei.base_moment).abs() < 1e-9 * by_ei.base_moment.abs());
}

/// A pure tip moment bends the flexure into a circular arc of constant curvature M/EI: the
/// stress M c / I is the same at every point (the maximum at any s); the arc lengths of the
/// profile put every shape point on that circle.
#[test]
fn pure_moment_gives_uniform_stress() {
    // θ_tip = M L / EI = 1 rad.
    let m = EI / L;
    let sigma = m * C / I;
    for (model, options) in [
        ("exact", ""),
        ("scm", r#""modes": 3"#),
        ("fem", r#""elements": 16"#),
        ("cc", ""),
        ("prb", ""),
        ("prb3r", ""),
    ] {
        let r = run(model, options, [0.0, 0.0], m);
        let seg = &r.segments[0];
        let p = seg.profile.as_ref().unwrap();
        let st = seg.stress.unwrap();
        let stresses = p.stress.as_ref().unwrap();
        let spread = stresses
            .iter()
            .map(|s| (s - sigma).abs())
            .fold(0.0, f64::max)
            / sigma;
        println!("{model}: pure moment σ = {:.6e} Pa (M c/I = {sigma:.6e}), spread {spread:.1e}, safety {:.4}", st.max, st.safety_factor.unwrap());
        assert!(spread < 1e-9, "{model}: {spread}");
        assert!((st.max - sigma).abs() < 1e-9 * sigma);
        assert!((st.safety_factor.unwrap() - YIELD / sigma).abs() < 1e-9 * YIELD / sigma);
        assert!(p.curvature.iter().all(|k| (k - 1.0 / L).abs() < 1e-9 / L));
        if model == "exact" {
            // Arc lengths: on the circle of radius R = EI/M, p(s) = R (sin(s/R), 1 − cos(s/R)).
            let rad = EI / m;
            let mut worst = 0.0f64;
            for (k, s) in p.s.iter().enumerate() {
                let (x, y) = (rad * (s / rad).sin(), rad * (1.0 - (s / rad).cos()));
                worst = worst.max((x - seg.shape.x[k]).hypot(y - seg.shape.y[k]));
            }
            println!(
                "exact: {} points, arc-length error as distance {:.1e} L",
                p.s.len(),
                worst / L
            );
            assert!(worst < 1e-9 * L, "{worst}");
            assert!((p.s.last().unwrap() - L).abs() < 1e-15);
        }
    }
}

/// Non-dimensional elastica θ' = κ, κ' = a sin θ − b cos θ from (0, κ₀), RK4 with `n` steps;
/// κ at arc lengths `at` (fractions of L, ascending) by linear interpolation of a fine run.
fn elastica_kappa(kappa0: f64, a: f64, b: f64, at: &[f64]) -> Vec<f64> {
    let n = 20000;
    let h = 1.0 / n as f64;
    let f = |y: [f64; 2]| [y[1], a * y[0].sin() - b * y[0].cos()];
    let mut y = [0.0, kappa0];
    let mut ks = vec![kappa0];
    for _ in 0..n {
        let k1 = f(y);
        let k2 = f([y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]]);
        let k3 = f([y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]]);
        let k4 = f([y[0] + h * k3[0], y[1] + h * k3[1]]);
        for i in 0..2 {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        ks.push(y[1]);
    }
    at.iter()
        .map(|s| {
            let x = (s * n as f64).clamp(0.0, n as f64 - 1e-9);
            let i = x.floor() as usize;
            let t = x - i as f64;
            ks[i] * (1.0 - t) + ks[i + 1] * t
        })
        .collect()
}

/// A tip force: the stress is largest at the base. Small load: σ_max = F L c / I (beam
/// theory); large load: σ_max = |base moment| c / I, and the exact profile is the elastica's
/// curvature integrated independently here from its base curvature.
#[test]
fn tip_force_stress_is_largest_at_the_base() {
    // Small load, α = F L²/EI = 1e-4.
    let f = 1e-4 * EI / (L * L);
    let r = run("exact", "", [0.0, f], 0.0);
    let st = r.segments[0].stress.unwrap();
    let beam = f * L * C / I;
    println!(
        "small tip force: σ_max = {:.9e} Pa, F L c/I = {beam:.9e}, at s = {}",
        st.max, st.at
    );
    assert_eq!(st.at, 0.0);
    assert!((st.max - beam).abs() < 1e-8 * beam, "{} vs {beam}", st.max);
    // Large load, α = 5 (tip angle ≈ 70°).
    let f = 5.0 * EI / (L * L);
    let r = run("exact", "", [0.0, f], 0.0);
    let seg = &r.segments[0];
    let st = seg.stress.unwrap();
    let base = r.base_moment.abs() * C / I;
    println!(
        "tip force α = 5: σ_max = {:.9e} Pa, |base moment| c/I = {base:.9e}, at s = {}, tip angle {:.4} rad, safety {:.4}",
        st.max, st.at, r.tip.angle, st.safety_factor.unwrap()
    );
    assert_eq!(st.at, 0.0);
    assert!((st.max - base).abs() < 1e-10 * base);
    let p = seg.profile.as_ref().unwrap();
    let s_nd: Vec<f64> = p.s.iter().map(|s| s / L).collect();
    let kappa = elastica_kappa(r.base_moment / EI * L, 0.0, 5.0, &s_nd);
    let worst = kappa
        .iter()
        .zip(&p.curvature)
        .map(|(k, c)| (k / L - c).abs())
        .fold(0.0, f64::max)
        * L;
    println!(
        "exact profile vs integrated elastica: max |Δκ| L = {worst:.2e} ({} points)",
        p.s.len()
    );
    // The README's figure (|Δκ| L 4e-9).
    CheckRow::prose(
        "stress-profile",
        "stress::tip_force_stress_is_largest_at_the_base",
        vec![Figure::pin("exact profile max |Δκ| L", worst, "4e-9")],
    )
    .check();
    // Monotone: the moment F (x_tip − x(s)) falls along the arc to zero at the tip.
    assert!(p.moment.windows(2).all(|w| w[1] <= w[0] + 1e-12));
    assert!(p.moment.last().unwrap().abs() < 1e-9 * p.moment[0]);
}

/// SCM-N and FEM-N converge to the exact elastica's stress (tip force α = 5).
#[test]
fn discretised_models_converge_to_exact_stress() {
    let f = 5.0 * EI / (L * L);
    let exact = run("exact", "", [0.0, f], 0.0).segments[0]
        .stress
        .unwrap()
        .max;
    let err = |model: &str, options: &str| {
        let r = run(model, options, [0.0, f], 0.0);
        (r.segments[0].stress.unwrap().max - exact).abs() / exact
    };
    let scm: Vec<f64> = [3, 6, 10]
        .iter()
        .map(|n| err("scm", &format!(r#""modes": {n}"#)))
        .collect();
    let fem: Vec<f64> = [16, 64, 256]
        .iter()
        .map(|n| err("fem", &format!(r#""elements": {n}"#)))
        .collect();
    let prb = err("prb", "");
    let prb3r = err("prb3r", "");
    println!("σ_max relative error vs exact (α = 5): SCM-3/6/10 {scm:?}, FEM-16/64/256 {fem:?}, PRB {prb:.3}, PRB-3R {prb3r:.3}");
    // The README's figures, at their digits.
    CheckRow::prose(
        "stress-convergence",
        "stress::discretised_models_converge_to_exact_stress",
        vec![
            Figure::pin("SCM-3 σ_max relative error", scm[0], "9.3e-3"),
            Figure::pin("SCM-6 σ_max relative error", scm[1], "6.2e-4"),
            Figure::pin("SCM-10 σ_max relative error", scm[2], "2.0e-6"),
            Figure::pin("FEM-16 σ_max relative error", fem[0], "5.1e-2"),
            Figure::pin("FEM-64 σ_max relative error", fem[1], "1.3e-2"),
            Figure::pin("FEM-256 σ_max relative error", fem[2], "3.2e-3"),
        ],
    )
    .check();
    // FEM: the first hinge at s = L/2N carries F (x_tip − x(L/2N)): first order in 1/N.
    assert!(
        fem[0] < 6e-2 && fem[1] < fem[0] / 3.5 && fem[2] < fem[1] / 3.5,
        "{fem:?}"
    );
    assert!(prb < 0.5 && prb3r < 0.5);
}

/// Chains: two flexures and a rigid link in series, with a tendon: the moment is continuous
/// where the flexures meet the rigid link (the end wrenches), and the exact chain's statics
/// moment at the base equals its base curvature EI κ(0) from the shooting; the PRB-3R's
/// statics moment at its first joint equals the spring moment K₁Θ₁.
#[test]
fn chain_profiles_and_tendon() {
    let fl = paper_flexure();
    let json = |model: &str| {
        format!(
            r#"{{ "model": "{model}",
                "segments": [ {{ "flexure": {fl} }}, {{ "rigid": {{ "length": 0.02 }} }}, {{ "flexure": {fl} }}, {{ "rigid": {{ "length": 0.02 }} }} ],
                "loads": [ {{ "segment": 3, "at": [0, 0], "force": [0.0, -0.5], "moment": 0.0 }} ],
                "tendon": {{ "tension": 2.0, "route": [ {{ "segment": -1, "at": [0, 0.005] }}, {{ "segment": 1, "at": [0, 0.005] }}, {{ "segment": 3, "at": [0, 0.005] }} ] }} }}"#
        )
    };
    let mut maxes = Vec::new();
    for model in ["exact", "scm", "fem", "prb3r"] {
        let s: Scenario = serde_json::from_str(&json(model)).unwrap();
        let r = solve(&s, None).unwrap();
        assert_eq!(r.status, "converged", "{model}: {:?}", r.message);
        let p0 = r.segments[0].profile.as_ref().unwrap();
        let p2 = r.segments[2].profile.as_ref().unwrap();
        assert!(r.segments[1].profile.is_none() && r.segments[1].stress.is_none());
        assert_eq!(p0.s.len(), r.segments[0].shape.x.len());
        let st = [r.segments[0].stress.unwrap(), r.segments[2].stress.unwrap()];
        println!(
            "chain {model}: base moment {:.6e} (result {:.6e}), σ_max {:.4e} at {:.4e} / {:.4e} at {:.4e}",
            p0.moment[0], r.base_moment, st[0].max, st[0].at, st[1].max, st[1].at
        );
        maxes.push(st[0].max);
        if model == "exact" {
            assert!(
                (p0.moment[0] - r.base_moment).abs() < 1e-7 * r.base_moment.abs(),
                "{} vs {}",
                p0.moment[0],
                r.base_moment
            );
            // The second flexure's base moment: its own EI κ₀ from the warm-start state, in
            // wrench parameters (fx, fy, m) per flexure then each flexure's nodes (κ₀ alone
            // by simple shooting), or in shooting parameters (κ₀, fx, fy) per flexure.
            let k0 = match r.state.q.len() {
                8 => r.state.q[7],
                6 => r.state.q[3],
                n => panic!("exact chain state of {n} values"),
            };
            assert!(
                (p2.moment[0] - k0 * EI / L).abs() < 1e-7 * p2.moment[0].abs(),
                "{} vs {}",
                p2.moment[0],
                k0 * EI / L
            );
        }
        if model == "prb3r" {
            // Spring 1 at 0.10 L carries K₁ Θ₁ = 3.51 EI/L Θ₁; statics at that point agrees.
            let theta1 = r.state.q[0];
            let spring = 3.51 * EI / L * theta1;
            assert!(
                (p0.moment[1] - spring).abs() < 1e-7 * spring.abs(),
                "{} vs {spring}",
                p0.moment[1]
            );
        }
    }
    // The models agree on the stress to their accuracy.
    for m in &maxes[1..3] {
        assert!((m - maxes[0]).abs() < 2e-2 * maxes[0], "{maxes:?}");
    }
}

const GUIDED: &str = r#"{ "model": "MODEL", "options": { "elements": 64 },
  "bodies": [ { "pose": { "x": 0.03, "y": 0, "angle": 0 } } ],
  "flexures": [ { "length": 0.03, "section": { "width": 0.03, "thickness": 0.0004 }, "material": { "E": 193e9, "yield": 965e6 }, "base": { "body": -1 }, "tip": { "body": 0 } } ],
  "drives": [ { "body": 0, "y": DELTA, "angle": 0 } ] }"#;

/// The fixed-guided beam (mechanism format) at small deflection: end moments ∓6 EI δ/L²
/// (Howell 2001, §5.6), the largest stress at the ends, zero moment at mid-length.
#[test]
fn guided_beam_stress() {
    let delta = 1e-5;
    let sigma = 6.0 * EI * delta / (L * L) * C / I;
    let mut figures = vec![];
    for model in ["exact", "scm", "fem"] {
        let json = GUIDED
            .replace("MODEL", model)
            .replace("DELTA", &delta.to_string());
        let m: MechanismScenario = serde_json::from_str(&json).unwrap();
        let r = solve_mechanism(&m, None).unwrap();
        assert_eq!(r.status, "converged", "{model}: {:?}", r.message);
        let f = &r.flexures[0];
        let st = f.stress.unwrap();
        let p = f.profile.as_ref().unwrap();
        let n = p.s.len();
        println!("guided beam {model}: σ_max {:.6e} (6EIδ/L² c/I = {sigma:.6e}) at {:.3e}, moments {:.4e} … {:.4e}", st.max, st.at, p.moment[0], p.moment[n - 1]);
        assert_eq!(n, f.shape.x.len());
        // The README's figures: exact and SCM 2.573333 MPa (7 digits), FEM-64 1.5 % low.
        figures.push(match model {
            "exact" => Figure::pin("exact σ_max, MPa", st.max / 1e6, "2.573333"),
            "scm" => Figure::pin("SCM σ_max, MPa", st.max / 1e6, "2.573333"),
            _ => Figure::pin(
                "FEM-64 σ_max low by, %",
                100.0 * (1.0 - st.max / sigma),
                "1.5",
            ),
        });
        let tol = if model == "fem" { 3e-2 } else { 1e-4 };
        assert!(
            (st.max - sigma).abs() < tol * sigma,
            "{model}: {} vs {sigma}",
            st.max
        );
        assert!((p.moment[0] + p.moment[n - 1]).abs() < tol * p.moment[0].abs());
        assert!(st.at < 0.05 * L || st.at > 0.95 * L);
        assert!((st.safety_factor.unwrap() - YIELD / st.max).abs() < 1e-12 * YIELD / st.max);
    }
    figures.push(Figure::pin("6 EI δ/L² · c/I, MPa", sigma / 1e6, "2.573333"));
    CheckRow::prose("stress-guided", "stress::guided_beam_stress", figures).check();
}

/// Bad stiffness input names its field, in both formats.
#[test]
fn stiffness_errors_name_the_field() {
    let seg = |flexure: &str| format!(r#"{{ "segments": [ {{ "flexure": {flexure} }} ] }}"#);
    let cases = [
        (
            r#"{ "length": 1, "ei": 1, "section": { "width": 1, "thickness": 0.1 }, "material": { "E": 1 } }"#,
            "segments[0].flexure.section",
        ),
        (
            r#"{ "length": 1, "ei": 1, "material": { "E": 1 } }"#,
            "segments[0].flexure.material",
        ),
        (
            r#"{ "length": 1, "section": { "width": 1, "thickness": 0.1 } }"#,
            "segments[0].flexure.material",
        ),
        (
            r#"{ "length": 1, "material": { "E": 1 } }"#,
            "segments[0].flexure.section",
        ),
        (r#"{ "length": 1 }"#, "segments[0].flexure.ei"),
        (
            r#"{ "length": 1, "section": { "width": -1, "thickness": 0.1 }, "material": { "E": 1 } }"#,
            "segments[0].flexure.section.width",
        ),
        (
            r#"{ "length": 1, "section": { "width": 1, "thickness": 0 }, "material": { "E": 1 } }"#,
            "segments[0].flexure.section.thickness",
        ),
        (
            r#"{ "length": 1, "section": { "width": 1, "thickness": 0.1 }, "material": { "E": -5 } }"#,
            "segments[0].flexure.material.E",
        ),
        (
            r#"{ "length": 1, "section": { "width": 1, "thickness": 0.1 }, "material": { "E": 1, "yield": 0 } }"#,
            "segments[0].flexure.material.yield",
        ),
        (
            r#"{ "length": 1, "section": { "width": 1, "thickness": 0.1 }, "material": { "E": 1, "density": -1 } }"#,
            "segments[0].flexure.material.density",
        ),
        (
            r#"{ "length": -1, "section": { "width": 1, "thickness": 0.1 }, "material": { "E": 1 } }"#,
            "segments[0].flexure.length",
        ),
    ];
    for (flexure, field) in cases {
        let s: Scenario = serde_json::from_str(&seg(flexure)).unwrap();
        let e = s.validate().unwrap_err().to_string();
        assert!(e.starts_with(&format!("{field}:")), "{field}: {e}");
    }
    let both = GUIDED
        .replace("MODEL", "exact")
        .replace("DELTA", "0.001")
        .replace(r#""length": 0.03,"#, r#""length": 0.03, "ei": 1,"#);
    let m: MechanismScenario = serde_json::from_str(&both).unwrap();
    let e = m.validate().unwrap_err().to_string();
    assert!(e.starts_with("flexures[0].section:"), "{e}");
}
