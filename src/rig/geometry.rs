//! The rig itself: its chain of two flexures and two bodies under gravity, the linkage
//! points and constraints of the actuators (eqs 3.6–3.9, 4.8–4.9), its states, and what a
//! state gives for drawing and energy (flexure centre lines, linkage points, body poses).

use serde::{Deserialize, Serialize};

use super::RigParams;
use crate::error::FlexlabError;
use crate::flexure::Flexure;
use crate::math::jet::{Jet, PoseJet};
use crate::math::pose::Pose;
use crate::mechanism::chain::{Chain, ChainLoad, Link, PointRef};
use crate::mechanism::system::Solution;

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
    pub(super) chain: Chain,
    /// Body lengths from flexure tip to the next flexure's base / the end, l_p + l_r (m).
    pub(super) body: [f64; 2],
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
            weight: None,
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
    pub(super) fn attachment(&self, k: usize) -> PointRef {
        let p = &self.params;
        PointRef {
            segment: 2 * k as i64 + 1,
            at: [p.clamp[k] - p.l2[k] - self.body[k], -p.lv[k]],
        }
    }

    /// Rod end R_k for extension l0 (segment, point).
    pub(super) fn rod_end(&self, k: usize, l0: f64) -> PointRef {
        let p = &self.params;
        PointRef {
            segment: if k == 0 { -1 } else { 1 },
            at: [p.rod_offset[k] + l0, -p.lv[k]],
        }
    }

    /// Centre of mass of body k (segment, point).
    pub(super) fn com(&self, k: usize) -> PointRef {
        self.chain.loads[k].point
    }

    /// Link constraints |P − R|² − l₁² with rod ends at extensions `rods` (jets).
    pub(super) fn links(&self, frames: &[PoseJet], rods: &[Jet; 2], n: usize) -> Vec<Jet> {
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
    pub(super) fn end(&self, frames: &[PoseJet], n: usize) -> (Jet, Jet) {
        self.chain.point(
            frames,
            &PointRef {
                segment: 3,
                at: [0.0, 0.0],
            },
            n,
        )
    }

    pub(super) fn state(&self, sol: &Solution, rods: [f64; 2], forces_mu: [f64; 2]) -> RigState {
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

impl Rig {
    /// Centre lines of both flexures (world coordinates) of a state, for drawing.
    pub fn flexure_shapes(&self, s: &RigState) -> [Vec<[f64; 2]>; 2] {
        let bases = [
            Pose::default(),
            Pose::new(s.frames[1][0], s.frames[1][1], s.frames[1][2]),
        ];
        let l = self.params.flexure_length;
        [0, 1].map(|e| {
            let u = &s.unknowns;
            crate::models::elastica::shoot(u[3 * e], u[3 * e + 1], u[3 * e + 2], true)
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
