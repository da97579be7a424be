//! Critical load factors of a discretised chain (issue 26): the load factors λ₁ < λ₂ < … of
//! the scenario's loads (tip loads and tendon tension, all scaled by λ) at which the second
//! variation of the total potential, H(λ) = ∇²V(q(λ), λ), loses positive definiteness along
//! the equilibrium path q(λ) continued from rest (q = 0 at λ = 0).
//!
//! The path is the fundamental one: each step is a Newton correction on ∇V = 0 from the last
//! point (a stationary point, stable or not), so past λ₁ it keeps to the unbuckled branch and
//! the next critical loads are found on it, as in Euler's column (P_n = (2n−1)²π²EI/4L² for
//! the cantilever). λ_k is the root of the k-th smallest eigenvalue μ_k(λ) of H, bracketed
//! where the count of negative eigenvalues passes k and refined by bisection to 10⁻¹⁰
//! relative; its mode is μ_k's eigenvector there. The scan stops at `lambda_max`.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use crate::analysis::chain_modes::mode_motion;
use crate::mechanism::chain::Chain;
use crate::models::generalised::Discretisation;

/// One critical load.
#[derive(Debug, Clone, PartialEq)]
pub struct Critical {
    /// The critical load factor λ (times the scenario's loads).
    pub lambda: f64,
    /// The buckling mode: each segment's point displacements (δx, δy) at its shape's points
    /// (`chain_modes::mode_motion`'s scaling).
    pub segments: Vec<Vec<[f64; 2]>>,
}

/// The critical loads found.
#[derive(Debug, Clone, PartialEq)]
pub struct Buckling {
    /// Ascending.
    pub critical: Vec<Critical>,
    /// What is worth saying (fewer found than asked, the path lost).
    pub message: Option<String>,
}

/// The equilibrium path's stationary point at `lambda` by Newton from `q0`, or `None`.
fn stationary(chain: &Chain, d: &dyn Discretisation, lambda: f64, q0: &[f64]) -> Option<Vec<f64>> {
    let mut q = DVector::from_column_slice(q0);
    for _ in 0..40 {
        let e = chain.discretised_potential(d, lambda, q.as_slice()).0;
        let scale = 1.0 + e.hess.diagonal().amax();
        if e.grad.amax() <= 1e-11 * scale {
            return Some(q.as_slice().to_vec());
        }
        let dq = e.hess.lu().solve(&(-&e.grad))?;
        if !dq.iter().all(|v| v.is_finite()) {
            return None;
        }
        // A step capped at 0.5 in any coordinate (radians of curvature-like coordinates).
        let big = dq.amax();
        q += if big > 0.5 { dq * (0.5 / big) } else { dq };
    }
    None
}

/// Ascending eigenvalues and eigenvectors of the symmetric part of `h`.
fn spectrum(h: &DMatrix<f64>) -> Vec<(f64, DVector<f64>)> {
    let s = SymmetricEigen::new((h + h.transpose()) * 0.5);
    let mut v: Vec<(f64, DVector<f64>)> = s
        .eigenvalues
        .iter()
        .enumerate()
        .map(|(i, &l)| (l, s.eigenvectors.column(i).into_owned()))
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// A point of the path: λ, q, the ascending spectrum of H.
struct Point {
    lambda: f64,
    q: Vec<f64>,
    spectrum: Vec<(f64, DVector<f64>)>,
}

fn point(chain: &Chain, d: &dyn Discretisation, lambda: f64, guess: &[f64]) -> Option<Point> {
    let q = stationary(chain, d, lambda, guess)?;
    let h = chain.discretised_potential(d, lambda, &q).0.hess;
    Some(Point {
        lambda,
        spectrum: spectrum(&h),
        q,
    })
}

fn negative(p: &Point) -> usize {
    p.spectrum.iter().filter(|(l, _)| *l < 0.0).count()
}

/// The `count` lowest critical load factors of `chain` with model `d` (see the module docs),
/// λ scanned up to `lambda_max` in steps of at most `lambda_max`/400.
pub fn chain_buckling(
    chain: &Chain,
    d: &dyn Discretisation,
    count: usize,
    lambda_max: f64,
) -> Buckling {
    let n = d.dofs() * chain.flexures().len();
    let mut critical = Vec::new();
    let done = |critical: Vec<Critical>, message: Option<String>| Buckling { critical, message };
    let Some(mut last) = point(chain, d, 0.0, &vec![0.0; n]) else {
        return done(critical, Some("no equilibrium at rest".into()));
    };
    let max_step = lambda_max / 400.0;
    let mut step = max_step / 8.0;
    while critical.len() < count && last.lambda < lambda_max {
        let lt = (last.lambda + step).min(lambda_max);
        let Some(next) = point(chain, d, lt, &last.q) else {
            step *= 0.5;
            if step < 1e-9 * lambda_max {
                return done(
                    critical,
                    Some(format!(
                        "the equilibrium path was lost at λ = {:.6}",
                        last.lambda
                    )),
                );
            }
            continue;
        };
        let (k0, k1) = (negative(&last), negative(&next));
        for k in k0..k1.min(k0 + count - critical.len()) {
            if let Some(c) = refine(chain, d, &last, &next, k) {
                critical.push(c);
            }
        }
        last = next;
        step = (step * 1.5).min(max_step);
    }
    let message = (critical.len() < count).then(|| {
        format!(
            "{} of {count} critical loads found up to λ = {lambda_max:.4}",
            critical.len()
        )
    });
    done(critical, message)
}

/// λ where the (k+1)-th smallest eigenvalue of H crosses zero between `a` and `b`
/// (bisection), with its mode.
fn refine(
    chain: &Chain,
    d: &dyn Discretisation,
    a: &Point,
    b: &Point,
    k: usize,
) -> Option<Critical> {
    let (mut lo, mut hi) = (a.lambda, b.lambda);
    let mut q = a.q.clone();
    let mut at = None;
    for _ in 0..200 {
        if hi - lo <= 1e-10 * hi.abs().max(1e-300) {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let p = point(chain, d, mid, &q)?;
        if p.spectrum[k].0 < 0.0 {
            hi = mid;
        } else {
            lo = mid;
            q = p.q.clone();
        }
        at = Some(p);
    }
    let p = at.unwrap_or_else(|| Point {
        lambda: b.lambda,
        q: b.q.clone(),
        spectrum: b.spectrum.clone(),
    });
    let motion = chain.point_motion(d, &p.q, &|qe| d.shape(qe));
    let segments = mode_motion(&motion, &p.spectrum[k].1);
    Some(Critical {
        lambda: 0.5 * (lo + hi),
        segments,
    })
}
