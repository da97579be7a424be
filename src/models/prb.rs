//! Howell's pseudo-rigid-body model of a cantilever flexure: a rigid link of length γL on a
//! pivot at (1 − γ)L from the base, with a torsional spring K = γ K_Θ EI/L (Howell,
//! *Compliant Mechanisms*, 2001, §5.1: characteristic radius factor γ = 0.85, stiffness
//! coefficient K_Θ = 2.65). The tip angle is the pseudo-rigid-body angle Θ. With one degree of
//! freedom it has no compliance across its motion, like the constant-curvature model.
//!
//! The parameters are Howell's for a **tip force** (no tip moment; fitted over force angles
//! n = −1.5…10 by Howell & Midha, "Parametric deflection approximations for end-loaded,
//! large-deflection beams in compliant mechanisms", *J. Mech. Des.* 117, 1995). Under an **end
//! moment** the beam bends to a circular arc and Howell's parameters are others (2001, §5.4:
//! γ = 0.7346, c_θ = 1.5164 with θ₀ = c_θ Θ, K_Θ = 2.0643, so that M = γ K_Θ (EI/L) Θ gives
//! θ₀ = ML/EI; the K_Θ = 1.5164 sometimes quoted is c_θ, and with K = γ K_Θ EI/L it would bend
//! a unit moment 0.898 rad, not 1). A flexure's load in a chain or mechanism is only known at
//! the equilibrium, and is mostly a mix, so the model keeps the tip-force parameters and says
//! when a flexure's load lies outside their range ([`load_note`]): with these parameters a unit
//! end moment (EI = L = 1) bends Θ = 1/(γ K_Θ) = 0.444 rad where the beam bends 1.0.

use nalgebra::{DMatrix, Matrix3xX};

use crate::models::generalised::{Discretisation, Kinematics};

/// Howell's characteristic radius factor γ.
pub const GAMMA: f64 = 0.85;
/// Largest pseudo-rigid-body angle |Θ| (degrees) for which γ and K_Θ are fitted (Howell).
pub const THETA_MAX_DEG: f64 = 64.3;

/// Howell's stiffness coefficient K_Θ.
pub const K_THETA: f64 = 2.65;

/// Largest share |M(L)|/|M(0)| of a flexure's tip bending moment in its base bending moment
/// for which the tip-force parameters are used without a note: Howell's γ and K_Θ hold for a
/// tip force alone (M(L) = 0, the moment growing linearly to the base); this project's rule
/// allows 10 % of the base moment at the tip, beyond which the load is a force-and-moment
/// combination those parameters were not fitted to (a pure end moment has M(L) = M(0)).
pub const TIP_MOMENT_SHARE: f64 = 0.1;

/// A note when flexure `which` (e.g. "segment 2") carries a load outside the range of the
/// tip-force parameters: its tip bending moment `tip` more than [`TIP_MOMENT_SHARE`] of its
/// base bending moment `base` (force × length both), ignoring moments below 1e-12 of
/// `scale` (the flexure's EI/L: an unloaded flexure).
pub fn load_note(which: &str, base: f64, tip: f64, scale: f64) -> Option<String> {
    let small = 1e-12 * scale.abs();
    (tip.abs() > small && tip.abs() > TIP_MOMENT_SHARE * base.abs()).then(|| {
        let share = if base.abs() > small {
            format!("{:.0} % of its base moment", 100.0 * tip.abs() / base.abs())
        } else {
            "and no base moment".to_string()
        };
        format!(
            "PRB is outside its parameters' range at {which}: a tip moment {share} (Howell's γ = 0.85, K_Θ = 2.65 are fitted to a tip force alone; under an end moment a unit moment bends 0.444 rad, the beam 1.0): use PRB-3R, SCM or the exact model here"
        )
    })
}

/// `message` with the notes of [`load_note`] for flexures `(which, base, tip, scale)` added.
pub fn with_load_notes(
    message: Option<String>,
    flexures: impl IntoIterator<Item = (String, f64, f64, f64)>,
) -> Option<String> {
    let mut notes: Vec<String> = message.into_iter().collect();
    let mut at = Vec::new();
    let mut first = None;
    for (which, base, tip, scale) in flexures {
        if let Some(n) = load_note(&which, base, tip, scale) {
            first.get_or_insert(n);
            at.push(which);
        }
    }
    if let Some(n) = first {
        // one note, naming every flexure concerned
        let list = at.join(", ");
        notes.push(n.replacen(&at[0], &list, 1));
    }
    (!notes.is_empty()).then(|| notes.join("; "))
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn load_note_rule() {
        // a tip force alone (no tip moment), 5 %: no note; a pure end moment: a note
        assert!(load_note("flexure 0", 1.0, 0.0, 1.0).is_none());
        assert!(load_note("flexure 0", 1.0, 0.05, 1.0).is_none());
        let n = load_note("flexure 0", 1.0, 1.0, 1.0).unwrap();
        assert!(n.contains("flexure 0") && n.contains("100 %"), "{n}");
        // a fixed-guided flexure (tip moment −base): a note; unloaded: none
        assert!(load_note("flexure 1", 0.3, -0.3, 1.0).is_some());
        assert!(load_note("flexure 1", 0.0, 1e-15, 1.0).is_none());
        let m = with_load_notes(
            Some("x".into()),
            [
                ("segment 0".to_string(), 1.0, 1.0, 1.0),
                ("segment 2".to_string(), 2.0, 0.0, 1.0),
                ("segment 4".to_string(), 1.0, 0.9, 1.0),
            ],
        )
        .unwrap();
        assert!(
            m.starts_with("x; PRB is outside its parameters' range at segment 0, segment 4:"),
            "{m}"
        );
    }
}
