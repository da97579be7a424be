//! Small vibrations about a mechanism's equilibrium (rigid bodies, massless flexures) against
//! closed forms: the cantilever with a rigid tip body (the 2-DOF problem of the tip stiffness
//! EI/L³ [[12, −6L], [−6L, 4L²]] and the body's mass matrix) and the compressed cantilever
//! with a tip mass (its lateral stiffness P α / (tan αL − αL) → 0 at the buckling load);
//! flexures with their own mass in mechanisms against the beam frequency equations (free,
//! clamped–clamped, with a tip mass), and the massless limit.
//! Runs natively and under Node (wasm32).

mod common;
use common::{CheckRow, Figure};
use flexlab::analysis::modes::{mass_matrix, modes, BodyInertia};
use flexlab::math::pose::Pose;
use flexlab::mechanism::graph::{solve, GraphLoad, Mechanism, GROUND};
use flexlab::models::registry::ModelKind;
use flexlab::Flexure;
use nalgebra::{Matrix2, SymmetricEigen};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn model(name: &str) -> ModelKind {
    ModelKind::parse(name, |k| (k == "elements").then_some(64.0)).unwrap()
}

/// A unit cantilever (L = 2, EI = 3) with a tip body (com at the tip), a dead force on it.
fn cantilever(force: [f64; 2]) -> Mechanism {
    Mechanism::new(
        vec![Pose::new(2.0, 0.0, 0.0)],
        vec![(
            Flexure::new(2.0, 3.0).unwrap(),
            GROUND,
            Pose::default(),
            Some(0),
        )],
        vec![GraphLoad::Body {
            body: 0,
            at: [0.0, 0.0],
            force,
            moment: 0.0,
        }],
        vec![],
    )
    .unwrap()
}

#[test]
fn tip_body_on_a_cantilever_two_dof_closed_form() {
    let (l, ei, m, j) = (2.0f64, 3.0f64, 0.7f64, 0.05f64);
    let k = Matrix2::new(12.0, -6.0 * l, -6.0 * l, 4.0 * l * l) * (ei / l.powi(3));
    // M^-1/2 K M^-1/2
    let s = Matrix2::new(1.0 / m.sqrt(), 0.0, 0.0, 1.0 / j.sqrt());
    let w2 = SymmetricEigen::new(s * k * s).eigenvalues;
    let mut f: Vec<f64> = w2
        .iter()
        .map(|v| v.sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(f64::total_cmp);
    let inertia = [BodyInertia {
        mass: m,
        inertia: j,
        com: [0.0, 0.0],
    }];
    let mut worst = [0.0f64; 3];
    for (i, name) in ["exact", "scm", "fem"].into_iter().enumerate() {
        let sol = solve(&cantilever([0.0, 0.0]), &model(name), None);
        assert!(sol.converged && sol.stable, "{name}");
        let md = modes(&sol, &inertia, 6, l);
        let got: Vec<f64> = md.modes.iter().map(|x| x.frequency).collect();
        println!(
            "{name}: tip body frequencies {got:.9?} vs closed form {f:.9?} ({:?})",
            md.message
        );
        // the axial direction is infinitely stiff: two finite frequencies
        assert_eq!(got.len(), 2, "{name}: {got:?}");
        let tol = if name == "fem" { 1e-3 } else { 1e-7 };
        for (a, b) in got.iter().zip(&f) {
            assert!((a - b).abs() < tol * b, "{name}: {a} vs {b}");
            worst[i] = worst[i].max((a / b - 1.0).abs());
        }
        // the first mode is mostly translation: its y component leads
        let b0 = md.modes[0].bodies[0];
        assert!(b0[0].abs() < 1e-6 && b0[1] > 0.0, "{b0:?}");
    }
    println!("tip body: max relative frequency errors exact, SCM-3, FEM-64 {worst:?}");
    CheckRow::prose(
        "modes-tip-body",
        "modes::tip_body_on_a_cantilever_two_dof_closed_form",
        vec![
            Figure::max("exact, max relative error", worst[0], "4e-15").slack(3.0, "at the floating-point floor (a few ulps of the frequency): its last digit is noise"),
            Figure::max("SCM-3, max relative error", worst[1], "4e-15").slack(3.0, "at the floating-point floor (a few ulps of the frequency): its last digit is noise"),
            Figure::max("FEM-64, max relative error", worst[2], "9e-5"),
        ],
    )
    .check();
}

#[test]
fn compressed_cantilever_with_a_tip_mass_softens_to_zero_at_buckling() {
    let (l, ei, m) = (2.0f64, 3.0f64, 0.7f64);
    let pcr = std::f64::consts::PI.powi(2) * ei / (4.0 * l * l);
    let inertia = [BodyInertia {
        mass: m,
        inertia: 0.0,
        com: [0.0, 0.0],
    }];
    let mut last = f64::INFINITY;
    let mut worst = 0.0f64;
    for r in [0.0, 0.3, 0.6, 0.9, 0.99] {
        let p = r * pcr;
        let sol = solve(&cantilever([-p, 0.0]), &model("exact"), None);
        assert!(sol.converged && sol.stable, "P = {p}");
        assert!(sol.bodies[0].y.abs() < 1e-12, "stays straight");
        let md = modes(&sol, &inertia, 3, l);
        assert_eq!(md.modes.len(), 1, "{:?}", md.message);
        let f = md.modes[0].frequency;
        let k = if p == 0.0 {
            3.0 * ei / l.powi(3)
        } else {
            let a = (p / ei).sqrt();
            p * a / ((a * l).tan() - a * l)
        };
        let expect = (k / m).sqrt() / (2.0 * std::f64::consts::PI);
        println!("P = {r:.2} P_cr: f = {f:.9} (closed form {expect:.9})");
        assert!((f - expect).abs() < 1e-6 * expect, "{f} vs {expect}");
        worst = worst.max((f / expect - 1.0).abs());
        assert!(f < last);
        last = f;
    }
    // at 0.99 P_cr the first frequency is a tenth of the unloaded one, and falls as √(P_cr − P)
    let f0 = (3.0 * ei / l.powi(3) / m).sqrt() / (2.0 * std::f64::consts::PI);
    assert!(last < 0.15 * f0, "{last} vs {f0}");
    CheckRow::prose(
        "modes-compressed-tip-mass",
        "modes::compressed_cantilever_with_a_tip_mass_softens_to_zero_at_buckling",
        vec![
            Figure::max("max relative error", worst, "2e-11"),
            Figure::pin("f(0.99 P_cr) / f(0)", last / f0, "0.10"),
        ],
    )
    .check();
}

#[test]
fn mass_matrix_about_the_origin_with_an_offset_centre_of_mass() {
    let sol = solve(&cantilever([0.0, 0.0]), &model("exact"), None);
    let mm = mass_matrix(
        &sol,
        &[BodyInertia {
            mass: 2.0,
            inertia: 0.5,
            com: [0.3, -0.4],
        }],
    );
    // T = ½ m |v + ω × r|² + ½ I ω²: m r_x = 0.6, −m r_y = 0.8, I + m r² = 0.5 + 2·0.25
    assert_eq!(mm[(0, 2)], 0.8);
    assert_eq!(mm[(1, 2)], 2.0 * 0.3);
    assert!((mm[(2, 2)] - 1.0).abs() < 1e-15);
    assert_eq!(mm, mm.transpose());
}

/// A mechanism scenario from JSON, its modes.
fn mech_modes(json: &str, count: usize) -> flexlab::scenario::modes::ModesResult {
    let s: flexlab::scenario::MechanismScenario = serde_json::from_str(json).unwrap();
    s.validate()
        .unwrap()
        .modes(
            &flexlab::scenario::modes::ModesOptions {
                count: count as f64,
            },
            None,
        )
        .unwrap()
}

/// The least root above `lo` of `f` (scan, then bisection).
fn root(f: impl Fn(f64) -> f64, lo: f64) -> f64 {
    let (mut a, mut b) = (lo, lo * 1.001);
    while f(a).signum() == f(b).signum() {
        a = b;
        b *= 1.001;
    }
    for _ in 0..200 {
        let c = 0.5 * (a + b);
        if f(c).signum() == f(a).signum() {
            a = c;
        } else {
            b = c;
        }
    }
    0.5 * (a + b)
}

/// Flexures with their own mass in mechanisms (the constrained formulation): a free
/// cantilever (1 + cos βL cosh βL = 0), a clamped–clamped flexure welded to the ground at
/// both ends (1 − cos βL cosh βL = 0) and a cantilever with a tip body of mass m
/// (1 + cos cosh + (m/μL) βL (cos sinh − sin cosh) = 0), SCM-9 and FEM-64.
#[test]
fn massive_flexures_in_mechanisms_against_the_beam_frequency_equations() {
    let (l, ei, mu) = (1.5f64, 2.0f64, 0.8f64);
    let hz =
        |beta: f64| beta * beta / (2.0 * std::f64::consts::PI) * (ei / (mu * l.powi(4))).sqrt();
    let free = |b: f64| 1.0 + b.cos() * b.cosh();
    let clamped = |b: f64| 1.0 - b.cos() * b.cosh();
    let ratio = 0.6;
    let tipped = |b: f64| free(b) + ratio * b * (b.cos() * b.sinh() - b.sin() * b.cosh());
    let want = [
        [root(free, 1.0), root(free, 4.0)],
        [root(clamped, 4.0), root(clamped, 7.0)],
        [root(tipped, 0.5), root(tipped, 3.5)],
    ];
    assert!((want[0][0] - 1.875104068711961).abs() < 1e-9);
    assert!((want[1][0] - 4.730040744862704).abs() < 1e-9);
    let mut worst = [0.0f64; 2];
    for (i, (model, options, tol)) in [
        ("scm", r#"{"modes": 9}"#, 1e-6),
        ("fem", r#"{"elements": 64}"#, 2e-3),
    ]
    .into_iter()
    .enumerate()
    {
        let flexure = |tip: &str| {
            format!(
                r#"{{"length": {l}, "ei": {ei}, "mass_per_length": {mu}, "base": {{"body": -1}} {tip}}}"#
            )
        };
        let cases = [
            format!(
                r#"{{"model": "{model}", "options": {options}, "flexures": [{}]}}"#,
                flexure("")
            ),
            format!(
                r#"{{"model": "{model}", "options": {options}, "bodies": [{{"pose": {{"x": {l}, "y": 0}}}}],
                    "flexures": [{}], "drives": [{{"body": 0, "x": {l}, "y": 0, "angle": 0}}]}}"#,
                flexure(r#", "tip": {"body": 0}"#)
            ),
            format!(
                r#"{{"model": "{model}", "options": {options}, "bodies": [{{"pose": {{"x": {l}, "y": 0}}, "mass": {}}}],
                    "flexures": [{}]}}"#,
                ratio * mu * l,
                flexure(r#", "tip": {"body": 0}"#)
            ),
        ];
        for (case, (json, w)) in cases.iter().zip(&want).enumerate() {
            let r = mech_modes(json, 2);
            assert_eq!(r.status, "converged", "{case}: {:?}", r.message);
            for (k, beta) in w.iter().enumerate() {
                let e = r.frequencies[k] / hz(*beta) - 1.0;
                println!(
                    "{model} case {case} mode {}: {:.9} vs {:.9} ({e:.1e})",
                    k + 1,
                    r.frequencies[k],
                    hz(w[k])
                );
                assert!(e.abs() < tol, "{model} case {case} mode {k}: {e}");
                worst[i] = worst[i].max(e.abs());
            }
            // the flexure's pattern moves with the mode: base fixed, unit largest motion
            let f = &r.modes[0].shape.flexures[0];
            assert!(f.x[0].abs() < 1e-12 && f.y[0].abs() < 1e-12);
            let big =
                f.x.iter()
                    .zip(&f.y)
                    .fold(0.0f64, |a, (x, y)| a.max(x.hypot(*y)));
            assert!(big <= 1.0 + 1e-9 && big > 0.1, "{big}");
        }
    }
    CheckRow::prose(
        "modes-mechanisms",
        "modes::massive_flexures_in_mechanisms_against_the_beam_frequency_equations",
        vec![
            Figure::max("SCM-9, max relative error", worst[0], "9e-7"),
            Figure::max("FEM-64, max relative error", worst[1], "6.4e-4"),
        ],
    )
    .check();
}

/// With vanishing flexure mass the constrained formulation gives the massless one's
/// frequencies (a parallelogram stage with mass and inertia, loaded and off centre).
#[test]
fn vanishing_flexure_mass_gives_the_massless_frequencies() {
    let json = |mu: f64| {
        let mass = if mu > 0.0 {
            format!(r#", "mass_per_length": {mu}"#)
        } else {
            String::new()
        };
        format!(
            r#"{{"model": "fem", "options": {{"elements": 32}},
                "bodies": [{{"pose": {{"x": 1, "y": 0.5}}, "mass": 2, "inertia": 0.1, "com": [0.1, 0]}}],
                "flexures": [
                    {{"length": 1, "ei": 1, "base": {{"body": -1, "at": [0, 0]}}, "tip": {{"body": 0}} {mass}}},
                    {{"length": 1, "ei": 1, "base": {{"body": -1, "at": [0, 1]}}, "tip": {{"body": 0}} {mass}}}],
                "loads": [{{"body": 0, "at": [0, 0.2], "force": [-1.5, 0.8]}}]}}"#
        )
    };
    let massless = mech_modes(&json(0.0), 3);
    let light = mech_modes(&json(1e-7), 3);
    assert!(massless.stable && light.stable);
    assert!(light.frequencies.len() >= 2, "{:?}", light.frequencies);
    assert!(
        massless.frequencies.len() >= 2,
        "{:?}",
        massless.frequencies
    );
    let mut worst = [0.0f64; 2];
    for (k, w) in worst.iter_mut().enumerate() {
        let e = light.frequencies[k] / massless.frequencies[k] - 1.0;
        println!(
            "mode {}: massless {:.9}, μ = 1e-7 {:.9} ({e:.1e})",
            k + 1,
            massless.frequencies[k],
            light.frequencies[k]
        );
        assert!(e.abs() < 1e-5, "{e}");
        *w = e.abs();
    }
    CheckRow::prose(
        "modes-massless-limit",
        "modes::vanishing_flexure_mass_gives_the_massless_frequencies",
        vec![
            Figure::max("μ = 1e-7 vs massless, f₁ relative error", worst[0], "2e-8"),
            Figure::max("μ = 1e-7 vs massless, f₂ relative error", worst[1], "7e-6"),
        ],
    )
    .check();
    // the exact model takes no flexure mass: an error naming it
    let s: flexlab::scenario::MechanismScenario = serde_json::from_str(&json(0.1).replace(
        r#""model": "fem", "options": {"elements": 32},"#,
        r#""model": "exact","#,
    ))
    .unwrap();
    let e = s
        .validate()
        .unwrap()
        .modes(&Default::default(), None)
        .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("flexures[0].mass_per_length: the exact model"),
        "{e}"
    );
}

/// Under gravity (a tip body with mass, inertia and an offset centre of mass on a cantilever,
/// its weight shaping the equilibrium), the frequencies of `modes` equal those from a
/// stiffness found by finite differences of the equilibrium: small extra forces and a moment
/// on the body, solved again, give the compliance C column by column, and C M φ = φ/ω².
#[test]
fn gravity_modes_against_finite_differences_of_the_equilibrium() {
    let (m, j, g) = (0.9, 0.04, 1.3);
    let json = |extra: [f64; 3]| {
        format!(
            r#"{{"model": "scm", "options": {{"modes": 8}},
                "bodies": [{{"pose": {{"x": 1, "y": 0}}, "mass": {m}, "inertia": {j}, "com": [0.2, 0.1]}}],
                "flexures": [{{"length": 1, "ei": 1, "base": {{"body": -1}}, "tip": {{"body": 0}}}}],
                "loads": [{{"body": 0, "at": [0, 0], "force": [{}, {}], "moment": {}}}],
                "gravity": [0, -{g}]}}"#,
            extra[0], extra[1], extra[2]
        )
    };
    let pose = |extra: [f64; 3]| {
        let s: flexlab::scenario::MechanismScenario = serde_json::from_str(&json(extra)).unwrap();
        let r = s.validate().unwrap().solve(None);
        assert_eq!(r.status, "converged");
        let p = r.bodies[0].pose;
        [p.x, p.y, p.angle]
    };
    let at = pose([0.0; 3]);
    assert!(at[1] < -0.1, "the weight bends it: {at:?}");
    let h = 1e-5;
    let mut c = nalgebra::Matrix3::zeros();
    for k in 0..3 {
        let (mut up, mut down) = ([0.0; 3], [0.0; 3]);
        up[k] = h;
        down[k] = -h;
        let (a, b) = (pose(up), pose(down));
        for r in 0..3 {
            c[(r, k)] = (a[r] - b[r]) / (2.0 * h);
        }
    }
    // the body's mass matrix about its origin, com at R(θ)(0.2, 0.1)
    let (s, co) = at[2].sin_cos();
    let rc = [0.2 * co - 0.1 * s, 0.2 * s + 0.1 * co];
    let mm = nalgebra::Matrix3::new(
        m,
        0.0,
        -m * rc[1],
        0.0,
        m,
        m * rc[0],
        -m * rc[1],
        m * rc[0],
        j + m * (rc[0] * rc[0] + rc[1] * rc[1]),
    );
    let mut mu: Vec<f64> = (c * mm)
        .eigenvalues()
        .unwrap()
        .iter()
        .copied()
        .filter(|v| *v > 1e-9)
        .collect();
    mu.sort_by(|a, b| b.total_cmp(a));
    let fd: Vec<f64> = mu
        .iter()
        .map(|v| 1.0 / (2.0 * std::f64::consts::PI * v.sqrt()))
        .collect();
    let r = mech_modes(&json([0.0; 3]), 3);
    println!("modes {:?}, from differences {fd:?}", r.frequencies);
    assert_eq!(r.frequencies.len(), fd.len());
    for (a, b) in r.frequencies.iter().zip(&fd) {
        assert!((a / b - 1.0).abs() < 1e-5, "{a} vs {b}");
    }
}

/// A mechanism flexure's own weight is not a load: with gravity and a flexure mass, `solve`
/// says so (naming the flexure), and the equilibrium is the one with the bodies' weight only.
#[test]
fn mechanism_flexure_weight_is_named_as_not_a_load() {
    let json = |mass: &str| {
        format!(
            r#"{{"model": "fem", "options": {{"elements": 16}},
                "bodies": [{{"pose": {{"x": 1, "y": 0}}, "mass": 0.5}}],
                "flexures": [{{"length": 1, "ei": 1, "base": {{"body": -1}}, "tip": {{"body": 0}} {mass}}}],
                "gravity": [0, -1]}}"#
        )
    };
    let solve = |j: &str| {
        let s: flexlab::scenario::MechanismScenario = serde_json::from_str(j).unwrap();
        s.validate().unwrap().solve(None)
    };
    let with = solve(&json(r#", "mass_per_length": 2"#));
    let without = solve(&json(""));
    assert!(with
        .message
        .as_deref()
        .unwrap()
        .contains("flexures[0]: a mechanism flexure's own weight is not a load"));
    assert!(without.message.is_none());
    assert_eq!(with.bodies[0].pose.y, without.bodies[0].pose.y);
}
