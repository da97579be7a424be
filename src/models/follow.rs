//! The cold-solve rule, one for every model: the equilibrium returned without a previous
//! result is the one reached by applying the scenario's loads proportionally from the
//! unloaded rest state, λ from 0 to 1, on the stable branch.
//!
//! [`follow`] drives that path for any model: it proposes λ steps, asks the model to
//! correct a predicted state at each, and accepts a step only when the corrected state is
//! stable and **continuous** with the last one — no flexure tip moved by more than
//! [`MAX_CHANGE`] (in L, and radians of tip angle) in one step. A Newton corrector that
//! lands on another root (a wound-up elastica a turn further on, another buckling mode) is
//! refused and the step halved, so a turn of the elastica cannot be skipped.
//!
//! Where no continuous stable step exists down to `dl_min` (the stable branch ends in a
//! fold, or loses stability at a bifurcation), the model's `pass` rule leaves the branch just
//! past that load: the stable equilibrium reached by descent from the last state followed
//! (for the discretised models Newton-on-potential minimisation from it; for the exact
//! elastica the descent along the one-parameter family of shooting solutions,
//! dV/dκ₀ = r·h(L)); where descent has no preferred side (a symmetric bifurcation), the
//! step-off goes toward the side of any transverse load, else toward +y. The fold's λ is
//! recorded and named in the result's message ([`fold_message`]).
//!
//! **The side rule.** Near a symmetric bifurcation the imperfect system's path from rest is
//! continuous and stays on one side: the imperfection ε splits the pitchfork into the natural
//! branch, connected to rest, whose mode amplitude a has the sign of ε's work on the buckling
//! mode from the start (linear response a ∝ ε/(λ* − λ)), and a complementary branch that
//! begins at a fold (Koiter's imperfection sensitivity; Thompson & Hunt, *A General Theory of
//! Elastic Stability*, 1973, ch. 3). Past λ* both stable branches lie within [`MAX_CHANGE`] of
//! the near-straight state, so continuity alone cannot tell them apart: a corrector must land
//! on the equilibrium reached by **descent from its predicted state**, never cross the
//! hilltop (the unstable middle equilibrium) to the mirror branch. The discretised models'
//! correctors minimise the potential from the prediction; the exact elastica checks its Newton
//! root against the descent direction (`elastica::Shooting::correct`). Only an exactly
//! symmetric load reaches the bifurcation itself, where the step-off convention applies.

/// Largest change of any flexure tip in one accepted step: position in units of the
/// flexure length, angle in radians.
pub const MAX_CHANGE: f64 = 0.25;

/// The distance between two gauges (flexure tips as (x/L, y/L, θ) triples, flattened):
/// the largest componentwise difference.
pub fn gauge_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(
        if a.len() == b.len() {
            0.0
        } else {
            f64::INFINITY
        },
        f64::max,
    )
}

/// One model's side of the path following.
pub trait Path {
    /// The model's state (coordinates plus whatever the corrector caches).
    type State: Clone;
    /// Correct `guess` at load factor `lambda`: a converged equilibrium (stable or not), or
    /// `None`.
    fn correct(&mut self, lambda: f64, guess: &Self::State) -> Option<Self::State>;
    /// Whether a converged state is stable.
    fn stable(&self, s: &Self::State) -> bool;
    /// The flexure tips of a state: (x/L, y/L, θ) per flexure, flattened.
    fn gauge(&self, s: &Self::State) -> Vec<f64>;
    /// A first-order predictor for a step from `from` (at `l0`) to `l1`, given the state
    /// before it (`before`, at `lb`) when there is one. Default: the last state.
    fn predict(
        &self,
        from: &Self::State,
        _l0: f64,
        _l1: f64,
        _before: Option<(&Self::State, f64)>,
    ) -> Self::State {
        from.clone()
    }
    /// Leave the stable branch that ends at `lambda` (state `s`, the last followed): the
    /// stable equilibrium reached by descent at `past` (> `lambda`), or at a load a little
    /// further on where the model needs it (returned with it), else `None`.
    fn pass(&mut self, lambda: f64, past: f64, s: &Self::State) -> Option<(Self::State, f64)>;
    /// Whether the work budget is spent (then the path stops where it is).
    fn exhausted(&self) -> bool {
        false
    }
}

/// The secant predictor's coordinates a + w (a − b), from the last state `a` and the one
/// before it `b`, w = (λ₁ − λ₀)/(λ₀ − λ_b).
pub fn extrapolate(a: &[f64], b: &[f64], w: f64) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x + w * (x - y)).collect()
}

/// How the path ended.
#[derive(Debug, Clone)]
pub struct Followed<S> {
    /// The last state followed (at `lambda`).
    pub state: S,
    /// The load factor reached (1 when the full load was reached).
    pub lambda: f64,
    /// Load factors where the stable branch ended and was left by descent.
    pub folds: Vec<f64>,
    /// Why the path stopped before λ = 1, when it did.
    pub stalled: Option<Stall>,
}

/// Why a path stopped short of the full load.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stall {
    /// No stable equilibrium could be reached past a fold.
    NoStableBeyondFold,
    /// The work budget was spent.
    Budget,
}

/// Options of [`follow`].
#[derive(Debug, Clone, Copy)]
pub struct Steps {
    /// First step in λ.
    pub first: f64,
    /// Smallest step before the branch is taken to end (a fold).
    pub min: f64,
    /// Largest step.
    pub max: f64,
}

/// How far past the end of a stable branch (in λ) the descent is taken, and the first step
/// after it: far enough that the new branch is well conditioned for Newton (next to a
/// bifurcation it is steep, ∝ √(λ − λ*)), small enough not to skip anything.
pub const PAST: f64 = 1e-4;

/// Follow the stable branch from `rest` (the state at λ = 0) to λ = 1 (see the module docs).
pub fn follow<P: Path>(path: &mut P, rest: P::State, steps: Steps) -> Followed<P::State> {
    let mut state = rest;
    let mut gauge = path.gauge(&state);
    let mut lambda = 0.0f64;
    let mut before: Option<(P::State, f64)> = None;
    let mut dl = steps.first.clamp(steps.min, steps.max);
    let mut folds = Vec::new();
    // No step has been accepted since the last descent.
    let mut just_passed = false;
    while lambda < 1.0 {
        if path.exhausted() {
            return Followed {
                state,
                lambda,
                folds,
                stalled: Some(Stall::Budget),
            };
        }
        let lt = (lambda + dl).min(1.0);
        let guess = path.predict(&state, lambda, lt, before.as_ref().map(|(s, l)| (s, *l)));
        let accepted = path
            .correct(lt, &guess)
            .filter(|s| path.stable(s))
            .map(|s| {
                let g = path.gauge(&s);
                (s, g)
            })
            .filter(|(_, g)| gauge_distance(g, &gauge) <= MAX_CHANGE);
        match accepted {
            Some((s, g)) => {
                // The next step aims at half the largest change: at most doubled, at least
                // halved.
                let change = gauge_distance(&g, &gauge);
                let grow = (0.5 * MAX_CHANGE / change.max(1e-300)).clamp(0.5, 2.0);
                before = Some((std::mem::replace(&mut state, s), lambda));
                gauge = g;
                lambda = lt;
                dl = (dl * grow).clamp(steps.min, steps.max);
                just_passed = false;
            }
            None if dl > steps.min => dl = (dl * 0.5).max(steps.min),
            None => {
                // The stable branch ends here: leave it by descent just past this load.
                let past = (lambda + PAST.max(steps.min)).min(1.0);
                // A branch left by descent that cannot be followed at all is no fold: the
                // corrector fails there (accuracy), and the path stops.
                let stuck = just_passed;
                match path.pass(lambda, past, &state).filter(|_| !stuck) {
                    Some((s, reached)) if path.stable(&s) && reached > lambda => {
                        folds.push(lambda);
                        gauge = path.gauge(&s);
                        state = s;
                        before = None;
                        lambda = reached.min(1.0);
                        just_passed = true;
                        dl = PAST.clamp(steps.min, steps.max);
                    }
                    _ => {
                        return Followed {
                            state,
                            lambda,
                            folds,
                            stalled: Some(Stall::NoStableBeyondFold),
                        }
                    }
                }
            }
        }
    }
    Followed {
        state,
        lambda,
        folds,
        stalled: None,
    }
}

/// The message of a cold solve whose path from rest passed folds at `folds` (load factors).
pub fn fold_message(folds: &[f64]) -> Option<String> {
    let list: Vec<String> = folds.iter().map(|l| format!("λ = {l:.4}")).collect();
    match list.len() {
        0 => None,
        1 => Some(format!(
            "the branch loaded from rest ends at a fold or bifurcation at {} of the load; continued from the stable equilibrium reached by descent there",
            list[0]
        )),
        _ => Some(format!(
            "the branch loaded from rest ends at folds or bifurcations at {} of the load; each time continued from the stable equilibrium reached by descent there",
            list.join(", ")
        )),
    }
}

/// Is the equilibrium `q` far from the previous one `w` (some coordinate moved by more than
/// 5 % of 1 + its previous size)? A warm start that could not be followed and ended far away:
/// the structure snapped through. The one test of every model and the chains.
pub fn far_from(q: &[f64], w: &[f64]) -> bool {
    q.iter()
        .zip(w)
        .any(|(a, b)| (a - b).abs() > 0.05 * (1.0 + b.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scalar toy with a fold: equilibria of V = x⁴/4 − 3x²/2 − c x, x³ − 3x = c,
    /// c = 6λ − 2; the stable branch x < −1 from x(0) = −2 ends at the fold c = 2 (λ = 2/3).
    struct Cubic;
    impl Path for Cubic {
        type State = f64;
        fn correct(&mut self, lambda: f64, x0: &f64) -> Option<f64> {
            let c = 6.0 * lambda - 2.0;
            let mut x = *x0;
            for _ in 0..50 {
                let f = x * x * x - 3.0 * x - c;
                let d = 3.0 * x * x - 3.0;
                if d.abs() < 1e-14 {
                    return None;
                }
                x -= f / d;
                if f.abs() < 1e-13 {
                    return Some(x);
                }
            }
            None
        }
        fn stable(&self, x: &f64) -> bool {
            3.0 * x * x - 3.0 > 0.0
        }
        fn gauge(&self, x: &f64) -> Vec<f64> {
            vec![*x]
        }
        fn pass(&mut self, lambda: f64, past: f64, x: &f64) -> Option<(f64, f64)> {
            // Descent of V = x⁴/4 − 3x²/2 − c x: from the fold, downhill.
            assert!(past > lambda);
            let c = 6.0 * past - 2.0;
            let mut y = *x;
            for _ in 0..100_000 {
                y -= 1e-3 * (y * y * y - 3.0 * y - c);
            }
            Some((y, past))
        }
    }

    #[test]
    fn stops_at_the_fold_and_descends() {
        // c(0) = −2: roots −2 (stable) and 1 (double); follow the left branch as c rises.
        let mut p = Cubic;
        let rest = p.correct(0.0, &-2.0).unwrap();
        let out = follow(
            &mut p,
            rest,
            Steps {
                first: 0.1,
                min: 1e-6,
                max: 0.2,
            },
        );
        // The left branch x < −1 ends at the fold c = 2 (x = −1), i.e. λ = 2/3.
        assert_eq!(out.stalled, None);
        assert_eq!(out.folds.len(), 1);
        assert!((out.folds[0] - 2.0 / 3.0).abs() < 1e-5, "{:?}", out.folds);
        // Past it, descent lands on the right branch: x³ − 3x − 4 = 0 at λ = 1.
        let x = out.state;
        assert!((x * x * x - 3.0 * x - 4.0).abs() < 1e-9 && x > 1.0, "{x}");
    }
}
