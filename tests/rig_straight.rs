//! The paper-002 rig near its straight configuration (the nominal rod extensions, where the
//! arm is at full reach and the end point's reach is stationary): statics through nominal,
//! dynamics started at rest there, and tracking runs that start from or pass through it.

use flexlab::rig::*;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn rig() -> Rig {
    Rig::new(RigParams::default()).unwrap()
}

/// Statics on a sweep of either rod through nominal (±1e-9 … ±1e-3 m): every call converges
/// cold and warm (from the neighbour on the nominal side) to the same stable equilibrium, and
/// the end rises strictly with either rod's extension (no branch jump at the straight arm).
#[test]
fn statics_through_nominal_are_continuous() {
    let r = rig();
    let nom = r.nominal_rods();
    let base = r.statics(nom, None).unwrap();
    let steps = [1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 3e-4, 1e-3];
    for k in 0..2 {
        for sign in [1.0, -1.0] {
            let mut prev = base.clone();
            for d in steps {
                let mut rods = nom;
                rods[k] += sign * d;
                let warm = r.statics(rods, Some(&prev.unknowns)).unwrap();
                let cold = r.statics(rods, None).unwrap();
                assert!(warm.stable && cold.stable, "rod {k} {d:+e}");
                let gap = (warm.end[0] - cold.end[0]).hypot(warm.end[1] - cold.end[1]);
                assert!(
                    gap < 1e-10,
                    "rod {k} {:+e}: cold and warm differ by {gap:e} m",
                    sign * d
                );
                let df = (warm.forces[k] - cold.forces[k]).abs();
                assert!(df < 1e-6, "rod {k}: forces differ by {df:e} N");
                // More extension raises the end (Fig. 11), strictly at every scale.
                let rise = sign * (warm.end[1] - prev.end[1]);
                assert!(
                    rise > 0.0,
                    "rod {k} {:+e}: end moved {rise:e} m the wrong way",
                    sign * d
                );
                prev = warm;
            }
        }
    }
}

/// Started at rest at the nominal statics, the dynamics stays there (gravity balanced) for
/// both schemes and Δt from 0.1 ms to 0.1 s.
#[test]
fn rest_at_nominal_stays_at_rest() {
    let r = rig();
    let nom = r.nominal_rods();
    let s = r.statics(nom, None).unwrap();
    for scheme in [Scheme::Bdf2, Scheme::Trapezoidal] {
        for dt in [1e-4, 1e-3, 1e-2, 0.1] {
            let mut sim = Simulator::new(&r, s.clone(), 0.0, dt, scheme);
            for i in 0..10 {
                let x = sim
                    .step(nom)
                    .unwrap_or_else(|| panic!("{scheme:?} dt {dt} step {i}"));
                let moved = (x.state.end[0] - s.end[0]).hypot(x.state.end[1] - s.end[1]);
                assert!(moved < 1e-10, "{scheme:?} dt {dt}: moved {moved:e} m");
            }
        }
    }
}

/// Rods driven smoothly from rest at nominal, l₀ = nominal ± A(1 − cos πt/T)/2 over
/// T = 0.5 s then held (A = 1 cm, Δt = 10 ms): every step converges (before the inertia
/// continuation the first step, a 10 µm rod change, failed for both schemes) and the arm ends
/// near the statics at the final rods (a slow ramp against 13–14 Hz modes), the end having
/// moved by centimetres.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn smooth_drive_from_rest_at_nominal() {
    let r = rig();
    let nom = r.nominal_rods();
    let s = r.statics(nom, None).unwrap();
    let (a, tr, dt) = (0.01, 0.5, 0.01);
    for sign in [1.0, -1.0] {
        let last = [nom[0] + sign * a, nom[1] - sign * a];
        let end = r.statics(last, Some(&s.unknowns)).unwrap().end;
        for scheme in [Scheme::Bdf2, Scheme::Trapezoidal] {
            let mut sim = Simulator::new(&r, s.clone(), 0.0, dt, scheme);
            for i in 1..=100 {
                let t = (i as f64 * dt).min(tr);
                let w = 0.5 * (1.0 - (std::f64::consts::PI * t / tr).cos());
                let rods = [nom[0] + sign * w * a, nom[1] - sign * w * a];
                sim.step(rods)
                    .unwrap_or_else(|| panic!("{scheme:?} A {}: step {i} failed", sign * a));
            }
            let e = sim.sample().state.end;
            let off = (e[0] - end[0]).hypot(e[1] - end[1]);
            println!(
                "{scheme:?} A = {:+} m: 0.5 s after the ramp, {off:.2e} m from the statics",
                sign * a
            );
            assert!(off < 1e-4, "{scheme:?}: {off:e} m from the statics");
            assert!(
                sign * (e[1] - s.end[1]) > 0.05,
                "{scheme:?}: the end should rise/fall"
            );
        }
    }
}

/// A rod step from rest at nominal (0.1 mm on each rod in one 10 ms BDF2 step): the step
/// converges (it failed before) to a state that solves the step problem: the arm moves the
/// way the rods push it, by less than the static response (the bodies' inertia).
#[test]
fn rod_step_from_rest_at_nominal() {
    let r = rig();
    let nom = r.nominal_rods();
    let s = r.statics(nom, None).unwrap();
    let rods = [nom[0] + 1e-4, nom[1] - 1e-4];
    let stat = r.statics(rods, Some(&s.unknowns)).unwrap();
    let mut sim = Simulator::new(&r, s.clone(), 0.0, 0.01, Scheme::Bdf2);
    let x = sim.step(rods).expect("the step from rest");
    let (dy, dy_static) = (x.state.end[1] - s.end[1], stat.end[1] - s.end[1]);
    assert!(
        dy > 0.0 && dy < dy_static,
        "moved {dy:e} m, static {dy_static:e} m"
    );
    for _ in 0..20 {
        sim.step(rods).expect("the steps after");
    }
}

/// The straight end point of the rest pose (full reach) and a circle through it from inside
/// (internally tangent there at t = T/4): the tracker's start from rest converges (before, its
/// inverse walk from the straight arm failed: "cannot be reached"), the quasi-static flexure
/// feedforward tracks to solver tolerance through the straight configuration, and the dynamic
/// runs with the quasi-static and hinge feedforwards complete.
#[test]
fn tracking_through_the_straight_configuration() {
    let r = rig();
    let e = r.statics(r.nominal_rods(), None).unwrap().end;
    let radius = 0.01;
    let traj = Trajectory::Circle {
        centre: [e[0] - radius, e[1]],
        radius,
        period: 2.0,
    };
    let at = traj.at(0.5);
    assert!((at[0] - e[0]).hypot(at[1] - e[1]) < 1e-12);
    let run = |ff, sim| {
        let opts = TrackOptions {
            trajectory: traj,
            dt: 0.01,
            scheme: Scheme::Bdf2,
            feedforward: ff,
            simulation: sim,
        };
        Tracker::new(RigParams::default(), opts)
            .unwrap_or_else(|err| panic!("{ff:?} {sim:?}: {err}"))
            .run()
    };
    let q = run(Feedforward::Flexure, Simulation::Static);
    assert!(q.message.is_none(), "{:?}", q.message);
    assert_eq!(q.t.len(), 201);
    let qe = q.max_error[0].max(q.max_error[1]);
    assert!(
        qe < 1e-10,
        "quasi-static flexure FF through the straight arm: {qe:e} m"
    );
    #[cfg(not(target_arch = "wasm32"))]
    for (ff, sim) in [
        (Feedforward::Flexure, Simulation::Dynamic),
        (Feedforward::Hinge, Simulation::Dynamic),
    ] {
        let d = run(ff, sim);
        assert!(d.message.is_none(), "{ff:?} {sim:?}: {:?}", d.message);
        println!(
            "{ff:?} {sim:?}: max error {:.2e} {:.2e} m",
            d.max_error[0], d.max_error[1]
        );
    }
}

/// Holding the end at the straight rest point (a circle of radius 0): every feedforward's
/// start and every step converges, the flexure feedforwards with no error.
#[test]
fn holding_the_straight_end_point() {
    let r = rig();
    let e = r.statics(r.nominal_rods(), None).unwrap().end;
    let traj = Trajectory::Circle {
        centre: e,
        radius: 0.0,
        period: 0.2,
    };
    for (ff, sim) in [
        (Feedforward::Flexure, Simulation::Static),
        (Feedforward::Flexure, Simulation::Dynamic),
        (Feedforward::FlexureDynamic, Simulation::Dynamic),
    ] {
        let opts = TrackOptions {
            trajectory: traj,
            dt: 0.01,
            scheme: Scheme::Bdf2,
            feedforward: ff,
            simulation: sim,
        };
        let t = Tracker::new(RigParams::default(), opts).unwrap().run();
        assert!(t.message.is_none(), "{ff:?} {sim:?}: {:?}", t.message);
        let err = t.max_error[0].max(t.max_error[1]);
        assert!(err < 1e-10, "{ff:?} {sim:?}: {err:e} m");
    }
}
