//! The double flexure–rigid-body system of paper 002: statics, dynamics and feedforward
//! tracking. The lighter tests also run under Node (wasm32).

mod common;

// `sci` is used by the native-only dynamic figures.
#[cfg_attr(target_arch = "wasm32", allow(unused_imports))]
use common::{sci, CheckRow, Figure};
use flexlab::rig::*;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn rig() -> Rig {
    Rig::new(RigParams::default()).unwrap()
}

/// Global equilibrium of the whole arm: the force flexure 1 carries equals the actuator-1
/// link force plus the weight of both bodies (actuator 2 is internal to the arm).
#[test]
fn statics_balance_the_whole_arm() {
    let r = rig();
    let nom = r.nominal_rods();
    for d in [[0.0, 0.0], [0.02, -0.01], [-0.02, 0.02]] {
        let s = r.statics([nom[0] + d[0], nom[1] + d[1]], None).unwrap();
        assert!(s.stable);
        let p = &r.params;
        let fs = p.flexure_ei / p.flexure_length.powi(2);
        let (ax, ay) = (s.unknowns[1] * fs, s.unknowns[2] * fs);
        // Link 1 is a two-force member: its force on the body is F_A (1, tan φ).
        let pts = r.linkage_points(&s);
        let (rr, pp) = (pts[0], pts[2]);
        let tan_phi = (pp[1] - rr[1]) / (pp[0] - rr[0]);
        let weight = (p.mass[0] + p.mass[1]) * p.gravity;
        assert!(
            (ax - s.forces[0]).abs() < 1e-8 * s.forces[0].abs(),
            "{ax} vs {}",
            s.forces[0]
        );
        assert!(
            (ay - (s.forces[0] * tan_phi - weight)).abs() < 1e-8 * weight,
            "{ay}"
        );
        assert!(((pp[0] - rr[0]).hypot(pp[1] - rr[1]) - p.link[0]).abs() < 1e-12);
    }
}

/// Fig. 11: the rods move the arm; more extension of either rod raises the end.
#[test]
fn rods_move_the_arm() {
    let r = rig();
    let nom = r.nominal_rods();
    let base = r.statics(nom, None).unwrap();
    assert!(base.flexure_tips[0][2].abs() < 0.01 && base.flexure_tips[1][2].abs() < 0.01);
    let up1 = r
        .statics([nom[0] + 0.01, nom[1]], Some(&base.unknowns))
        .unwrap();
    let up2 = r
        .statics([nom[0], nom[1] + 0.01], Some(&base.unknowns))
        .unwrap();
    assert!(up1.end[1] > base.end[1] + 0.05 && up2.end[1] > base.end[1] + 0.05);
    assert!(up1.flexure_tips[0][2] > 0.05 && up2.flexure_tips[1][2] > 0.05);
}

/// A static equilibrium stays at rest under the dynamics (both schemes).
#[test]
fn static_state_is_a_dynamic_rest_state() {
    let r = rig();
    let nom = r.nominal_rods();
    let s = r.statics([nom[0] + 0.01, nom[1] - 0.01], None).unwrap();
    for scheme in [Scheme::Bdf2, Scheme::Trapezoidal] {
        let mut sim = Simulator::new(&r, s.clone(), 0.0, 0.01, scheme);
        for _ in 0..20 {
            let x = sim.step(s.rods).unwrap();
            assert!(
                (x.state.end[0] - s.end[0]).abs() < 1e-10
                    && (x.state.end[1] - s.end[1]).abs() < 1e-10,
                "{scheme:?}"
            );
        }
    }
}

/// Undamped free oscillation (rods fixed, released from the equilibrium under 90 % gravity):
/// the trapezoidal rule keeps T + U + V constant; BDF2 (the paper's scheme) dissipates.
#[test]
fn energy_balance_of_the_undamped_dynamics() {
    let r = rig();
    let light = Rig::new(RigParams {
        gravity: 0.9 * 9.81,
        ..RigParams::default()
    })
    .unwrap();
    let nom = r.nominal_rods();
    // A bent arm (the straight, fully extended arm is a kinematic singularity).
    let start = light.statics([nom[0] + 0.01, nom[1] - 0.01], None).unwrap();
    let energy = |s: &Sample| r.kinetic(&s.velocity) + s.state.energy + r.gravity_energy(&s.state);
    let mut drifts = Vec::new();
    for scheme in [Scheme::Trapezoidal, Scheme::Bdf2] {
        let mut sim = Simulator::new(&r, start.clone(), 0.0, 0.002, scheme);
        let e0 = energy(&sim.sample());
        let (mut emin, mut emax, mut kmax) = (e0, e0, 0.0f64);
        for _ in 0..150 {
            let s = sim.step(start.rods).unwrap();
            let e = energy(&s);
            emin = emin.min(e);
            emax = emax.max(e);
            kmax = kmax.max(r.kinetic(&s.velocity));
        }
        let end = energy(&sim.sample());
        println!(
            "{scheme:?}: energy range {:.3e} J, final drift {:.3e} J, peak kinetic {kmax:.3e} J",
            emax - emin,
            end - e0
        );
        assert!(kmax > 1e-5, "the arm should swing");
        drifts.push(((emax - emin) / kmax, (end - e0) / kmax));
    }
    assert!(
        drifts[0].0 < 1e-2,
        "trapezoidal energy varies by {:.3e} of the peak kinetic energy",
        drifts[0].0
    );
    assert!(
        drifts[1].1 < -1e-2,
        "BDF2 should dissipate: {:.3e}",
        drifts[1].1
    );
}

/// The paper's scheme (BDF2) and the trapezoidal rule converge to the same motion: on a
/// driven test motion (the quasi-static flexure feedforward of a fast circle), their
/// difference falls at second order with Δt.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn bdf2_and_trapezoidal_agree_as_dt_shrinks() {
    let traj = Trajectory::Circle {
        centre: CIRCLE_CENTRE,
        radius: 0.01,
        period: 0.4,
    };
    let run = |dt: f64, scheme: Scheme| {
        let opts = TrackOptions {
            trajectory: traj,
            dt,
            scheme,
            feedforward: Feedforward::Flexure,
            simulation: Simulation::Dynamic,
        };
        let r = Tracker::new(RigParams::default(), opts).unwrap().run();
        assert!(r.message.is_none(), "{:?}", r.message);
        *r.end.last().unwrap()
    };
    let diff = |dt: f64| {
        let (a, b) = (run(dt, Scheme::Bdf2), run(dt, Scheme::Trapezoidal));
        (a[0] - b[0]).hypot(a[1] - b[1])
    };
    let (d1, d2) = (diff(0.002), diff(0.001));
    println!("BDF2 vs trapezoidal end-point difference after one 0.4 s circle: dt 2 ms {d1:.3e} m, 1 ms {d2:.3e} m");
    assert!(d1 / d2 > 3.0, "ratio {}", d1 / d2);
    // Sanity: a tenth of a millimetre on a 10 mm circle.
    assert!(d2 < 1e-4);
}

/// Hinge-model inverse kinematics reaches the target and the linkage closes.
#[test]
fn hinge_model_kinematics() {
    let r = rig();
    let h = HingeModel::new(&r);
    let target = [1.0, 0.05];
    let (rods, th) = h.rods(target, [0.0, 0.0]).unwrap();
    assert!(rods.iter().all(|v| v.is_finite()));
    let p = &r.params;
    let hl = 0.5 * p.flexure_length;
    let a = p.flexure_length + p.clamp[0] + p.body_length[0];
    let b = hl + p.clamp[1] + p.body_length[1];
    let x = hl + a * th[0].cos() + b * (th[0] + th[1]).cos();
    let y = a * th[0].sin() + b * (th[0] + th[1]).sin();
    assert!((x - target[0]).abs() < 1e-12 && (y - target[1]).abs() < 1e-12);
}

fn track(ff: Feedforward, sim: Simulation) -> Tracking {
    track_on(Trajectory::circle(CIRCLE_CENTRE), 0.05, ff, sim)
}

fn track_on(trajectory: Trajectory, dt: f64, ff: Feedforward, sim: Simulation) -> Tracking {
    let opts = TrackOptions {
        trajectory,
        dt,
        scheme: Scheme::Bdf2,
        feedforward: ff,
        simulation: sim,
    };
    Tracker::new(RigParams::default(), opts).unwrap().run()
}

/// Paper 002 Section 5 on circle (a) (dt = 50 ms): the flexure-model feedforward tracks to
/// solver tolerance (quasi-static), the idealised-hinge feedforward shows a systematic error
/// of millimetres (Fig. 12: asserted ≥ 1 mm), and in the dynamic simulation the quasi-static
/// feedforward leaves the inertia's micrometres (≥ 1 µm) while the dynamic one is back at
/// solver tolerance. Each error is a figure of the README's Checks table, asserted at its
/// digits (`Figure::pin`; the solver-tolerance ones below the figure rounded up, `FIG_*`).
#[test]
fn feedforward_tracking_flexure_vs_hinge() {
    let flex = track(Feedforward::Flexure, Simulation::Static);
    let hinge = track(Feedforward::Hinge, Simulation::Static);
    assert!(flex.message.is_none() && hinge.message.is_none());
    assert_eq!(flex.t.len(), 101);
    // The README's figures, rounded up at their last digit (m).
    const FIG_FLEX: f64 = 9.5e-12; // 9·10⁻¹² m quasi-static
    let fe = flex.max_error[0].max(flex.max_error[1]);
    let [hx, hy] = hinge.max_error;
    println!("circle, quasi-static: flexure FF max error {fe:.2e} m, hinge FF max error ({hx:.2e}, {hy:.2e}) m");
    CheckRow {
        id: "rig-circle-hinge",
        check: "paper 002 circle (a), hinge feedforward, quasi-static",
        result: "max error 8.9 mm (x), 18.9 mm (y)".into(),
        paper: "Fig. 12: mm-level systematic error",
        test: "rig::feedforward_tracking_flexure_vs_hinge",
        figures: vec![
            Figure::pin("hinge FF max error x, mm", 1e3 * hx, "8.9"),
            Figure::pin("hinge FF max error y, mm", 1e3 * hy, "18.9"),
        ],
        mentions: vec![],
    }
    .check();
    #[cfg(not(target_arch = "wasm32"))]
    {
        // The dynamic figures (native only: the dynamic runs are slow in wasm): 4.7 µm with
        // the quasi-static feedforward, 4·10⁻¹¹ m with the dynamic one.
        const FIG_DYNAMIC: f64 = 4.5e-11;
        let dynamic = track(Feedforward::FlexureDynamic, Simulation::Dynamic);
        let quasi = track(Feedforward::Flexure, Simulation::Dynamic);
        let (de, qe) = (
            dynamic.max_error[0].max(dynamic.max_error[1]),
            quasi.max_error[0].max(quasi.max_error[1]),
        );
        println!("circle, dynamic simulation: dynamic flexure FF {de:.2e} m, quasi-static flexure FF {qe:.2e} m");
        CheckRow {
            id: "rig-circle-flexure",
            check: "paper 002 circle (a), flexure feedforward",
            result: format!(
                "{} m quasi-static; 4.7 µm dynamic; {} m with dynamic feedforward",
                sci(fe, 1),
                sci(de, 1)
            ),
            paper: "Section 5",
            test: "rig::feedforward_tracking_flexure_vs_hinge",
            figures: vec![
                Figure::new(
                    "flexure FF, quasi-static, m",
                    fe,
                    sci(fe, 1),
                    None,
                    Some(FIG_FLEX),
                ),
                Figure::pin("flexure FF, dynamic, µm", 1e6 * qe, "4.7"),
                Figure::pin(
                    "dynamic flexure FF, dynamic, m, two digits",
                    de,
                    "3.8·10⁻¹¹",
                ),
                Figure::new(
                    "dynamic flexure FF, dynamic, m",
                    de,
                    sci(de, 1),
                    None,
                    Some(FIG_DYNAMIC),
                ),
            ],
            mentions: vec![],
        }
        .check();
        assert!(de < FIG_DYNAMIC, "dynamic flexure FF {de:e} m");
        assert!(
            qe > 1e3 * de,
            "the dynamic feedforward removes the inertia's error"
        );
    }
    assert!(fe < FIG_FLEX, "flexure FF {fe:e} m");
}

/// Paper 002 line (b), dynamic simulation at dt = 10 ms (the rig page's default): the hinge
/// feedforward's systematic error is millimetres (Figs 12–13: ≥ 1 mm), the flexure
/// feedforward's (without the inertia) micrometres (Figs 14–15: ≥ 1 µm); each at the
/// README's figure's digits.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn line_b_tracking_hinge_vs_flexure() {
    let hinge = track_on(
        Trajectory::line(),
        0.01,
        Feedforward::Hinge,
        Simulation::Dynamic,
    );
    let flex = track_on(
        Trajectory::line(),
        0.01,
        Feedforward::Flexure,
        Simulation::Dynamic,
    );
    assert!(hinge.message.is_none() && flex.message.is_none());
    // The README's figures at their digits (`Figure::pin`): 6.6 / 17.5 mm; 1.5 / 9.6 µm.
    let [hx, hy] = hinge.max_error;
    let [fx, fy] = flex.max_error;
    println!(
        "line (b), dynamic: hinge FF ({hx:.3e}, {hy:.3e}) m, flexure FF ({fx:.3e}, {fy:.3e}) m"
    );
    CheckRow {
        id: "rig-line",
        check: "paper 002 line (b), hinge / flexure feedforward, dynamic (dt = 10 ms)",
        result: "6.6 / 17.5 mm; 1.5 / 9.6 µm".into(),
        paper: "Figs 12–15",
        test: "rig::line_b_tracking_hinge_vs_flexure",
        figures: vec![
            Figure::pin("hinge FF max error x, mm", 1e3 * hx, "6.6"),
            Figure::pin("hinge FF max error y, mm", 1e3 * hy, "17.5"),
            Figure::pin("flexure FF max error x, µm", 1e6 * fx, "1.5"),
            Figure::pin("flexure FF max error y, µm", 1e6 * fy, "9.6"),
        ],
        mentions: vec![],
    }
    .check();
}
