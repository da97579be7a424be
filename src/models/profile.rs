//! Curvature, bending moment and bending stress along a solved flexure's arc length, at the
//! points of its drawn shape, and the largest stress with where it occurs.
//!
//! **Where the curvature comes from.**
//! * Models with a curvature field of their own (SCM and CC: the Legendre modes,
//!   κ(s) = Σ qᵢ P̃ᵢ(s/L)/L, paper 001 eq. 5; FEM: each element's qₖ N/L): that field at
//!   each point, and the moment M = EI κ.
//! * The exact elastica and the lumped models (PRB, PRB-3R, whose curvature is concentrated
//!   at their pins): the statics moment M(s) = m_tip + (p_tip − p(s)) × F_tip of the tip
//!   wrench about each point of the model's shape, and κ = M/EI. Every load on a flexure
//!   acts at its tip (loads and tendon points are fixed in segment end frames), so this is
//!   the internal moment of the cut at s. For the exact elastica it *is* the elastica's
//!   curvature (EI θ′(s) = M(s) is the moment balance the elastica solves, paper 001 eq. 4),
//!   computed without re-shooting (which amplifies errors under large loads); for a lumped
//!   model it is the moment its pins carry (at a pin, the spring's K Θ), and M/EI is the
//!   curvature a continuous beam would have under it.
//!
//! **Stress.** σ = M c / I at the outer fibres (Euler–Bernoulli), c = t/2, I = w t³/12
//! ([`crate::flexure::section::Section`]); reported as the magnitude |σ|. A flexure given by
//! `ei` alone has no c/I: its profile has curvature and moment but no stress.

use crate::flexure::strip::Strip;
use crate::flexure::Flexure;
use crate::math::pose::cross;
use crate::models::generalised::Discretisation;

/// Curvature and moment at the points of a flexure's shape, from the base.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Profile {
    /// Arc length from the base (length units).
    pub s: Vec<f64>,
    /// Curvature κ (1/length), counter-clockwise positive.
    pub curvature: Vec<f64>,
    /// Bending moment M = EI κ (force × length).
    pub moment: Vec<f64>,
}

/// The largest bending stress along a flexure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Largest |σ| = |M| c / I over the points (force/length²).
    pub max: f64,
    /// Arc length from the base where it occurs (the first such point).
    pub at: f64,
    /// σ_yield / max, when the material gives a yield stress (infinite at zero stress).
    pub safety_factor: Option<f64>,
}

/// The profile of one solved flexure. `model` is its discretisation (`None`: the exact
/// elastica), `coordinates` the model's coordinates q of this flexure (ignored by the exact
/// and lumped models), `shape` its centre line from base to tip (user units) and
/// (`force`, `tip_moment`) the wrench on its tip — force in the axes of `shape`, moment about
/// the tip. An empty shape gives an empty profile.
///
/// ```
/// use flexlab::models::profile::profile;
/// use flexlab::Flexure;
/// // A cantilever (straight to first order) under a small tip force: M(s) = F (L − s).
/// let f = Flexure::new(2.0, 1.0).unwrap();
/// let shape = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]];
/// let p = profile(None, &f, &[], [0.0, 1e-6], 0.0, &shape);
/// assert!((p.s[1] - 1.0).abs() < 1e-12 && p.s[2] == 2.0);
/// assert_eq!(p.moment, vec![2e-6, 1e-6, 0.0]);
/// ```
pub fn profile(
    model: Option<&dyn Discretisation>,
    flexure: &Flexure,
    coordinates: &[f64],
    force: [f64; 2],
    tip_moment: f64,
    shape: &[[f64; 2]],
) -> Profile {
    let (l, ei) = (flexure.length(), flexure.ei());
    let Some(&tip) = shape.last() else {
        return Profile::default();
    };
    let model = model.filter(|d| coordinates.len() == d.dofs());
    let arc = model
        .map(|d| d.shape_arc(coordinates))
        .filter(|a| a.len() == shape.len());
    // The model's own curvature field, where it has one.
    if let (Some(d), Some(arc)) = (model, &arc) {
        let kappa: Option<Vec<f64>> = arc
            .iter()
            .map(|&s| d.curvature(coordinates, s).map(|k| k / l))
            .collect();
        if let Some(kappa) = kappa {
            return Profile {
                s: arc.iter().map(|s| s * l).collect(),
                moment: kappa.iter().map(|k| ei * k).collect(),
                curvature: kappa,
            };
        }
    }
    // Statics: the moment of the tip wrench about each point.
    let moment: Vec<f64> = shape
        .iter()
        .map(|p| tip_moment + cross([tip[0] - p[0], tip[1] - p[1]], force))
        .collect();
    let curvature: Vec<f64> = moment.iter().map(|m| m / ei).collect();
    let s = match arc {
        Some(a) => a.iter().map(|s| s * l).collect(),
        None => arc_lengths(shape, &curvature, l),
    };
    Profile {
        s,
        curvature,
        moment,
    }
}

/// Arc lengths of the points of a smooth centre line of length `length` whose curvature at
/// the points is `curvature`: each chord c taken as a circular arc of the mean curvature κ̄ of
/// its ends, 2 asin(κ̄ c/2)/κ̄ (error O(h⁵ κ′²) per interval of length h, against O(h³ κ²)
/// for the bare chord), the sum then scaled to `length` (the flexure is inextensible).
pub fn arc_lengths(shape: &[[f64; 2]], curvature: &[f64], length: f64) -> Vec<f64> {
    let mut s = Vec::with_capacity(shape.len());
    let mut acc = 0.0;
    s.push(0.0);
    for i in 1..shape.len() {
        let c = (shape[i][0] - shape[i - 1][0]).hypot(shape[i][1] - shape[i - 1][1]);
        let k = 0.5 * (curvature[i] + curvature[i - 1]).abs();
        let x = 0.5 * k * c;
        acc += if x > 1e-8 && x < 1.0 {
            2.0 * x.asin() / k
        } else {
            c
        };
        s.push(acc);
    }
    if acc > 0.0 && acc.is_finite() {
        let scale = length / acc;
        for v in &mut s {
            *v *= scale;
        }
    }
    s
}

impl Profile {
    /// Outer-fibre stress magnitude |M| c / I at every point.
    pub fn stresses(&self, strip: &Strip) -> Vec<f64> {
        self.moment
            .iter()
            .map(|m| strip.bending_stress(*m))
            .collect()
    }

    /// The largest stress, where it occurs and the safety factor; `None` for an empty
    /// profile. A NaN anywhere (a failed solve) makes the maximum NaN.
    pub fn peak(&self, strip: &Strip) -> Option<Peak> {
        let stresses = self.stresses(strip);
        let mut best: Option<(f64, f64)> = None;
        for (sigma, s) in stresses.iter().zip(&self.s) {
            best = match best {
                _ if sigma.is_nan() => Some((f64::NAN, *s)),
                Some((m, _)) if m.is_nan() || m >= *sigma => best,
                _ => Some((*sigma, *s)),
            };
        }
        best.map(|(max, at)| Peak {
            max,
            at,
            safety_factor: strip.safety_factor(max),
        })
    }
}
