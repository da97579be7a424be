//! Small vibrations of a mechanism about a solved equilibrium: rigid bodies with mass and
//! rotary inertia joined by massless flexures (quasi-static flexures, as paper 002 treats its
//! rig's). With C the body compliance with the drives held ([`GraphSolution::compliance`],
//! the inverse of the full second variation of the total potential in the body coordinates:
//! elastic and load terms, so a compressed flexure softens it) and M the bodies' mass matrix
//! in the same coordinates (x, y of each body's origin, its angle), the modes solve
//! K φ = ω² M φ with K = C⁻¹, i.e. C M φ = μ φ, μ = 1/ω². With M = L Lᵀ (L from the
//! symmetric eigen-decomposition, massless directions dropped) the symmetric problem
//! Lᵀ C L ψ = μ ψ has the same μ, and φ = C L ψ / μ. Directions of zero compliance (an
//! inextensible straight flexure axially, a driven coordinate) have μ = 0: no finite
//! frequency, left out. Frequencies f = 1 / (2π √μ), in cycles per unit time of the user's
//! units (Hz for SI).
//!
//! Body mass matrix about its origin o with the centre of mass at r = R(θ) com (world):
//! T = ½ m |ȯ + θ̇ ẑ × r|² + ½ I_c θ̇², so M_b = [[m, 0, −m r_y], [0, m, m r_x],
//! [−m r_y, m r_x, I_c + m |r|²]].

use nalgebra::{DMatrix, DVector};

use crate::mechanism::graph::GraphSolution;

/// Inertia of a rigid body: mass, rotary inertia about its centre of mass, and the centre of
/// mass in the body frame.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BodyInertia {
    /// Mass m (≥ 0).
    pub mass: f64,
    /// Rotary inertia I_c about the centre of mass (mass × length², ≥ 0).
    pub inertia: f64,
    /// Centre of mass in the body frame.
    pub com: [f64; 2],
}

/// One mode of vibration.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Frequency f = ω / 2π (cycles per unit time).
    pub frequency: f64,
    /// Each body's displacement pattern (δx, δy, δθ of its origin and angle), scaled so the
    /// largest |component| (angles times the reference length) is 1 and positive.
    pub bodies: Vec<[f64; 3]>,
}

/// The modes of a mechanism about one equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// Lowest frequencies first.
    pub modes: Vec<Mode>,
    /// What is worth saying (an unstable equilibrium, no mass, fewer modes than asked).
    pub message: Option<String>,
}

/// Relative size below which a compliance eigenvalue μ counts as zero (infinitely stiff).
const ZERO: f64 = 1e-10;

/// The mass matrix of the bodies at their solved poses (3B × 3B).
pub fn mass_matrix(sol: &GraphSolution, inertia: &[BodyInertia]) -> DMatrix<f64> {
    let n = sol.bodies.len();
    let mut m = DMatrix::zeros(3 * n, 3 * n);
    for (b, (p, j)) in sol.bodies.iter().zip(inertia).enumerate() {
        let r = crate::math::pose::rotate(p.angle, j.com);
        let o = 3 * b;
        m[(o, o)] = j.mass;
        m[(o + 1, o + 1)] = j.mass;
        m[(o, o + 2)] = -j.mass * r[1];
        m[(o + 2, o)] = -j.mass * r[1];
        m[(o + 1, o + 2)] = j.mass * r[0];
        m[(o + 2, o + 1)] = j.mass * r[0];
        m[(o + 2, o + 2)] = j.inertia + j.mass * (r[0] * r[0] + r[1] * r[1]);
    }
    m
}

/// Frequencies with their vectors φ, and whether the stiffness has a negative direction.
pub(crate) type Spectrum = (Vec<(f64, DVector<f64>)>, bool);

/// The lowest modes of K φ = ω² M φ given the compliance C = K⁻¹ and the mass matrix M (both
/// symmetric, same coordinates): frequencies (ascending) with their vectors φ, at most
/// `count`, and whether C has a negative eigenvalue (negative stiffness). Directions with
/// μ = 1/ω² ≤ 0 relative to the largest are left out. `None` when M is zero.
pub(crate) fn spectrum(c: &DMatrix<f64>, m: &DMatrix<f64>, count: usize) -> Option<Spectrum> {
    let me = m.clone().symmetric_eigen();
    let mmax = me.eigenvalues.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if mmax == 0.0 {
        return None;
    }
    // L = V Λ^½ on the directions with mass
    let keep: Vec<usize> = (0..me.eigenvalues.len())
        .filter(|&k| me.eigenvalues[k] > 1e-14 * mmax)
        .collect();
    let l = DMatrix::from_fn(m.nrows(), keep.len(), |i, k| {
        me.eigenvectors[(i, keep[k])] * me.eigenvalues[keep[k]].sqrt()
    });
    let a = l.transpose() * c * &l;
    let a = (&a + a.transpose()) * 0.5;
    let e = a.symmetric_eigen();
    let big = e.eigenvalues.iter().fold(0.0f64, |x, v| x.max(v.abs()));
    let mut order: Vec<usize> = (0..e.eigenvalues.len()).collect();
    // largest μ (lowest frequency) first
    order.sort_by(|&i, &j| e.eigenvalues[j].total_cmp(&e.eigenvalues[i]));
    let negative = e.eigenvalues.iter().any(|v| *v < -ZERO * big);
    let mut out = Vec::new();
    for k in order {
        let mu = e.eigenvalues[k];
        if mu.is_nan() || mu <= ZERO * big || out.len() == count {
            continue;
        }
        let psi: DVector<f64> = e.eigenvectors.column(k).into_owned();
        let phi = c * (&l * psi) / mu;
        out.push((1.0 / (2.0 * std::f64::consts::PI * mu.sqrt()), phi));
    }
    Some((out, negative))
}

/// The message of a spectrum with `found` of `count` modes: unstable (negative stiffness),
/// fewer finite frequencies than asked, or none.
pub(crate) fn spectrum_message(negative: bool, found: usize, count: usize) -> Option<String> {
    if negative {
        Some("the equilibrium is unstable: its modes of negative stiffness have no real frequency and are left out".to_string())
    } else if found < count {
        Some(format!(
            "{found} finite frequenc{} (the other directions are massless or infinitely stiff)",
            if found == 1 { "y" } else { "ies" }
        ))
    } else {
        None
    }
}

/// The `count` lowest modes of the solved mechanism `sol` with body inertias `inertia` (one
/// per body); `length` the reference length that weighs angles against displacements in the
/// shapes' scaling.
pub fn modes(sol: &GraphSolution, inertia: &[BodyInertia], count: usize, length: f64) -> Modes {
    let none = |why: &str| Modes {
        modes: Vec::new(),
        message: Some(why.to_string()),
    };
    if !sol.converged {
        return none("no equilibrium to vibrate about (the solve did not converge)");
    }
    let c = &sol.compliance;
    if c.nrows() == 0 || c.iter().any(|v| !v.is_finite()) {
        return none(
            "the equilibrium's compliance is singular (a zero-stiffness motion): no modes",
        );
    }
    let Some((found, negative)) = spectrum(c, &mass_matrix(sol, inertia), count) else {
        return none("no body has mass or inertia: give bodies[i].mass (and inertia)");
    };
    let out: Vec<Mode> = found
        .into_iter()
        .map(|(frequency, phi)| {
            let scale = (0..phi.len())
                .map(|i| phi[i] * if i % 3 == 2 { length } else { 1.0 })
                .fold(0.0f64, |a, v| if v.abs() > a.abs() { v } else { a });
            Mode {
                frequency,
                bodies: (0..sol.bodies.len())
                    .map(|b| {
                        [
                            phi[3 * b] / scale,
                            phi[3 * b + 1] / scale,
                            phi[3 * b + 2] / scale,
                        ]
                    })
                    .collect(),
            }
        })
        .collect();
    let message = spectrum_message(negative || !sol.stable, out.len(), count);
    Modes {
        modes: out,
        message,
    }
}
