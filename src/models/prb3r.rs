//! Su's pseudo-rigid-body 3R model of a cantilever flexure (H.-J. Su, "A pseudorigid-body 3R
//! model for determining large deflection of cantilever beams subject to tip loads",
//! J. Mechanisms Robotics 1(2), 021008, 2009;
//! <https://asmedigitalcollection.asme.org/mechanismsrobotics/article/1/2/021008/478088>): four rigid links of lengths γ₀L, γ₁L, γ₂L, γ₃L
//! from the clamp, joined by three revolute joints with torsional springs Kᵢ = k_Θᵢ EI/L. The
//! parameters are Su's optimum for general tip loads, independent of the load:
//! γ = (0.10, 0.35, 0.40, 0.15), k_Θ = (3.51, 2.99, 2.58).
//!
//! Generalised coordinates are the relative joint angles Θ₁, Θ₂, Θ₃; link i (i = 1..3) points
//! at φᵢ = Θ₁ + … + Θᵢ, so the tip angle φ₃ is linear in q and U = ½ Σ Kᵢ Θᵢ² — the form of
//! [`crate::models::generalised`], which solves it like the other discretised models (single flexure,
//! chains, load paths).

use nalgebra::{DMatrix, Matrix3xX};

use crate::models::generalised::{Discretisation, Kinematics};

/// Su's characteristic radius factors γ₀..γ₃ (fractions of L, summing to 1; γ₀ is the rigid
/// stub at the clamp).
pub const GAMMA: [f64; 4] = [0.10, 0.35, 0.40, 0.15];

/// Su's spring stiffness coefficients k_Θ₁..k_Θ₃: Kᵢ = k_Θᵢ EI/L.
pub const K_THETA: [f64; 3] = [3.51, 2.99, 2.58];

/// The pseudo-rigid-body 3R model.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PseudoRigidBody3R;

impl PseudoRigidBody3R {
    /// Link directions φ₁..φ₃ (the stub keeps φ₀ = 0).
    fn angles(q: &[f64]) -> [f64; 3] {
        [q[0], q[0] + q[1], q[0] + q[1] + q[2]]
    }
}

impl Discretisation for PseudoRigidBody3R {
    fn name(&self) -> &'static str {
        "prb3r"
    }

    fn dofs(&self) -> usize {
        3
    }

    /// Kᵢ L/EI = k_Θᵢ.
    fn stiffness(&self, i: usize) -> f64 {
        K_THETA[i]
    }

    /// Tip = γ₀ x̂ + Σ γᵢ (cos φᵢ, sin φᵢ); joint j moves links j..3, so
    /// ∂p/∂Θⱼ = Σ_{i≥j} γᵢ (−sin φᵢ, cos φᵢ) and ∂²p/∂Θⱼ∂Θₖ = −Σ_{i≥max(j,k)} γᵢ (cos φᵢ, sin φᵢ).
    fn kinematics(&self, q: &[f64]) -> Kinematics {
        weighted(q, GAMMA[0], [GAMMA[1], GAMMA[2], GAMMA[3]])
    }

    /// Link i (from s_i, length γᵢ) adds γᵢ (1 − s_i − γᵢ/2) (cos φᵢ, sin φᵢ); the fixed
    /// first one γ₀ (1 − γ₀/2) along x.
    fn centroid(&self, q: &[f64]) -> Kinematics {
        let mut w = [0.0; 3];
        let mut start = GAMMA[0];
        for i in 0..3 {
            w[i] = GAMMA[i + 1] * (1.0 - start - 0.5 * GAMMA[i + 1]);
            start += GAMMA[i + 1];
        }
        let mut k = weighted(q, GAMMA[0] * (1.0 - 0.5 * GAMMA[0]), w);
        k.jac.row_mut(2).fill(0.0);
        k
    }

    /// The clamp, the three joints and the tip.
    fn shape(&self, q: &[f64]) -> Vec<[f64; 2]> {
        let phi = Self::angles(q);
        let mut p = [GAMMA[0], 0.0];
        let mut out = vec![[0.0, 0.0], p];
        for i in 0..3 {
            p = [
                p[0] + GAMMA[i + 1] * phi[i].cos(),
                p[1] + GAMMA[i + 1] * phi[i].sin(),
            ];
            out.push(p);
        }
        out
    }

    /// The clamp, the three joints at γ₀, γ₀ + γ₁, γ₀ + γ₁ + γ₂, and the tip.
    fn shape_arc(&self, _q: &[f64]) -> Vec<f64> {
        let mut s = vec![0.0];
        let mut acc = 0.0;
        for g in GAMMA {
            acc += g;
            s.push(acc);
        }
        s[4] = 1.0;
        s
    }

    /// The moment in the first spring, K₁ Θ₁ (at 0.10 L from the clamp).
    fn base_moment(&self, q: &[f64]) -> f64 {
        K_THETA[0] * q[0]
    }
}

/// x₀ x̂ + Σ wᵢ (cos φᵢ, sin φᵢ) with its Jacobian and Hessians (the tip for wᵢ = γᵢ, angle
/// φ₂). Joint j moves links j..3, so ∂/∂Θⱼ = Σ_{i≥j} wᵢ (−sin φᵢ, cos φᵢ) and
/// ∂²/∂Θⱼ∂Θₖ = −Σ_{i≥max(j,k)} wᵢ (cos φᵢ, sin φᵢ).
fn weighted(q: &[f64], x0: f64, w: [f64; 3]) -> Kinematics {
    let phi = PseudoRigidBody3R::angles(q);
    let cs: Vec<(f64, f64)> = phi.iter().map(|p| (p.cos(), p.sin())).collect();
    let mut tip = [x0, 0.0, phi[2]];
    for i in 0..3 {
        tip[0] += w[i] * cs[i].0;
        tip[1] += w[i] * cs[i].1;
    }
    // Tail sums from link i outward.
    let tail = |i: usize| -> (f64, f64) {
        (i..3).fold((0.0, 0.0), |(c, s), k| {
            (c + w[k] * cs[k].0, s + w[k] * cs[k].1)
        })
    };
    let mut jac = Matrix3xX::zeros(3);
    let mut hess_x = DMatrix::zeros(3, 3);
    let mut hess_y = DMatrix::zeros(3, 3);
    for j in 0..3 {
        let (c, s) = tail(j);
        jac[(0, j)] = -s;
        jac[(1, j)] = c;
        jac[(2, j)] = 1.0;
        for k in 0..3 {
            let (c, s) = tail(j.max(k));
            hess_x[(j, k)] = -c;
            hess_y[(j, k)] = -s;
        }
    }
    Kinematics {
        tip,
        jac,
        hess_x,
        hess_y,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic Jacobian and Hessians match central differences of the tip pose.
    #[test]
    fn derivatives_match_finite_differences() {
        let m = PseudoRigidBody3R;
        let q = [0.4, -0.7, 1.1];
        let k = m.kinematics(&q);
        let h = 1e-6;
        for j in 0..3 {
            let mut qp = q;
            let mut qm = q;
            qp[j] += h;
            qm[j] -= h;
            let (kp, km) = (m.kinematics(&qp), m.kinematics(&qm));
            for r in 0..3 {
                let fd = (kp.tip[r] - km.tip[r]) / (2.0 * h);
                assert!((fd - k.jac[(r, j)]).abs() < 1e-8, "jac[{r},{j}]");
            }
            for i in 0..3 {
                let fx = (kp.jac[(0, i)] - km.jac[(0, i)]) / (2.0 * h);
                let fy = (kp.jac[(1, i)] - km.jac[(1, i)]) / (2.0 * h);
                assert!((fx - k.hess_x[(i, j)]).abs() < 1e-8, "hess_x[{i},{j}]");
                assert!((fy - k.hess_y[(i, j)]).abs() < 1e-8, "hess_y[{i},{j}]");
            }
        }
    }

    /// The drawn shape ends at the kinematic tip, and the links sum to L.
    #[test]
    fn shape_ends_at_the_tip() {
        let m = PseudoRigidBody3R;
        let q = [0.3, 0.2, -0.5];
        let s = m.shape(&q);
        let t = m.kinematics(&q).tip;
        let last = s[s.len() - 1];
        assert!((last[0] - t[0]).abs() < 1e-15 && (last[1] - t[1]).abs() < 1e-15);
        assert!((GAMMA.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert_eq!(m.shape(&[0.0; 3])[4], [1.0, 0.0]);
    }
}
