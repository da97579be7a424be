//! The double flexure–rigid-body system of paper 002: statics, dynamics and feedforward
//! tracking. The lighter tests also run under Node (wasm32).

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
    let opts = TrackOptions {
        trajectory: Trajectory::circle(CIRCLE_CENTRE),
        dt: 0.05,
        scheme: Scheme::Bdf2,
        feedforward: ff,
        simulation: sim,
    };
    Tracker::new(RigParams::default(), opts).unwrap().run()
}

/// Section 5: flexure-model feedforward tracks to solver tolerance (quasi-static), and
/// dynamically when it includes the inertia; the idealised-hinge feedforward shows a
/// systematic error of millimetres.
#[test]
fn feedforward_tracking_flexure_vs_hinge() {
    let flex = track(Feedforward::Flexure, Simulation::Static);
    let hinge = track(Feedforward::Hinge, Simulation::Static);
    assert!(flex.message.is_none() && hinge.message.is_none());
    assert_eq!(flex.t.len(), 101);
    println!("circle, quasi-static: flexure FF max error {:.2e} m, hinge FF max error ({:.2e}, {:.2e}) m", flex.max_error[0].max(flex.max_error[1]), hinge.max_error[0], hinge.max_error[1]);
    assert!(flex.max_error[0] < 1e-9 && flex.max_error[1] < 1e-9);
    assert!(hinge.max_error[0] > 2e-3 && hinge.max_error[1] > 5e-3);
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn dynamic_feedforward_tracking() {
    let dynamic = track(Feedforward::FlexureDynamic, Simulation::Dynamic);
    let quasi = track(Feedforward::Flexure, Simulation::Dynamic);
    println!(
        "circle, dynamic simulation: dynamic flexure FF {:.2e} m, quasi-static flexure FF {:.2e} m",
        dynamic.max_error[1], quasi.max_error[1]
    );
    assert!(dynamic.max_error[0] < 1e-9 && dynamic.max_error[1] < 1e-9);
    assert!(quasi.max_error[1] < 1e-4 && quasi.max_error[1] > dynamic.max_error[1]);
}
