//! Howell's pseudo-rigid-body model of a cantilever flexure: a rigid link of length γL on a
//! pivot at (1 − γ)L from the base, with a torsional spring K = γ K_Θ EI/L (Howell,
//! *Compliant Mechanisms*, 2001, §5.1: characteristic radius factor γ = 0.85, stiffness
//! coefficient K_Θ = 2.65). The tip angle is the pseudo-rigid-body angle Θ. With one degree of
//! freedom it has no compliance across its motion, like the constant-curvature model.

use nalgebra::{DMatrix, Matrix3xX};

use crate::models::generalised::{Discretisation, Kinematics};

/// Howell's characteristic radius factor γ.
pub const GAMMA: f64 = 0.85;
/// Largest pseudo-rigid-body angle |Θ| (degrees) for which γ and K_Θ are fitted (Howell).
pub const THETA_MAX_DEG: f64 = 64.3;

/// Howell's stiffness coefficient K_Θ.
pub const K_THETA: f64 = 2.65;

/// The pseudo-rigid-body model.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PseudoRigidBody;

/// x₀ x̂ + r (cos Θ, sin Θ) with its Jacobian and Hessians (angle row empty).
fn link(theta: f64, x0: f64, r: f64) -> Kinematics {
    let (s, c) = theta.sin_cos();
    let mut jac = Matrix3xX::zeros(1);
    jac[(0, 0)] = -r * s;
    jac[(1, 0)] = r * c;
    Kinematics {
        tip: [x0 + r * c, r * s, 0.0],
        jac,
        hess_x: DMatrix::from_element(1, 1, -r * c),
        hess_y: DMatrix::from_element(1, 1, -r * s),
    }
}

impl Discretisation for PseudoRigidBody {
    fn name(&self) -> &'static str {
        "prb"
    }

    fn dofs(&self) -> usize {
        1
    }

    /// K L/EI = γ K_Θ.
    fn stiffness(&self, _i: usize) -> f64 {
        GAMMA * K_THETA
    }

    fn kinematics(&self, q: &[f64]) -> Kinematics {
        let mut k = link(q[0], 1.0 - GAMMA, GAMMA);
        k.tip[2] = q[0];
        k.jac[(2, 0)] = 1.0;
        k
    }

    /// The fixed part adds (1 − γ)(1 + γ)/2 along x, the link γ · γ/2 (cos Θ, sin Θ).
    fn centroid(&self, q: &[f64]) -> Kinematics {
        link(q[0], 0.5 * (1.0 - GAMMA * GAMMA), 0.5 * GAMMA * GAMMA)
    }

    fn shape(&self, q: &[f64]) -> Vec<[f64; 2]> {
        let (s, c) = q[0].sin_cos();
        vec![
            [0.0, 0.0],
            [1.0 - GAMMA, 0.0],
            [1.0 - GAMMA + GAMMA * c, GAMMA * s],
        ]
    }

    /// Howell's γ = 0.85 and K_Θ = 2.65 hold for pseudo-rigid-body angles up to about
    /// Θ = 64° (his parametric angle limit for tip forces); beyond, the tip path drifts.
    fn validity(&self, q: &[f64]) -> Option<String> {
        let theta = q[0].abs().to_degrees();
        (theta > THETA_MAX_DEG).then(|| {
            format!(
                "PRB is past its range here: Θ = {theta:.0}° > {THETA_MAX_DEG:.0}° (Howell's limit for γ = 0.85)"
            )
        })
    }

    /// The clamp, the pivot at (1 − γ)L and the tip.
    fn shape_arc(&self, _q: &[f64]) -> Vec<f64> {
        vec![0.0, 1.0 - GAMMA, 1.0]
    }

    /// The spring moment K Θ.
    fn base_moment(&self, q: &[f64]) -> f64 {
        GAMMA * K_THETA * q[0]
    }
}
