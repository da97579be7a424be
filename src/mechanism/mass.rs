//! A flexure's distributed mass in its model's generalised coordinates: the motion of points
//! of its centre line, and the rows A of its share of a mass matrix M = AᵀA by the model's
//! integration rule ([`Discretisation::mass_points`]). The kinetic energy is
//! T = ½ μ ∫ |ṗ(s)|² ds (μ the mass per length); the section's rotary inertia is left out
//! (Euler–Bernoulli).

use nalgebra::DMatrix;

use crate::models::generalised::Discretisation;

/// Step of the central differences of a flexure's local shape, relative to 1 + |qᵢ|.
const STEP: f64 = 1e-6;

/// A flexure's local points `local(q)` (units of its length, base at the origin along x)
/// scaled by `length`, and their derivatives ∂p/∂q (2 × points rows: x, y per point; N
/// columns) by central differences.
pub(crate) fn local_motion(
    local: &dyn Fn(&[f64]) -> Vec<[f64; 2]>,
    q: &[f64],
    length: f64,
) -> (Vec<[f64; 2]>, DMatrix<f64>) {
    let pts: Vec<[f64; 2]> = local(q)
        .iter()
        .map(|p| [p[0] * length, p[1] * length])
        .collect();
    let mut jac = DMatrix::zeros(2 * pts.len(), q.len());
    let mut qp = q.to_vec();
    for j in 0..q.len() {
        let h = STEP * (1.0 + q[j].abs());
        qp[j] = q[j] + h;
        let plus = local(&qp);
        qp[j] = q[j] - h;
        let minus = local(&qp);
        qp[j] = q[j];
        for (k, (a, b)) in plus.iter().zip(&minus).enumerate().take(pts.len()) {
            jac[(2 * k, j)] = length * (a[0] - b[0]) / (2.0 * h);
            jac[(2 * k + 1, j)] = length * (a[1] - b[1]) / (2.0 * h);
        }
    }
    (pts, jac)
}

/// Whether model `d` integrates its mass by Simpson's rule (smooth velocity) rather than
/// as rigid links.
pub(crate) fn smooth(d: &dyn Discretisation) -> bool {
    d.mass_points(&vec![0.0; d.dofs()]).1
}

/// Append to `rows` the rows of A for one flexure of mass per length `mu` and `length`
/// whose mass points `pts` (world) move by `jac` (2 × points rows, any columns): per point
/// √w ∂p (Simpson, `smooth`), or per straight rigid link from a to b of length ℓ, √ℓ (∂a +
/// ∂b)/2 and √(ℓ/12) (∂b − ∂a) — ∫|v|² ds = ℓ |v_mid|² + ℓ/12 |v_b − v_a|², exact for a
/// rigid bar.
pub(crate) fn mass_rows(
    pts: &[[f64; 2]],
    jac: &DMatrix<f64>,
    smooth: bool,
    mu: f64,
    length: f64,
    rows: &mut Vec<Vec<f64>>,
) {
    if mu <= 0.0 || pts.len() < 2 {
        return;
    }
    let n = jac.ncols();
    let row = |k: usize, r: usize| jac.row(2 * k + r);
    if smooth {
        let m = pts.len() - 1;
        let h = length / m as f64;
        for k in 0..=m {
            let w = h / 3.0
                * if k == 0 || k == m {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
            let s = (mu * w).sqrt();
            for r in 0..2 {
                rows.push(row(k, r).iter().map(|v| s * v).collect());
            }
        }
    } else {
        for k in 0..pts.len() - 1 {
            let l = (pts[k + 1][0] - pts[k][0]).hypot(pts[k + 1][1] - pts[k][1]);
            let (sm, sd) = ((mu * l).sqrt(), (mu * l / 12.0).sqrt());
            for r in 0..2 {
                let (a, b) = (row(k, r), row(k + 1, r));
                rows.push((0..n).map(|c| sm * 0.5 * (a[c] + b[c])).collect());
                rows.push((0..n).map(|c| sd * (b[c] - a[c])).collect());
            }
        }
    }
}

/// M = AᵀA from the rows of A, n columns.
pub(crate) fn gram(rows: &[Vec<f64>], n: usize) -> DMatrix<f64> {
    let a = DMatrix::from_fn(rows.len(), n, |r, c| rows[r][c]);
    a.tr_mul(&a)
}
