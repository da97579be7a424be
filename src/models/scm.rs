//! The smooth curvature model (Odhner & Dollar, paper 001): curvature as N shifted Legendre
//! modes, κ(s) = Σ qᵢ P̃ᵢ(s/L)/L (eq. 5, N = 3 in the paper), tip pose by Gauss–Legendre
//! quadrature of eqs 8–9, analytic Jacobian (eqs 14–16) and Hessian (eqs 20–22), energy
//! U = EI/(2L) Σ qᵢ²/(2i + 1) (eq. 11), equilibrium by stationarity of the total potential
//! (eq. 12) and stiffness K = ∇²U − Σ fᵀH (eq. 19). With one mode it is the
//! constant-curvature model (paper 001, ref. \[8\]).
//!
//! Internally everything is non-dimensional (L = EI = 1).

use nalgebra::{DMatrix, Matrix3xX};

use crate::error::FlexlabError;
use crate::flexure::load::TipLoad;
use crate::math::legendre;
use crate::math::minimize::Evaluation;
use crate::math::quadrature::Composite;
use crate::models::generalised::{self, Discretisation, Kinematics};

/// Most modes a smooth curvature model may have.
pub const MAX_MODES: usize = 12;

/// The smooth curvature model with `modes` Legendre modes of curvature.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SmoothCurvature {
    modes: usize,
}

impl SmoothCurvature {
    /// A model with `modes` curvature modes, 1 ≤ modes ≤ [`MAX_MODES`].
    pub fn new(modes: usize) -> Result<Self, FlexlabError> {
        if (1..=MAX_MODES).contains(&modes) {
            Ok(Self { modes })
        } else {
            Err(FlexlabError::invalid(
                "options.modes",
                format!("must be an integer from 1 to {MAX_MODES}, got {modes}"),
            ))
        }
    }

    /// The constant-curvature model: the one-mode truncation.
    pub const fn constant_curvature() -> Self {
        Self { modes: 1 }
    }

    /// Number of modes N.
    pub fn modes(&self) -> usize {
        self.modes
    }

    /// Quadrature adequate for coordinates q: 10-point Gauss panels, more panels as the
    /// angle varies faster (|φ'| ≤ Σ|qᵢ|).
    fn rule(q: &[f64]) -> Composite {
        let spread: f64 = q.iter().map(|v| v.abs()).sum();
        let panels = (1.0 + spread / 2.0).ceil().clamp(1.0, 64.0) as usize;
        Composite::new(10, panels)
    }

    /// Non-dimensional elastic energy U L/EI = ½ Σ qᵢ²/(2i + 1) (eq. 11).
    pub fn energy(&self, q: &[f64]) -> f64 {
        q.iter()
            .enumerate()
            .map(|(i, v)| 0.5 * v * v / (2.0 * i as f64 + 1.0))
            .sum()
    }

    /// Tip pose, Jacobian and Hessians at q (non-dimensional).
    pub fn kinematics(&self, q: &[f64]) -> Kinematics {
        let mut k = self.weighted(q, |_| 1.0);
        k.tip[2] = q[0];
        k.jac[(2, 0)] = 1.0;
        k
    }

    /// ∫₀¹ w(s) (cos φ, sin φ) ds with its Jacobian and Hessians (the angle row empty): the
    /// tip position for w = 1, the centre line's centroid for w = 1 − s.
    fn weighted(&self, q: &[f64], weight: impl Fn(f64) -> f64) -> Kinematics {
        let n = self.modes;
        let rule = Self::rule(q);
        let mut phi_basis = [0.0; MAX_MODES];
        let (mut x, mut y) = (0.0, 0.0);
        let mut jac = Matrix3xX::zeros(n);
        let mut hx = DMatrix::zeros(n, n);
        let mut hy = DMatrix::zeros(n, n);
        for (&t, &w) in rule.nodes.iter().zip(&rule.weights) {
            let w = w * weight(t);
            legendre::integrated(t, n, &mut phi_basis);
            let phi: f64 = (0..n).map(|i| q[i] * phi_basis[i]).sum();
            let (s, c) = phi.sin_cos();
            x += w * c;
            y += w * s;
            for i in 0..n {
                let b = phi_basis[i];
                jac[(0, i)] -= w * s * b;
                jac[(1, i)] += w * c * b;
                for j in 0..=i {
                    let bb = b * phi_basis[j];
                    hx[(i, j)] -= w * c * bb;
                    hy[(i, j)] -= w * s * bb;
                }
            }
        }
        for i in 0..n {
            for j in 0..i {
                hx[(j, i)] = hx[(i, j)];
                hy[(j, i)] = hy[(i, j)];
            }
        }
        Kinematics {
            tip: [x, y, 0.0],
            jac,
            hess_x: hx,
            hess_y: hy,
        }
    }

    /// Centre line at `samples` + 1 equally spaced arc lengths (non-dimensional): the
    /// integrals of (cos φ, sin φ) by 4-point Gauss–Legendre on each interval (error
    /// O(h⁸ |φ′|⁸), far below drawing accuracy; the tip pose comes from `kinematics`).
    pub fn shape(&self, q: &[f64], samples: usize) -> Vec<[f64; 2]> {
        let n = self.modes;
        let (gx, gw) = crate::math::quadrature::cached(4);
        let mut phi_basis = [0.0; MAX_MODES];
        let mut out = Vec::with_capacity(samples + 1);
        let (mut x, mut y) = (0.0, 0.0);
        out.push([0.0, 0.0]);
        let h = 1.0 / samples as f64;
        for k in 0..samples {
            for (t0, w) in gx.iter().zip(&gw) {
                let t = (k as f64 + t0) * h;
                legendre::integrated(t, n, &mut phi_basis);
                let phi: f64 = (0..n).map(|i| q[i] * phi_basis[i]).sum();
                x += w * h * phi.cos();
                y += w * h * phi.sin();
            }
            out.push([x, y]);
        }
        out
    }
}

impl Discretisation for SmoothCurvature {
    fn name(&self) -> &'static str {
        if self.modes == 1 {
            "cc"
        } else {
            "scm"
        }
    }

    fn dofs(&self) -> usize {
        self.modes
    }

    /// ∇²U = diag(1/(2i + 1)) (eq. 23).
    fn stiffness(&self, i: usize) -> f64 {
        1.0 / (2.0 * i as f64 + 1.0)
    }

    fn kinematics(&self, q: &[f64]) -> Kinematics {
        SmoothCurvature::kinematics(self, q)
    }

    fn shape(&self, q: &[f64]) -> Vec<[f64; 2]> {
        SmoothCurvature::shape(self, q, 64)
    }

    /// ∫₀¹ (1 − s)(cos φ, sin φ) ds, on the tip's quadrature rule.
    fn centroid(&self, q: &[f64]) -> Kinematics {
        self.weighted(q, |t| 1.0 - t)
    }

    /// 256 equal intervals (Simpson's rule: the velocity field is smooth).
    fn mass_points(&self, q: &[f64]) -> (Vec<[f64; 2]>, bool) {
        (SmoothCurvature::shape(self, q, 256), true)
    }

    /// SCM-N is truncated where its highest mode carries more than 5 % of the strain energy
    /// (for the vertical tip load that is α ≈ 7 at N = 3, where the tip error reaches about
    /// 0.1 % of L and grows quickly).
    fn validity(&self, q: &[f64]) -> Option<String> {
        let n = self.modes;
        if n < 2 {
            return None;
        }
        let e: Vec<f64> = (0..n).map(|i| q[i] * q[i] * self.stiffness(i)).collect();
        let total: f64 = e.iter().sum();
        let share = e[n - 1] / total;
        (total > 0.0 && share > 0.05).then(|| {
            format!(
                "SCM-{n} is past its range here: its highest mode holds {:.0}% of the strain energy (more modes would change the shape noticeably)",
                100.0 * share
            )
        })
    }

    /// The 64 equal intervals of `shape`.
    fn shape_arc(&self, _q: &[f64]) -> Vec<f64> {
        (0..=64).map(|k| k as f64 / 64.0).collect()
    }

    /// κ(s) L = Σ qᵢ P̃ᵢ(s/L) (eq. 5).
    fn curvature(&self, q: &[f64], s: f64) -> Option<f64> {
        let mut p = [0.0; MAX_MODES];
        legendre::shifted(s, self.modes, &mut p);
        Some((0..self.modes).map(|i| q[i] * p[i]).sum())
    }

    fn base_moment(&self, q: &[f64]) -> f64 {
        let mut p = [0.0; MAX_MODES];
        legendre::shifted(0.0, self.modes, &mut p);
        (0..self.modes).map(|i| q[i] * p[i]).sum()
    }
}

impl SmoothCurvature {
    /// Total potential V = U − Σ (f·p + m·angle) (eq. 12) with gradient and stiffness
    /// K = ∇²U − Σ fᵀH (eq. 19), non-dimensional loads.
    pub fn potential(&self, q: &[f64], loads: &[TipLoad]) -> Evaluation {
        generalised::potential(self, q, loads)
    }
}
