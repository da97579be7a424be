//! The exact chain: every flexure an exact elastica under the wrench the rest of the chain
//! transmits. Its evaluation and linearisation at the flexures' parameters, Newton on the
//! wrench balance, seeds from discretised equilibria, the stability test, and the solve
//! (warm start, the SCM-8 fast path, else the load path from rest).

use nalgebra::{DMatrix, DVector, Matrix3};

use super::kinematics::{identity_jet, linearise};
use super::path::{ExactChain, EXACT_CHAIN_BUDGET, WRENCH_CHAIN_BUDGET};
use super::wrench::{linearise_wrench, wrench_flexure};
use super::{Chain, ChainSolution};
use crate::math::jet::{Jet, PoseJet};
use crate::math::newton;
use crate::models::elastica::{shoot, Shot};
use crate::models::follow;
use crate::models::generalised::{Discretisation, SNAP_THROUGH};
use crate::models::scm::SmoothCurvature;

/// The linearised exact chain at parameters p: per flexure (κ₀, fx, fy) in shooting mode,
/// the tip wrench (fx, fy, m) in wrench mode ([`Chain::node_counts`]).
#[derive(Clone)]
pub(super) struct ExactEval {
    pub(super) shots: Vec<Shot>,
    /// Wrench mode: each flexure's multiple-shooting nodes (empty in shooting mode).
    pub(super) nodes: Vec<Vec<f64>>,
    /// Each flexure is stable as a cantilever under its own tip wrench.
    pub(super) cantilever_stable: Vec<bool>,
    /// Each flexure's base curvature (non-dimensional).
    pub(super) base_kappa: Vec<f64>,
    /// Work this evaluation took: shots (shooting mode) or multiple-shooting segment
    /// integrations (wrench mode).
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
    pub(super) frames: Vec<PoseJet>,
    pub(super) phi: Jet,
}

/// Largest distance (in [`follow::gauge_distance`]) between a discretised seed's flexure
/// tips and the exact equilibrium Newton reaches from it, for the two to count as one branch.
pub(super) const SEED_GAUGE: f64 = 0.05;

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

    /// Newton on the wrench balance from p0 (`nodes`: see [`Chain::exact_eval`]):
    /// [`crate::math::newton::solve`] with a strict decrease of the non-dimensional residual,
    /// at most 40 steps of 12 halvings; `iters` counts the steps and the evaluations' work.
    pub(super) fn exact_newton(
        &self,
        p0: &[f64],
        lambda: f64,
        nodes: &[Vec<f64>],
        iters: &mut usize,
    ) -> Option<(Vec<f64>, ExactEval)> {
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
                let et = self.exact_eval(pt, lambda, &ev.nodes)?;
                work += et.work;
                Some(et)
            },
        );
        *iters += work + steps;
        out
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
                p[3 * e] =
                    crate::models::elastica::kappa0_for_tip_moment(k0, fx, fy, mu).unwrap_or(k0);
                p[3 * e + 1] = fx;
                p[3 * e + 2] = fy;
            }
        }
        p
    }

    /// Stability of an exact equilibrium (see the module docs); `None` when some flexure is
    /// not stable as a cantilever under its own tip wrench, where this test cannot decide.
    pub(super) fn exact_stable(&self, ev: &ExactEval) -> Option<bool> {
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

    pub(super) fn solve_exact(&self, warm: Option<&[f64]>) -> ChainSolution {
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
            if crate::models::follow::far_from(&p, w) && stable && message.is_none() {
                message = Some(SNAP_THROUGH.to_string());
            }
        }
        self.exact_solution(&p, Some(ev), true, stable, message, iterations)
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
