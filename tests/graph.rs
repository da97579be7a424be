//! Mechanisms as graphs (bodies joined by flexures, closed loops, drives) against small-
//! deflection closed forms, the serial-chain solver and each other. Runs natively and under
//! Node (wasm32).

mod common;
use common::{CheckRow, Figure};
use flexlab::math::pose::Pose;
use flexlab::mechanism::graph::{solve, Drive, GraphLoad, Mechanism, GROUND, STEPPED_OFF};
use flexlab::models::registry::{ModelKind, NAMES};
use flexlab::{ExactElastica, Flexure, FlexureModel, TipLoad};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn unit() -> Flexure {
    Flexure::new(1.0, 1.0).unwrap()
}

fn model(name: &str) -> ModelKind {
    ModelKind::parse(name, |k| (k == "elements").then_some(64.0)).unwrap()
}

/// A guided beam: one flexure from the ground to a body whose angle and y are driven.
fn fixed_guided(delta: f64) -> Mechanism {
    Mechanism::new(
        vec![Pose::new(1.0, 0.0, 0.0)],
        vec![(unit(), GROUND, Pose::default(), Some(0))],
        vec![],
        vec![Drive {
            body: 0,
            at: [0.0, 0.0],
            x: None,
            y: Some(delta),
            angle: Some(0.0),
        }],
    )
    .unwrap()
}

/// The fixed-guided beam: reaction 12 EI δ/L³ and shortening (3/5) δ²/L at small δ (Howell
/// 2001, §5.6; the shortening from ∫ ½ w'² ds with w = δ(3s² − 2s³)).
#[test]
fn fixed_guided_beam_matches_small_deflection_theory() {
    let mut figures = vec![];
    for name in NAMES {
        let delta = 1e-3;
        let m = fixed_guided(delta);
        let s = solve(&m, &model(name), None);
        let dofs = model(name).dofs();
        if dofs < 3 {
            // one coordinate cannot put the tip at (L, δ, 0): said, not hidden
            assert!(!s.converged, "{name}");
            assert!(
                s.message
                    .as_deref()
                    .unwrap_or("")
                    .contains("cannot in general reach its weld"),
                "{name}: {:?}",
                s.message
            );
            continue;
        }
        assert!(s.converged, "{name}: {:?}", s.message);
        assert!(s.stable, "{name}");
        let k = s.reactions[0][1] / delta;
        // PRB-3R's small-deflection stiffness is its spring chain's, not the beam's: with
        // joints at xⱼ and springs kⱼ, Sₐₐ = Σ 1/kⱼ, Sₐᵦ = Σ (1 − xⱼ)/kⱼ, Sᵦᵦ = Σ (1 − xⱼ)²/kⱼ,
        // k = 1/(Sᵦᵦ − Sₐᵦ²/Sₐₐ) (zero tip rotation, unit tip deflection)
        let expect = if name == "prb3r" {
            let (mut aa, mut ab, mut bb) = (0.0, 0.0, 0.0);
            for (x, kj) in [0.10, 0.45, 0.85].iter().zip([3.51, 2.99, 2.58]) {
                aa += 1.0 / kj;
                ab += (1.0 - x) / kj;
                bb += (1.0 - x) * (1.0 - x) / kj;
            }
            1.0 / (bb - ab * ab / aa)
        } else {
            12.0
        };
        println!("{name}: fixed-guided stiffness {k:.5} ({expect:.5})");
        // The README's figures ("JS API", mechanisms), at their digits.
        match name {
            "exact" => figures.push(Figure::pin("exact k, EI/L³", k, "12.00001")),
            "scm" => figures.push(Figure::pin("SCM-3 k, EI/L³", k, "12.00001")),
            "fem" => figures.push(Figure::pin("FEM-64 k, EI/L³", k, "12.0029")),
            "prb3r" => {
                figures.push(Figure::pin("PRB-3R k, EI/L³", k, "10.65234"));
                figures.push(Figure::pin(
                    "PRB-3R spring chain k, EI/L³",
                    expect,
                    "10.65233",
                ));
            }
            _ => {}
        }
        // FEM-64 is second order in 1/N (measured 12.0029: 1.0/N² relative)
        let tol = if name == "fem" {
            2.0 / 64.0f64.powi(2)
        } else {
            1e-3
        };
        assert!((k - expect).abs() < tol * expect, "{name}: {k}");
    }
    let delta = 0.02;
    let s = solve(&fixed_guided(delta), &model("exact"), None);
    let short = 1.0 - s.bodies[0].x;
    let expect = 0.6 * delta * delta;
    println!("exact shortening {short:.6e} ({expect:.6e})");
    figures.push(Figure::pin(
        "exact shortening at δ = 0.02, L",
        short,
        "2.4003e-4",
    ));
    CheckRow::prose(
        "graph-fixed-guided",
        "graph::fixed_guided_beam_matches_small_deflection_theory",
        figures,
    )
    .check();
    assert!(
        (short - expect).abs() < 1e-3 * expect,
        "{short} vs {expect}"
    );
}

/// A parallelogram: two parallel flexures 0.5 L apart carrying a stage.
fn parallelogram(load: [f64; 2]) -> Mechanism {
    Mechanism::new(
        vec![Pose::new(1.0, 0.25, 0.0)],
        vec![
            (unit(), GROUND, Pose::new(0.0, 0.0, 0.0), Some(0)),
            (unit(), GROUND, Pose::new(0.0, 0.5, 0.0), Some(0)),
        ],
        vec![GraphLoad::Body {
            body: 0,
            at: [0.0, 0.0],
            force: load,
            moment: 0.0,
        }],
        vec![],
    )
    .unwrap()
}

/// The parallelogram's transverse stiffness is 24 EI/L³ (two guided beams) at small loads, the
/// stage barely turns, and its compliance at the stage centre says the same.
#[test]
fn parallelogram_transverse_stiffness() {
    let f = 1e-3;
    let m = parallelogram([0.0, f]);
    let s = solve(&m, &model("exact"), None);
    assert!(s.converged && s.stable, "{:?}", s.message);
    let dy = s.bodies[0].y - 0.25;
    println!(
        "parallelogram: k = {:.5} (24), stage rotation {:.3e}",
        f / dy,
        s.bodies[0].angle
    );
    assert!((f / dy - 24.0).abs() < 1e-3 * 24.0);
    CheckRow::prose(
        "graph-parallelogram",
        "graph::parallelogram_transverse_stiffness",
        vec![Figure::pin("exact k, EI/L³", f / dy, "24.00000")],
    )
    .check();
    assert!(s.bodies[0].angle.abs() < 1e-3 * dy);
    let c = s.point_compliance(0, [0.0, 0.0]);
    assert!((c[(1, 1)] - 1.0 / 24.0).abs() < 1e-3 / 24.0, "{c}");
}

/// One flexure to a loaded body is the cantilever with that load at its tip.
#[test]
fn a_body_on_one_flexure_is_a_cantilever() {
    let load = [-0.7, 2.5];
    let m = Mechanism::new(
        vec![Pose::new(1.0, 0.0, 0.0)],
        vec![(unit(), GROUND, Pose::default(), Some(0))],
        vec![GraphLoad::Body {
            body: 0,
            at: [0.0, 0.0],
            force: load,
            moment: 0.3,
        }],
        vec![],
    )
    .unwrap();
    let s = solve(&m, &model("exact"), None);
    let e = ExactElastica.equilibrium(&unit(), &[TipLoad::at_tip(load[0], load[1], 0.3)], None);
    assert!(s.converged);
    let b = s.bodies[0];
    assert!(
        (b.x - e.tip.x).abs() < 1e-9
            && (b.y - e.tip.y).abs() < 1e-9
            && (b.angle - e.tip.angle).abs() < 1e-9,
        "{b:?} vs {:?}",
        e.tip
    );
}

/// The models agree on a parallelogram at a large load (FEM-64 and SCM against exact).
#[test]
fn models_agree_on_a_loaded_parallelogram() {
    let m = parallelogram([0.5, 6.0]);
    let ex = solve(&m, &model("exact"), None);
    assert!(ex.converged, "{:?}", ex.message);
    for name in ["fem", "scm"] {
        let s = solve(&m, &model(name), None);
        assert!(s.converged, "{name}: {:?}", s.message);
        let (a, b) = (s.bodies[0], ex.bodies[0]);
        let err = (a.x - b.x).hypot(a.y - b.y);
        println!(
            "{name}: stage at ({:.5}, {:.5}, {:.5}) vs exact ({:.5}, {:.5}, {:.5}): {err:.2e}",
            a.x, a.y, a.angle, b.x, b.y, b.angle
        );
        assert!(err < 2e-3, "{name}: {err}");
    }
}

const PARALLELOGRAM: &str = r#"{ "model": "exact",
  "bodies": [ { "pose": { "x": 1, "y": 0.25, "angle": 0 } } ],
  "flexures": [
    { "length": 1, "ei": 1, "base": { "body": -1, "at": [0, 0], "angle": 0 }, "tip": { "body": 0 } },
    { "length": 1, "ei": 1, "base": { "body": -1, "at": [0, 0.5], "angle": 0 }, "tip": { "body": 0 } } ],
  "drives": [ { "body": 0, "at": [0, 0], "y": 0.35 } ],
  "probes": [ { "body": 0, "at": [0, 0] } ] }"#;

fn mech(json: &str) -> flexlab::scenario::MechanismScenario {
    serde_json::from_str(json).unwrap()
}

/// The mechanism format: a driven parallelogram. The drive holds y; the reaction is the stage
/// force (stiffer than 24 EI/L³ at 0.1 L: the flexures stretch-stiffen); the stage drops and
/// barely turns; the probe's compliance is zero along the drive, positive across; a warm start
/// repeats the solution in fewer steps.
#[test]
fn driven_parallelogram_through_the_format() {
    let r = flexlab::scenario::solve_mechanism(&mech(PARALLELOGRAM), None).unwrap();
    assert_eq!(r.status, "converged", "{:?}", r.message);
    assert!(r.stable);
    let b = r.bodies[0].pose;
    assert!((b.y - 0.35).abs() < 1e-12);
    let fy = r.reactions[0].force[1];
    let drop = 1.0 - b.x;
    println!("driven parallelogram δ = 0.1: force {fy:.6} (linear 2.4), drop {drop:.6} (≈ 0.6 δ² = 0.006), angle {:.3e}", b.angle);
    assert!(fy > 2.4 && fy < 2.4 * 1.1, "{fy}");
    assert!((drop - 0.006).abs() < 0.05 * 0.006, "{drop}");
    assert!(b.angle.abs() < 1e-3, "{}", b.angle);
    let c = r.probes[0].compliance;
    assert!(c[1][1].abs() < 1e-12 && c[0][0] >= -1e-15, "{c:?}");
    let again = flexlab::scenario::solve_mechanism(&mech(PARALLELOGRAM), Some(&r.state.q)).unwrap();
    assert!((again.reactions[0].force[1] - fy).abs() < 1e-9 * fy);
    assert!(
        again.iterations < r.iterations,
        "{} vs {}",
        again.iterations,
        r.iterations
    );
}

/// Bad input names its field.
#[test]
fn mechanism_errors_name_the_field() {
    let cases = [
        (PARALLELOGRAM.replace(r#""tip": { "body": 0 } } ]"#, r#""tip": { "body": 3 } } ]"#), "flexures[1].tip.body"),
        (PARALLELOGRAM.replace(r#""drives": [ { "body": 0,"#, r#""drives": [ { "body": -1,"#), "drives[0].body"),
        (PARALLELOGRAM.replace(r#""length": 1, "ei": 1, "base": { "body": -1, "at": [0, 0.5]"#, r#""length": -1, "ei": 1, "base": { "body": -1, "at": [0, 0.5]"#), "flexures[1].length"),
        (PARALLELOGRAM.replace(r#""tip": { "body": 0 } },"#, r#""tip": { "body": 0 } }, { "length": 1, "ei": 1, "base": { "body": -1 } },"#).replace(r#""bodies": [ { "pose": { "x": 1, "y": 0.25, "angle": 0 } } ]"#, r#""bodies": [ { "pose": { "x": 1, "y": 0.25, "angle": 0 } }, { "pose": { "x": 5, "y": 5, "angle": 0 } } ]"#), "bodies[1]"),
        (PARALLELOGRAM.replace(r#""y": 0.35 }"#, r#""y": 0.35, "x": 1, "angle": 0 }, { "body": 0, "x": 2 }"#), "drives[1]"),
    ];
    for (json, field) in cases {
        let e = mech(&json).validate().unwrap_err().to_string();
        assert!(
            e.starts_with(&format!("{field}:")) || e.starts_with(&format!("{field} ")),
            "{field}: {e}"
        );
    }
}

/// The cross-axis pivot: two flexures of length L crossing at their midpoints at ±45°, welded
/// to a rotor. Small-rotation theory (derived here from the clamped–clamped beam stiffness
/// EI/L³ [[12, −6L], [−6L, 4L²]] for tip deflection v and rotation φ): a rotor turning by θ
/// about the crossing point moves each tip by v = θL/2, φ = θ, so each flexure stores
/// ½ (EI/L³)(12·L²/4 − 6L² + 4L²) θ² = ½ (EI/L) θ²: the pivot's stiffness is 2 EI/L, and the
/// rotor turns about the crossing point (centre shift second order in θ).
#[test]
fn cross_axis_pivot_rotational_stiffness() {
    let h = 0.5 / 2f64.sqrt();
    let m = Mechanism::new(
        vec![Pose::new(0.0, 0.0, 0.0)],
        vec![
            (
                unit(),
                GROUND,
                Pose::new(-h, -h, std::f64::consts::FRAC_PI_4),
                Some(0),
            ),
            (
                unit(),
                GROUND,
                Pose::new(h, -h, 3.0 * std::f64::consts::FRAC_PI_4),
                Some(0),
            ),
        ],
        vec![GraphLoad::Body {
            body: 0,
            at: [0.0, 0.0],
            force: [0.0, 0.0],
            moment: 1e-3,
        }],
        vec![],
    )
    .unwrap();
    for name in ["exact", "scm", "fem"] {
        let s = solve(&m, &model(name), None);
        assert!(s.converged && s.stable, "{name}: {:?}", s.message);
        let b = s.bodies[0];
        let k = 1e-3 / b.angle;
        let shift = b.x.hypot(b.y);
        println!("{name}: cross-axis pivot K = {k:.6} EI/L (2), centre shift {shift:.2e} L at θ = {:.2e}", b.angle);
        let tol = if name == "fem" {
            2.0 / 64.0f64.powi(2)
        } else {
            1e-4
        };
        assert!((k - 2.0).abs() < tol * 2.0, "{name}: {k}");
        assert!(shift < 1e-2 * b.angle, "{name}: shift {shift}");
        if name == "exact" {
            CheckRow::prose(
                "graph-cross-axis",
                "graph::cross_axis_pivot_rotational_stiffness",
                vec![Figure::pin("exact K, EI/L", k, "2.000000")],
            )
            .check();
        }
    }
}

/// A displacement-driven path: the fixed-guided beam pushed to δ = 0.6 L in 30 steps. Every
/// point is an equilibrium (equals a direct solve at its λ), the reaction grows with δ
/// (stiffening past 12 EI/L³ as the flexure stretches into tension), and the path reaches the
/// end.
#[test]
fn driven_path_matches_direct_solves() {
    let m = fixed_guided(0.6);
    let p = flexlab::mechanism::graph::path(&m, &model("exact"), 1.0, 30);
    assert!(p.message.is_none(), "{:?}", p.message);
    // 30 steps, some subdivided where Newton from the last point needs a shorter one
    assert!(p.points.len() >= 31);
    assert!((p.points.last().unwrap().lambda - 1.0).abs() < 1e-12);
    let f: Vec<f64> = p
        .points
        .iter()
        .map(|q| q.solution.reactions[0][1])
        .collect();
    assert!(f.windows(2).all(|w| w[1] > w[0]), "{f:?}");
    let end = *f.last().unwrap();
    let secant = end / 0.6;
    println!(
        "fixed-guided to δ = 0.6 L in {} points: force {end:.4} (secant {secant:.3} EI/L³ vs 12)",
        p.points.len()
    );
    assert!(secant > 12.0);
    for q in p.points.iter().step_by(10) {
        let d = solve(&m.scaled(q.lambda), &model("exact"), None);
        let (a, b) = (d.reactions[0][1], q.solution.reactions[0][1]);
        assert!(
            (a - b).abs() < 1e-8 * (1.0 + b.abs()),
            "λ = {}: {a} vs {b}",
            q.lambda
        );
    }
}

/// A welded flexure past its *cantilever* critical load: the compressed flexure of a
/// parallelogram loaded off centre (the stage at y ≈ 0.351) is past the load where its tip
/// compliance under a prescribed wrench is singular, though held at both ends it is regular.
/// The exact model (mixed: force and κ₀ unknowns, module docs of `graph::solve`) passes it;
/// FEM-N converges to it at second order.
#[test]
fn offset_load_past_a_flexure_cantilever_critical_load() {
    let m = Mechanism::new(
        vec![Pose::new(1.0, 0.25, 0.0)],
        vec![
            (unit(), GROUND, Pose::new(0.0, 0.0, 0.0), Some(0)),
            (unit(), GROUND, Pose::new(0.0, 0.5, 0.0), Some(0)),
        ],
        vec![GraphLoad::Body {
            body: 0,
            at: [0.08, 0.0],
            force: [0.0, 2.448],
            moment: 0.0,
        }],
        vec![],
    )
    .unwrap();
    let ex = solve(&m, &model("exact"), None);
    assert!(ex.converged && ex.stable, "{:?}", ex.message);
    let b = ex.bodies[0];
    let err = |n: usize| {
        let fem = ModelKind::parse("fem", |k| (k == "elements").then_some(n as f64)).unwrap();
        let s = solve(&m, &fem, None);
        assert!(s.converged, "fem-{n}: {:?}", s.message);
        let p = s.bodies[0];
        (p.x - b.x).hypot(p.y - b.y)
    };
    let e: Vec<f64> = [8, 16, 32].iter().map(|n| err(*n)).collect();
    let order: Vec<f64> = e.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!(
        "offset-loaded parallelogram, exact stage ({:.6}, {:.6}); FEM-8/16/32 errors {:?}, orders {order:.2?}",
        b.x,
        b.y,
        e.iter().map(|v| format!("{v:.2e}")).collect::<Vec<_>>()
    );
    assert!((b.y - 0.351).abs() < 2e-3, "{}", b.y);
    assert!(order.iter().all(|o| (o - 2.0).abs() < 0.3), "{order:?}");
    // SCM-N: spectral (each added mode cuts the error by a large factor)
    let scm: Vec<f64> = [3, 5, 7]
        .iter()
        .map(|n| {
            let md = ModelKind::parse("scm", |k| (k == "modes").then_some(*n as f64)).unwrap();
            let s = solve(&m, &md, None);
            assert!(s.converged, "scm-{n}: {:?}", s.message);
            let p = s.bodies[0];
            (p.x - b.x).hypot(p.y - b.y)
        })
        .collect();
    println!(
        "offset-loaded parallelogram, SCM-3/5/7 errors {:?}",
        scm.iter().map(|v| format!("{v:.2e}")).collect::<Vec<_>>()
    );
    assert!(scm[1] < 0.1 * scm[0] && scm[2] < 0.1 * scm[1], "{scm:?}");
    let lo = order.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = order.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    CheckRow::prose(
        "graph-offset-parallelogram",
        "graph::offset_load_past_a_flexure_cantilever_critical_load",
        vec![
            Figure::pin("FEM-8 stage error, L", e[0], "1.6e-3"),
            Figure::pin("FEM-16 stage error, L", e[1], "4.1e-4"),
            Figure::pin("FEM-32 stage error, L", e[2], "1.0e-4"),
            Figure::pin("FEM lowest observed order", lo, "2.00"),
            Figure::pin("FEM highest observed order", hi, "2.00"),
            Figure::pin("SCM-3 stage error, L", scm[0], "1.8e-4"),
            Figure::pin("SCM-5 stage error, L", scm[1], "3.9e-9"),
            Figure::pin("SCM-7 stage error, L", scm[2], "1.4e-11"),
        ],
    )
    .check();
}

/// The fixed-guided beam at large deflection (δ = 0.6 L, x free) is two cantilevers of
/// length L/2 under the same transverse force, meeting at the inflection point: the mechanism
/// solve against the single-flexure solver (closed form and Newton on κ₀, an independent
/// path) to 1e-9.
#[test]
fn fixed_guided_beam_is_two_half_cantilevers() {
    let s = solve(&fixed_guided(0.6), &model("exact"), None);
    assert!(s.converged && s.stable, "{:?}", s.message);
    let f = s.reactions[0][1];
    let half = Flexure::new(0.5, 1.0).unwrap();
    let c = ExactElastica.equilibrium(&half, &[TipLoad::at_tip(0.0, f, 0.0)], None);
    println!(
        "fixed-guided δ = 0.6: force {f:.9}, half cantilever tip ({:.9}, {:.9}) vs guided end / 2 ({:.9}, 0.3)",
        c.tip.x,
        c.tip.y,
        s.bodies[0].x / 2.0
    );
    let d = (c.tip.y - 0.3)
        .abs()
        .max((2.0 * c.tip.x - s.bodies[0].x).abs());
    println!("fixed-guided δ = 0.6 vs two half cantilevers: {d:.1e}");
    CheckRow::prose(
        "graph-half-cantilevers",
        "graph::fixed_guided_beam_is_two_half_cantilevers",
        vec![Figure::max("largest difference, L", d, "1e-14").slack(
            3.0,
            "at the floating-point floor (a few ulps of 0.3): its digit is noise",
        )],
    )
    .check();
    assert!((s.reactions[0][2]).abs() > 0.0);
}

/// The clamped–clamped bistable beam: two flexures, ground — mid body — right clamp body. The
/// clamp is driven 0.1 L inward (x = 1.9, y = 0, angle 0); a 0.01 EI/L² lift on the mid body
/// picks the upper buckled state (compressive force just above the Euler load of the 2 L
/// span, π² EI/L²). Then the mid body's y is driven from that state down to its mirror image,
/// each solve warm-started from the last (the warm state carries over from the scenario
/// without the mid drive), in shorter steps where Newton needs them or where a step passes
/// the bifurcation near the top (the symmetric branch turns unstable in the mid body's
/// rotation; measured: no step here needs the step-off, none says it). Under displacement
/// control the curve is S-shaped: zero force at both stable states and at the middle (the
/// antisymmetric S shape, mid body turned), negative stiffness between, odd in y, every
/// point stable with the drive held (under force control the beam snaps at the largest
/// force). FEM-64 draws the same curve.
#[test]
fn bistable_beam_force_displacement_under_displacement_control() {
    let bodies = vec![Pose::new(1.0, 0.0, 0.0), Pose::new(2.0, 0.0, 0.0)];
    let flexures = vec![
        (unit(), GROUND, Pose::default(), Some(0)),
        (unit(), 0, Pose::default(), Some(1)),
    ];
    let clamp = Drive {
        body: 1,
        at: [0.0, 0.0],
        x: Some(1.9),
        y: Some(0.0),
        angle: Some(0.0),
    };
    let curve = |name: &str| {
        let md = model(name);
        let lift = GraphLoad::Body {
            body: 0,
            at: [0.0, 0.0],
            force: [0.0, 0.01],
            moment: 0.0,
        };
        let pre =
            Mechanism::new(bodies.clone(), flexures.clone(), vec![lift], vec![clamp]).unwrap();
        let up = solve(&pre, &md, None);
        assert!(up.converged && up.stable, "{name}: {:?}", up.message);
        let axial = -up.reactions[0][0];
        assert!(axial > 9.8 && axial < 10.5, "{name}: {axial}");
        let y0 = up.bodies[0].y;
        let mut state = up.state.clone();
        let mut out = Vec::new();
        let at = |y: f64, state: &[f64]| {
            let mid = Drive {
                body: 0,
                at: [0.0, 0.0],
                x: None,
                y: Some(y),
                angle: None,
            };
            let mech =
                Mechanism::new(bodies.clone(), flexures.clone(), vec![], vec![clamp, mid]).unwrap();
            flexlab::mechanism::graph::step(&mech, &md, state)
        };
        let n = 20;
        let mut y = y0;
        let mut stable = true;
        for k in 0..=n {
            // to the next grid point, in shorter steps where Newton from the last point fails
            // or lands on an equilibrium of other stability without stepping off it (a
            // bifurcation passed: the step is shortened until the solve steps off there)
            let target = y0 * (1.0 - 2.0 * k as f64 / n as f64);
            let mut h = target - y;
            let s = loop {
                let s = at(y + h, &state);
                let said = |m: &str| s.message.as_deref().is_some_and(|t| t.contains(m));
                let ok =
                    s.converged && (s.stable == stable || said(STEPPED_OFF) || h.abs() < 1e-4 * y0);
                if ok {
                    y += h;
                    state = s.state.clone();
                    stable = s.stable;
                    if (y - target).abs() < 1e-15 {
                        break s;
                    }
                    h = target - y;
                } else {
                    h *= 0.5;
                    assert!(h.abs() > 1e-6 * y0, "{name}: stuck at y = {y}");
                }
            };
            y = target;
            state = s.state.clone();
            out.push((y, -s.reactions[1][1], s.stable, s.bodies[0].angle));
        }
        (y0, out)
    };
    let (y0, ex) = curve("exact");
    let n = ex.len() - 1;
    let fmax = ex.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    println!(
        "bistable beam, exact: y0 = {y0:.6}, force (push down) at y0 {:.2e}, middle {:.2e}, largest |F| {fmax:.4}; stable at {:?}",
        ex[0].1,
        ex[n / 2].1,
        ex.iter().filter(|p| p.2).map(|p| (p.0 * 1e3).round() / 1e3).collect::<Vec<_>>()
    );
    // the stable states carry only the 0.01 lift that picked them; the middle carries nothing
    assert!((ex[0].1 + 0.01).abs() < 1e-3, "{}", ex[0].1);
    assert!(ex[n / 2].1.abs() < 1e-6 * fmax, "{}", ex[n / 2].1);
    // odd in y
    for k in 0..=n {
        assert!(
            (ex[k].1 + ex[n - k].1).abs() < 1e-6 * fmax,
            "{k}: {:?} {:?}",
            ex[k],
            ex[n - k]
        );
    }
    // pushing down from the upper state takes force, then less: negative stiffness between
    assert!(ex[n / 4].1 > 0.5 * fmax, "{:?}", ex[n / 4]);
    let slope_mid = (ex[n / 2 + 1].1 - ex[n / 2 - 1].1) / (ex[n / 2 + 1].0 - ex[n / 2 - 1].0);
    assert!(
        slope_mid > 0.0,
        "dF/dy at the middle {slope_mid}: F falls as y falls"
    );
    // held by the drive, every point is stable (negative stiffness is unstable under force
    // control only: there the beam snaps at the largest force); the middle is the
    // antisymmetric S shape, the mid body turned
    assert!(ex.iter().all(|p| p.2));
    assert!(ex[n / 2].3.abs() > 0.1, "{:?}", ex[n / 2]);
    let peak = ex.iter().position(|p| p.1.abs() == fmax).unwrap();
    println!(
        "bistable beam, exact: largest force on the grid at y = {:.4}, F = {:.4} (force control snaps at the peak, just below the top); mid angle at y = 0: {:.4} rad",
        ex[peak].0, ex[peak].1, ex[n / 2].3
    );
    let (_, fe) = curve("fem");
    let dev = ex
        .iter()
        .zip(&fe)
        .map(|(a, b)| (a.1 - b.1).abs())
        .fold(0.0, f64::max);
    println!("bistable beam, FEM-64 vs exact: largest force difference {dev:.2e} (of {fmax:.3})");
    assert!(dev < 1e-2 * fmax, "{dev}");
    CheckRow::prose(
        "graph-bistable",
        "graph::bistable_beam_force_displacement_under_displacement_control",
        vec![
            Figure::pin("mid body angle at y = 0, rad", ex[n / 2].3.abs(), "0.564"),
            Figure::pin(
                "largest force on the grid, EI/L²",
                ex[peak].1.abs(),
                "6.874",
            ),
            Figure::pin("its y, L", ex[peak].0, "0.252"),
            Figure::max(
                "FEM-64 vs exact, largest force difference, EI/L²",
                dev,
                "2.5e-3",
            ),
        ],
    )
    .check();
}

/// A serial chain through the graph format (two flexures and two rigid links, the finger of
/// paper 001 Fig. 7 without its tendon, a dead load on the distal link): the same poses as
/// the serial-chain solver to 1e-10, in the exact model and SCM-3.
#[test]
fn serial_chain_through_the_graph_matches_the_chain_solver() {
    let mut worst = 0.0f64;
    for name in ["exact", "scm"] {
        let chain: flexlab::Scenario = serde_json::from_str(&format!(
            r#"{{ "model": "{name}", "options": {{ "modes": 3 }},
  "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 3 }} }},
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 2.5 }} }} ],
  "loads":  [ {{ "segment": 3, "at": [-1.25, 0.3], "force": [0.2, -0.3], "moment": 0.1 }} ] }}"#
        ))
        .unwrap();
        let c = flexlab::solve(&chain, None).unwrap();
        assert_eq!(c.status, "converged", "{name}: {:?}", c.message);
        let m = Mechanism::new(
            vec![Pose::new(1.0, 0.0, 0.0), Pose::new(5.0, 0.0, 0.0)],
            vec![
                (unit(), GROUND, Pose::default(), Some(0)),
                (unit(), 0, Pose::new(3.0, 0.0, 0.0), Some(1)),
            ],
            vec![GraphLoad::Body {
                body: 1,
                at: [1.25, 0.3],
                force: [0.2, -0.3],
                moment: 0.1,
            }],
            vec![],
        )
        .unwrap();
        let g = solve(&m, &model(name), None);
        assert!(g.converged && g.stable, "{name}: {:?}", g.message);
        // chain segment 1 starts where body 0 is; segment 3 starts where body 1 is
        for (seg, body) in [(1, 0), (3, 1)] {
            let (a, b) = (c.segments[seg].start, g.bodies[body]);
            let d = (a.x - b.x)
                .abs()
                .max((a.y - b.y).abs())
                .max((a.angle - b.angle).abs());
            println!("{name}: chain segment {seg} vs body {body}: {d:.1e}");
            assert!(d < 1e-10, "{name}: {a:?} vs {b:?}");
            worst = worst.max(d);
        }
    }
    CheckRow::prose(
        "graph-serial-chain",
        "graph::serial_chain_through_the_graph_matches_the_chain_solver",
        vec![
            Figure::max("largest pose difference (exact, SCM-3)", worst, "1.9e-13").slack(
                3.0,
                "a few ulps of the poses (order 1–5): its last digit is noise",
            ),
        ],
    )
    .check();
}

/// Maxwell–Betti and the probe compliance: finite differences of the stage's position under
/// an extra force at the probe (two solves per direction) give a symmetric 2×2 matrix equal
/// to the reported compliance (drives held), here a parallelogram loaded off centre at large
/// deflection; and a drive's reaction is the derivative of the strain energy along it.
#[test]
fn probe_compliance_and_reactions_against_finite_differences() {
    let at = [0.3, 0.1];
    let loaded = |extra: [f64; 2]| {
        Mechanism::new(
            vec![Pose::new(1.0, 0.25, 0.0)],
            vec![
                (unit(), GROUND, Pose::default(), Some(0)),
                (unit(), GROUND, Pose::new(0.0, 0.5, 0.0), Some(0)),
            ],
            vec![
                GraphLoad::Body {
                    body: 0,
                    at: [0.08, 0.0],
                    force: [0.5, 1.5],
                    moment: 0.0,
                },
                GraphLoad::Body {
                    body: 0,
                    at,
                    force: extra,
                    moment: 0.0,
                },
            ],
            vec![],
        )
        .unwrap()
    };
    let (mut worst_dev, mut worst_asym) = (0.0f64, 0.0f64);
    for name in ["exact", "scm"] {
        let md = model(name);
        let s0 = solve(&loaded([0.0, 0.0]), &md, None);
        assert!(s0.converged && s0.stable, "{name}: {:?}", s0.message);
        let c = s0.point_compliance(0, at);
        let h = 1e-5;
        let mut fd = [[0.0; 2]; 2];
        for j in 0..2 {
            let mut e = [0.0; 2];
            e[j] = h;
            let p = solve(&loaded(e), &md, Some(&s0.state)).bodies[0].transform(at);
            e[j] = -h;
            let q = solve(&loaded(e), &md, Some(&s0.state)).bodies[0].transform(at);
            for i in 0..2 {
                fd[i][j] = (p[i] - q[i]) / (2.0 * h);
            }
        }
        let asym = (fd[0][1] - fd[1][0]).abs();
        let dev = (0..4)
            .map(|k| (fd[k / 2][k % 2] - c[(k / 2, k % 2)]).abs())
            .fold(0.0, f64::max);
        println!(
            "{name}: probe compliance FD {fd:.6?}, |C12 − C21| {asym:.1e}, vs reported {dev:.1e}"
        );
        assert!(asym < 1e-6 && dev < 1e-6, "{name}: {fd:?} vs {c}");
        worst_dev = worst_dev.max(dev);
        worst_asym = worst_asym.max(asym);
    }
    let mut figures = vec![
        Figure::max("FD vs reported compliance", worst_dev, "7.7e-12").slack(3.0, FD_NOISE),
        Figure::max("FD |C12 − C21|", worst_asym, "5.6e-12").slack(3.0, FD_NOISE),
    ];
    // a drive's reaction = dU/dy (no dead loads: the drive does all the work)
    let driven = |y: f64| {
        Mechanism::new(
            vec![Pose::new(1.0, 0.25, 0.0)],
            vec![
                (unit(), GROUND, Pose::default(), Some(0)),
                (unit(), GROUND, Pose::new(0.0, 0.5, 0.0), Some(0)),
            ],
            vec![],
            vec![Drive {
                body: 0,
                at: [0.2, 0.0],
                x: None,
                y: Some(y),
                angle: None,
            }],
        )
        .unwrap()
    };
    for name in ["exact", "scm", "fem"] {
        let md = model(name);
        let s = solve(&driven(0.55), &md, None);
        assert!(s.converged, "{name}: {:?}", s.message);
        let h = 1e-5;
        let u = |y: f64| solve(&driven(y), &md, Some(&s.state)).energy;
        let du = (u(0.55 + h) - u(0.55 - h)) / (2.0 * h);
        let f = s.reactions[0][1];
        println!(
            "{name}: driven parallelogram y = 0.55 (0.3 L up): reaction {f:.8}, dU/dy {du:.8}"
        );
        assert!((f - du).abs() < 1e-6 * f.abs(), "{name}: {f} vs {du}");
        if name == "exact" {
            figures.push(Figure::pin("exact reaction at y = 0.55", f, "7.70424964"));
        }
    }
    CheckRow::prose(
        "graph-finite-differences",
        "graph::probe_compliance_and_reactions_against_finite_differences",
        figures,
    )
    .check();
}

const FD_NOISE: &str =
    "finite differences of two solves (h = 1e-5): their last digit is rounding noise";
