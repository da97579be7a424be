//! The exact elastica (reference model): EI θ'' = fx sin θ − fy cos θ, θ(0) = 0,
//! EI θ'(L) = M(θ(L)) (paper 001 eq. 4; paper 002 eqs 3.2–3.5), for dead tip-frame loads.
//!
//! **Method.** Shooting on the base curvature κ₀ = θ'(0). The tip force is known, so the
//! elastica is an initial-value problem in κ₀ alone; the tip-moment residual
//! r(κ₀) = EI θ'(L) − M(θ(L)) is driven to zero by Newton's method. The state is integrated
//! with the variational equations for ∂/∂(κ₀, fx, fy) by an adaptive Dormand–Prince 5(4)
//! scheme at 10⁻¹² tolerance, so r′ and the tip compliance are exact derivatives of the
//! discrete solution (not finite differences). Large loads are reached by load continuation
//! with a tangent predictor, or from a warm start.
//!
//! **Stability.** The second variation of the total potential is
//! δ²V = ∫ EI η′² + (fx cos θ + fy sin θ) η² ds + G η(L)², η(0) = 0 (G = Σ f·Rρ from offset
//! loads). Its Jacobi field is h = ∂θ/∂κ₀. The equilibrium is stable iff h has no zero on
//! (0, L] (no conjugate point) and EI h′(L) + G h(L) = r′(κ₀) > 0 (Sturm–Liouville with the
//! natural end condition). An unstable equilibrium is left along κ₀, to the side of any
//! transverse load, else toward +y, to the next stable root of r.
//!
//! **The side past a bifurcation** ([`crate::models::follow`]'s side rule). Along the
//! one-parameter family of shooting solutions dV/dκ₀ = r·h(L), so a stable root (r′ > 0)
//! reached by descent from a guess κ_g lies where r(κ_g) pushes: (κ₀ − κ_g)·r(κ_g) ≤ 0.
//! Newton from a near-straight guess just past a near-symmetric bifurcation can overshoot the
//! hilltop root to the mirror branch (the issue-26 table: P = 2.6, e = ±2.6·10⁻¹⁰ gave
//! ∓0.392); such a root is refused and the first stable root in the descent direction taken.
//!
//! Internally non-dimensional (L = EI = 1).

pub mod bvp;
pub mod closed;
mod multi;
pub mod multishoot;

use nalgebra::Matrix3;

use crate::flexure::load::{load_size, resultant, step_off_score, Resultant, TipLoad};
use crate::flexure::Flexure;
use crate::math::ode::{self, Settings};
use crate::math::pose::Pose;
use crate::models::follow;
use crate::models::model::{Equilibrium, FlexureModel, Status};
use multi::multi_equilibrium;

/// State size: θ, κ, x, y, energy, then (hθ, hκ, hx, hy) for each of κ₀, fx, fy.
const D: usize = 17;

/// The exact elastica model.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ExactElastica;

/// Tip loads in the flexure's non-dimensional units (L = EI = 1).
fn nondimensional(flexure: &Flexure, loads: &[TipLoad]) -> Vec<TipLoad> {
    let (l, fs) = (flexure.length(), flexure.force_scale());
    loads.iter().map(|t| t.nondimensional(l, fs)).collect()
}

impl ExactElastica {
    /// The equilibrium by multiple shooting alone, whatever the load (the path
    /// [`FlexureModel::equilibrium`] takes past [`CLOSED_SINGLE_MAX_FORCE`]); for comparing
    /// the two shooting methods. At least two segments.
    pub fn multiple_shooting(
        &self,
        flexure: &Flexure,
        loads: &[TipLoad],
        warm: Option<&[f64]>,
    ) -> Equilibrium {
        let nd = nondimensional(flexure, loads);
        let m = multishoot::segment_count(&nd).max(2);
        multi_equilibrium(flexure, &nd, warm, m)
    }
}

/// One integration of the elastica from the base (non-dimensional).
#[derive(Debug, Clone)]
pub struct Shot {
    /// Final state (see the module docs for the layout).
    pub y: [f64; D],
    /// h = ∂θ/∂κ₀ stayed positive on (0, 1].
    pub conjugate_free: bool,
    /// Centre line samples, when recorded.
    pub shape: Vec<[f64; 2]>,
    /// Largest |θ(s)| over the accepted steps.
    pub max_angle: f64,
}

impl Shot {
    /// Tip angle θ(1).
    pub fn angle(&self) -> f64 {
        self.y[0]
    }
    /// Tip curvature κ(1) (= tip moment).
    pub fn kappa(&self) -> f64 {
        self.y[1]
    }
    /// ∂(θ, κ, x, y)(1)/∂p for p = κ₀ (j = 0), fx (1), fy (2).
    pub fn d(&self, var: usize, j: usize) -> f64 {
        self.y[5 + 4 * j + var]
    }
}

const SETTINGS: Settings = Settings {
    rtol: 1e-12,
    atol: 1e-12,
    h_max: 1.0 / 32.0,
    max_steps: 200_000,
    controlled: 4,
};

/// Right-hand side of the elastica θ′ = κ, κ′ = a sin θ − b cos θ, x′ = cos θ, y′ = sin θ,
/// energy′ = κ²/2 (non-dimensional), followed by the variational equations of (θ, κ, x, y) in
/// (D − 5)/4 parameters; the last two parameters are the force components (a, b), the others
/// enter through the initial values only. Shared by simple and multiple shooting.
pub(crate) fn variational_rhs<const D: usize>(y: &[f64; D], a: f64, b: f64) -> [f64; D] {
    let blocks = (D - 5) / 4;
    let (s, c) = y[0].sin_cos();
    let mut d = [0.0; D];
    d[0] = y[1];
    d[1] = a * s - b * c;
    d[2] = c;
    d[3] = s;
    d[4] = 0.5 * y[1] * y[1];
    let q = a * c + b * s;
    for j in 0..blocks {
        let o = 5 + 4 * j;
        let forcing = if j + 2 == blocks {
            s
        } else if j + 1 == blocks {
            -c
        } else {
            0.0
        };
        d[o] = y[o + 1];
        d[o + 1] = q * y[o] + forcing;
        d[o + 2] = -s * y[o];
        d[o + 3] = c * y[o];
    }
    d
}

/// Use the closed form ([`crate::models::elastica::closed`]) in [`shoot`] and `quick_residual`
/// wherever it applies (the ODE elsewhere).
pub const CLOSED_FORM: bool = true;

/// The elastica with base curvature `kappa0` under total force (a, b) (non-dimensional),
/// with variational equations: in closed form where it applies, else integrated
/// ([`shoot_ode`]).
pub fn shoot(kappa0: f64, a: f64, b: f64, record: bool) -> Result<Shot, ode::OdeError> {
    if CLOSED_FORM {
        if let Some(shot) = crate::models::elastica::closed::shoot_closed(kappa0, a, b, record) {
            return Ok(shot);
        }
    }
    shoot_ode(kappa0, a, b, record)
}

/// Integrate the elastica with base curvature `kappa0` under total force (a, b)
/// (non-dimensional), with variational equations (DOPRI5 at 1e-12).
pub fn shoot_ode(kappa0: f64, a: f64, b: f64, record: bool) -> Result<Shot, ode::OdeError> {
    let mut y0 = [0.0; D];
    y0[1] = kappa0;
    y0[5 + 1] = 1.0; // ∂κ(0)/∂κ₀
    let rhs = |_t: f64, y: &[f64; D]| variational_rhs(y, a, b);
    let mut conjugate_free = true;
    let mut max_angle = 0.0f64;
    let mut shape = Vec::new();
    let h0 = (0.2 / (1.0 + kappa0.abs() + a.hypot(b).sqrt())).min(SETTINGS.h_max);
    let y = ode::integrate(rhs, y0, 1.0, h0, &SETTINGS, |t, y| {
        if t > 0.0 && y[5] <= 0.0 {
            conjugate_free = false;
        }
        max_angle = max_angle.max(y[0].abs());
        if record {
            shape.push([y[2], y[3]]);
        }
    })?;
    Ok(Shot {
        y,
        conjugate_free,
        shape,
        max_angle,
    })
}

/// The residual r(κ₀) alone and the largest |θ| (no variational equations; for scans).
pub(crate) fn quick_residual(kappa0: f64, loads: &[TipLoad]) -> Option<(f64, f64)> {
    let f = total_force(loads);
    let (a, b) = (f[0], f[1]);
    if CLOSED_FORM {
        if let Some((theta, kappa, max_angle)) =
            crate::models::elastica::closed::tip_closed(kappa0, a, b)
        {
            return Some((kappa - resultant(loads, theta).moment, max_angle));
        }
    }
    let rhs = |_t: f64, y: &[f64; 2]| {
        let (s, c) = y[0].sin_cos();
        [y[1], a * s - b * c]
    };
    let settings = Settings {
        rtol: 1e-10,
        atol: 1e-10,
        controlled: 2,
        ..SETTINGS
    };
    let mut max_angle = 0.0f64;
    let h0 = (0.2 / (1.0 + kappa0.abs() + a.hypot(b).sqrt())).min(SETTINGS.h_max);
    let y = ode::integrate(rhs, [0.0, kappa0], 1.0, h0, &settings, |_, y| {
        max_angle = max_angle.max(y[0].abs())
    })
    .ok()?;
    let res = resultant(loads, y[0]);
    Some((y[1] - res.moment, max_angle))
}

/// Residual r = κ(1) − M(θ(1)) and its derivative in κ₀, at loads `loads`.
pub(crate) fn residual(shot: &Shot, loads: &[TipLoad]) -> (f64, f64, Resultant) {
    let res = resultant(loads, shot.angle());
    let r = shot.kappa() - res.moment;
    let dr = shot.d(1, 0) + res.g * shot.d(0, 0);
    (r, dr, res)
}

/// A converged root of the shooting residual.
#[derive(Debug, Clone)]
pub(crate) struct Root {
    pub(crate) kappa0: f64,
    pub(crate) shot: Shot,
    pub(crate) dr: f64,
}

impl Root {
    pub(crate) fn stable(&self) -> bool {
        self.shot.conjugate_free && self.dr > 0.0
    }
}

/// Scale of a residual, for tolerances.
fn scale(loads: &[TipLoad]) -> f64 {
    1.0 + load_size(loads)
}

/// Newton's method on r(κ₀) from `k0`, at non-dimensional loads ([`newton_fast`] with the
/// shots of [`shoot`]); the root's shot carries its shape when `record` and it was taken in
/// closed form.
fn newton(k0: f64, loads: &[TipLoad], iters: &mut usize, record: bool) -> Option<Root> {
    newton_fast(k0, loads, iters, record, |k, a, b| {
        shoot(k, a, b, false).ok()
    })
}

/// [`newton_by`] for shots `shoot` that are [`closed::shoot_closed`]'s wherever the closed
/// form applies: the same iterates, iteration count and root bit for bit, at less cost. The
/// iterations take the closed form's tip angle and curvature with their κ₀-derivatives alone
/// ([`closed::tip_dk`], about a quarter of a full shot); the full shot (every variational
/// block, the conjugate-point test, the shape when `record`) is taken where the iteration is
/// forecast to converge, and at the root. Where the closed form refuses any shot on the way,
/// [`newton_by`] with `shoot` from the start.
fn newton_fast(
    k0: f64,
    loads: &[TipLoad],
    iters: &mut usize,
    record: bool,
    shoot: impl Fn(f64, f64, f64) -> Option<Shot>,
) -> Option<Root> {
    let start = *iters;
    if CLOSED_FORM {
        if let Ok(root) = newton_closed(k0, loads, iters, record) {
            return root;
        }
        *iters = start;
    }
    newton_by(k0, loads, iters, shoot)
}

/// The closed form refused a shot.
struct Refused;

/// [`newton_by`]'s iteration with closed-form shots only, value-and-κ₀-derivative shots where
/// the iteration is not forecast to converge ([`newton_fast`]). `Err` where the closed form
/// refuses a shot.
fn newton_closed(
    k0: f64,
    loads: &[TipLoad],
    iters: &mut usize,
    record: bool,
) -> Result<Option<Root>, Refused> {
    use crate::models::elastica::closed::{shoot_closed, tip_dk};
    let f = total_force(loads);
    let full = |k: f64| shoot_closed(k, f[0], f[1], record).ok_or(Refused).map(Some);
    let eval = |k: f64, expect: bool| {
        if expect {
            let shot = full(k)?.ok_or(Refused)?;
            let (r, dr, _) = residual(&shot, loads);
            Ok(Some((Some(shot), r, dr)))
        } else {
            let t = tip_dk(k, f[0], f[1]).ok_or(Refused)?;
            let res = resultant(loads, t[0]);
            Ok(Some((None, t[2] - res.moment, t[3] + res.g * t[1])))
        }
    };
    iterate(k0, loads, iters, eval, full)
}

/// [`newton`] with shots from `shoot` (`None` ends the iteration).
pub(crate) fn newton_by(
    k0: f64,
    loads: &[TipLoad],
    iters: &mut usize,
    shoot: impl Fn(f64, f64, f64) -> Option<Shot>,
) -> Option<Root> {
    let f = total_force(loads);
    let full = |k: f64| Ok::<_, std::convert::Infallible>(shoot(k, f[0], f[1]));
    let eval = |k: f64, _| {
        Ok(full(k)?.map(|shot| {
            let (r, dr, _) = residual(&shot, loads);
            (Some(shot), r, dr)
        }))
    };
    iterate(k0, loads, iters, eval, full).unwrap_or_else(|e| match e {})
}

/// One evaluation of r(κ₀): the shot when a full one was taken, r and ∂r/∂κ₀.
type Evaluation = (Option<Shot>, f64, f64);

/// Newton's iteration on r(κ₀) from `k0` (at most 40 steps, each capped at a quarter of the
/// first-integral bound): `eval(κ₀, expect)` evaluates r, a full shot when `expect` (the step
/// before was forecast by quadratic convergence to land within tolerance); `full(κ₀)` takes the
/// root's full shot where `eval` did not. `Ok(None)` from either ends the iteration, `Err`
/// passes through.
fn iterate<E>(
    k0: f64,
    loads: &[TipLoad],
    iters: &mut usize,
    mut eval: impl FnMut(f64, bool) -> Result<Option<Evaluation>, E>,
    mut full: impl FnMut(f64) -> Result<Option<Shot>, E>,
) -> Result<Option<Root>, E> {
    let bound = kappa_bound(loads);
    let tol = 1e-11 * scale(loads);
    let mut k = k0;
    let mut last_step: Option<f64> = None;
    let mut expect = false;
    for _ in 0..40 {
        *iters += 1;
        let Some((shot, r, dr)) = eval(k, expect)? else {
            return Ok(None);
        };
        if !r.is_finite() {
            return Ok(None);
        }
        // Converged: to tolerance, or to the residual's floor where κ₀ is rounded to the
        // last bit (under large loads r amplifies κ₀'s rounding error by ≈ e^√|F|).
        let floor = tol.max(8.0 * f64::EPSILON * dr.abs() * (1.0 + k.abs()));
        if r.abs() <= floor {
            let shot = match shot {
                Some(s) => s,
                None => match full(k)? {
                    Some(s) => s,
                    None => return Ok(None),
                },
            };
            return Ok(Some(Root {
                kappa0: k,
                shot,
                dr,
            }));
        }
        if dr == 0.0 || !dr.is_finite() {
            return Ok(None);
        }
        let mut step = -r / dr;
        let cap = 0.25 * bound.max(1.0);
        if step.abs() > cap {
            step = cap * step.signum();
        }
        k += step;
        if step.abs() <= 1e-14 * (1.0 + k.abs()) {
            let Some(shot) = full(k)? else {
                return Ok(None);
            };
            let (r, dr, _) = residual(&shot, loads);
            return Ok((r.abs() <= 1e3 * tol).then_some(Root {
                kappa0: k,
                shot,
                dr,
            }));
        }
        // Quadratic convergence: r(k + step) ≈ r·(step / previous step)².
        expect = last_step.is_some_and(|p| (r * (step / p) * (step / p)).abs() <= floor);
        last_step = Some(step);
    }
    Ok(None)
}

/// The base curvature, nearest `k0` by Newton, of the elastica under tip force (fx, fy) and
/// tip moment `m` (non-dimensional), stable or not; `None` when Newton fails.
pub(crate) fn kappa0_for_tip_moment(k0: f64, fx: f64, fy: f64, m: f64) -> Option<f64> {
    newton(k0, &[TipLoad::at_tip(fx, fy, m)], &mut 0, false).map(|r| r.kappa0)
}

pub(crate) fn total_force(loads: &[TipLoad]) -> [f64; 2] {
    resultant(loads, 0.0).force
}

/// A bound on |κ₀| over all equilibria, from the first integral
/// κ²/2 + fx cos θ + fy sin θ = const: κ₀² ≤ M̄² + 4|F|.
pub(crate) fn kappa_bound(loads: &[TipLoad]) -> f64 {
    let f = total_force(loads);
    let mbar: f64 = loads
        .iter()
        .map(|l| l.moment.abs() + l.offset[0].hypot(l.offset[1]) * l.force[0].hypot(l.force[1]))
        .sum();
    (mbar * mbar + 4.0 * f[0].hypot(f[1])).sqrt() * 1.05 + 1e-9
}

/// Find a root of r in [lo, hi] where r changes sign, by safeguarded Newton.
pub(crate) fn refine(
    mut lo: f64,
    mut hi: f64,
    mut rlo: f64,
    loads: &[TipLoad],
    iters: &mut usize,
) -> Option<Root> {
    let f = total_force(loads);
    let tol = 1e-11 * scale(loads);
    let mut k = 0.5 * (lo + hi);
    for _ in 0..100 {
        *iters += 1;
        let shot = shoot(k, f[0], f[1], false).ok()?;
        let (r, dr, _) = residual(&shot, loads);
        if r.abs() <= tol || (hi - lo).abs() < 1e-15 * (1.0 + k.abs()) {
            return Some(Root {
                kappa0: k,
                shot,
                dr,
            });
        }
        if (r > 0.0) == (rlo > 0.0) {
            lo = k;
            rlo = r;
        } else {
            hi = k;
        }
        let kn = k - r / dr;
        let (a, b) = if lo < hi { (lo, hi) } else { (hi, lo) };
        k = if dr != 0.0 && kn > a && kn < b {
            kn
        } else {
            0.5 * (lo + hi)
        };
    }
    None
}

/// Scan κ₀ from `start` in direction `dir` to the bound, returning the first stable root.
fn scan_for_stable(start: f64, dir: f64, loads: &[TipLoad], iters: &mut usize) -> Option<Root> {
    let bound = kappa_bound(loads);
    let n = 400;
    let step = dir * (2.0 * bound).max(1e-3) / n as f64;
    let eval = |k: f64| quick_residual(k, loads).map(|r| r.0);
    let mut k = start + 1e-6 * step.signum() * (1.0 + start.abs());
    let mut r = eval(k)?;
    for _ in 0..(2 * n) {
        let kn = k + step;
        if kn.abs() > bound + step.abs() {
            break;
        }
        *iters += 1;
        let rn = eval(kn)?;
        if (rn > 0.0) != (r > 0.0) {
            if let Some(root) = refine(k, kn, r, loads, iters) {
                if root.stable() {
                    return Some(root);
                }
            }
        }
        k = kn;
        r = rn;
    }
    None
}

/// Outcome of the non-dimensional solve.
struct Solved {
    root: Option<Root>,
    iterations: usize,
    message: Option<String>,
}

fn scaled(loads: &[TipLoad], s: f64) -> Vec<TipLoad> {
    loads.iter().map(|l| l.scaled(s)).collect()
}

/// Leave an unstable root toward a stable one (see the module docs).
fn step_off(root: Root, loads: &[TipLoad], iters: &mut usize) -> (Root, bool) {
    let d = [root.shot.d(2, 0), root.shot.d(3, 0)];
    let dir = if step_off_score(d, loads) >= 0.0 {
        1.0
    } else {
        -1.0
    };
    for dir in [dir, -dir] {
        if let Some(s) = scan_for_stable(root.kappa0, dir, loads, iters) {
            return (s, true);
        }
    }
    (root, false)
}

/// The exact single flexure's side of [`follow::follow`]: Newton on r(κ₀) from the tangent
/// predictor, shots from `shoot`; past the end of the stable branch, descent along the
/// family of shooting solutions ([`descend`]).
struct Shooting<'a, F: Fn(f64, f64, f64) -> Option<Shot>> {
    unit: &'a [TipLoad],
    shoot: F,
    iters: usize,
    /// A shot was refused (the closed form does not apply on the way).
    unavailable: bool,
}

impl<F: Fn(f64, f64, f64) -> Option<Shot>> follow::Path for Shooting<'_, F> {
    type State = Root;
    fn correct(&mut self, lambda: f64, guess: &Root) -> Option<Root> {
        let here = scaled(self.unit, lambda);
        let sh = &self.shoot;
        let refused = std::cell::Cell::new(false);
        let root = newton_fast(guess.kappa0, &here, &mut self.iters, false, |k, a, b| {
            let s = sh(k, a, b);
            refused.set(refused.get() | s.is_none());
            s
        });
        self.unavailable |= refused.get();
        let root = root?;
        if !root.stable() {
            return Some(root);
        }
        // The side rule: a stable root (r′ > 0) reached by descent from the guess lies on
        // the side where r(guess) pushes, (κ₀ − κ_g)·r(κ_g) ≤ 0. Newton landing beyond the
        // guess on the other side crossed an unstable root between them — past a
        // near-symmetric bifurcation, the hilltop between the two buckled branches — onto
        // the mirror branch: the root reached by descent from the guess is taken instead.
        self.iters += 1;
        let (rg, _) = quick_residual(guess.kappa0, &here)?;
        if (root.kappa0 - guess.kappa0) * rg <= 0.0 {
            return Some(root);
        }
        let dir = -rg.signum();
        scan_for_stable(guess.kappa0, dir, &here, &mut self.iters)
            .filter(|r| (r.kappa0 - guess.kappa0) * dir > 0.0)
    }
    fn stable(&self, r: &Root) -> bool {
        r.stable()
    }
    fn gauge(&self, r: &Root) -> Vec<f64> {
        vec![r.shot.y[2], r.shot.y[3], r.shot.y[0]]
    }
    fn predict(&self, r: &Root, l0: f64, l1: f64, _: Option<(&Root, f64)>) -> Root {
        Root {
            kappa0: r.kappa0 + tangent(r, self.unit, l0) * (l1 - l0),
            ..r.clone()
        }
    }
    fn pass(&mut self, _lambda: f64, past: f64, r: &Root) -> Option<(Root, f64)> {
        let here = scaled(self.unit, past);
        descend(r, &here, &mut self.iters).map(|r| (r, past))
    }
    fn exhausted(&self) -> bool {
        self.iters > SHOT_BUDGET
    }
}

/// Most shots one cold exact solve may spend following the load.
const SHOT_BUDGET: usize = 20_000;

/// The stable equilibrium reached from `from` (a root at a slightly smaller load, where the
/// stable branch ended) by descent along the one-parameter family of shooting solutions at
/// `loads`: along it dV/dκ₀ = r(κ₀)·h(L) (h = ∂θ/∂κ₀), so descent moves κ₀ against the sign
/// of r·h(L) to the first stable root. Where `from` is still a root (a bifurcation, where the
/// straight beam turns unstable), the step-off rule decides the side.
fn descend(from: &Root, loads: &[TipLoad], iters: &mut usize) -> Option<Root> {
    let h1 = from.shot.d(0, 0);
    let tol = 1e-9 * scale(loads);
    let r = quick_residual(from.kappa0, loads).map(|r| r.0)?;
    if r.abs() <= tol || h1 == 0.0 {
        let (root, moved) = step_off(from.clone(), loads, iters);
        return moved.then_some(root);
    }
    let dir = -(r * h1).signum();
    scan_for_stable(from.kappa0, dir, loads, iters)
        .or_else(|| scan_for_stable(from.kappa0, -dir, loads, iters))
}

/// The cold-solve rule ([`crate::models::follow`]) for one exact flexure at non-dimensional loads,
/// shots from `shoot`: the followed path and the shots spent, or `None` when a shot was
/// refused on the way and the path did not reach the full load, or passed a fold: a refused
/// shot fails the corrector as the end of the stable branch does, so such a fold may be the
/// refusal's and the descent past it can land on a wound-up equilibrium (a flexure of length
/// 3 with a lever of 20 under (3, 3): tip angle 7.05 rad at 32× the energy of the 0.785 rad
/// equilibrium every other model finds, the closed form refusing near its separatrix).
fn follow_exact(
    loads: &[TipLoad],
    dl_min: f64,
    shoot: impl Fn(f64, f64, f64) -> Option<Shot>,
) -> Option<(follow::Followed<Root>, usize)> {
    let mut path = Shooting {
        unit: loads,
        shoot,
        iters: 0,
        unavailable: false,
    };
    let rest = Root {
        kappa0: 0.0,
        shot: rest_shot(),
        dr: 1.0,
    };
    let followed = follow::follow(
        &mut path,
        rest,
        follow::Steps {
            first: (2.0 / scale(loads)).min(1.0),
            min: dl_min,
            max: 1.0,
        },
    );
    (!path.unavailable || (followed.stalled.is_none() && followed.folds.is_empty()))
        .then_some((followed, path.iters))
}

/// The straight beam unloaded (κ₀ = a = b = 0), in closed form: θ = κ = y = 0, x = s, and the
/// variational blocks are polynomials in s — ∂/∂κ₀: hκ = 1, hθ = s, hy = s²/2; ∂/∂a: 0 (its
/// forcing sin θ vanishes); ∂/∂b (forcing −cos θ = −1): hκ = −s, hθ = −s²/2, hy = −s³/6; every
/// ∂x = 0 — at s = 1. The integration [`shoot_ode`] gives the same to rounding at 5 µs.
fn rest_shot() -> Shot {
    let mut y = [0.0; D];
    y[2] = 1.0;
    y[5..9].copy_from_slice(&[1.0, 1.0, 0.0, 0.5]);
    y[13..17].copy_from_slice(&[-0.5, -1.0, 0.0, -1.0 / 6.0]);
    Shot {
        y,
        conjugate_free: true,
        shape: Vec::new(),
        max_angle: 0.0,
    }
}

/// κ₀ of a warm-start state: its first entry in either layout (simple or multiple shooting).
fn warm_kappa0(warm: Option<&[f64]>) -> Option<f64> {
    warm.and_then(|w| w.first().copied())
        .filter(|k| k.is_finite())
}

fn solve_nd(loads: &[TipLoad], warm: Option<&[f64]>) -> Solved {
    let mut iters = 0;
    let warm_k0 = warm_kappa0(warm);
    if let Some(k) = warm_k0 {
        if let Some(root) = newton(k, loads, &mut iters, true) {
            if root.stable() {
                return Solved {
                    root: Some(root),
                    iterations: iters,
                    message: None,
                };
            }
        }
    }
    let followed = follow_exact(loads, 1e-6, |k, a, b| shoot(k, a, b, false).ok());
    let Some((followed, shots)) = followed else {
        return Solved {
            root: None,
            iterations: iters,
            message: Some("no equilibrium found: a shot failed on the way from rest".into()),
        };
    };
    iters += shots;
    if let Some(stall) = followed.stalled {
        return Solved {
            root: None,
            iterations: iters,
            message: Some(stall_message(stall, followed.lambda)),
        };
    }
    let root = followed.state;
    let mut message = follow::fold_message(&followed.folds);
    // A previous equilibrium was given but could not be followed, and the one found lies
    // elsewhere: the beam snapped through.
    if let Some(w) = warm_k0 {
        if message.is_none() && follow::far_from(&[root.kappa0], &[w]) {
            message = Some(crate::models::generalised::SNAP_THROUGH.to_string());
        }
    }
    Solved {
        root: Some(root),
        iterations: iters,
        message,
    }
}

/// The message of a cold exact solve that stopped short of the full load.
fn stall_message(stall: follow::Stall, lambda: f64) -> String {
    match stall {
        follow::Stall::NoStableBeyondFold => format!(
            "no equilibrium found: no stable equilibrium past the end of the branch loaded from rest at λ = {lambda:.4}"
        ),
        follow::Stall::Budget => format!(
            "no equilibrium found: load continuation stalled at {:.1}% of the load",
            100.0 * lambda
        ),
    }
}

/// dκ₀/dλ along the load path λ·loads at a root (λ = `lambda`).
fn tangent(root: &Root, unit: &[TipLoad], lambda: f64) -> f64 {
    let f = total_force(unit);
    let res1 = resultant(unit, root.shot.angle());
    let s = &root.shot;
    let dk1 = s.d(1, 1) * f[0] + s.d(1, 2) * f[1];
    let dth = s.d(0, 1) * f[0] + s.d(0, 2) * f[1];
    let dr_dl = dk1 - res1.moment + lambda * res1.g * dth;
    if root.dr.abs() > 1e-12 {
        -dr_dl / root.dr
    } else {
        0.0
    }
}

impl FlexureModel for ExactElastica {
    fn name(&self) -> &'static str {
        "exact"
    }

    fn equilibrium(
        &self,
        flexure: &Flexure,
        loads: &[TipLoad],
        warm: Option<&[f64]>,
    ) -> Equilibrium {
        let nd = nondimensional(flexure, loads);
        let m = multishoot::segment_count(&nd);
        if m > 1 {
            if let Some(eq) = closed_single(flexure, &nd, warm) {
                return eq;
            }
            return multi_equilibrium(flexure, &nd, warm, m);
        }
        let solved = solve_nd(&nd, warm);
        let Some(root) = solved.root else {
            return Equilibrium {
                status: Status::NotConverged,
                stable: false,
                message: solved.message,
                tip: Pose::default(),
                tip_compliance: Matrix3::from_element(f64::NAN),
                energy: f64::NAN,
                base_moment: f64::NAN,
                shape: Vec::new(),
                state: Vec::new(),
                iterations: solved.iterations,
            };
        };
        from_root(flexure, &nd, &root, solved.iterations, solved.message)
    }

    /// Newton from the warm κ₀ by simple shooting (integrated, or in closed form up to
    /// [`CLOSED_SINGLE_MAX_FORCE`] where one shot would amplify errors); the root kept whether
    /// or not it is stable. Past that range `None` (multiple shooting decides).
    fn stationary(
        &self,
        flexure: &Flexure,
        loads: &[TipLoad],
        warm: &[f64],
    ) -> Option<Equilibrium> {
        let nd = nondimensional(flexure, loads);
        let k = warm_kappa0(Some(warm))?;
        let mut iters = 0;
        let root = if multishoot::segment_count(&nd) > 1 {
            let f = total_force(&nd);
            if !CLOSED_FORM || f[0].hypot(f[1]) > CLOSED_SINGLE_MAX_FORCE {
                return None;
            }
            let closed = |k, a, b| crate::models::elastica::closed::shoot_closed(k, a, b, false);
            newton_fast(k, &nd, &mut iters, true, closed)?
        } else {
            newton(k, &nd, &mut iters, true)?
        };
        Some(from_root(flexure, &nd, &root, iters, None))
    }
}

/// Largest non-dimensional force |F|L²/EI (ω = √|F| = 10) at which simple shooting is
/// tried before multiple shooting, when the closed form applies: the closed form does not
/// amplify errors by e^ω as an integration from the base does.
pub const CLOSED_SINGLE_MAX_FORCE: f64 = 100.0;

/// Simple shooting in closed form for a load past the simple-shooting range of the ODE
/// (|F| ≤ [`CLOSED_SINGLE_MAX_FORCE`]): Newton from the warm start (κ₀, the first entry of
/// either state layout), else the cold-solve rule ([`crate::models::follow`]) with every shot in
/// closed form. `None` — multiple shooting decides — when the closed form does not apply on
/// the way or no stable equilibrium is reached.
fn closed_single(flexure: &Flexure, nd: &[TipLoad], warm: Option<&[f64]>) -> Option<Equilibrium> {
    let f = total_force(nd);
    if !CLOSED_FORM || f[0].hypot(f[1]) > CLOSED_SINGLE_MAX_FORCE {
        return None;
    }
    let mut iters = 0;
    let closed = |k, a, b| crate::models::elastica::closed::shoot_closed(k, a, b, false);
    let warm_k0 = warm_kappa0(warm);
    if let Some(root) = warm_k0.and_then(|k| newton_fast(k, nd, &mut iters, true, closed)) {
        if root.stable() {
            return Some(from_root(flexure, nd, &root, iters, None));
        }
    }
    let (followed, shots) = follow_exact(nd, 1e-6, closed)?;
    if followed.stalled.is_some() {
        return None;
    }
    let message = follow::fold_message(&followed.folds);
    Some(from_root(
        flexure,
        nd,
        &followed.state,
        iters + shots,
        message,
    ))
}

/// The equilibrium (user units) of a converged simple-shooting root under non-dimensional
/// loads `nd`.
pub(crate) fn from_root(
    flexure: &Flexure,
    nd: &[TipLoad],
    root: &Root,
    iterations: usize,
    message: Option<String>,
) -> Equilibrium {
    let l = flexure.length();
    let f = total_force(nd);
    // The root's own shot: with its shape when it carries one (closed form, finite), else with
    // the shape added (values only, in closed form), else a recorded re-shot.
    let carried =
        !root.shot.shape.is_empty() && root.shot.shape.iter().flatten().all(|v| v.is_finite());
    let reshot;
    let shot = if carried {
        &root.shot
    } else {
        let closed_shape = CLOSED_FORM
            .then(|| crate::models::elastica::closed::shape_closed(root.kappa0, f[0], f[1]))
            .flatten();
        reshot = match closed_shape {
            Some(shape) => Shot {
                shape,
                ..root.shot.clone()
            },
            None => shoot(root.kappa0, f[0], f[1], true).unwrap_or(root.shot.clone()),
        };
        &reshot
    };
    let (_, dr, res) = residual(shot, nd);
    let c_nd = tip_compliance(shot, dr, res.g);
    Equilibrium {
        status: Status::Converged,
        stable: shot.conjugate_free && dr > 0.0,
        message,
        tip: Pose::new(shot.y[2], shot.y[3], shot.y[0]).scaled(l),
        tip_compliance: flexure.scale_compliance(&c_nd),
        energy: shot.y[4] * flexure.moment_scale(),
        base_moment: root.kappa0 * flexure.moment_scale(),
        shape: shot.shape.iter().map(|p| [p[0] * l, p[1] * l]).collect(),
        state: vec![root.kappa0],
        iterations,
    }
}

/// Effective tip compliance d(x, y, θ)/d(fx, fy, m) from the variational solution, with the
/// loads' geometric stiffness `g` held (non-dimensional).
pub(crate) fn tip_compliance(shot: &Shot, dr: f64, g: f64) -> Matrix3<f64> {
    // Rows: x, y, θ (variables 2, 3, 0); columns: κ₀, fx, fy.
    let var = [2, 3, 0];
    let jg = Matrix3::from_fn(|i, j| shot.d(var[i], j));
    // dκ₀/d(fx, fy, m) from linearising r = 0.
    let dk = [
        -(shot.d(1, 1) + g * shot.d(0, 1)) / dr,
        -(shot.d(1, 2) + g * shot.d(0, 2)) / dr,
        1.0 / dr,
    ];
    let dp = Matrix3::new(dk[0], dk[1], dk[2], 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    jg * dp
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Loads and starting κ₀ over both closed-form cases, near and far from the root.
    fn corpus() -> Vec<(Vec<TipLoad>, f64)> {
        let mut out = Vec::new();
        for (fx, fy, m) in [
            (0.0, 1.0, 0.0),
            (0.0, 5.0, 0.0),
            (0.0, 20.0, 0.0),
            (-1.0, 2.0, 0.5),
            (-3.4375929, 0.0, 0.0),
            (2.0, -3.0, 1.5),
            (-8.0, 1.0, -2.0),
            (0.3, 0.0, 4.0),
        ] {
            for k0 in [-3.0, -0.5, 0.0, 0.7, 1.9, 6.0] {
                out.push((vec![TipLoad::at_tip(fx, fy, m)], k0));
            }
        }
        out
    }

    #[test]
    fn value_shots_match_full_shots_bit_for_bit() {
        for (loads, k0) in corpus() {
            let f = total_force(&loads);
            let full = closed::shoot_closed(k0, f[0], f[1], true);
            let tip = closed::tip_dk(k0, f[0], f[1]);
            if let Some(s) = &full {
                assert_eq!(
                    tip,
                    Some([s.y[0], s.d(0, 0), s.y[1], s.d(1, 0)]),
                    "{loads:?} {k0}"
                );
                assert_eq!(
                    Some(&s.shape),
                    closed::shape_closed(k0, f[0], f[1]).as_ref()
                );
            }
        }
    }

    #[test]
    fn rest_shot_is_the_integrated_one() {
        let ode = shoot_ode(0.0, 0.0, 0.0, false).unwrap();
        let rest = rest_shot();
        for (i, (a, b)) in rest.y.iter().zip(&ode.y).enumerate() {
            assert!((a - b).abs() <= 1e-14, "y[{i}]: {a} vs {b}");
        }
        assert_eq!((rest.conjugate_free, rest.max_angle), (true, 0.0));
    }

    #[test]
    fn fast_newton_is_newton_bit_for_bit() {
        let mut closed_roots = 0;
        for (loads, k0) in corpus() {
            let by = |k, a, b| shoot(k, a, b, false).ok();
            let (mut i1, mut i2) = (3, 3);
            let a = newton_by(k0, &loads, &mut i1, by);
            let b = newton_fast(k0, &loads, &mut i2, false, by);
            assert_eq!(i1, i2, "{loads:?} {k0}");
            assert_eq!(a.is_some(), b.is_some(), "{loads:?} {k0}");
            if let (Some(a), Some(b)) = (a, b) {
                assert_eq!((a.kappa0, a.dr, a.shot.y), (b.kappa0, b.dr, b.shot.y));
                assert_eq!(a.shot.conjugate_free, b.shot.conjugate_free);
                assert_eq!(a.shot.max_angle, b.shot.max_angle);
                closed_roots += newton_closed(k0, &loads, &mut 0, false).is_ok() as usize;
            }
        }
        // The comparison is not vacuous: most roots were found by the closed-form iteration.
        assert!(closed_roots > 20, "{closed_roots}");
    }

    #[test]
    fn small_load_matches_beam_theory() {
        let fl = Flexure::new(1.0, 1.0).unwrap();
        let eq = ExactElastica.equilibrium(&fl, &[TipLoad::at_tip(0.0, 1e-4, 0.0)], None);
        assert_eq!(eq.status, Status::Converged);
        assert!((eq.tip.y - 1e-4 / 3.0).abs() < 1e-10);
        assert!((eq.tip_compliance[(1, 1)] - 1.0 / 3.0).abs() < 1e-6);
    }
}
