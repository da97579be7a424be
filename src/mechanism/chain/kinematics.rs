//! Chain kinematics in jets: the segments' end frames from the flexures' tip poses, points
//! fixed in segments, the potential of the dead loads and the tendon, the loading's size, and
//! the linearisation of one exact flexure at its shooting parameters.

use nalgebra::Matrix3;

use super::{Chain, Link, PointRef};
use crate::flexure::Flexure;
use crate::math::jet::{Jet, PoseJet};
use crate::math::pose::Pose;
use crate::models::elastica::Shot;

fn rigid_pose(length: f64, angle: f64) -> Pose {
    let (s, c) = angle.sin_cos();
    Pose::new(length * c, length * s, angle)
}

/// Jets of an independent pose (x, y, angle) = coordinates o, o+1, o+2.
pub(crate) fn identity_jet(g: [f64; 3], o: usize, n: usize) -> PoseJet {
    PoseJet {
        x: Jet::variable(g[0], o, n),
        y: Jet::variable(g[1], o + 1, n),
        angle: Jet::variable(g[2], o + 2, n),
    }
}

/// The linearisation of one exact flexure at its shooting parameters (user units): tip pose g,
/// ∂g/∂p, the tip wrench w it carries and ∂w/∂p.
pub(crate) struct FlexureLinearisation {
    pub(crate) g: [f64; 3],
    pub(crate) jp: Matrix3<f64>,
    pub(crate) w: [f64; 3],
    pub(crate) dwdp: Matrix3<f64>,
}

/// Linearise flexure `f` from its shot with force (a, b) (non-dimensional).
pub(crate) fn linearise(f: &Flexure, shot: &Shot, a: f64, b: f64) -> FlexureLinearisation {
    let (l, fs, ms) = (f.length(), f.force_scale(), f.moment_scale());
    FlexureLinearisation {
        g: [l * shot.y[2], l * shot.y[3], shot.y[0]],
        jp: Matrix3::from_fn(|i, j| match i {
            0 => l * shot.d(2, j),
            1 => l * shot.d(3, j),
            _ => shot.d(0, j),
        }),
        w: [a * fs, b * fs, shot.kappa() * ms],
        dwdp: Matrix3::new(
            0.0,
            fs,
            0.0,
            0.0,
            0.0,
            fs,
            ms * shot.d(1, 0),
            ms * shot.d(1, 1),
            ms * shot.d(1, 2),
        ),
    }
}

impl Chain {
    /// (segment index, flexure) of every flexure, in order.
    pub fn flexures(&self) -> Vec<(usize, Flexure)> {
        self.links
            .iter()
            .enumerate()
            .filter_map(|(i, l)| match l {
                Link::Flexure(f) => Some((i, *f)),
                Link::Rigid { .. } => None,
            })
            .collect()
    }

    /// World end-frame jets of every segment, given the flexures' local tip-pose jets.
    pub(crate) fn frames(&self, locals: &[PoseJet], n: usize) -> Vec<PoseJet> {
        let mut out: Vec<PoseJet> = Vec::with_capacity(self.links.len());
        let base = PoseJet::constant(self.base.x, self.base.y, self.base.angle, n);
        let mut e = 0;
        for l in &self.links {
            let cur = out.last().unwrap_or(&base);
            let next = match l {
                Link::Flexure(_) => {
                    e += 1;
                    cur.compose(&locals[e - 1])
                }
                Link::Rigid { length, angle } => cur.compose_fixed(rigid_pose(*length, *angle)),
            };
            out.push(next);
        }
        out
    }

    pub(crate) fn point(&self, frames: &[PoseJet], p: &PointRef, n: usize) -> (Jet, Jet) {
        if p.segment < 0 {
            let w = self.base.transform(p.at);
            (Jet::constant(w[0], n), Jet::constant(w[1], n))
        } else {
            frames[p.segment as usize].point(p.at)
        }
    }

    fn angle(&self, frames: &[PoseJet], segment: i64, n: usize) -> Jet {
        if segment < 0 {
            Jet::constant(self.base.angle, n)
        } else {
            frames[segment as usize].angle.clone()
        }
    }

    /// Φ = −λ Σ (f·p + m θ) + λ T·length, the potential of the loads and the tendon.
    pub(crate) fn load_potential(&self, frames: &[PoseJet], lambda: f64, n: usize) -> Jet {
        self.load_potential_without(frames, lambda, n, &[])
    }

    /// Φ with the tendon route segments `closed` (k: route points k, k + 1) left out: those
    /// are held closed by a constraint instead (see `discretised.rs`).
    pub(crate) fn load_potential_without(
        &self,
        frames: &[PoseJet],
        lambda: f64,
        n: usize,
        closed: &[usize],
    ) -> Jet {
        let mut phi = Jet::constant(0.0, n);
        for l in &self.loads {
            let (px, py) = self.point(frames, &l.point, n);
            let th = self.angle(frames, l.point.segment, n);
            let work = px
                .scale(l.force[0])
                .add(&py.scale(l.force[1]))
                .add(&th.scale(l.moment));
            phi = phi.sub(&work.scale(lambda));
        }
        if let Some(t) = &self.tendon {
            let pts: Vec<(Jet, Jet)> = t.route.iter().map(|p| self.point(frames, p, n)).collect();
            for (k, w) in pts.windows(2).enumerate() {
                if closed.contains(&k) {
                    continue;
                }
                let dx = w[1].0.sub(&w[0].0);
                let dy = w[1].1.sub(&w[0].1);
                let d2 = dx.mul(&dx).add(&dy.mul(&dy));
                if d2.v > 1e-24 {
                    phi = phi.add(&d2.sqrt().scale(lambda * t.tension));
                }
            }
        }
        phi
    }

    /// The tendon route segment k as jets: p_{k+1} − p_k (world).
    pub(crate) fn route_gap(&self, frames: &[PoseJet], k: usize, n: usize) -> (Jet, Jet) {
        let Some(t) = &self.tendon else {
            return (Jet::constant(0.0, n), Jet::constant(0.0, n));
        };
        let (a, b) = (
            self.point(frames, &t.route[k], n),
            self.point(frames, &t.route[k + 1], n),
        );
        (b.0.sub(&a.0), b.1.sub(&a.1))
    }

    /// Length of every tendon route segment |p_{k+1} − p_k| at the frames' values (empty
    /// without a tendon).
    pub(crate) fn route_gaps(&self, frames: &[PoseJet]) -> Vec<f64> {
        self.route_vectors(frames)
            .iter()
            .map(|v| v[0].hypot(v[1]))
            .collect()
    }

    /// Every tendon route segment p_{k+1} − p_k (world) at the frames' values.
    pub(crate) fn route_vectors(&self, frames: &[PoseJet]) -> Vec<[f64; 2]> {
        self.route_points(frames)
            .windows(2)
            .map(|w| [w[1][0] - w[0][0], w[1][1] - w[0][1]])
            .collect()
    }

    /// The tendon's route points (world) at the frames' values, without jet arithmetic
    /// (empty without a tendon).
    pub(crate) fn route_points(&self, frames: &[PoseJet]) -> Vec<[f64; 2]> {
        let Some(t) = &self.tendon else {
            return Vec::new();
        };
        let at = |p: &PointRef| {
            if p.segment < 0 {
                self.base.transform(p.at)
            } else {
                let f = &frames[p.segment as usize];
                Pose::new(f.x.v, f.y.v, f.angle.v).transform(p.at)
            }
        };
        t.route.iter().map(at).collect()
    }

    /// Size of the loading in the first flexure's non-dimensional units (continuation steps
    /// and tolerances).
    pub(super) fn load_size(&self) -> f64 {
        let Some((_, f)) = self.flexures().first().copied() else {
            return 0.0;
        };
        let (l, fs) = (f.length(), f.force_scale());
        let mut s = 0.0;
        for ld in &self.loads {
            s += ld.force[0].hypot(ld.force[1]) / fs
                * (1.0 + ld.point.at[0].hypot(ld.point.at[1]) / l)
                + ld.moment.abs() / (fs * l);
        }
        if let Some(t) = &self.tendon {
            s += t.tension / fs * t.route.len() as f64;
        }
        if let Some(w) = &self.weight {
            let g = w.gravity[0].hypot(w.gravity[1]);
            for (i, f) in self.flexures() {
                s += g * w.mass_per_length[i] * f.length() / fs;
            }
        }
        s
    }

    /// This chain with every load and the tendon tension scaled by `s`.
    pub fn scaled(&self, s: f64) -> Chain {
        let mut c = self.clone();
        for l in &mut c.loads {
            l.force = [l.force[0] * s, l.force[1] * s];
            l.moment *= s;
        }
        if let Some(t) = &mut c.tendon {
            t.tension *= s;
        }
        if let Some(w) = &mut c.weight {
            w.gravity = [w.gravity[0] * s, w.gravity[1] * s];
        }
        c
    }
}
