//! Serial chains of flexures and rigid links from a clamped base, driven by dead loads and a
//! frictionless tendon at constant tension (paper 001: the two-link SDM finger, Fig. 7,
//! Table 1).
//!
//! The total potential is V = Σ U_e + Φ with Φ = −Σ (f·p + m θ) + T·(tendon length)
//! (eqs 12, 19, 24 of paper 001, with the tendon's potential T·length). The chain kinematics,
//! the loads and the tendon are evaluated in second-order jets, which give the exact
//! gradients and Hessians through the whole chain.
//!
//! * Discretised models (SCM, CC, PRB, FEM): Newton on V in the stacked generalised
//!   coordinates, with line search, load continuation and step-off from unstable
//!   equilibria (see [`crate::generalised`]); stiffness K = ∇²V; probe compliance
//!   C = J K⁻¹ Jᵀ.
//! * Exact: each flexure is an exact elastica parameterised by its shooting parameters
//!   p = (κ₀, fx, fy) in its base frame. Equilibrium is w_e(p_e) + ∂Φ/∂g_e = 0 for every
//!   flexure e, where w_e is the wrench the elastica carries at its tip and g_e its tip pose:
//!   the elastica under exactly the wrench the rest of the chain transmits. Newton on these
//!   equations, seeded by the SCM-8 equilibrium (which supplies stability and
//!   continuation), gives the exact equilibrium; the exact compliance follows from the
//!   same linearisation, C = J (∂g/∂p)(∂R/∂p)⁻¹ Jᵀ. Stability: every flexure is stable as a
//!   cantilever under its own tip wrench (no conjugate point, ∂m/∂κ₀ > 0) and the condensed
//!   stiffness is positive definite, tested as I + S ∇²Φ S ≻ 0 with S = (∂g/∂w)^½, which
//!   needs no inverse of the (at a straight flexure, singular) flexure compliance.

use nalgebra::{DMatrix, DVector, Matrix2, Matrix3};

use crate::elastica::{shoot, ExactElastica, Shot};
use crate::flexure::Flexure;
use crate::follow;
use crate::generalised::{
    continuation, energy, with_validity, Discretisation, Kinematics, SNAP_THROUGH,
};
use crate::jet::{Jet, PoseJet};
use crate::load::TipLoad;
use crate::minimize::Evaluation;
use crate::multishoot;
use crate::pose::Pose;
use crate::scm::SmoothCurvature;

/// A link of the chain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Link {
    /// An elastic flexure.
    Flexure(Flexure),
    /// A rigid link of `length`, after a fixed bend `angle` (rad) at its start.
    Rigid {
        /// Length.
        length: f64,
        /// Fixed bend at the start (rad).
        angle: f64,
    },
}

/// A point fixed in the end frame of a segment (−1: the base, world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointRef {
    /// Segment index, −1 for the base.
    pub segment: i64,
    /// (u, v) in that frame.
    pub at: [f64; 2],
}

/// A dead load at a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainLoad {
    /// Where it acts.
    pub point: PointRef,
    /// World-fixed force.
    pub force: [f64; 2],
    /// Moment on the segment carrying the point.
    pub moment: f64,
}

/// A frictionless tendon at constant tension, routed through points in order and anchored
/// at the last one.
#[derive(Debug, Clone, PartialEq)]
pub struct Tendon {
    /// Tension T ≥ 0.
    pub tension: f64,
    /// Route points.
    pub route: Vec<PointRef>,
}

/// A validated chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    /// World pose of the clamped base.
    pub base: Pose,
    /// Segments from the base outward.
    pub links: Vec<Link>,
    /// Dead loads.
    pub loads: Vec<ChainLoad>,
    /// Optional tendon.
    pub tendon: Option<Tendon>,
    /// Compliance probes.
    pub probes: Vec<PointRef>,
}

/// Which model every flexure of the chain uses.
#[derive(Clone, Copy)]
pub enum ChainModel<'a> {
    /// The exact elastica.
    Exact,
    /// A discretised model.
    Discretised(&'a dyn Discretisation),
}

/// A probe's world position and its 2×2 compliance.
pub type ProbeCompliance = ([f64; 2], Matrix2<f64>);

/// A solved chain, in world coordinates.
#[derive(Debug, Clone)]
pub struct ChainSolution {
    /// Equilibrium found to tolerance.
    pub converged: bool,
    /// It is stable.
    pub stable: bool,
    /// What happened, when worth saying.
    pub message: Option<String>,
    /// Newton iterations.
    pub iterations: usize,
    /// Start pose of every segment.
    pub starts: Vec<Pose>,
    /// End pose of every segment.
    pub ends: Vec<Pose>,
    /// Centre line of every segment.
    pub shapes: Vec<Vec<[f64; 2]>>,
    /// Elastic energy.
    pub energy: f64,
    /// Bending moment at the base of the first flexure.
    pub base_moment: f64,
    /// Position and 2×2 compliance of every probe.
    pub probes: Vec<ProbeCompliance>,
    /// 3×3 compliance of the last segment's end frame to a wrench applied there.
    pub tip_compliance: Matrix3<f64>,
    /// Tendon path (world points) and length.
    pub tendon: Option<(Vec<[f64; 2]>, f64)>,
    /// Stacked coordinates, for warm starts.
    pub state: Vec<f64>,
}

fn rigid_pose(length: f64, angle: f64) -> Pose {
    let (s, c) = angle.sin_cos();
    Pose::new(length * c, length * s, angle)
}

fn value(p: &PoseJet) -> Pose {
    Pose::new(p.x.v, p.y.v, p.angle.v)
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
            for w in pts.windows(2) {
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

    fn tendon_path(&self, frames: &[PoseJet]) -> Option<(Vec<[f64; 2]>, f64)> {
        let t = self.tendon.as_ref()?;
        let pts: Vec<[f64; 2]> = t
            .route
            .iter()
            .map(|p| {
                let (x, y) = self.point(frames, p, 0);
                [x.v, y.v]
            })
            .collect();
        let len = pts
            .windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .sum();
        Some((pts, len))
    }

    /// Size of the loading in the first flexure's non-dimensional units (continuation steps
    /// and tolerances).
    fn load_size(&self) -> f64 {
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
        s
    }

    /// Every probe's position and 2×2 compliance, and the 3×3 compliance of the last segment's
    /// end frame, from `compliance`, which maps rows of ∂(point)/∂g (jets of dimension n) to
    /// J K⁻¹ Jᵀ for the model at hand.
    fn compliances(
        &self,
        frames: &[PoseJet],
        n: usize,
        compliance: &dyn Fn(&[&[f64]]) -> DMatrix<f64>,
    ) -> (Vec<ProbeCompliance>, DMatrix<f64>) {
        let probes = self
            .probes
            .iter()
            .map(|p| {
                let (px, py) = self.point(frames, p, n);
                let c = compliance(&[px.grad(), py.grad()]);
                (
                    [px.v, py.v],
                    Matrix2::new(c[(0, 0)], c[(0, 1)], c[(1, 0)], c[(1, 1)]),
                )
            })
            .collect();
        let tip = frames.last().expect("a chain has segments");
        (
            probes,
            compliance(&[tip.x.grad(), tip.y.grad(), tip.angle.grad()]),
        )
    }

    /// Solve the chain with `model`, warm-starting from a previous `state` when given.
    pub fn solve(&self, model: ChainModel, warm: Option<&[f64]>) -> ChainSolution {
        match model {
            ChainModel::Discretised(d) => {
                let mut sol = self.solve_discretised(d, warm);
                sol.message = with_validity(d, sol.message.take(), sol.state.chunks(d.dofs()));
                sol
            }
            ChainModel::Exact => self.solve_exact(warm),
        }
    }

    /// Local tip poses of every flexure of a discretised chain, their Jacobians stacked
    /// block-diagonally (3 per flexure × N per flexure) and the flexures' kinematics.
    fn reduce(
        &self,
        d: &dyn Discretisation,
        q: &[f64],
    ) -> (Vec<[f64; 3]>, DMatrix<f64>, Vec<Kinematics>) {
        let nd = d.dofs();
        let fl = self.flexures();
        let mut jq = DMatrix::zeros(3 * fl.len(), nd * fl.len());
        let mut poses = Vec::with_capacity(fl.len());
        let mut kins = Vec::with_capacity(fl.len());
        for (e, (_, f)) in fl.iter().enumerate() {
            let mut k = d.kinematics(&q[e * nd..(e + 1) * nd]);
            let l = f.length();
            for i in 0..nd {
                k.jac[(0, i)] *= l;
                k.jac[(1, i)] *= l;
            }
            k.hess_x *= l;
            k.hess_y *= l;
            jq.view_mut((3 * e, e * nd), (3, nd)).copy_from(&k.jac);
            poses.push([l * k.tip[0], l * k.tip[1], k.tip[2]]);
            kins.push(k);
        }
        (poses, jq, kins)
    }

    /// Total potential V = Σ U + λΦ of a discretised chain at stacked coordinates q, with
    /// gradient and Hessian. Φ is differentiated in jets of the flexures' tip poses g (three
    /// per flexure) and carried to q by the chain rule, ∇²V = Jᵀ∇²Φ J + Σ ∂Φ/∂g H + ∇²U,
    /// so the jets stay small whatever the number of coordinates. Also returns the segment
    /// end frames (jets in g) and J = ∂g/∂q.
    pub fn discretised_potential(
        &self,
        d: &dyn Discretisation,
        lambda: f64,
        q: &[f64],
    ) -> (Evaluation, Vec<PoseJet>, DMatrix<f64>) {
        let nd = d.dofs();
        let fl = self.flexures();
        let ng = 3 * fl.len();
        let (poses, jq, kins) = self.reduce(d, q);
        let locals: Vec<PoseJet> = poses
            .iter()
            .enumerate()
            .map(|(e, g)| identity_jet(*g, 3 * e, ng))
            .collect();
        let frames = self.frames(&locals, ng);
        let phi = self.load_potential(&frames, lambda, ng);
        let mut grad = jq.transpose() * phi.g();
        let mut hess = jq.transpose() * phi.h() * &jq;
        let mut value = phi.v;
        for (e, (_, f)) in fl.iter().enumerate() {
            let ms = f.moment_scale();
            let o = e * nd;
            let curv = &kins[e].hess_x * phi.g()[3 * e] + &kins[e].hess_y * phi.g()[3 * e + 1];
            let mut block = hess.view_mut((o, o), (nd, nd));
            block += curv;
            for i in 0..nd {
                let k = d.stiffness(i) * ms;
                value += 0.5 * k * q[o + i] * q[o + i];
                grad[o + i] += k * q[o + i];
                hess[(o + i, o + i)] += k;
            }
        }
        (Evaluation { value, grad, hess }, frames, jq)
    }

    fn solve_discretised(&self, d: &dyn Discretisation, warm: Option<&[f64]>) -> ChainSolution {
        self.discretised(d, warm, false)
    }

    /// The discretised equilibrium reached by descent (minimisation of the total potential)
    /// from `q0` at the full load, without the path from rest as a fallback.
    fn descend_discretised(&self, d: &dyn Discretisation, q0: &[f64]) -> ChainSolution {
        self.discretised(d, Some(q0), true)
    }

    fn discretised(
        &self,
        d: &dyn Discretisation,
        warm: Option<&[f64]>,
        descend_only: bool,
    ) -> ChainSolution {
        let nd = d.dofs();
        let fl = self.flexures();
        let n = nd * fl.len();
        let ng = 3 * fl.len();
        let eval =
            |lambda: f64, q: &DVector<f64>| self.discretised_potential(d, lambda, q.as_slice()).0;
        let side = |_lambda: f64, q: &DVector<f64>, v: &DVector<f64>| {
            let (poses, jq, _) = self.reduce(d, q.as_slice());
            let locals: Vec<PoseJet> = poses
                .iter()
                .enumerate()
                .map(|(e, g)| identity_jet(*g, 3 * e, ng))
                .collect();
            let frames = self.frames(&locals, ng);
            let dg = &jq * v;
            let mut score = 0.0;
            for l in &self.loads {
                let (px, py) = self.point(&frames, &l.point, ng);
                score += l.force[0] * px.g().dot(&dg) + l.force[1] * py.g().dot(&dg);
            }
            if score != 0.0 {
                return score;
            }
            match frames.last() {
                Some(t) if t.y.g().dot(&dg) != 0.0 => t.y.g().dot(&dg),
                Some(t) => t.x.g().dot(&dg),
                None => 1.0,
            }
        };
        let gauge = |q: &DVector<f64>| {
            (0..fl.len())
                .flat_map(|e| d.kinematics(&q.as_slice()[e * nd..(e + 1) * nd]).tip)
                .collect::<Vec<f64>>()
        };
        let (out, iterations, message) = match warm.filter(|_| descend_only) {
            Some(q0) => {
                let out = crate::generalised::descend(n, &eval, &side, self.load_size(), q0);
                let iterations = out.iterations;
                (out, iterations, None)
            }
            None => continuation(n, &eval, &side, &gauge, self.load_size(), warm),
        };
        let q = out.q.as_slice();
        let (ev, frames, jq) = self.discretised_potential(d, 1.0, q);
        let lu = ev.hess.clone().lu();
        let compliance = |rows: &[&[f64]]| -> DMatrix<f64> {
            let jg = DMatrix::from_fn(rows.len(), ng, |r, c| rows[r][c]);
            let j = jg * &jq;
            match lu.solve(&j.transpose()) {
                Some(x) => &j * x,
                None => DMatrix::from_element(rows.len(), rows.len(), f64::NAN),
            }
        };
        let mut shapes = Vec::with_capacity(self.links.len());
        let mut starts = Vec::with_capacity(self.links.len());
        let mut e = 0;
        let mut start = self.base;
        for (i, l) in self.links.iter().enumerate() {
            let end = value(&frames[i]);
            let shape = match l {
                Link::Flexure(f) => {
                    let s = d.shape(&q[e * nd..(e + 1) * nd]);
                    e += 1;
                    s.iter()
                        .map(|p| start.transform([p[0] * f.length(), p[1] * f.length()]))
                        .collect()
                }
                Link::Rigid { .. } => vec![[start.x, start.y], [end.x, end.y]],
            };
            shapes.push(shape);
            starts.push(start);
            start = end;
        }
        let (probes, ct) = self.compliances(&frames, ng, &compliance);
        let energy = fl
            .iter()
            .enumerate()
            .map(|(e, (_, f))| energy(d, &q[e * nd..(e + 1) * nd]) * f.moment_scale())
            .sum();
        ChainSolution {
            converged: out.converged,
            stable: out.converged && out.stable,
            message,
            iterations,
            starts,
            ends: frames.iter().map(value).collect(),
            shapes,
            energy,
            base_moment: fl
                .first()
                .map_or(0.0, |(_, f)| d.base_moment(&q[..nd]) * f.moment_scale()),
            probes,
            tip_compliance: Matrix3::from_fn(|i, j| ct[(i, j)]),
            tendon: self.tendon_path(&frames),
            state: q.to_vec(),
        }
    }
}

/// The linearised exact chain at parameters p: per flexure (κ₀, fx, fy) in shooting mode,
/// the tip wrench (fx, fy, m) in wrench mode ([`Chain::node_counts`]).
#[derive(Clone)]
struct ExactEval {
    shots: Vec<Shot>,
    /// Wrench mode: each flexure's multiple-shooting nodes (empty in shooting mode).
    nodes: Vec<Vec<f64>>,
    /// Each flexure is stable as a cantilever under its own tip wrench.
    cantilever_stable: Vec<bool>,
    /// Each flexure's base curvature (non-dimensional).
    base_kappa: Vec<f64>,
    /// Work this evaluation took: shots (shooting mode) or multiple-shooting segment
    /// integrations (wrench mode).
    work: usize,
    /// ∂g_e/∂p_e (user units per non-dimensional p).
    jp: Vec<Matrix3<f64>>,
    /// ∂w_e/∂p_e.
    dwdp: Vec<Matrix3<f64>>,
    /// Residual w + ∂Φ/∂g (user units).
    r: DVector<f64>,
    /// Same, scaled per flexure to non-dimensional.
    r_nd: DVector<f64>,
    /// ∂R/∂p.
    drdp: DMatrix<f64>,
    frames: Vec<PoseJet>,
    phi: Jet,
}

impl Chain {
    /// Evaluate at parameters p; `nodes` (wrench mode) warm-start each flexure's multiple
    /// shooting, empty in shooting mode.
    fn exact_eval(&self, p: &[f64], lambda: f64, nodes: &[Vec<f64>]) -> Option<ExactEval> {
        let fl = self.flexures();
        let n = 3 * fl.len();
        let mut shots = Vec::with_capacity(fl.len());
        let mut jp = Vec::with_capacity(fl.len());
        let mut dwdp = Vec::with_capacity(fl.len());
        let mut locals = Vec::with_capacity(fl.len());
        let mut new_nodes = Vec::with_capacity(nodes.len());
        let mut cantilever_stable = Vec::with_capacity(fl.len());
        let mut base_kappa = Vec::with_capacity(fl.len());
        let mut work = 0;
        let mut w = DVector::zeros(n);
        for (e, (_, f)) in fl.iter().enumerate() {
            let (lin, shot) = if nodes.is_empty() {
                let (k0, a, b) = (p[3 * e], p[3 * e + 1], p[3 * e + 2]);
                // Record the shape: the last evaluation's shots draw the solution.
                let shot = shoot(k0, a, b, true).ok()?;
                work += 1;
                cantilever_stable.push(shot.conjugate_free && shot.d(1, 0) > 0.0);
                base_kappa.push(k0);
                (linearise(f, &shot, a, b), shot)
            } else {
                let (z, sys) =
                    wrench_flexure(&nodes[e], [p[3 * e], p[3 * e + 1], p[3 * e + 2]], &mut work)?;
                cantilever_stable.push(sys.stable());
                base_kappa.push(z[0]);
                new_nodes.push(z);
                linearise_wrench(f, &sys, [p[3 * e], p[3 * e + 1], p[3 * e + 2]])?
            };
            let g = lin.g;
            jp.push(lin.jp);
            dwdp.push(lin.dwdp);
            w[3 * e] = lin.w[0];
            w[3 * e + 1] = lin.w[1];
            w[3 * e + 2] = lin.w[2];
            locals.push(identity_jet(g, 3 * e, n));
            shots.push(shot);
        }
        let frames = self.frames(&locals, n);
        let phi = self.load_potential(&frames, lambda, n);
        let r = &w + phi.g();
        let mut blk_dw = DMatrix::zeros(n, n);
        let mut blk_jp = DMatrix::zeros(n, n);
        for e in 0..fl.len() {
            blk_dw
                .fixed_view_mut::<3, 3>(3 * e, 3 * e)
                .copy_from(&dwdp[e]);
            blk_jp
                .fixed_view_mut::<3, 3>(3 * e, 3 * e)
                .copy_from(&jp[e]);
        }
        let drdp = blk_dw + phi.h() * blk_jp;
        let mut r_nd = r.clone();
        for (e, (_, f)) in fl.iter().enumerate() {
            r_nd[3 * e] /= f.force_scale();
            r_nd[3 * e + 1] /= f.force_scale();
            r_nd[3 * e + 2] /= f.moment_scale();
        }
        if r.iter().any(|v| !v.is_finite()) {
            return None;
        }
        Some(ExactEval {
            shots,
            nodes: new_nodes,
            cantilever_stable,
            base_kappa,
            work,
            jp,
            dwdp,
            r,
            r_nd,
            drdp,
            frames,
            phi,
        })
    }

    /// Newton on the wrench balance from p0 (`nodes`: see [`Chain::exact_eval`]).
    fn exact_newton(
        &self,
        p0: &[f64],
        lambda: f64,
        nodes: &[Vec<f64>],
        iters: &mut usize,
    ) -> Option<(Vec<f64>, ExactEval)> {
        let tol = 1e-11 * (1.0 + self.load_size());
        let mut p = p0.to_vec();
        let mut ev = self.exact_eval(&p, lambda, nodes)?;
        *iters += ev.work;
        for _ in 0..40 {
            let norm = ev.r_nd.amax();
            if norm <= tol {
                return Some((p, ev));
            }
            *iters += 1;
            let step = ev.drdp.clone().lu().solve(&(-&ev.r))?;
            let mut alpha = 1.0;
            let mut accepted = None;
            for _ in 0..12 {
                let pt: Vec<f64> = p
                    .iter()
                    .zip(step.iter())
                    .map(|(a, d)| a + alpha * d)
                    .collect();
                if let Some(et) = self.exact_eval(&pt, lambda, &ev.nodes) {
                    *iters += et.work;
                    if et.r_nd.amax() < norm {
                        accepted = Some((pt, et));
                        break;
                    }
                }
                alpha *= 0.5;
            }
            let (pt, et) = accepted?;
            p = pt;
            ev = et;
        }
        (ev.r_nd.amax() <= tol).then_some((p, ev))
    }

    /// Parameters of every flexure from a discretised equilibrium at load factor `lambda`:
    /// the tip force transmitted at that configuration, and the base curvature from the model
    /// (shooting mode) or the transmitted tip moment (wrench mode).
    fn exact_seed(&self, d: &dyn Discretisation, q: &[f64], lambda: f64) -> Vec<f64> {
        let fl = self.flexures();
        let nd = d.dofs();
        let n = 3 * fl.len();
        let locals: Vec<PoseJet> = fl
            .iter()
            .enumerate()
            .map(|(e, (_, f))| {
                let k = d.kinematics(&q[e * nd..(e + 1) * nd]);
                identity_jet(
                    [f.length() * k.tip[0], f.length() * k.tip[1], k.tip[2]],
                    3 * e,
                    n,
                )
            })
            .collect();
        let frames = self.frames(&locals, n);
        let phi = self.load_potential(&frames, lambda, n);
        let mut p = vec![0.0; n];
        let wrench = self.node_counts().is_some();
        for (e, (_, f)) in fl.iter().enumerate() {
            let fx = -phi.g()[3 * e] / f.force_scale();
            let fy = -phi.g()[3 * e + 1] / f.force_scale();
            if wrench {
                p[3 * e] = fx;
                p[3 * e + 1] = fy;
                p[3 * e + 2] = -phi.g()[3 * e + 2] / f.moment_scale();
            } else {
                // The model's base curvature, made consistent with the transmitted tip moment
                // by Newton on that flexure alone (shooting amplifies a base-curvature error
                // by up to e^√|F|, too much for the chain's Newton under large loads).
                let k0 = d.base_moment(&q[e * nd..(e + 1) * nd]);
                let mu = -phi.g()[3 * e + 2] / f.moment_scale();
                p[3 * e] = crate::elastica::kappa0_for_tip_moment(k0, fx, fy, mu).unwrap_or(k0);
                p[3 * e + 1] = fx;
                p[3 * e + 2] = fy;
            }
        }
        p
    }

    /// Wrench mode: each flexure's tip force bound (Σ|load forces| + tension × route points,
    /// non-dimensional) exceeds what simple shooting resolves
    /// ([`crate::elastica::CLOSED_SINGLE_MAX_FORCE`]); then each flexure is solved by
    /// multiple shooting under its tip wrench, with these segment counts.
    fn node_counts(&self) -> Option<Vec<usize>> {
        let total: f64 = self
            .loads
            .iter()
            .map(|l| l.force[0].hypot(l.force[1]))
            .sum::<f64>()
            + self
                .tendon
                .as_ref()
                .map_or(0.0, |t| t.tension * t.route.len() as f64);
        let bounds: Vec<f64> = self
            .flexures()
            .iter()
            .map(|(_, f)| total / f.force_scale())
            .collect();
        bounds
            .iter()
            .any(|&b| b > crate::elastica::CLOSED_SINGLE_MAX_FORCE)
            .then(|| {
                bounds
                    .iter()
                    .map(|&b| multishoot::segment_count(&[TipLoad::at_tip(b, 0.0, 0.0)]).max(2))
                    .collect()
            })
    }

    /// Wrench mode: multiple-shooting nodes for wrenches p, each flexure solved cold under
    /// its own tip wrench (the load path from rest); empty in shooting mode.
    fn wrench_nodes(&self, p: &[f64]) -> Option<Vec<Vec<f64>>> {
        let Some(counts) = self.node_counts() else {
            return Some(Vec::new());
        };
        let unit = Flexure::new(1.0, 1.0).ok()?;
        counts
            .iter()
            .enumerate()
            .map(|(e, &m)| {
                let load = [TipLoad::at_tip(p[3 * e], p[3 * e + 1], p[3 * e + 2])];
                let eq = ExactElastica.multiple_shooting(&unit, &load, None);
                (eq.status == crate::model::Status::Converged)
                    .then(|| multishoot::resample(&eq.state, m))
            })
            .collect()
    }

    /// The hinge rotations of the many-element model with `n` elements per flexure that
    /// sample an exact chain state (p, ev): q_k = κ(s_k)/N at s_k = (k − ½)/N, κ(s) from
    /// a short shot from the base (shooting mode) or from the nearest node before s (wrench
    /// mode; the force rotated into that node's tangent frame).
    fn exact_to_fem(&self, p: &[f64], ev: &ExactEval, n: usize) -> Option<Vec<f64>> {
        let mut q = Vec::with_capacity(n * ev.shots.len());
        for e in 0..ev.shots.len() {
            let (a, b) = if ev.nodes.is_empty() {
                (p[3 * e + 1], p[3 * e + 2])
            } else {
                (p[3 * e], p[3 * e + 1])
            };
            for k in 0..n {
                let s = (k as f64 + 0.5) / n as f64;
                let (start, theta0, kappa0) = if ev.nodes.is_empty() {
                    (0.0, 0.0, p[3 * e])
                } else {
                    let z = &ev.nodes[e];
                    let m = z.len().div_ceil(2);
                    let j = ((s * m as f64).floor() as usize).min(m - 1);
                    if j == 0 {
                        (0.0, 0.0, z[0])
                    } else {
                        (j as f64 / m as f64, z[2 * j - 1], z[2 * j])
                    }
                };
                let d = s - start;
                let (sn, cs) = theta0.sin_cos();
                let (ar, br) = (a * cs + b * sn, b * cs - a * sn);
                let shot = shoot(kappa0 * d, ar * d * d, br * d * d, false).ok()?;
                q.push(shot.kappa() / d / n as f64);
            }
        }
        q.iter().all(|v| v.is_finite()).then_some(q)
    }

    /// Wrench mode at rest: straight flexures.
    fn rest_nodes(&self) -> Vec<Vec<f64>> {
        self.node_counts()
            .map(|c| c.iter().map(|&m| vec![0.0; 2 * m - 1]).collect())
            .unwrap_or_default()
    }

    /// Stability of an exact equilibrium (see the module docs); `None` when some flexure is
    /// not stable as a cantilever under its own tip wrench, where this test cannot decide.
    fn exact_stable(&self, ev: &ExactEval) -> Option<bool> {
        let nf = ev.shots.len();
        let mut s = DMatrix::zeros(3 * nf, 3 * nf);
        for e in 0..nf {
            if !ev.cantilever_stable[e] {
                return None;
            }
            let c = ev.jp[e] * ev.dwdp[e].try_inverse()?;
            let c = (c + c.transpose()) * 0.5;
            let eig = c.symmetric_eigen();
            let scale = eig.eigenvalues.amax();
            if eig.eigenvalues.min() < -1e-9 * scale {
                return None;
            }
            let root = eig.eigenvalues.map(|v| v.max(0.0).sqrt());
            let sq =
                eig.eigenvectors * Matrix3::from_diagonal(&root) * eig.eigenvectors.transpose();
            s.fixed_view_mut::<3, 3>(3 * e, 3 * e).copy_from(&sq);
        }
        let m = DMatrix::identity(3 * nf, 3 * nf) + &s * ev.phi.h() * &s;
        let m = (&m + m.transpose()) * 0.5;
        Some(m.symmetric_eigen().eigenvalues.min() > 1e-10)
    }

    fn solve_exact(&self, warm: Option<&[f64]>) -> ChainSolution {
        let fl = self.flexures();
        let n = 3 * fl.len();
        let mut iterations = 0;
        let mut message = None;
        let mut found: Option<(Vec<f64>, ExactEval, Option<bool>)> = None;
        let counts = self.node_counts();
        let state_len = n + counts
            .as_ref()
            .map_or(0, |c| c.iter().map(|m| 2 * m - 1).sum());
        let warm = warm.filter(|w| w.iter().all(|v| v.is_finite()));
        // A warm state: p, then (wrench mode) every flexure's nodes; a state of p alone gets
        // its nodes from cold solves of the flexures under their wrenches.
        let warm_start = warm.and_then(|w| {
            if w.len() == state_len {
                let mut nodes = Vec::new();
                let mut at = n;
                for &m in counts.iter().flatten() {
                    nodes.push(w[at..at + 2 * m - 1].to_vec());
                    at += 2 * m - 1;
                }
                Some((w[..n].to_vec(), nodes))
            } else if w.len() == n {
                Some((w.to_vec(), self.wrench_nodes(w)?))
            } else {
                None
            }
        });
        if let Some((w, nodes)) = &warm_start {
            if let Some((p, ev)) = self.exact_newton(w, 1.0, nodes, &mut iterations) {
                if self.exact_stable(&ev) == Some(true) {
                    found = Some((p, ev, None));
                }
            }
        }
        if found.is_none() {
            // Fast path: the smooth curvature model with 8 modes follows the load from rest
            // (the cold-solve rule) and Newton makes its equilibrium exact; accepted when the
            // exact one is next to it (same branch) and stable.
            let scm = SmoothCurvature::new(8).unwrap_or(SmoothCurvature::constant_curvature());
            let seed = self.solve_discretised(&scm, None);
            iterations += seed.iterations;
            if seed.converged && seed.stable {
                if let Some(hit) = self.exact_from_seed(&scm, &seed, 1.0, &mut iterations) {
                    let stable = self.exact_stable(&hit.1);
                    found = Some((hit.0, hit.1, Some(stable.unwrap_or(seed.stable))));
                    message = seed.message.clone();
                }
            }
        }
        if found.is_none() {
            // The exact chain follows the load from rest itself.
            let mut path = ExactChain {
                chain: self,
                iters: 0,
                budget: if counts.is_some() {
                    WRENCH_CHAIN_BUDGET
                } else {
                    EXACT_CHAIN_BUDGET
                },
            };
            let zero = vec![0.0; n];
            if let Some(rest) = self.exact_eval(&zero, 0.0, &self.rest_nodes()) {
                let followed = follow::follow(
                    &mut path,
                    (zero, rest),
                    follow::Steps {
                        first: (2.0 / (1.0 + self.load_size())).min(1.0),
                        min: 1e-6,
                        max: 1.0,
                    },
                );
                iterations += path.iters;
                match followed.stalled {
                    None => {
                        message = follow::fold_message(&followed.folds);
                        let (p, ev) = followed.state;
                        found = Some((p, ev, None));
                    }
                    Some(follow::Stall::Budget) => {
                        message = Some(format!(
                            "no exact equilibrium found: load continuation stalled at {:.1}% of the load",
                            100.0 * followed.lambda
                        ))
                    }
                    Some(follow::Stall::NoStableBeyondFold) => {
                        message = Some(format!(
                            "no exact equilibrium found: no stable equilibrium past the end of the branch loaded from rest at λ = {:.4}",
                            followed.lambda
                        ))
                    }
                }
            }
        }
        let Some((p, ev, seed_stable)) = found else {
            let zero = vec![0.0; n];
            let ev = self.exact_eval(&zero, 0.0, &self.rest_nodes());
            return self.exact_solution(&zero, ev, false, false, message, iterations);
        };
        let stable = match self.exact_stable(&ev) {
            Some(s) => s,
            None => {
                let s = seed_stable.unwrap_or(false);
                message.get_or_insert_with(|| {
                    "a flexure is past its cantilever stability limit; stability judged by SCM-8".into()
                });
                s
            }
        };
        if !stable && message.is_none() {
            message = Some("the equilibrium found is unstable".into());
        }
        if let Some(w) = warm.filter(|w| w.len() == n && seed_stable.is_some()) {
            // Solved afresh although a previous equilibrium was given: if it is far from the
            // one found, the chain snapped through.
            let far = p
                .iter()
                .zip(w)
                .any(|(a, b)| (a - b).abs() > 0.05 * (1.0 + b.abs()));
            if far && stable && message.is_none() {
                message = Some(SNAP_THROUGH.to_string());
            }
        }
        self.exact_solution(&p, Some(ev), true, stable, message, iterations)
    }

    fn exact_solution(
        &self,
        p: &[f64],
        ev: Option<ExactEval>,
        converged: bool,
        stable: bool,
        message: Option<String>,
        iterations: usize,
    ) -> ChainSolution {
        let fl = self.flexures();
        let n = 3 * fl.len();
        let nan = Matrix2::from_element(f64::NAN);
        let Some(ev) = ev else {
            return ChainSolution {
                converged: false,
                stable: false,
                message,
                iterations,
                starts: vec![self.base; self.links.len()],
                ends: vec![self.base; self.links.len()],
                shapes: vec![Vec::new(); self.links.len()],
                energy: f64::NAN,
                base_moment: f64::NAN,
                probes: self.probes.iter().map(|_| ([f64::NAN; 2], nan)).collect(),
                tip_compliance: Matrix3::from_element(f64::NAN),
                tendon: None,
                state: p.to_vec(),
            };
        };
        let mut blk_jp = DMatrix::zeros(n, n);
        for e in 0..fl.len() {
            blk_jp
                .fixed_view_mut::<3, 3>(3 * e, 3 * e)
                .copy_from(&ev.jp[e]);
        }
        let lu = ev.drdp.clone().lu();
        let compliance = |rows: &[&[f64]]| -> DMatrix<f64> {
            let j = DMatrix::from_fn(rows.len(), n, |r, c| rows[r][c]);
            match lu.solve(&j.transpose()) {
                Some(x) => &j * &blk_jp * x,
                None => DMatrix::from_element(rows.len(), rows.len(), f64::NAN),
            }
        };
        let frames = &ev.frames;
        let mut shapes = Vec::new();
        let mut starts = Vec::new();
        let mut start = self.base;
        let mut e = 0;
        let mut energy = 0.0;
        for (i, l) in self.links.iter().enumerate() {
            let end = value(&frames[i]);
            let shape = match l {
                Link::Flexure(f) => {
                    let shot = &ev.shots[e];
                    e += 1;
                    energy += shot.y[4] * f.moment_scale();
                    shot.shape
                        .iter()
                        .map(|q| start.transform([q[0] * f.length(), q[1] * f.length()]))
                        .collect()
                }
                Link::Rigid { .. } => vec![[start.x, start.y], [end.x, end.y]],
            };
            shapes.push(shape);
            starts.push(start);
            start = end;
        }
        let (probes, ct) = self.compliances(frames, n, &compliance);
        ChainSolution {
            converged,
            stable,
            message,
            iterations,
            starts,
            ends: frames.iter().map(value).collect(),
            shapes,
            energy,
            base_moment: fl
                .first()
                .map_or(0.0, |(_, f)| ev.base_kappa[0] * f.moment_scale()),
            probes,
            tip_compliance: Matrix3::from_fn(|i, j| ct[(i, j)]),
            tendon: self.tendon_path(frames),
            state: p.iter().chain(ev.nodes.iter().flatten()).copied().collect(),
        }
    }
}

/// One flexure under its tip wrench p = (fx, fy, m) (non-dimensional, base frame) by multiple
/// shooting from the nodes `z0`: the nodes and the system.
fn wrench_flexure(
    z0: &[f64],
    p: [f64; 3],
    work: &mut usize,
) -> Option<(Vec<f64>, multishoot::System)> {
    let load = [TipLoad::at_tip(p[0], p[1], p[2])];
    let tol = 1e-11 * (1.0 + p[0].hypot(p[1]) + p[2].abs());
    let mut iters = 1;
    let out = multishoot::newton(z0, &load, tol, &mut iters);
    *work += iters * z0.len().div_ceil(2);
    out
}

/// The linearisation of a flexure solved under its tip wrench p (wrench mode): g, ∂g/∂p =
/// its tip compliance, w = p in user units; with a shot-like record of its tip, energy and
/// shape for drawing.
fn linearise_wrench(
    f: &Flexure,
    sys: &multishoot::System,
    p: [f64; 3],
) -> Option<(FlexureLinearisation, Shot)> {
    let (l, fs, ms) = (f.length(), f.force_scale(), f.moment_scale());
    let t = sys.tip();
    let c = sys.tip_compliance()?;
    let lin = FlexureLinearisation {
        g: [l * t[0], l * t[1], t[2]],
        jp: Matrix3::from_fn(|i, j| if i < 2 { l * c[(i, j)] } else { c[(i, j)] }),
        w: [p[0] * fs, p[1] * fs, p[2] * ms],
        dwdp: Matrix3::new(fs, 0.0, 0.0, 0.0, fs, 0.0, 0.0, 0.0, ms),
    };
    let mut y = [0.0; 17];
    y[0] = t[2];
    y[1] = p[2];
    y[2] = t[0];
    y[3] = t[1];
    y[4] = sys.energy();
    let shot = Shot {
        y,
        conjugate_free: sys.stable(),
        shape: sys.shape(),
        max_angle: 0.0,
    };
    Some((lin, shot))
}

/// Largest distance (in [`follow::gauge_distance`]) between a discretised seed's flexure
/// tips and the exact equilibrium Newton reaches from it, for the two to count as one branch.
const SEED_GAUGE: f64 = 0.05;

impl Chain {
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
        c
    }

    /// Every flexure's tip in its own base frame, (x/L, y/L, θ), of an exact evaluation.
    fn exact_gauge(ev: &ExactEval) -> Vec<f64> {
        ev.shots
            .iter()
            .flat_map(|s| [s.y[2], s.y[3], s.y[0]])
            .collect()
    }

    /// The same for discretised coordinates q.
    fn discretised_gauge(&self, d: &dyn Discretisation, q: &[f64]) -> Vec<f64> {
        let nd = d.dofs();
        (0..self.flexures().len())
            .flat_map(|e| d.kinematics(&q[e * nd..(e + 1) * nd]).tip)
            .collect()
    }

    /// Newton from a discretised equilibrium `seed` (of this chain at load factor `lambda`)
    /// to the exact one, when it lands next to the seed ([`SEED_GAUGE`]).
    fn exact_from_seed(
        &self,
        d: &dyn Discretisation,
        seed: &ChainSolution,
        lambda: f64,
        iters: &mut usize,
    ) -> Option<(Vec<f64>, ExactEval)> {
        let p0 = self.exact_seed(d, &seed.state, lambda);
        let nodes = self.wrench_nodes(&p0)?;
        let (p, ev) = self.exact_newton(&p0, lambda, &nodes, iters)?;
        let near = follow::gauge_distance(
            &Self::exact_gauge(&ev),
            &self.discretised_gauge(d, &seed.state),
        ) <= SEED_GAUGE;
        near.then_some((p, ev))
    }
}

/// The exact chain's side of [`follow::follow`]: Newton on the wrench balance from a secant
/// predictor; past the end of the stable branch, the discretised models' descent (SCM-12,
/// else FEM-32, solved cold at that load) made exact by Newton, when it lands next to it.
struct ExactChain<'a> {
    chain: &'a Chain,
    iters: usize,
    /// [`EXACT_CHAIN_BUDGET`], or [`WRENCH_CHAIN_BUDGET`] in wrench mode.
    budget: usize,
}

impl follow::Path for ExactChain<'_> {
    type State = (Vec<f64>, ExactEval);
    fn correct(&mut self, lambda: f64, guess: &Self::State) -> Option<Self::State> {
        self.chain
            .exact_newton(&guess.0, lambda, &guess.1.nodes, &mut self.iters)
    }
    fn stable(&self, s: &Self::State) -> bool {
        // Undecided (a flexure past its cantilever limit) counts as stable while followed
        // continuously from a stable state.
        self.chain.exact_stable(&s.1) != Some(false)
    }
    fn gauge(&self, s: &Self::State) -> Vec<f64> {
        Chain::exact_gauge(&s.1)
    }
    fn predict(
        &self,
        from: &Self::State,
        l0: f64,
        l1: f64,
        before: Option<(&Self::State, f64)>,
    ) -> Self::State {
        match before {
            Some((b, lb)) if l0 > lb => {
                let w = (l1 - l0) / (l0 - lb);
                let mut ev = from.1.clone();
                // Wrench mode: the flexures' nodes extrapolated alike.
                for (z, zb) in ev.nodes.iter_mut().zip(&b.1.nodes) {
                    *z = follow::extrapolate(z, zb, w);
                }
                (follow::extrapolate(&from.0, &b.0, w), ev)
            }
            _ => from.clone(),
        }
    }
    fn pass(&mut self, lambda: f64, past: f64, s: &Self::State) -> Option<(Self::State, f64)> {
        // Descent from the fold state itself: FEM-32 started from the exact shape there
        // (hinge rotations q_k = κ(s_k)/N), minimised at a load just past the fold, then made
        // exact by Newton. FEM-32 places the fold a little apart from the exact one (its
        // discretisation error, ≈ 1e-3 in λ for chains wound several turns), so a landing the
        // exact model cannot reach yet is retried a little further on.
        let fem = crate::fem::ManyElement::new(PASS_ELEMENTS).ok()?;
        let q0 = self.chain.exact_to_fem(&s.0, &s.1, PASS_ELEMENTS)?;
        for beyond in [past, lambda + 2e-3, lambda + 6e-3] {
            let beyond = beyond.min(1.0);
            let seed = self.chain.scaled(beyond).descend_discretised(&fem, &q0);
            self.iters += seed.iterations;
            if seed.converged && seed.stable {
                if let Some(hit) = self
                    .chain
                    .exact_from_seed(&fem, &seed, beyond, &mut self.iters)
                {
                    return Some((hit, beyond));
                }
            }
        }
        None
    }
    fn exhausted(&self) -> bool {
        self.iters > self.budget
    }
}

/// Elements per flexure of the many-element model whose descent leaves a fold of the exact
/// chain (its error, ≈ 8e-3 rad at α_e = 100, is far below [`SEED_GAUGE`]).
const PASS_ELEMENTS: usize = 32;

/// Most work (flexure shots, or multiple-shooting segment integrations) the exact chain may
/// spend following the load from rest, bounding the time of a hopeless load (a chain wound
/// several turns takes a few hundred steps of at most [`follow::MAX_CHANGE`]).
const EXACT_CHAIN_BUDGET: usize = 60_000;

/// The same in wrench mode, in segment integrations (a few µs each).
const WRENCH_CHAIN_BUDGET: usize = 100_000;
