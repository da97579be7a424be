//! Discretised chains (SCM, CC, PRB, FEM): the total potential in the stacked generalised
//! coordinates with its gradient and Hessian through the chain, and its minimisation with
//! load continuation and step-off (see [`crate::models::generalised`]).

use std::cell::RefCell;

use nalgebra::{DMatrix, DVector, Matrix2, Matrix3};

use super::kinematics::{identity_jet, Placement, TipPoseDerivatives};
use super::{Chain, ChainSolution, ProbeCompliance};
use crate::math::jet::PoseJet;
use crate::math::minimize::{minimize, Evaluation, Options};
use crate::models::generalised::{continuation, energy, Discretisation, Kinematics};

/// One massive flexure's weight (see [`Chain::weight_terms`]).
struct WeightTerm {
    flexure: usize,
    jet: crate::math::jet::Jet,
    dq: DVector<f64>,
    dqq: DMatrix<f64>,
    dgq: DMatrix<f64>,
}

/// One massive flexure's weight through its own coordinates q_e (see `Chain::evaluate`):
/// ∂V_w/∂q_e, ∂²V_w/∂q_e² and the row ∂²V_w/∂θ_j∂q_e shared by every flexure j before it.
struct OwnWeight {
    flexure: usize,
    dq: DVector<f64>,
    dqq: DMatrix<f64>,
    mixed: Vec<f64>,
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
        self.lagrangian(d, lambda, q, &[])
    }

    /// The Lagrangian L = V_open + Σ F_k·(p_{k+1} − p_k) of the chain with the tendon route
    /// segments k of `closed` held shut by the forces F_k (world): V without those segments'
    /// tension terms, plus the constraint forces' work. With nothing closed, V itself.
    fn lagrangian(
        &self,
        d: &dyn Discretisation,
        lambda: f64,
        q: &[f64],
        closed: &[(usize, [f64; 2])],
    ) -> (Evaluation, Vec<PoseJet>, DMatrix<f64>) {
        let nd = d.dofs();
        let fl = self.flexures();
        let ng = 3 * fl.len();
        let (frames, jq, kins) = self.discretised_frames(d, q);
        let segments: Vec<usize> = closed.iter().map(|c| c.0).collect();
        let mut phi = self.load_potential_without(&frames, lambda, ng, &segments);
        for (k, f) in closed {
            let (cx, cy) = self.route_gap(&frames, *k, ng);
            phi = phi.add(&cx.scale(f[0]).add(&cy.scale(f[1])));
        }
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

    /// The Lagrangian of `Chain::lagrangian` (V itself with nothing `closed`) without jets:
    /// Φ's gradient and Hessian in the tip poses g by rigid-body derivatives
    /// (`TipPoseDerivatives`, O(flexures²)), carried to q through the block-diagonal
    /// J = ∂g/∂q block by block. Returns the chain's placement and J with it.
    fn evaluate(
        &self,
        d: &dyn Discretisation,
        lambda: f64,
        q: &[f64],
        closed: &[(usize, [f64; 2])],
    ) -> (Evaluation, Placement, DMatrix<f64>) {
        let nd = d.dofs();
        let fl = self.flexures();
        let nf = fl.len();
        let n = nd * nf;
        let (poses, jq, kins) = self.reduce(d, q);
        let p = self.placement(&poses);
        #[cfg(test)]
        if JETS.with(|j| j.get()) {
            return (self.lagrangian(d, lambda, q, closed).0, p, jq);
        }
        let mut acc = TipPoseDerivatives::new(&p);
        let mut value = self.load_terms(&p, lambda, closed, &mut acc);
        // The flexures' weight: a dead force −W g at the centroid, a point of the flexure's
        // start frame at L ĉ(q_e); its dependence on q_e is added below.
        let mut own: Vec<OwnWeight> = Vec::new();
        if let Some(weight) = &self.weight {
            let g = weight.gravity;
            for (e, (i, f)) in fl.iter().enumerate() {
                let mu = weight.mass_per_length[*i];
                if mu <= 0.0 || (g[0] == 0.0 && g[1] == 0.0) {
                    continue;
                }
                let l = f.length();
                let w = lambda * mu * l;
                let phi = [-w * g[0], -w * g[1]];
                let k = d.centroid(&q[e * nd..(e + 1) * nd]);
                let s = *i as i64 - 1;
                let start = p.frame(s);
                let at = start.transform([l * k.tip[0], l * k.tip[1]]);
                value += phi[0] * at[0] + phi[1] * at[1];
                acc.force(s, at, phi);
                // R(θ_S)ᵀ φ, and R(θ_S) L ∂ĉ/∂q_j
                let (sn, cs) = start.angle.sin_cos();
                let a = [cs * phi[0] + sn * phi[1], -sn * phi[0] + cs * phi[1]];
                let dc: Vec<[f64; 2]> = (0..nd)
                    .map(|j| start.rotate([l * k.jac[(0, j)], l * k.jac[(1, j)]]))
                    .collect();
                let dq = DVector::from_fn(nd, |j, _| phi[0] * dc[j][0] + phi[1] * dc[j][1]);
                let dqq = (&k.hess_x * a[0] + &k.hess_y * a[1]) * l;
                // ∂²/∂θ_j∂q_e (every flexure j before e): φ·J R L ∂ĉ/∂q
                let mixed: Vec<f64> = dc.iter().map(|v| -phi[0] * v[1] + phi[1] * v[0]).collect();
                own.push(OwnWeight {
                    flexure: e,
                    dq,
                    dqq,
                    mixed,
                });
            }
        }
        let (gg, hg) = acc.finish(&p);
        value += fl
            .iter()
            .enumerate()
            .map(|(e, (_, f))| energy(d, &q[e * nd..(e + 1) * nd]) * f.moment_scale())
            .sum::<f64>();
        let mut grad = DVector::zeros(n);
        for (e, k) in kins.iter().enumerate() {
            for i in 0..nd {
                grad[e * nd + i] = (0..3).map(|r| k.jac[(r, i)] * gg[3 * e + r]).sum::<f64>();
            }
        }
        // Jᵀ ∇²Φ J block by block: first H J (3·nf × n), then Jᵀ (H J).
        let ng = 3 * nf;
        let mut hj = DMatrix::zeros(ng, n);
        for (j, k) in kins.iter().enumerate() {
            for c in 0..nd {
                let (j0, j1, j2) = (k.jac[(0, c)], k.jac[(1, c)], k.jac[(2, c)]);
                let (h0, h1, h2) = (hg.column(3 * j), hg.column(3 * j + 1), hg.column(3 * j + 2));
                let mut col = hj.column_mut(j * nd + c);
                for r in 0..ng {
                    col[r] = h0[r] * j0 + h1[r] * j1 + h2[r] * j2;
                }
            }
        }
        let mut hess = DMatrix::zeros(n, n);
        for col in 0..n {
            let h = hj.column(col);
            let mut out = hess.column_mut(col);
            for (e, k) in kins.iter().enumerate() {
                for a in 0..nd {
                    out[e * nd + a] = k.jac[(0, a)] * h[3 * e]
                        + k.jac[(1, a)] * h[3 * e + 1]
                        + k.jac[(2, a)] * h[3 * e + 2];
                }
            }
        }
        for OwnWeight {
            flexure: e,
            dq,
            dqq,
            mixed,
        } in &own
        {
            let o = e * nd;
            for i in 0..nd {
                grad[o + i] += dq[i];
            }
            let mut block = hess.view_mut((o, o), (nd, nd));
            block += dqq;
            for (j, k) in kins.iter().enumerate().take(*e) {
                for a in 0..nd {
                    for b in 0..nd {
                        let v = k.jac[(2, a)] * mixed[b];
                        hess[(j * nd + a, o + b)] += v;
                        hess[(o + b, j * nd + a)] += v;
                    }
                }
            }
        }
        for (e, (_, f)) in fl.iter().enumerate() {
            let ms = f.moment_scale();
            let o = e * nd;
            let curv = &kins[e].hess_x * gg[3 * e] + &kins[e].hess_y * gg[3 * e + 1];
            let mut block = hess.view_mut((o, o), (nd, nd));
            block += curv;
            for i in 0..nd {
                let k = d.stiffness(i) * ms;
                grad[o + i] += k * q[o + i];
                hess[(o + i, o + i)] += k;
            }
        }
        (Evaluation { value, grad, hess }, p, jq)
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
        // A route segment closes when its length falls below CLOSED_FRACTION of its length at
        // rest (module docs of `chain`): the evaluations record where and then return NaN, so
        // that Newton and the continuation stop at once.
        let eps: Vec<f64> = match &self.tendon {
            Some(t) if t.tension > 0.0 => {
                let rest = self.placement(&self.reduce(d, &vec![0.0; n]).0);
                rest.route_vectors(self)
                    .iter()
                    .map(|g| CLOSED_FRACTION * g[0].hypot(g[1]))
                    .collect()
            }
            _ => Vec::new(),
        };
        let closing: RefCell<Option<Closing>> = RefCell::new(None);
        let nan = || Evaluation {
            value: f64::NAN,
            grad: DVector::zeros(n),
            hess: DMatrix::zeros(n, n),
        };
        let eval = |lambda: f64, q: &DVector<f64>| {
            if closing.borrow().is_some() {
                return nan();
            }
            let (ev, placed, _) = self.evaluate(d, lambda, q.as_slice(), &[]);
            if lambda > 0.0 && !eps.is_empty() {
                let gaps = placed.route_vectors(self);
                if let Some(k) = gaps
                    .iter()
                    .zip(&eps)
                    .position(|(g, e)| g[0].hypot(g[1]) < *e)
                {
                    *closing.borrow_mut() = Some(Closing {
                        segment: k,
                        lambda,
                        q: q.as_slice().to_vec(),
                    });
                    return nan();
                }
            }
            ev
        };
        let stop = || closing.borrow().is_some();
        let side = |_lambda: f64, q: &DVector<f64>, v: &DVector<f64>| {
            let (poses, jq, _) = self.reduce(d, q.as_slice());
            let placed = self.placement(&poses);
            let dg = &jq * v;
            let along = |r: &[f64]| r.iter().zip(dg.iter()).map(|(a, b)| a * b).sum::<f64>();
            let mut score = 0.0;
            for l in &self.loads {
                let [px, py] = placed.point_jacobian(l.point.segment, placed.point(&l.point));
                score += l.force[0] * along(&px) + l.force[1] * along(&py);
            }
            if score != 0.0 {
                return score;
            }
            let Some(t) = placed.ends.last() else {
                return 1.0;
            };
            let [tx, ty] = placed.point_jacobian(self.links.len() as i64 - 1, [t.x, t.y]);
            if along(&ty) != 0.0 {
                along(&ty)
            } else {
                along(&tx)
            }
        };
        let gauge = |q: &DVector<f64>| {
            (0..fl.len())
                .flat_map(|e| d.kinematics(&q.as_slice()[e * nd..(e + 1) * nd]).tip)
                .collect::<Vec<f64>>()
        };
        let (mut out, mut iterations, mut message) = match warm.filter(|_| descend_only) {
            Some(q0) => {
                let out =
                    crate::models::generalised::descend(n, &eval, &side, self.load_size(), q0);
                let iterations = out.iterations;
                (out, iterations, None)
            }
            None => continuation(n, &eval, &side, &gauge, self.load_size(), warm, &stop),
        };
        let mut closed: Vec<(usize, [f64; 2])> = Vec::new();
        if let Some(c) = closing.take() {
            let (k, t) = (c.segment, self.tendon.as_ref().map_or(0.0, |t| t.tension));
            let meet = if c.lambda < 1.0 {
                format!(
                    "tendon.route[{k}] and tendon.route[{}] meet at λ ≈ {:.4} (tension {:.4})",
                    k + 1,
                    c.lambda,
                    c.lambda * t
                )
            } else {
                format!("tendon.route[{k}] and tendon.route[{}] meet", k + 1)
            };
            match self.hold(d, k, c.lambda, &c.q, &eps) {
                Ok(h) => {
                    iterations += h.iterations;
                    let held: Vec<String> = h
                        .closed
                        .iter()
                        .map(|(j, f)| {
                            format!("tendon.route[{j}]–[{}] with {:.4}", j + 1, f[0].hypot(f[1]))
                        })
                        .collect();
                    message = Some(format!(
                        "closed: {meet}; from there the eyelets touch and the tendon holds them \
                         together ({} of the tension {t})",
                        held.join(", ")
                    ));
                    out.q = DVector::from_vec(h.q);
                    out.converged = true;
                    out.stable = h.stable;
                    closed = h.closed;
                }
                Err(_) if warm.is_some() && !descend_only => {
                    // The warm start may lie past a closure the path from rest handles.
                    let mut sol = self.discretised(d, None, false);
                    sol.iterations += iterations;
                    return sol;
                }
                Err(why) => {
                    // A segment shorter than its eps whose eyelets do not touch yet (within a
                    // hair of closing): the open equilibrium, by descent from there.
                    // Short (a hair from its solution) and refused if the eyelets crossed.
                    let plain = |q: &DVector<f64>| self.evaluate(d, 1.0, q.as_slice(), &[]).0;
                    let opts = Options {
                        gtol: 1e-12 * (1.0 + self.load_size()),
                        max_iter: 4 * HOLD_ITERATIONS,
                        max_step_offs: 0,
                        ..Options::default()
                    };
                    let q0 = DVector::from_column_slice(&c.q);
                    let open = minimize(&plain, q0, &|_, _| 1.0, &opts);
                    iterations += open.iterations;
                    let kept = |q: &[f64]| {
                        let at =
                            |q: &[f64]| self.placement(&self.reduce(d, q).0).route_vectors(self);
                        let (g, g0) = (at(q)[k], at(&c.q)[k]);
                        g[0] * g0[0] + g[1] * g0[1] > 0.0
                    };
                    if open.converged && open.stable && c.lambda >= 1.0 && kept(open.q.as_slice()) {
                        out = open;
                    } else {
                        out.q = DVector::from_vec(c.q);
                        out.converged = false;
                        out.stable = false;
                        message = Some(format!(
                            "the finger closes: {meet}, past which the tendon would pull them \
                             through each other; {why}"
                        ));
                    }
                }
            }
        }
        let q = out.q.as_slice();
        let (ev, placed, jq) = self.evaluate(d, 1.0, q, &closed);
        // With a segment held closed the stiffness is the constrained one: the bordered
        // system [K Jcᵀ; Jc 0] (the eyelets stay together under a small probe load).
        let segs: Vec<usize> = closed.iter().map(|c| c.0).collect();
        let jc = self.gaps(&placed, &jq, &segs).1;
        let lu = bordered(&ev.hess, &jc).lu();
        let compliance = |rows: &[&[f64]]| -> DMatrix<f64> {
            let jg = DMatrix::from_fn(rows.len(), ng, |r, c| rows[r][c]);
            let j = jg * &jq;
            let mut rhs = DMatrix::zeros(n + jc.nrows(), rows.len());
            rhs.rows_mut(0, n).copy_from(&j.transpose());
            match lu.solve(&rhs) {
                Some(x) => &j * x.rows(0, n),
                None => DMatrix::from_element(rows.len(), rows.len(), f64::NAN),
            }
        };
        let frames = placed.value_frames();
        let (starts, shapes) =
            self.segment_shapes(&frames, |e, _| d.shape(&q[e * nd..(e + 1) * nd]));
        let (probes, ct) = self.placed_compliances(&placed, &compliance);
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
            ends: placed.ends.clone(),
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

    /// The gaps c_k = p_{k+1} − p_k (world) of the route segments `segs`, stacked, at the
    /// placement, and their Jacobian ∂c/∂q (2m × N), from the route points' rigid-body
    /// derivatives in g and J = ∂g/∂q.
    fn gaps(
        &self,
        placed: &Placement,
        jq: &DMatrix<f64>,
        segs: &[usize],
    ) -> (DVector<f64>, DMatrix<f64>) {
        let ng = placed.ng();
        let mut c = DVector::zeros(2 * segs.len());
        let mut jg = DMatrix::zeros(2 * segs.len(), ng);
        let Some(t) = &self.tendon else {
            return (c, jg * jq);
        };
        let at = |r: &super::PointRef| {
            let w = placed.point(r);
            (w, placed.point_jacobian(r.segment, w))
        };
        for (i, k) in segs.iter().enumerate() {
            let ((a, [ax, ay]), (b, [bx, by])) = (at(&t.route[*k]), at(&t.route[k + 1]));
            c[2 * i] = b[0] - a[0];
            c[2 * i + 1] = b[1] - a[1];
            for col in 0..ng {
                jg[(2 * i, col)] = bx[col] - ax[col];
                jg[(2 * i + 1, col)] = by[col] - ay[col];
            }
        }
        (c, jg * jq)
    }

    /// Every probe's position and 2×2 compliance, and the 3×3 compliance of the last
    /// segment's end frame, from `compliance` (rows of ∂(point)/∂g → J K⁻¹ Jᵀ): the same as
    /// the jets' `compliances`, from the placement's rigid-body derivatives.
    fn placed_compliances(
        &self,
        placed: &Placement,
        compliance: &dyn Fn(&[&[f64]]) -> DMatrix<f64>,
    ) -> (Vec<ProbeCompliance>, DMatrix<f64>) {
        let probes = self
            .probes
            .iter()
            .map(|p| {
                let w = placed.point(p);
                let [px, py] = placed.point_jacobian(p.segment, w);
                let c = compliance(&[&px, &py]);
                (w, Matrix2::new(c[(0, 0)], c[(0, 1)], c[(1, 0)], c[(1, 1)]))
            })
            .collect();
        let last = self.links.len() as i64 - 1;
        let tip = placed.frame(last);
        let [tx, ty] = placed.point_jacobian(last, [tip.x, tip.y]);
        let ta = placed.angle_jacobian(last);
        (probes, compliance(&[&tx, &ty, &ta]))
    }

    /// The least-squares forces on ∇V_open + Jcᵀ F = 0 for the segments `segs` at (λ, q).
    fn holding_forces(
        &self,
        d: &dyn Discretisation,
        lambda: f64,
        q: &[f64],
        segs: &[usize],
    ) -> Option<Vec<[f64; 2]>> {
        let open: Vec<(usize, [f64; 2])> = segs.iter().map(|k| (*k, [0.0; 2])).collect();
        let (ev, placed, jq) = self.evaluate(d, lambda, q, &open);
        let jc = self.gaps(&placed, &jq, segs).1;
        let f = (&jc * jc.transpose()).lu().solve(&(-(&jc * &ev.grad)))?;
        Some((0..segs.len()).map(|i| [f[2 * i], f[2 * i + 1]]).collect())
    }

    /// The equilibrium with route segment k (and any that close after it) held closed
    /// (module docs of `chain`): Newton on the optimality conditions ∇V_open + Jcᵀ F = 0,
    /// c = 0 (c the gaps, F the forces that hold the eyelets together), continued in λ from
    /// `lambda0` (where the segment closed, at coordinates `q0`) to 1. Valid while every
    /// |F_k| ≤ λT (a tendon pulls with its tension at most: more and the eyelets part).
    fn hold(
        &self,
        d: &dyn Discretisation,
        k: usize,
        lambda0: f64,
        q0: &[f64],
        eps: &[f64],
    ) -> Result<Held, String> {
        let t = self.tendon.as_ref().map_or(0.0, |t| t.tension);
        let gtol = 1e-12 * (1.0 + self.load_size());
        let ctol = 1e-12 * (1.0 + eps.iter().fold(0.0, |a: f64, e| a.max(*e)) / CLOSED_FRACTION);
        let degenerate = "the contact is degenerate (the eyelets cannot be held together)";
        let mut segs = vec![k];
        let mut x = (
            q0.to_vec(),
            self.holding_forces(d, lambda0, q0, &segs)
                .ok_or(degenerate)?,
        );
        let (mut lambda, mut dl, mut iterations) = (lambda0, 1.0 - lambda0, 0);
        let mut done = false;
        for _ in 0..64 {
            let target = (lambda + dl).min(1.0);
            let start = (segs.clone(), x.clone());
            let reached = loop {
                match self.hold_at(d, &segs, target, &x, (gtol, ctol), eps, &mut iterations) {
                    Hold::Closes(j, q) => {
                        segs.push(j);
                        let f = self
                            .holding_forces(d, target, &q, &segs)
                            .ok_or(degenerate)?;
                        x = (q, f);
                    }
                    Hold::Reached(next) => break Some(next),
                    Hold::Failed => break None,
                }
            };
            match reached {
                Some(next) => {
                    let over = next
                        .1
                        .iter()
                        .map(|f| f[0].hypot(f[1]))
                        .enumerate()
                        .find(|(_, f)| *f > target * t * (1.0 + 1e-9));
                    match over {
                        // A segment seen closing in this step that would not stay closed:
                        // seen just before the load at which its eyelets really touch (step
                        // past that load), or a Newton iterate crossed it on the way to an
                        // open state (a shorter step).
                        Some((i, _)) if i >= start.0.len() && dl > 1e-3 => {
                            (segs, x) = start;
                            dl = if target < 1.0 { 1.0 - lambda } else { 0.5 * dl };
                        }
                        Some((_, f)) => {
                            return Err(format!(
                                "held together they would need a force {f:.4} above the tension {:.4} (the eyelets part)",
                                target * t
                            ))
                        }
                        None => {
                            x = next;
                            lambda = target;
                            if lambda >= 1.0 {
                                done = true;
                                break;
                            }
                            dl *= 2.0;
                        }
                    }
                }
                None => {
                    (segs, x) = start;
                    if dl > 1e-3 {
                        dl *= 0.5;
                    } else {
                        break;
                    }
                }
            }
        }
        if !done {
            return Err(format!(
                "no equilibrium with them held together found past λ = {lambda:.4}"
            ));
        }
        let closed: Vec<(usize, [f64; 2])> =
            segs.iter().copied().zip(x.1.iter().copied()).collect();
        let (ev, placed, jq) = self.evaluate(d, 1.0, &x.0, &closed);
        let jc = self.gaps(&placed, &jq, &segs).1;
        Ok(Held {
            q: x.0,
            stable: reduced_positive_definite(&ev.hess, &jc),
            closed,
            iterations,
        })
    }

    /// Newton on [∇L = 0, c = 0] at `lambda` from (q, F) = `x` for the closed segments `segs`,
    /// at most [`HOLD_ITERATIONS`] steps; stops when another segment closes (shorter than its
    /// `eps`, or its eyelets crossed between two iterates).
    #[allow(clippy::too_many_arguments)]
    fn hold_at(
        &self,
        d: &dyn Discretisation,
        segs: &[usize],
        lambda: f64,
        x: &(Vec<f64>, Vec<[f64; 2]>),
        (gtol, ctol): (f64, f64),
        eps: &[f64],
        iterations: &mut usize,
    ) -> Hold {
        let (mut q, mut f) = x.clone();
        let (n, m) = (q.len(), 2 * segs.len());
        let mut before: Option<Vec<[f64; 2]>> = None;
        for _ in 0..HOLD_ITERATIONS {
            let closed: Vec<(usize, [f64; 2])> =
                segs.iter().copied().zip(f.iter().copied()).collect();
            let (ev, placed, jq) = self.evaluate(d, lambda, &q, &closed);
            // An open segment closes when it gets shorter than its eps or when its eyelets
            // pass through each other between two Newton iterates (the gap reverses).
            let vecs = placed.route_vectors(self);
            let crossed = |j: usize| {
                before
                    .as_ref()
                    .is_some_and(|b| b[j][0] * vecs[j][0] + b[j][1] * vecs[j][1] < 0.0)
            };
            if let Some(j) = (0..vecs.len()).find(|&j| {
                !segs.contains(&j) && (vecs[j][0].hypot(vecs[j][1]) < eps[j] || crossed(j))
            }) {
                return Hold::Closes(j, q);
            }
            before = Some(vecs);
            let (c, jc) = self.gaps(&placed, &jq, segs);
            if !ev.grad.iter().chain(c.iter()).all(|v| v.is_finite()) {
                return Hold::Failed;
            }
            if ev.grad.amax() <= gtol && c.amax() <= ctol {
                return Hold::Reached((q, f));
            }
            *iterations += 1;
            let mut rhs = DVector::zeros(n + m);
            rhs.rows_mut(0, n).copy_from(&(-&ev.grad));
            rhs.rows_mut(n, m).copy_from(&(-&c));
            let Some(step) = bordered(&ev.hess, &jc).lu().solve(&rhs) else {
                return Hold::Failed;
            };
            for (qi, s) in q.iter_mut().zip(step.iter()) {
                *qi += s;
            }
            for (i, fi) in f.iter_mut().enumerate() {
                fi[0] += step[n + 2 * i];
                fi[1] += step[n + 2 * i + 1];
            }
        }
        Hold::Failed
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
thread_local! {
    /// Tests: evaluate through the jets (`lagrangian`) instead, to compare whole solves.
    static JETS: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// A tendon route segment is taken as closed when its length falls below this fraction of
/// its length at rest.
pub(crate) const CLOSED_FRACTION: f64 = 1e-3;

/// Most Newton steps of one constrained solve (it starts next to its solution: one that
/// needs more has met another closing).
const HOLD_ITERATIONS: usize = 15;

/// Where a route segment closed during a solve: segment k (route points k, k + 1), the load
/// factor and the coordinates of the evaluation that saw it.
struct Closing {
    segment: usize,
    lambda: f64,
    q: Vec<f64>,
}

/// An equilibrium with route segments held closed, each with the force F (world) that holds
/// it.
struct Held {
    q: Vec<f64>,
    closed: Vec<(usize, [f64; 2])>,
    iterations: usize,
    stable: bool,
}

/// How one constrained Newton solve ended.
enum Hold {
    /// Converged: coordinates and holding forces.
    Reached((Vec<f64>, Vec<[f64; 2]>)),
    /// Another segment closed at these coordinates.
    Closes(usize, Vec<f64>),
    /// No convergence.
    Failed,
}

/// The bordered matrix [H Jᵀ; J 0].
fn bordered(h: &DMatrix<f64>, j: &DMatrix<f64>) -> DMatrix<f64> {
    let (n, m) = (h.nrows(), j.nrows());
    let mut a = DMatrix::zeros(n + m, n + m);
    a.view_mut((0, 0), (n, n)).copy_from(h);
    a.view_mut((n, 0), (m, n)).copy_from(j);
    a.view_mut((0, n), (n, m)).copy_from(&j.transpose());
    a
}

/// Whether H is positive definite on the null space of J (the constrained equilibrium is
/// stable): Zᵀ H Z ≻ 0 with Z an orthonormal basis of ker J, from the projector's
/// eigenvectors.
fn reduced_positive_definite(h: &DMatrix<f64>, j: &DMatrix<f64>) -> bool {
    let n = h.nrows();
    let Some(inv) = (j * j.transpose()).try_inverse() else {
        return false;
    };
    let p = DMatrix::identity(n, n) - j.transpose() * inv * j;
    let eig = p.symmetric_eigen();
    let cols: Vec<usize> = (0..n).filter(|&i| eig.eigenvalues[i] > 0.5).collect();
    let z = DMatrix::from_fn(n, cols.len(), |r, c| eig.eigenvectors[(r, cols[c])]);
    let reduced = z.transpose() * h * &z;
    let scale = reduced.amax().max(1.0);
    let mut shifted = reduced;
    for i in 0..shifted.nrows() {
        shifted[(i, i)] -= 1e-10 * scale;
    }
    shifted.cholesky().is_some()
}

#[cfg(test)]
mod tests {
    use super::super::{Chain, ChainLoad, Link, PointRef, Tendon, Weight};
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

    /// A chain with bent rigid links between and after flexures, loads on a flexure, on rigid
    /// links and on the base, a tendon routed over the base, flexures and rigid links, and
    /// the flexures' weight.
    fn busy_chain(tendon: bool, weight: bool) -> Chain {
        let fl = |l, ei| Link::Flexure(Flexure::new(l, ei).unwrap());
        let pt = |segment, at| PointRef { segment, at };
        let load = |segment, at, force, moment| ChainLoad {
            point: pt(segment, at),
            force,
            moment,
        };
        Chain {
            base: Pose::new(0.3, -0.2, 0.4),
            links: vec![
                fl(1.0, 1.0),
                Link::Rigid {
                    length: 0.7,
                    angle: 0.5,
                },
                fl(0.6, 2.0),
                fl(1.3, 0.5),
                Link::Rigid {
                    length: 2.0,
                    angle: -0.8,
                },
            ],
            loads: vec![
                load(4, [0.2, -0.3], [1.5, -2.0], 0.7),
                load(2, [0.0, 0.1], [-0.4, 0.9], -0.2),
                load(1, [-0.3, 0.2], [0.3, 0.0], 0.1),
                load(-1, [1.0, 0.0], [5.0, 5.0], 1.0),
            ],
            tendon: tendon.then(|| Tendon {
                tension: 1.7,
                route: vec![
                    pt(-1, [0.0, 0.3]),
                    pt(0, [0.0, 0.2]),
                    pt(1, [-0.2, 0.25]),
                    pt(1, [0.0, 0.2]),
                    pt(3, [0.1, -0.2]),
                    pt(4, [0.0, 0.0]),
                ],
            }),
            probes: vec![pt(2, [0.1, 0.1]), pt(-1, [0.0, 1.0]), pt(4, [0.3, 0.0])],
            weight: weight.then(|| Weight {
                gravity: [0.6, -1.7],
                mass_per_length: vec![0.9, 0.0, 1.4, 0.0, 0.0],
            }),
        }
    }

    /// The rigid-body derivatives (`evaluate`) equal the jets (`lagrangian`): value, gradient
    /// and Hessian in q to 1e-10, for dead loads alone, with a tendon, with the weight, and
    /// with tendon route segments held closed by constraint forces; and the tip-pose
    /// potential (`load_potential_values`) equals `load_potential`'s jets.
    #[test]
    fn rigid_body_derivatives_equal_the_jets() {
        let scm = SmoothCurvature::new(3).unwrap();
        let fem = ManyElement::new(4).unwrap();
        let closed = [(1, [0.3, -0.4]), (3, [-0.2, 0.5])];
        for (tendon, weight, with_closed) in [
            (false, false, false),
            (true, false, false),
            (false, true, false),
            (true, true, false),
            (true, true, true),
        ] {
            let chain = busy_chain(tendon, weight);
            let shut: &[(usize, [f64; 2])] = if with_closed { &closed } else { &[] };
            for d in [&scm as &dyn Discretisation, &fem] {
                let n = 3 * d.dofs();
                let q: Vec<f64> = (0..n).map(|i| 0.3 - 0.13 * i as f64).collect();
                let (want, frames, _) = chain.lagrangian(d, 0.8, &q, shut);
                let (got, placed, _) = chain.evaluate(d, 0.8, &q, shut);
                let scale = 1.0 + want.hess.amax();
                let what = format!(
                    "{} tendon {tendon} weight {weight} closed {with_closed}",
                    d.name()
                );
                assert!(
                    (got.value - want.value).abs() < 1e-10 * scale,
                    "{what}: value"
                );
                assert!(
                    (&got.grad - &want.grad).amax() < 1e-10 * scale,
                    "{what}: gradient"
                );
                assert!(
                    (&got.hess - &want.hess).amax() < 1e-10 * scale,
                    "{what}: Hessian"
                );
                for (a, b) in placed.ends.iter().zip(&frames) {
                    assert!(
                        (a.x - b.x.v).abs() + (a.y - b.y.v).abs() + (a.angle - b.angle.v).abs()
                            < 1e-12
                    );
                }
                // the route points, gaps and probe rows
                let ng = placed.ng();
                for p in chain
                    .probes
                    .iter()
                    .chain(chain.tendon.iter().flat_map(|t| &t.route))
                {
                    let (px, py) = chain.point(&frames, p, ng);
                    let w = placed.point(p);
                    let [rx, ry] = placed.point_jacobian(p.segment, w);
                    assert!(
                        (w[0] - px.v).abs() + (w[1] - py.v).abs() < 1e-12,
                        "{what}: point"
                    );
                    for c in 0..ng {
                        assert!(
                            (rx[c] - px.grad()[c]).abs() + (ry[c] - py.grad()[c]).abs() < 1e-12,
                            "{what}: point rows"
                        );
                    }
                }
            }
            if !weight {
                let gs: Vec<[f64; 3]> = (0..3)
                    .map(|e| {
                        [
                            0.9 - 0.1 * e as f64,
                            0.2 * e as f64 - 0.15,
                            0.3 - 0.4 * e as f64,
                        ]
                    })
                    .collect();
                let ng = 9;
                let locals: Vec<_> = gs
                    .iter()
                    .enumerate()
                    .map(|(e, g)| super::identity_jet(*g, 3 * e, ng))
                    .collect();
                let phi = chain.load_potential(&chain.frames(&locals, ng), 0.7, ng);
                let (v, g, h) = chain.load_potential_values(&gs, 0.7);
                assert!((v - phi.v).abs() < 1e-12);
                assert!((&g - phi.g()).amax() < 1e-12);
                assert!((&h - phi.h()).amax() < 1e-12);
            }
        }
    }

    /// Solves through the rigid-body derivatives give the jets' solves: the same
    /// equilibria (1e-10), iterations, stability, messages and compliances — the busy chain
    /// with and without its tendon and weight, cold and warm, SCM-3 and FEM-4.
    #[test]
    fn solves_agree_with_the_jets() {
        let scm = SmoothCurvature::new(3).unwrap();
        let fem = ManyElement::new(4).unwrap();
        let pt = |segment, at| PointRef { segment, at };
        let f = Link::Flexure(Flexure::new(1.0, 1.0).unwrap());
        let pad = |segment, u| ChainLoad {
            point: pt(segment, [u, 0.3]),
            force: [0.0, -0.05],
            moment: 0.0,
        };
        // the page's finger preset, closing at T = 10 (both joints held shut) and T = 4
        let finger = |t: f64| Chain {
            base: Pose::new(0.0, 0.0, 0.0),
            links: vec![
                f,
                Link::Rigid {
                    length: 3.0,
                    angle: 0.0,
                },
                f,
                Link::Rigid {
                    length: 2.5,
                    angle: 0.0,
                },
            ],
            loads: vec![pad(1, -1.5), pad(3, -1.25)],
            tendon: Some(Tendon {
                tension: t,
                route: vec![
                    pt(-1, [-0.2, 0.3]),
                    pt(1, [-2.9, 0.3]),
                    pt(1, [-0.1, 0.3]),
                    pt(3, [-2.4, 0.3]),
                ],
            }),
            probes: vec![pt(1, [-1.5, 0.3]), pt(3, [-1.25, 0.3])],
            weight: None,
        };
        let cases = [(false, false), (true, false), (false, true), (true, true)].map(|(t, w)| {
            (
                format!("tendon {t} weight {w}"),
                busy_chain(t, w).scaled(0.3),
            )
        });
        let fingers = [4.0, 10.0].map(|t| (format!("finger at {t}"), finger(t)));
        for (name, chain) in cases.iter().chain(&fingers) {
            for d in [&scm as &dyn Discretisation, &fem] {
                let solve = |jets: bool, warm: Option<&[f64]>| {
                    super::JETS.with(|j| j.set(jets));
                    let s = chain.solve_discretised(d, warm);
                    super::JETS.with(|j| j.set(false));
                    s
                };
                let (a, b) = (solve(true, None), solve(false, None));
                let what = format!("{} {name}", d.name());
                let same = |a: &super::ChainSolution, b: &super::ChainSolution| {
                    assert_eq!(
                        (a.converged, a.stable, a.iterations, &a.message),
                        (b.converged, b.stable, b.iterations, &b.message),
                        "{what}"
                    );
                    let dq = a.state.iter().zip(&b.state).map(|(x, y)| (x - y).abs());
                    assert!(dq.fold(0.0, f64::max) < 1e-10, "{what}: state");
                    assert!(
                        (a.tip_compliance - b.tip_compliance).amax()
                            < 1e-8 * (1.0 + a.tip_compliance.amax()),
                        "{what}: tip compliance"
                    );
                    for (p, r) in a.probes.iter().zip(&b.probes) {
                        assert!(
                            (p.1 - r.1).amax() < 1e-8 * (1.0 + p.1.amax()),
                            "{what}: probe"
                        );
                    }
                };
                same(&a, &b);
                let moved = chain.scaled(1.1);
                let warm = |jets: bool| {
                    super::JETS.with(|j| j.set(jets));
                    let s = moved.solve_discretised(d, Some(&a.state));
                    super::JETS.with(|j| j.set(false));
                    s
                };
                same(&warm(true), &warm(false));
            }
        }
    }
}
