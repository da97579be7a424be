//! Serial chains: independent checks of the chain solver for every model, the paper 001
//! two-link finger (SCM-3 vs FEM-16 vs exact, Table 1 style), reciprocity, and the tendon.

#![allow(clippy::needless_range_loop)]

mod common;

use common::{fixed, parse, CheckRow, Figure};
use flexlab::{solve, Scenario, SolveResult};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use flexlab::models::registry::NAMES as MODELS;

/// The finger of the issue: two flexures, two rigid links, a tendon and a pad load.
fn finger(model: &str, tension: f64, pad: [f64; 2]) -> Scenario {
    parse(&format!(
        r#"{{ "model": "{model}", "options": {{ "modes": 3, "elements": 16 }},
  "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 3 }} }},
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 2.5 }} }} ],
  "loads":  [ {{ "segment": 3, "at": [-1.25, 0.3], "force": [{}, {}], "moment": 0 }} ],
  "tendon": {{ "tension": {tension}, "route": [ {{ "segment": -1, "at": [-0.2, 0.3] }},
              {{ "segment": 1, "at": [-2.9, 0.3] }}, {{ "segment": 1, "at": [-0.1, 0.3] }},
              {{ "segment": 3, "at": [-2.4, 0.3] }} ] }},
  "probes": [ {{ "segment": 1, "at": [-1.5, 0.3] }}, {{ "segment": 3, "at": [-1.25, 0.3] }} ] }}"#,
        pad[0], pad[1]
    ))
}

fn chain_path(s: &Scenario) -> SolveResult {
    s.validate().unwrap().solve_chain(None)
}

/// A chain holding one flexure, solved by the chain solver, equals the single-flexure
/// solver — for every model, with a rigid link and an offset load.
#[test]
fn single_flexure_chain_equals_single_solver() {
    for m in MODELS {
        let s = parse(&format!(
            r#"{{ "model": "{m}", "segments": [ {{ "flexure": {{ "length": 1.5, "ei": 2 }} }}, {{ "rigid": {{ "length": 0.7, "angle": 0.3 }} }} ],
                 "loads": [ {{ "segment": 1, "at": [0.1, 0.2], "force": [-0.4, 1.3], "moment": 0.2 }} ],
                 "probes": [ {{ "segment": 1, "at": [0, 0] }}, {{ "segment": 0 }} ] }}"#
        ));
        let a = solve(&s, None).unwrap();
        let b = chain_path(&s);
        assert_eq!(b.status, "converged", "{m}");
        assert!(a.stable && b.stable, "{m}");
        let tol = 1e-9;
        assert!(
            (a.tip.x - b.tip.x).abs() < tol && (a.tip.y - b.tip.y).abs() < tol,
            "{m}: {:?} {:?}",
            a.tip,
            b.tip
        );
        for (pa, pb) in a.probes.iter().zip(&b.probes) {
            for i in 0..2 {
                for j in 0..2 {
                    assert!(
                        (pa.compliance[i][j] - pb.compliance[i][j]).abs() < 1e-8,
                        "{m}: {:?} {:?}",
                        pa.compliance,
                        pb.compliance
                    );
                }
            }
        }
        assert!((a.energy - b.energy).abs() < 1e-9, "{m}");
    }
}

/// Inserting zero-length rigid links anywhere changes nothing.
#[test]
fn zero_length_rigid_link_changes_nothing() {
    for m in MODELS {
        let a = solve(&finger(m, 0.5, [0.0, -0.2]), None).unwrap();
        let mut s = finger(m, 0.5, [0.0, -0.2]);
        // Insert a zero-length link after segment 1 and shift indices.
        s.segments.insert(
            2,
            flexlab::scenario::Segment::Rigid {
                length: 0.0,
                angle: 0.0,
            },
        );
        for l in &mut s.loads {
            if l.segment >= 2 {
                l.segment += 1;
            }
        }
        for p in s
            .probes
            .iter_mut()
            .chain(s.tendon.as_mut().unwrap().route.iter_mut())
        {
            if p.segment >= 2 {
                p.segment += 1;
            }
        }
        let b = solve(&s, None).unwrap();
        assert!(
            (a.tip.x - b.tip.x).abs() < 1e-9 && (a.tip.y - b.tip.y).abs() < 1e-9,
            "{m}"
        );
        assert!(
            (a.probes[1].ellipse.major - b.probes[1].ellipse.major).abs()
                < 1e-8 * a.probes[1].ellipse.major,
            "{m}"
        );
    }
}

/// Paper 001 Table 1 style: SCM-3 against FEM-16 and the exact chain on the finger (tendon
/// pulled and slack, both pads). Paper 001 Table 1 has SCM-3 within 0.1 % of FEM-16 in
/// compliance and 0.1° in the major axis angle; here FEM-16 is itself 0.15 % off the exact
/// chain (its O(1/N²) discretisation error, see `fem_chain_converges_to_exact`), so SCM-3
/// vs FEM-16 is asserted at the measured figures of the README (max compliance within
/// `MAJOR` %, min compliance within `MINOR` %, angle within `ANGLE`°), and SCM-3 vs exact
/// at 0.01 %.
#[test]
fn finger_scm_fem_exact_agree_like_table_1() {
    // The README's figures, rounded up at their last digit: SCM-3 vs FEM-16 max compliance
    // within 0.14 % (0.145), min compliance within 0.64 % (0.645), angle within 0.04° (0.045).
    const MAJOR: f64 = 0.145;
    const MINOR: f64 = 0.645;
    const ANGLE: f64 = 0.045;
    let (mut d_major, mut d_minor, mut d_angle, mut d_exact) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut d_fem_exact = 0.0f64;
    let mut pulled = None;
    for (case, tension, pad) in [
        ("tendon pulled", 1.5, [0.0, -0.05]),
        ("tendon slack", 0.0, [0.0, -0.2]),
    ] {
        let run = |m: &str| solve(&finger(m, tension, pad), None).unwrap();
        let (exact, scm, fem) = (run("exact"), run("scm"), run("fem"));
        for r in [&exact, &scm, &fem] {
            assert_eq!(r.status, "converged", "{case} {}", r.model);
            assert!(r.stable, "{case} {}", r.model);
        }
        for (i, pad_name) in ["middle pad", "distal pad"].iter().enumerate() {
            let (e, s, f) = (
                exact.probes[i].ellipse,
                scm.probes[i].ellipse,
                fem.probes[i].ellipse,
            );
            println!(
                "{case}, {pad_name}: max {:.4e} / {:.4e} / {:.4e}, min {:.4e} / {:.4e} / {:.4e}, angle {:.3} / {:.3} / {:.3} deg (exact / SCM-3 / FEM-16)",
                e.major, s.major, f.major, e.minor, s.minor, f.minor,
                e.angle.to_degrees(), s.angle.to_degrees(), f.angle.to_degrees()
            );
            if case == "tendon pulled" && i == 0 {
                pulled = Some((s.major, f.major, e.major));
            }
            d_major = d_major.max(100.0 * (s.major / f.major - 1.0).abs());
            d_minor = d_minor.max(100.0 * (s.minor / f.minor - 1.0).abs());
            d_angle = d_angle.max((s.angle - f.angle).abs().to_degrees());
            d_exact = d_exact.max(100.0 * (s.major / e.major - 1.0).abs());
            d_fem_exact = d_fem_exact.max(100.0 * (f.major / e.major - 1.0).abs());
        }
    }
    println!("SCM-3 vs FEM-16: max {d_major:.4} %, min {d_minor:.4} %, angle {d_angle:.4} deg; SCM-3 vs exact max {d_exact:.4} %");
    let (s, f, e) = pulled.unwrap();
    let test = "chain::finger_scm_fem_exact_agree_like_table_1";
    let d_pulled = 100.0 * (s / f - 1.0);
    CheckRow {
        id: "finger-max-compliance",
        check: "finger, tendon pulled: SCM-3 / FEM-16 / exact, middle pad max compliance",
        result: format!(
            "6.1741 / 6.1831 / 6.1742 (SCM-3 vs FEM-16 −0.14 %; both pads, tendon pulled and slack: max compliance within {} %, min within {} %)",
            fixed(d_major, 2, false),
            fixed(d_minor, 2, false)
        ),
        paper: "Table 1: SCM vs FEM within 0.1 %",
        test,
        figures: vec![
            Figure::pin("SCM-3", s, "6.1741"),
            Figure::pin("FEM-16", f, "6.1831"),
            Figure::pin("exact", e, "6.1742"),
            Figure::pin("SCM-3 / FEM-16 − 1, %", d_pulled, "−0.14"),
            Figure::new("max |SCM-3 / FEM-16 − 1|, max compliance, %", d_major, fixed(d_major, 2, false), None, Some(MAJOR)),
            Figure::new("max |SCM-3 / FEM-16 − 1|, min compliance, %", d_minor, fixed(d_minor, 2, false), None, Some(MINOR)),
        ],
        mentions: vec![],
    }
    .check();
    // The Checks section's prose: FEM-16 0.14 % off the exact chain, SCM-3 within 0.001 % of
    // it (max compliance, both pads, tendon pulled and slack).
    CheckRow::prose(
        "finger-vs-exact",
        test,
        vec![
            Figure::pin(
                "max |FEM-16 / exact − 1|, max compliance, %",
                d_fem_exact,
                "0.14",
            ),
            Figure::max(
                "max |SCM-3 / exact − 1|, max compliance, %",
                d_exact,
                "0.001",
            ),
        ],
    )
    .check();
    CheckRow {
        id: "finger-angle",
        check: "finger, SCM-3 vs FEM-16 major-axis angle",
        result: format!("within {}°", fixed(d_angle, 2, false)),
        paper: "0.1°",
        test,
        figures: vec![Figure::new(
            "max angle difference deg",
            d_angle,
            fixed(d_angle, 2, false),
            None,
            Some(ANGLE),
        )],
        mentions: vec![],
    }
    .write();
    assert!(
        d_major < MAJOR,
        "SCM-3 vs FEM-16 max compliance {d_major} %"
    );
    assert!(
        d_minor < MINOR,
        "SCM-3 vs FEM-16 min compliance {d_minor} %"
    );
    assert!(d_angle < ANGLE, "SCM-3 vs FEM-16 angle {d_angle} deg");
}

/// Maxwell–Betti: the displacement at pad A under a small force at pad B equals the
/// displacement at B under the same force at A (finite differences of full solves).
#[test]
fn reciprocity_between_pads() {
    for m in ["exact", "scm", "fem"] {
        let h = 1e-6;
        let push = |probe: usize| {
            let mut s = finger(m, 0.8, [0.0, -0.1]);
            let p = s.probes[probe].clone();
            s.loads.push(flexlab::scenario::Load {
                segment: p.segment,
                at: p.at,
                force: [0.0, h],
                moment: 0.0,
            });
            solve(&s, None).unwrap()
        };
        let base = solve(&finger(m, 0.8, [0.0, -0.1]), None).unwrap();
        let (a, b) = (push(0), push(1));
        let ab = (b.probes[0].position[1] - base.probes[0].position[1]) / h;
        let ba = (a.probes[1].position[1] - base.probes[1].position[1]) / h;
        assert!(
            (ab - ba).abs() < 1e-4 * ab.abs().max(1e-3),
            "{m}: {ab} vs {ba}"
        );
        // And the self term matches the reported compliance.
        let aa = (a.probes[0].position[1] - base.probes[0].position[1]) / h;
        assert!(
            (aa - base.probes[0].compliance[1][1]).abs() < 1e-4 * aa.abs(),
            "{m}: {aa} vs {}",
            base.probes[0].compliance[1][1]
        );
    }
}

/// Compliance at stable chain equilibria is symmetric positive (semi)definite.
#[test]
fn chain_compliance_is_symmetric_positive() {
    for m in MODELS {
        for t in [0.0, 0.5, 2.0] {
            let r = solve(&finger(m, t, [0.1, -0.2]), None).unwrap();
            assert!(r.stable, "{m} T={t}");
            for p in &r.probes {
                let c = p.compliance;
                assert!(
                    (c[0][1] - c[1][0]).abs() < 1e-8 * c[0][0].abs().max(c[1][1].abs()),
                    "{m}: {c:?}"
                );
                assert!(
                    p.ellipse.minor > -1e-10 * p.ellipse.major,
                    "{m}: {:?}",
                    p.ellipse
                );
            }
        }
    }
}

/// The tendon closes the finger: more tension, more flexion; its reported length is the
/// polyline length through the route.
#[test]
fn tendon_closes_the_finger() {
    let mut last = f64::INFINITY;
    for t in [0.0, 0.5, 1.0, 2.0] {
        let r = solve(&finger("exact", t, [0.0, 0.0]), None).unwrap();
        let tendon = r.tendon.as_ref().unwrap();
        assert_eq!(tendon.path.x.len(), 4);
        let len: f64 = (1..4)
            .map(|k| {
                (tendon.path.x[k] - tendon.path.x[k - 1])
                    .hypot(tendon.path.y[k] - tendon.path.y[k - 1])
            })
            .sum();
        assert!((len - tendon.length).abs() < 1e-12);
        assert!(
            tendon.length < last,
            "T={t}: length {} not below {last}",
            tendon.length
        );
        last = tendon.length;
        if t == 0.0 {
            assert!(r.tip.angle.abs() < 1e-12);
        } else {
            assert!(r.tip.angle > 0.0);
        }
    }
}

/// The many-element model converges to the exact chain as elements are added.
#[test]
fn fem_chain_converges_to_exact() {
    let exact = solve(&finger("exact", 1.0, [0.0, -0.1]), None).unwrap();
    let mut errs = Vec::new();
    for n in [8, 16, 32] {
        let mut s = finger("fem", 1.0, [0.0, -0.1]);
        s.options.as_mut().unwrap().elements = Some(n as f64);
        let r = solve(&s, None).unwrap();
        errs.push((r.tip.x - exact.tip.x).hypot(r.tip.y - exact.tip.y));
    }
    println!("FEM chain tip errors N = 8, 16, 32: {errs:?}");
    assert!(
        errs[0] / errs[1] > 3.5 && errs[1] / errs[2] > 3.5,
        "{errs:?}"
    );
}
