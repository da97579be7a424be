//! The distributed mass of a discretised chain: its kinetic energy T = ½ q̇ᵀ M(q) q̇ in the
//! stacked generalised coordinates, M = Σ_e μ_e ∫ (∂p/∂q)ᵀ (∂p/∂q) ds over every flexure's
//! centre line (μ_e its mass per length, p(s) the world position), and the motion ∂p/∂q of
//! the centre lines' points. The section's rotary inertia is left out (Euler–Bernoulli).
//!
//! A point of flexure e moves with the flexure's start frame (rigidly: translation and
//! rotation about the frame's origin, from the chain's end-frame jets and ∂g/∂q) and with the
//! flexure's own coordinates q_e (central differences of its local shape).

use nalgebra::DMatrix;

use super::{Chain, Link};
use crate::math::jet::PoseJet;
use crate::math::pose::rotate;
use crate::mechanism::mass::{gram, local_motion, mass_rows, smooth};
use crate::models::generalised::Discretisation;

/// World points of every segment's centre line and their motion: for each segment, the
/// points and a (2 × points) × (stacked coordinates) matrix ∂p/∂q (rows x, y per point).
pub type PointMotion = Vec<(Vec<[f64; 2]>, DMatrix<f64>)>;

impl Chain {
    /// The points of every segment at stacked coordinates q — a flexure's from `local` (its
    /// coordinates → points in units of its length, base at the origin along x), a rigid
    /// link's start and end — with ∂p/∂q.
    pub fn point_motion(
        &self,
        d: &dyn Discretisation,
        q: &[f64],
        local: &dyn Fn(&[f64]) -> Vec<[f64; 2]>,
    ) -> PointMotion {
        let nd = d.dofs();
        let n = q.len();
        let ng = 3 * self.flexures().len();
        let (frames, jq, _) = self.discretised_frames(d, q);
        let base = PoseJet::constant(self.base.x, self.base.y, self.base.angle, ng);
        let mut out = Vec::with_capacity(self.links.len());
        let mut e = 0;
        for (i, link) in self.links.iter().enumerate() {
            let start = if i == 0 { &base } else { &frames[i - 1] };
            let js = DMatrix::from_fn(3, ng, |r, c| match r {
                0 => start.x.g()[c],
                1 => start.y.g()[c],
                _ => start.angle.g()[c],
            }) * &jq;
            let (sx, sy, sa) = (start.x.v, start.y.v, start.angle.v);
            let pose = crate::math::pose::Pose::new(sx, sy, sa);
            let (points, own) = match link {
                Link::Flexure(f) => {
                    let o = e * nd;
                    e += 1;
                    // own coordinates: R(start angle) · ∂(local)/∂q_e
                    let (loc, dl) = local_motion(local, &q[o..o + nd], f.length());
                    let pts: Vec<[f64; 2]> = loc.iter().map(|p| pose.transform(*p)).collect();
                    let mut own = DMatrix::zeros(2 * pts.len(), n);
                    for k in 0..pts.len() {
                        for j in 0..nd {
                            let w = rotate(sa, [dl[(2 * k, j)], dl[(2 * k + 1, j)]]);
                            own[(2 * k, o + j)] = w[0];
                            own[(2 * k + 1, o + j)] = w[1];
                        }
                    }
                    (pts, own)
                }
                Link::Rigid { .. } => {
                    let end = &frames[i];
                    let pts = vec![[sx, sy], [end.x.v, end.y.v]];
                    (pts, DMatrix::zeros(4, n))
                }
            };
            // the start frame's rigid motion: δp = δs + δθ ẑ × (p − s)
            let mut jac = own;
            for (k, p) in points.iter().enumerate() {
                for c in 0..n {
                    jac[(2 * k, c)] += js[(0, c)] - (p[1] - sy) * js[(2, c)];
                    jac[(2 * k + 1, c)] += js[(1, c)] + (p[0] - sx) * js[(2, c)];
                }
            }
            out.push((points, jac));
        }
        out
    }

    /// The mass matrix M(q) of the flexures' distributed mass, `mass_per_length[i]` for
    /// segment i (0 for a massless one; rigid links' entries are ignored), integrated at the
    /// model's [`Discretisation::mass_points`] ([`mass_rows`]).
    pub fn mass_matrix(
        &self,
        d: &dyn Discretisation,
        q: &[f64],
        mass_per_length: &[f64],
    ) -> DMatrix<f64> {
        let smooth = smooth(d);
        let motion = self.point_motion(d, q, &|qe| d.mass_points(qe).0);
        let mut rows = Vec::new();
        for ((link, (pts, jac)), mu) in self.links.iter().zip(&motion).zip(mass_per_length) {
            if let Link::Flexure(f) = link {
                mass_rows(pts, jac, smooth, *mu, f.length(), &mut rows);
            }
        }
        gram(&rows, q.len())
    }
}
