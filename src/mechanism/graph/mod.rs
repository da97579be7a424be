//! Mechanisms as graphs: rigid bodies joined by flexures (closed loops allowed), loaded by dead
//! loads and driven by prescribed displacements — the parallelogram, the fixed-guided beam,
//! the cross-axis pivot, the clamped–clamped beam.
//!
//! Each flexure joins a base body (or the ground) to a tip body (or the ground), or ends free.
//! Its tip is welded to the tip body where the straight rest flexure ends, so the rest
//! configuration is consistent by construction. The solve ([`solve`]) is the *wrench
//! formulation*: every flexure is a cantilever from its base under an unknown tip wrench,
//! solved by the chosen model (exact elastica or any discretised model), and the unknowns are
//! the body poses, the tip wrenches of the welded flexures and the drive reactions; the
//! equations are the welds (each tip meets its body), the equilibrium of every body and the
//! drives. Newton's Jacobian uses each flexure's tip compliance ∂tip/∂wrench (paper 001
//! eq. 24), so it is the same for every model.

mod path;
mod solve;

pub use path::{path, GraphPath, PathPoint};
pub use solve::{
    solve, solve_warm, step, FlexureOut, GraphSolution, FROM_REST, STEPPED_OFF, WORK_BUDGET,
};

use crate::error::{finite, FlexlabError};
use crate::flexure::Flexure;
use crate::math::pose::Pose;

/// The ground's body index.
pub const GROUND: i64 = -1;

/// A flexure of a mechanism: its base on a body (or the ground) at `base` in that body's frame,
/// tangent along `base.angle`; its tip welded to `tip_body`, or free.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraphFlexure {
    /// Length and bending stiffness.
    pub flexure: Flexure,
    /// The base body (−1 the ground).
    pub base_body: i64,
    /// The base pose in the base body's frame (the world for the ground).
    pub base: Pose,
    /// The tip body (−1 the ground), or `None` for a free end.
    pub tip_body: Option<i64>,
    /// The tip's weld pose in the tip body's frame (from the rest configuration).
    pub weld: Pose,
}

/// A dead load: on a body at a point of its frame, or at a free flexure tip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GraphLoad {
    /// Force (world axes) and moment on body `body` at `at` (body frame).
    Body {
        /// Body index.
        body: usize,
        /// Application point, body frame.
        at: [f64; 2],
        /// Force, world axes.
        force: [f64; 2],
        /// Moment (counter-clockwise).
        moment: f64,
    },
    /// Force (world axes) and moment at the free tip of flexure `flexure`.
    Tip {
        /// Flexure index.
        flexure: usize,
        /// Force, world axes.
        force: [f64; 2],
        /// Moment (counter-clockwise).
        moment: f64,
    },
}

/// A displacement drive: prescribed world x and/or y of the body point `at`, and/or the body's
/// angle (absolute values).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// Body index.
    pub body: usize,
    /// The driven point, body frame.
    pub at: [f64; 2],
    /// Prescribed world x.
    pub x: Option<f64>,
    /// Prescribed world y.
    pub y: Option<f64>,
    /// Prescribed body angle (rad).
    pub angle: Option<f64>,
}

impl Drive {
    /// The prescribed components, in order x, y, angle (index 0, 1, 2 and value).
    pub fn components(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        [self.x, self.y, self.angle]
            .into_iter()
            .enumerate()
            .filter_map(|(i, v)| v.map(|v| (i, v)))
    }
}

/// A validated mechanism.
#[derive(Debug, Clone, PartialEq)]
pub struct Mechanism {
    /// Rest poses of the bodies in the world.
    pub bodies: Vec<Pose>,
    /// The flexures.
    pub flexures: Vec<GraphFlexure>,
    /// Dead loads.
    pub loads: Vec<GraphLoad>,
    /// Drives.
    pub drives: Vec<Drive>,
}

/// The world pose of body `b` among `poses` (the ground at the origin).
pub(crate) fn body_pose(poses: &[Pose], b: i64) -> Pose {
    if b < 0 {
        Pose::default()
    } else {
        poses[b as usize]
    }
}

/// The pose `world` expressed in the frame `frame`.
pub(crate) fn relative(frame: &Pose, world: &Pose) -> Pose {
    let d = [world.x - frame.x, world.y - frame.y];
    let (s, c) = frame.angle.sin_cos();
    Pose::new(
        c * d[0] + s * d[1],
        -s * d[0] + c * d[1],
        world.angle - frame.angle,
    )
}

impl Mechanism {
    /// A mechanism from its parts. `flexures` give (flexure, base body, base pose, tip body);
    /// the welds come from the rest configuration. Errors name the field (`bodies[i]`,
    /// `flexures[i].tip.body`, `drives[i]`, …).
    pub fn new(
        bodies: Vec<Pose>,
        flexures: Vec<(Flexure, i64, Pose, Option<i64>)>,
        loads: Vec<GraphLoad>,
        drives: Vec<Drive>,
    ) -> Result<Self, FlexlabError> {
        let nb = bodies.len() as i64;
        for (i, b) in bodies.iter().enumerate() {
            finite(format_args!("bodies[{i}].pose.x"), b.x)?;
            finite(format_args!("bodies[{i}].pose.y"), b.y)?;
            finite(format_args!("bodies[{i}].pose.angle"), b.angle)?;
        }
        if flexures.is_empty() {
            return Err(FlexlabError::invalid(
                "flexures",
                "must contain at least one flexure",
            ));
        }
        let index = |field: String, b: i64| -> Result<(), FlexlabError> {
            if b < -1 || b >= nb {
                return Err(FlexlabError::invalid(
                    field,
                    format!(
                        "body index {b} is out of range (-1 for the ground, 0..{} for bodies)",
                        nb - 1
                    ),
                ));
            }
            Ok(())
        };
        let mut out = Vec::with_capacity(flexures.len());
        for (i, (f, base_body, base, tip_body)) in flexures.into_iter().enumerate() {
            index(format!("flexures[{i}].base.body"), base_body)?;
            if let Some(t) = tip_body {
                index(format!("flexures[{i}].tip.body"), t)?;
                if t == base_body {
                    return Err(FlexlabError::invalid(
                        format!("flexures[{i}].tip.body"),
                        "a flexure must join two different bodies (or a body and the ground)",
                    ));
                }
            }
            let rest_base = body_pose(&bodies, base_body).compose(&base);
            let rest_tip = rest_base.compose(&Pose::new(f.length(), 0.0, 0.0));
            let weld = tip_body.map_or(Pose::default(), |t| {
                relative(&body_pose(&bodies, t), &rest_tip)
            });
            out.push(GraphFlexure {
                flexure: f,
                base_body,
                base,
                tip_body,
                weld,
            });
        }
        // Every body held: reachable from the ground through welded flexures.
        let mut held = vec![false; bodies.len()];
        loop {
            let mut changed = false;
            for g in &out {
                if let Some(t) = g.tip_body {
                    let ends = [g.base_body, t];
                    let grounded = |e: i64| e < 0 || held.get(e as usize).copied().unwrap_or(false);
                    if grounded(ends[0]) != grounded(ends[1]) {
                        for e in ends {
                            if e >= 0 && !held[e as usize] {
                                held[e as usize] = true;
                                changed = true;
                            }
                        }
                    }
                }
            }
            if !changed {
                break;
            }
        }
        if let Some(i) = held.iter().position(|h| !h) {
            return Err(FlexlabError::invalid(
                format!("bodies[{i}]"),
                "is not connected to the ground through flexures (each body must be held by a flexure path from the ground)",
            ));
        }
        for (k, l) in loads.iter().enumerate() {
            match *l {
                GraphLoad::Body { body, .. } if body >= bodies.len() => {
                    return Err(FlexlabError::invalid(
                        format!("loads[{k}].body"),
                        format!(
                            "body index {body} is out of range (0..{} for bodies)",
                            nb - 1
                        ),
                    ))
                }
                GraphLoad::Tip { flexure, .. } => {
                    if flexure >= out.len() {
                        return Err(FlexlabError::invalid(
                            format!("loads[{k}].flexure"),
                            format!(
                                "flexure index {flexure} is out of range (0..{})",
                                out.len() - 1
                            ),
                        ));
                    }
                    if out[flexure].tip_body.is_some() {
                        return Err(FlexlabError::invalid(
                            format!("loads[{k}].flexure"),
                            "a load at a flexure's tip needs a free tip (this one is welded to a body: load the body)",
                        ));
                    }
                }
                _ => {}
            }
        }
        let mut per_body = vec![0usize; bodies.len()];
        for (k, d) in drives.iter().enumerate() {
            if d.body >= bodies.len() {
                return Err(FlexlabError::invalid(
                    format!("drives[{k}].body"),
                    format!("body index {} is out of range (0..{} for bodies; the ground cannot be driven)", d.body, nb - 1),
                ));
            }
            let n = d.components().count();
            if n == 0 {
                return Err(FlexlabError::invalid(
                    format!("drives[{k}]"),
                    "prescribes nothing: give x, y and/or angle",
                ));
            }
            per_body[d.body] += n;
            if per_body[d.body] > 3 {
                return Err(FlexlabError::invalid(
                    format!("drives[{k}]"),
                    format!("body {} would have more than 3 prescribed components (a planar body has 3 freedoms)", d.body),
                ));
            }
        }
        Ok(Self {
            bodies,
            flexures: out,
            loads,
            drives,
        })
    }

    /// The same mechanism with loads scaled by λ and drives moved λ of the way from rest.
    pub fn scaled(&self, lambda: f64) -> Mechanism {
        let mut m = self.clone();
        for l in &mut m.loads {
            match l {
                GraphLoad::Body { force, moment, .. } | GraphLoad::Tip { force, moment, .. } => {
                    *force = [force[0] * lambda, force[1] * lambda];
                    *moment *= lambda;
                }
            }
        }
        for d in &mut m.drives {
            let rest = self.bodies[d.body];
            let p = rest.transform(d.at);
            let mv = |v: Option<f64>, r: f64| v.map(|v| r + lambda * (v - r));
            d.x = mv(d.x, p[0]);
            d.y = mv(d.y, p[1]);
            d.angle = mv(d.angle, rest.angle);
        }
        m
    }
}
