//! Newton's method on a potential, steered to local minima (stable equilibria).
//!
//! Steps are saddle-free Newton steps (the Hessian's eigenvalues taken in absolute value)
//! with an Armijo backtracking line search, so every step descends. When the iteration
//! reaches a stationary point whose Hessian is not positive definite, it steps off along the
//! most unstable mode, on the side a caller-supplied rule prefers, and continues.

use nalgebra::{Cholesky, DMatrix, DVector, Dyn};

/// Value, gradient and Hessian of a potential at a point.
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// Potential value.
    pub value: f64,
    /// Gradient.
    pub grad: DVector<f64>,
    /// Hessian (symmetric).
    pub hess: DMatrix<f64>,
}

/// Tolerances and limits.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Stationarity tolerance on the largest gradient component.
    pub gtol: f64,
    /// Iteration limit.
    pub max_iter: usize,
    /// Relative threshold on the smallest Hessian eigenvalue for positive definiteness.
    pub pd_rel: f64,
    /// How many times to step off an unstable stationary point.
    pub max_step_offs: usize,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            gtol: 1e-12,
            max_iter: 200,
            pd_rel: 1e-10,
            max_step_offs: 4,
        }
    }
}

/// Result of a minimisation.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Final point.
    pub q: DVector<f64>,
    /// Stationarity reached.
    pub converged: bool,
    /// Hessian positive definite at the final point.
    pub stable: bool,
    /// Iterations used.
    pub iterations: usize,
    /// Number of steps taken off unstable stationary points.
    pub step_offs: usize,
}

/// Minimise the potential `f` from `q0`. `side(q, v)` scores a step-off direction `v`
/// at `q`: the sign with a positive score is taken.
pub fn minimize(
    f: &dyn Fn(&DVector<f64>) -> Evaluation,
    q0: DVector<f64>,
    side: &dyn Fn(&DVector<f64>, &DVector<f64>) -> f64,
    opts: &Options,
) -> Outcome {
    let mut q = q0;
    let mut step_offs = 0;
    let mut e = f(&q);
    for it in 0..opts.max_iter {
        if !e.value.is_finite() || e.grad.iter().any(|g| !g.is_finite()) {
            return Outcome {
                q,
                converged: false,
                stable: false,
                iterations: it,
                step_offs,
            };
        }
        let converged = e.grad.amax() <= opts.gtol;
        // Fast path: when H − ε·G·I is positive definite (G ≥ λmax, Gershgorin), every
        // eigenvalue exceeds the thresholds below, so the eigendecomposition's verdicts and
        // the saddle-free step reduce to "stable" and the plain Newton step.
        let d = match clearly_positive_definite(&e.hess, opts.pd_rel) {
            Some(_) if converged => {
                return Outcome {
                    q,
                    converged: true,
                    stable: true,
                    iterations: it,
                    step_offs,
                }
            }
            Some(chol) => -chol.solve(&e.grad),
            None => {
                let eig = e.hess.clone().symmetric_eigen();
                let (imin, lmin) = eig
                    .eigenvalues
                    .iter()
                    .copied()
                    .enumerate()
                    .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
                let lmax = eig.eigenvalues.amax().max(1.0);
                if converged {
                    if lmin > opts.pd_rel * lmax {
                        return Outcome {
                            q,
                            converged: true,
                            stable: true,
                            iterations: it,
                            step_offs,
                        };
                    }
                    if step_offs >= opts.max_step_offs || lmin > -opts.pd_rel * lmax {
                        return Outcome {
                            q,
                            converged: true,
                            stable: false,
                            iterations: it,
                            step_offs,
                        };
                    }
                    let mut v = eig.eigenvectors.column(imin).into_owned();
                    if side(&q, &v) < 0.0 {
                        v = -v;
                    }
                    step_offs += 1;
                    let (qn, en) = step_off(f, &q, &v, e.value);
                    q = qn;
                    e = en;
                    continue;
                }
                // Saddle-free Newton direction.
                let floor = 1e-10 * lmax;
                let mut d = DVector::zeros(q.len());
                for (i, lam) in eig.eigenvalues.iter().enumerate() {
                    let v = eig.eigenvectors.column(i);
                    d -= v * (v.dot(&e.grad) / lam.abs().max(floor));
                }
                d
            }
        };
        let slope = e.grad.dot(&d);
        let mut alpha = 1.0;
        let mut accepted = None;
        for _ in 0..40 {
            let qt = &q + &d * alpha;
            let et = f(&qt);
            let noise = 1e-14 * (1.0 + e.value.abs());
            if et.value.is_finite()
                && (et.value <= e.value + 1e-4 * alpha * slope || -slope * alpha < noise)
            {
                accepted = Some((qt, et));
                break;
            }
            alpha *= 0.5;
        }
        match accepted {
            Some((qt, et)) => {
                q = qt;
                e = et;
            }
            None => {
                return Outcome {
                    q,
                    converged: false,
                    stable: false,
                    iterations: it,
                    step_offs,
                }
            }
        }
    }
    let converged = e.grad.amax() <= opts.gtol;
    Outcome {
        q,
        converged,
        stable: false,
        iterations: opts.max_iter,
        step_offs,
    }
}

/// The Cholesky factor of H when H − rel·max(G, 1)·I is positive definite, G being the
/// Gershgorin bound on the largest eigenvalue: then λmin(H) > rel·max(λmax, 1), the
/// threshold both for stability and for the saddle-free step's eigenvalue floor (rel ≥ 1e-10).
fn clearly_positive_definite(h: &DMatrix<f64>, rel: f64) -> Option<Cholesky<f64, Dyn>> {
    let n = h.nrows();
    let gershgorin = (0..n)
        .map(|i| h.row(i).iter().map(|x| x.abs()).sum::<f64>())
        .fold(1.0, f64::max);
    let shift = rel.max(1e-10) * gershgorin;
    let mut shifted = h.clone();
    for i in 0..n {
        shifted[(i, i)] -= shift;
    }
    // Factor the shifted matrix to decide; the step uses H's own factor.
    Cholesky::new(shifted)?;
    Cholesky::new(h.clone())
}

/// Move from the stationary point `q` along `v` by the step (doubling from 1e-3) that lowers
/// the potential most.
fn step_off(
    f: &dyn Fn(&DVector<f64>) -> Evaluation,
    q: &DVector<f64>,
    v: &DVector<f64>,
    v0: f64,
) -> (DVector<f64>, Evaluation) {
    let mut best: Option<(DVector<f64>, Evaluation)> = None;
    let mut t = 1e-3;
    while t <= 64.0 {
        let qt = q + v * t;
        let et = f(&qt);
        let better = et.value.is_finite()
            && et.value
                < best
                    .as_ref()
                    .map_or(v0, |b: &(DVector<f64>, Evaluation)| b.1.value);
        if better {
            best = Some((qt, et));
        } else if best.is_some() {
            break;
        }
        t *= 2.0;
    }
    best.unwrap_or_else(|| {
        let qt = q + v * 1e-3;
        let et = f(&qt);
        (qt, et)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A double well V = (x² − 1)² + y²: from the saddle at the origin it must step off to
    /// the preferred side and reach the minimum there.
    #[test]
    fn steps_off_a_saddle_to_the_preferred_side() {
        let f = |q: &DVector<f64>| {
            let (x, y) = (q[0], q[1]);
            Evaluation {
                value: (x * x - 1.0).powi(2) + y * y,
                grad: DVector::from_vec(vec![4.0 * x * (x * x - 1.0), 2.0 * y]),
                hess: DMatrix::from_row_slice(2, 2, &[12.0 * x * x - 4.0, 0.0, 0.0, 2.0]),
            }
        };
        for sign in [1.0, -1.0] {
            let side = move |_: &DVector<f64>, v: &DVector<f64>| sign * v[0];
            let out = minimize(&f, DVector::zeros(2), &side, &Options::default());
            assert!(out.converged && out.stable, "{out:?}");
            assert!((out.q[0] - sign).abs() < 1e-10);
            assert_eq!(out.step_offs, 1);
        }
    }

    #[test]
    fn newton_converges_on_a_convex_quartic() {
        let f = |q: &DVector<f64>| {
            let x = q[0];
            Evaluation {
                value: x.powi(4) + x * x - 3.0 * x,
                grad: DVector::from_vec(vec![4.0 * x.powi(3) + 2.0 * x - 3.0]),
                hess: DMatrix::from_element(1, 1, 12.0 * x * x + 2.0),
            }
        };
        let out = minimize(
            &f,
            DVector::from_vec(vec![10.0]),
            &|_, _| 1.0,
            &Options::default(),
        );
        assert!(out.converged && out.stable);
        let x = out.q[0];
        assert!((4.0 * x.powi(3) + 2.0 * x - 3.0).abs() < 1e-12);
    }
}
