//! Small vibrations of a discretised chain with distributed flexure mass about a solved
//! equilibrium. K = ∇²V, the full second variation of the total potential in the stacked
//! generalised coordinates (elastic, dead-load and tendon terms, so a compressed flexure
//! softens it and the first frequency falls to zero at buckling); M the flexures' mass
//! matrix (`Chain::mass_matrix`); K φ = ω² M φ (`modes::spectrum`). A mode's shape
//! is the motion of every segment's centre-line points, δp = (∂p/∂q) φ, at the points of the
//! solution's shapes, scaled so that the largest |δp| is 1 (its larger component positive).

use crate::analysis::modes::{spectrum, spectrum_message};
use nalgebra::{DMatrix, DVector};

use crate::mechanism::chain::Chain;
use crate::models::generalised::Discretisation;

/// One mode of a chain.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainMode {
    /// Frequency f = ω / 2π (cycles per unit time).
    pub frequency: f64,
    /// Each segment's point displacements (δx, δy), at its shape's points.
    pub segments: Vec<Vec<[f64; 2]>>,
}

/// The modes of a chain about one equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainModes {
    /// Lowest frequencies first.
    pub modes: Vec<ChainMode>,
    /// What is worth saying (unstable, fewer modes than asked, no mass).
    pub message: Option<String>,
}

/// The `count` lowest modes of `chain` with model `d` about its equilibrium at stacked
/// coordinates `q`, with `mass_per_length[i]` for segment i (0: massless).
pub(crate) fn chain_modes(
    chain: &Chain,
    d: &dyn Discretisation,
    q: &[f64],
    mass_per_length: &[f64],
    count: usize,
) -> ChainModes {
    let none = |why: &str| ChainModes {
        modes: Vec::new(),
        message: Some(why.to_string()),
    };
    let k = chain.discretised_potential(d, 1.0, q).0.hess;
    let Some(c) = k
        .clone()
        .try_inverse()
        .filter(|c| c.iter().all(|v| v.is_finite()))
    else {
        return none("the equilibrium's stiffness is singular (a zero-stiffness motion): no modes");
    };
    let c = (&c + c.transpose()) * 0.5;
    let m = chain.mass_matrix(d, q, mass_per_length);
    let Some((found, negative)) = spectrum(&c, &m, count) else {
        return none("no flexure has mass: give segments[i].flexure.mass_per_length, or material.density with a section");
    };
    let motion = chain.point_motion(d, q, &|qe| d.shape(qe));
    let modes: Vec<ChainMode> = found
        .into_iter()
        .map(|(frequency, phi)| {
            let segments = mode_motion(&motion, &phi);
            ChainMode {
                frequency,
                segments,
            }
        })
        .collect();
    let message = spectrum_message(negative, modes.len(), count);
    ChainModes { modes, message }
}

/// A mode's point displacements δp = (∂p/∂q) φ for every segment, scaled so that the largest
/// |δp| is 1 (its larger component positive).
pub(crate) fn mode_motion(
    motion: &[(Vec<[f64; 2]>, DMatrix<f64>)],
    phi: &DVector<f64>,
) -> Vec<Vec<[f64; 2]>> {
    let mut segments: Vec<Vec<[f64; 2]>> = motion
        .iter()
        .map(|(pts, jac)| {
            let dp = jac * phi;
            (0..pts.len()).map(|i| [dp[2 * i], dp[2 * i + 1]]).collect()
        })
        .collect();
    let (mut big, mut sign) = (0.0f64, 1.0);
    for p in segments.iter().flatten() {
        let r = p[0].hypot(p[1]);
        if r > big {
            big = r;
            let c = if p[0].abs() >= p[1].abs() { p[0] } else { p[1] };
            sign = c.signum();
        }
    }
    if big > 0.0 {
        for p in segments.iter_mut().flatten() {
            p[0] *= sign / big;
            p[1] *= sign / big;
        }
    }
    segments
}
