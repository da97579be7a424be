//! The JS API's mechanism format: rigid bodies joined by flexures (closed loops allowed), dead
//! loads on bodies or free flexure tips, displacement drives and compliance probes; validated
//! into a [`Mechanism`] and solved by [`crate::mechanism::graph::solve`] with any model.

use serde::{Deserialize, Serialize};

use super::{
    flexure_outputs, MaterialIn, ProbeResult, ProfileResult, SectionIn, Shape, State, StressResult,
};
use crate::analysis::modes::BodyInertia;
use crate::error::{finite, FlexlabError};
use crate::flexure::strip::Strip;
use crate::flexure::Flexure;
use crate::math::pose::Pose;
use crate::mechanism::graph::{self, Drive, GraphLoad, Mechanism};
use crate::models::profile::profile;
use crate::models::registry::ModelKind;
use crate::scenario::{ModelOptions, PoseIn, MAX_DOFS, MAX_ITEMS};

/// A mechanism as given by the user.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(optional_fields = nullable))]
pub struct MechanismScenario {
    /// "exact" (default) or any model of the registry.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<super::ModelName>", optional = nullable))]
    pub model: Option<String>,
    /// Model options.
    #[serde(default)]
    pub options: Option<ModelOptions>,
    /// Rigid bodies, their rest poses in the world.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub bodies: Vec<BodyIn>,
    /// The flexures.
    pub flexures: Vec<FlexureIn>,
    /// Dead loads.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub loads: Vec<MechanismLoad>,
    /// Displacement drives.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub drives: Vec<DriveIn>,
    /// Compliance probes (body points).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub probes: Vec<BodyPoint>,
    /// Gravity [gx, gy] (length / time²): each body's weight m·g as a dead load at its
    /// centre of mass (flexures are massless).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gravity: Option<[f64; 2]>,
}

/// A rigid body: its rest pose, and for `modes` and `gravity` its inertia.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BodyIn {
    /// Rest pose in the world.
    pub pose: PoseIn,
    /// Mass (≥ 0, default 0).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub mass: Option<f64>,
    /// Rotary inertia about the centre of mass (mass × length², ≥ 0, default 0).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub inertia: Option<f64>,
    /// Centre of mass in the body frame (default [0, 0]).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub com: Option<[f64; 2]>,
}

/// A flexure joining a base body (or the ground, −1) to a tip body, or ending free.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct FlexureIn {
    /// Length L.
    pub length: f64,
    /// Bending stiffness EI (give this, or `section` and `material`).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub ei: Option<f64>,
    /// Rectangular cross-section (with `material`, instead of `ei`; EI = E w t³/12).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub section: Option<SectionIn>,
    /// Material (with `section`, instead of `ei`).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub material: Option<MaterialIn>,
    /// Mass per unit length, for `modes` with the discretised models; or give
    /// `material.density` with a `section` (μ = ρ w t).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub mass_per_length: Option<f64>,
    /// Where the base is clamped.
    pub base: BaseIn,
    /// The tip body; omitted: a free tip.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub tip: Option<TipIn>,
}

/// A flexure's base: body (−1 the ground), point and tangent angle in its frame.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BaseIn {
    /// Body index; −1 the ground.
    pub body: i64,
    /// Base point in the body frame (default [0, 0]).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub at: [f64; 2],
    /// Tangent angle in the body frame (default 0).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub angle: f64,
}

/// A flexure's tip body (−1 the ground): the tip is welded where the straight rest flexure
/// ends.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TipIn {
    /// Body index; −1 the ground.
    pub body: i64,
}

/// A dead load on a body at a point of its frame, or at a free flexure tip.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MechanismLoad {
    /// Body index (give this or `flexure`).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub body: Option<i64>,
    /// Flexure index of a free tip (give this or `body`).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub flexure: Option<i64>,
    /// Application point in the body frame (default [0, 0]; bodies only).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub at: [f64; 2],
    /// World-fixed force (default [0, 0]).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub force: [f64; 2],
    /// Moment (default 0).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub moment: f64,
}

/// A drive: prescribed world x and/or y of the body point `at`, and/or the body angle.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct DriveIn {
    /// Body index.
    pub body: i64,
    /// The driven point, body frame (default [0, 0]).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub at: [f64; 2],
    /// Prescribed world x.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub x: Option<f64>,
    /// Prescribed world y.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub y: Option<f64>,
    /// Prescribed body angle (rad).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub angle: Option<f64>,
}

/// A point fixed in a body's frame.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BodyPoint {
    /// Body index.
    pub body: i64,
    /// (u, v) in the body frame (default [0, 0]).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub at: [f64; 2],
}

/// A body of a solved mechanism.
#[derive(Debug, Clone, Copy, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BodyResult {
    /// World pose.
    pub pose: Pose,
}

/// A force and a moment.
#[derive(Debug, Clone, Copy, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Wrench {
    /// Force, world axes.
    pub force: [f64; 2],
    /// Moment (counter-clockwise).
    pub moment: f64,
}

impl From<[f64; 3]> for Wrench {
    /// (fx, fy, moment), as the core keeps reactions and tip wrenches.
    fn from(w: [f64; 3]) -> Self {
        Wrench {
            force: [w[0], w[1]],
            moment: w[2],
        }
    }
}

/// A flexure of a solved mechanism.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MechanismFlexureResult {
    /// Centre line in the world.
    pub shape: Shape,
    /// Bending moment at the base, EI κ(0).
    pub base_moment: f64,
    /// The wrench on the flexure's tip (by its tip body, or the tip load).
    pub tip_wrench: Wrench,
    /// Stable with both ends held (welded) or as a cantilever (free tip).
    pub stable: bool,
    /// The largest bending stress (flexures given by `section` and `material`, else `null`).
    pub stress: Option<StressResult>,
    /// Curvature, moment and stress along the flexure at the points of `shape` (`null` when
    /// the solve produced no shape).
    pub profile: Option<ProfileResult>,
}

/// Solution of a mechanism.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MechanismResult {
    /// "converged" or "not_converged".
    #[cfg_attr(feature = "ts", ts(type = r#""converged" | "not_converged""#))]
    pub status: &'static str,
    /// What happened, when worth saying.
    pub message: Option<String>,
    /// The model used.
    #[cfg_attr(feature = "ts", ts(as = "super::ModelName"))]
    pub model: &'static str,
    /// Stable equilibrium.
    pub stable: bool,
    /// Total strain energy.
    pub energy: f64,
    /// Newton steps.
    pub iterations: usize,
    /// The bodies.
    pub bodies: Vec<BodyResult>,
    /// The flexures.
    pub flexures: Vec<MechanismFlexureResult>,
    /// What each drive applies to its body (zero in the components it does not prescribe).
    pub reactions: Vec<Wrench>,
    /// Probe compliances with the drives held.
    pub probes: Vec<ProbeResult>,
    /// Warm-start state.
    pub state: State,
}

/// A validated mechanism scenario.
#[derive(Debug, Clone)]
pub struct ValidatedMechanism {
    model: ModelKind,
    mechanism: Mechanism,
    probes: Vec<(usize, [f64; 2])>,
    /// Each flexure's strip (given by section and material).
    strips: Vec<Option<Strip>>,
    /// Each flexure's mass per length (0: massless) and the input it came from.
    masses: Vec<(f64, &'static str)>,
    /// The first massive flexure when `gravity` is given: its own weight is not a load here.
    unweighed: Option<usize>,
    /// Each body's inertia.
    pub(crate) inertia: Vec<BodyInertia>,
}

fn body_index(field: String, b: i64, n: usize, ground: bool) -> Result<usize, FlexlabError> {
    let lo = if ground { -1 } else { 0 };
    if b < lo || b >= n as i64 {
        return Err(FlexlabError::invalid(
            field,
            format!(
                "body index {b} is out of range ({}0..{} for bodies)",
                if ground { "-1 for the ground, " } else { "" },
                n as i64 - 1
            ),
        ));
    }
    Ok(b.max(0) as usize)
}

fn point(field: String, p: [f64; 2]) -> Result<[f64; 2], FlexlabError> {
    finite(format_args!("{field}[0]"), p[0])?;
    finite(format_args!("{field}[1]"), p[1])?;
    Ok(p)
}

impl MechanismScenario {
    /// Validate every field, naming the first offending one.
    pub fn validate(&self) -> Result<ValidatedMechanism, FlexlabError> {
        let options = self.options.as_ref();
        let model = ModelKind::parse(self.model.as_deref().unwrap_or("exact"), |key| {
            options.and_then(|o| match key {
                "modes" => o.modes,
                "elements" => o.elements,
                _ => None,
            })
        })?;
        for (field, len) in [
            ("bodies", self.bodies.len()),
            ("flexures", self.flexures.len()),
            ("loads", self.loads.len()),
            ("drives", self.drives.len()),
            ("probes", self.probes.len()),
        ] {
            if len > MAX_ITEMS {
                return Err(FlexlabError::invalid(
                    field,
                    format!("at most {MAX_ITEMS} entries, got {len}"),
                ));
            }
        }
        let dofs = self.flexures.len() * model.dofs();
        if dofs > MAX_DOFS {
            return Err(FlexlabError::invalid(
                "options",
                format!("{} flexures of this model have {dofs} coordinates; at most {MAX_DOFS} (use fewer elements or modes)", self.flexures.len()),
            ));
        }
        let nb = self.bodies.len();
        let bodies = self
            .bodies
            .iter()
            .enumerate()
            .map(|(i, b)| {
                Ok(Pose::new(
                    finite(format_args!("bodies[{i}].pose.x"), b.pose.x)?,
                    finite(format_args!("bodies[{i}].pose.y"), b.pose.y)?,
                    finite(format_args!("bodies[{i}].pose.angle"), b.pose.angle)?,
                ))
            })
            .collect::<Result<Vec<_>, FlexlabError>>()?;
        let mut inertia = Vec::with_capacity(nb);
        for (i, b) in self.bodies.iter().enumerate() {
            let nonneg = |name: &str, v: Option<f64>| -> Result<f64, FlexlabError> {
                let v = finite(format_args!("bodies[{i}].{name}"), v.unwrap_or(0.0))?;
                if v < 0.0 {
                    return Err(FlexlabError::invalid(
                        format!("bodies[{i}].{name}"),
                        format!("must be ≥ 0, got {v}"),
                    ));
                }
                Ok(v)
            };
            inertia.push(BodyInertia {
                mass: nonneg("mass", b.mass)?,
                inertia: nonneg("inertia", b.inertia)?,
                com: point(format!("bodies[{i}].com"), b.com.unwrap_or([0.0, 0.0]))?,
            });
        }
        let mut flexures = Vec::with_capacity(self.flexures.len());
        let mut strips = Vec::with_capacity(self.flexures.len());
        let mut masses = Vec::with_capacity(self.flexures.len());
        for (i, f) in self.flexures.iter().enumerate() {
            let named = |e: FlexlabError| match e {
                FlexlabError::Invalid { field, reason } => {
                    FlexlabError::invalid(format!("flexures[{i}].{field}"), reason)
                }
            };
            let (ei, strip) = SectionIn::stiffness(f.ei, f.section.as_ref(), f.material.as_ref())
                .resolve()
                .map_err(named)?;
            let fl = Flexure::new(f.length, ei).map_err(named)?;
            masses.push(super::flexure_mass(f.mass_per_length, strip.as_ref()).map_err(named)?);
            strips.push(strip);
            body_index(format!("flexures[{i}].base.body"), f.base.body, nb, true)?;
            let at = point(format!("flexures[{i}].base.at"), f.base.at)?;
            let angle = finite(format_args!("flexures[{i}].base.angle"), f.base.angle)?;
            let tip = match f.tip {
                Some(t) => {
                    body_index(format!("flexures[{i}].tip.body"), t.body, nb, true)?;
                    Some(t.body)
                }
                None => None,
            };
            flexures.push((fl, f.base.body, Pose::new(at[0], at[1], angle), tip));
        }
        let mut loads = Vec::with_capacity(self.loads.len());
        for (k, l) in self.loads.iter().enumerate() {
            let force = point(format!("loads[{k}].force"), l.force)?;
            let moment = finite(format_args!("loads[{k}].moment"), l.moment)?;
            loads.push(match (l.body, l.flexure) {
                (Some(b), None) => GraphLoad::Body {
                    body: body_index(format!("loads[{k}].body"), b, nb, false)?,
                    at: point(format!("loads[{k}].at"), l.at)?,
                    force,
                    moment,
                },
                (None, Some(f)) => {
                    if f < 0 || f >= self.flexures.len() as i64 {
                        return Err(FlexlabError::invalid(
                            format!("loads[{k}].flexure"),
                            format!("flexure index {f} is out of range (0..{})", self.flexures.len() as i64 - 1),
                        ));
                    }
                    GraphLoad::Tip {
                        flexure: f as usize,
                        force,
                        moment,
                    }
                }
                _ => {
                    return Err(FlexlabError::invalid(
                        format!("loads[{k}]"),
                        "give exactly one of `body` (a load on a body) and `flexure` (a load at a free flexure tip)",
                    ))
                }
            });
        }
        if let Some(g) = self.gravity {
            let g = point("gravity".to_string(), g)?;
            for (b, j) in inertia.iter().enumerate() {
                if j.mass > 0.0 {
                    loads.push(GraphLoad::Body {
                        body: b,
                        at: j.com,
                        force: [j.mass * g[0], j.mass * g[1]],
                        moment: 0.0,
                    });
                }
            }
        }
        let mut drives = Vec::with_capacity(self.drives.len());
        for (k, d) in self.drives.iter().enumerate() {
            if d.body < 0 {
                return Err(FlexlabError::invalid(
                    format!("drives[{k}].body"),
                    "the ground cannot be driven: drive a body (index 0 or more)",
                ));
            }
            let opt = |name: &str, v: Option<f64>| -> Result<Option<f64>, FlexlabError> {
                v.map(|v| finite(format_args!("drives[{k}].{name}"), v))
                    .transpose()
            };
            drives.push(Drive {
                body: body_index(format!("drives[{k}].body"), d.body, nb, false)?,
                at: point(format!("drives[{k}].at"), d.at)?,
                x: opt("x", d.x)?,
                y: opt("y", d.y)?,
                angle: opt("angle", d.angle)?,
            });
        }
        let probes = self
            .probes
            .iter()
            .enumerate()
            .map(|(k, p)| {
                Ok((
                    body_index(format!("probes[{k}].body"), p.body, nb, false)?,
                    point(format!("probes[{k}].at"), p.at)?,
                ))
            })
            .collect::<Result<Vec<_>, FlexlabError>>()?;
        let mechanism = Mechanism::new(bodies, flexures, loads, drives)?;
        Ok(ValidatedMechanism {
            model,
            mechanism,
            probes,
            strips,
            unweighed: self
                .gravity
                .and_then(|_| masses.iter().position(|m| m.0 > 0.0)),
            masses,
            inertia,
        })
    }
}

impl ValidatedMechanism {
    /// The model.
    pub fn model(&self) -> ModelKind {
        self.model
    }

    /// The validated mechanism.
    pub fn mechanism(&self) -> &Mechanism {
        &self.mechanism
    }

    /// Each flexure's mass per length (0: massless) and the input it came from
    /// (`mass_per_length` or `material.density`).
    pub(crate) fn masses(&self) -> &[(f64, &'static str)] {
        &self.masses
    }

    /// Solve, warm-starting from `warm` (a previous result's `state.q`) when given.
    pub fn solve(&self, warm: Option<&[f64]>) -> MechanismResult {
        self.result(graph::solve(&self.mechanism, &self.model, warm))
    }

    /// A step of a sweep from `warm` alone ([`graph::step`]: no continuation from rest).
    pub fn step(&self, warm: &[f64]) -> MechanismResult {
        self.result(graph::step(&self.mechanism, &self.model, warm))
    }

    fn result(&self, s: graph::GraphSolution) -> MechanismResult {
        let shape = |pts: &[[f64; 2]]| Shape {
            x: pts.iter().map(|p| p[0]).collect(),
            y: pts.iter().map(|p| p[1]).collect(),
        };
        let mut r = MechanismResult {
            status: if s.converged {
                "converged"
            } else {
                "not_converged"
            },
            message: match (s.message.clone(), self.unweighed) {
                (m, None) => m,
                (m, Some(i)) => {
                    let note = format!("flexures[{i}]: a mechanism flexure's own weight is not a load (gravity acts on the bodies); its mass counts in modes");
                    Some(m.map_or(note.clone(), |m| format!("{m}; {note}")))
                }
            },
            model: self.model.name(),
            stable: s.converged && s.stable,
            energy: s.energy,
            iterations: s.iterations,
            bodies: s.bodies.iter().map(|p| BodyResult { pose: *p }).collect(),
            flexures: s
                .flexures
                .iter()
                .zip(&self.mechanism.flexures)
                .zip(&self.strips)
                .map(|((f, g), strip)| {
                    // World shape and world tip wrench (moment about the tip).
                    let w = f.tip_wrench;
                    let along = profile(
                        self.model.discretisation(),
                        &g.flexure,
                        &f.coordinates,
                        [w[0], w[1]],
                        w[2],
                        &f.shape,
                    );
                    let (stress, profile) = flexure_outputs(&along, strip.as_ref());
                    MechanismFlexureResult {
                        shape: shape(&f.shape),
                        base_moment: f.base_moment,
                        tip_wrench: f.tip_wrench.into(),
                        stable: f.stable,
                        stress,
                        profile,
                    }
                })
                .collect(),
            reactions: s.reactions.iter().map(|&r| r.into()).collect(),
            probes: self
                .probes
                .iter()
                .map(|&(b, at)| {
                    let scale = self
                        .mechanism
                        .flexures
                        .iter()
                        .map(|g| g.flexure.length().powi(3) / g.flexure.ei())
                        .fold(0.0, f64::max);
                    ProbeResult::new(s.bodies[b].transform(at), &s.point_compliance(b, at), scale)
                })
                .collect(),
            state: State { q: s.state },
        };
        if r.model == "prb" {
            // (PRB's tip-force parameters: a note where a flexure's load is not a tip force)
            let notes: Vec<_> = r
                .flexures
                .iter()
                .zip(&self.mechanism.flexures)
                .enumerate()
                .filter_map(|(i, (f, g))| {
                    let m = &f.profile.as_ref()?.moment;
                    let scale = g.flexure.ei() / g.flexure.length();
                    Some((format!("flexures[{i}]"), *m.first()?, *m.last()?, scale))
                })
                .collect();
            r.message = crate::models::prb::with_load_notes(r.message.take(), notes);
        }
        r
    }
}

/// Validate and solve a mechanism.
pub fn solve_mechanism(
    scenario: &MechanismScenario,
    warm: Option<&[f64]>,
) -> Result<MechanismResult, FlexlabError> {
    Ok(scenario.validate()?.solve(warm))
}
