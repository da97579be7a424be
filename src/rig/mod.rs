//! The double flexure–rigid-body system of paper 002 (Sections 3a, 4, 5; Table 1): two steel
//! flexures and two rigid bodies in series under gravity, each flexure bent by a lead-screw
//! actuator through a linkage (eqs 3.6–3.9, 4.8–4.9), with statics, dynamics and
//! feedforward trajectory control against an idealised-hinge model (Section 5, Figs 12–15).
//!
//! **Geometry (SI units; the paper's figures are lost, so these choices are ours).** Flexure 1
//! is clamped at the origin along +x; gravity is −y. Body 1 runs from flexure 1's tip a length
//! l_p1 + l_r1 along its axis to flexure 2's base; body 2 runs l_p2 + l_r2 from flexure 2's tip
//! to the end point whose trajectory is controlled (paper 002, Section 5). Body k's centre of
//! mass is x_ak along and y_ak below the centreline from flexure k's tip (eq. 4.1). Actuator k's
//! rod runs parallel to the axis of flexure k's base, l_vk below it, its end R_k at x = κ_k + l_0k
//! from flexure k's fixed end; a link of length l_1k joins R_k to the point P_k of body k at
//! l_pk − l_2k along and l_vk below the centreline from flexure k's tip (eq. 3.8). The link is a
//! two-force member: the actuator force F_Ak is the component of its force along the rod
//! (eq. 3.6), and the link force is the multiplier of the constraint |P_k − R_k| = l_1k.
//! Actuator 2 is carried by body 1 (eq. 4.9), so its reaction acts on body 1.
//!
//! **Dynamics.** Massless flexures (each an exact elastica at every instant) and rigid bodies
//! with mass and inertia (eqs 4.1–4.7, Appendix A). Rather than the paper's BVP in arc length
//! with backward differences in time, each time step adds the body inertia as an incremental
//! potential Π = Σ (c m/Δt²)|x_c − x̃|² + (c I/Δt²)(θ − θ̃)² to the static problem, so one step is
//! one exact static solve (see [`crate::system`]). Two schemes: the paper's second-order
//! backward differences (eq. 4.5, `Bdf2`) and the trapezoidal rule (average acceleration,
//! `Trapezoidal`), which conserves energy; they agree as Δt → 0.
//!
//! **Idealised hinges.** The comparison model replaces each flexure by a rigid link of the
//! same length with a frictionless pin at its middle; its kinematics alone fix the rod
//! extensions for a demanded end point.

pub mod linkage;

use serde::{Deserialize, Serialize};

use crate::chain::{Chain, ChainLoad, Link, PointRef};
use crate::error::FlexlabError;
use crate::flexure::Flexure;
use crate::jet::{Jet, PoseJet};
use crate::pose::Pose;
use crate::system::{self, Problem, Solution, Terms};

/// The centre we use for the circular trajectory (a): 1000 mm out, level with the base,
/// inside the reach of the arm (paper 002 does not give its centre).
pub const CIRCLE_CENTRE: [f64; 2] = [1.0, 0.0];

/// Parameters of the double system (Table 1 of paper 002 and the flexure of Section 3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(default)]
pub struct RigParams {
    /// Flexure length (m).
    pub flexure_length: f64,
    /// Flexure bending stiffness E I (N m²): 193 GPa × 1.6e-13 m⁴.
    pub flexure_ei: f64,
    /// Rigid body lengths l_r (m).
    pub body_length: [f64; 2],
    /// Flexure clamp lengths l_p (m).
    pub clamp: [f64; 2],
    /// Masses (kg).
    pub mass: [f64; 2],
    /// Centre of mass along the centreline from the flexure tip, x_a (m).
    pub com_along: [f64; 2],
    /// Centre of mass below the centreline, y_a (m).
    pub com_below: [f64; 2],
    /// Moments of inertia about the centres of mass (kg m²).
    pub inertia: [f64; 2],
    /// Actuator rod offsets κ (m).
    pub rod_offset: [f64; 2],
    /// Link lengths l_1 (m).
    pub link: [f64; 2],
    /// Linkage l_2 (m).
    pub l2: [f64; 2],
    /// Linkage l_v (m).
    pub lv: [f64; 2],
    /// Gravity (m/s²).
    pub gravity: f64,
}

impl Default for RigParams {
    fn default() -> Self {
        Self {
            flexure_length: 0.030,
            flexure_ei: 193e9 * 1.6e-13,
            body_length: [0.500, 0.450],
            clamp: [0.0346, 0.0346],
            mass: [2.585, 0.650],
            com_along: [0.2046, 0.1976],
            com_below: [0.048, 0.075],
            inertia: [0.177, 0.0167],
            rod_offset: [-0.184, -0.150],
            link: [0.093, 0.093],
            l2: [0.0215, 0.0215],
            lv: [0.073, 0.073],
            gravity: 9.81,
        }
    }
}

/// Time-stepping scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum Scheme {
    /// Second-order backward differences (paper 002, eq. 4.5).
    Bdf2,
    /// Trapezoidal rule (average acceleration; energy conserving).
    Trapezoidal,
}

/// A state of the rig.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct RigState {
    /// Rod extensions l_01, l_02 (m).
    pub rods: [f64; 2],
    /// Actuator forces F_A1, F_A2 (N), along the rods, positive pushing.
    pub forces: [f64; 2],
    /// End point (m).
    pub end: [f64; 2],
    /// Flexure tip poses in their base frames (m, rad), as in the paper's (x_f, y_f, θ_f).
    pub flexure_tips: [[f64; 3]; 2],
    /// World poses of flexure 1 tip, flexure 2 base, flexure 2 tip, end.
    pub frames: [[f64; 3]; 4],
    /// Both flexures stable as cantilevers under their tip wrenches.
    pub stable: bool,
    /// Elastic energy (J).
    pub energy: f64,
    /// The solver's unknowns, for warm starts.
    pub unknowns: Vec<f64>,
}

/// The rig: parameters and its chain.
#[derive(Debug, Clone)]
pub struct Rig {
    /// Parameters.
    pub params: RigParams,
    chain: Chain,
    body: [f64; 2],
}

fn check(field: &str, v: f64, positive: bool) -> Result<(), FlexlabError> {
    if !v.is_finite() || (positive && v <= 0.0) {
        return Err(FlexlabError::invalid(
            field,
            format!(
                "must be a finite{} number, got {v}",
                if positive { " positive" } else { "" }
            ),
        ));
    }
    Ok(())
}

impl Rig {
    /// Validate parameters and build the rig.
    pub fn new(p: RigParams) -> Result<Self, FlexlabError> {
        check("params.flexure_length", p.flexure_length, true)?;
        check("params.flexure_ei", p.flexure_ei, true)?;
        check("params.gravity", p.gravity, false)?;
        for k in 0..2 {
            check(&format!("params.body_length[{k}]"), p.body_length[k], true)?;
            check(&format!("params.clamp[{k}]"), p.clamp[k], false)?;
            check(&format!("params.mass[{k}]"), p.mass[k], true)?;
            check(&format!("params.inertia[{k}]"), p.inertia[k], true)?;
            check(&format!("params.com_along[{k}]"), p.com_along[k], false)?;
            check(&format!("params.com_below[{k}]"), p.com_below[k], false)?;
            check(&format!("params.rod_offset[{k}]"), p.rod_offset[k], false)?;
            check(&format!("params.link[{k}]"), p.link[k], true)?;
            check(&format!("params.l2[{k}]"), p.l2[k], false)?;
            check(&format!("params.lv[{k}]"), p.lv[k], false)?;
        }
        let f = Flexure::new(p.flexure_length, p.flexure_ei)?;
        let body = [p.clamp[0] + p.body_length[0], p.clamp[1] + p.body_length[1]];
        let chain = Chain {
            base: Pose::default(),
            links: vec![
                Link::Flexure(f),
                Link::Rigid {
                    length: body[0],
                    angle: 0.0,
                },
                Link::Flexure(f),
                Link::Rigid {
                    length: body[1],
                    angle: 0.0,
                },
            ],
            loads: (0..2)
                .map(|k| ChainLoad {
                    point: PointRef {
                        segment: 2 * k as i64 + 1,
                        at: [p.com_along[k] - body[k], -p.com_below[k]],
                    },
                    force: [0.0, -p.mass[k] * p.gravity],
                    moment: 0.0,
                })
                .collect(),
            tendon: None,
            probes: Vec::new(),
        };
        Ok(Self {
            params: p,
            chain,
            body,
        })
    }

    /// Rod extensions with which both flexures are straight when there is no gravity.
    pub fn nominal_rods(&self) -> [f64; 2] {
        let p = &self.params;
        [0, 1].map(|k| p.flexure_length + p.clamp[k] - p.l2[k] - p.link[k] - p.rod_offset[k])
    }

    /// Attachment point P_k of link k (segment, point).
    fn attachment(&self, k: usize) -> PointRef {
        let p = &self.params;
        PointRef {
            segment: 2 * k as i64 + 1,
            at: [p.clamp[k] - p.l2[k] - self.body[k], -p.lv[k]],
        }
    }

    /// Rod end R_k for extension l0 (segment, point).
    fn rod_end(&self, k: usize, l0: f64) -> PointRef {
        let p = &self.params;
        PointRef {
            segment: if k == 0 { -1 } else { 1 },
            at: [p.rod_offset[k] + l0, -p.lv[k]],
        }
    }

    /// Centre of mass of body k (segment, point).
    fn com(&self, k: usize) -> PointRef {
        self.chain.loads[k].point
    }

    /// Link constraints |P − R|² − l₁² with rod ends at extensions `rods` (jets).
    fn links(&self, frames: &[PoseJet], rods: &[Jet; 2], n: usize) -> Vec<Jet> {
        (0..2)
            .map(|k| {
                let (px, py) = self.chain.point(frames, &self.attachment(k), n);
                // R at zero extension, plus the extension along the rod's axis.
                let r0 = self.rod_end(k, 0.0);
                let (rx, ry) = self.chain.point(frames, &r0, n);
                let axis = if r0.segment < 0 {
                    Jet::constant(0.0, n)
                } else {
                    frames[r0.segment as usize].angle.clone()
                };
                let (s, c) = axis.sin_cos();
                let rx = rx.add(&c.mul(&rods[k]));
                let ry = ry.add(&s.mul(&rods[k]));
                let dx = px.sub(&rx);
                let dy = py.sub(&ry);
                dx.mul(&dx)
                    .add(&dy.mul(&dy))
                    .offset(-self.params.link[k].powi(2))
            })
            .collect()
    }

    /// The end point (jets).
    fn end(&self, frames: &[PoseJet], n: usize) -> (Jet, Jet) {
        self.chain.point(
            frames,
            &PointRef {
                segment: 3,
                at: [0.0, 0.0],
            },
            n,
        )
    }

    fn state(&self, sol: &Solution, rods: [f64; 2], forces_mu: [f64; 2]) -> RigState {
        let e = sol.ends.clone();
        // F_A = link force component along the rod; the multiplier μ of |P−R|² − l² gives a
        // force 2μ(P − R) on P, so F_A = 2μ (P − R)·rod axis, pushing positive.
        let forces = [0, 1].map(|k| {
            let frames0: Vec<PoseJet> = e
                .iter()
                .map(|p| PoseJet::constant(p[0], p[1], p[2], 0))
                .collect();
            let (px, py) = self.chain.point(&frames0, &self.attachment(k), 0);
            let r0 = self.rod_end(k, rods[k]);
            let (rx, ry) = self.chain.point(&frames0, &r0, 0);
            let axis = if r0.segment < 0 {
                0.0
            } else {
                e[r0.segment as usize][2]
            };
            let d = [px.v - rx.v, py.v - ry.v];
            -2.0 * forces_mu[k] * (d[0] * axis.cos() + d[1] * axis.sin())
        });
        RigState {
            rods,
            forces,
            end: [e[3][0], e[3][1]],
            flexure_tips: [sol.tips[0], sol.tips[1]],
            frames: [e[0], e[1], e[2], e[3]],
            stable: sol.flexures_stable,
            energy: sol.energy,
            unknowns: sol.y.clone(),
        }
    }
}

/// Statics at given rod extensions, with extra (inertial) potential.
struct Static<'a> {
    rig: &'a Rig,
    rods: [f64; 2],
    gravity_scale: f64,
    inertia: Option<Inertia>,
}

/// Incremental inertial potential of a time step: Π = Σ c (m |x_c − x̃|² + I (θ − θ̃)²)/Δt².
#[derive(Debug, Clone)]
struct Inertia {
    c: f64,
    dt: f64,
    target: [[f64; 3]; 2],
}

fn inertial(rig: &Rig, frames: &[PoseJet], inertia: &Inertia, n: usize) -> Jet {
    let mut pi = Jet::constant(0.0, n);
    for k in 0..2 {
        let (x, y) = rig.chain.point(frames, &rig.com(k), n);
        let th = frames[2 * k + 1].angle.clone();
        let t = inertia.target[k];
        let dx = x.offset(-t[0]);
        let dy = y.offset(-t[1]);
        let dth = th.offset(-t[2]);
        let w = inertia.c / (inertia.dt * inertia.dt);
        pi = pi
            .add(&dx.mul(&dx).add(&dy.mul(&dy)).scale(w * rig.params.mass[k]))
            .add(&dth.mul(&dth).scale(w * rig.params.inertia[k]));
    }
    pi
}

impl Problem for Static<'_> {
    fn chain(&self) -> &Chain {
        &self.rig.chain
    }
    fn terms(&self, frames: &[PoseJet], _xi: &[Jet], n: usize) -> Terms {
        let rods = [
            Jet::constant(self.rods[0], n),
            Jet::constant(self.rods[1], n),
        ];
        let mut potential = Jet::constant(0.0, n);
        // Gravity is in the chain's loads at full value; scale it for continuation.
        if self.gravity_scale != 1.0 {
            potential = self
                .rig
                .chain
                .load_potential(frames, self.gravity_scale - 1.0, n);
        }
        if let Some(inr) = &self.inertia {
            potential = potential.add(&inertial(self.rig, frames, inr, n));
        }
        Terms {
            potential,
            constraints: self.rig.links(frames, &rods, n),
            equations: Vec::new(),
        }
    }
    fn constraint_scale(&self, i: usize) -> f64 {
        self.rig.params.link[i].powi(2)
    }
}

/// Rod extensions unknown, end point demanded.
struct Inverse<'a> {
    rig: &'a Rig,
    target: [f64; 2],
    inertia: Option<Inertia>,
}

impl Problem for Inverse<'_> {
    fn chain(&self) -> &Chain {
        &self.rig.chain
    }
    fn parameters(&self) -> usize {
        2
    }
    fn terms(&self, frames: &[PoseJet], xi: &[Jet], n: usize) -> Terms {
        let rods = [xi[0].clone(), xi[1].clone()];
        let (ex, ey) = self.rig.end(frames, n);
        let potential = match &self.inertia {
            Some(inr) => inertial(self.rig, frames, inr, n),
            None => Jet::constant(0.0, n),
        };
        Terms {
            potential,
            constraints: self.rig.links(frames, &rods, n),
            equations: vec![ex.offset(-self.target[0]), ey.offset(-self.target[1])],
        }
    }
    fn constraint_scale(&self, i: usize) -> f64 {
        self.rig.params.link[i].powi(2)
    }
    fn equation_scale(&self, _i: usize) -> f64 {
        self.rig.params.flexure_length
    }
}

const TOL: f64 = 1e-10;

impl Rig {
    /// Static equilibrium at rod extensions `rods` (m) (Fig. 11), warm-started from
    /// `warm` (a previous state's unknowns) or reached by continuation in gravity and rod
    /// extensions from the straight, unloaded rig.
    pub fn statics(&self, rods: [f64; 2], warm: Option<&[f64]>) -> Option<RigState> {
        let n = 8;
        if let Some(w) = warm.filter(|w| w.len() == n) {
            let pb = Static {
                rig: self,
                rods,
                gravity_scale: 1.0,
                inertia: None,
            };
            if let Some(sol) = system::solve(&pb, w, TOL, 30) {
                return Some(self.state(&sol, rods, [sol.y[6], sol.y[7]]));
            }
        }
        let nom = self.nominal_rods();
        let mut y = vec![0.0; n];
        let (mut lambda, mut dl) = (0.0f64, 0.25f64);
        while lambda < 1.0 {
            let lt = (lambda + dl).min(1.0);
            let r = [
                nom[0] + lt * (rods[0] - nom[0]),
                nom[1] + lt * (rods[1] - nom[1]),
            ];
            let pb = Static {
                rig: self,
                rods: r,
                gravity_scale: lt,
                inertia: None,
            };
            match system::solve(&pb, &y, TOL, 30) {
                Some(sol) => {
                    y = sol.y;
                    lambda = lt;
                    dl = (dl * 2.0).min(0.5);
                }
                None => {
                    dl *= 0.5;
                    if dl < 1e-4 {
                        return None;
                    }
                }
            }
        }
        let pb = Static {
            rig: self,
            rods,
            gravity_scale: 1.0,
            inertia: None,
        };
        let sol = system::solve(&pb, &y, TOL, 30)?;
        Some(self.state(&sol, rods, [sol.y[6], sol.y[7]]))
    }

    /// Rod extensions that put the end point at `target` at rest (quasi-static flexure-model
    /// feedforward), warm-started from a previous inverse state's unknowns.
    pub fn inverse(&self, target: [f64; 2], warm: &[f64]) -> Option<RigState> {
        let pb = Inverse {
            rig: self,
            target,
            inertia: None,
        };
        let sol = system::solve(&pb, warm, TOL, 40)?;
        let rods = [sol.y[6], sol.y[7]];
        Some(self.state(&sol, rods, [sol.y[8], sol.y[9]]))
    }

    /// Unknowns of an inverse problem from a static state (rods appended before μ).
    pub fn inverse_guess(&self, s: &RigState) -> Vec<f64> {
        let u = &s.unknowns;
        vec![
            u[0], u[1], u[2], u[3], u[4], u[5], s.rods[0], s.rods[1], u[6], u[7],
        ]
    }

    /// Centre lines of both flexures (world coordinates) of a state, for drawing.
    pub fn flexure_shapes(&self, s: &RigState) -> [Vec<[f64; 2]>; 2] {
        let bases = [
            Pose::default(),
            Pose::new(s.frames[1][0], s.frames[1][1], s.frames[1][2]),
        ];
        let l = self.params.flexure_length;
        [0, 1].map(|e| {
            let u = &s.unknowns;
            crate::elastica::shoot(u[3 * e], u[3 * e + 1], u[3 * e + 2], true)
                .map(|shot| {
                    shot.shape
                        .iter()
                        .map(|q| bases[e].transform([q[0] * l, q[1] * l]))
                        .collect()
                })
                .unwrap_or_default()
        })
    }

    /// World positions of the rod ends R₁, R₂ and link attachment points P₁, P₂ of a state.
    pub fn linkage_points(&self, s: &RigState) -> [[f64; 2]; 4] {
        let frames: Vec<PoseJet> = s
            .frames
            .iter()
            .map(|p| PoseJet::constant(p[0], p[1], p[2], 0))
            .collect();
        let pt = |r: PointRef| {
            let (x, y) = self.chain.point(&frames, &r, 0);
            [x.v, y.v]
        };
        [
            pt(self.rod_end(0, s.rods[0])),
            pt(self.rod_end(1, s.rods[1])),
            pt(self.attachment(0)),
            pt(self.attachment(1)),
        ]
    }

    /// Centre-of-mass positions and body angles of a state: [[x_c, y_c, θ]; 2].
    pub fn bodies(&self, s: &RigState) -> [[f64; 3]; 2] {
        [0, 1].map(|k| {
            let f = s.frames[2 * k + 1];
            let pose = Pose::new(f[0], f[1], f[2]);
            let c = pose.transform(self.com(k).at);
            [c[0], c[1], f[2]]
        })
    }

    /// Kinetic energy from body velocities [[ẋ_c, ẏ_c, θ̇]; 2].
    pub fn kinetic(&self, v: &[[f64; 3]; 2]) -> f64 {
        (0..2)
            .map(|k| {
                0.5 * self.params.mass[k] * (v[k][0].powi(2) + v[k][1].powi(2))
                    + 0.5 * self.params.inertia[k] * v[k][2].powi(2)
            })
            .sum()
    }

    /// Gravitational potential energy of a state.
    pub fn gravity_energy(&self, s: &RigState) -> f64 {
        let b = self.bodies(s);
        (0..2)
            .map(|k| self.params.mass[k] * self.params.gravity * b[k][1])
            .sum()
    }
}

/// A simulated trajectory sample.
#[derive(Debug, Clone, Serialize)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// State.
    pub state: RigState,
    /// Body velocities [[ẋ_c, ẏ_c, θ̇]; 2].
    pub velocity: [[f64; 3]; 2],
}

/// Time integrator for the rig: body positions, velocities and accelerations, from which each
/// step's incremental inertial potential is formed.
#[derive(Debug, Clone)]
pub struct Simulator {
    rig: Rig,
    scheme: Scheme,
    dt: f64,
    /// History of body positions (newest last), for BDF2.
    hist: Vec<[[f64; 3]; 2]>,
    /// Velocities and accelerations (trapezoidal).
    vel: [[f64; 3]; 2],
    acc: [[f64; 3]; 2],
    last: RigState,
    /// Inertial target of the step that produced `last` (the bodies themselves for a state
    /// at rest): with it and `last.rods`, `last` solves the step problem exactly, which
    /// starts each step's homotopy.
    last_target: [[f64; 3]; 2],
    t: f64,
}

impl Simulator {
    /// Start at rest at the state `start` (a static equilibrium) at time t0.
    pub fn new(rig: &Rig, start: RigState, t0: f64, dt: f64, scheme: Scheme) -> Self {
        let b = rig.bodies(&start);
        Self {
            rig: rig.clone(),
            scheme,
            dt,
            hist: vec![b, b, b],
            vel: [[0.0; 3]; 2],
            acc: [[0.0; 3]; 2],
            last: start,
            last_target: b,
            t: t0,
        }
    }

    /// Start in motion: `states` are the rig at t0 − 3Δt, t0 − 2Δt, t0 − Δt and t0 (a
    /// quasi-static approach to the start), which give the history for BDF2 and the velocity
    /// and acceleration for the trapezoidal rule, so a run that begins mid-motion starts
    /// without an impulse.
    pub fn with_history(
        rig: &Rig,
        states: [RigState; 4],
        t0: f64,
        dt: f64,
        scheme: Scheme,
    ) -> Self {
        let b: Vec<[[f64; 3]; 2]> = states.iter().map(|s| rig.bodies(s)).collect();
        let vel = [0, 1].map(|k| {
            [0, 1, 2].map(|i| (1.5 * b[3][k][i] - 2.0 * b[2][k][i] + 0.5 * b[1][k][i]) / dt)
        });
        let acc = [0, 1].map(|k| {
            [0, 1, 2].map(|i| {
                (2.0 * b[3][k][i] - 5.0 * b[2][k][i] + 4.0 * b[1][k][i] - b[0][k][i]) / (dt * dt)
            })
        });
        let [_, _, _, last] = states;
        let last_target = b[3];
        Self {
            last_target,
            rig: rig.clone(),
            scheme,
            dt,
            hist: b,
            vel,
            acc,
            last,
            t: t0,
        }
    }

    /// The current sample.
    pub fn sample(&self) -> Sample {
        Sample {
            t: self.t,
            state: self.last.clone(),
            velocity: self.vel,
        }
    }

    /// The incremental inertial potential of the next step.
    fn inertia(&self) -> Inertia {
        let dt = self.dt;
        match self.scheme {
            Scheme::Trapezoidal => {
                // x̃ = x + Δt v + Δt²/4 a;  m a' = (4m/Δt²)(x' − x̃)  ⇒  Π with c = 2.
                let b = self.hist[self.hist.len() - 1];
                let target = [0, 1].map(|k| {
                    [0, 1, 2]
                        .map(|i| b[k][i] + dt * self.vel[k][i] + 0.25 * dt * dt * self.acc[k][i])
                });
                Inertia { c: 2.0, dt, target }
            }
            Scheme::Bdf2 => {
                // ẍ = (2x − 5x₋₁ + 4x₋₂ − x₋₃)/Δt² (eq. 4.5) ⇒ Π = (m/Δt²)(x − H/2)², H = 5x₋₁ − 4x₋₂ + x₋₃.
                let h = &self.hist;
                let k3 = h.len();
                let target = [0, 1].map(|k| {
                    [0, 1, 2].map(|i| {
                        0.5 * (5.0 * h[k3 - 1][k][i] - 4.0 * h[k3 - 2][k][i] + h[k3 - 3][k][i])
                    })
                });
                Inertia { c: 1.0, dt, target }
            }
        }
    }

    /// Accept the solved state of the step just taken.
    fn advance(&mut self, state: RigState, inertia: &Inertia) -> Sample {
        let dt = self.dt;
        let b = self.rig.bodies(&state);
        match self.scheme {
            Scheme::Trapezoidal => {
                let a_new = [0, 1]
                    .map(|k| [0, 1, 2].map(|i| 4.0 / (dt * dt) * (b[k][i] - inertia.target[k][i])));
                self.vel = [0, 1].map(|k| {
                    [0, 1, 2].map(|i| self.vel[k][i] + 0.5 * dt * (self.acc[k][i] + a_new[k][i]))
                });
                self.acc = a_new;
            }
            Scheme::Bdf2 => {
                let h = &self.hist;
                let k3 = h.len();
                self.vel = [0, 1].map(|k| {
                    [0, 1, 2].map(|i| {
                        (1.5 * b[k][i] - 2.0 * h[k3 - 1][k][i] + 0.5 * h[k3 - 2][k][i]) / dt
                    })
                });
            }
        }
        self.hist.push(b);
        if self.hist.len() > 4 {
            self.hist.remove(0);
        }
        self.t += dt;
        self.last = state;
        self.last_target = inertia.target;
        self.sample()
    }

    /// Advance one step driven by rod extensions `rods`; `None` when the step's solve fails.
    pub fn step(&mut self, rods: [f64; 2]) -> Option<Sample> {
        let inertia = self.inertia();
        let from = self.last.rods;
        let (rig, t0) = (&self.rig, self.last_target);
        let sol = ramp(&self.last.unknowns, |s| {
            let r = [
                from[0] + s * (rods[0] - from[0]),
                from[1] + s * (rods[1] - from[1]),
            ];
            Box::new(Static {
                rig,
                rods: r,
                gravity_scale: 1.0,
                inertia: Some(blend(&inertia, &t0, s)),
            })
        })?;
        let state = self.rig.state(&sol, rods, [sol.y[6], sol.y[7]]);
        Some(self.advance(state, &inertia))
    }

    /// Advance one step with the end point held at `target`, solving for the rod extensions
    /// (dynamic flexure-model feedforward). The state's unknowns must be an inverse
    /// problem's (see [`Rig::inverse_guess`]).
    pub fn step_inverse(&mut self, target: [f64; 2]) -> Option<Sample> {
        let inertia = self.inertia();
        let from = self.last.end;
        let (rig, t0) = (&self.rig, self.last_target);
        let sol = ramp(&self.last.unknowns, |s| {
            let t = [
                from[0] + s * (target[0] - from[0]),
                from[1] + s * (target[1] - from[1]),
            ];
            Box::new(Inverse {
                rig,
                target: t,
                inertia: Some(blend(&inertia, &t0, s)),
            })
        })?;
        let state = self
            .rig
            .state(&sol, [sol.y[6], sol.y[7]], [sol.y[8], sol.y[9]]);
        Some(self.advance(state, &inertia))
    }
}

/// The inertial potential with its target moved a fraction s from `from` to the step's.
fn blend(step: &Inertia, from: &[[f64; 3]; 2], s: f64) -> Inertia {
    let target =
        [0, 1].map(|k| [0, 1, 2].map(|i| from[k][i] + s * (step.target[k][i] - from[k][i])));
    Inertia {
        c: step.c,
        dt: step.dt,
        target,
    }
}

/// Solve the problem `at(1)` from y0, where `at(0)` is solved by y0: directly, or if that
/// fails by continuation in s ∈ [0, 1] with adaptive increments (a displacement-controlled
/// step from rest can need large, strongly nonlinear impulsive forces).
fn ramp<'p>(y0: &[f64], at: impl Fn(f64) -> Box<dyn Problem + 'p>) -> Option<Solution> {
    if let Some(sol) = system::solve(at(1.0).as_ref(), y0, TOL, 30) {
        return Some(sol);
    }
    let (mut s, mut ds) = (0.0f64, 0.25f64);
    let mut y = y0.to_vec();
    while s < 1.0 {
        let st = (s + ds).min(1.0);
        match system::solve(at(st).as_ref(), &y, TOL, 30) {
            Some(sol) => {
                s = st;
                if s >= 1.0 {
                    return Some(sol);
                }
                y = sol.y;
                ds = (ds * 2.0).min(0.5);
            }
            None => {
                ds *= 0.5;
                if ds < 1.0 / 64.0 {
                    return None;
                }
            }
        }
    }
    None
}

/// Demanded end-point trajectories of paper 002, Section 5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Trajectory {
    /// (a) a circle of `radius` (m) around `centre` in `period` (s), starting at the bottom:
    /// x = c + r cos(2πt/T − π/2), y = c + r sin(2πt/T − π/2).
    Circle {
        /// Centre (m).
        centre: [f64; 2],
        /// Radius (m).
        radius: f64,
        /// Period (s).
        period: f64,
    },
    /// (b) a vertical line x = `x`, y = `amplitude`·sin(2πt/T − π/2) over `period` (s).
    Line {
        /// x (m).
        x: f64,
        /// Amplitude (m).
        amplitude: f64,
        /// Period (s).
        period: f64,
    },
}

impl Trajectory {
    /// The paper's circle (a): radius 25 mm in 5 s about `centre`.
    pub fn circle(centre: [f64; 2]) -> Self {
        Trajectory::Circle {
            centre,
            radius: 0.025,
            period: 5.0,
        }
    }

    /// The paper's line (b): x = 1000 mm, y = 200 sin(2πt/13 − π/2) mm over 13 s.
    pub fn line() -> Self {
        Trajectory::Line {
            x: 1.0,
            amplitude: 0.2,
            period: 13.0,
        }
    }

    /// Duration (s).
    pub fn period(&self) -> f64 {
        match *self {
            Trajectory::Circle { period, .. } | Trajectory::Line { period, .. } => period,
        }
    }

    /// Demanded point at time t.
    pub fn at(&self, t: f64) -> [f64; 2] {
        match *self {
            Trajectory::Circle {
                centre,
                radius,
                period,
            } => {
                let a = 2.0 * std::f64::consts::PI * t / period - std::f64::consts::FRAC_PI_2;
                [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()]
            }
            Trajectory::Line {
                x,
                amplitude,
                period,
            } => {
                let a = 2.0 * std::f64::consts::PI * t / period - std::f64::consts::FRAC_PI_2;
                [x, amplitude * a.sin()]
            }
        }
    }
}

/// The idealised-hinge model of the rig (see the module docs).
pub struct HingeModel<'a> {
    rig: &'a Rig,
}

impl<'a> HingeModel<'a> {
    /// The hinge model with the rig's geometry.
    pub fn new(rig: &'a Rig) -> Self {
        Self { rig }
    }

    /// Joint angles (θ₁, θ₂) putting the end at `target`, on the branch nearest `near`.
    pub fn angles(&self, target: [f64; 2], near: [f64; 2]) -> Option<[f64; 2]> {
        let p = &self.rig.params;
        let h = 0.5 * p.flexure_length;
        let a = p.flexure_length + self.rig.body[0];
        let b = h + self.rig.body[1];
        let d = [target[0] - h, target[1]];
        let r2 = d[0] * d[0] + d[1] * d[1];
        let c2 = (r2 - a * a - b * b) / (2.0 * a * b);
        if !(-1.0..=1.0).contains(&c2) {
            return None;
        }
        let mut best: Option<[f64; 2]> = None;
        for s in [1.0, -1.0] {
            let t2 = s * c2.acos();
            let t1 = d[1].atan2(d[0]) - (b * t2.sin()).atan2(a + b * t2.cos());
            let cand = [t1, t2];
            let dist = |c: [f64; 2]| (c[0] - near[0]).powi(2) + (c[1] - near[1]).powi(2);
            if best.is_none_or(|bst| dist(cand) < dist(bst)) {
                best = Some(cand);
            }
        }
        best
    }

    /// Rod extension of actuator k for relative joint angle θ (linkage closure, eq. 3.8 with
    /// the pin at mid-span).
    pub fn rod(&self, k: usize, theta: f64) -> Option<f64> {
        let p = &self.rig.params;
        let h = 0.5 * p.flexure_length;
        // Tip of the hinge "flexure" and the attachment point in the joint's base frame.
        let tip = Pose::new(h + h * theta.cos(), h * theta.sin(), theta);
        let pt = tip.transform([p.clamp[k] - p.l2[k], -p.lv[k]]);
        let dy = pt[1] + p.lv[k];
        let s = p.link[k].powi(2) - dy * dy;
        if s < 0.0 {
            return None;
        }
        Some(pt[0] - s.sqrt() - p.rod_offset[k])
    }

    /// Feedforward rod extensions for a demanded end point.
    pub fn rods(&self, target: [f64; 2], near: [f64; 2]) -> Option<([f64; 2], [f64; 2])> {
        let th = self.angles(target, near)?;
        Some(([self.rod(0, th[0])?, self.rod(1, th[1])?], th))
    }
}

/// Which model computes the feedforward rod extensions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Feedforward {
    /// The flexure model at rest at every instant (quasi-static).
    Flexure,
    /// The flexure model with the bodies' inertia (the same time scheme as the simulation).
    FlexureDynamic,
    /// The idealised-hinge model (kinematics only).
    Hinge,
}

/// How the driven flexure system is simulated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Simulation {
    /// With the bodies' inertia.
    Dynamic,
    /// At rest at every instant.
    Static,
}

/// Options of a tracking run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TrackOptions {
    /// Demanded end-point trajectory.
    pub trajectory: Trajectory,
    /// Time step (s); default 0.01.
    #[serde(default = "default_dt")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub dt: f64,
    /// Time scheme of the simulation; default BDF2 (the paper's).
    #[serde(default = "default_scheme")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub scheme: Scheme,
    /// Feedforward model.
    pub feedforward: Feedforward,
    /// Simulation of the driven system; default dynamic.
    #[serde(default = "default_simulation")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub simulation: Simulation,
}

fn default_dt() -> f64 {
    0.01
}
fn default_scheme() -> Scheme {
    Scheme::Bdf2
}
fn default_simulation() -> Simulation {
    Simulation::Dynamic
}

/// Time series of a tracking run (SI units).
#[derive(Debug, Clone, Default, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Tracking {
    /// Times.
    pub t: Vec<f64>,
    /// Demanded end point.
    pub demand: Vec<[f64; 2]>,
    /// Feedforward rod extensions.
    pub rods: Vec<[f64; 2]>,
    /// Simulated end point.
    pub end: Vec<[f64; 2]>,
    /// Tracking error (Δx, Δy) = simulated − demanded.
    pub error: Vec<[f64; 2]>,
    /// Actuator forces in the simulation.
    pub forces: Vec<[f64; 2]>,
    /// Largest |Δx|, |Δy|.
    pub max_error: [f64; 2],
    /// RMS of Δx, Δy.
    pub rms_error: [f64; 2],
    /// Why the run stopped early, if it did.
    pub message: Option<String>,
}

/// A tracking run advanced in chunks (so a caller can report progress): feedforward rod
/// extensions from a model, and the flexure system driven by them.
#[derive(Debug, Clone)]
pub struct Tracker {
    rig: Rig,
    opts: TrackOptions,
    steps: usize,
    k: usize,
    ff: RigState,
    ff_sim: Option<Simulator>,
    near: [f64; 2],
    sim: Option<Simulator>,
    last: Option<RigState>,
    out: Tracking,
    done: bool,
}

impl Tracker {
    /// Set up a run: the rig at rest, then the feedforward's initial state at the demand at
    /// t = 0 (reached from the rig at nominal rods by moving the target in small steps).
    pub fn new(params: RigParams, opts: TrackOptions) -> Result<Self, FlexlabError> {
        let rig = Rig::new(params)?;
        if !(opts.dt.is_finite() && opts.dt >= 1e-4 && opts.dt <= 1.0) {
            return Err(FlexlabError::invalid(
                "options.dt",
                format!("must be from 1e-4 to 1 s, got {}", opts.dt),
            ));
        }
        let period = opts.trajectory.period();
        if !(period.is_finite() && period > 0.0 && period / opts.dt <= 100_000.0) {
            return Err(FlexlabError::invalid(
                "options.trajectory.period",
                format!("must be positive and at most 100000 time steps, got {period}"),
            ));
        }
        let steps = (period / opts.dt).round() as usize;
        let start = rig.statics(rig.nominal_rods(), None).ok_or_else(|| {
            FlexlabError::invalid(
                "params",
                "no static equilibrium at the nominal rod extensions",
            )
        })?;
        let goal = opts.trajectory.at(0.0);
        let mut guess = rig.inverse_guess(&start);
        let mut ff = None;
        let n = 20;
        for i in 1..=n {
            let w = i as f64 / n as f64;
            let target = [
                start.end[0] + w * (goal[0] - start.end[0]),
                start.end[1] + w * (goal[1] - start.end[1]),
            ];
            match rig.inverse(target, &guess) {
                Some(s) => {
                    guess = s.unknowns.clone();
                    ff = Some(s);
                }
                None => {
                    return Err(FlexlabError::invalid(
                        "options.trajectory",
                        format!("the demanded start point ({:.4}, {:.4}) m cannot be reached from the rig's rest position", goal[0], goal[1]),
                    ))
                }
            }
        }
        let ff = ff.expect("n > 0");
        let near = [ff.flexure_tips[0][2], ff.flexure_tips[1][2]];
        Ok(Self {
            rig,
            opts,
            steps,
            k: 0,
            ff,
            ff_sim: None,
            near,
            sim: None,
            last: None,
            out: Tracking::default(),
            done: false,
        })
    }

    /// Total number of steps.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Finished (all steps, or stopped early).
    pub fn done(&self) -> bool {
        self.done
    }

    /// The results so far.
    pub fn result(&self) -> &Tracking {
        &self.out
    }

    fn feedforward(&mut self, t: f64) -> Option<[f64; 2]> {
        let target = self.opts.trajectory.at(t);
        match self.opts.feedforward {
            Feedforward::Flexure => {
                if t > 0.0 {
                    self.ff = self.rig.inverse(target, &self.ff.unknowns)?;
                }
                Some(self.ff.rods)
            }
            Feedforward::FlexureDynamic => {
                if self.ff_sim.is_none() {
                    // Dynamic inversion with BDF2, whose numerical damping (as in the paper)
                    // keeps the inverse's oscillatory internal dynamics bounded; the
                    // trapezoidal rule lets them grow.
                    let hist = self.approach(|tr, t| {
                        tr.rig.inverse(tr.opts.trajectory.at(t), &tr.ff.unknowns)
                    })?;
                    self.ff_sim = Some(Simulator::with_history(
                        &self.rig,
                        hist,
                        0.0,
                        self.opts.dt,
                        Scheme::Bdf2,
                    ));
                    return Some(self.ff.rods);
                }
                let s = self.ff_sim.as_mut()?.step_inverse(target)?;
                Some(s.state.rods)
            }
            Feedforward::Hinge => {
                let (rods, th) = HingeModel::new(&self.rig).rods(target, self.near)?;
                self.near = th;
                Some(rods)
            }
        }
    }

    /// Advance up to `chunk` steps; returns the fraction done.
    pub fn advance(&mut self, chunk: usize) -> f64 {
        for _ in 0..chunk {
            if self.done {
                break;
            }
            let t = self.k as f64 * self.opts.dt;
            let Some(rods) = self.feedforward(t) else {
                self.stop(format!(
                    "the feedforward model found no rod extensions at t = {t:.3} s"
                ));
                break;
            };
            let state = match (self.k, self.opts.simulation) {
                (0, _) => {
                    let guess = self.ff_unknowns_static();
                    let s = self
                        .rig
                        .statics(rods, Some(&guess))
                        .or_else(|| self.rig.statics(rods, None));
                    if let (Some(s0), Simulation::Dynamic) = (&s, self.opts.simulation) {
                        // Start on the quasi-static motion the feedforward drives, with its
                        // velocity: no impulse at t = 0.
                        let warm = s0.unknowns.clone();
                        let hist = self.approach(|tr, t| {
                            let r = tr.feedforward_static(t)?;
                            tr.rig.statics(r, Some(&warm))
                        });
                        self.sim = Some(match hist {
                            Some(h) => Simulator::with_history(
                                &self.rig,
                                h,
                                0.0,
                                self.opts.dt,
                                self.opts.scheme,
                            ),
                            None => Simulator::new(
                                &self.rig,
                                s0.clone(),
                                0.0,
                                self.opts.dt,
                                self.opts.scheme,
                            ),
                        });
                    }
                    s
                }
                (_, Simulation::Dynamic) => self
                    .sim
                    .as_mut()
                    .and_then(|sim| sim.step(rods))
                    .map(|s| s.state),
                (_, Simulation::Static) => self
                    .rig
                    .statics(rods, self.last.as_ref().map(|s| s.unknowns.as_slice())),
            };
            let Some(state) = state else {
                self.stop(format!(
                    "the simulation found no equilibrium at t = {t:.3} s"
                ));
                break;
            };
            let d = self.opts.trajectory.at(t);
            self.out.t.push(t);
            self.out.demand.push(d);
            self.out.rods.push(rods);
            self.out.end.push(state.end);
            self.out
                .error
                .push([state.end[0] - d[0], state.end[1] - d[1]]);
            self.out.forces.push(state.forces);
            self.last = Some(state);
            self.k += 1;
            if self.k > self.steps {
                self.finish();
            }
        }
        (self.k as f64 / (self.steps + 1) as f64).min(1.0)
    }

    /// States at t = −3Δt, −2Δt, −Δt, 0 from `at(t)`.
    fn approach(&self, at: impl Fn(&Self, f64) -> Option<RigState>) -> Option<[RigState; 4]> {
        let dt = self.opts.dt;
        Some([
            at(self, -3.0 * dt)?,
            at(self, -2.0 * dt)?,
            at(self, -dt)?,
            at(self, 0.0)?,
        ])
    }

    /// Quasi-static feedforward rods at time t (without advancing any state).
    fn feedforward_static(&self, t: f64) -> Option<[f64; 2]> {
        let target = self.opts.trajectory.at(t);
        match self.opts.feedforward {
            Feedforward::Hinge => HingeModel::new(&self.rig)
                .rods(target, self.near)
                .map(|r| r.0),
            _ => self.rig.inverse(target, &self.ff.unknowns).map(|s| s.rods),
        }
    }

    /// Static unknowns (p, μ) of the feedforward state, for the first simulated state.
    fn ff_unknowns_static(&self) -> Vec<f64> {
        let u = &self.ff.unknowns;
        if u.len() == 10 {
            vec![u[0], u[1], u[2], u[3], u[4], u[5], u[8], u[9]]
        } else {
            u.clone()
        }
    }

    fn stop(&mut self, msg: String) {
        self.out.message = Some(msg);
        self.finish();
    }

    fn finish(&mut self) {
        self.done = true;
        let n = self.out.error.len().max(1) as f64;
        for i in 0..2 {
            self.out.max_error[i] = self
                .out
                .error
                .iter()
                .map(|e| e[i].abs())
                .fold(0.0, f64::max);
            self.out.rms_error[i] =
                (self.out.error.iter().map(|e| e[i] * e[i]).sum::<f64>() / n).sqrt();
        }
    }

    /// Run to the end.
    pub fn run(mut self) -> Tracking {
        while !self.done {
            self.advance(1000);
        }
        self.out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At rest, the first step's inertial potential has zero gradient: the static state is
    /// an equilibrium of the step problem with the same rods.
    #[test]
    fn rest_is_an_equilibrium_of_a_step() {
        let rig = Rig::new(RigParams::default()).unwrap();
        let s = rig.statics(rig.nominal_rods(), None).unwrap();
        for scheme in [Scheme::Trapezoidal, Scheme::Bdf2] {
            let sim = Simulator::new(&rig, s.clone(), 0.0, 0.01, scheme);
            let inr = sim.inertia();
            let pb = Static {
                rig: &rig,
                rods: s.rods,
                gravity_scale: 1.0,
                inertia: Some(inr.clone()),
            };
            let (f, _) = system::residual_and_jacobian(&pb, &s.unknowns).unwrap();
            assert!(f.amax() < 1e-8, "{scheme:?}: {f}");
        }
    }

    /// The Newton Jacobian of the static, inverse and dynamic problems against central
    /// differences of the residual.
    #[test]
    fn jacobians_match_finite_differences() {
        let rig = Rig::new(RigParams::default()).unwrap();
        let nom = rig.nominal_rods();
        let s = rig.statics([nom[0] + 0.01, nom[1] - 0.01], None).unwrap();
        let inr = Inertia {
            c: 2.0,
            dt: 0.01,
            target: rig.bodies(&s),
        };
        let st = Static {
            rig: &rig,
            rods: s.rods,
            gravity_scale: 0.7,
            inertia: Some(inr.clone()),
        };
        let inv = Inverse {
            rig: &rig,
            target: [s.end[0], s.end[1] + 0.01],
            inertia: None,
        };
        let yi = rig.inverse_guess(&s);
        for (pb, y) in [
            (&st as &dyn Problem, s.unknowns.clone()),
            (&inv as &dyn Problem, yi),
        ] {
            let (_, j) = system::residual_and_jacobian(pb, &y).unwrap();
            for c in 0..y.len() {
                let h = 1e-6 * (1.0 + y[c].abs());
                let mut yp = y.clone();
                let mut ym = y.clone();
                yp[c] += h;
                ym[c] -= h;
                let (fp, _) = system::residual_and_jacobian(pb, &yp).unwrap();
                let (fm, _) = system::residual_and_jacobian(pb, &ym).unwrap();
                for r in 0..y.len() {
                    let fd = (fp[r] - fm[r]) / (2.0 * h);
                    assert!(
                        (j[(r, c)] - fd).abs() < 1e-5 * (1.0 + fd.abs()),
                        "J[{r},{c}] = {} vs {fd}",
                        j[(r, c)]
                    );
                }
            }
        }
    }
}
