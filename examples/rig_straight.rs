//! The paper-002 rig near its straight configuration (nominal rods): statics cold and warm in
//! a neighbourhood of the nominal extensions, dynamics started at rest there (both schemes,
//! several Δt), and tracking runs that start at or pass through the straight end point.
//! Prints failures and native times: `cargo run --release --example rig_straight`.

use std::time::Instant;

use flexlab::rig::*;

fn main() {
    let rig = Rig::new(RigParams::default()).unwrap();
    let nom = rig.nominal_rods();
    let t = Instant::now();
    let base = rig.statics(nom, None);
    println!(
        "statics at nominal (cold): {:?} in {:?}",
        base.is_some(),
        t.elapsed()
    );
    let Some(base) = base else { return };
    println!(
        "  end {:?} tips θ {:.3e} {:.3e} forces {:?}",
        base.end, base.flexure_tips[0][2], base.flexure_tips[1][2], base.forces
    );

    // 1. Statics in the neighbourhood, cold and warm (from the nominal state).
    let (mut fails, mut worst) = (0, 0.0f64);
    let mut n = 0;
    for k in 0..2 {
        for d in [
            0.0, 1e-9, -1e-9, 1e-7, -1e-7, 1e-5, -1e-5, 1e-4, -1e-4, 1e-3, -1e-3,
        ] {
            let mut r = nom;
            r[k] += d;
            for warm in [false, true] {
                let t = Instant::now();
                let s = rig.statics(r, warm.then_some(base.unknowns.as_slice()));
                let el = t.elapsed().as_secs_f64();
                worst = worst.max(el);
                n += 1;
                if s.is_none() {
                    fails += 1;
                    println!("  statics FAIL rod {k} {d:+e} warm {warm}");
                }
            }
        }
    }
    println!(
        "statics: {fails}/{n} failures, slowest {:.2} ms",
        1e3 * worst
    );

    // 2. Dynamics at rest at nominal.
    for scheme in [Scheme::Bdf2, Scheme::Trapezoidal] {
        for dt in [1e-4, 1e-3, 0.01, 0.05, 0.1] {
            let mut sim = Simulator::new(&rig, base.clone(), 0.0, dt, scheme);
            let t = Instant::now();
            let (mut ok, mut drift) = (0, 0.0f64);
            for _ in 0..50 {
                match sim.step(nom) {
                    Some(s) => {
                        ok += 1;
                        drift = drift.max(
                            (s.state.end[0] - base.end[0]).hypot(s.state.end[1] - base.end[1]),
                        );
                    }
                    None => break,
                }
            }
            println!(
                "rest {scheme:?} dt {dt}: {ok}/50 steps, drift {drift:.2e} m, {:.2} ms/step",
                1e3 * t.elapsed().as_secs_f64() / ok.max(1) as f64
            );
        }
        // A rod step from rest, at nominal and (for comparison) at a bent pose.
        let bent = rig.statics([nom[0] + 0.01, nom[1] - 0.01], None).unwrap();
        for (at, d) in [
            ("nominal", 1e-6),
            ("nominal", 1e-4),
            ("nominal", 1e-3),
            ("bent", 1e-4),
            ("bent", 1e-3),
        ] {
            let s0 = if at == "bent" {
                bent.clone()
            } else {
                base.clone()
            };
            let r0 = s0.rods;
            let mut sim = Simulator::new(&rig, s0, 0.0, 0.01, scheme);
            let t = Instant::now();
            let mut ok = 0;
            for _ in 0..50 {
                if sim.step([r0[0] + d, r0[1] - d]).is_none() {
                    break;
                }
                ok += 1;
            }
            println!(
                "step {d:e} from rest at {at} {scheme:?}: {ok}/50 in {:.1} ms",
                1e3 * t.elapsed().as_secs_f64()
            );
        }
    }

    // Smooth rod motions from rest at nominal: rods = nom + A (1 − cos(πt/T))/2 over T, then
    // held, with A = (a, −a).
    for scheme in [Scheme::Bdf2, Scheme::Trapezoidal] {
        for (a, tr, dt) in [
            (1e-3, 0.5, 0.01),
            (1e-2, 0.5, 0.01),
            (1e-2, 0.2, 0.002),
            (-1e-2, 0.5, 0.01),
            (1e-3, 0.05, 0.01),
        ] {
            let mut sim = Simulator::new(&rig, base.clone(), 0.0, dt, scheme);
            let steps = (2.0 * tr / dt).round() as usize;
            let t = Instant::now();
            let mut ok = 0;
            for i in 1..=steps {
                let tt = (i as f64 * dt).min(tr);
                let w = 0.5 * (1.0 - (std::f64::consts::PI * tt / tr).cos());
                if sim.step([nom[0] + w * a, nom[1] - w * a]).is_none() {
                    break;
                }
                ok += 1;
            }
            println!(
                "ramp {a:e} over {tr} s dt {dt} {scheme:?}: {ok}/{steps} steps, {:.2} ms/step, end {:?}",
                1e3 * t.elapsed().as_secs_f64() / ok.max(1) as f64,
                sim.sample().state.end
            );
        }
    }

    // 3. Tracking through the straight end point. The straight arm is at full reach, so
    // paths that cross its end point (rather than touch it from inside) leave the workspace
    // and must fail; the circles tangent inside it and the hold are reachable.
    let e = base.end;
    let trajs = [
        (
            "circle from straight, outward (beyond reach: fails)",
            Trajectory::Circle {
                centre: [e[0], e[1] + 0.01],
                radius: 0.01,
                period: 2.0,
            },
        ),
        (
            "circle through straight at T/2, outside (beyond reach: fails)",
            Trajectory::Circle {
                centre: [e[0], e[1] - 0.01],
                radius: 0.01,
                period: 2.0,
            },
        ),
        (
            "line x = straight (beyond reach: fails)",
            Trajectory::Line {
                x: e[0],
                amplitude: 0.02,
                period: 2.0,
            },
        ),
        (
            "hold at straight",
            Trajectory::Circle {
                centre: e,
                radius: 0.0,
                period: 0.5,
            },
        ),
        (
            "circle tangent inside r 10 mm",
            Trajectory::Circle {
                centre: [e[0] - 0.01, e[1]],
                radius: 0.01,
                period: 2.0,
            },
        ),
        (
            "circle tangent inside r 25 mm",
            Trajectory::Circle {
                centre: [e[0] - 0.025, e[1]],
                radius: 0.025,
                period: 5.0,
            },
        ),
        ("paper circle", Trajectory::circle(CIRCLE_CENTRE)),
    ];
    for (name, traj) in trajs {
        for (ff, sim) in [
            (Feedforward::Flexure, Simulation::Static),
            (Feedforward::Flexure, Simulation::Dynamic),
            (Feedforward::FlexureDynamic, Simulation::Dynamic),
            (Feedforward::Hinge, Simulation::Dynamic),
        ] {
            let t = Instant::now();
            let opts = TrackOptions {
                trajectory: traj,
                dt: 0.01,
                scheme: Scheme::Bdf2,
                feedforward: ff,
                simulation: sim,
            };
            match Tracker::new(RigParams::default(), opts) {
                Ok(tr) => {
                    let r = tr.run();
                    println!(
                        "{name} {ff:?} {sim:?}: {} samples, max err {:.2e} {:.2e} m, {:.0} ms, {:?}",
                        r.t.len(),
                        r.max_error[0],
                        r.max_error[1],
                        1e3 * t.elapsed().as_secs_f64(),
                        r.message
                    );
                }
                Err(err) => println!("{name} {ff:?} {sim:?}: new failed: {err}"),
            }
        }
    }
}
