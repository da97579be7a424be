//! Models in generalised coordinates q: a tip pose g(q) with analytic Jacobian and Hessian,
//! a quadratic elastic energy U = ½ Σ kᵢ qᵢ², and a tip angle linear in q. The smooth
//! curvature, constant-curvature, pseudo-rigid-body and many-element models are all of this
//! kind; this module gives them one equilibrium solver: Newton on the total potential
//! V = U − Σ (f·p + m θ) (paper 001 eq. 12) with line search, load continuation and
//! step-off from unstable equilibria, stiffness K = ∇²U − Σ fᵀH (eq. 19) and tip compliance
//! J K⁻¹ Jᵀ (eq. 24). Everything here is non-dimensional (L = EI = 1).

use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX};

use crate::flexure::load::{load_size, step_off_score, TipLoad};
use crate::flexure::Flexure;
use crate::math::minimize::{self, Evaluation, Options};
use crate::math::pose::{dot, rotate, Pose};
use crate::models::follow;
use crate::models::model::{Equilibrium, FlexureModel, Status};

/// Non-dimensional tip kinematics at coordinates q.
#[derive(Debug, Clone)]
pub struct Kinematics {
    /// Tip (x, y, angle), lengths in units of L.
    pub tip: [f64; 3],
    /// ∂(x, y, angle)/∂q, 3 × N.
    pub jac: Matrix3xX<f64>,
    /// ∂²x/∂q∂q, N × N.
    pub hess_x: DMatrix<f64>,
    /// ∂²y/∂q∂q, N × N (the angle is linear in q: its Hessian is zero).
    pub hess_y: DMatrix<f64>,
}

/// A flexure discretised by generalised coordinates (non-dimensional).
pub trait Discretisation {
    /// The model's name in scenarios ("scm", "cc", "prb", "prb3r", "fem").
    fn name(&self) -> &'static str;
    /// Number of coordinates N.
    fn dofs(&self) -> usize;
    /// Diagonal of the energy Hessian: U = ½ Σ kᵢ qᵢ².
    fn stiffness(&self, i: usize) -> f64;
    /// Tip pose, Jacobian and Hessians.
    fn kinematics(&self, q: &[f64]) -> Kinematics;
    /// Centre line from base to tip.
    fn shape(&self, q: &[f64]) -> Vec<[f64; 2]>;
    /// Bending moment at the base, EI κ(0) (non-dimensional).
    fn base_moment(&self, q: &[f64]) -> f64;
    /// Arc length s/L of each point of [`Discretisation::shape`], base (0) to tip (1).
    fn shape_arc(&self, q: &[f64]) -> Vec<f64>;
    /// The model's own curvature field κ(s)·L at s/L ∈ [0, 1], where it has one (`None`: a
    /// lumped model, its compliance concentrated at pins; the profile along the arc then
    /// comes from statics, [`crate::models::profile`]).
    fn curvature(&self, _q: &[f64], _s: f64) -> Option<f64> {
        None
    }
    /// The centroid of the centre line, ĉ(q) = ∫₀¹ p(s) ds (units of L: where a uniform
    /// flexure's weight acts, V = −μ L g·ĉ), with its Jacobian and Hessians in the position
    /// rows of a [`Kinematics`] (the angle row unused).
    fn centroid(&self, q: &[f64]) -> Kinematics;
    /// Points along the centre line (units of L, base to tip) at which the flexure's own
    /// distributed mass is integrated, and how the velocity varies between them: `true`
    /// smoothly (equally spaced points, an even number of intervals: Simpson's rule), `false`
    /// linearly (straight rigid links between consecutive points: the exact rigid-bar rule,
    /// which holds each link's translational and rotary inertia). Default: the shape's points
    /// as rigid links, right for the lumped models (PRB, PRB-3R, FEM).
    fn mass_points(&self, q: &[f64]) -> (Vec<[f64; 2]>, bool) {
        (self.shape(q), false)
    }
    /// A warning when the equilibrium q lies where this model stops representing the flexure
    /// well (too few modes or elements, past the model's range), judged from q alone.
    fn validity(&self, _q: &[f64]) -> Option<String> {
        None
    }
}

/// Every discretisation is a flexure model, solved by [`equilibrium`].
impl<D: Discretisation> FlexureModel for D {
    fn name(&self) -> &'static str {
        Discretisation::name(self)
    }

    fn equilibrium(
        &self,
        flexure: &Flexure,
        loads: &[TipLoad],
        warm: Option<&[f64]>,
    ) -> Equilibrium {
        equilibrium(self, flexure, loads, warm)
    }

    fn stationary(
        &self,
        flexure: &Flexure,
        loads: &[TipLoad],
        warm: &[f64],
    ) -> Option<Equilibrium> {
        stationary(self, flexure, loads, warm)
    }
}

/// `message` with the validity warnings of flexures using `d` at coordinates `qs` added.
pub fn with_validity<'a, D: Discretisation + ?Sized>(
    d: &D,
    message: Option<String>,
    qs: impl IntoIterator<Item = &'a [f64]>,
) -> Option<String> {
    let mut notes: Vec<String> = message.into_iter().collect();
    for q in qs {
        if let Some(w) = d.validity(q) {
            if !notes.contains(&w) {
                notes.push(w);
            }
        }
    }
    (!notes.is_empty()).then(|| notes.join("; "))
}

/// Elastic energy ½ Σ kᵢ qᵢ².
pub fn energy<D: Discretisation + ?Sized>(d: &D, q: &[f64]) -> f64 {
    q.iter()
        .enumerate()
        .map(|(i, v)| 0.5 * d.stiffness(i) * v * v)
        .sum()
}

/// Total potential V with gradient and stiffness K (eqs 12, 19) under non-dimensional loads.
pub fn potential<D: Discretisation + ?Sized>(d: &D, q: &[f64], loads: &[TipLoad]) -> Evaluation {
    let n = d.dofs();
    let k = d.kinematics(q);
    let theta = k.tip[2];
    let a = k.jac.row(2).transpose();
    let mut value = energy(d, q);
    let mut grad = DVector::from_iterator(n, (0..n).map(|i| d.stiffness(i) * q[i]));
    let mut hess =
        DMatrix::from_diagonal(&DVector::from_iterator(n, (0..n).map(|i| d.stiffness(i))));
    let mut g = 0.0;
    for l in loads {
        let arm = rotate(theta, l.offset);
        let darm = [-arm[1], arm[0]];
        let p = [k.tip[0] + arm[0], k.tip[1] + arm[1]];
        value -= dot(l.force, p) + l.moment * theta;
        for i in 0..n {
            grad[i] -= l.force[0] * k.jac[(0, i)]
                + l.force[1] * k.jac[(1, i)]
                + a[i] * (dot(l.force, darm) + l.moment);
        }
        hess -= &k.hess_x * l.force[0] + &k.hess_y * l.force[1];
        // ∂²(R(θ)ρ)/∂θ² = −R ρ, θ linear in q.
        g += dot(l.force, arm);
    }
    hess += &a * a.transpose() * g;
    Evaluation { value, grad, hess }
}

/// Most Newton iterations one continuation may spend before it reports non-convergence
/// (keeps a hopeless load from freezing a caller).
pub const ITERATION_BUDGET: usize = 1500;

/// Scores a step-off direction v at (λ, q): the sign with a positive score is taken.
pub type SideRule<'a> = &'a dyn Fn(f64, &DVector<f64>, &DVector<f64>) -> f64;

/// Load continuation for a potential family V(λ, q), λ ∈ [0, 1]: warm start at λ = 1 first,
/// else the cold-solve rule of [`crate::models::follow`] from q = 0 at λ = 0 — each step minimised
/// from the last state, accepted when stable, reached without a step-off and continuous in
/// `gauge(q)` (flexure tips); where the stable branch ends, descent from there.
/// `side(λ, q, v)` scores step-off directions. `stop()` ends the work at once when it turns
/// true (the caller saw a state its potential does not model, e.g. a tendon route segment
/// closing; its evaluations then return NaN so that Newton stops too). Returns the outcome
/// at λ = 1 (or the last reached), total iterations and a message worth showing.
pub fn continuation(
    n: usize,
    eval: &dyn Fn(f64, &DVector<f64>) -> Evaluation,
    side: SideRule,
    gauge: &dyn Fn(&DVector<f64>) -> Vec<f64>,
    size: f64,
    warm: Option<&[f64]>,
    stop: &dyn Fn() -> bool,
) -> (minimize::Outcome, usize, Option<String>) {
    let opts = Options {
        gtol: 1e-12 * (1.0 + size),
        ..Options::default()
    };
    let at = |lambda: f64, q0: DVector<f64>, opts: &Options| {
        let f = |q: &DVector<f64>| eval(lambda, q);
        let s = |q: &DVector<f64>, v: &DVector<f64>| side(lambda, q, v);
        minimize::minimize(&f, q0, &s, opts)
    };
    let mut total = 0;
    let mut restarted = None;
    if let Some(w) = warm.filter(|w| w.len() == n && w.iter().all(|v| v.is_finite())) {
        let out = at(1.0, DVector::from_column_slice(w), &opts);
        total += out.iterations;
        let w = DVector::from_column_slice(w);
        if out.converged && out.stable {
            // Stepping off means the followed equilibrium had turned unstable; descending
            // far from it means it no longer existed (a fold).
            let msg = (out.step_offs > 0 || far(&out.q, &w)).then(|| SNAP_THROUGH.to_string());
            return (out, total, msg);
        }
        if stop() {
            return (out, total, None);
        }
        restarted = Some(w);
    }
    let rest = at(0.0, DVector::zeros(n), &opts);
    total += rest.iterations;
    if stop() {
        return (rest, total, None);
    }
    // A corrector step is short: one that needs many iterations has left the branch.
    let step_opts = Options {
        max_iter: 30,
        max_step_offs: 0,
        ..opts
    };
    let mut path = Descent {
        at: &at,
        gauge,
        stop,
        opts,
        step_opts,
        total,
    };
    let followed = follow::follow(
        &mut path,
        rest,
        follow::Steps {
            first: (2.0 / (1.0 + size)).min(1.0),
            min: 1e-5,
            max: 1.0,
        },
    );
    let total = path.total;
    let out = followed.state;
    let msg = match followed.stalled {
        Some(follow::Stall::Budget) => Some(format!(
            "no equilibrium found within {ITERATION_BUDGET} Newton iterations (continuation reached {:.1}% of the load)",
            100.0 * followed.lambda
        )),
        Some(follow::Stall::NoStableBeyondFold) => Some(format!(
            "no stable equilibrium found past the end of the branch loaded from rest at λ = {:.4}",
            followed.lambda
        )),
        None => None,
    };
    if let Some(msg) = msg {
        return (
            minimize::Outcome {
                converged: false,
                ..out
            },
            total,
            Some(msg),
        );
    }
    let msg = if restarted.is_some_and(|w| far(&out.q, &w)) {
        Some(SNAP_THROUGH.to_string())
    } else {
        follow::fold_message(&followed.folds)
    };
    (out, total, msg)
}

/// The stable equilibrium reached by descent (Newton minimisation with step-off) of
/// V(1, q) from `q0`: no path from rest (the exact chain's descent past a fold).
pub fn descend(
    n: usize,
    eval: &dyn Fn(f64, &DVector<f64>) -> Evaluation,
    side: SideRule,
    size: f64,
    q0: &[f64],
) -> minimize::Outcome {
    let opts = Options {
        gtol: 1e-12 * (1.0 + size),
        ..Options::default()
    };
    let f = |q: &DVector<f64>| eval(1.0, q);
    let s = |q: &DVector<f64>, v: &DVector<f64>| side(1.0, q, v);
    let q0 = if q0.len() == n {
        DVector::from_column_slice(q0)
    } else {
        DVector::zeros(n)
    };
    minimize::minimize(&f, q0, &s, &opts)
}

/// The generalised models' side of [`follow::follow`]: minimisation from the predicted state.
struct Descent<'a> {
    at: &'a dyn Fn(f64, DVector<f64>, &Options) -> minimize::Outcome,
    gauge: &'a dyn Fn(&DVector<f64>) -> Vec<f64>,
    stop: &'a dyn Fn() -> bool,
    opts: Options,
    step_opts: Options,
    total: usize,
}

impl follow::Path for Descent<'_> {
    type State = minimize::Outcome;
    fn correct(&mut self, lambda: f64, guess: &minimize::Outcome) -> Option<minimize::Outcome> {
        let out = (self.at)(lambda, guess.q.clone(), &self.step_opts);
        self.total += out.iterations;
        (out.converged && out.step_offs == 0).then_some(out)
    }
    fn stable(&self, s: &minimize::Outcome) -> bool {
        s.converged && s.stable
    }
    fn gauge(&self, s: &minimize::Outcome) -> Vec<f64> {
        (self.gauge)(&s.q)
    }
    fn pass(
        &mut self,
        _lambda: f64,
        past: f64,
        s: &minimize::Outcome,
    ) -> Option<(minimize::Outcome, f64)> {
        let out = (self.at)(past, s.q.clone(), &self.opts);
        self.total += out.iterations;
        out.converged.then_some((out, past))
    }
    fn exhausted(&self) -> bool {
        self.total > ITERATION_BUDGET || (self.stop)()
    }
}

/// The message when the equilibrium followed from the previous result ended (a fold, or it
/// turned unstable) and the one returned lies elsewhere.
pub const SNAP_THROUGH: &str = "snap-through: this stable equilibrium is far from the previous result's, which ended at a fold or turned unstable (or the load changed a lot)";

/// Whether an equilibrium q lies far from the previous one w (5 % of 1 + max |w|): more
/// than one frame of a drag moves it.
fn far(q: &DVector<f64>, w: &DVector<f64>) -> bool {
    follow::far_from(q.as_slice(), w.as_slice())
}

/// Non-dimensional equilibrium of one discretised flexure under tip-frame loads.
pub fn solve_nd<D: Discretisation + ?Sized>(
    d: &D,
    loads: &[TipLoad],
    warm: Option<&[f64]>,
) -> (minimize::Outcome, usize, Option<String>) {
    let eval = |lambda: f64, q: &DVector<f64>| {
        let scaled: Vec<TipLoad> = loads.iter().map(|l| l.scaled(lambda)).collect();
        potential(d, q.as_slice(), &scaled)
    };
    let side = |lambda: f64, q: &DVector<f64>, v: &DVector<f64>| {
        let scaled: Vec<TipLoad> = loads.iter().map(|l| l.scaled(lambda)).collect();
        let k = d.kinematics(q.as_slice());
        let disp = k.jac.rows(0, 2) * v;
        step_off_score([disp[0], disp[1]], &scaled)
    };
    let gauge = |q: &DVector<f64>| d.kinematics(q.as_slice()).tip.to_vec();
    continuation(
        d.dofs(),
        &eval,
        &side,
        &gauge,
        load_size(loads),
        warm,
        &|| false,
    )
}

/// Equilibrium of `flexure` under `loads` (user units) for a discretised model.
pub fn equilibrium<D: Discretisation + ?Sized>(
    d: &D,
    flexure: &Flexure,
    loads: &[TipLoad],
    warm: Option<&[f64]>,
) -> Equilibrium {
    let (l, fs) = (flexure.length(), flexure.force_scale());
    let nd: Vec<TipLoad> = loads.iter().map(|t| t.nondimensional(l, fs)).collect();
    let (out, iterations, message) = solve_nd(d, &nd, warm);
    assemble(
        d,
        flexure,
        &nd,
        out.q.as_slice(),
        out.converged,
        out.converged && out.stable,
        message,
        iterations,
    )
}

/// The equilibrium in user units at non-dimensional coordinates q.
#[allow(clippy::too_many_arguments)]
fn assemble<D: Discretisation + ?Sized>(
    d: &D,
    flexure: &Flexure,
    nd: &[TipLoad],
    q: &[f64],
    converged: bool,
    stable: bool,
    message: Option<String>,
    iterations: usize,
) -> Equilibrium {
    let l = flexure.length();
    let ev = potential(d, q, nd);
    let k = d.kinematics(q);
    let c_nd = match ev.hess.clone().try_inverse() {
        Some(kinv) => &k.jac * kinv * k.jac.transpose(),
        None => Matrix3::from_element(f64::NAN),
    };
    Equilibrium {
        status: if converged {
            Status::Converged
        } else {
            Status::NotConverged
        },
        stable,
        message: with_validity(d, message, [q]),
        tip: Pose::new(k.tip[0], k.tip[1], k.tip[2]).scaled(l),
        tip_compliance: flexure.scale_compliance(&c_nd),
        energy: energy(d, q) * flexure.moment_scale(),
        base_moment: d.base_moment(q) * flexure.moment_scale(),
        shape: d
            .shape(q)
            .into_iter()
            .map(|p| [p[0] * l, p[1] * l])
            .collect(),
        state: q.to_vec(),
        iterations,
    }
}

/// The stationary point of V nearest the warm start `warm`, stable or not: Newton on ∇V = 0
/// (eq. 12) with backtracking on max|∇V|, no step-off. For a flexure whose ends are both held
/// (a mechanism's welds), where its cantilever equilibrium under the tip wrench may be
/// unstable. `None` when Newton does not converge within 30 steps.
pub fn stationary<D: Discretisation + ?Sized>(
    d: &D,
    flexure: &Flexure,
    loads: &[TipLoad],
    warm: &[f64],
) -> Option<Equilibrium> {
    let n = d.dofs();
    if warm.len() != n || warm.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let (l, fs) = (flexure.length(), flexure.force_scale());
    let nd: Vec<TipLoad> = loads.iter().map(|t| t.nondimensional(l, fs)).collect();
    let tol = 1e-12 * (1.0 + load_size(&nd));
    let mut q = warm.to_vec();
    let mut ev = potential(d, &q, &nd);
    let mut iterations = 0;
    loop {
        let norm = ev.grad.amax();
        if norm <= tol {
            break;
        }
        if iterations == 30 {
            return None;
        }
        iterations += 1;
        let step = ev.hess.clone().lu().solve(&(-&ev.grad))?;
        let mut alpha = 1.0;
        let mut next = None;
        for _ in 0..12 {
            let qt: Vec<f64> = q
                .iter()
                .zip(step.iter())
                .map(|(a, b)| a + alpha * b)
                .collect();
            let et = potential(d, &qt, &nd);
            if et.grad.amax() < norm {
                next = Some((qt, et));
                break;
            }
            alpha *= 0.5;
        }
        (q, ev) = next?;
    }
    let stable = ev.hess.clone().cholesky().is_some();
    Some(assemble(
        d, flexure, &nd, &q, true, stable, None, iterations,
    ))
}

#[cfg(test)]
mod tests {
    use super::Discretisation;
    use crate::models::{
        fem::ManyElement, prb::PseudoRigidBody, prb3r::PseudoRigidBody3R, scm::SmoothCurvature,
    };

    /// ∫₀¹ p(s) ds of a polyline of links (each straight), by the trapezoid rule per link.
    fn polyline_centroid(pts: &[[f64; 2]]) -> [f64; 2] {
        let mut c = [0.0; 2];
        for w in pts.windows(2) {
            let l = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
            c[0] += 0.5 * l * (w[0][0] + w[1][0]);
            c[1] += 0.5 * l * (w[0][1] + w[1][1]);
        }
        c
    }

    /// Every model's centroid against an integration of its own centre line, and its
    /// Jacobian and Hessians against central differences.
    #[test]
    fn centroids_against_the_centre_line() {
        let scm = SmoothCurvature::new(5).unwrap();
        let fem = ManyElement::new(7).unwrap();
        let models: [(&dyn Discretisation, bool); 4] = [
            (&scm, true),
            (&fem, false),
            (&PseudoRigidBody, false),
            (&PseudoRigidBody3R, false),
        ];
        for (d, smooth) in models {
            let q: Vec<f64> = (0..d.dofs()).map(|i| 0.7 - 0.45 * i as f64).collect();
            let k = d.centroid(&q);
            let want = if smooth {
                // Simpson on the model's 256 mass intervals
                let (pts, _) = d.mass_points(&q);
                let m = pts.len() - 1;
                let mut c = [0.0; 2];
                for (i, p) in pts.iter().enumerate() {
                    let w = if i == 0 || i == m {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    } / (3.0 * m as f64);
                    c[0] += w * p[0];
                    c[1] += w * p[1];
                }
                c
            } else {
                polyline_centroid(&d.shape(&q))
            };
            assert!(
                (k.tip[0] - want[0]).abs() < 1e-9 && (k.tip[1] - want[1]).abs() < 1e-9,
                "{}: {:?} vs {want:?}",
                d.name(),
                k.tip
            );
            let h = 1e-5;
            for j in 0..q.len() {
                let mut qp = q.clone();
                qp[j] += h;
                let kp = d.centroid(&qp);
                qp[j] -= 2.0 * h;
                let km = d.centroid(&qp);
                for r in 0..2 {
                    let fd = (kp.tip[r] - km.tip[r]) / (2.0 * h);
                    assert!(
                        (k.jac[(r, j)] - fd).abs() < 1e-8,
                        "{} jac {r} {j}",
                        d.name()
                    );
                }
                for i in 0..q.len() {
                    let fx = (kp.jac[(0, i)] - km.jac[(0, i)]) / (2.0 * h);
                    let fy = (kp.jac[(1, i)] - km.jac[(1, i)]) / (2.0 * h);
                    assert!(
                        (k.hess_x[(i, j)] - fx).abs() < 1e-7
                            && (k.hess_y[(i, j)] - fy).abs() < 1e-7,
                        "{} hess {i} {j}",
                        d.name()
                    );
                }
            }
        }
    }
}
