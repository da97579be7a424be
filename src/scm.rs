//! The smooth curvature model (Odhner & Dollar, paper 001): curvature as N shifted Legendre
//! modes, κ(s) = Σ qᵢ P̃ᵢ(s/L)/L (eq. 5, N = 3 in the paper), tip pose by Gauss–Legendre
//! quadrature of eqs 8–9, analytic Jacobian (eqs 14–16) and Hessian (eqs 20–22), energy
//! U = EI/(2L) Σ qᵢ²/(2i + 1) (eq. 11), equilibrium by stationarity of the total potential
//! (eq. 12) and stiffness K = ∇²U − Σ fᵀH (eq. 19). With one mode it is the
//! constant-curvature model (paper 001, ref. [8]).
//!
//! Internally everything is non-dimensional (L = EI = 1).

use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX};

use crate::error::FlexlabError;
use crate::flexure::Flexure;
use crate::legendre;
use crate::load::{resultant, TipLoad};
use crate::minimize::{self, Evaluation, Options};
use crate::model::{Equilibrium, FlexureModel, Status};
use crate::pose::{dot, rotate, Pose};
use crate::quadrature::Composite;

/// Most modes a smooth curvature model may have.
pub const MAX_MODES: usize = 12;

/// The smooth curvature model with `modes` Legendre modes of curvature.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SmoothCurvature {
    modes: usize,
}

/// Non-dimensional tip kinematics of a smooth-curvature flexure at coordinates q.
#[derive(Debug, Clone)]
pub struct Kinematics {
    /// Tip (x, y, angle) (eqs 7–9), lengths in units of L.
    pub tip: [f64; 3],
    /// ∂(x, y, angle)/∂q, 3 × N (eqs 14–16).
    pub jac: Matrix3xX<f64>,
    /// ∂²x/∂q∂q (eq. 21), N × N.
    pub hess_x: DMatrix<f64>,
    /// ∂²y/∂q∂q (eq. 22), N × N.
    pub hess_y: DMatrix<f64>,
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
    pub fn constant_curvature() -> Self {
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
        let n = self.modes;
        let rule = Self::rule(q);
        let mut phi_basis = [0.0; MAX_MODES];
        let (mut x, mut y) = (0.0, 0.0);
        let mut jac = Matrix3xX::zeros(n);
        let mut hx = DMatrix::zeros(n, n);
        let mut hy = DMatrix::zeros(n, n);
        for (&t, &w) in rule.nodes.iter().zip(&rule.weights) {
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
        jac[(2, 0)] = 1.0;
        Kinematics {
            tip: [x, y, q[0]],
            jac,
            hess_x: hx,
            hess_y: hy,
        }
    }

    /// Centre line at `samples` + 1 equally spaced arc lengths (non-dimensional).
    pub fn shape(&self, q: &[f64], samples: usize) -> Vec<[f64; 2]> {
        let n = self.modes;
        let (gx, gw) = crate::quadrature::cached(6);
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

    /// Total potential V = U − Σ (f·p + m·angle) (eq. 12) with gradient and stiffness
    /// K = ∇²U − Σ fᵀH (eq. 19), non-dimensional loads.
    pub fn potential(&self, q: &[f64], loads: &[TipLoad]) -> Evaluation {
        let n = self.modes;
        let k = self.kinematics(q);
        let theta = q[0];
        let mut value = self.energy(q);
        let mut grad = DVector::from_iterator(n, (0..n).map(|i| q[i] / (2.0 * i as f64 + 1.0)));
        let mut hess = DMatrix::from_diagonal(&DVector::from_iterator(
            n,
            (0..n).map(|i| 1.0 / (2.0 * i as f64 + 1.0)),
        ));
        for l in loads {
            let arm = rotate(theta, l.offset);
            let darm = [-arm[1], arm[0]];
            let p = [k.tip[0] + arm[0], k.tip[1] + arm[1]];
            value -= dot(l.force, p) + l.moment * theta;
            for i in 0..n {
                grad[i] -= l.force[0] * k.jac[(0, i)] + l.force[1] * k.jac[(1, i)];
            }
            grad[0] -= dot(l.force, darm) + l.moment;
            hess -= &k.hess_x * l.force[0] + &k.hess_y * l.force[1];
            // ∂²(R ρ)/∂θ² = −R ρ.
            hess[(0, 0)] += dot(l.force, arm);
        }
        Evaluation { value, grad, hess }
    }

    /// Non-dimensional equilibrium: warm start first, else load continuation from q = 0.
    fn solve_nd(
        &self,
        loads: &[TipLoad],
        warm: Option<&[f64]>,
    ) -> (minimize::Outcome, usize, Option<String>) {
        let opts = Options {
            gtol: 1e-12 * (1.0 + load_size(loads)),
            ..Options::default()
        };
        let mut total = 0;
        if let Some(w) = warm.filter(|w| w.len() == self.modes && w.iter().all(|v| v.is_finite())) {
            let out = self.minimize_at(loads, 1.0, DVector::from_column_slice(w), &opts);
            total += out.iterations;
            if out.converged && out.stable {
                return (out, total, None);
            }
        }
        let mut q = DVector::zeros(self.modes);
        let mut lambda = 0.0;
        let mut dl: f64 = (2.0 / (1.0 + load_size(loads))).min(1.0);
        let mut last = None;
        while lambda < 1.0 {
            let lt = (lambda + dl).min(1.0);
            let out = self.minimize_at(loads, lt, q.clone(), &opts);
            total += out.iterations;
            if out.converged {
                lambda = lt;
                q = out.q.clone();
                last = Some(out);
                dl = (dl * 2.0).min(1.0);
            } else {
                dl *= 0.5;
                if dl < 1e-5 {
                    let msg = format!(
                        "load continuation stalled at {:.1}% of the load",
                        100.0 * lambda
                    );
                    let out = last.unwrap_or(out);
                    return (
                        minimize::Outcome {
                            converged: false,
                            ..out
                        },
                        total,
                        Some(msg),
                    );
                }
            }
        }
        let out = last.expect("continuation reached the full load");
        let msg = (out.step_offs > 0)
            .then(|| "stepped off an unstable equilibrium to a stable one".to_string());
        (out, total, msg)
    }

    fn minimize_at(
        &self,
        loads: &[TipLoad],
        lambda: f64,
        q0: DVector<f64>,
        opts: &Options,
    ) -> minimize::Outcome {
        let scaled: Vec<TipLoad> = loads.iter().map(|l| l.scaled(lambda)).collect();
        let f = |q: &DVector<f64>| self.potential(q.as_slice(), &scaled);
        let side = |q: &DVector<f64>, v: &DVector<f64>| {
            let k = self.kinematics(q.as_slice());
            let d = k.jac.rows(0, 2) * v;
            step_off_score([d[0], d[1]], &scaled)
        };
        minimize::minimize(&f, q0, &side, opts)
    }
}

/// Magnitude of a set of non-dimensional loads (Σ|f|·(1+|ρ|) + |m|).
pub(crate) fn load_size(loads: &[TipLoad]) -> f64 {
    loads
        .iter()
        .map(|l| {
            l.force[0].hypot(l.force[1]) * (1.0 + l.offset[0].hypot(l.offset[1])) + l.moment.abs()
        })
        .sum()
}

/// Score of a step-off direction whose tip displacement is `d` (flexure base frame):
/// positive toward the side of any transverse load (the y component of the total force in
/// the base frame, across the unloaded beam), else toward +y (then +x).
pub(crate) fn step_off_score(d: [f64; 2], loads: &[TipLoad]) -> f64 {
    let fy = resultant(loads, 0.0).force[1];
    if fy != 0.0 && d[1] != 0.0 {
        return fy.signum() * d[1];
    }
    if d[1].abs() > 1e-12 * d[0].abs() {
        d[1]
    } else {
        d[0]
    }
}

impl FlexureModel for SmoothCurvature {
    fn name(&self) -> &'static str {
        if self.modes == 1 {
            "cc"
        } else {
            "scm"
        }
    }

    fn equilibrium(
        &self,
        flexure: &Flexure,
        loads: &[TipLoad],
        warm: Option<&[f64]>,
    ) -> Equilibrium {
        let (l, fs) = (flexure.length(), flexure.force_scale());
        let nd: Vec<TipLoad> = loads.iter().map(|t| t.nondimensional(l, fs)).collect();
        let (out, iterations, message) = self.solve_nd(&nd, warm);
        let q = out.q.as_slice();
        let ev = self.potential(q, &nd);
        let k = self.kinematics(q);
        // Effective tip compliance J K⁻¹ Jᵀ (eq. 24), scaled back to user units.
        let c_nd = match ev.hess.clone().try_inverse() {
            Some(kinv) => &k.jac * kinv * k.jac.transpose(),
            None => Matrix3::from_element(f64::NAN),
        };
        let c = scale_compliance(&c_nd, flexure);
        let mut kappa = [0.0; MAX_MODES];
        legendre::shifted(0.0, self.modes, &mut kappa);
        let kappa0: f64 = (0..self.modes).map(|i| q[i] * kappa[i]).sum();
        let samples = 64;
        Equilibrium {
            status: if out.converged {
                Status::Converged
            } else {
                Status::NotConverged
            },
            stable: out.converged && out.stable,
            message,
            tip: Pose::new(k.tip[0], k.tip[1], k.tip[2]).scaled(l),
            tip_compliance: c,
            energy: self.energy(q) * flexure.moment_scale(),
            base_moment: kappa0 * flexure.moment_scale(),
            shape: self
                .shape(q, samples)
                .into_iter()
                .map(|p| [p[0] * l, p[1] * l])
                .collect(),
            state: q.to_vec(),
            iterations,
        }
    }
}

/// Scale a non-dimensional 3×3 compliance d(x, y, angle)/d(fx, fy, m) to user units:
/// position/force by L³/EI, position/moment and angle/force by L²/EI, angle/moment by L/EI.
pub fn scale_compliance(c: &Matrix3<f64>, flexure: &Flexure) -> Matrix3<f64> {
    let l = flexure.length();
    let ei = flexure.ei();
    let len = [l, l, 1.0];
    let per = [l * l, l * l, l];
    Matrix3::from_fn(|i, j| c[(i, j)] * len[i] * per[j] / ei)
}
