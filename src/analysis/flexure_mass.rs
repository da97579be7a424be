//! Small vibrations of a mechanism whose flexures carry their own distributed mass
//! (discretised models). The coordinates are every body's pose and every flexure's
//! generalised coordinates q_f, x = (z, q); the constraints c(x) = 0 weld each flexure's tip
//! to its tip body (or the ground) and hold the drives. Their multipliers (∇V + Jᵀλ = 0,
//! J = ∂c/∂x) are the solved wrenches: λ = −(force, moment) that a tip body applies to its
//! flexure's tip, −(reaction) of a drive (statically indeterminate ones, such as a straight
//! clamped–clamped flexure's axial force, included). The stiffness is
//! the second variation on the constraints' tangent space, K = Nᵀ (∇²V + Σ λᵢ ∇²cᵢ) N with N
//! an orthonormal basis of ker J: elastic, load and constraint-curvature terms, all in
//! second-order jets. The mass is the bodies' ([`super::modes::mass_matrix`]) plus each
//! flexure's (`mechanism::mass`: its points move with its base body and with q_f),
//! M = Nᵀ M_x N. Modes: K φ = ω² M φ (`modes::spectrum`); each mode moves the
//! bodies and every flexure's centre line.
//!
//! Gravity acts on the bodies (it is among the mechanism's loads); a flexure's own weight is
//! not a load.

use nalgebra::{DMatrix, DVector};

use crate::analysis::modes::{mass_matrix, spectrum, spectrum_message, BodyInertia};
use crate::math::jet::{Jet, PoseJet};
use crate::math::pose::rotate;
use crate::mechanism::chain::identity_jet;
use crate::mechanism::graph::{GraphLoad, GraphSolution, Mechanism};
use crate::mechanism::mass::{gram, local_motion, mass_rows, smooth};
use crate::models::generalised::Discretisation;

/// A mode of a mechanism with massive flexures.
#[derive(Debug, Clone, PartialEq)]
pub struct MassiveMode {
    /// Frequency (cycles per unit time).
    pub frequency: f64,
    /// Each body's (δx, δy, δθ).
    pub bodies: Vec<[f64; 3]>,
    /// Each flexure's point displacements (δx, δy) at its shape's points.
    pub flexures: Vec<Vec<[f64; 2]>>,
}

/// The modes of a mechanism with massive flexures.
#[derive(Debug, Clone, PartialEq)]
pub struct MassiveModes {
    /// Lowest first.
    pub modes: Vec<MassiveMode>,
    /// What is worth saying.
    pub message: Option<String>,
}

/// Relative size below which an eigenvalue of JᵀJ (a squared singular value of J) counts as
/// zero, its direction free: well above the rounding of the others' (≈ 1e-16).
const RANK: f64 = 1e-12;

/// The `count` lowest modes of the solved mechanism `sol` (model `d`) with body inertias
/// `inertia`, flexure masses per length `mu`, and `length` weighing angles in the shapes'
/// scaling (largest body component, angle × length, or flexure point displacement is 1).
pub(crate) fn massive_modes(
    m: &Mechanism,
    d: &dyn Discretisation,
    sol: &GraphSolution,
    inertia: &[BodyInertia],
    mu: &[f64],
    count: usize,
    length: f64,
) -> MassiveModes {
    let none = |why: &str| MassiveModes {
        modes: Vec::new(),
        message: Some(why.to_string()),
    };
    let nb = m.bodies.len();
    let n = 3 * nb + d.dofs() * m.flexures.len();
    let (v, cons) = lagrangian(m, d, sol);
    // tangent space and the reduced stiffness
    let j = DMatrix::from_fn(cons.len(), n, |r, c| cons[r].0.grad()[c]);
    let mut h = v.h().into_owned();
    for (c, l) in &cons {
        h += c.h() * *l;
    }
    let jtj = j.transpose() * &j;
    let e = jtj.symmetric_eigen();
    let big = e.eigenvalues.iter().fold(1.0f64, |a, v| a.max(v.abs()));
    let free: Vec<usize> = (0..n).filter(|&i| e.eigenvalues[i] <= RANK * big).collect();
    if free.is_empty() {
        return none("every motion is held: no modes");
    }
    let basis = DMatrix::from_fn(n, free.len(), |r, c| e.eigenvectors[(r, free[c])]);
    let k = basis.transpose() * &h * &basis;
    let k = (&k + k.transpose()) * 0.5;
    let Some(c) = k.try_inverse().filter(|c| c.iter().all(|v| v.is_finite())) else {
        return none("the equilibrium's stiffness is singular (a zero-stiffness motion): no modes");
    };
    // mass: bodies, then each flexure's points moving with its base body and its q
    let mut mx = DMatrix::zeros(n, n);
    if nb > 0 {
        mx.view_mut((0, 0), (3 * nb, 3 * nb))
            .copy_from(&mass_matrix(sol, inertia));
    }
    let motion =
        |f: usize, local: &dyn Fn(&[f64]) -> Vec<[f64; 2]>| flexure_motion(m, d, sol, f, n, local);
    let simpson = smooth(d);
    let mut rows = Vec::new();
    for (f, gf) in m.flexures.iter().enumerate() {
        if mu[f] > 0.0 {
            let (pts, jac) = motion(f, &|q| d.mass_points(q).0);
            mass_rows(&pts, &jac, simpson, mu[f], gf.flexure.length(), &mut rows);
        }
    }
    mx += gram(&rows, n);
    let mr = basis.transpose() * &mx * &basis;
    let mr = (&mr + mr.transpose()) * 0.5;
    let Some((found, negative)) = spectrum(&c, &mr, count) else {
        return none("nothing has mass: give bodies[i].mass or flexures[i].mass_per_length");
    };
    let shapes: Vec<_> = (0..m.flexures.len())
        .map(|f| motion(f, &|q| d.shape(q)))
        .collect();
    let modes = found
        .into_iter()
        .map(|(frequency, phi_r)| {
            let phi: DVector<f64> = &basis * phi_r;
            let bodies: Vec<[f64; 3]> = (0..nb)
                .map(|b| [phi[3 * b], phi[3 * b + 1], phi[3 * b + 2]])
                .collect();
            let flexures: Vec<Vec<[f64; 2]>> = shapes
                .iter()
                .map(|(pts, jac)| {
                    let dp = jac * &phi;
                    (0..pts.len()).map(|i| [dp[2 * i], dp[2 * i + 1]]).collect()
                })
                .collect();
            let scale = bodies
                .iter()
                .flat_map(|b| [b[0], b[1], b[2] * length])
                .chain(flexures.iter().flatten().flat_map(|p| [p[0], p[1]]))
                .fold(0.0f64, |a, v| if v.abs() > a.abs() { v } else { a });
            let s = if scale == 0.0 { 1.0 } else { 1.0 / scale };
            MassiveMode {
                frequency,
                bodies: bodies.iter().map(|b| b.map(|v| v * s)).collect(),
                flexures: flexures
                    .iter()
                    .map(|p| p.iter().map(|d| [d[0] * s, d[1] * s]).collect())
                    .collect(),
            }
        })
        .collect::<Vec<_>>();
    let message = spectrum_message(negative || !sol.stable, modes.len(), count);
    MassiveModes { modes, message }
}

/// The total potential V and the constraints with their multipliers, in jets over x.
fn lagrangian(
    m: &Mechanism,
    d: &dyn Discretisation,
    sol: &GraphSolution,
) -> (Jet, Vec<(Jet, f64)>) {
    let nb = m.bodies.len();
    let nd = d.dofs();
    let n = 3 * nb + nd * m.flexures.len();
    let qo = |f: usize| 3 * nb + nd * f;
    let body = |b: i64| -> PoseJet {
        if b < 0 {
            PoseJet::constant(0.0, 0.0, 0.0, n)
        } else {
            let p = sol.bodies[b as usize];
            identity_jet([p.x, p.y, p.angle], 3 * b as usize, n)
        }
    };
    // V and the constraints, in jets over x
    let mut v = Jet::constant(0.0, n);
    let mut cons: Vec<(Jet, f64)> = Vec::new();
    let mut tips = Vec::with_capacity(m.flexures.len());
    for (f, gf) in m.flexures.iter().enumerate() {
        let q = &sol.flexures[f].coordinates;
        let k = d.kinematics(q);
        let l = gf.flexure.length();
        let o = qo(f);
        let local = PoseJet {
            x: Jet::embedded(
                l * k.tip[0],
                n,
                o,
                |i| l * k.jac[(0, i)],
                |i, j| l * k.hess_x[(i, j)],
                nd,
            ),
            y: Jet::embedded(
                l * k.tip[1],
                n,
                o,
                |i| l * k.jac[(1, i)],
                |i, j| l * k.hess_y[(i, j)],
                nd,
            ),
            angle: Jet::embedded(k.tip[2], n, o, |i| k.jac[(2, i)], |_, _| 0.0, nd),
        };
        let tip = body(gf.base_body).compose_fixed(gf.base).compose(&local);
        if let Some(tb) = gf.tip_body {
            let weld = body(tb).compose_fixed(gf.weld);
            let w = sol.flexures[f].tip_wrench;
            cons.push((tip.x.sub(&weld.x), -w[0]));
            cons.push((tip.y.sub(&weld.y), -w[1]));
            cons.push((tip.angle.sub(&weld.angle), -w[2]));
        }
        tips.push(tip);
        let ms = gf.flexure.moment_scale();
        let strain = Jet::embedded(
            0.5 * ms * (0..nd).map(|i| d.stiffness(i) * q[i] * q[i]).sum::<f64>(),
            n,
            o,
            |i| ms * d.stiffness(i) * q[i],
            |i, j| if i == j { ms * d.stiffness(i) } else { 0.0 },
            nd,
        );
        v = v.add(&strain);
    }
    for load in &m.loads {
        let (px, py, th) = match *load {
            GraphLoad::Body { body: b, at, .. } => {
                let p = body(b as i64);
                let (x, y) = p.point(at);
                (x, y, p.angle)
            }
            GraphLoad::Tip { flexure, .. } => {
                let t = &tips[flexure];
                (t.x.clone(), t.y.clone(), t.angle.clone())
            }
        };
        let (force, moment) = match *load {
            GraphLoad::Body { force, moment, .. } | GraphLoad::Tip { force, moment, .. } => {
                (force, moment)
            }
        };
        let work = px
            .scale(force[0])
            .add(&py.scale(force[1]))
            .add(&th.scale(moment));
        v = v.sub(&work);
    }
    for (dr, r) in m.drives.iter().zip(&sol.reactions) {
        let p = body(dr.body as i64);
        let (x, y) = p.point(dr.at);
        for (i, value) in dr.components() {
            cons.push(([&x, &y, &p.angle][i].offset(-value), -r[i]));
        }
    }
    (v, cons)
}

/// World points `local(q_f)` of flexure `f` and their motion ∂p/∂x (2 × points rows, n
/// columns): rigidly with its base body, and with its own coordinates.
fn flexure_motion(
    m: &Mechanism,
    d: &dyn Discretisation,
    sol: &GraphSolution,
    f: usize,
    n: usize,
    local: &dyn Fn(&[f64]) -> Vec<[f64; 2]>,
) -> (Vec<[f64; 2]>, DMatrix<f64>) {
    let gf = &m.flexures[f];
    let nb = m.bodies.len();
    let o = 3 * nb + d.dofs() * f;
    let base = crate::mechanism::graph::body_pose(&sol.bodies, gf.base_body).compose(&gf.base);
    let (loc, dl) = local_motion(local, &sol.flexures[f].coordinates, gf.flexure.length());
    let pts: Vec<[f64; 2]> = loc.iter().map(|p| base.transform(*p)).collect();
    let mut jac = DMatrix::zeros(2 * pts.len(), n);
    for (k, p) in pts.iter().enumerate() {
        for j in 0..d.dofs() {
            let w = rotate(base.angle, [dl[(2 * k, j)], dl[(2 * k + 1, j)]]);
            jac[(2 * k, o + j)] = w[0];
            jac[(2 * k + 1, o + j)] = w[1];
        }
        if gf.base_body >= 0 {
            // δp = δo + δθ ẑ × (p − o), o the base body's origin
            let b = gf.base_body as usize;
            let origin = sol.bodies[b];
            jac[(2 * k, 3 * b)] = 1.0;
            jac[(2 * k + 1, 3 * b + 1)] = 1.0;
            jac[(2 * k, 3 * b + 2)] = -(p[1] - origin.y);
            jac[(2 * k + 1, 3 * b + 2)] = p[0] - origin.x;
        }
    }
    (pts, jac)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flexure::Flexure;
    use crate::math::pose::Pose;
    use crate::mechanism::graph::{solve, GROUND};
    use crate::models::registry::ModelKind;

    /// The solved wrenches and reactions are the multipliers: ∇V + Jᵀλ = 0 at a loaded,
    /// driven parallelogram (FEM-16).
    #[test]
    fn solved_wrenches_are_the_multipliers() {
        let f = Flexure::new(1.0, 1.0).unwrap();
        let m = Mechanism::new(
            vec![Pose::new(1.0, 0.5, 0.0)],
            vec![
                (f, GROUND, Pose::new(0.0, 0.0, 0.0), Some(0)),
                (f, GROUND, Pose::new(0.0, 1.0, 0.0), Some(0)),
            ],
            vec![GraphLoad::Body {
                body: 0,
                at: [0.0, 0.3],
                force: [-0.7, 0.4],
                moment: 0.2,
            }],
            vec![crate::mechanism::graph::Drive {
                body: 0,
                at: [0.0, 0.0],
                x: None,
                y: Some(0.62),
                angle: None,
            }],
        )
        .unwrap();
        let model = ModelKind::parse("fem", |_| Some(16.0)).unwrap();
        let sol = solve(&m, &model, None);
        assert!(sol.converged);
        let d = model.discretisation().unwrap();
        let (v, cons) = lagrangian(&m, d, &sol);
        let mut r = v.g().into_owned();
        for (c, l) in &cons {
            r += c.g() * *l;
        }
        assert!(r.amax() < 1e-8, "{}", r.amax());
        assert!(cons.iter().all(|(c, _)| c.v.abs() < 1e-8));
    }
}
