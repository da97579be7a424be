//! Multiple shooting for the exact elastica under large loads.
//!
//! Under a tip force F the elastica behaves like a pendulum in arc length with frequency
//! ω = √(|F|L²/EI): simple shooting from the base amplifies errors by up to e^ω, which
//! ruins it past α ≈ 100. Here the beam is cut into m equal segments; the unknowns are the
//! base curvature and (θ, κ) at the m − 1 interior nodes,
//! z = (κ₀, θ₁, κ₁, …, θ_{m−1}, κ_{m−1}), and the equations are continuity of (θ, κ) at every
//! interior node plus the tip-moment condition. Each segment is integrated with its
//! variational equations (exact derivatives of the discrete map), so Newton's method, the
//! tip compliance and the Jacobi field for the stability test all follow from the same
//! segment transition matrices, and each segment amplifies errors by only e^(ω/m).
//! Everything here is non-dimensional (L = EI = 1).

use nalgebra::{DMatrix, DVector, Matrix3};

use crate::flexure::load::{resultant, TipLoad};
use crate::math::ode::{self, Settings};
use crate::models::elastica::variational_rhs;

/// State: θ, κ, x, y, energy, then (hθ, hκ, hx, hy) for each of θₛ, κₛ, fx, fy.
const D: usize = 21;

const SETTINGS: Settings = Settings {
    rtol: 1e-12,
    atol: 1e-12,
    h_max: 1.0 / 32.0,
    max_steps: 200_000,
    controlled: 4,
};

/// Number of segments for loads of this size: enough that e^(ω/m) ≤ e³.
pub fn segment_count(loads: &[TipLoad]) -> usize {
    let f = resultant(loads, 0.0).force;
    let omega = f[0].hypot(f[1]).sqrt();
    ((omega / 3.0).ceil() as usize).clamp(1, 200)
}

/// One integrated segment.
#[derive(Debug, Clone)]
pub struct Segment {
    /// Final state (layout in the module docs).
    pub y: [f64; D],
    /// Per accepted step: (x, y, ∂θ/∂θₛ, ∂θ/∂κₛ), positions relative to the segment start.
    pub steps: Vec<[f64; 4]>,
}

impl Segment {
    /// ∂(θ, κ, x, y)/∂p at the segment end, p = θₛ (0), κₛ (1), fx (2), fy (3).
    pub fn d(&self, var: usize, p: usize) -> f64 {
        self.y[5 + 4 * p + var]
    }
}

/// Integrate one segment of length `len` from (θₛ, κₛ) under force (a, b).
pub fn segment(theta: f64, kappa: f64, a: f64, b: f64, len: f64) -> Result<Segment, ode::OdeError> {
    let mut y0 = [0.0; D];
    y0[0] = theta;
    y0[1] = kappa;
    y0[5] = 1.0; // ∂θ/∂θₛ
    y0[5 + 4 + 1] = 1.0; // ∂κ/∂κₛ
    let rhs = |_t: f64, y: &[f64; D]| variational_rhs(y, a, b);
    let mut steps = Vec::new();
    let h0 = (0.2 / (1.0 + kappa.abs() + a.hypot(b).sqrt()))
        .min(len)
        .min(SETTINGS.h_max);
    let s = Settings {
        h_max: SETTINGS.h_max.min(len),
        ..SETTINGS
    };
    let y = ode::integrate(rhs, y0, len, h0, &s, |_, y| {
        steps.push([y[2], y[3], y[5], y[9]])
    })?;
    Ok(Segment { y, steps })
}

/// The multiple-shooting system at unknowns z.
#[derive(Debug, Clone)]
pub struct System {
    /// Number of segments.
    pub m: usize,
    /// Integrated segments.
    pub segs: Vec<Segment>,
    /// Residual (continuity, then the tip-moment condition).
    pub r: DVector<f64>,
    /// ∂r/∂z.
    pub jac: DMatrix<f64>,
    /// Geometric stiffness G = Σ f·Rρ of offset loads at the tip angle.
    pub g: f64,
}

/// Node values (θₖ, κₖ) from z.
fn node(z: &[f64], k: usize) -> (f64, f64) {
    if k == 0 {
        (0.0, z[0])
    } else {
        (z[2 * k - 1], z[2 * k])
    }
}

/// Column of θₖ (k ≥ 1) and κₖ in the Jacobian.
fn cols(k: usize) -> (Option<usize>, usize) {
    if k == 0 {
        (None, 0)
    } else {
        (Some(2 * k - 1), 2 * k)
    }
}

/// Evaluate the system at z (length 2m − 1) under non-dimensional loads.
pub fn evaluate(z: &[f64], loads: &[TipLoad]) -> Option<System> {
    let m = z.len().div_ceil(2);
    let f = resultant(loads, 0.0).force;
    let len = 1.0 / m as f64;
    // No equilibrium has |κ| above the first-integral bound anywhere: a trial point (a long
    // Newton step) beyond twice that is rejected before integrating, where the integration
    // of a wildly curled segment would take thousands of tiny steps.
    let bound = 2.0 * crate::models::elastica::kappa_bound(loads);
    if (0..m).any(|k| node(z, k).1.abs() > bound) {
        return None;
    }
    let mut segs = Vec::with_capacity(m);
    for k in 0..m {
        let (t, c) = node(z, k);
        segs.push(segment(t, c, f[0], f[1], len).ok()?);
    }
    let n = 2 * m - 1;
    let mut r = DVector::zeros(n);
    let mut jac = DMatrix::zeros(n, n);
    for k in 0..m - 1 {
        let s = &segs[k];
        let (tn, cn) = node(z, k + 1);
        r[2 * k] = s.y[0] - tn;
        r[2 * k + 1] = s.y[1] - cn;
        let (ct, ck) = cols(k);
        if let Some(ct) = ct {
            jac[(2 * k, ct)] = s.d(0, 0);
            jac[(2 * k + 1, ct)] = s.d(1, 0);
        }
        jac[(2 * k, ck)] = s.d(0, 1);
        jac[(2 * k + 1, ck)] = s.d(1, 1);
        jac[(2 * k, 2 * k + 1)] = -1.0;
        jac[(2 * k + 1, 2 * k + 2)] = -1.0;
    }
    let last = &segs[m - 1];
    let res = resultant(loads, last.y[0]);
    r[n - 1] = last.y[1] - res.moment;
    let (ct, ck) = cols(m - 1);
    if let Some(ct) = ct {
        jac[(n - 1, ct)] = last.d(1, 0) + res.g * last.d(0, 0);
    }
    jac[(n - 1, ck)] = last.d(1, 1) + res.g * last.d(0, 1);
    if r.iter().any(|v| !v.is_finite()) {
        return None;
    }
    Some(System {
        m,
        segs,
        r,
        jac,
        g: res.g,
    })
}

impl System {
    /// Tip (x, y, θ).
    pub fn tip(&self) -> [f64; 3] {
        let x = self.segs.iter().map(|s| s.y[2]).sum();
        let y = self.segs.iter().map(|s| s.y[3]).sum();
        [x, y, self.segs[self.m - 1].y[0]]
    }

    /// Elastic energy.
    pub fn energy(&self) -> f64 {
        self.segs.iter().map(|s| s.y[4]).sum()
    }

    /// Centre line samples from base to tip.
    pub fn shape(&self) -> Vec<[f64; 2]> {
        let mut out = Vec::new();
        let (mut x0, mut y0) = (0.0, 0.0);
        for (k, s) in self.segs.iter().enumerate() {
            for (i, st) in s.steps.iter().enumerate() {
                if k > 0 && i == 0 {
                    continue;
                }
                out.push([x0 + st[0], y0 + st[1]]);
            }
            x0 += s.y[2];
            y0 += s.y[3];
        }
        out
    }

    /// Stability by the Jacobi test: h = ∂θ/∂κ₀ (fixed loads) stays positive on (0, 1] and
    /// h′(1) + G h(1) > 0. h is propagated through the segment transition matrices and
    /// renormalised at each node, so it cannot overflow.
    pub fn stable(&self) -> bool {
        self.jacobi().is_some_and(|(h, hp)| hp + self.g * h > 0.0)
    }

    /// The first part of [`System::stable`]: h > 0 on (0, 1], no point conjugate to the base
    /// with the angle held at both ends (the flexure is stable with its tip pose held).
    pub fn conjugate_free(&self) -> bool {
        self.jacobi().is_some()
    }

    /// (h, h′)(1), renormalised, when h > 0 on (0, 1]; else `None`.
    fn jacobi(&self) -> Option<(f64, f64)> {
        let (mut h, mut hp) = (0.0f64, 1.0f64);
        for (k, s) in self.segs.iter().enumerate() {
            for (i, st) in s.steps.iter().enumerate() {
                if (k > 0 || i > 0) && h * st[2] + hp * st[3] <= 0.0 {
                    return None;
                }
            }
            let hn = h * s.d(0, 0) + hp * s.d(0, 1);
            let hpn = h * s.d(1, 0) + hp * s.d(1, 1);
            let norm = hn.hypot(hpn);
            if norm.is_nan() || norm <= 0.0 {
                return None;
            }
            h = hn / norm;
            hp = hpn / norm;
        }
        Some((h, hp))
    }

    /// Effective tip compliance d(x, y, θ)/d(fx, fy, m) with the given loads held.
    pub fn tip_compliance(&self) -> Option<Matrix3<f64>> {
        let m = self.m;
        let n = 2 * m - 1;
        // ∂r/∂w for an extra tip wrench w = (fx, fy, m).
        let mut rw = DMatrix::zeros(n, 3);
        for k in 0..m - 1 {
            for (j, p) in [2usize, 3].iter().enumerate() {
                rw[(2 * k, j)] = self.segs[k].d(0, *p);
                rw[(2 * k + 1, j)] = self.segs[k].d(1, *p);
            }
        }
        let last = &self.segs[m - 1];
        for (j, p) in [2usize, 3].iter().enumerate() {
            rw[(n - 1, j)] = last.d(1, *p) + self.g * last.d(0, *p);
        }
        rw[(n - 1, 2)] = -1.0;
        let dz = self.jac.clone().lu().solve(&(-rw))?;
        // ∂(tip)/∂z and ∂(tip)/∂w.
        let mut gz = DMatrix::zeros(3, n);
        let mut gw = DMatrix::zeros(3, 3);
        for (k, s) in self.segs.iter().enumerate() {
            let (ct, ck) = cols(k);
            for (row, var) in [(0usize, 2usize), (1, 3)] {
                if let Some(ct) = ct {
                    gz[(row, ct)] += s.d(var, 0);
                }
                gz[(row, ck)] += s.d(var, 1);
                gw[(row, 0)] += s.d(var, 2);
                gw[(row, 1)] += s.d(var, 3);
            }
        }
        let (ct, ck) = cols(m - 1);
        if let Some(ct) = ct {
            gz[(2, ct)] = last.d(0, 0);
        }
        gz[(2, ck)] = last.d(0, 1);
        gw[(2, 0)] = last.d(0, 2);
        gw[(2, 1)] = last.d(0, 3);
        let c = gz * dz + gw;
        Some(Matrix3::from_fn(|i, j| c[(i, j)]))
    }
}

/// Newton's method on the multiple-shooting system from z0, with backtracking on |r|
/// (`crate::math::newton::solve`: strict decrease of max|r|, at most 50 steps of 30
/// halvings; `iters` counts the steps).
pub fn newton(
    z0: &[f64],
    loads: &[TipLoad],
    tol: f64,
    iters: &mut usize,
) -> Option<(Vec<f64>, System)> {
    let settings = crate::math::newton::Settings {
        tol,
        max_iter: 50,
        halvings: 30,
        acceptance: crate::math::newton::Acceptance::Decrease,
        floor: None,
    };
    let sys = evaluate(z0, loads)?;
    crate::math::newton::solve(
        z0.to_vec(),
        sys,
        &settings,
        iters,
        |sys: &System| sys.r.amax(),
        |sys| sys.jac.clone().lu().solve(&(-&sys.r)),
        |z, _| evaluate(z, loads),
    )
}

/// Nodes z for m segments from a base curvature, by forward propagation (exact for the
/// shooting solution it came from; use where simple shooting is well conditioned).
pub fn propagate(kappa0: f64, loads: &[TipLoad], m: usize) -> Option<Vec<f64>> {
    let f = resultant(loads, 0.0).force;
    let len = 1.0 / m as f64;
    let mut z = vec![kappa0];
    let (mut t, mut c) = (0.0, kappa0);
    for _ in 0..m - 1 {
        let s = segment(t, c, f[0], f[1], len).ok()?;
        t = s.y[0];
        c = s.y[1];
        z.push(t);
        z.push(c);
    }
    Some(z)
}

/// Resample nodes z (any segment count) to m segments by linear interpolation of θ and κ.
pub fn resample(z: &[f64], m: usize) -> Vec<f64> {
    let mo = z.len().div_ceil(2);
    let at = |s: f64| -> (f64, f64) {
        let pos = s * mo as f64;
        let k = (pos.floor() as usize).min(mo - 1);
        let w = pos - k as f64;
        let (t0, c0) = node(z, k);
        let (t1, c1) = if k + 1 < mo { node(z, k + 1) } else { (t0, c0) };
        (t0 + w * (t1 - t0), c0 + w * (c1 - c0))
    };
    let mut out = vec![z[0]];
    for k in 1..m {
        let (t, c) = at(k as f64 / m as f64);
        out.push(t);
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A trial point curled far past the first-integral bound is rejected without
    /// integrating; points inside it are evaluated.
    #[test]
    fn trial_points_beyond_the_curvature_bound_are_rejected() {
        let loads = [TipLoad::at_tip(-120.0, 30.0, 0.0)];
        let b = crate::models::elastica::kappa_bound(&loads);
        let m = segment_count(&loads);
        let mut z = vec![0.0; 2 * m - 1];
        assert!(evaluate(&z, &loads).is_some());
        z[2] = 2.5 * b; // κ at the second node
        assert!(evaluate(&z, &loads).is_none());
        z[2] = -2.5 * b;
        assert!(evaluate(&z, &loads).is_none());
        z[2] = 0.5 * b;
        assert!(evaluate(&z, &loads).is_some());
    }
}
