//! The exact chain: every flexure an exact elastica under the wrench the rest of the chain
//! transmits. Its evaluation and linearisation at the flexures' parameters, Newton on the
//! wrench balance, seeds from discretised equilibria, the stability test, and the solve
//! (warm start, the SCM-8 fast path, else the load path from rest).

use nalgebra::{DMatrix, DVector, Matrix3};

use super::kinematics::{identity_jet, linearise};
use super::path::{ExactChain, EXACT_CHAIN_BUDGET, WRENCH_CHAIN_BUDGET};
use super::wrench::{
    linearise_wrench, nodes_from_curvature, shape_single, wrench_flexure, FlexureSeed,
};
use super::{Chain, ChainSolution};
use crate::math::jet::PoseJet;
use crate::math::newton;
use crate::models::elastica::{kappa0_for_tip_moment, shoot, Shot};
use crate::models::follow;
use crate::models::generalised::{Discretisation, SNAP_THROUGH};
use crate::models::scm::SmoothCurvature;

/// The linearised exact chain at parameters p: per flexure its tip wrench (fx, fy, m),
/// non-dimensional, in its base frame ([`Chain::node_counts`]).
#[derive(Clone)]
pub(super) struct ExactEval {
    pub(super) shots: Vec<Shot>,
    /// Each flexure's nodes: κ₀ (simple shooting) or the multiple-shooting unknowns.
    pub(super) nodes: Vec<Vec<f64>>,
    /// Each flexure has no conjugate point with its tip pose held.
    pub(super) conjugate_free: Vec<bool>,
    /// Each flexure's base curvature (non-dimensional).
    pub(super) base_kappa: Vec<f64>,
    /// Work this evaluation took: shots and multiple-shooting segment integrations.
    pub(super) work: usize,
    /// ∂g_e/∂p_e (user units per non-dimensional p).
    pub(super) jp: Vec<Matrix3<f64>>,
    /// ∂w_e/∂p_e.
    pub(super) dwdp: Vec<Matrix3<f64>>,
    /// Residual w + ∂Φ/∂g (user units).
    pub(super) r: DVector<f64>,
    /// Same, scaled per flexure to non-dimensional.
    pub(super) r_nd: DVector<f64>,
    /// ∂R/∂p.
    pub(super) drdp: DMatrix<f64>,
    /// The segments' end-frame jets, for the solution's output only ([`Chain::add_frames`];
    /// Newton takes Φ's derivatives in the tip poses without jets,
    /// [`Chain::load_potential_values`]).
    pub(super) frames: Vec<PoseJet>,
    /// ∇²Φ in the flexures' tip poses.
    pub(super) hess: DMatrix<f64>,
    /// Every flexure's tip pose in its base frame (user units).
    pub(super) gs: Vec<[f64; 3]>,
}

/// Largest distance (in [`follow::gauge_distance`]) between a discretised seed's flexure
/// tips and the exact equilibrium Newton reaches from it, for the two to count as one branch.
pub(super) const SEED_GAUGE: f64 = 0.05;

/// Entries of the chain's n × n Newton matrix (n = 3 × flexures) per work unit charged to
/// the budget for one evaluation of the chain (about a shot's time per 64 entries).
const EVAL_WORK_PER_UNIT: usize = 64;

impl Chain {
    /// Evaluate at tip wrenches p (non-dimensional, per flexure (fx, fy, m) in its base
    /// frame), each flexure solved under its wrench from its `nodes` ([`wrench_flexure`]);
    /// with no nodes, at shooting parameters p = (κ₀, fx, fy) per flexure (one shot each; the
    /// fallback for a flexure past its cantilever limit, where its tip wrench does not fix
    /// its shape, [`Chain::exact_from_seed`]).
    fn exact_eval(&self, p: &[f64], lambda: f64, nodes: &[Vec<f64>]) -> Option<ExactEval> {
        let fl = self.flexures();
        let n = 3 * fl.len();
        let mut shots = Vec::with_capacity(fl.len());
        let mut jp = Vec::with_capacity(fl.len());
        let mut dwdp = Vec::with_capacity(fl.len());
        let mut new_nodes = Vec::with_capacity(nodes.len());
        let mut conjugate_free = Vec::with_capacity(fl.len());
        let mut base_kappa = Vec::with_capacity(fl.len());
        let mut work = 0;
        let mut w = DVector::zeros(n);
        let mut gs = Vec::with_capacity(fl.len());
        for (e, (_, f)) in fl.iter().enumerate() {
            let pe = [p[3 * e], p[3 * e + 1], p[3 * e + 2]];
            let (lin, shot) = if nodes.is_empty() {
                let shot = shoot(pe[0], pe[1], pe[2], true).ok()?;
                work += 1;
                conjugate_free.push(shot.conjugate_free);
                base_kappa.push(pe[0]);
                (linearise(f, &shot, pe[1], pe[2]), shot)
            } else {
                let (z, sys) = wrench_flexure(nodes.get(e)?, pe, &mut work)?;
                conjugate_free.push(sys.conjugate_free());
                base_kappa.push(z[0]);
                new_nodes.push(z);
                linearise_wrench(f, &sys, pe)?
            };
            let g = lin.g;
            gs.push(g);
            jp.push(lin.jp);
            dwdp.push(lin.dwdp);
            w[3 * e] = lin.w[0];
            w[3 * e + 1] = lin.w[1];
            w[3 * e + 2] = lin.w[2];
            shots.push(shot);
        }
        let (_, grad, hess) = self.load_potential_values(&gs, lambda);
        let r = &w + &grad;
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
        let drdp = blk_dw + &hess * blk_jp;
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
            conjugate_free,
            base_kappa,
            work,
            jp,
            dwdp,
            r,
            r_nd,
            drdp,
            frames: Vec::new(),
            hess,
            gs,
        })
    }

    /// Newton on the wrench balance from p0 (`nodes`: see [`Chain::exact_eval`]):
    /// [`crate::math::newton::solve`] with a strict decrease of the non-dimensional residual,
    /// at most 40 steps of 12 halvings; `iters` counts the steps and the evaluations' work,
    /// `cost` the chain's own evaluations (frames, potential, linear solve: O(n²) and more
    /// per evaluation, n = 3 × flexures) in units of [`EVAL_WORK_PER_UNIT`] entries of n², for
    /// work budgets.
    pub(super) fn exact_newton(
        &self,
        p0: &[f64],
        lambda: f64,
        nodes: &[Vec<f64>],
        iters: &mut usize,
        cost: &mut usize,
    ) -> Option<(Vec<f64>, ExactEval)> {
        let n = 3 * p0.len().div_ceil(3);
        let per_eval = (n * n).div_ceil(EVAL_WORK_PER_UNIT);
        let mut evals = 1;
        let settings = newton::Settings {
            tol: 1e-11 * (1.0 + self.load_size()),
            max_iter: 40,
            halvings: 12,
            acceptance: newton::Acceptance::Decrease,
            floor: None,
        };
        let ev = self.exact_eval(p0, lambda, nodes)?;
        let mut work = ev.work;
        let mut steps = 0;
        let out = newton::solve(
            p0.to_vec(),
            ev,
            &settings,
            &mut steps,
            |ev: &ExactEval| ev.r_nd.amax(),
            |ev| ev.drdp.clone().lu().solve(&(-&ev.r)),
            |pt, ev| {
                evals += 1;
                let et = self.exact_eval(pt, lambda, &ev.nodes)?;
                work += et.work;
                Some(et)
            },
        );
        *iters += work + steps;
        *cost += evals * per_eval;
        out
    }

    /// Parameters of every flexure from a discretised equilibrium at load factor `lambda`:
    /// the tip wrench transmitted at that configuration, with the model's base curvature,
    /// tip angle and (for flexures solved by multiple shooting) shape of every flexure
    /// ([`Chain::seed_nodes`]).
    fn exact_seed(
        &self,
        d: &dyn Discretisation,
        q: &[f64],
        lambda: f64,
    ) -> (Vec<f64>, Vec<FlexureSeed>) {
        let counts = self.node_counts();
        let fl = self.flexures();
        let nd = d.dofs();
        let n = 3 * fl.len();
        let gs: Vec<[f64; 3]> = fl
            .iter()
            .enumerate()
            .map(|(e, (_, f))| {
                let k = d.kinematics(&q[e * nd..(e + 1) * nd]);
                [f.length() * k.tip[0], f.length() * k.tip[1], k.tip[2]]
            })
            .collect();
        let (_, grad, _) = self.load_potential_values(&gs, lambda);
        let mut p = vec![0.0; n];
        let mut seeds = Vec::with_capacity(fl.len());
        for (e, (_, f)) in fl.iter().enumerate() {
            p[3 * e] = -grad[3 * e] / f.force_scale();
            p[3 * e + 1] = -grad[3 * e + 1] / f.force_scale();
            p[3 * e + 2] = -grad[3 * e + 2] / f.moment_scale();
            let qe = &q[e * nd..(e + 1) * nd];
            seeds.push(FlexureSeed {
                kappa0: d.base_moment(qe),
                tip_angle: gs[e][2],
                nodes: (counts[e] > 1)
                    .then(|| nodes_from_curvature(|s| d.curvature(qe, s), counts[e]))
                    .flatten(),
            });
        }
        (p, seeds)
    }

    /// Stability of an exact equilibrium (see the module docs): the condensed stiffness
    /// K + ∇²Φ ≻ 0 in the flexures' tip poses, K = blockdiag(C_e⁻¹), C_e = ∂g_e/∂w_e each
    /// flexure's tip compliance. Tested without inverting C_e (singular at a straight
    /// flexure): with C_e = V Λ Vᵀ, S_e = V |Λ|^½ Vᵀ and Σ_e = V sign(Λ) Vᵀ, K + ∇²Φ =
    /// S⁻¹(Σ + S ∇²Φ S)S⁻¹, so the test is Σ + S ∇²Φ S ≻ 0. A flexure past its cantilever
    /// limit (∂m/∂κ₀ < 0 under its dead tip wrench) has a negative eigenvalue in C_e, which
    /// the rest of the chain (a tendon) may hold; each flexure must be stable with its tip
    /// pose held (no conjugate point, [`crate::models::elastica::multishoot::System::conjugate_free`]).
    /// `None` when a flexure has a conjugate point, where this test cannot decide.
    pub(super) fn exact_stable(&self, ev: &ExactEval) -> Option<bool> {
        let nf = ev.shots.len();
        let mut s = DMatrix::zeros(3 * nf, 3 * nf);
        let mut sigma = DMatrix::zeros(3 * nf, 3 * nf);
        for e in 0..nf {
            if !ev.conjugate_free[e] {
                return None;
            }
            let c = ev.jp[e] * ev.dwdp[e].try_inverse()?;
            let c = (c + c.transpose()) * 0.5;
            let eig = c.symmetric_eigen();
            let scale = eig.eigenvalues.amax();
            if !scale.is_finite() {
                return None;
            }
            // Eigenvalues within rounding of zero: a stiff direction (inextensible), +.
            let neg = eig.eigenvalues.map(|v| v < -1e-9 * scale);
            let root =
                eig.eigenvalues.zip_map(
                    &neg,
                    |v, n| {
                        if n {
                            (-v).sqrt()
                        } else {
                            v.max(0.0).sqrt()
                        }
                    },
                );
            let sign = neg.map(|n| if n { -1.0 } else { 1.0 });
            let v = &eig.eigenvectors;
            let sq = v * Matrix3::from_diagonal(&root) * v.transpose();
            let sg = v * Matrix3::from_diagonal(&sign) * v.transpose();
            s.fixed_view_mut::<3, 3>(3 * e, 3 * e).copy_from(&sq);
            sigma.fixed_view_mut::<3, 3>(3 * e, 3 * e).copy_from(&sg);
        }
        let m = sigma + &s * &ev.hess * &s;
        let m = (&m + m.transpose()) * 0.5;
        Some(m.symmetric_eigen().eigenvalues.min() > 1e-10)
    }

    pub(super) fn solve_exact(&self, warm: Option<&[f64]>) -> ChainSolution {
        let fl = self.flexures();
        let n = 3 * fl.len();
        let mut iterations = 0;
        let mut message = None;
        let mut found: Option<(Vec<f64>, ExactEval, Option<bool>)> = None;
        let counts = self.node_counts();
        let state_len = n + counts.iter().map(|m| 2 * m - 1).sum::<usize>();
        let warm = warm.filter(|w| w.iter().all(|v| v.is_finite()));
        // A warm state: p, then every flexure's nodes; a state of p alone (or with nodes for
        // other segment counts) gets its nodes from solves of the flexures under their
        // wrenches.
        let warm_start = warm.and_then(|w| {
            if w.len() == state_len {
                let mut nodes = Vec::new();
                let mut at = n;
                for &m in &counts {
                    nodes.push(w[at..at + 2 * m - 1].to_vec());
                    at += 2 * m - 1;
                }
                Some((w[..n].to_vec(), nodes))
            } else if w.len() == n && counts.iter().all(|&m| m == 1) {
                // Shooting parameters (κ₀, fx, fy) alone.
                Some((w.to_vec(), Vec::new()))
            } else if w.len() >= n {
                Some((
                    w[..n].to_vec(),
                    self.wrench_nodes(&w[..n], &mut iterations)?,
                ))
            } else {
                None
            }
        });
        if let Some((w, nodes)) = &warm_start {
            if let Some((p, ev)) = self.exact_newton(w, 1.0, nodes, &mut iterations, &mut 0) {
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
                cost: 0,
                budget: if counts.iter().any(|&m| m > 1) {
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
            let ev = self
                .exact_eval(&zero, 0.0, &self.rest_nodes())
                .map(|mut ev| {
                    Self::add_shapes(&zero, &mut ev);
                    self.add_frames(&mut ev);
                    ev
                });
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
        let found_len = n + ev.nodes.iter().map(Vec::len).sum::<usize>();
        if let Some(w) = warm.filter(|w| w.len() == found_len && seed_stable.is_some()) {
            // Solved afresh although a previous equilibrium was given: if it is far from the
            // one found, the chain snapped through.
            if crate::models::follow::far_from(&p, &w[..n]) && stable && message.is_none() {
                message = Some(SNAP_THROUGH.to_string());
            }
        }
        let mut ev = ev;
        Self::add_shapes(&p, &mut ev);
        self.add_frames(&mut ev);
        self.exact_solution(&p, Some(ev), true, stable, message, iterations)
    }

    /// The segments' end-frame jets of an evaluation that went without them.
    fn add_frames(&self, ev: &mut ExactEval) {
        if ev.frames.len() != self.links.len() {
            let n = 3 * ev.gs.len();
            let locals: Vec<PoseJet> = (ev.gs.iter().enumerate())
                .map(|(e, &g)| identity_jet(g, 3 * e, n))
                .collect();
            ev.frames = self.frames(&locals, n);
        }
    }

    /// The centre lines of the flexures solved by simple shooting (left out while iterating).
    fn add_shapes(p: &[f64], ev: &mut ExactEval) {
        for (e, shot) in ev.shots.iter_mut().enumerate() {
            if ev.nodes.get(e).is_some_and(|z| z.len() == 1) && shot.shape.is_empty() {
                shot.shape = shape_single(ev.nodes[e][0], p[3 * e], p[3 * e + 1]);
            }
        }
    }

    /// Every flexure's tip in its own base frame, (x/L, y/L, θ), of an exact evaluation.
    pub(super) fn exact_gauge(ev: &ExactEval) -> Vec<f64> {
        ev.shots
            .iter()
            .flat_map(|s| [s.y[2], s.y[3], s.y[0]])
            .collect()
    }

    /// Newton from a discretised equilibrium `seed` (of this chain at load factor `lambda`)
    /// to the exact one, when it lands next to the seed ([`SEED_GAUGE`]).
    pub(super) fn exact_from_seed(
        &self,
        d: &dyn Discretisation,
        seed: &ChainSolution,
        lambda: f64,
        iters: &mut usize,
    ) -> Option<(Vec<f64>, ExactEval)> {
        let (p0, seeds) = self.exact_seed(d, &seed.state, lambda);
        let gauge = self.discretised_gauge(d, &seed.state);
        let near =
            |ev: &ExactEval| follow::gauge_distance(&Self::exact_gauge(ev), &gauge) <= SEED_GAUGE;
        // Nodes from the model's own shapes (multiple shooting, where the model has a
        // curvature field), then by cold solves under the seed's wrenches.
        let shaped = seeds.iter().any(|s| s.nodes.is_some());
        for shapes in [true, false].into_iter().skip(usize::from(!shaped)) {
            let mut pw = p0.clone();
            if let Some(nodes) = self.seed_nodes(&mut pw, &seeds, shapes, iters) {
                if let Some(hit) = self.exact_newton(&pw, lambda, &nodes, iters, &mut 0) {
                    if near(&hit.1) {
                        return Some(hit);
                    }
                }
            }
        }
        // A flexure past its cantilever limit: its tip wrench does not fix its shape, and
        // Newton in wrenches can leave its branch; in shooting parameters (κ₀, fx, fy), κ₀
        // made consistent with the seed's tip moment, it cannot (simple shooting only).
        if !self.node_counts().iter().all(|&m| m == 1) {
            return None;
        }
        let mut ps = p0;
        for (e, seed) in seeds.iter().enumerate() {
            let (fx, fy, mu) = (ps[3 * e], ps[3 * e + 1], ps[3 * e + 2]);
            ps[3 * e] = kappa0_for_tip_moment(seed.kappa0, fx, fy, mu).unwrap_or(seed.kappa0);
            ps[3 * e + 1] = fx;
            ps[3 * e + 2] = fy;
        }
        let hit = self.exact_newton(&ps, lambda, &[], iters, &mut 0)?;
        near(&hit.1).then_some(hit)
    }
}
