//! The wrench-formulation solve of a [`Mechanism`]: unknowns z = (body poses, tip wrenches of
//! the welded flexures in their base frames, drive reactions); residual r(z) = (welds, body
//! equilibria, drives). Each flexure is a cantilever under its tip wrench, solved by the
//! model warm-started from the last accepted point; the Jacobian is the finite-difference
//! derivative of the rigid geometry (cheap, no solves) chained with each flexure's tip
//! compliance C = ∂tip/∂wrench. Loads and drives are followed from rest in λ.
//!
//! A welded *exact* flexure is mixed instead: its unknowns are the tip force and the base
//! moment EI κ₀ (the shooting parameter), and the tip moment is what one shot gives,
//! EI κ(L). The shot is explicit — no cantilever is solved under a prescribed wrench — so the
//! formulation stays regular where the flexure passes its cantilever critical load (where
//! ∂tip/∂wrench is singular but the flexure held at both ends is not); it is singular only
//! where ∂tip/∂(force, κ₀) is, the clamped–clamped conjugate point.
//!
//! Stability: with the welds held, the body-pose stiffness is the Schur complement
//! K = −(∂r_b/∂p − ∂r_b/∂W (∂r_w/∂W)⁻¹ ∂r_w/∂p); the equilibrium is stable when K is positive
//! definite on the motions the drives allow, every welded flexure is stable with both ends
//! held (`held_stable`) and every free one as a cantilever.

use std::cell::Cell;

use nalgebra::{DMatrix, DVector, Matrix2, Matrix3};

use super::{body_pose, relative, GraphLoad, Mechanism};
use crate::flexure::load::TipLoad;
use crate::flexure::Flexure;
use crate::math::newton;
use crate::math::pose::{cross, rotate, Pose};
use crate::models::elastica::{from_root, residual, shoot, Root};
use crate::models::fem::ManyElement;
use crate::models::generalised::{potential, Discretisation};
use crate::models::model::{point_jacobian, Equilibrium, Status};
use crate::models::registry::ModelKind;

/// One flexure of a solved mechanism.
#[derive(Debug, Clone)]
pub struct FlexureOut {
    /// World base pose.
    pub base: Pose,
    /// World tip pose.
    pub tip: Pose,
    /// Centre line in the world.
    pub shape: Vec<[f64; 2]>,
    /// Bending moment at the base, EI κ(0).
    pub base_moment: f64,
    /// The wrench applied on the flexure's tip (by its tip body, or the tip load): world
    /// force and moment.
    pub tip_wrench: [f64; 3],
    /// Strain energy.
    pub energy: f64,
    /// Stable with both ends held (welded flexures) or as a cantilever (free tips).
    pub stable: bool,
    /// The tip wrench in the flexure's base frame (force, moment), user units.
    pub local_wrench: [f64; 3],
    /// The model's coordinates of the flexure (its `Equilibrium::state`: κ₀ for the exact
    /// elastica, q for the discretised models).
    pub coordinates: Vec<f64>,
}

/// A solved mechanism.
#[derive(Debug, Clone)]
pub struct GraphSolution {
    /// Did the solve reach the full load.
    pub converged: bool,
    /// Stable equilibrium (see the module docs).
    pub stable: bool,
    /// What happened, when worth saying.
    pub message: Option<String>,
    /// World poses of the bodies.
    pub bodies: Vec<Pose>,
    /// The flexures.
    pub flexures: Vec<FlexureOut>,
    /// What each drive applies to its body: world force and moment (zero where not prescribed).
    pub reactions: Vec<[f64; 3]>,
    /// Total strain energy.
    pub energy: f64,
    /// Body-pose compliance with the drives held: ∂(x, y, angle of every body)/∂(generalised
    /// force on every body: force in world axes, moment about the body's origin), 3B × 3B.
    pub compliance: DMatrix<f64>,
    /// The outer unknowns z and each flexure's state, for warm starts.
    pub state: Vec<f64>,
    /// Newton steps in total.
    pub iterations: usize,
}

impl GraphSolution {
    /// Compliance of the body point `at` (body frame) of body `body` to a force there, with
    /// the drives held: C = A K⁻¹ Aᵀ on the drive-admissible motions (paper 001 eq. 24).
    pub fn point_compliance(&self, body: usize, at: [f64; 2]) -> Matrix2<f64> {
        let a = point_jacobian(self.bodies[body].angle, at);
        let c = self.compliance.view((3 * body, 3 * body), (3, 3));
        let m = a * c * a.transpose();
        Matrix2::new(m[(0, 0)], m[(0, 1)], m[(1, 0)], m[(1, 1)])
    }
}

/// Scales of the unknowns and equations (a reference length and force from the flexures).
#[derive(Debug, Clone, Copy)]
struct Scales {
    length: f64,
    force: f64,
}

/// Layout of z.
struct Layout {
    bodies: usize,
    /// Index in z of each flexure's wrench (welded flexures only).
    wrench: Vec<Option<usize>>,
    /// Welded exact flexures: z holds (force, base moment), see the module docs.
    mixed: Vec<bool>,
    /// Index in z of the first reaction.
    reactions: usize,
    len: usize,
}

fn layout(m: &Mechanism, model: &ModelKind) -> Layout {
    let mut k = 3 * m.bodies.len();
    let wrench = m
        .flexures
        .iter()
        .map(|f| {
            f.tip_body.map(|_| {
                k += 3;
                k - 3
            })
        })
        .collect();
    let reactions = k;
    let nd: usize = m.drives.iter().map(|d| d.components().count()).sum();
    let exact = matches!(model, ModelKind::Exact);
    Layout {
        bodies: m.bodies.len(),
        mixed: m
            .flexures
            .iter()
            .map(|f| exact && f.tip_body.is_some())
            .collect(),
        wrench,
        reactions,
        len: k + nd,
    }
}

/// An evaluation at z.
#[derive(Clone)]
struct Eval {
    /// The point.
    z: Vec<f64>,
    /// Scaled residual.
    r: DVector<f64>,
    /// Each flexure's cantilever equilibrium (base frame, user units).
    eqs: Vec<Equilibrium>,
    /// Mixed flexures: the shot's tip moment and its derivatives.
    mixed: Vec<Option<Mixed>>,
}

/// A mixed flexure's shot (user units): the tip moment EI κ(L), ∂(x, y, θ)_tip and ∂m_tip
/// with respect to its unknowns (fx, fy, EI κ₀).
#[derive(Clone)]
struct Mixed {
    moment: f64,
    dtip: Matrix3<f64>,
    dmoment: [f64; 3],
}

impl Mixed {
    /// The mixed flexure `f` with base-frame tip force `force` and base moment `m0`: one shot.
    fn shoot(f: &Flexure, force: [f64; 2], m0: f64) -> Option<(Mixed, Equilibrium)> {
        let (l, fs, ms) = (f.length(), f.force_scale(), f.moment_scale());
        let k0 = m0 / ms;
        let shot = shoot(k0, force[0] / fs, force[1] / fs, false).ok()?;
        if !shot.y.iter().all(|v| v.is_finite()) {
            return None;
        }
        // unknown c ↔ shooting parameter j (κ₀ 0, a 1, b 2) and its scale
        let param = [(1, 1.0 / fs), (2, 1.0 / fs), (0, 1.0 / ms)];
        let rows = [(2, l), (3, l), (0, 1.0)];
        let dtip = Matrix3::from_fn(|r, c| rows[r].1 * shot.d(rows[r].0, param[c].0) * param[c].1);
        let dmoment = param.map(|(j, sc)| ms * shot.d(1, j) * sc);
        let eq = Equilibrium {
            status: Status::Converged,
            stable: shot.conjugate_free,
            message: None,
            tip: Pose::new(shot.y[2], shot.y[3], shot.y[0]).scaled(l),
            tip_compliance: Matrix3::from_element(f64::NAN),
            energy: shot.y[4] * ms,
            base_moment: m0,
            shape: Vec::new(),
            state: vec![k0],
            iterations: 0,
        };
        let mixed = Mixed {
            moment: shot.kappa() * ms,
            dtip,
            dmoment,
        };
        Some((mixed, eq))
    }

    /// The full equilibrium (shape, stability as a cantilever) at a converged point.
    fn equilibrium(f: &Flexure, force: [f64; 2], m0: f64) -> Option<Equilibrium> {
        let (fs, ms) = (f.force_scale(), f.moment_scale());
        let (k0, a, b) = (m0 / ms, force[0] / fs, force[1] / fs);
        let shot = shoot(k0, a, b, false).ok()?;
        let nd = [TipLoad::at_tip(a, b, shot.kappa())];
        let (_, dr, _) = residual(&shot, &nd);
        let root = Root {
            kappa0: k0,
            shot,
            dr,
        };
        Some(from_root(f, &nd, &root, 0, None))
    }
}

/// The cantilever under the local wrench `w` (base frame) by `model`, warm-started.
fn cantilever(
    model: &ModelKind,
    f: &Flexure,
    w: [f64; 3],
    warm: Option<&[f64]>,
    welded: bool,
) -> Option<Equilibrium> {
    let loads = [TipLoad::at_tip(w[0], w[1], w[2])];
    let fm = model.flexure_model();
    // A welded flexure: near the last point, stable as a cantilever or not (the welds hold
    // both ends), no cold solve once there is a last point. A free tip: the cantilever rule.
    let eq = match warm {
        Some(ws) if welded => fm.stationary(f, &loads, ws)?,
        _ => fm.equilibrium(f, &loads, warm),
    };
    (eq.status == Status::Converged
        && [eq.tip.x, eq.tip.y, eq.tip.angle]
            .iter()
            .all(|v| v.is_finite()))
    .then_some(eq)
}

/// Body poses from z.
fn poses(z: &[f64], nb: usize) -> Vec<Pose> {
    (0..nb)
        .map(|b| Pose::new(z[3 * b], z[3 * b + 1], z[3 * b + 2]))
        .collect()
}

/// The local wrench of each flexure: from z (welded; a mixed flexure's moment from its shot,
/// `moments`) or its tip loads rotated into its base frame (free).
fn local_wrenches(
    m: &Mechanism,
    lay: &Layout,
    z: &[f64],
    moments: &[Option<f64>],
) -> Vec<[f64; 3]> {
    let ps = poses(z, lay.bodies);
    m.flexures
        .iter()
        .enumerate()
        .map(|(i, g)| match lay.wrench[i] {
            Some(k) => [z[k], z[k + 1], moments[i].unwrap_or(z[k + 2])],
            None => {
                let beta = body_pose(&ps, g.base_body).angle + g.base.angle;
                let mut w = [0.0; 3];
                for l in &m.loads {
                    if let GraphLoad::Tip {
                        flexure,
                        force,
                        moment,
                    } = *l
                    {
                        if flexure == i {
                            let f = rotate(-beta, force);
                            w[0] += f[0];
                            w[1] += f[1];
                            w[2] += moment;
                        }
                    }
                }
                w
            }
        })
        .collect()
}

/// The residual of the rigid geometry at z with the flexure tips `tips` (base frames):
/// welds (3 per welded flexure, lengths / L_ref and rad), body equilibria (3 per body, forces
/// / F_ref, moments / (F_ref L_ref)), drives (lengths / L_ref, rad).
fn geometry(
    m: &Mechanism,
    lay: &Layout,
    s: Scales,
    z: &[f64],
    tips: &[Pose],
    moments: &[Option<f64>],
) -> DVector<f64> {
    let ps = poses(z, lay.bodies);
    let w = local_wrenches(m, lay, z, moments);
    let mut r = Vec::with_capacity(lay.len);
    let mut eq = vec![[0.0f64; 3]; lay.bodies];
    let mut add = |b: i64, at: [f64; 2], f: [f64; 2], mo: f64, ps: &[Pose]| {
        if b >= 0 {
            let o = &ps[b as usize];
            let e = &mut eq[b as usize];
            e[0] += f[0];
            e[1] += f[1];
            e[2] += mo + cross([at[0] - o.x, at[1] - o.y], f);
        }
    };
    for (i, g) in m.flexures.iter().enumerate() {
        let base = body_pose(&ps, g.base_body).compose(&g.base);
        let tip_world = base.compose(&tips[i]);
        let fw = rotate(base.angle, [w[i][0], w[i][1]]);
        if let Some(t) = g.tip_body {
            let weld = body_pose(&ps, t).compose(&g.weld);
            let e = relative(&base, &weld);
            r.push((e.x - tips[i].x) / s.length);
            r.push((e.y - tips[i].y) / s.length);
            r.push(e.angle - tips[i].angle);
            // the flexure pulls its tip body back
            add(
                t,
                [tip_world.x, tip_world.y],
                [-fw[0], -fw[1]],
                -w[i][2],
                &ps,
            );
        }
        // and passes the tip wrench to its base body
        let arm = [tip_world.x - base.x, tip_world.y - base.y];
        add(
            g.base_body,
            [base.x, base.y],
            fw,
            w[i][2] + cross(arm, fw),
            &ps,
        );
    }
    for l in &m.loads {
        if let GraphLoad::Body {
            body,
            at,
            force,
            moment,
        } = *l
        {
            let p = ps[body].transform(at);
            add(body as i64, p, force, moment, &ps);
        }
    }
    let mut k = lay.reactions;
    let mut drives = Vec::new();
    for d in &m.drives {
        let p = ps[d.body].transform(d.at);
        let mut f = [0.0; 2];
        let mut mo = 0.0;
        for (c, v) in d.components() {
            let mu = z[k];
            k += 1;
            match c {
                0 => {
                    f[0] = mu;
                    drives.push((p[0] - v) / s.length);
                }
                1 => {
                    f[1] = mu;
                    drives.push((p[1] - v) / s.length);
                }
                _ => {
                    mo = mu;
                    drives.push(ps[d.body].angle - v);
                }
            }
        }
        add(d.body as i64, p, f, mo, &ps);
    }
    for e in &eq {
        r.push(e[0] / s.force);
        r.push(e[1] / s.force);
        r.push(e[2] / (s.force * s.length));
    }
    r.extend(drives);
    DVector::from_vec(r)
}

fn evaluate(
    m: &Mechanism,
    model: &ModelKind,
    lay: &Layout,
    s: Scales,
    z: &[f64],
    warm: Option<&[&[f64]]>,
    budget: &Cell<usize>,
) -> Option<Eval> {
    let none = vec![None; m.flexures.len()];
    let w = local_wrenches(m, lay, z, &none);
    let mut eqs = Vec::with_capacity(m.flexures.len());
    let mut mixed = Vec::with_capacity(m.flexures.len());
    for (i, g) in m.flexures.iter().enumerate() {
        let left = budget.get().checked_sub(1)?;
        budget.set(left);
        if lay.mixed[i] {
            let (mx, eq) = Mixed::shoot(&g.flexure, [w[i][0], w[i][1]], w[i][2])?;
            eqs.push(eq);
            mixed.push(Some(mx));
            continue;
        }
        let ws = warm.map(|e| e[i]).filter(|s| !s.is_empty());
        eqs.push(cantilever(
            model,
            &g.flexure,
            w[i],
            ws,
            g.tip_body.is_some(),
        )?);
        mixed.push(None);
    }
    let tips: Vec<Pose> = eqs.iter().map(|e| e.tip).collect();
    let moments = moments(&mixed);
    let r = geometry(m, lay, s, z, &tips, &moments);
    r.iter().all(|v| v.is_finite()).then_some(Eval {
        z: z.to_vec(),
        r,
        eqs,
        mixed,
    })
}

/// The mixed flexures' tip moments (`None` for the others).
fn moments(mixed: &[Option<Mixed>]) -> Vec<Option<f64>> {
    mixed.iter().map(|x| x.as_ref().map(|x| x.moment)).collect()
}

/// ∂r/∂z: central differences of the geometry in z and in the tips, chained with each
/// flexure's tip compliance (a mixed flexure: its shot's derivatives).
fn jacobian(m: &Mechanism, lay: &Layout, s: Scales, z: &[f64], ev: &Eval) -> DMatrix<f64> {
    let tips: Vec<Pose> = ev.eqs.iter().map(|e| e.tip).collect();
    let mo = moments(&ev.mixed);
    let n = lay.len;
    let mut jac = DMatrix::zeros(n, n);
    let step = |k: usize| -> f64 {
        let base = if k < 3 * lay.bodies {
            if k % 3 == 2 {
                1.0
            } else {
                s.length
            }
        } else {
            s.force * s.length
        };
        1e-6 * base.max(z[k].abs())
    };
    for k in 0..n {
        let h = step(k);
        let mut zp = z.to_vec();
        let mut zm = z.to_vec();
        zp[k] += h;
        zm[k] -= h;
        let col = (geometry(m, lay, s, &zp, &tips, &mo) - geometry(m, lay, s, &zm, &tips, &mo))
            / (2.0 * h);
        jac.set_column(k, &col);
    }
    // d r/d tip_i, chained with C_i = ∂tip_i/∂w_i into the wrench columns (welded) or the base
    // body's angle column (free tips: the local load turns with the base).
    let w = local_wrenches(m, lay, z, &mo);
    for (i, g) in m.flexures.iter().enumerate() {
        let mut dt = DMatrix::zeros(n, 3);
        for c in 0..3 {
            let h = 1e-6 * if c < 2 { s.length } else { 1.0 };
            let (mut tp, mut tm) = (tips.clone(), tips.clone());
            let bump = |p: &mut Pose, d: f64| match c {
                0 => p.x += d,
                1 => p.y += d,
                _ => p.angle += d,
            };
            bump(&mut tp[i], h);
            bump(&mut tm[i], -h);
            let col =
                (geometry(m, lay, s, z, &tp, &mo) - geometry(m, lay, s, z, &tm, &mo)) / (2.0 * h);
            dt.set_column(c, &col);
        }
        if let (Some(mx), Some(k)) = (&ev.mixed[i], lay.wrench[i]) {
            // r depends on the unknowns through the tip and the tip moment
            let h = 1e-6 * s.force * s.length;
            let (mut mp, mut mm) = (mo.clone(), mo.clone());
            mp[i] = Some(mx.moment + h);
            mm[i] = Some(mx.moment - h);
            let dm = (geometry(m, lay, s, z, &tips, &mp) - geometry(m, lay, s, z, &tips, &mm))
                / (2.0 * h);
            let dtip = DMatrix::from_fn(3, 3, |a, b| mx.dtip[(a, b)]);
            let add = &dt * dtip;
            for c in 0..3 {
                let mut col = jac.column_mut(k + c);
                col += add.column(c) + &dm * mx.dmoment[c];
            }
            continue;
        }
        let cmp = ev.eqs[i].tip_compliance;
        let cm = DMatrix::from_fn(3, 3, |a, b| cmp[(a, b)]);
        match lay.wrench[i] {
            Some(k) => {
                let add = &dt * &cm;
                for c in 0..3 {
                    let mut col = jac.column_mut(k + c);
                    col += add.column(c);
                }
            }
            None if g.base_body >= 0 => {
                let dw = DVector::from_vec(vec![w[i][1], -w[i][0], 0.0]);
                let add = &dt * (&cm * dw);
                let b = g.base_body as usize;
                let mut col = jac.column_mut(3 * b + 2);
                col += add;
            }
            None => {}
        }
    }
    jac
}

/// Most flexure solves one mechanism solve may spend before it reports non-convergence (the
/// drive beyond reach, a load past every fold: a few hundred milliseconds natively).
pub const WORK_BUDGET: usize = 20_000;

/// Solve at the full load, from rest by load continuation (or from `warm`, a previous
/// solution's `state`, first; if that fails the message says [`FROM_REST`]). An unstable
/// result whose body compliance has a negative eigenvalue is left along its eigenvector for a
/// stable equilibrium when Newton finds one there (message [`STEPPED_OFF`]).
pub fn solve(m: &Mechanism, model: &ModelKind, warm: Option<&[f64]>) -> GraphSolution {
    solve_with(m, model, warm, true, true).expect("a cold solve always returns")
}

/// A step of a sweep: Newton from `warm` alone (no continuation from rest; not converged
/// when it fails: shorten the step), stepping off an unstable result as [`solve`] does.
pub fn step(m: &Mechanism, model: &ModelKind, warm: &[f64]) -> GraphSolution {
    solve_with(m, model, Some(warm), false, true).unwrap_or_else(|| {
        failed(
            m,
            &layout(m, model),
            "Newton from the warm start did not converge (no continuation from rest was tried: shorten the step)",
        )
    })
}

/// Newton from `warm` (a previous solution's `state`) alone, no continuation from rest: the
/// step of a path. `None` when it does not converge.
pub fn solve_warm(m: &Mechanism, model: &ModelKind, warm: &[f64]) -> Option<GraphSolution> {
    solve_with(m, model, Some(warm), false, false)
}

fn solve_with(
    m: &Mechanism,
    model: &ModelKind,
    warm: Option<&[f64]>,
    cold: bool,
    stepping_off: bool,
) -> Option<GraphSolution> {
    let lay = layout(m, model);
    let length = m
        .flexures
        .iter()
        .map(|f| f.flexure.length())
        .fold(0.0, f64::max);
    let force = m
        .flexures
        .iter()
        .map(|f| f.flexure.force_scale())
        .fold(0.0, f64::max);
    let s = Scales { length, force };
    let mut z0 = Vec::with_capacity(lay.len);
    for b in &m.bodies {
        z0.extend_from_slice(&[b.x, b.y, b.angle]);
    }
    z0.resize(lay.len, 0.0);
    let mut steps = 0;
    let budget = Cell::new(WORK_BUDGET);
    let settings = newton::Settings {
        tol: 1e-11,
        max_iter: 40,
        halvings: 12,
        acceptance: newton::Acceptance::Decrease,
        floor: None,
    };
    let run = |mech: &Mechanism, ev: Eval, steps: &mut usize| -> Option<Eval> {
        newton::solve(
            ev.z.clone(),
            ev,
            &settings,
            steps,
            |e: &Eval| e.r.amax(),
            |e| jacobian(mech, &lay, s, &e.z, e).lu().solve(&(-&e.r)),
            |zt, e| evaluate(mech, model, &lay, s, zt, Some(&states(&e.eqs)), &budget),
        )
        .map(|(_, e)| e)
    };
    // warm start at the full load
    let mut result: Option<Eval> = None;
    if let Some((wz, ws)) = warm.and_then(|w| split_state(w, &lay, m.flexures.len())) {
        if let Some(ev) = evaluate(m, model, &lay, s, &wz, Some(&ws), &budget) {
            result = run(m, ev, &mut steps);
        }
    }
    if result.is_none() && !cold {
        return None;
    }
    let warm_failed = warm.is_some() && result.is_none();
    if result.is_none() {
        // continuation in λ from rest
        let mut lambda: f64 = 0.0;
        let mut h: f64 = 0.25;
        let Some(mut ev) = evaluate(m, model, &lay, s, &z0, None, &budget) else {
            return Some(failed(
                m,
                &lay,
                "the mechanism could not be evaluated at rest",
            ));
        };
        let mut seeded = false;
        while lambda < 1.0 && h > 1e-4 {
            let target = (lambda + h).min(1.0);
            let mech = m.scaled(target);
            // the first step failed from rest (a straight flexure compressed by a drive is a
            // singular point): from rest nudged along the loads
            let from = match seed(m, &lay, s, &z0) {
                Some(z) if lambda == 0.0 && seeded => z,
                _ => ev.z.clone(),
            };
            let start = evaluate(
                &mech,
                model,
                &lay,
                s,
                &from,
                Some(&states(&ev.eqs)),
                &budget,
            );
            match start.and_then(|e0| run(&mech, e0, &mut steps)) {
                Some(en) => {
                    ev = en;
                    lambda = target;
                    h = (h * 1.5).min(0.5);
                }
                None => {
                    h *= 0.5;
                    seeded = lambda == 0.0;
                }
            }
            if budget.get() == 0 {
                break;
            }
        }
        if lambda >= 1.0 {
            result = Some(ev);
        } else {
            let mut out = finish(m, model, &lay, s, &ev, steps);
            out.converged = false;
            let few = model.discretisation().map(|d| d.dofs()).filter(|n| *n < 3);
            let spent = budget.get() == 0;
            out.message = Some(match few {
                Some(n) if m.flexures.iter().any(|g| g.tip_body.is_some()) => format!(
                    "no equilibrium could be followed past λ = {lambda:.3}: the {} model gives a flexure {n} coordinate{}, so a flexure welded at both ends cannot in general reach its weld (use exact, scm, fem or prb3r)",
                    model.name(),
                    if n == 1 { "" } else { "s" }
                ),
                _ if spent => format!(
                    "no equilibrium found within {WORK_BUDGET} flexure solves (followed to λ = {lambda:.3} of the load and drives)"
                ),
                _ => format!(
                    "no equilibrium could be followed past λ = {lambda:.3} of the load and drives (a zero-stiffness motion, a drive beyond reach, or a fold)"
                ),
            });
            return Some(out);
        }
    }
    let ev = result.expect("set above");
    let mut out = finish(m, model, &lay, s, &ev, steps);
    if warm_failed {
        out.message = Some(FROM_REST.to_string());
    }
    if stepping_off && !out.stable {
        if let Some(off) = step_off(&lay, s, &ev, &out, |z, e| {
            let mut it = 0;
            let r = evaluate(m, model, &lay, s, z, Some(&states(&e.eqs)), &budget)
                .and_then(|e0| run(m, e0, &mut it));
            steps += it;
            r
        }) {
            let mut off = finish(m, model, &lay, s, &off, steps);
            if off.stable {
                off.message = Some(match &out.message {
                    Some(m0) => format!("{m0}; {STEPPED_OFF}"),
                    None => STEPPED_OFF.to_string(),
                });
                return Some(off);
            }
        }
    }
    Some(out)
}

/// The message of a solve whose warm start did not converge, solved from rest instead (the
/// result may lie on another branch than the warm start's).
pub const FROM_REST: &str = "the warm start did not converge: solved from rest";

/// The message of a solve that left an unstable equilibrium for a stable one.
pub const STEPPED_OFF: &str =
    "stepped off an unstable equilibrium (along the body motion of negative stiffness) to a stable one";

/// From an unstable equilibrium whose body compliance (drives held) has a negative
/// eigenvalue, Newton (`newton`) from the bodies displaced ±0.05 L_ref along its eigenvector
/// (non-dimensional: lengths by L_ref, angles in rad): the first converged point, `None` when
/// there is no such direction or neither side converges. (The caller keeps it if stable.)
fn step_off(
    lay: &Layout,
    s: Scales,
    ev: &Eval,
    out: &GraphSolution,
    mut newton: impl FnMut(&[f64], &Eval) -> Option<Eval>,
) -> Option<Eval> {
    let c = &out.compliance;
    if c.nrows() == 0 || c.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let q = |i: usize| if i % 3 == 2 { 1.0 } else { s.length };
    let eig = nondimensional(c, s).symmetric_eigen();
    let (k, lowest) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .fold(
            (0, f64::INFINITY),
            |a, (i, v)| if *v < a.1 { (i, *v) } else { a },
        );
    if lowest >= -1e-9 {
        return None;
    }
    let v = eig.eigenvectors.column(k);
    [1.0, -1.0].into_iter().find_map(|sign| {
        let mut z = ev.z.clone();
        for a in 0..3 * lay.bodies {
            z[a] += sign * 0.05 * v[a] * q(a);
        }
        newton(&z, ev)
    })
}

/// Rest poses nudged by 0.05 L_ref on each body along the net dead force on it and the
/// displacement its drives prescribe, and the welded flexures' wrenches that bend them to
/// match by small-deflection theory (tip force and moment EI/L³ [[12, −6L], [−6L, 4L²]]
/// (δy, δθ)); `None` when nothing moves a body. A start that breaks the symmetry of a
/// straight, compressed state (a clamped–clamped beam whose span a drive shortens).
fn seed(m: &Mechanism, lay: &Layout, s: Scales, z0: &[f64]) -> Option<Vec<f64>> {
    let mut dir = vec![[0.0f64; 2]; lay.bodies];
    let mut push = |b: usize, v: [f64; 2]| {
        let n = v[0].hypot(v[1]);
        if n > 0.0 && n.is_finite() {
            dir[b][0] += v[0] / n;
            dir[b][1] += v[1] / n;
        }
    };
    for l in &m.loads {
        if let GraphLoad::Body { body, force, .. } = *l {
            push(body, force);
        }
    }
    for d in &m.drives {
        let p = m.bodies[d.body].transform(d.at);
        push(
            d.body,
            [d.x.map_or(0.0, |x| x - p[0]), d.y.map_or(0.0, |y| y - p[1])],
        );
    }
    let mut z = z0.to_vec();
    let mut any = false;
    for (b, v) in dir.iter().enumerate() {
        let n = v[0].hypot(v[1]);
        if n > 1e-12 {
            z[3 * b] += 0.05 * s.length * v[0] / n;
            z[3 * b + 1] += 0.05 * s.length * v[1] / n;
            any = true;
        }
    }
    if !any {
        return None;
    }
    let ps = poses(&z, lay.bodies);
    for (i, g) in m.flexures.iter().enumerate() {
        let (Some(k), Some(t)) = (lay.wrench[i], g.tip_body) else {
            continue;
        };
        let base = body_pose(&ps, g.base_body).compose(&g.base);
        let e = relative(&base, &body_pose(&ps, t).compose(&g.weld));
        let (l, ei) = (g.flexure.length(), g.flexure.ei());
        let fy = ei / l.powi(3) * (12.0 * e.y - 6.0 * l * e.angle);
        let mo = ei / l.powi(3) * (-6.0 * l * e.y + 4.0 * l * l * e.angle);
        z[k + 1] = fy;
        z[k + 2] = if lay.mixed[i] { mo + fy * l } else { mo };
    }
    Some(z)
}

/// The flexures' states of an evaluation, for warm starts.
fn states(eqs: &[Equilibrium]) -> Vec<&[f64]> {
    eqs.iter().map(|e| e.state.as_slice()).collect()
}

/// A solution's `state` — the length of its z, z, then each flexure's state after its
/// length — split into z for the layout `lay` and the flexures' states (`None` if it does not
/// fit). A state from the same bodies and flexures under other drives keeps its poses and
/// wrenches; the reactions start at zero.
fn split_state<'a>(
    w: &'a [f64],
    lay: &Layout,
    flexures: usize,
) -> Option<(Vec<f64>, Vec<&'a [f64]>)> {
    if w.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let (&n, rest) = w.split_first()?;
    if n < 0.0 || n.fract() != 0.0 || n as usize > rest.len() || (n as usize) < lay.reactions {
        return None;
    }
    let (z, mut rest) = rest.split_at(n as usize);
    let mut z = z.to_vec();
    if z.len() != lay.len {
        z.truncate(lay.reactions);
        z.resize(lay.len, 0.0);
    }
    let mut out = Vec::with_capacity(flexures);
    for _ in 0..flexures {
        let (&len, tail) = rest.split_first()?;
        if len < 0.0 || len.fract() != 0.0 || len as usize > tail.len() {
            return None;
        }
        let (st, tail) = tail.split_at(len as usize);
        out.push(st);
        rest = tail;
    }
    rest.is_empty().then_some((z, out))
}

fn failed(m: &Mechanism, lay: &Layout, why: &str) -> GraphSolution {
    GraphSolution {
        converged: false,
        stable: false,
        message: Some(why.to_string()),
        bodies: m.bodies.clone(),
        flexures: Vec::new(),
        reactions: vec![[0.0; 3]; m.drives.len()],
        energy: f64::NAN,
        compliance: DMatrix::from_element(3 * lay.bodies, 3 * lay.bodies, f64::NAN),
        state: Vec::new(),
        iterations: 0,
    }
}

/// The solution's outputs at a converged z.
fn finish(
    m: &Mechanism,
    model: &ModelKind,
    lay: &Layout,
    s: Scales,
    ev: &Eval,
    steps: usize,
) -> GraphSolution {
    let z = &ev.z;
    let ps = poses(z, lay.bodies);
    let w = local_wrenches(m, lay, z, &moments(&ev.mixed));
    // the mixed flexures' full equilibria (shapes), from their shots
    let eqs: Vec<Equilibrium> = m
        .flexures
        .iter()
        .enumerate()
        .map(|(i, g)| {
            let e = &ev.eqs[i];
            match lay.wrench[i].filter(|_| lay.mixed[i]) {
                Some(k) => Mixed::equilibrium(&g.flexure, [z[k], z[k + 1]], z[k + 2])
                    .unwrap_or_else(|| e.clone()),
                None => e.clone(),
            }
        })
        .collect();
    let mut flexures = Vec::with_capacity(m.flexures.len());
    for (i, g) in m.flexures.iter().enumerate() {
        let base = body_pose(&ps, g.base_body).compose(&g.base);
        let e = &eqs[i];
        let fw = rotate(base.angle, [w[i][0], w[i][1]]);
        flexures.push(FlexureOut {
            base,
            tip: base.compose(&e.tip),
            shape: e.shape.iter().map(|p| base.transform(*p)).collect(),
            base_moment: e.base_moment,
            tip_wrench: [fw[0], fw[1], w[i][2]],
            energy: e.energy,
            stable: true,
            local_wrench: w[i],
            coordinates: e.state.clone(),
        });
    }
    let mut reactions = Vec::with_capacity(m.drives.len());
    let mut k = lay.reactions;
    for d in &m.drives {
        let mut r = [0.0; 3];
        for (c, _) in d.components() {
            r[c] = z[k];
            k += 1;
        }
        reactions.push(r);
    }
    // Body compliance with the welds and drives held: J δz = −(unit generalised force).
    let j = jacobian(m, lay, s, z, ev);
    let nb = 3 * lay.bodies;
    let nw = lay.reactions - nb;
    let mut compliance = DMatrix::from_element(nb, nb, f64::NAN);
    if let Some(lu) = Some(j.lu()).filter(|lu| lu.is_invertible()) {
        for k in 0..nb {
            let mut f = DVector::zeros(lay.len);
            f[nw + k] = -1.0
                / if k % 3 == 2 {
                    s.force * s.length
                } else {
                    s.force
                };
            if let Some(dz) = lu.solve(&f) {
                for a in 0..nb {
                    compliance[(a, k)] = dz[a];
                }
            }
        }
        let t = compliance.transpose();
        compliance = (&compliance + t) * 0.5;
    }
    let held: Vec<bool> = m
        .flexures
        .iter()
        .zip(&eqs)
        .zip(&w)
        .map(|((g, e), w)| match g.tip_body {
            // a cantilever-stable flexure is stable held (a subspace of its variations)
            Some(_) => e.stable || held_stable(model, &g.flexure, e, *w),
            None => e.stable,
        })
        .collect();
    let stable = held.iter().all(|h| *h) && semidefinite(&compliance, s);
    let mut state = vec![z.len() as f64];
    state.extend_from_slice(z);
    for e in &eqs {
        state.push(e.state.len() as f64);
        state.extend_from_slice(&e.state);
    }
    for (f, h) in flexures.iter_mut().zip(&held) {
        f.stable = *h;
    }
    GraphSolution {
        converged: true,
        stable,
        message: None,
        bodies: ps,
        energy: flexures.iter().map(|f| f.energy).sum(),
        flexures,
        reactions,
        compliance,
        state,
        iterations: steps,
    }
}

/// Elements of the many-element model that stands in for the exact elastica in the held-ends
/// stability test.
const HELD_TEST_ELEMENTS: usize = 64;

/// Is a flexure's equilibrium stable with both its ends held? With K its cantilever stiffness
/// (Hessian of V in its coordinates) and C = J K⁻¹ Jᵀ its tip compliance, the second variation
/// on the motions that keep the tip fixed has neg(K) − neg(C) negative eigenvalues (the
/// inertia of the bordered matrix [[K, Jᵀ], [J, 0]] counted two ways: Haynsworth, and the
/// null-space reduction), so it is stable when neg(K) = neg(C) and K is nonsingular. The exact
/// elastica is tested through the many-element model with 64 elements sampling its curvature
/// (q_k = κ(s_k)/N). A free tip: stable as a cantilever.
fn held_stable(model: &ModelKind, f: &Flexure, e: &Equilibrium, w: [f64; 3]) -> bool {
    let (l, fs) = (f.length(), f.force_scale());
    let nd = [TipLoad::at_tip(w[0], w[1], w[2]).nondimensional(l, fs)];
    let fem;
    let (d, q): (&dyn Discretisation, Vec<f64>) = match model.discretisation() {
        Some(d) => (d, e.state.clone()),
        None => {
            let Some(&k0) = e.state.first() else {
                return false;
            };
            let n = HELD_TEST_ELEMENTS;
            let (a, b) = (nd[0].force[0], nd[0].force[1]);
            let mut q = Vec::with_capacity(n);
            for k in 0..n {
                let t = (k as f64 + 0.5) / n as f64;
                match shoot(k0 * t, a * t * t, b * t * t, false) {
                    Ok(shot) => q.push(shot.kappa() / t / n as f64),
                    Err(_) => return false,
                }
            }
            fem = ManyElement::new(n).expect("64 elements are in range");
            (&fem, q)
        }
    };
    if q.len() != d.dofs() {
        return false;
    }
    let k = potential(d, &q, &nd).hess;
    let kin = d.kinematics(&q);
    let eig = k.clone().symmetric_eigenvalues();
    let scale = eig.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if eig.iter().any(|v| v.abs() <= 1e-12 * scale) {
        return false;
    }
    let neg_k = eig.iter().filter(|v| **v < 0.0).count();
    let Some(kinv) = k.try_inverse() else {
        return false;
    };
    let c = &kin.jac * kinv * kin.jac.transpose();
    let ct = c.transpose();
    let c = c + ct; // twice the symmetric part: only signs are counted
    let ce = c.symmetric_eigenvalues();
    let cscale = ce.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let neg_c = ce.iter().filter(|v| **v < -1e-10 * cscale).count();
    neg_k == neg_c
}

/// The symmetric part of the body compliance, non-dimensional: lengths by L_ref, forces by
/// F_ref, moments by F_ref L_ref.
fn nondimensional(c: &DMatrix<f64>, s: Scales) -> DMatrix<f64> {
    let q = |i: usize| if i % 3 == 2 { 1.0 } else { s.length };
    let f = |i: usize| {
        if i % 3 == 2 {
            s.force * s.length
        } else {
            s.force
        }
    };
    let nd = DMatrix::from_fn(c.nrows(), c.ncols(), |a, b| c[(a, b)] * f(b) / q(a));
    (&nd + nd.transpose()) * 0.5
}

/// The body compliance is positive semidefinite (up to rounding): non-dimensional (lengths
/// by L_ref, forces by EI/L_ref², moments by EI/L_ref), every eigenvalue above −10⁻⁹. Past a
/// fold the compliance has a large negative eigenvalue; an inextensible flexure's axial
/// compliance and a driven coordinate's are zero, so zero eigenvalues are admissible.
fn semidefinite(c: &DMatrix<f64>, s: Scales) -> bool {
    if c.nrows() == 0 {
        return true;
    }
    if c.iter().any(|v| !v.is_finite()) {
        return false;
    }
    let nd = nondimensional(c, s);
    nd.symmetric_eigenvalues().iter().all(|v| *v >= -1e-9)
}
