//! Natural frequencies of the rig about a static pose with the actuator rods locked: rigid
//! bodies with the Table-1 masses and rotary inertias, massless exact flexures (paper 002's
//! quasi-static flexures).
//!
//! Method: the static problem with the inertial potential of a time step,
//! Π = α/2 Σ m |x_c − x̃|² + I (θ − θ̃)² (α = 1/Δt²), has its equilibrium b(x̃) with
//! ∂b/∂x̃ = G = (K + α M)⁻¹ α M, K the stiffness of the bodies' coordinates b = (x_c, y_c, θ)
//! with the flexures, gravity and locked linkage condensed (the constraints make it infinite
//! across the admissible motions). G is found by central differences of six solves; its
//! eigenvalues g give K φ = ω² M φ with ω² = α (1/g − 1), and g = 0 across the constraints
//! (no finite frequency; g below 1e-4, frequencies above 100/(2π Δt), are taken as such).
//! M^½ G M^-½ is symmetric, so the eigenproblem is symmetric.

use nalgebra::{DMatrix, SymmetricEigen};

use super::statics::{Inertia, Static, TOL};
use super::{Rig, RigState};
use crate::mechanism::system;

/// The time step that sets α = 1/Δt² (s): α ~ ω² for modes near 10 Hz keeps g well inside
/// (0, 1).
const DT: f64 = 0.01;

/// The natural frequencies (Hz, ascending) of the rig at the static state `s` (rods locked at
/// `s.rods`); `None` when a perturbed solve fails.
pub fn rig_modes(rig: &Rig, s: &RigState) -> Option<Vec<f64>> {
    rig_modes_with(rig, s, DT)
}

/// [`rig_modes`] with the time step `dt` that sets α = 1/Δt² (the frequencies do not depend
/// on it but through rounding: a check of the linearisation).
pub fn rig_modes_with(rig: &Rig, s: &RigState, dt: f64) -> Option<Vec<f64>> {
    let b0 = rig.bodies(s);
    let alpha = 1.0 / (dt * dt);
    let m = [0, 1].map(|k| {
        [
            rig.params.mass[k],
            rig.params.mass[k],
            rig.params.inertia[k],
        ]
    });
    let solve_at = |target: [[f64; 3]; 2]| -> Option<[[f64; 3]; 2]> {
        let pb = Static {
            rig,
            rods: s.rods,
            gravity_scale: 1.0,
            inertia: Some(Inertia { c: 0.5, dt, target }),
        };
        let sol = system::solve(&pb, &s.unknowns, TOL, 30)?;
        Some(rig.bodies(&rig.state(&sol, s.rods, [sol.y[6], sol.y[7]])))
    };
    let mut g = DMatrix::zeros(6, 6);
    for j in 0..6 {
        let h = if j % 3 == 2 {
            1e-6
        } else {
            1e-6 * rig.params.flexure_length
        };
        let mut tp = b0;
        let mut tm = b0;
        tp[j / 3][j % 3] += h;
        tm[j / 3][j % 3] -= h;
        let (bp, bm) = (solve_at(tp)?, solve_at(tm)?);
        for i in 0..6 {
            g[(i, j)] = (bp[i / 3][i % 3] - bm[i / 3][i % 3]) / (2.0 * h);
        }
    }
    // M^½ G M^-½, symmetrised
    let d = |i: usize| m[i / 3][i % 3].sqrt();
    let sg = DMatrix::from_fn(6, 6, |i, j| d(i) * g[(i, j)] / d(j));
    let sg = (&sg + sg.transpose()) * 0.5;
    let e = SymmetricEigen::new(sg);
    let mut f: Vec<f64> = e
        .eigenvalues
        .iter()
        .filter(|&&gv| gv > 1e-4 && gv < 1.0)
        .map(|&gv| (alpha * (1.0 / gv - 1.0)).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(f64::total_cmp);
    Some(f)
}
