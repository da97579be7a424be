//! The Lobatto IIIa collocation equations, their Jacobian blocks, and the residual estimate.

use nalgebra::DMatrix;

use super::linalg::Blocks;
use super::BvpProblem;

/// Evaluation of the collocation system at one iterate, node-major (n per node/interval).
#[derive(Debug, Clone)]
pub(crate) struct Eval {
    /// f at the nodes (m·n).
    pub f: Vec<f64>,
    /// Cubic-Hermite midpoint values (m − 1)·n.
    pub ymid: Vec<f64>,
    /// f at the midpoints.
    pub fmid: Vec<f64>,
    /// Collocation residuals Φᵢ.
    pub col: Vec<f64>,
    /// Boundary residuals (n + k).
    pub bc: Vec<f64>,
}

impl Eval {
    /// Buffers for `m` nodes.
    pub fn new(n: usize, k: usize, m: usize) -> Self {
        let iv = m.saturating_sub(1);
        Self {
            f: vec![0.0; m * n],
            ymid: vec![0.0; iv * n],
            fmid: vec![0.0; iv * n],
            col: vec![0.0; iv * n],
            bc: vec![0.0; n + k],
        }
    }

    /// The residual vector [Φ₀ … Φ_{m−2}, g] into `res`.
    pub fn residual_vector(&self, res: &mut [f64]) {
        let c = self.col.len();
        res[..c].copy_from_slice(&self.col);
        res[c..c + self.bc.len()].copy_from_slice(&self.bc);
    }

    /// Largest |g|.
    pub fn max_bc(&self) -> f64 {
        self.bc.iter().fold(
            0.0f64,
            |a, &b| {
                if b.is_nan() {
                    f64::NAN
                } else {
                    a.max(b.abs())
                }
            },
        )
    }

    /// Newton's stopping test: |Φᵢ| < tol_rᵢ (1 + |f_mid|) componentwise, |g| < bc_tol.
    pub fn newton_converged(&self, tol_r: &[f64], bc_tol: f64) -> bool {
        let iv = tol_r.len();
        if iv == 0 {
            return false;
        }
        let n = self.col.len() / iv;
        let col_ok = (0..iv).all(|i| {
            (0..n)
                .all(|c| self.col[i * n + c].abs() < tol_r[i] * (1.0 + self.fmid[i * n + c].abs()))
        });
        col_ok && self.bc.iter().all(|g| g.abs() < bc_tol)
    }
}

/// Value and/or derivative at `t` of the cubic Hermite interpolant on [x0, x1] with values
/// y0, y1 and slopes f0, f1.
#[allow(clippy::too_many_arguments)]
pub(crate) fn hermite(
    x0: f64,
    x1: f64,
    y0: &[f64],
    y1: &[f64],
    f0: &[f64],
    f1: &[f64],
    t: f64,
    value: Option<&mut [f64]>,
    derivative: Option<&mut [f64]>,
) {
    let h = x1 - x0;
    let s = (t - x0) / h;
    let (s2, s3) = (s * s, s * s * s);
    if let Some(v) = value {
        let (h00, h10, h01, h11) = (
            2.0 * s3 - 3.0 * s2 + 1.0,
            s3 - 2.0 * s2 + s,
            -2.0 * s3 + 3.0 * s2,
            s3 - s2,
        );
        for c in 0..v.len() {
            v[c] = h00 * y0[c] + h * (h10 * f0[c] + h11 * f1[c]) + h01 * y1[c];
        }
    }
    if let Some(d) = derivative {
        let (d00, d10, d01, d11) = (
            (6.0 * s2 - 6.0 * s) / h,
            3.0 * s2 - 4.0 * s + 1.0,
            (-6.0 * s2 + 6.0 * s) / h,
            3.0 * s2 - 2.0 * s,
        );
        for c in 0..d.len() {
            d[c] = d00 * y0[c] + d10 * f0[c] + d01 * y1[c] + d11 * f1[c];
        }
    }
}

/// The problem with its scratch buffers and the memory of which derivatives are analytic.
pub(crate) struct Ctx<'a, P: ?Sized> {
    problem: &'a P,
    /// State dimension.
    pub n: usize,
    /// Parameter count.
    pub k: usize,
    analytic_rhs: Option<bool>,
    analytic_bc: Option<bool>,
    dfdy: DMatrix<f64>,
    dfdp: DMatrix<f64>,
    dga: DMatrix<f64>,
    dgb: DMatrix<f64>,
    dgp: DMatrix<f64>,
    tmp_y: Vec<f64>,
    tmp_p: Vec<f64>,
    tmp_f: Vec<f64>,
    tmp_g: Vec<f64>,
}

/// √ε, the forward-difference step scale.
const FD: f64 = 1.490_116_119_384_765_6e-8;

impl<'a, P: BvpProblem + ?Sized> Ctx<'a, P> {
    pub fn new(problem: &'a P) -> Self {
        let (n, k) = (problem.n(), problem.k());
        Self {
            problem,
            n,
            k,
            analytic_rhs: None,
            analytic_bc: None,
            dfdy: DMatrix::zeros(n, n),
            dfdp: DMatrix::zeros(n, k),
            dga: DMatrix::zeros(n + k, n),
            dgb: DMatrix::zeros(n + k, n),
            dgp: DMatrix::zeros(n + k, k),
            tmp_y: vec![0.0; n],
            tmp_p: vec![0.0; k],
            tmp_f: vec![0.0; n],
            tmp_g: vec![0.0; n + k],
        }
    }

    /// Evaluate f, the midpoints, Φ and g at (`y`, `p`) on mesh `x` into `ev`; false when
    /// anything is not finite.
    pub fn evaluate(&mut self, x: &[f64], y: &[f64], p: &[f64], ev: &mut Eval) -> bool {
        let n = self.n;
        let m = x.len();
        for j in 0..m {
            self.problem.rhs(
                x[j],
                &y[j * n..(j + 1) * n],
                p,
                &mut ev.f[j * n..(j + 1) * n],
            );
        }
        if !ev.f.iter().all(|v| v.is_finite()) {
            return false;
        }
        for i in 0..m - 1 {
            let h = x[i + 1] - x[i];
            for c in 0..n {
                let (y0, y1) = (y[i * n + c], y[(i + 1) * n + c]);
                let (f0, f1) = (ev.f[i * n + c], ev.f[(i + 1) * n + c]);
                ev.ymid[i * n + c] = 0.5 * (y0 + y1) - 0.125 * h * (f1 - f0);
            }
            self.problem.rhs(
                x[i] + 0.5 * h,
                &ev.ymid[i * n..(i + 1) * n],
                p,
                &mut ev.fmid[i * n..(i + 1) * n],
            );
            for c in 0..n {
                let (y0, y1) = (y[i * n + c], y[(i + 1) * n + c]);
                let (f0, f1) = (ev.f[i * n + c], ev.f[(i + 1) * n + c]);
                ev.col[i * n + c] = y1 - y0 - h / 6.0 * (f0 + 4.0 * ev.fmid[i * n + c] + f1);
            }
        }
        self.problem
            .bc(&y[..n], &y[(m - 1) * n..m * n], p, &mut ev.bc);
        ev.fmid
            .iter()
            .chain(&ev.col)
            .chain(&ev.bc)
            .all(|v| v.is_finite())
    }

    /// ∂f/∂y (row-major n × n into `jy`) and ∂f/∂p (n × k into `jp`) at (x, y, p), where
    /// f(x, y, p) = `f0`.
    fn rhs_derivatives(
        &mut self,
        x: f64,
        y: &[f64],
        p: &[f64],
        f0: &[f64],
        jy: &mut [f64],
        jp: &mut [f64],
    ) {
        let (n, k) = (self.n, self.k);
        if self.analytic_rhs != Some(false) {
            self.dfdy.fill(0.0);
            self.dfdp.fill(0.0);
            let ok = self
                .problem
                .rhs_jacobian(x, y, p, &mut self.dfdy, &mut self.dfdp);
            if ok {
                self.analytic_rhs = Some(true);
                for r in 0..n {
                    for c in 0..n {
                        jy[r * n + c] = self.dfdy[(r, c)];
                    }
                    for c in 0..k {
                        jp[r * k + c] = self.dfdp[(r, c)];
                    }
                }
                return;
            }
            self.analytic_rhs = Some(false);
        }
        self.tmp_y.copy_from_slice(y);
        for c in 0..n {
            let step = FD * (1.0 + y[c].abs());
            self.tmp_y[c] = y[c] + step;
            let dh = self.tmp_y[c] - y[c];
            self.problem.rhs(x, &self.tmp_y, p, &mut self.tmp_f);
            for r in 0..n {
                jy[r * n + c] = (self.tmp_f[r] - f0[r]) / dh;
            }
            self.tmp_y[c] = y[c];
        }
        self.tmp_p.copy_from_slice(p);
        for c in 0..k {
            let step = FD * (1.0 + p[c].abs());
            self.tmp_p[c] = p[c] + step;
            let dh = self.tmp_p[c] - p[c];
            self.problem.rhs(x, y, &self.tmp_p, &mut self.tmp_f);
            for r in 0..n {
                jp[r * k + c] = (self.tmp_f[r] - f0[r]) / dh;
            }
            self.tmp_p[c] = p[c];
        }
    }

    /// Boundary derivatives into `bl.ca`, `bl.cb`, `bl.cp`, where g(ya, yb, p) = `g0`.
    fn bc_derivatives(&mut self, ya: &[f64], yb: &[f64], p: &[f64], g0: &[f64], bl: &mut Blocks) {
        let (n, k) = (self.n, self.k);
        let rows = n + k;
        if self.analytic_bc != Some(false) {
            self.dga.fill(0.0);
            self.dgb.fill(0.0);
            self.dgp.fill(0.0);
            let ok =
                self.problem
                    .bc_jacobian(ya, yb, p, &mut self.dga, &mut self.dgb, &mut self.dgp);
            if ok {
                self.analytic_bc = Some(true);
                for r in 0..rows {
                    for c in 0..n {
                        bl.ca[r * n + c] = self.dga[(r, c)];
                        bl.cb[r * n + c] = self.dgb[(r, c)];
                    }
                    for c in 0..k {
                        bl.cp[r * k + c] = self.dgp[(r, c)];
                    }
                }
                return;
            }
            self.analytic_bc = Some(false);
        }
        let mut ya_t = ya.to_vec();
        for c in 0..n {
            let step = FD * (1.0 + ya[c].abs());
            ya_t[c] = ya[c] + step;
            let dh = ya_t[c] - ya[c];
            self.problem.bc(&ya_t, yb, p, &mut self.tmp_g);
            for r in 0..rows {
                bl.ca[r * n + c] = (self.tmp_g[r] - g0[r]) / dh;
            }
            ya_t[c] = ya[c];
        }
        let mut yb_t = yb.to_vec();
        for c in 0..n {
            let step = FD * (1.0 + yb[c].abs());
            yb_t[c] = yb[c] + step;
            let dh = yb_t[c] - yb[c];
            self.problem.bc(ya, &yb_t, p, &mut self.tmp_g);
            for r in 0..rows {
                bl.cb[r * n + c] = (self.tmp_g[r] - g0[r]) / dh;
            }
            yb_t[c] = yb[c];
        }
        self.tmp_p.copy_from_slice(p);
        for c in 0..k {
            let step = FD * (1.0 + p[c].abs());
            self.tmp_p[c] = p[c] + step;
            let dh = self.tmp_p[c] - p[c];
            self.problem.bc(ya, yb, &self.tmp_p, &mut self.tmp_g);
            for r in 0..rows {
                bl.cp[r * k + c] = (self.tmp_g[r] - g0[r]) / dh;
            }
            self.tmp_p[c] = p[c];
        }
    }

    /// The Jacobian blocks of the collocation system at the iterate evaluated in `ev`:
    ///
    /// ```text
    ///   ∂Φᵢ/∂yᵢ   = −I − h/6 (Jᵢ + 2J_mid) − h²/12 J_mid Jᵢ,
    ///   ∂Φᵢ/∂yᵢ₊₁ =  I − h/6 (Jᵢ₊₁ + 2J_mid) + h²/12 J_mid Jᵢ₊₁,
    ///   ∂Φᵢ/∂p    = −h/6 (Pᵢ + Pᵢ₊₁ + 4 (P_mid + h/8 J_mid (Pᵢ − Pᵢ₊₁))),
    /// ```
    ///
    /// with J = ∂f/∂y, P = ∂f/∂p at the nodes and midpoints.
    pub fn jacobian(&mut self, x: &[f64], y: &[f64], p: &[f64], ev: &Eval, bl: &mut Blocks) {
        let (n, k) = (self.n, self.k);
        let m = x.len();
        let (nn, nk) = (n * n, n * k);
        let mut jn = vec![0.0; m * nn];
        let mut pn = vec![0.0; m * nk];
        for j in 0..m {
            let (jy, jp) = (&mut jn[j * nn..(j + 1) * nn], &mut pn[j * nk..(j + 1) * nk]);
            self.rhs_derivatives(
                x[j],
                &y[j * n..(j + 1) * n],
                p,
                &ev.f[j * n..(j + 1) * n],
                jy,
                jp,
            );
        }
        let mut jm = vec![0.0; nn];
        let mut pm = vec![0.0; nk];
        for i in 0..m - 1 {
            let h = x[i + 1] - x[i];
            self.rhs_derivatives(
                x[i] + 0.5 * h,
                &ev.ymid[i * n..(i + 1) * n],
                p,
                &ev.fmid[i * n..(i + 1) * n],
                &mut jm,
                &mut pm,
            );
            let j0 = &jn[i * nn..(i + 1) * nn];
            let j1 = &jn[(i + 1) * nn..(i + 2) * nn];
            let a = &mut bl.a[i * nn..(i + 1) * nn];
            let b = &mut bl.b[i * nn..(i + 1) * nn];
            for r in 0..n {
                for c in 0..n {
                    let (mut t0, mut t1) = (0.0, 0.0);
                    for q in 0..n {
                        t0 += jm[r * n + q] * j0[q * n + c];
                        t1 += jm[r * n + q] * j1[q * n + c];
                    }
                    let id = if r == c { 1.0 } else { 0.0 };
                    a[r * n + c] =
                        -id - h / 6.0 * (j0[r * n + c] + 2.0 * jm[r * n + c]) - h * h / 12.0 * t0;
                    b[r * n + c] =
                        id - h / 6.0 * (j1[r * n + c] + 2.0 * jm[r * n + c]) + h * h / 12.0 * t1;
                }
            }
            if k > 0 {
                let p0 = &pn[i * nk..(i + 1) * nk];
                let p1 = &pn[(i + 1) * nk..(i + 2) * nk];
                let pb = &mut bl.p[i * nk..(i + 1) * nk];
                for r in 0..n {
                    for c in 0..k {
                        let mut t = 0.0;
                        for q in 0..n {
                            t += jm[r * n + q] * (p0[q * k + c] - p1[q * k + c]);
                        }
                        let mid = pm[r * k + c] + 0.125 * h * t;
                        pb[r * k + c] = -h / 6.0 * (p0[r * k + c] + p1[r * k + c] + 4.0 * mid);
                    }
                }
            }
        }
        let ya = y[..n].to_vec();
        let yb = y[(m - 1) * n..m * n].to_vec();
        self.bc_derivatives(&ya, &yb, p, &ev.bc, bl);
    }

    /// Relative rms residual of each interval by 5-point Lobatto quadrature.
    pub fn rms_residuals(&mut self, x: &[f64], y: &[f64], p: &[f64], ev: &Eval) -> Vec<f64> {
        let n = self.n;
        let m = x.len();
        let off = 0.5 * (3.0f64 / 7.0).sqrt();
        let mut out = vec![0.0; m - 1];
        let mut ys = vec![0.0; n];
        let mut ds = vec![0.0; n];
        let mut fs = vec![0.0; n];
        for i in 0..m - 1 {
            let h = x[i + 1] - x[i];
            let mid = x[i] + 0.5 * h;
            let mut s_mid = 0.0;
            for c in 0..n {
                let r = 1.5 * ev.col[i * n + c] / h / (1.0 + ev.fmid[i * n + c].abs());
                s_mid += r * r;
            }
            let mut s_side = 0.0;
            for sign in [-1.0, 1.0] {
                let t = mid + sign * off * h;
                hermite(
                    x[i],
                    x[i + 1],
                    &y[i * n..(i + 1) * n],
                    &y[(i + 1) * n..(i + 2) * n],
                    &ev.f[i * n..(i + 1) * n],
                    &ev.f[(i + 1) * n..(i + 2) * n],
                    t,
                    Some(&mut ys),
                    Some(&mut ds),
                );
                self.problem.rhs(t, &ys, p, &mut fs);
                for c in 0..n {
                    let r = (ds[c] - fs[c]) / (1.0 + fs[c].abs());
                    s_side += r * r;
                }
            }
            // Lobatto weights on [−1, 1]: 1/10, 49/90, 32/45, 49/90, 1/10; halved for the mean.
            out[i] = (0.5 * (32.0 / 45.0 * s_mid + 49.0 / 90.0 * s_side)).sqrt();
        }
        out
    }
}
