//! The exact chain's load path from rest ([`follow::follow`]): Newton from a secant
//! predictor, and past the end of the stable branch a many-element descent started from the
//! exact shape, made exact again; with the work budgets that bound a hopeless load.

use super::exact::ExactEval;
use super::Chain;
use crate::models::elastica::shoot;
use crate::models::follow;

impl Chain {
    /// The hinge rotations of the many-element model with `n` elements per flexure that
    /// sample an exact chain state (p, ev): q_k = κ(s_k)/N at s_k = (k − ½)/N, κ(s) from
    /// a short shot from the nearest node before s (the force rotated into that node's
    /// tangent frame).
    fn exact_to_fem(&self, p: &[f64], ev: &ExactEval, n: usize) -> Option<Vec<f64>> {
        let mut q = Vec::with_capacity(n * ev.shots.len());
        for e in 0..ev.shots.len() {
            // Wrench mode: (fx, fy) of p and the nodes; shooting mode: p = (κ₀, fx, fy).
            let (a, b, z) = match ev.nodes.get(e) {
                Some(z) => (p[3 * e], p[3 * e + 1], z.as_slice()),
                None => (p[3 * e + 1], p[3 * e + 2], &p[3 * e..3 * e + 1]),
            };
            for k in 0..n {
                let s = (k as f64 + 0.5) / n as f64;
                let m = z.len().div_ceil(2);
                let j = ((s * m as f64).floor() as usize).min(m - 1);
                let (start, theta0, kappa0) = if j == 0 {
                    (0.0, 0.0, z[0])
                } else {
                    (j as f64 / m as f64, z[2 * j - 1], z[2 * j])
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
}

/// The exact chain's side of [`follow::follow`]: Newton on the wrench balance from a secant
/// predictor; past the end of the stable branch, the discretised models' descent (SCM-12,
/// else FEM-32, solved cold at that load) made exact by Newton, when it lands next to it.
pub(super) struct ExactChain<'a> {
    pub(super) chain: &'a Chain,
    pub(super) iters: usize,
    /// The chain's own evaluations, in work units (see [`Chain::exact_newton`]).
    pub(super) cost: usize,
    /// [`EXACT_CHAIN_BUDGET`], or [`WRENCH_CHAIN_BUDGET`] with multiple shooting.
    pub(super) budget: usize,
}

impl follow::Path for ExactChain<'_> {
    type State = (Vec<f64>, ExactEval);
    fn correct(&mut self, lambda: f64, guess: &Self::State) -> Option<Self::State> {
        self.chain.exact_newton(
            &guess.0,
            lambda,
            &guess.1.nodes,
            &mut self.iters,
            &mut self.cost,
        )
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
        let fem = crate::models::fem::ManyElement::new(PASS_ELEMENTS).ok()?;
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
        self.iters + self.cost > self.budget
    }
}

/// Elements per flexure of the many-element model whose descent leaves a fold of the exact
/// chain (its error, ≈ 8e-3 rad at α_e = 100, is far below [`SEED_GAUGE`]).
const PASS_ELEMENTS: usize = 32;

/// Most work (flexure shots, multiple-shooting segment integrations, chain evaluations:
/// each a few µs) the exact chain may spend following the load from rest, bounding the time
/// of a hopeless load (a chain wound several turns takes a few hundred steps of at most
/// [`follow::MAX_CHANGE`]).
pub(super) const EXACT_CHAIN_BUDGET: usize = 60_000;

/// The same with a flexure solved by multiple shooting (segment integrations, a few µs each).
pub(super) const WRENCH_CHAIN_BUDGET: usize = 100_000;
