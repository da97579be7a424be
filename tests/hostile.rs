//! Hostile input: arbitrary scenarios with extreme or non-finite numbers and odd structures
//! either solve or are rejected with an error naming a field — never a panic — and a reference
//! case still solves correctly afterwards (native; proptest). `make test` runs the short form;
//! `make fuzz` the long one (FLEXLAB_FUZZ_SCALE=100: 30 000 + 6 000 cases). Half the chains
//! and mechanisms are plausible (valid structure, numbers of order one), with floors on how
//! many of them solve.
#![cfg(not(target_arch = "wasm32"))]

use flexlab::scenario::{Load, ModelOptions, Point, Segment, TendonIn};
use flexlab::{solve, Scenario};
use proptest::prelude::*;

/// Proptest cases: `default`, or `default × FLEXLAB_FUZZ_SCALE` for the long run (`make fuzz`).
/// The top-level fields of each format, one of which an error's path must start with.
const CHAIN_FIELDS: &[&str] = &[
    "model", "options", "base", "segments", "loads", "probes", "tendon", "gravity",
];
const MECHANISM_FIELDS: &[&str] = &[
    "model", "options", "bodies", "flexures", "loads", "drives", "probes", "gravity",
];

/// Whether an error message `field: reason` names a path under one of `fields`.
fn names_a_field(msg: &str, fields: &[&str]) -> bool {
    let field = msg.split(':').next().unwrap_or("");
    fields.iter().any(|f| field.starts_with(f))
}

fn cases(default: u32) -> u32 {
    let scale: u32 = std::env::var("FLEXLAB_FUZZ_SCALE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    default.saturating_mul(scale.max(1))
}

fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -3.0f64..3.0,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(-1e300),
        1 => Just(1e-300),
        1 => Just(1e6),
        1 => Just(f64::MAX),
    ]
}

fn segment() -> impl Strategy<Value = Segment> {
    prop_oneof![
        (number(), number(), prop::option::of(number())).prop_map(|(length, ei, mass)| {
            Segment::Flexure {
                length,
                ei: Some(ei),
                section: None,
                material: None,
                mass_per_length: mass,
            }
        }),
        (number(), number()).prop_map(|(length, angle)| Segment::Rigid { length, angle }),
    ]
}

fn point() -> impl Strategy<Value = Point> {
    (-2i64..6, number(), number()).prop_map(|(segment, u, v)| Point {
        segment,
        at: [u, v],
    })
}

/// Arbitrary chains: hostile ones (odd numbers and structures) and plausible ones (in-range
/// indices, sizes and loads of order one, most of them valid), so that the property also
/// covers chains that solve.
fn scenario() -> impl Strategy<Value = Scenario> {
    prop_oneof![hostile_scenario(), plausible_scenario()]
}

/// 1–4 segments, flexures (perhaps with mass) and rigid links, a tip load, perhaps a tendon
/// to the last segment, a probe, perhaps gravity.
fn plausible_scenario() -> impl Strategy<Value = Scenario> {
    let segment = prop_oneof![
        3 => (0.5f64..1.5, 0.5f64..2.0, any::<bool>()).prop_map(|(length, ei, mass)| Segment::Flexure {
            length,
            ei: Some(ei),
            section: None,
            material: None,
            mass_per_length: mass.then_some(0.2),
        }),
        1 => (0.2f64..1.0, -0.5f64..0.5).prop_map(|(length, angle)| Segment::Rigid { length, angle }),
    ];
    (
        prop_oneof![
            Just("exact"),
            Just("scm"),
            Just("cc"),
            Just("prb"),
            Just("fem"),
            Just("prb3r")
        ],
        prop::collection::vec(segment, 1..5),
        (-2.0f64..2.0, -2.0f64..2.0, -1.0f64..1.0),
        prop::option::of(0.0f64..2.0),
        any::<bool>(),
    )
        .prop_map(|(model, segments, (fx, fy, m), tension, gravity)| {
            let last = segments.len() as i64 - 1;
            Scenario {
                model: Some(model.to_string()),
                options: None,
                base: None,
                loads: vec![Load {
                    segment: last,
                    at: [0.0, 0.0],
                    force: [fx, fy],
                    moment: m,
                }],
                probes: vec![Point {
                    segment: last,
                    at: [0.0, 0.0],
                }],
                tendon: tension.map(|tension| TendonIn {
                    tension,
                    route: vec![
                        Point {
                            segment: -1,
                            at: [0.0, 0.1],
                        },
                        Point {
                            segment: last,
                            at: [0.0, 0.1],
                        },
                    ],
                }),
                gravity: gravity.then_some([0.0, -0.5]),
                segments,
            }
        })
}

fn hostile_scenario() -> impl Strategy<Value = Scenario> {
    (
        prop_oneof![
            Just("exact"),
            Just("scm"),
            Just("cc"),
            Just("prb"),
            Just("fem"),
            Just("prb3r"),
            Just("nope")
        ],
        prop::collection::vec(segment(), 0..5),
        prop::collection::vec((point(), number(), number(), number()), 0..3),
        prop::option::of((number(), prop::collection::vec(point(), 0..4))),
        prop::collection::vec(point(), 0..3),
        prop::option::of(number()),
        prop::option::of((number(), number())),
    )
        .prop_map(
            |(model, segments, loads, tendon, probes, modes, gravity)| Scenario {
                model: Some(model.to_string()),
                options: modes.map(|m| ModelOptions {
                    modes: Some(m),
                    elements: Some(m),
                }),
                base: None,
                segments,
                loads: loads
                    .into_iter()
                    .map(|(p, fx, fy, m)| Load {
                        segment: p.segment,
                        at: p.at,
                        force: [fx, fy],
                        moment: m,
                    })
                    .collect(),
                probes,
                tendon: tendon.map(|(tension, route)| TendonIn { tension, route }),
                gravity: gravity.map(|(gx, gy)| [gx, gy]),
            },
        )
}

/// Arbitrary chains solve (converged or not, a finite tip when converged) or are rejected
/// naming a field; a converged one's modes are finite, positive and ascending, none with a
/// reason, or an error naming a segment's mass (exact model). Floors on how many converge
/// and reach the modes branch keep the property from passing on rejections alone (a seeded
/// generator: of the 300 cases 129 converge, 84 have modes; floors 30 %, 20 %).
#[test]
fn never_panics_and_errors_name_a_field() {
    use proptest::test_runner::{RngAlgorithm, TestRng, TestRunner};
    use std::cell::Cell;
    let n = cases(300);
    let mut runner = TestRunner::new_with_rng(
        ProptestConfig::with_cases(n),
        TestRng::deterministic_rng(RngAlgorithm::ChaCha),
    );
    let (converged, with_modes) = (Cell::new(0u32), Cell::new(0u32));
    runner
        .run(&scenario(), |s| {
            match solve(&s, None) {
                Ok(r) => {
                    prop_assert!(r.status == "converged" || r.status == "not_converged");
                    prop_assert_eq!(r.segments.len(), s.segments.len());
                    if r.status == "converged" {
                        converged.set(converged.get() + 1);
                        prop_assert!(
                            r.tip.x.is_finite() && r.tip.y.is_finite() && r.tip.angle.is_finite(),
                            "converged with {:?}",
                            r.tip
                        );
                        let v = s.validate().unwrap();
                        match v.modes(&Default::default(), Some(&r.state.q)) {
                            Ok(m) => {
                                prop_assert!(
                                    m.frequencies.iter().all(|f| f.is_finite() && *f > 0.0),
                                    "{:?}",
                                    m.frequencies
                                );
                                prop_assert!(m.frequencies.windows(2).all(|w| w[0] <= w[1]));
                                prop_assert!(!m.frequencies.is_empty() || m.message.is_some());
                                if !m.frequencies.is_empty() {
                                    with_modes.set(with_modes.get() + 1);
                                }
                            }
                            Err(e) => prop_assert!(e.to_string().starts_with("segments["), "{}", e),
                        }
                    }
                }
                Err(e) => {
                    let msg = e.to_string();
                    prop_assert!(
                        names_a_field(&msg, CHAIN_FIELDS),
                        "message does not name a field: {}",
                        msg
                    );
                }
            }
            Ok(())
        })
        .unwrap();
    let (converged, with_modes) = (converged.get(), with_modes.get());
    println!("chains: {n} cases, {converged} converged, {with_modes} with modes");
    let [c, m] = CHAIN_FLOORS;
    assert!(
        converged * FLOOR_DEN >= n * c,
        "only {converged} of {n} converged"
    );
    assert!(
        with_modes * FLOOR_DEN >= n * m,
        "only {with_modes} of {n} have modes"
    );
}

/// Dimensions whose non-dimensional groups overflow are rejected by name (found by the Node
/// fuzz: a flexure of length f64::MAX gave NaN tips marked "converged").
#[test]
fn overflowing_dimensions_are_rejected() {
    for (seg, field) in [
        (
            r#"{ "flexure": { "length": 1.7976931348623157e308, "ei": 2.8 } }"#,
            "segments[1].flexure.length",
        ),
        (
            r#"{ "flexure": { "length": 1, "ei": 1e-200 } }"#,
            "segments[1].flexure.ei",
        ),
        (
            r#"{ "rigid": { "length": 1e300 } }"#,
            "segments[1].rigid.length",
        ),
    ] {
        let s: Scenario = serde_json::from_str(&format!(
            r#"{{ "model": "scm", "options": {{ "modes": 1 }}, "segments": [ {{ "flexure": {{ "length": 1.46, "ei": 1.93 }} }}, {seg} ] }}"#
        ))
        .unwrap();
        let e = solve(&s, None).expect_err(field).to_string();
        assert!(e.starts_with(field) && e.contains("units"), "{e}");
    }
}

/// The reference case solves right, and bit-identically, before and after a run of hostile
/// calls in this test (the proptests run in parallel with it too).
#[test]
fn still_right_after_hostile_calls() {
    let good: Scenario = serde_json::from_str(
        r#"{ "segments": [ { "flexure": { "length": 1, "ei": 1 } } ], "loads": [ { "segment": 0, "force": [0, 0.001] } ] }"#,
    )
    .unwrap();
    let before = solve(&good, None).unwrap();
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, -1e300] {
        for model in flexlab::models::registry::NAMES {
            let s: Scenario = serde_json::from_str(&format!(
                r#"{{ "model": "{model}", "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 0.5 }} }} ],
                     "loads": [ {{ "segment": 1, "force": [0, 1], "moment": 0 }} ] }}"#
            ))
            .unwrap();
            let mut s = s;
            s.loads[0].force = [v, -v];
            s.loads[0].moment = v;
            let _ = solve(&s, None); // a result or an error; neither may panic
        }
    }
    let r = solve(&good, None).unwrap();
    assert_eq!(
        (r.tip.x.to_bits(), r.tip.y.to_bits(), r.tip.angle.to_bits()),
        (
            before.tip.x.to_bits(),
            before.tip.y.to_bits(),
            before.tip.angle.to_bits()
        ),
        "reference case changed after the hostile calls"
    );
    // The cantilever's perturbation series: y/L = α/3 − 4α³/105 + O(α⁵) (the linear beam plus
    // the first nonlinear term, from θ'' = −α cos θ expanded about θ = 0), here α = 10⁻³;
    // asserted at the README's accuracy of the exact model (3·10⁻¹¹ relative).
    let a: f64 = 0.001;
    let series = a / 3.0 - 4.0 * a.powi(3) / 105.0;
    assert!(
        (r.tip.y / series - 1.0).abs() < 3e-11,
        "tip y {} vs series {series}",
        r.tip.y
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(60)))]

    /// Valid but extreme single-flexure and finger loads always return a result (converged or
    /// not), in every model.
    #[test]
    fn extreme_valid_loads_return(fx in -1e4f64..1e4, fy in -1e4f64..1e4, m in -50.0f64..50.0, model in 0usize..flexlab::models::registry::NAMES.len()) {
        let model = flexlab::models::registry::NAMES[model];
        let s: Scenario = serde_json::from_str(&format!(
            r#"{{ "model": "{model}", "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }} ],
                 "loads": [ {{ "segment": 0, "force": [{fx}, {fy}], "moment": {m} }} ],
                 "probes": [ {{ "segment": 0 }} ] }}"#
        )).unwrap();
        let r = solve(&s, None).unwrap();
        if r.status == "converged" {
            prop_assert!(r.tip.x.is_finite() && r.tip.y.is_finite());
            prop_assert!(r.tip.x.hypot(r.tip.y) <= 1.0 + 1e-9, "inextensible: {:?}", r.tip);
        } else {
            prop_assert!(r.message.is_some());
        }
    }
}

/// Arbitrary mechanisms: hostile ones (odd numbers and structures) and plausible ones (the
/// same shapes with in-range indices and numbers, most of them valid), so that the property
/// also covers mechanisms that solve.
fn mechanism() -> impl Strategy<Value = flexlab::scenario::MechanismScenario> {
    prop_oneof![hostile_mechanism(), plausible_mechanism()]
}

/// 1–2 bodies, each held by 1–2 flexures from the ground or the previous body, a load on a
/// body or a flexure, perhaps a drive; sizes and loads of order one.
fn plausible_mechanism() -> impl Strategy<Value = flexlab::scenario::MechanismScenario> {
    use flexlab::scenario::mechanism::{
        BaseIn, BodyIn, BodyPoint, DriveIn, FlexureIn, MechanismLoad, MechanismScenario, TipIn,
    };
    use flexlab::scenario::PoseIn;
    (1usize..3).prop_flat_map(|nb| {
        let flexure = (
            0..nb as i64,
            0.5f64..1.5,
            0.5f64..2.0,
            0.0f64..0.5,
            -0.3f64..0.3,
            any::<bool>(),
        );
        (
            prop_oneof![
                Just("exact"),
                Just("scm"),
                Just("prb"),
                Just("fem"),
                Just("prb3r")
            ],
            prop::collection::vec((0.5f64..2.0, -0.5f64..0.5, 0.1f64..2.0), nb),
            prop::collection::vec(flexure, nb..2 * nb + 1),
            (any::<bool>(), 0..nb as i64, -1.0f64..1.0, -1.0f64..1.0),
            prop::option::of((0..nb as i64, -0.2f64..0.2)),
            any::<bool>(),
        )
            .prop_map(
                move |(model, bodies, flexures, (on_body, lb, fx, fy), drive, mass)| {
                    let bodies: Vec<BodyIn> = bodies
                        .iter()
                        .enumerate()
                        .map(|(i, &(x, y, m))| BodyIn {
                            pose: PoseIn {
                                x: x + i as f64,
                                y,
                                angle: 0.0,
                            },
                            mass: Some(m),
                            inertia: Some(0.1 * m),
                            com: None,
                        })
                        .collect();
                    let flexures: Vec<FlexureIn> = flexures
                        .iter()
                        .enumerate()
                        .map(|(i, &(tip, length, ei, at, angle, ground))| {
                            // Every body is held: the first flexures go to each body in turn.
                            let tip = if i < nb { i as i64 } else { tip };
                            FlexureIn {
                                length,
                                ei: Some(ei),
                                section: None,
                                material: None,
                                mass_per_length: mass.then_some(0.1),
                                base: BaseIn {
                                    body: if ground || tip == 0 { -1 } else { tip - 1 },
                                    at: [0.0, at],
                                    angle,
                                },
                                tip: Some(TipIn { body: tip }),
                            }
                        })
                        .collect();
                    let load = MechanismLoad {
                        body: on_body.then_some(lb),
                        flexure: (!on_body).then_some(0),
                        at: [0.0, 0.0],
                        force: [fx, fy],
                        moment: 0.0,
                    };
                    let drives = drive
                        .map(|(body, dy)| DriveIn {
                            body,
                            at: [0.0, 0.0],
                            x: None,
                            y: Some(bodies[body as usize].pose.y + dy),
                            angle: None,
                        })
                        .into_iter()
                        .collect();
                    MechanismScenario {
                        model: Some(model.to_string()),
                        options: None,
                        bodies,
                        flexures,
                        loads: vec![load],
                        drives,
                        probes: vec![BodyPoint {
                            body: 0,
                            at: [0.0, 0.0],
                        }],
                        gravity: Some([0.0, -1.0]),
                    }
                },
            )
    })
}

fn hostile_mechanism() -> impl Strategy<Value = flexlab::scenario::MechanismScenario> {
    use flexlab::scenario::mechanism::{
        BaseIn, BodyIn, BodyPoint, DriveIn, FlexureIn, MechanismLoad, MechanismScenario, TipIn,
    };
    use flexlab::scenario::PoseIn;
    let body = (number(), number(), number(), number()).prop_map(|(x, y, angle, mass)| BodyIn {
        pose: PoseIn { x, y, angle },
        mass: Some(mass),
        inertia: None,
        com: None,
    });
    let flexure = (
        number(),
        number(),
        -2i64..3,
        number(),
        number(),
        prop::option::of(-2i64..3),
    )
        .prop_map(|(length, ei, b, u, angle, tip)| FlexureIn {
            length,
            ei: Some(ei),
            section: None,
            material: None,
            mass_per_length: (u > 0.0).then_some(u.abs()),
            base: BaseIn {
                body: b,
                at: [u, 0.0],
                angle,
            },
            tip: tip.map(|body| TipIn { body }),
        });
    let load = (
        prop::option::of(-1i64..3),
        prop::option::of(-1i64..3),
        number(),
        number(),
    )
        .prop_map(|(body, flexure, fx, fy)| MechanismLoad {
            body,
            flexure,
            at: [0.0, 0.0],
            force: [fx, fy],
            moment: 0.0,
        });
    let drive = (
        -1i64..3,
        prop::option::of(number()),
        prop::option::of(number()),
    )
        .prop_map(|(body, x, y)| DriveIn {
            body,
            at: [0.0, 0.0],
            x,
            y,
            angle: None,
        });
    (
        prop_oneof![
            Just("exact"),
            Just("scm"),
            Just("prb"),
            Just("fem"),
            Just("prb3r")
        ],
        prop::collection::vec(body, 0..3),
        prop::collection::vec(flexure, 0..4),
        prop::collection::vec(load, 0..3),
        prop::collection::vec(drive, 0..2),
    )
        .prop_map(
            |(model, bodies, flexures, loads, drives)| MechanismScenario {
                model: Some(model.to_string()),
                options: None,
                bodies,
                flexures,
                loads,
                drives,
                probes: vec![BodyPoint {
                    body: 0,
                    at: [0.0, 0.0],
                }],
                gravity: Some([0.0, -1.0]),
            },
        )
}

/// Mechanisms: arbitrary bodies, flexures, loads and drives either solve (converged or not,
/// with finite poses when converged) or are rejected naming a field, never a panic; a
/// solved one's modes are finite, positive and ascending (or none, said why). A floor on how
/// many solve, converge and have modes keeps the property from passing on rejections alone
/// (a seeded generator, so the counts are reproducible: of the 150 cases 35 solve, 31
/// converge, 24 have modes; floors 15 %, 12 %, 10 %).
#[test]
fn mechanisms_never_panic() {
    use proptest::test_runner::{RngAlgorithm, TestRng, TestRunner};
    use std::cell::Cell;
    let n = cases(150);
    let mut runner = TestRunner::new_with_rng(
        ProptestConfig::with_cases(n),
        TestRng::deterministic_rng(RngAlgorithm::ChaCha),
    );
    let (solved, converged, with_modes) = (Cell::new(0u32), Cell::new(0u32), Cell::new(0u32));
    runner
        .run(&mechanism(), |s| {
            match flexlab::scenario::solve_mechanism(&s, None) {
                Ok(r) => {
                    solved.set(solved.get() + 1);
                    prop_assert!(r.status == "converged" || r.status == "not_converged");
                    prop_assert_eq!(r.bodies.len(), s.bodies.len());
                    if r.status == "converged" {
                        converged.set(converged.get() + 1);
                        prop_assert!(r
                            .bodies
                            .iter()
                            .all(|b| b.pose.x.is_finite() && b.pose.y.is_finite()));
                    }
                    let v = s.validate().expect("it solved");
                    let m = match v.modes(
                        &flexlab::scenario::modes::ModesOptions::default(),
                        Some(&r.state.q),
                    ) {
                        Ok(m) => m,
                        // e.g. a flexure mass on the exact model (massless by definition)
                        Err(e) => {
                            prop_assert!(
                                e.to_string().starts_with("flexures["),
                                "modes error names no flexure: {}",
                                e
                            );
                            return Ok(());
                        }
                    };
                    prop_assert!(m.frequencies.iter().all(|f| f.is_finite() && *f > 0.0));
                    prop_assert!(m.frequencies.windows(2).all(|w| w[0] <= w[1]));
                    prop_assert!(!m.frequencies.is_empty() || m.message.is_some());
                    if !m.frequencies.is_empty() {
                        with_modes.set(with_modes.get() + 1);
                    }
                }
                Err(e) => {
                    let msg = e.to_string();
                    prop_assert!(
                        names_a_field(&msg, MECHANISM_FIELDS),
                        "message does not name a field: {}",
                        msg
                    );
                }
            }
            Ok(())
        })
        .unwrap();
    let (solved, converged, with_modes) = (solved.get(), converged.get(), with_modes.get());
    println!(
        "mechanisms: {n} cases, {solved} solved, {converged} converged, {with_modes} with modes"
    );
    assert!(
        solved * FLOOR_DEN >= n * SOLVED_NUM,
        "only {solved} of {n} solved"
    );
    assert!(
        converged * FLOOR_DEN >= n * CONVERGED_NUM,
        "only {converged} of {n} converged"
    );
    assert!(
        with_modes * FLOOR_DEN >= n * MODES_NUM,
        "only {with_modes} of {n} have modes"
    );
}

// Floors for `mechanisms_never_panic`, as fractions of the cases (numerator / FLOOR_DEN).
const FLOOR_DEN: u32 = 100;
const SOLVED_NUM: u32 = 15;
const CONVERGED_NUM: u32 = 12;
const MODES_NUM: u32 = 10;
// Floors for `never_panics_and_errors_name_a_field` (converged, with modes), numerator / FLOOR_DEN.
const CHAIN_FLOORS: [u32; 2] = [30, 20];
