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
//! Internally non-dimensional (L = EI = 1).

use nalgebra::Matrix3;

use crate::flexure::Flexure;
use crate::load::{load_size, resultant, step_off_score, Resultant, TipLoad};
use crate::model::{Equilibrium, FlexureModel, Status};
use crate::multishoot::{self, System};
use crate::ode::{self, Settings};
use crate::pose::Pose;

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

/// Use the closed form ([`crate::elastica_closed`]) in [`shoot`] and [`quick_residual`]
/// wherever it applies (the ODE elsewhere).
pub const CLOSED_FORM: bool = true;

/// The elastica with base curvature `kappa0` under total force (a, b) (non-dimensional),
/// with variational equations: in closed form where it applies, else integrated
/// ([`shoot_ode`]).
pub fn shoot(kappa0: f64, a: f64, b: f64, record: bool) -> Result<Shot, ode::OdeError> {
    if CLOSED_FORM {
        if let Some(shot) = crate::elastica_closed::shoot_closed(kappa0, a, b, record) {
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
        if let Some((theta, kappa, max_angle)) = crate::elastica_closed::tip_closed(kappa0, a, b) {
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

/// Newton's method on r(κ₀) from `k0`, at non-dimensional loads.
fn newton(k0: f64, loads: &[TipLoad], iters: &mut usize) -> Option<Root> {
    newton_by(k0, loads, iters, |k, a, b| shoot(k, a, b, false).ok())
}

/// [`newton`] with shots from `shoot` (`None` ends the iteration).
fn newton_by(
    k0: f64,
    loads: &[TipLoad],
    iters: &mut usize,
    shoot: impl Fn(f64, f64, f64) -> Option<Shot>,
) -> Option<Root> {
    let f = total_force(loads);
    let bound = kappa_bound(loads);
    let tol = 1e-11 * scale(loads);
    let mut k = k0;
    for _ in 0..40 {
        *iters += 1;
        let shot = shoot(k, f[0], f[1])?;
        let (r, dr, _) = residual(&shot, loads);
        if !r.is_finite() {
            return None;
        }
        if r.abs() <= tol {
            return Some(Root {
                kappa0: k,
                shot,
                dr,
            });
        }
        if dr == 0.0 || !dr.is_finite() {
            return None;
        }
        let mut step = -r / dr;
        let cap = 0.25 * bound.max(1.0);
        if step.abs() > cap {
            step = cap * step.signum();
        }
        k += step;
        if step.abs() <= 1e-14 * (1.0 + k.abs()) {
            let shot = shoot(k, f[0], f[1])?;
            let (r, dr, _) = residual(&shot, loads);
            return (r.abs() <= 1e3 * tol).then_some(Root {
                kappa0: k,
                shot,
                dr,
            });
        }
    }
    None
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

/// All roots of r(κ₀) (every equilibrium) found by a scan of κ₀ over its bound with
/// `samples` intervals, each refined by safeguarded Newton. Non-dimensional loads.
fn scan_all(loads: &[TipLoad], samples: usize, iters: &mut usize) -> Vec<Root> {
    let bound = kappa_bound(loads);
    let eval = |k: f64| quick_residual(k, loads).map(|r| r.0);
    let mut roots: Vec<Root> = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=samples {
        let k = -bound + 2.0 * bound * i as f64 / samples as f64;
        *iters += 1;
        let Some(r) = eval(k) else {
            prev = None;
            continue;
        };
        if let Some((kp, rp)) = prev {
            if (r > 0.0) != (rp > 0.0) {
                if let Some(root) = refine(kp, k, rp, loads, iters) {
                    if roots
                        .iter()
                        .all(|o| (o.kappa0 - root.kappa0).abs() > 1e-9 * (1.0 + bound))
                    {
                        roots.push(root);
                    }
                }
            }
        }
        prev = Some((k, r));
    }
    roots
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

/// Load continuation from the straight beam (λ: 0 → 1) with a tangent predictor: each step
/// is solved by `solve` from the predicted κ₀ at λ·loads; a refused step is halved (down to
/// `dl_min`), an accepted one doubles the next. The root at the full load, else
/// `Err((λ reached, κ₀ there))`.
fn continuation(
    loads: &[TipLoad],
    iters: &mut usize,
    dl_min: f64,
    solve: impl Fn(f64, &[TipLoad], &mut usize) -> Option<Root>,
) -> Result<Root, (f64, f64)> {
    let (mut lambda, mut k, mut slope) = (0.0f64, 0.0f64, 0.0f64);
    let mut dl = (2.0 / scale(loads)).min(1.0);
    loop {
        let lt = (lambda + dl).min(1.0);
        let here = scaled(loads, lt);
        match solve(k + slope * (lt - lambda), &here, iters) {
            Some(root) if lt >= 1.0 => return Ok(root),
            Some(root) => {
                lambda = lt;
                k = root.kappa0;
                slope = tangent(&root, loads, lambda);
                dl = (dl * 2.0).min(1.0);
            }
            None => {
                dl *= 0.5;
                if dl < dl_min {
                    return Err((lambda, k));
                }
            }
        }
    }
}

/// κ₀ of a warm-start state: its first entry in either layout (simple or multiple shooting).
fn warm_kappa0(warm: Option<&[f64]>) -> Option<f64> {
    warm.and_then(|w| w.first().copied())
        .filter(|k| k.is_finite())
}

fn solve_nd(loads: &[TipLoad], warm: Option<&[f64]>) -> Solved {
    let mut iters = 0;
    let mut message = None;
    let warm_k0 = warm_kappa0(warm);
    if let Some(k) = warm_k0 {
        if let Some(root) = newton(k, loads, &mut iters) {
            if root.stable() {
                return Solved {
                    root: Some(root),
                    iterations: iters,
                    message: None,
                };
            }
        }
    }
    let root = match continuation(loads, &mut iters, 1e-6, newton) {
        Ok(root) if root.stable() => root,
        Ok(root) => {
            let (r, moved) = step_off(root, loads, &mut iters);
            if moved {
                message = Some("stepped off an unstable equilibrium to a stable one".into());
            }
            r
        }
        Err((lambda, k)) => {
            // The followed branch ends in a fold before the full load: jump to the stable
            // equilibrium nearest the last one followed.
            let roots = scan_all(loads, 400, &mut iters);
            let best = roots
                .into_iter()
                .filter(Root::stable)
                .min_by(|a, b| (a.kappa0 - k).abs().total_cmp(&(b.kappa0 - k).abs()));
            match best {
                Some(r) => {
                    message = Some(format!(
                        "the branch followed from the unloaded beam folds at {:.1}% of the load; jumped to the nearest stable equilibrium",
                        100.0 * lambda
                    ));
                    r
                }
                None => {
                    return Solved {
                        root: None,
                        iterations: iters,
                        message: Some(format!(
                            "no equilibrium found: load continuation stalled at {:.1}% of the load",
                            100.0 * lambda
                        )),
                    }
                }
            }
        }
    };
    // A previous equilibrium was given but could not be followed, and the one found lies
    // elsewhere: the beam snapped through.
    if let Some(w) = warm_k0 {
        if message.is_none() && root.stable() && (root.kappa0 - w).abs() > 0.05 * (1.0 + w.abs()) {
            message = Some(crate::generalised::SNAP_THROUGH.to_string());
        }
    }
    Solved {
        root: Some(root),
        iterations: iters,
        message,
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
}

/// Largest non-dimensional force |F|L²/EI (ω = √|F| = 10) at which simple shooting is
/// tried before multiple shooting, when the closed form applies: the closed form does not
/// amplify errors by e^ω as an integration from the base does.
pub const CLOSED_SINGLE_MAX_FORCE: f64 = 100.0;

/// Simple shooting in closed form for a load past the simple-shooting range of the ODE
/// (|F| ≤ [`CLOSED_SINGLE_MAX_FORCE`]): Newton from the warm start (κ₀, the first entry of
/// either state layout), else load continuation from the straight beam that stays on the
/// stable branch (a step landing on an unstable root is halved, down to 1/1000 of the
/// load), every shot in closed form. `None` — multiple shooting decides — when that does
/// not reach the full load on a stable root, or the closed form does not apply on the way.
fn closed_single(flexure: &Flexure, nd: &[TipLoad], warm: Option<&[f64]>) -> Option<Equilibrium> {
    let f = total_force(nd);
    if !CLOSED_FORM || f[0].hypot(f[1]) > CLOSED_SINGLE_MAX_FORCE {
        return None;
    }
    let mut iters = 0;
    let closed = |k, a, b| crate::elastica_closed::shoot_closed(k, a, b, false);
    let warm_k0 = warm_kappa0(warm);
    if let Some(root) = warm_k0.and_then(|k| newton_by(k, nd, &mut iters, closed)) {
        if root.stable() {
            return Some(from_root(flexure, nd, &root, iters, None));
        }
    }
    let stable = |k0, here: &[TipLoad], iters: &mut usize| {
        newton_by(k0, here, iters, closed).filter(Root::stable)
    };
    match continuation(nd, &mut iters, 1e-3, stable) {
        Ok(root) => Some(from_root(flexure, nd, &root, iters, None)),
        Err(_) => closed_single_jump(flexure, nd, iters),
    }
}

/// Where the stable branch from the straight beam does not reach the full load (a fold, a
/// bifurcation): the simple-shooting rules of [`solve_nd`] — step off an unstable end, or
/// jump from a fold to the nearest stable equilibrium, with its message — whose scans are
/// cheap in closed form; accepted when its root is stable and in closed form.
fn closed_single_jump(flexure: &Flexure, nd: &[TipLoad], mut iters: usize) -> Option<Equilibrium> {
    let f = total_force(nd);
    let solved = solve_nd(nd, None);
    iters += solved.iterations;
    let root = solved.root.filter(Root::stable)?;
    crate::elastica_closed::tip_closed(root.kappa0, f[0], f[1])?;
    Some(from_root(flexure, nd, &root, iters, solved.message))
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
    // The root's own shot, with its shape added (values only, in closed form), else a
    // recorded re-shot.
    let closed_shape = CLOSED_FORM
        .then(|| crate::elastica_closed::shape_closed(root.kappa0, f[0], f[1]))
        .flatten();
    let shot = match closed_shape {
        Some(shape) => Shot {
            shape,
            ..root.shot.clone()
        },
        None => shoot(root.kappa0, f[0], f[1], true).unwrap_or(root.shot.clone()),
    };
    let (_, dr, res) = residual(&shot, nd);
    let c_nd = tip_compliance(&shot, dr, res.g);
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

/// Equilibrium by multiple shooting with `m` segments (large loads; see
/// [`crate::multishoot`]): warm start, else load continuation from the straight beam with a
/// secant predictor; where stability is lost at a load small enough for simple shooting,
/// step off there (as in the single-shooting path) and continue on the stable branch.
fn multi_equilibrium(
    flexure: &Flexure,
    loads: &[TipLoad],
    warm: Option<&[f64]>,
    m: usize,
) -> Equilibrium {
    let mut iters = 0;
    let tol = 1e-11 * scale(loads);
    let n = 2 * m - 1;
    let mut message = None;
    let mut found: Option<(Vec<f64>, System)> = None;
    if let Some(w) = warm.filter(|w| !w.is_empty() && w.iter().all(|v| v.is_finite())) {
        let z0 = if w.len() == n {
            Some(w.to_vec())
        } else if w.len() == 1 {
            multishoot::propagate(w[0], loads, m)
        } else {
            Some(multishoot::resample(w, m))
        };
        if let Some(z0) = z0 {
            if let Some((z, sys)) = multishoot::newton(&z0, loads, tol, &mut iters) {
                if sys.stable() {
                    found = Some((z, sys));
                }
            }
        }
    }
    if found.is_none() {
        let mut z = vec![0.0; n];
        let mut zprev: Option<(Vec<f64>, f64)> = None;
        let (mut lambda, mut dl) = (0.0f64, (2.0 / scale(loads)).min(1.0));
        let mut was_stable = true;
        while lambda < 1.0 {
            let lt = (lambda + dl).min(1.0);
            let here = scaled(loads, lt);
            let guess: Vec<f64> = match &zprev {
                Some((zp, lp)) if lambda > *lp => {
                    let w = (lt - lambda) / (lambda - lp);
                    z.iter().zip(zp).map(|(a, b)| a + w * (a - b)).collect()
                }
                _ => z.clone(),
            };
            match multishoot::newton(&guess, &here, 1e-11 * scale(&here), &mut iters) {
                Some((mut zn, mut sys)) => {
                    let mut jumped = false;
                    if !sys.stable() && was_stable && multishoot::segment_count(&here) == 1 {
                        if let Some(root) = newton(zn[0], &here, &mut iters) {
                            let (r2, moved) = step_off(root, &here, &mut iters);
                            if moved {
                                if let Some((z2, s2)) = multishoot::propagate(r2.kappa0, &here, m)
                                    .and_then(|z0| {
                                        multishoot::newton(
                                            &z0,
                                            &here,
                                            1e-11 * scale(&here),
                                            &mut iters,
                                        )
                                    })
                                {
                                    zn = z2;
                                    sys = s2;
                                    jumped = true;
                                    message = Some(
                                        "stepped off an unstable equilibrium to a stable one"
                                            .to_string(),
                                    );
                                }
                            }
                        }
                    }
                    if !sys.stable() && was_stable && dl > 1e-4 {
                        // Stability lost inside a large step: retry smaller, to follow the
                        // stable branch or reach the onset where simple shooting can step off.
                        dl *= 0.5;
                        continue;
                    }
                    was_stable = sys.stable();
                    zprev = (!jumped).then(|| (z.clone(), lambda));
                    z = zn;
                    lambda = lt;
                    dl = (dl * 2.0).min(1.0);
                    if lambda >= 1.0 {
                        found = Some((z.clone(), sys));
                    }
                }
                None => {
                    dl *= 0.5;
                    if dl < 1e-7 {
                        break;
                    }
                }
            }
        }
        if found.is_none() && total_force(loads)[0].hypot(total_force(loads)[1]) <= 200.0 {
            // The followed branch folds before the full load: jump to the stable
            // equilibrium nearest the last one followed, found by a scan.
            let last = z[0];
            let best = scan_all(loads, 1000, &mut iters)
                .into_iter()
                .filter(Root::stable)
                .min_by(|a, b| (a.kappa0 - last).abs().total_cmp(&(b.kappa0 - last).abs()));
            if let Some((z2, s2)) = best
                .and_then(|r| multishoot::propagate(r.kappa0, loads, m))
                .and_then(|z0| multishoot::newton(&z0, loads, tol, &mut iters))
            {
                found = Some((z2, s2));
                message = Some(format!(
                    "the branch followed from the unloaded beam folds at {:.1}% of the load; jumped to the nearest stable equilibrium",
                    100.0 * lambda
                ));
            }
        }
        if found.is_none() {
            message = Some(format!(
                "no equilibrium found: load continuation stalled at {:.1}% of the load",
                100.0 * lambda
            ));
        }
    }
    let (l, ms) = (flexure.length(), flexure.moment_scale());
    let Some((z, sys)) = found else {
        return Equilibrium {
            status: Status::NotConverged,
            stable: false,
            message,
            tip: Pose::default(),
            tip_compliance: Matrix3::from_element(f64::NAN),
            energy: f64::NAN,
            base_moment: f64::NAN,
            shape: Vec::new(),
            state: Vec::new(),
            iterations: iters,
        };
    };
    let stable = sys.stable();
    if !stable && message.is_none() {
        message = Some("the equilibrium reached is unstable".to_string());
    }
    let t = sys.tip();
    Equilibrium {
        status: Status::Converged,
        stable,
        message,
        tip: Pose::new(t[0], t[1], t[2]).scaled(l),
        tip_compliance: flexure.scale_compliance(
            &sys.tip_compliance()
                .unwrap_or(Matrix3::from_element(f64::NAN)),
        ),
        energy: sys.energy() * ms,
        base_moment: z[0] * ms,
        shape: sys.shape().iter().map(|p| [p[0] * l, p[1] * l]).collect(),
        state: z,
        iterations: iters,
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

    #[test]
    fn small_load_matches_beam_theory() {
        let fl = Flexure::new(1.0, 1.0).unwrap();
        let eq = ExactElastica.equilibrium(&fl, &[TipLoad::at_tip(0.0, 1e-4, 0.0)], None);
        assert_eq!(eq.status, Status::Converged);
        assert!((eq.tip.y - 1e-4 / 3.0).abs() < 1e-10);
        assert!((eq.tip_compliance[(1, 1)] - 1.0 / 3.0).abs() < 1e-6);
    }
}
