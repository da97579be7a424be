//! A collocation solver for two-point boundary-value problems with unknown parameters
//! (the class of MATLAB's `bvp4c` and SciPy's `solve_bvp`):
//!
//! ```text
//!   y′(x) = f(x, y, p),   a ≤ x ≤ b,   y ∈ ℝⁿ, p ∈ ℝᵏ,
//!   g(y(a), y(b), p) = 0  (n + k conditions).
//! ```
//!
//! **Discretisation.** The solution is sought as a C¹ piecewise cubic S on a mesh
//! a = x₀ < … < x_{m−1} = b that satisfies the ODE at the nodes and at the interval midpoints:
//! the 3-stage Lobatto IIIa scheme (Simpson's rule with a cubic-Hermite midpoint), of order 4.
//! On interval i (h = xᵢ₊₁ − xᵢ)
//!
//! ```text
//!   y_mid = (yᵢ + yᵢ₊₁)/2 − h/8 (fᵢ₊₁ − fᵢ),
//!   Φᵢ    = yᵢ₊₁ − yᵢ − h/6 (fᵢ + 4 f(x_mid, y_mid, p) + fᵢ₊₁) = 0.
//! ```
//!
//! **Error control** is on the residual r(x) = S′(x) − f(x, S(x), p), relative to 1 + |f|,
//! whose root-mean-square over each interval is estimated by 5-point Lobatto quadrature
//! (r vanishes at the nodes; at the midpoint r = 1.5 Φᵢ/h; the two inner Lobatto points
//! x_mid ± (h/2)√(3/7) cost two evaluations of f). An interval whose rms residual exceeds
//! `tol` gets one new node (two, at thirds, if it exceeds 100·`tol`). Runs of up to four
//! intervals whose residual, extrapolated with the O(h³) law to the merged length, stays
//! below `coarsen_ratio`·`tol` are merged (**coarsening**; SciPy has none). Should a merged
//! interval later need refinement, coarsening is switched off for the rest of the solve, so
//! refinement and coarsening cannot cycle. Interpolated values are carried to the new mesh
//! by the cubic S.
//!
//! **Nonlinear solve.** On each mesh the collocation equations are solved by a damped
//! Newton method with the affine-invariant natural-level test of Deuflhard (as in Ascher,
//! Mattheij & Russell): a step Δ = J⁻¹F is accepted at length α when
//! ‖J⁻¹F(y − αΔ)‖² < (1 − 2ασ)‖Δ‖² (σ = 0.2), halving α up to four times. After a full step
//! the factorised Jacobian is reused for the next (simplified Newton) step, whose
//! right-hand side was computed by that very test; a damped step forces a fresh Jacobian.
//! At most `max_jacobians` Jacobians and `max_newton_iterations` steps are spent per mesh,
//! since it is usually cheaper to refine and start over. Newton stops when every
//! collocation residual is below 5 % of the tolerance on the midpoint residual and every
//! boundary residual below `bc_tol`.
//!
//! **Linear algebra.** The collocation Jacobian is block-bidiagonal with boundary rows and
//! parameter columns; it is factorised in O(m·n³) by stabilised condensation with Householder
//! reflections (see the private `linalg` module), never as a dense (m·n)² matrix.
//! Derivatives of f and g are analytic when the problem supplies them
//! ([`BvpProblem::rhs_jacobian`], [`BvpProblem::bc_jacobian`]) and forward differences
//! otherwise.
//!
//! **Outcome.** [`solve_bvp`] never panics on user data: invalid input, a singular
//! Jacobian, a node limit or non-finite values are reported in [`BvpSolution::status`]
//! together with the last iterate. [`solve_bvp_from`] warm-starts from a previous solution
//! (its mesh, values and parameters), e.g. along a parameter continuation.
//!
//! Units: x, y and p are in whatever units the problem uses; tolerances are relative
//! (residuals are scaled by 1 + |f| componentwise), so a well-scaled (e.g. non-dimensional)
//! problem is advisable.
//!
//! ```
//! use flexlab::math::bvp::{solve_bvp, BvpOptions, ClosureProblem};
//! // y'' = −y, y(0) = 0, y(π/2) = 1  →  y = sin x.
//! let problem = ClosureProblem::new(
//!     2,
//!     0,
//!     |_x, y, _p, f| {
//!         f[0] = y[1];
//!         f[1] = -y[0];
//!     },
//!     |ya, yb, _p, g| {
//!         g[0] = ya[0];
//!         g[1] = yb[0] - 1.0;
//!     },
//! );
//! let x: Vec<f64> = (0..5).map(|i| i as f64 * std::f64::consts::FRAC_PI_8).collect();
//! let y = vec![vec![0.0, 0.0]; x.len()];
//! let sol = solve_bvp(&problem, &x, &y, &[], &BvpOptions::default());
//! assert!(sol.converged());
//! assert!((sol.sample(0.5)[0] - 0.5f64.sin()).abs() < 1e-6);
//! ```
//!
//! References: J. Kierzenka & L. F. Shampine, "A BVP solver based on residual control and
//! the MATLAB PSE", ACM TOMS 27 (2001) 299–316; U. Ascher, R. Mattheij & R. Russell,
//! *Numerical Solution of Boundary Value Problems for ODEs* (SIAM 1995); S. J. Wright,
//! "Stable parallel algorithms for two-point boundary value problems", SIAM J. Sci. Stat.
//! Comput. 13 (1992) 742–764.

mod collocation;

mod linalg;

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use collocation::{Ctx, Eval};
use linalg::{Blocks, Factor, FactorError};

/// A two-point boundary-value problem y′ = f(x, y, p), g(y(a), y(b), p) = 0.
///
/// Jacobian hooks return `false` (the default) to ask for forward-difference derivatives.
/// Their output matrices are zeroed before each call, so only non-zeros need writing.
pub trait BvpProblem {
    /// State dimension n (≥ 1).
    fn n(&self) -> usize;

    /// Number k of unknown parameters (default 0).
    fn k(&self) -> usize {
        0
    }

    /// Right-hand side f(x, y, p) into `dydx` (length n).
    fn rhs(&self, x: f64, y: &[f64], p: &[f64], dydx: &mut [f64]);

    /// Boundary residuals g(y(a), y(b), p) into `residual` (length n + k).
    fn bc(&self, ya: &[f64], yb: &[f64], p: &[f64], residual: &mut [f64]);

    /// Analytic ∂f/∂y (n × n) and ∂f/∂p (n × k); return `false` for finite differences.
    fn rhs_jacobian(
        &self,
        _x: f64,
        _y: &[f64],
        _p: &[f64],
        _dfdy: &mut DMatrix<f64>,
        _dfdp: &mut DMatrix<f64>,
    ) -> bool {
        false
    }

    /// Analytic ∂g/∂y(a), ∂g/∂y(b) ((n + k) × n each) and ∂g/∂p ((n + k) × k); return
    /// `false` for finite differences.
    fn bc_jacobian(
        &self,
        _ya: &[f64],
        _yb: &[f64],
        _p: &[f64],
        _dga: &mut DMatrix<f64>,
        _dgb: &mut DMatrix<f64>,
        _dgp: &mut DMatrix<f64>,
    ) -> bool {
        false
    }
}

/// A [`BvpProblem`] from two closures (derivatives by finite differences).
pub struct ClosureProblem<F, G> {
    n: usize,
    k: usize,
    rhs: F,
    bc: G,
}

impl<F, G> ClosureProblem<F, G>
where
    F: Fn(f64, &[f64], &[f64], &mut [f64]),
    G: Fn(&[f64], &[f64], &[f64], &mut [f64]),
{
    /// A problem of state dimension `n` with `k` unknown parameters, right-hand side
    /// `rhs(x, y, p, dydx)` and boundary residuals `bc(ya, yb, p, residual)` (n + k of them).
    pub fn new(n: usize, k: usize, rhs: F, bc: G) -> Self {
        Self { n, k, rhs, bc }
    }
}

impl<F, G> BvpProblem for ClosureProblem<F, G>
where
    F: Fn(f64, &[f64], &[f64], &mut [f64]),
    G: Fn(&[f64], &[f64], &[f64], &mut [f64]),
{
    fn n(&self) -> usize {
        self.n
    }
    fn k(&self) -> usize {
        self.k
    }
    fn rhs(&self, x: f64, y: &[f64], p: &[f64], dydx: &mut [f64]) {
        (self.rhs)(x, y, p, dydx)
    }
    fn bc(&self, ya: &[f64], yb: &[f64], p: &[f64], residual: &mut [f64]) {
        (self.bc)(ya, yb, p, residual)
    }
}

/// Settings of [`solve_bvp`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BvpOptions {
    /// Tolerance on the rms residual ‖(S′ − f)/(1 + |f|)‖ of every interval (clamped to at
    /// least 100 ε). The global error is typically of the order of `tol` or smaller.
    pub tol: f64,
    /// Tolerance on the absolute boundary residuals |g|.
    pub bc_tol: f64,
    /// Largest mesh allowed; exceeding it stops with [`BvpStatus::NodeLimit`].
    pub max_nodes: usize,
    /// Most mesh passes (Newton solve + error estimate + mesh change).
    pub max_iterations: usize,
    /// Most Newton steps per mesh.
    pub max_newton_iterations: usize,
    /// Most Jacobian evaluations and factorisations per mesh.
    pub max_jacobians: usize,
    /// Remove nodes where the residual is far below `tol`.
    pub coarsen: bool,
    /// Merge intervals when their residual, extrapolated to the merged length by the
    /// O(h³) law, stays below `coarsen_ratio`·`tol` (0 < ratio < 1).
    pub coarsen_ratio: f64,
}

impl Default for BvpOptions {
    fn default() -> Self {
        Self {
            tol: 1e-6,
            bc_tol: 1e-9,
            max_nodes: 5000,
            max_iterations: 60,
            max_newton_iterations: 8,
            max_jacobians: 4,
            coarsen: true,
            coarsen_ratio: 0.1,
        }
    }
}

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BvpStatus {
    /// The residual met `tol` on every interval and the boundary residuals met `bc_tol`.
    Converged,
    /// Meeting the tolerance needs more than `max_nodes` nodes.
    NodeLimit,
    /// The collocation Jacobian is singular to working precision.
    SingularJacobian,
    /// `max_iterations` mesh passes did not suffice, or f or g returned non-finite values.
    NotConverged,
    /// The mesh, guess, parameters or options are invalid (see the message).
    InvalidInput,
}

/// The result of [`solve_bvp`]: the last iterate on the last mesh, with its diagnostics.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BvpSolution {
    /// How the solve ended.
    pub status: BvpStatus,
    /// Why, when it did not converge.
    pub message: Option<String>,
    /// Mesh nodes.
    pub x: Vec<f64>,
    /// Solution values, `y[j]` at `x[j]`.
    pub y: Vec<Vec<f64>>,
    /// Derivatives `f(x[j], y[j], p)`, the slopes of the cubic interpolant.
    pub yp: Vec<Vec<f64>>,
    /// Unknown parameters.
    pub p: Vec<f64>,
    /// Relative rms residual of each interval.
    pub rms_residuals: Vec<f64>,
    /// Largest of `rms_residuals`.
    pub max_rms_residual: f64,
    /// Largest absolute boundary residual.
    pub max_bc_residual: f64,
    /// Newton steps in total.
    pub iterations: usize,
    /// Jacobian evaluations (and factorisations) in total.
    pub jacobian_evaluations: usize,
    /// Mesh passes.
    pub mesh_passes: usize,
    /// Nodes inserted by refinement, in total.
    pub nodes_added: usize,
    /// Nodes removed by coarsening, in total.
    pub nodes_removed: usize,
}

impl BvpSolution {
    /// Did the solve converge.
    pub fn converged(&self) -> bool {
        self.status == BvpStatus::Converged
    }

    /// Number of mesh nodes.
    pub fn nodes(&self) -> usize {
        self.x.len()
    }

    /// The C¹ cubic-Hermite interpolant at `x` (extrapolated beyond the ends). NaNs when the
    /// solution holds no data (invalid input).
    pub fn sample(&self, x: f64) -> Vec<f64> {
        self.sample_with(x, false)
    }

    /// Derivative of the interpolant at `x`.
    pub fn sample_derivative(&self, x: f64) -> Vec<f64> {
        self.sample_with(x, true)
    }

    fn sample_with(&self, x: f64, derivative: bool) -> Vec<f64> {
        let m = self.x.len();
        let n = self.y.first().map_or(0, |v| v.len());
        let ok = m >= 2
            && self.y.len() == m
            && self.yp.len() == m
            && self.y.iter().chain(&self.yp).all(|v| v.len() == n);
        if !ok || x.is_nan() {
            return vec![f64::NAN; n];
        }
        let i = interval_of(&self.x, x);
        let mut out = vec![0.0; n];
        let (value, slope) = if derivative {
            (None, Some(out.as_mut_slice()))
        } else {
            (Some(out.as_mut_slice()), None)
        };
        collocation::hermite(
            self.x[i],
            self.x[i + 1],
            &self.y[i],
            &self.y[i + 1],
            &self.yp[i],
            &self.yp[i + 1],
            x,
            value,
            slope,
        );
        out
    }
}

/// Index i of the interval [x[i], x[i+1]] holding `t` (clamped to the end intervals).
fn interval_of(x: &[f64], t: f64) -> usize {
    let m = x.len();
    let j = x.partition_point(|&v| v <= t);
    j.clamp(1, m - 1) - 1
}

/// A guess on the mesh `x` from a function of x.
pub fn guess_from_fn(x: &[f64], f: impl Fn(f64) -> Vec<f64>) -> Vec<Vec<f64>> {
    x.iter().map(|&t| f(t)).collect()
}

/// Solve `problem` warm-started from `previous` (its mesh, values and parameters), e.g.
/// after a small change of the problem's data.
pub fn solve_bvp_from<P: BvpProblem + ?Sized>(
    problem: &P,
    previous: &BvpSolution,
    opts: &BvpOptions,
) -> BvpSolution {
    solve_bvp(problem, &previous.x, &previous.y, &previous.p, opts)
}

/// Solve `problem` from the guess `y` (`y[j]`, of length n, at node `x[j]`; `x` strictly
/// increasing, at least two nodes) and parameters `p` (length k).
pub fn solve_bvp<P: BvpProblem + ?Sized>(
    problem: &P,
    x: &[f64],
    y: &[Vec<f64>],
    p: &[f64],
    opts: &BvpOptions,
) -> BvpSolution {
    let n = problem.n();
    let k = problem.k();
    if let Err(msg) = validate(n, k, x, y, p, opts) {
        return BvpSolution {
            status: BvpStatus::InvalidInput,
            message: Some(msg),
            x: x.to_vec(),
            y: y.to_vec(),
            yp: Vec::new(),
            p: p.to_vec(),
            rms_residuals: Vec::new(),
            max_rms_residual: f64::NAN,
            max_bc_residual: f64::NAN,
            iterations: 0,
            jacobian_evaluations: 0,
            mesh_passes: 0,
            nodes_added: 0,
            nodes_removed: 0,
        };
    }
    Solver::new(problem, opts).run(x.to_vec(), y.concat(), p.to_vec())
}

fn validate(
    n: usize,
    k: usize,
    x: &[f64],
    y: &[Vec<f64>],
    p: &[f64],
    opts: &BvpOptions,
) -> Result<(), String> {
    if n == 0 {
        return Err("the state dimension n must be at least 1".into());
    }
    if x.len() < 2 {
        return Err("the mesh needs at least two nodes".into());
    }
    if !x.iter().all(|v| v.is_finite()) || x.windows(2).any(|w| w[1] <= w[0]) {
        return Err("the mesh must be finite and strictly increasing".into());
    }
    if y.len() != x.len() || y.iter().any(|v| v.len() != n) {
        return Err(format!(
            "the guess must hold {} vectors of length {n}",
            x.len()
        ));
    }
    if !y.iter().flatten().all(|v| v.is_finite()) {
        return Err("the guess holds non-finite values".into());
    }
    if p.len() != k {
        return Err(format!("expected {k} parameters, got {}", p.len()));
    }
    if !p.iter().all(|v| v.is_finite()) {
        return Err("the parameters hold non-finite values".into());
    }
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !positive(opts.tol) || !positive(opts.bc_tol) {
        return Err("tol and bc_tol must be positive and finite".into());
    }
    if opts.coarsen && !(opts.coarsen_ratio > 0.0 && opts.coarsen_ratio < 1.0) {
        return Err("coarsen_ratio must lie in (0, 1)".into());
    }
    if opts.max_iterations == 0 || opts.max_newton_iterations == 0 || opts.max_jacobians == 0 {
        return Err("iteration limits must be at least 1".into());
    }
    if x.len() > opts.max_nodes {
        return Err(format!(
            "the initial mesh has {} nodes, more than max_nodes = {}",
            x.len(),
            opts.max_nodes
        ));
    }
    Ok(())
}

/// Outcome of the Newton iteration on one mesh.
struct NewtonOutcome {
    converged: bool,
    failure: Option<FactorError>,
}

/// Armijo constant of the natural-level test.
const SIGMA: f64 = 0.2;
/// Step reduction factor.
const TAU: f64 = 0.5;
/// Step reductions per Newton step.
const TRIALS: usize = 4;
/// Newton stops at this fraction of the tolerance on the midpoint residual.
const NEWTON_FRACTION: f64 = 5e-2;
/// Most nodes inserted into one interval per pass.
const MAX_INSERT: usize = 7;
/// Most intervals merged into one per pass.
const MAX_MERGE: usize = 4;

struct Solver<'a, P: ?Sized> {
    ctx: Ctx<'a, P>,
    opts: BvpOptions,
    tol: f64,
    iterations: usize,
    jacobians: usize,
}

impl<'a, P: BvpProblem + ?Sized> Solver<'a, P> {
    fn new(problem: &'a P, opts: &BvpOptions) -> Self {
        Self {
            ctx: Ctx::new(problem),
            opts: *opts,
            tol: opts.tol.max(100.0 * f64::EPSILON),
            iterations: 0,
            jacobians: 0,
        }
    }

    fn run(mut self, mut x: Vec<f64>, mut y: Vec<f64>, mut p: Vec<f64>) -> BvpSolution {
        let (n, k) = (self.ctx.n, self.ctx.k);
        let mut ev = Eval::new(n, k, x.len());
        let mut merged = vec![false; x.len() - 1];
        let mut coarsen_on = self.opts.coarsen;
        let (mut added_total, mut removed_total) = (0, 0);
        let status;
        let mut message = None;
        let mut rms = vec![f64::NAN; x.len() - 1];
        let mut passes = 0;

        if !self.ctx.evaluate(&x, &y, &p, &mut ev) {
            return self.finish(
                BvpStatus::NotConverged,
                Some("f or g is not finite at the initial guess".into()),
                x,
                y,
                p,
                &ev,
                rms,
                (0, 0, 0),
            );
        }

        loop {
            passes += 1;
            let out = self.newton(&x, &mut y, &mut p, &mut ev);
            if out.failure.is_some() {
                // Diagnostics of the last accepted iterate (on this mesh).
                rms = self.ctx.rms_residuals(&x, &y, &p, &ev);
            }
            match out.failure {
                Some(FactorError::Singular) => {
                    status = BvpStatus::SingularJacobian;
                    message = Some("the collocation Jacobian is singular".into());
                    break;
                }
                Some(FactorError::NonFinite) => {
                    status = BvpStatus::NotConverged;
                    message = Some("f, g or their derivatives became non-finite".into());
                    break;
                }
                None => {}
            }
            rms = self.ctx.rms_residuals(&x, &y, &p, &ev);
            if !rms.iter().all(|r| r.is_finite()) {
                status = BvpStatus::NotConverged;
                message = Some("the residual estimate is not finite".into());
                break;
            }
            let refine: Vec<bool> = rms.iter().map(|&r| r > self.tol).collect();
            if merged.iter().zip(&refine).any(|(&a, &b)| a && b) {
                coarsen_on = false;
            }
            let bc_ok = ev.max_bc() <= self.opts.bc_tol;
            let ratio = (coarsen_on && out.converged).then_some(self.opts.coarsen_ratio);
            let mut plan = plan_mesh(&x, &rms, &refine, self.tol, out.converged, ratio);
            if out.converged && x.len() + plan.added - plan.removed > self.opts.max_nodes {
                // Near the node limit refine as sparingly as SciPy does before giving up.
                plan = plan_mesh(&x, &rms, &refine, self.tol, false, ratio);
            }
            if plan.added == 0 && bc_ok && (plan.removed == 0 || passes >= self.opts.max_iterations)
            {
                status = BvpStatus::Converged;
                break;
            }
            if passes >= self.opts.max_iterations {
                status = BvpStatus::NotConverged;
                message = Some(format!(
                    "no convergence in {} mesh passes (max rms residual {:.2e}, max bc residual {:.2e})",
                    passes,
                    rms.iter().fold(0.0f64, |a, &b| a.max(b)),
                    ev.max_bc()
                ));
                break;
            }
            if plan.added == 0 && plan.removed == 0 {
                // Residuals fine but the boundary conditions are not met yet: iterate on.
                continue;
            }
            let m_new = x.len() + plan.added - plan.removed;
            if m_new > self.opts.max_nodes {
                status = BvpStatus::NodeLimit;
                message = Some(format!(
                    "the tolerance needs more than max_nodes = {} nodes{}",
                    self.opts.max_nodes,
                    if out.converged {
                        ""
                    } else {
                        " (Newton had not converged on the last mesh: is there a solution near the guess?)"
                    }
                ));
                break;
            }
            let (xn, yn, mn) = apply_plan(&x, &y, &ev.f, n, &plan);
            added_total += plan.added;
            removed_total += plan.removed;
            x = xn;
            y = yn;
            merged = mn;
            rms = vec![f64::NAN; x.len() - 1];
            ev = Eval::new(n, k, x.len());
            if !self.ctx.evaluate(&x, &y, &p, &mut ev) {
                status = BvpStatus::NotConverged;
                message = Some("f or g is not finite on the new mesh".into());
                break;
            }
        }
        self.finish(
            status,
            message,
            x,
            y,
            p,
            &ev,
            rms,
            (passes, added_total, removed_total),
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn finish(
        &self,
        status: BvpStatus,
        message: Option<String>,
        x: Vec<f64>,
        y: Vec<f64>,
        p: Vec<f64>,
        ev: &Eval,
        rms: Vec<f64>,
        (passes, added, removed): (usize, usize, usize),
    ) -> BvpSolution {
        let n = self.ctx.n;
        let max_rms = rms
            .iter()
            .fold(0.0f64, |a, &b| if b.is_nan() { b } else { a.max(b) });
        BvpSolution {
            status,
            message,
            y: y.chunks(n).map(|c| c.to_vec()).collect(),
            yp: ev.f.chunks(n).map(|c| c.to_vec()).collect(),
            x,
            p,
            rms_residuals: rms,
            max_rms_residual: max_rms,
            max_bc_residual: ev.max_bc(),
            iterations: self.iterations,
            jacobian_evaluations: self.jacobians,
            mesh_passes: passes,
            nodes_added: added,
            nodes_removed: removed,
        }
    }

    /// Damped Newton on the collocation equations of mesh `x`, from (`y`, `p`) whose
    /// evaluation is `ev`; on return (`y`, `p`, `ev`) hold the last accepted iterate.
    fn newton(
        &mut self,
        x: &[f64],
        y: &mut Vec<f64>,
        p: &mut Vec<f64>,
        ev: &mut Eval,
    ) -> NewtonOutcome {
        let (n, k) = (self.ctx.n, self.ctx.k);
        let m = x.len();
        // Collocation residual thresholds per interval: Φ ↔ midpoint residual 1.5 Φ/h.
        let tol_r: Vec<f64> = x
            .windows(2)
            .map(|w| 2.0 / 3.0 * (w[1] - w[0]) * NEWTON_FRACTION * self.tol)
            .collect();
        let bc_tol = self.opts.bc_tol;
        let done = |ev: &Eval| ev.newton_converged(&tol_r, bc_tol);
        if done(ev) {
            return NewtonOutcome {
                converged: true,
                failure: None,
            };
        }
        let dim = m * n + k;
        let mut blocks = Blocks::new(n, k, m);
        let mut factor: Option<Factor> = None;
        let mut step = vec![0.0; dim];
        let mut step_new = vec![0.0; dim];
        let mut res = vec![0.0; dim];
        let mut work = Vec::new();
        let mut cost = 0.0;
        let mut jac_here = 0;
        let mut trial_ev = Eval::new(n, k, m);
        let mut y_new = vec![0.0; m * n];
        let mut p_new = vec![0.0; k];
        let mut converged = false;

        for _ in 0..self.opts.max_newton_iterations {
            let fac = match factor.as_ref() {
                Some(f) => f,
                None => {
                    if jac_here >= self.opts.max_jacobians {
                        break;
                    }
                    self.ctx.jacobian(x, y, p, ev, &mut blocks);
                    jac_here += 1;
                    self.jacobians += 1;
                    match Factor::new(&blocks) {
                        Ok(f) => {
                            ev.residual_vector(&mut res);
                            f.solve(&res, &mut step, &mut work);
                            cost = dot(&step, &step);
                            factor.insert(f)
                        }
                        Err(e) => {
                            return NewtonOutcome {
                                converged: false,
                                failure: Some(e),
                            }
                        }
                    }
                }
            };
            if !cost.is_finite() {
                return NewtonOutcome {
                    converged: false,
                    failure: Some(FactorError::NonFinite),
                };
            }
            self.iterations += 1;
            let mut alpha = 1.0;
            let mut accepted = None;
            for trial in 0..=TRIALS {
                for i in 0..m * n {
                    y_new[i] = y[i] - alpha * step[i];
                }
                for i in 0..k {
                    p_new[i] = p[i] - alpha * step[m * n + i];
                }
                if self.ctx.evaluate(x, &y_new, &p_new, &mut trial_ev) {
                    trial_ev.residual_vector(&mut res);
                    fac.solve(&res, &mut step_new, &mut work);
                    let cost_new = dot(&step_new, &step_new);
                    if cost_new.is_finite() {
                        accepted = Some(cost_new);
                        if cost_new < (1.0 - 2.0 * alpha * SIGMA) * cost {
                            break;
                        }
                    } else {
                        accepted = None;
                    }
                } else {
                    accepted = None;
                }
                if trial < TRIALS {
                    alpha *= TAU;
                }
            }
            let Some(cost_new) = accepted else {
                // Even the shortest step led to non-finite values.
                return NewtonOutcome {
                    converged: false,
                    failure: Some(FactorError::NonFinite),
                };
            };
            std::mem::swap(y, &mut y_new);
            std::mem::swap(p, &mut p_new);
            std::mem::swap(ev, &mut trial_ev);
            if done(ev) {
                converged = true;
                break;
            }
            if alpha == 1.0 {
                // Full step: keep the factorisation; the test's solve is the next step.
                std::mem::swap(&mut step, &mut step_new);
                cost = cost_new;
            } else {
                factor = None;
            }
        }
        NewtonOutcome {
            converged,
            failure: None,
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A mesh change: nodes to insert per interval and nodes to remove.
struct Plan {
    insert: Vec<u8>,
    remove: Vec<bool>,
    added: usize,
    removed: usize,
}

/// Refine the intervals flagged in `refine`: when the residuals are `trusted` (Newton
/// converged on this mesh) into q equal parts with r/q³ ≈ tol/2 (at most `MAX_INSERT` new
/// nodes), else as SciPy does (one node, two where r ≥ 100·tol). With `coarsen = Some(ratio)`
/// merge runs of unflagged intervals whose residual, extrapolated as r·(H/h)³ to the merged
/// length H, stays below ratio·tol.
fn plan_mesh(
    x: &[f64],
    rms: &[f64],
    refine: &[bool],
    tol: f64,
    trusted: bool,
    coarsen: Option<f64>,
) -> Plan {
    let iv = x.len() - 1;
    let mut insert = vec![0u8; iv];
    let mut remove = vec![false; x.len()];
    let (mut added, mut removed) = (0, 0);
    for i in 0..iv {
        if refine[i] {
            insert[i] = if trusted {
                // r ∝ h³: split into q parts with r/q³ ≈ tol/2.
                let q = (2.0 * rms[i] / tol).cbrt().ceil();
                (q - 1.0).clamp(1.0, MAX_INSERT as f64) as u8
            } else if rms[i] >= 100.0 * tol {
                2
            } else {
                1
            };
            added += insert[i] as usize;
        }
    }
    if let Some(ratio) = coarsen {
        let limit = ratio * tol;
        let mut i = 0;
        while i < iv {
            if refine[i] {
                i += 1;
                continue;
            }
            let hi = x[i + 1] - x[i];
            let mut span = hi;
            let mut q = rms[i] / (hi * hi * hi);
            let mut count = 1;
            let mut j = i + 1;
            while j < iv && !refine[j] && count < MAX_MERGE {
                let hj = x[j + 1] - x[j];
                let span_new = span + hj;
                let q_new = q.max(rms[j] / (hj * hj * hj));
                if q_new * span_new * span_new * span_new < limit {
                    remove[j] = true;
                    removed += 1;
                    span = span_new;
                    q = q_new;
                    count += 1;
                    j += 1;
                } else {
                    break;
                }
            }
            i = j;
        }
    }
    Plan {
        insert,
        remove,
        added,
        removed,
    }
}

/// The new mesh and values after `plan`, and which of its intervals come from a merge.
fn apply_plan(
    x: &[f64],
    y: &[f64],
    f: &[f64],
    n: usize,
    plan: &Plan,
) -> (Vec<f64>, Vec<f64>, Vec<bool>) {
    let m = x.len();
    let mut xn = Vec::with_capacity(m + plan.added);
    let mut yn = Vec::with_capacity((m + plan.added) * n);
    let mut merged = Vec::with_capacity(m + plan.added);
    let mut tmp = vec![0.0; n];
    let mut run = false; // the interval being built absorbed a removed node
    for i in 0..m {
        if plan.remove[i] {
            run = true;
        } else {
            if i > 0 {
                merged.push(run);
            }
            run = false;
            xn.push(x[i]);
            yn.extend_from_slice(&y[i * n..(i + 1) * n]);
        }
        if i + 1 < m && plan.insert[i] > 0 {
            let parts = plan.insert[i] as usize + 1;
            for q in 1..parts {
                let t = x[i] + (x[i + 1] - x[i]) * q as f64 / parts as f64;
                collocation::hermite(
                    x[i],
                    x[i + 1],
                    &y[i * n..(i + 1) * n],
                    &y[(i + 1) * n..(i + 2) * n],
                    &f[i * n..(i + 1) * n],
                    &f[(i + 1) * n..(i + 2) * n],
                    t,
                    Some(&mut tmp),
                    None,
                );
                merged.push(false);
                xn.push(t);
                yn.extend_from_slice(&tmp);
            }
        }
    }
    (xn, yn, merged)
}
