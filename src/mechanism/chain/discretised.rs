//! Discretised chains (SCM, CC, PRB, FEM): the total potential in the stacked generalised
//! coordinates with its gradient and Hessian through the chain, and its minimisation with
//! load continuation and step-off (see [`crate::models::generalised`]).

use nalgebra::{DMatrix, DVector, Matrix3};

use super::kinematics::identity_jet;
use super::output::value;
use super::{Chain, ChainSolution};
use crate::math::jet::PoseJet;
use crate::math::minimize::Evaluation;
use crate::models::generalised::{continuation, energy, Discretisation, Kinematics};

/// One massive flexure's weight (see [`Chain::weight_terms`]).
struct WeightTerm {
    flexure: usize,
    jet: crate::math::jet::Jet,
    dq: DVector<f64>,
    dqq: DMatrix<f64>,
    dgq: DMatrix<f64>,
}

impl Chain {
    /// Local tip poses of every flexure of a discretised chain, their Jacobians stacked
    /// block-diagonally (3 per flexure × N per flexure) and the flexures' kinematics.
    pub(super) fn reduce(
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

    /// The segment end frames (jets in the flexures' tip poses g) at stacked coordinates q,
    /// J = ∂g/∂q and the flexures' kinematics.
    pub(super) fn discretised_frames(
        &self,
        d: &dyn Discretisation,
        q: &[f64],
    ) -> (Vec<PoseJet>, DMatrix<f64>, Vec<Kinematics>) {
        let ng = 3 * self.flexures().len();
        let (poses, jq, kins) = self.reduce(d, q);
        let locals: Vec<PoseJet> = poses
            .iter()
            .enumerate()
            .map(|(e, g)| identity_jet(*g, 3 * e, ng))
            .collect();
        (self.frames(&locals, ng), jq, kins)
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
        let (frames, jq, kins) = self.discretised_frames(d, q);
        let mut phi = self.load_potential(&frames, lambda, ng);
        // The flexures' weight: its dependence on the tip poses g (start frames) joins Φ; its
        // dependence on each flexure's own q (the centroid) is added below.
        let weights = self.weight_terms(d, q, &frames, lambda, ng);
        for w in &weights {
            phi = phi.add(&w.jet);
        }
        let mut grad = jq.transpose() * phi.g();
        let mut hess = jq.transpose() * phi.h() * &jq;
        let mut value = phi.v;
        for w in &weights {
            let o = w.flexure * nd;
            for i in 0..nd {
                grad[o + i] += w.dq[i];
            }
            let mut block = hess.view_mut((o, o), (nd, nd));
            block += &w.dqq;
            // mixed ∂²/∂g∂q_e, carried to q: Jᵀ M and its transpose
            let mixed = jq.transpose() * &w.dgq;
            let mut cols = hess.view_mut((0, o), (q.len(), nd));
            cols += &mixed;
            let mut rows = hess.view_mut((o, 0), (nd, q.len()));
            rows += &mixed.transpose();
        }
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

    /// The weight of every massive flexure as a function of the tip poses g (through its start
    /// frame, a jet with the centroid held) and of its own coordinates: V_w = −W g·(S_xy +
    /// L R(θ_S) ĉ(q)), W = λ μ L, with ∂V_w/∂q_e, ∂²V_w/∂q_e², ∂²V_w/∂g∂q_e.
    fn weight_terms(
        &self,
        d: &dyn Discretisation,
        q: &[f64],
        frames: &[PoseJet],
        lambda: f64,
        ng: usize,
    ) -> Vec<WeightTerm> {
        let Some(weight) = &self.weight else {
            return Vec::new();
        };
        let nd = d.dofs();
        let g = weight.gravity;
        let base = PoseJet::constant(self.base.x, self.base.y, self.base.angle, ng);
        let mut out = Vec::new();
        for (e, (i, f)) in self.flexures().into_iter().enumerate() {
            let mu = weight.mass_per_length[i];
            if mu <= 0.0 || (g[0] == 0.0 && g[1] == 0.0) {
                continue;
            }
            let l = f.length();
            let w = lambda * mu * l;
            let start = if i == 0 { &base } else { &frames[i - 1] };
            let (s, c) = start.angle.sin_cos();
            // gravity in the start frame: a = R(θ)ᵀ g
            let ax = c.scale(g[0]).add(&s.scale(g[1]));
            let ay = c.scale(g[1]).sub(&s.scale(g[0]));
            let k = d.centroid(&q[e * nd..(e + 1) * nd]);
            let (cx, cy) = (l * k.tip[0], l * k.tip[1]);
            let jet = start
                .x
                .scale(g[0])
                .add(&start.y.scale(g[1]))
                .add(&ax.scale(cx))
                .add(&ay.scale(cy))
                .scale(-w);
            let dq = DVector::from_fn(nd, |j, _| {
                -w * l * (ax.v * k.jac[(0, j)] + ay.v * k.jac[(1, j)])
            });
            let dqq = (&k.hess_x * ax.v + &k.hess_y * ay.v) * (-w * l);
            let dgq = DMatrix::from_fn(ng, nd, |r, j| {
                -w * l * (ax.grad()[r] * k.jac[(0, j)] + ay.grad()[r] * k.jac[(1, j)])
            });
            out.push(WeightTerm {
                flexure: e,
                jet,
                dq,
                dqq,
                dgq,
            });
        }
        out
    }

    pub(super) fn solve_discretised(
        &self,
        d: &dyn Discretisation,
        warm: Option<&[f64]>,
    ) -> ChainSolution {
        self.discretised(d, warm, false)
    }

    /// The discretised equilibrium reached by descent (minimisation of the total potential)
    /// from `q0` at the full load, without the path from rest as a fallback.
    pub(super) fn descend_discretised(&self, d: &dyn Discretisation, q0: &[f64]) -> ChainSolution {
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
            let (frames, jq, _) = self.discretised_frames(d, q.as_slice());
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
                let out =
                    crate::models::generalised::descend(n, &eval, &side, self.load_size(), q0);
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
        let (starts, shapes) =
            self.segment_shapes(&frames, |e, _| d.shape(&q[e * nd..(e + 1) * nd]));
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
            profiles: Vec::new(),
        }
    }

    /// The same for discretised coordinates q.
    pub(super) fn discretised_gauge(&self, d: &dyn Discretisation, q: &[f64]) -> Vec<f64> {
        let nd = d.dofs();
        (0..self.flexures().len())
            .flat_map(|e| d.kinematics(&q[e * nd..(e + 1) * nd]).tip)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Chain, ChainLoad, Link, PointRef, Weight};
    use crate::flexure::Flexure;
    use crate::math::pose::Pose;
    use crate::models::fem::ManyElement;
    use crate::models::generalised::Discretisation;
    use crate::models::scm::SmoothCurvature;

    /// The gradient and Hessian of V with the flexures' weight against central differences
    /// of its value: two flexures, a rigid link between, a tip load, gravity off the axes.
    #[test]
    fn weight_derivatives_against_differences() {
        let f = Flexure::new(1.3, 0.8).unwrap();
        let chain = Chain {
            base: Pose::new(0.1, -0.2, 0.4),
            links: vec![
                Link::Flexure(f),
                Link::Rigid {
                    length: 0.7,
                    angle: 0.3,
                },
                Link::Flexure(Flexure::new(0.9, 1.1).unwrap()),
            ],
            loads: vec![ChainLoad {
                point: PointRef {
                    segment: 2,
                    at: [0.1, 0.0],
                },
                force: [0.2, -0.5],
                moment: 0.1,
            }],
            tendon: None,
            probes: vec![],
            weight: Some(Weight {
                gravity: [0.6, -1.7],
                mass_per_length: vec![0.9, 0.0, 1.4],
            }),
        };
        let scm = SmoothCurvature::new(3).unwrap();
        let fem = ManyElement::new(4).unwrap();
        for d in [&scm as &dyn Discretisation, &fem] {
            let n = 2 * d.dofs();
            let q: Vec<f64> = (0..n).map(|i| 0.3 - 0.17 * i as f64).collect();
            let (ev, _, _) = chain.discretised_potential(d, 0.8, &q);
            let v = |q: &[f64]| chain.discretised_potential(d, 0.8, q).0;
            let h = 1e-5;
            for j in 0..n {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[j] += h;
                qm[j] -= h;
                let (ep, em) = (v(&qp), v(&qm));
                let g = (ep.value - em.value) / (2.0 * h);
                assert!(
                    (ev.grad[j] - g).abs() < 1e-7,
                    "{} grad {j}: {} vs {g}",
                    d.name(),
                    ev.grad[j]
                );
                for i in 0..n {
                    let hh = (ep.grad[i] - em.grad[i]) / (2.0 * h);
                    assert!(
                        (ev.hess[(i, j)] - hh).abs() < 1e-6,
                        "{} hess {i} {j}: {} vs {hh}",
                        d.name(),
                        ev.hess[(i, j)]
                    );
                }
            }
        }
    }
}
