//! Chain kinematics in jets: the segments' end frames from the flexures' tip poses, points
//! fixed in segments, the potential of the dead loads and the tendon, the loading's size, and
//! the linearisation of one exact flexure at its shooting parameters.

use nalgebra::{DMatrix, DVector, Matrix3};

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

/// The chain placed at the flexures' tip poses g, in plain values (no jets): every
/// segment's start and end pose (world) and which flexure each segment is. The rigid-body
/// derivatives of points fixed in the segments follow from it (`TipPoseDerivatives`).
pub(crate) struct Placement {
    /// Start pose of every segment (world).
    pub(crate) starts: Vec<Pose>,
    /// End pose of every segment (world).
    pub(crate) ends: Vec<Pose>,
    /// Segment index of every flexure.
    segment_of: Vec<usize>,
    /// Number of flexures among segments 0..=s, for every segment s.
    upto: Vec<usize>,
    base: Pose,
}

impl Placement {
    /// Number of tip-pose coordinates, 3 per flexure.
    pub(crate) fn ng(&self) -> usize {
        3 * self.segment_of.len()
    }

    /// The world pose of segment `s`'s end frame (−1: the base).
    pub(crate) fn frame(&self, s: i64) -> Pose {
        if s < 0 {
            self.base
        } else {
            self.ends[s as usize]
        }
    }

    /// The world position of the point `p`.
    pub(crate) fn point(&self, p: &PointRef) -> [f64; 2] {
        self.frame(p.segment).transform(p.at)
    }

    /// Number of flexures upstream of segment `s`'s end frame (those that move it).
    fn upstream(&self, s: i64) -> usize {
        if s < 0 {
            0
        } else {
            self.upto[s as usize]
        }
    }

    /// ∂P/∂g (2 × 3·flexures, row-major pairs) of the world point P at `world`, fixed in
    /// segment `s`: for every flexure e upstream, ∂P/∂xₑ = R(φₑ)eₓ, ∂P/∂yₑ = R(φₑ)e_y,
    /// ∂P/∂θₑ = J(P − Cₑ), φₑ its start angle, Cₑ its tip, J the quarter turn.
    pub(crate) fn point_jacobian(&self, s: i64, world: [f64; 2]) -> [Vec<f64>; 2] {
        let ng = self.ng();
        let (mut rx, mut ry) = (vec![0.0; ng], vec![0.0; ng]);
        for e in 0..self.upstream(s) {
            let i = self.segment_of[e];
            let (sn, cs) = self.starts[i].angle.sin_cos();
            let c = self.ends[i];
            rx[3 * e] = cs;
            ry[3 * e] = sn;
            rx[3 * e + 1] = -sn;
            ry[3 * e + 1] = cs;
            rx[3 * e + 2] = -(world[1] - c.y);
            ry[3 * e + 2] = world[0] - c.x;
        }
        [rx, ry]
    }

    /// ∂Θ/∂g of segment `s`'s end-frame angle: 1 on the θ of every flexure upstream.
    pub(crate) fn angle_jacobian(&self, s: i64) -> Vec<f64> {
        let mut r = vec![0.0; self.ng()];
        for e in 0..self.upstream(s) {
            r[3 * e + 2] = 1.0;
        }
        r
    }

    /// The tendon's route points (world) of `chain` placed here (empty without a tendon).
    pub(crate) fn route_points(&self, chain: &Chain) -> Vec<[f64; 2]> {
        chain.tendon.as_ref().map_or(Vec::new(), |t| {
            t.route.iter().map(|r| self.point(r)).collect()
        })
    }

    /// Every tendon route segment p_{k+1} − p_k (world) of `chain` placed here.
    pub(crate) fn route_vectors(&self, chain: &Chain) -> Vec<[f64; 2]> {
        self.route_points(chain)
            .windows(2)
            .map(|w| [w[1][0] - w[0][0], w[1][1] - w[0][1]])
            .collect()
    }

    /// These poses as value-only jets (no variables), for the outputs that read values.
    pub(crate) fn value_frames(&self) -> Vec<PoseJet> {
        self.ends
            .iter()
            .map(|p| PoseJet::constant(p.x, p.y, p.angle, 0))
            .collect()
    }
}

/// The gradient and Hessian in the flexures' tip poses g of a potential Φ of world points
/// P fixed in segments and of segment angles Θ, by rigid-body derivatives instead of jets:
/// Φ's first-order part Σ φ·P + Σ m Θ (φ = ∂Φ/∂P, m = ∂Φ/∂Θ, held at their values) and its
/// second-order part Σ ½ cᵀ M c with c a difference of points (a tendon segment).
///
/// With ∂²P/∂θⱼ∂θₑ = −(P − C_max(j,e)) and ∂²P/∂xₑ∂θⱼ = J R(φₑ)eₓ (j before e, likewise
/// yₑ), the first-order part needs only suffix sums over the segments of F = Σ φ,
/// Σ φ·P, Σ φ·JP and Σ m: O(points + flexures²) in all, against O(flexures³) for jets
/// in 3·flexures variables.
pub(crate) struct TipPoseDerivatives {
    /// Per segment: Σ φ, Σ φ·P, Σ φ·JP, Σ m of the points fixed in it.
    force: Vec<[f64; 2]>,
    work: Vec<f64>,
    turn: Vec<f64>,
    moment: Vec<f64>,
    /// Second-order terms: rows ∂c/∂g (2 × ng) and the 2×2 M of each.
    second: Vec<SecondOrder>,
}

/// A second-order term of `TipPoseDerivatives`: ∂c/∂g (two rows) and M.
type SecondOrder = ([Vec<f64>; 2], [[f64; 2]; 2]);

impl TipPoseDerivatives {
    /// No terms yet, for a chain placed as `p`.
    pub(crate) fn new(p: &Placement) -> Self {
        let n = p.ends.len();
        Self {
            force: vec![[0.0; 2]; n],
            work: vec![0.0; n],
            turn: vec![0.0; n],
            moment: vec![0.0; n],
            second: Vec::new(),
        }
    }

    /// Φ ∋ φ·P for the point P at `world` fixed in segment `s` (the base, s < 0, does not
    /// move and adds nothing).
    pub(crate) fn force(&mut self, s: i64, world: [f64; 2], phi: [f64; 2]) {
        if s < 0 || (phi[0] == 0.0 && phi[1] == 0.0) {
            return;
        }
        let s = s as usize;
        self.force[s][0] += phi[0];
        self.force[s][1] += phi[1];
        self.work[s] += phi[0] * world[0] + phi[1] * world[1];
        self.turn[s] += -phi[0] * world[1] + phi[1] * world[0];
    }

    /// Φ ∋ m Θ for the angle Θ of segment `s`'s end frame.
    pub(crate) fn moment(&mut self, s: i64, m: f64) {
        if s >= 0 {
            self.moment[s as usize] += m;
        }
    }

    /// Φ ∋ ½ cᵀ M c (its second-order part) for c with ∂c/∂g = `rows`.
    pub(crate) fn second(&mut self, rows: [Vec<f64>; 2], m: [[f64; 2]; 2]) {
        self.second.push((rows, m));
    }

    /// ∇Φ and ∇²Φ in g (3 per flexure: x, y, θ of its tip in its base frame).
    pub(crate) fn finish(&self, p: &Placement) -> (DVector<f64>, DMatrix<f64>) {
        let nf = p.segment_of.len();
        let ng = 3 * nf;
        let mut grad = DVector::zeros(ng);
        let mut hess = DMatrix::zeros(ng, ng);
        // Suffix sums over the segments downstream of every flexure's tip frame.
        let (mut f, mut w, mut t, mut m) = ([0.0; 2], 0.0, 0.0, 0.0);
        let mut e = nf;
        let mut a = vec![0.0; nf];
        let mut b = vec![[0.0; 2]; nf];
        for s in (0..p.ends.len()).rev() {
            f[0] += self.force[s][0];
            f[1] += self.force[s][1];
            w += self.work[s];
            t += self.turn[s];
            m += self.moment[s];
            if e > 0 && p.segment_of[e - 1] == s {
                e -= 1;
                let (sn, cs) = p.starts[s].angle.sin_cos();
                let c = p.ends[s];
                grad[3 * e] = f[0] * cs + f[1] * sn;
                grad[3 * e + 1] = -f[0] * sn + f[1] * cs;
                grad[3 * e + 2] = t - (-f[0] * c.y + f[1] * c.x) + m;
                a[e] = -w + f[0] * c.x + f[1] * c.y;
                b[e] = [grad[3 * e + 1], -grad[3 * e]];
            }
        }
        for e in 0..nf {
            for j in 0..=e {
                hess[(3 * j + 2, 3 * e + 2)] = a[e];
                hess[(3 * e + 2, 3 * j + 2)] = a[e];
            }
            for j in 0..e {
                for r in 0..2 {
                    hess[(3 * e + r, 3 * j + 2)] = b[e][r];
                    hess[(3 * j + 2, 3 * e + r)] = b[e][r];
                }
            }
        }
        if !self.second.is_empty() {
            let k = self.second.len();
            let d = DMatrix::from_fn(2 * k, ng, |r, c| self.second[r / 2].0[r % 2][c]);
            let md = DMatrix::from_fn(2 * k, ng, |r, c| {
                let (rows, mm) = &self.second[r / 2];
                mm[r % 2][0] * rows[0][c] + mm[r % 2][1] * rows[1][c]
            });
            hess += d.transpose() * md;
        }
        (grad, hess)
    }
}

impl Chain {
    /// The chain placed at the flexures' tip poses `gs` (no jets).
    pub(crate) fn placement(&self, gs: &[[f64; 3]]) -> Placement {
        let n = self.links.len();
        let (mut starts, mut ends) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let (mut segment_of, mut upto) = (Vec::new(), Vec::with_capacity(n));
        let mut cur = self.base;
        for (i, l) in self.links.iter().enumerate() {
            starts.push(cur);
            let local = match l {
                Link::Flexure(_) => {
                    let g = gs[segment_of.len()];
                    segment_of.push(i);
                    Pose::new(g[0], g[1], g[2])
                }
                Link::Rigid { length, angle } => rigid_pose(*length, *angle),
            };
            cur = cur.compose(&local);
            ends.push(cur);
            upto.push(segment_of.len());
        }
        Placement {
            starts,
            ends,
            segment_of,
            upto,
            base: self.base,
        }
    }

    /// Φ = −λ Σ (f·p + m θ) + λ T·length + Σ F_k·(p_{k+1} − p_k), the potential of the loads,
    /// the tendon (without its route segments in `closed`) and the forces F_k holding the
    /// `closed` segments shut, with its derivatives in g accumulated into `acc`: the same as
    /// `Chain::load_potential_without` plus the closed segments' work, without jets.
    pub(crate) fn load_terms(
        &self,
        p: &Placement,
        lambda: f64,
        closed: &[(usize, [f64; 2])],
        acc: &mut TipPoseDerivatives,
    ) -> f64 {
        let mut value = 0.0;
        for l in &self.loads {
            let s = l.point.segment;
            let at = p.point(&l.point);
            let th = p.frame(s).angle;
            value -= lambda * (l.force[0] * at[0] + l.force[1] * at[1] + l.moment * th);
            acc.force(s, at, [-lambda * l.force[0], -lambda * l.force[1]]);
            acc.moment(s, -lambda * l.moment);
        }
        let Some(t) = &self.tendon else {
            return value;
        };
        let pts: Vec<[f64; 2]> = t.route.iter().map(|r| p.point(r)).collect();
        for (k, w) in pts.windows(2).enumerate() {
            let (a, b) = (&t.route[k], &t.route[k + 1]);
            if let Some((_, f)) = closed.iter().find(|c| c.0 == k) {
                value += f[0] * (w[1][0] - w[0][0]) + f[1] * (w[1][1] - w[0][1]);
                acc.force(b.segment, w[1], *f);
                acc.force(a.segment, w[0], [-f[0], -f[1]]);
                continue;
            }
            let c = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
            let d2 = c[0] * c[0] + c[1] * c[1];
            if d2 <= 1e-24 {
                continue;
            }
            let len = d2.sqrt();
            let tl = lambda * t.tension;
            value += tl * len;
            let u = [c[0] / len, c[1] / len];
            acc.force(b.segment, w[1], [tl * u[0], tl * u[1]]);
            acc.force(a.segment, w[0], [-tl * u[0], -tl * u[1]]);
            // ∇²(T|c|) = T/|c| (I − ûûᵀ) on c = p_{k+1} − p_k
            let s = tl / len;
            let m = [
                [s * (1.0 - u[0] * u[0]), -s * u[0] * u[1]],
                [-s * u[0] * u[1], s * (1.0 - u[1] * u[1])],
            ];
            let [bx, by] = p.point_jacobian(b.segment, w[1]);
            let [ax, ay] = p.point_jacobian(a.segment, w[0]);
            let rx: Vec<f64> = bx.iter().zip(&ax).map(|(b, a)| b - a).collect();
            let ry: Vec<f64> = by.iter().zip(&ay).map(|(b, a)| b - a).collect();
            acc.second([rx, ry], m);
        }
        value
    }

    /// The dead loads' and tendon's potential Φ at the flexures' tip poses `gs` with its
    /// gradient and Hessian in them (no jets; equal to `Chain::load_potential`'s).
    pub(crate) fn load_potential_values(
        &self,
        gs: &[[f64; 3]],
        lambda: f64,
    ) -> (f64, DVector<f64>, DMatrix<f64>) {
        let p = self.placement(gs);
        let mut acc = TipPoseDerivatives::new(&p);
        let v = self.load_terms(&p, lambda, &[], &mut acc);
        let (g, h) = acc.finish(&p);
        (v, g, h)
    }
}
