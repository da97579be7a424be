//! The rig's natural frequencies with the rods locked (paper 002, Section 6 reports a
//! 13–14 Hz mode measured on the rig), against the linearisation's own consistency and a
//! free-vibration simulation of the nonlinear dynamics.

mod common;
use common::{CheckRow, Figure};
use flexlab::rig::{rig_modes, rig_modes_with, Rig, RigParams};

#[test]
fn rig_frequencies_at_the_nominal_pose() {
    let rig = Rig::new(RigParams::default()).unwrap();
    let s = rig.statics(rig.nominal_rods(), None).unwrap();
    let f = rig_modes(&rig, &s).unwrap();
    println!("rig, nominal rods, locked: frequencies {f:.4?} Hz (paper 002 §6: 13–14 Hz measured)");
    let f2 = rig_modes_with(&rig, &s, 0.003).unwrap();
    let f3 = rig_modes_with(&rig, &s, 0.03).unwrap();
    println!("  with Δt = 0.003: {f2:.6?}; 0.03: {f3:.6?}");
    // the linearisation does not depend on the step that sets α (two lowest to 1e-6)
    assert!(f.len() >= 2);
    let change = f
        .iter()
        .zip(&f2)
        .take(2)
        .chain(f.iter().zip(&f3).take(2))
        .map(|(a, b)| (a - b).abs() / a)
        .fold(0.0, f64::max);
    println!("  largest relative change of the two lowest with the step: {change:.1e}");
    // The README's figures (README "JS API", rigModes), at their digits; the value that
    // tests/node/modes.test.mjs compares the wasm build with (14.5235 Hz) to its 1e-3.
    CheckRow::prose(
        "rig-modes-nominal",
        "rig_modes::rig_frequencies_at_the_nominal_pose",
        vec![
            Figure::pin("f₁ at the nominal rods, Hz", f[0], "14.52"),
            Figure::pin("f₁ at the nominal rods, one decimal, Hz", f[0], "14.5"),
            Figure::pin("f₂ at the nominal rods, Hz", f[1], "25.76"),
            Figure::max(
                "largest relative change with the step that sets α",
                change,
                "3e-8",
            ),
        ],
    )
    .check();
    assert!((f[0] - 14.5235).abs() < 1e-4, "{}", f[0]);
}

/// A free vibration of the nonlinear dynamics (trapezoidal rule, energy conserving): released
/// from the equilibrium under 90 % gravity with the rods locked at a bent pose (the straight
/// arm is a kinematic singularity), the spectrum of the first body's centre-of-mass y has its
/// largest peak at a linearised frequency of that pose under full gravity.
#[test]
fn free_vibration_peaks_at_the_linearised_frequencies() {
    use flexlab::rig::{Scheme, Simulator};
    let rig = Rig::new(RigParams::default()).unwrap();
    let light = Rig::new(RigParams {
        gravity: 0.9 * 9.81,
        ..RigParams::default()
    })
    .unwrap();
    let nom = rig.nominal_rods();
    let rods = [nom[0] + 0.01, nom[1] - 0.01];
    let s = rig.statics(rods, None).unwrap();
    let f = rig_modes(&rig, &s).unwrap();
    let start = light.statics(rods, None).unwrap();
    let dt = 5e-4;
    let mut sim = Simulator::new(&rig, start, 0.0, dt, Scheme::Trapezoidal);
    let mut xs = Vec::new();
    for _ in 0..3000 {
        let smp = sim.step(rods).expect("a step of the free vibration");
        xs.push(rig.bodies(&smp.state)[0][1]);
    }
    let mean = xs.iter().sum::<f64>() / xs.len() as f64;
    let power = |hz: f64| {
        let w = 2.0 * std::f64::consts::PI * hz;
        let (mut c, mut s) = (0.0, 0.0);
        for (i, x) in xs.iter().enumerate() {
            // Hann window
            let h = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / xs.len() as f64).cos();
            c += h * (x - mean) * (w * i as f64 * dt).cos();
            s += h * (x - mean) * (w * i as f64 * dt).sin();
        }
        c * c + s * s
    };
    // the spectrum's largest peak between 5 and 40 Hz, on a 0.01 Hz grid
    let grid: Vec<f64> = (500..4000).map(|k| k as f64 * 0.01).collect();
    let (peak, _) = grid
        .iter()
        .map(|&hz| (hz, power(hz)))
        .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    println!("free vibration: largest spectral peak {peak:.2} Hz; linearised {f:.3?}");
    // The README's figures, at their digits; the value tests/node/modes.test.mjs compares the
    // wasm build with (13.699 Hz) to its 1e-3.
    CheckRow::prose(
        "rig-modes-bent",
        "rig_modes::free_vibration_peaks_at_the_linearised_frequencies",
        vec![
            Figure::pin("f₁ at rods (+10, −10) mm, Hz", f[0], "13.70"),
            Figure::pin("f₁ at rods (+10, −10) mm, one decimal, Hz", f[0], "13.7"),
            Figure::pin("f₂ at rods (+10, −10) mm, Hz", f[1], "28.41"),
            Figure::pin("free vibration's largest spectral peak, Hz", peak, "13.69"),
        ],
    )
    .check();
    assert!((f[0] - 13.699).abs() < 1e-3, "{}", f[0]);
    let near = f
        .iter()
        .map(|x| (x - peak).abs() / x)
        .fold(f64::INFINITY, f64::min);
    assert!(near < 0.01, "{peak} vs {f:?}");
}
