//! The scenario format of the JS API: a serial chain of segments from a clamped base, dead
//! loads and compliance probes at points fixed in segment end frames; and its solution.
//! Mechanisms with closed loops and drives have their own format ([`mechanism`]).
//!
//! Any serial chain of flexures and rigid links, with dead loads and an optional tendon
//! (see `crate::mechanism::chain`). A single flexure without a tendon is solved by the
//! single-flexure solvers, the chain solver otherwise.

use std::fmt;

use nalgebra::{Matrix2, Matrix3};
use serde::{Deserialize, Serialize};

use crate::error::{finite, positive, FlexlabError};
use crate::flexure::ellipse::Ellipse;
use crate::flexure::load::{resultant, TipLoad};
use crate::flexure::strip::{StiffnessInput, Strip};
use crate::flexure::Flexure;
use crate::math::pose::{rotate, Pose};
use crate::mechanism::chain::{Chain, ChainLoad, ChainModel, Link, PointRef, Tendon};
use crate::models::model::{Equilibrium, Status};
use crate::models::profile::{profile, Profile};

pub mod buckling;
pub mod materials;
pub mod mechanism;
pub mod modes;
pub mod strict;

pub use crate::models::registry::ModelKind;
#[cfg(feature = "ts")]
pub use crate::models::registry::ModelName;
pub use mechanism::{solve_mechanism, MechanismResult, MechanismScenario};

/// A scenario as given by the user.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(optional_fields = nullable))]
pub struct Scenario {
    /// "exact" (default), "scm", "cc", "prb", "fem" or "prb3r" (see [`crate::models::registry`]).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<ModelName>", optional = nullable))]
    pub model: Option<String>,
    /// Model options.
    #[serde(default)]
    pub options: Option<ModelOptions>,
    /// Pose of the clamped base in the world (default: origin, tangent along +x).
    #[serde(default)]
    pub base: Option<PoseIn>,
    /// The segments, from the base outward.
    pub segments: Vec<Segment>,
    /// Dead loads.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub loads: Vec<Load>,
    /// Compliance probes.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub probes: Vec<Point>,
    /// A frictionless tendon at constant tension.
    #[serde(default)]
    pub tendon: Option<TendonIn>,
    /// Gravitational acceleration [gx, gy]: the flexures' own weight (their
    /// `mass_per_length`, or `material.density` × section) as a distributed dead load, for
    /// the discretised models (the exact model's flexures are massless).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gravity: Option<[f64; 2]>,
}

/// A tendon as given by the user: constant `tension` ≥ 0, routed through `route` in order
/// and anchored at the last point. Its potential is tension × path length.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TendonIn {
    /// Tension T ≥ 0 (force units).
    pub tension: f64,
    /// Route points (at least two).
    pub route: Vec<Point>,
}

/// Model options.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq, Default)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(optional_fields = nullable))]
pub struct ModelOptions {
    /// Curvature modes of the smooth curvature model (1..=12, default 3).
    #[serde(default)]
    pub modes: Option<f64>,
    /// Elements per flexure of the many-element model (1..=256, default 16).
    #[serde(default)]
    pub elements: Option<f64>,
}

/// A pose as given by the user.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PoseIn {
    /// x.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub x: f64,
    /// y.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub y: f64,
    /// Angle (rad).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub angle: f64,
}

/// One segment of the chain.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum Segment {
    /// An elastic flexure: its bending stiffness as `ei`, or as a rectangular `section` and
    /// a `material` (EI = E w t³/12, and then its bending stress is reported).
    Flexure {
        /// Length L > 0.
        length: f64,
        /// Bending stiffness EI > 0 (give this, or `section` and `material`).
        #[serde(default)]
        #[cfg_attr(feature = "ts", ts(optional))]
        ei: Option<f64>,
        /// Rectangular cross-section (with `material`, instead of `ei`).
        #[serde(default)]
        #[cfg_attr(feature = "ts", ts(optional))]
        section: Option<SectionIn>,
        /// Material (with `section`, instead of `ei`).
        #[serde(default)]
        #[cfg_attr(feature = "ts", ts(optional))]
        material: Option<MaterialIn>,
        /// Mass per unit length (mass/length, e.g. kg/m), for `modes` with the discretised
        /// models; or give `material.density` with a `section` (μ = ρ w t).
        #[serde(default)]
        #[cfg_attr(feature = "ts", ts(optional))]
        mass_per_length: Option<f64>,
    },
    /// A rigid link, straight along the tangent where it starts, after an optional fixed
    /// bend `angle` (rad) at its start.
    Rigid {
        /// Length ≥ 0.
        length: f64,
        /// Fixed bend at the start (rad).
        #[serde(default)]
        #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
        angle: f64,
    },
}

/// A rectangular cross-section as given by the user (length units, e.g. m).
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SectionIn {
    /// Width w, across the plane of bending.
    pub width: f64,
    /// Thickness t, in the plane of bending (I = w t³/12, outer fibre at c = t/2).
    pub thickness: f64,
}

/// A material as given by the user (force/length², e.g. Pa; density mass/length³).
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MaterialIn {
    /// Young's modulus E.
    #[serde(rename = "E")]
    pub e: f64,
    /// Yield stress (for the safety factor); optional.
    #[serde(default, rename = "yield")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub yield_stress: Option<f64>,
    /// Density; optional.
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub density: Option<f64>,
}

impl SectionIn {
    /// The stiffness input of a flexure given `ei`, `section` and `material` (see
    /// [`StiffnessInput::resolve`]).
    pub fn stiffness(
        ei: Option<f64>,
        section: Option<&SectionIn>,
        material: Option<&MaterialIn>,
    ) -> StiffnessInput {
        StiffnessInput {
            ei,
            section: section.map(|s| [s.width, s.thickness]),
            material: material.map(|m| (m.e, m.yield_stress, m.density)),
        }
    }
}

/// A dead load on the mechanism at a point fixed in a segment's end frame.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Load {
    /// Segment index; −1 is the fixed base.
    pub segment: i64,
    /// (u, v) in the segment's end frame (default [0, 0]).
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

/// A point fixed in a segment's end frame.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Point {
    /// Segment index; −1 is the fixed base.
    pub segment: i64,
    /// (u, v) in the segment's end frame (default [0, 0]).
    #[serde(default)]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub at: [f64; 2],
}

/// Solution of a scenario.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SolveResult {
    /// "converged" or "not_converged".
    #[cfg_attr(feature = "ts", ts(type = r#""converged" | "not_converged""#))]
    pub status: &'static str,
    /// What happened, when worth saying.
    pub message: Option<String>,
    /// The model used.
    #[cfg_attr(feature = "ts", ts(as = "ModelName"))]
    pub model: &'static str,
    /// Stable equilibrium.
    pub stable: bool,
    /// Elastic energy.
    pub energy: f64,
    /// Newton iterations.
    pub iterations: usize,
    /// Every segment's start and end pose and shape.
    pub segments: Vec<SegmentResult>,
    /// End pose of the last segment.
    pub tip: Pose,
    /// Bending moment in the flexure at its base.
    pub base_moment: f64,
    /// 3×3 tip compliance d(x, y, angle)/d(fx, fy, m) of the flexure's tip (world axes).
    pub tip_compliance: [[f64; 3]; 3],
    /// Probe results, in order.
    pub probes: Vec<ProbeResult>,
    /// The tendon's path, length and tension, when there is one.
    pub tendon: Option<TendonResult>,
    /// Generalised coordinates for warm starts.
    pub state: State,
}

/// A tendon's solution.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TendonResult {
    /// Tension.
    pub tension: f64,
    /// Path length.
    pub length: f64,
    /// World route points in order.
    pub path: Shape,
}

/// One segment of a solution.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SegmentResult {
    /// "flexure" or "rigid".
    #[cfg_attr(feature = "ts", ts(type = r#""flexure" | "rigid""#))]
    pub kind: &'static str,
    /// Pose where the segment starts.
    pub start: Pose,
    /// Pose at its end.
    pub end: Pose,
    /// Sampled centre line.
    pub shape: Shape,
    /// The largest bending stress (flexures given by `section` and `material`; `null` for
    /// rigid links and flexures given by `ei`, which have no c/I).
    pub stress: Option<StressResult>,
    /// Curvature, moment and stress along the flexure at the points of `shape` (`null` for
    /// rigid links).
    pub profile: Option<ProfileResult>,
}

/// The largest bending stress |σ| = |M| c / I over a flexure's arc.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct StressResult {
    /// Largest |σ| (force/length², Pa in SI).
    pub max: f64,
    /// Arc length from the base where it occurs (the first such point).
    pub at: f64,
    /// Yield stress / max (`null` without a yield stress; `Infinity` at zero stress).
    pub safety_factor: Option<f64>,
}

/// Along a flexure, per point of its shape (see `crate::models::profile` for where the
/// curvature comes from in each model).
#[derive(Debug, Clone, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ProfileResult {
    /// Arc length from the base.
    pub s: Vec<f64>,
    /// Curvature κ (counter-clockwise positive).
    pub curvature: Vec<f64>,
    /// Bending moment EI κ.
    pub moment: Vec<f64>,
    /// Outer-fibre stress |M| c / I (`null` for a flexure given by `ei`).
    pub stress: Option<Vec<f64>>,
}

/// The stress and profile outputs of one flexure from its [`Profile`] and, when it was given
/// by section and material, its [`Strip`]; `(None, None)` for an empty profile.
pub(crate) fn flexure_outputs(
    profile: &Profile,
    strip: Option<&Strip>,
) -> (Option<StressResult>, Option<ProfileResult>) {
    if profile.s.is_empty() {
        return (None, None);
    }
    let stress = strip.and_then(|st| profile.peak(st)).map(|p| StressResult {
        max: p.max,
        at: p.at,
        safety_factor: p.safety_factor,
    });
    let out = ProfileResult {
        s: profile.s.clone(),
        curvature: profile.curvature.clone(),
        moment: profile.moment.clone(),
        stress: strip.map(|st| profile.stresses(st)),
    };
    (stress, Some(out))
}

/// A sampled curve.
#[derive(Debug, Clone, Serialize, Default, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Shape {
    /// x samples.
    pub x: Vec<f64>,
    /// y samples.
    pub y: Vec<f64>,
}

/// A probe's result.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ProbeResult {
    /// World position.
    pub position: [f64; 2],
    /// 2×2 compliance d position / d force at the point (world axes).
    pub compliance: [[f64; 2]; 2],
    /// Its ellipse.
    pub ellipse: Ellipse,
    /// Unit directions (world axes) in which the point has no compliance: the inextensible
    /// flexures' axial direction, or both axes where the whole compliance is held. A principal
    /// compliance counts as none when it is below [`NO_COMPLIANCE`] of the larger one (or of
    /// the flexures' largest L³/EI when that is larger): what is left there is a rounding
    /// residue of either sign (a stiffness 1/c of ~1e30, meaningless), never a compliance.
    /// Empty: compliant in every direction.
    pub inextensible: Vec<[f64; 2]>,
}

/// Relative size below which a principal compliance is a rounding residue, not a compliance
/// (see [`ProbeResult::inextensible`]): the residue of an inextensible direction is of order
/// machine precision (1e-16…1e-29 of the other); a bent flexure's real axial compliance is of
/// order (δ/L)² of its transverse one, above this for any δ > 1e-4 L.
pub const NO_COMPLIANCE: f64 = 1e-9;

/// The largest L³/EI of a chain's flexures (length/force): its reference compliance.
fn compliance_scale(chain: &Chain) -> f64 {
    chain
        .flexures()
        .iter()
        .map(|(_, f)| f.length().powi(3) / f.ei())
        .fold(0.0, f64::max)
}

impl ProbeResult {
    /// The probe at `position` (world) with compliance `c` (world axes, symmetrised by the
    /// ellipse); `scale` a reference compliance of the flexures (length/force: their largest
    /// L³/EI), for telling a compliance that is all residue.
    pub fn new(position: [f64; 2], c: &Matrix2<f64>, scale: f64) -> Self {
        let ellipse = Ellipse::of(c);
        let size = ellipse
            .major
            .abs()
            .max(ellipse.minor.abs())
            .max(scale.abs());
        let floor = NO_COMPLIANCE * size;
        let (s, co) = ellipse.angle.sin_cos();
        let mut inextensible = Vec::new();
        if !ellipse.major.is_finite() || !ellipse.minor.is_finite() {
        } else if ellipse.major.abs() <= floor {
            inextensible = vec![[1.0, 0.0], [0.0, 1.0]];
        } else if ellipse.minor.abs() <= floor {
            inextensible.push([-s, co]);
        }
        ProbeResult {
            position,
            compliance: [[c[(0, 0)], c[(0, 1)]], [c[(1, 0)], c[(1, 1)]]],
            ellipse,
            inextensible,
        }
    }
}

/// Warm-start state.
#[derive(Debug, Clone, Serialize, Deserialize, Default, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct State {
    /// The model's generalised coordinates.
    pub q: Vec<f64>,
}

/// A validated scenario, ready to solve.
#[derive(Debug, Clone)]
pub struct Validated {
    model: ModelKind,
    base: Pose,
    segments: Vec<Segment>,
    flexure_index: usize,
    flexure: Flexure,
    loads: Vec<Load>,
    probes: Vec<Point>,
    chain: Chain,
    /// Each segment's strip (flexures given by section and material).
    strips: Vec<Option<Strip>>,
    /// Each segment's mass per length (0: massless) and the input it came from.
    masses: Vec<(f64, &'static str)>,
}

/// Most segments, loads, probes or tendon route points in a scenario.
pub const MAX_ITEMS: usize = 64;
/// Most generalised coordinates of a whole chain (flexures × modes or elements).
pub const MAX_DOFS: usize = 512;

fn check_index(field: fmt::Arguments<'_>, segment: i64, n: usize) -> Result<(), FlexlabError> {
    if segment < -1 || segment >= n as i64 {
        return Err(FlexlabError::invalid(
            field.to_string(),
            format!(
                "segment index {segment} is out of range (-1 for the base, 0..{} for segments)",
                n.saturating_sub(1)
            ),
        ));
    }
    Ok(())
}

fn check_point(field: fmt::Arguments<'_>, p: [f64; 2]) -> Result<(), FlexlabError> {
    finite(format_args!("{field}[0]"), p[0])?;
    finite(format_args!("{field}[1]"), p[1])?;
    Ok(())
}

/// A flexure's mass per length from `mass_per_length` or its strip's density × area, with
/// the input's name relative to the flexure; (0, "") when neither is given. Both is an error.
pub(crate) fn flexure_mass(
    mass_per_length: Option<f64>,
    strip: Option<&Strip>,
) -> Result<(f64, &'static str), FlexlabError> {
    let density = strip.and_then(|s| s.material.density().map(|r| r * s.section.area()));
    match (mass_per_length, density) {
        (Some(_), Some(_)) => Err(FlexlabError::invalid(
            "mass_per_length",
            "give either mass_per_length or material.density, not both",
        )),
        (Some(m), None) => Ok((positive("mass_per_length", m)?, "mass_per_length")),
        (None, Some(m)) => Ok((m, "material.density")),
        (None, None) => Ok((0.0, "")),
    }
}

impl Scenario {
    /// Validate every field, naming the first offending one.
    pub fn validate(&self) -> Result<Validated, FlexlabError> {
        let options = self.options.as_ref();
        let model = ModelKind::parse(self.model.as_deref().unwrap_or("exact"), |key| {
            options.and_then(|o| match key {
                "modes" => o.modes,
                "elements" => o.elements,
                _ => None,
            })
        })?;
        let base = match self.base {
            None => Pose::default(),
            Some(b) => Pose::new(
                finite("base.x", b.x)?,
                finite("base.y", b.y)?,
                finite("base.angle", b.angle)?,
            ),
        };
        if self.segments.is_empty() {
            return Err(FlexlabError::invalid(
                "segments",
                "must contain at least one segment",
            ));
        }
        let mut flexure = None;
        let mut links = Vec::with_capacity(self.segments.len());
        let mut strips = Vec::with_capacity(self.segments.len());
        let mut masses = Vec::with_capacity(self.segments.len());
        for (i, s) in self.segments.iter().enumerate() {
            let named = |e: FlexlabError| match e {
                FlexlabError::Invalid { field, reason } => {
                    FlexlabError::invalid(format!("segments[{i}].flexure.{field}"), reason)
                }
            };
            match s {
                Segment::Flexure {
                    length,
                    ei,
                    section,
                    material,
                    mass_per_length,
                } => {
                    let (ei, strip) =
                        SectionIn::stiffness(*ei, section.as_ref(), material.as_ref())
                            .resolve()
                            .map_err(named)?;
                    let f = Flexure::new(*length, ei).map_err(named)?;
                    masses.push(flexure_mass(*mass_per_length, strip.as_ref()).map_err(named)?);
                    strips.push(strip);
                    if flexure.is_none() {
                        flexure = Some((i, f));
                    }
                    links.push(Link::Flexure(f));
                }
                Segment::Rigid { length, angle } => {
                    let l = finite(format_args!("segments[{i}].rigid.length"), *length)?;
                    if l < 0.0 {
                        return Err(FlexlabError::invalid(
                            format!("segments[{i}].rigid.length"),
                            format!("must be >= 0, got {l}"),
                        ));
                    }
                    if l > crate::error::MAX_MAGNITUDE {
                        return Err(FlexlabError::invalid(
                            format!("segments[{i}].rigid.length"),
                            format!("must be at most 1e100 (choose units nearer 1), got {l:e}"),
                        ));
                    }
                    finite(format_args!("segments[{i}].rigid.angle"), *angle)?;
                    strips.push(None);
                    masses.push((0.0, ""));
                    links.push(Link::Rigid {
                        length: l,
                        angle: *angle,
                    });
                }
            }
        }
        let Some((flexure_index, flexure)) = flexure else {
            return Err(FlexlabError::invalid("segments", "must contain a flexure"));
        };
        let n = self.segments.len();
        // Bounds on the problem size, so that no input makes the solver allocate or iterate
        // without bound (the Hessian of a discretised chain is (flexures × N)²).
        for (field, len) in [
            ("segments", n),
            ("loads", self.loads.len()),
            ("probes", self.probes.len()),
            (
                "tendon.route",
                self.tendon.as_ref().map_or(0, |t| t.route.len()),
            ),
        ] {
            if len > MAX_ITEMS {
                return Err(FlexlabError::invalid(
                    field,
                    format!("at most {MAX_ITEMS} entries, got {len}"),
                ));
            }
        }
        let flexures = links
            .iter()
            .filter(|l| matches!(l, Link::Flexure(_)))
            .count();
        let dofs = flexures * model.dofs();
        if dofs > MAX_DOFS {
            return Err(FlexlabError::invalid(
                "options",
                format!(
                    "{flexures} flexures of this model have {dofs} coordinates; at most {MAX_DOFS} (use fewer elements or modes)"
                ),
            ));
        }
        for (i, l) in self.loads.iter().enumerate() {
            check_index(format_args!("loads[{i}].segment"), l.segment, n)?;
            check_point(format_args!("loads[{i}].at"), l.at)?;
            check_point(format_args!("loads[{i}].force"), l.force)?;
            finite(format_args!("loads[{i}].moment"), l.moment)?;
        }
        for (i, p) in self.probes.iter().enumerate() {
            check_index(format_args!("probes[{i}].segment"), p.segment, n)?;
            check_point(format_args!("probes[{i}].at"), p.at)?;
        }
        let tendon = match &self.tendon {
            None => None,
            Some(t) => {
                finite("tendon.tension", t.tension)?;
                if t.tension < 0.0 {
                    return Err(FlexlabError::invalid(
                        "tendon.tension",
                        format!("must be >= 0 (a tendon cannot push), got {}", t.tension),
                    ));
                }
                if t.route.len() < 2 {
                    return Err(FlexlabError::invalid(
                        "tendon.route",
                        format!("must have at least two points, got {}", t.route.len()),
                    ));
                }
                for (i, p) in t.route.iter().enumerate() {
                    check_index(format_args!("tendon.route[{i}].segment"), p.segment, n)?;
                    check_point(format_args!("tendon.route[{i}].at"), p.at)?;
                }
                Some(Tendon {
                    tension: t.tension,
                    route: t
                        .route
                        .iter()
                        .map(|p| PointRef {
                            segment: p.segment,
                            at: p.at,
                        })
                        .collect(),
                })
            }
        };
        let weight = match self.gravity {
            None => None,
            Some(g) => {
                let gravity = [finite("gravity[0]", g[0])?, finite("gravity[1]", g[1])?];
                if let (ModelKind::Exact, Some((i, m))) =
                    (model, masses.iter().enumerate().find(|(_, m)| m.0 > 0.0))
                {
                    return Err(FlexlabError::invalid(
                        "gravity",
                        format!("the exact model treats flexures as massless, so segments[{i}].flexure.{} has no weight: use model \"scm\" or \"fem\"", m.1),
                    ));
                }
                // no flexure mass, no weight (and a single flexure keeps its own solvers)
                masses
                    .iter()
                    .any(|m| m.0 > 0.0)
                    .then(|| crate::mechanism::chain::Weight {
                        gravity,
                        mass_per_length: masses.iter().map(|m| m.0).collect(),
                    })
            }
        };
        let chain = Chain {
            base,
            links,
            loads: self
                .loads
                .iter()
                .map(|l| ChainLoad {
                    point: PointRef {
                        segment: l.segment,
                        at: l.at,
                    },
                    force: l.force,
                    moment: l.moment,
                })
                .collect(),
            tendon,
            weight,
            probes: self
                .probes
                .iter()
                .map(|p| PointRef {
                    segment: p.segment,
                    at: p.at,
                })
                .collect(),
        };
        Ok(Validated {
            model,
            base,
            segments: self.segments.clone(),
            flexure_index,
            flexure,
            loads: self.loads.clone(),
            probes: self.probes.clone(),
            chain,
            strips,
            masses,
        })
    }
}

/// Local transform of a rigid segment (start frame → end frame).
fn rigid_transform(length: f64, angle: f64) -> Pose {
    let (s, c) = angle.sin_cos();
    Pose::new(length * c, length * s, angle)
}

/// Transform from the flexure's tip frame to the end frame of segment `j` (> flexure).
fn distal(segments: &[Segment], from: usize, j: usize) -> Pose {
    let mut t = Pose::default();
    for s in &segments[from + 1..=j] {
        if let Segment::Rigid { length, angle } = s {
            t = t.compose(&rigid_transform(*length, *angle));
        }
    }
    t
}

impl Validated {
    /// The model.
    pub fn model(&self) -> ModelKind {
        self.model
    }

    /// The validated chain.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// Solve, warm-starting from `warm` (a previous result's `state.q`) when given. One
    /// flexure without a tendon goes to the single-flexure solvers; anything else to the
    /// chain solver.
    pub fn solve(&self, warm: Option<&[f64]>) -> SolveResult {
        let mut r = if self.is_single() {
            self.solve_single(warm)
        } else {
            self.solve_chain(warm)
        };
        // Never "converged" with numbers that overflowed (extreme loads or dimensions).
        let finite = [r.tip.x, r.tip.y, r.tip.angle, r.energy]
            .iter()
            .all(|v| v.is_finite())
            && r.segments
                .iter()
                .all(|s| s.shape.x.iter().chain(&s.shape.y).all(|v| v.is_finite()));
        if r.status == "converged" && !finite {
            r.status = "not_converged";
            r.stable = false;
            r.message = Some(
                "the solution overflowed (loads or dimensions too extreme for f64): choose units nearer 1"
                    .into(),
            );
        }
        if self.model.name() == "prb" {
            // (PRB's tip-force parameters: a note where a flexure's load is not a tip force)
            let notes = self.chain.flexures().into_iter().filter_map(|(i, f)| {
                let m = &r.segments.get(i)?.profile.as_ref()?.moment;
                Some((
                    format!("segment {i}"),
                    *m.first()?,
                    *m.last()?,
                    f.ei() / f.length(),
                ))
            });
            let notes: Vec<_> = notes.collect();
            r.message = crate::models::prb::with_load_notes(r.message.take(), notes);
        }
        r
    }

    /// Solve through the chain solver, whatever the chain.
    pub fn solve_chain(&self, warm: Option<&[f64]>) -> SolveResult {
        let sol = match self.model.discretisation() {
            None => self.chain.solve(ChainModel::Exact, warm),
            Some(d) => self.chain.solve(ChainModel::Discretised(d), warm),
        };
        let segments: Vec<SegmentResult> = self
            .chain
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let (stress, profile) = match sol.profiles.get(i) {
                    Some(p) => flexure_outputs(p, self.strips[i].as_ref()),
                    None => (None, None),
                };
                SegmentResult {
                    kind: match l {
                        Link::Flexure(_) => "flexure",
                        Link::Rigid { .. } => "rigid",
                    },
                    start: sol.starts[i],
                    end: sol.ends[i],
                    shape: Shape {
                        x: sol.shapes[i].iter().map(|p| p[0]).collect(),
                        y: sol.shapes[i].iter().map(|p| p[1]).collect(),
                    },
                    stress,
                    profile,
                }
            })
            .collect();
        let c = sol.tip_compliance;
        SolveResult {
            status: if sol.converged {
                "converged"
            } else {
                "not_converged"
            },
            message: sol.message,
            model: self.model.name(),
            stable: sol.stable,
            energy: sol.energy,
            iterations: sol.iterations,
            tip: segments.last().map(|s| s.end).unwrap_or(self.base),
            segments,
            base_moment: sol.base_moment,
            tip_compliance: [
                [c[(0, 0)], c[(0, 1)], c[(0, 2)]],
                [c[(1, 0)], c[(1, 1)], c[(1, 2)]],
                [c[(2, 0)], c[(2, 1)], c[(2, 2)]],
            ],
            probes: sol
                .probes
                .iter()
                .map(|(p, c)| ProbeResult::new(*p, c, compliance_scale(&self.chain)))
                .collect(),
            tendon: sol.tendon.map(|(pts, length)| TendonResult {
                tension: self.chain.tendon.as_ref().map_or(0.0, |t| t.tension),
                length,
                path: Shape {
                    x: pts.iter().map(|p| p[0]).collect(),
                    y: pts.iter().map(|p| p[1]).collect(),
                },
            }),
            state: State { q: sol.state },
        }
    }

    /// One flexure and no tendon: the single-flexure solvers apply.
    pub fn is_single(&self) -> bool {
        self.chain.tendon.is_none()
            && self.chain.weight.is_none()
            && self.chain.flexures().len() == 1
    }

    /// The flexure, the world pose of its base, and the loads distal to it as tip-frame
    /// loads in its base frame (single-flexure scenarios).
    pub fn single_frame(&self) -> (Flexure, Pose, Vec<TipLoad>) {
        let fi = self.flexure_index;
        let mut start = self.base;
        for s in &self.segments[..fi] {
            if let Segment::Rigid { length, angle } = s {
                start = start.compose(&rigid_transform(*length, *angle));
            }
        }
        let tip_loads: Vec<TipLoad> = self
            .loads
            .iter()
            .filter(|l| l.segment >= fi as i64)
            .map(|l| {
                let d = distal(&self.segments, fi, l.segment as usize);
                TipLoad {
                    offset: d.transform(l.at),
                    force: rotate(-start.angle, l.force),
                    moment: l.moment,
                }
            })
            .collect();
        (self.flexure, start, tip_loads)
    }

    /// The same scenario with every load and the tendon tension multiplied by `s`.
    pub fn scaled(&self, s: f64) -> Validated {
        let mut v = self.clone();
        for l in &mut v.loads {
            l.force = [l.force[0] * s, l.force[1] * s];
            l.moment *= s;
        }
        for l in &mut v.chain.loads {
            l.force = [l.force[0] * s, l.force[1] * s];
            l.moment *= s;
        }
        if let Some(t) = &mut v.chain.tendon {
            t.tension *= s;
        }
        v
    }

    fn solve_single(&self, warm: Option<&[f64]>) -> SolveResult {
        let (flexure, start, tip_loads) = self.single_frame();
        let eq = self
            .model
            .flexure_model()
            .equilibrium(&flexure, &tip_loads, warm);
        self.assemble(start, &eq)
    }

    fn assemble(&self, start: Pose, eq: &Equilibrium) -> SolveResult {
        let fi = self.flexure_index;
        // The wrench on the flexure's tip, base frame (moment about the tip).
        let (flexure, _, tip_loads) = self.single_frame();
        let res = resultant(&tip_loads, eq.tip.angle);
        let along = profile(
            self.model.discretisation(),
            &flexure,
            &eq.state,
            res.force,
            res.moment,
            &eq.shape,
        );
        let (flexure_stress, flexure_profile) = flexure_outputs(&along, self.strips[fi].as_ref());
        let tip_world = start.compose(&eq.tip);
        let mut segments = Vec::with_capacity(self.segments.len());
        let mut pose = self.base;
        for (i, s) in self.segments.iter().enumerate() {
            let (kind, end, shape) = match s {
                Segment::Flexure { .. } => {
                    let mut sh = Shape::default();
                    for p in &eq.shape {
                        let w = start.transform(*p);
                        sh.x.push(w[0]);
                        sh.y.push(w[1]);
                    }
                    ("flexure", if i == fi { tip_world } else { pose }, sh)
                }
                Segment::Rigid { length, angle } => {
                    let end = pose.compose(&rigid_transform(*length, *angle));
                    let sh = Shape {
                        x: vec![pose.x, end.x],
                        y: vec![pose.y, end.y],
                    };
                    ("rigid", end, sh)
                }
            };
            let (stress, profile) = if i == fi {
                (flexure_stress, flexure_profile.clone())
            } else {
                (None, None)
            };
            segments.push(SegmentResult {
                kind,
                start: pose,
                end,
                shape,
                stress,
                profile,
            });
            pose = end;
        }
        // Tip compliance in world axes: T C Tᵀ with T = diag(R, 1).
        let r = rotation3(start.angle);
        let cw = r * eq.tip_compliance * r.transpose();
        let probes = self
            .probes
            .iter()
            .map(|p| {
                let (position, c) = if p.segment < fi as i64 {
                    let frame = if p.segment < 0 {
                        self.base
                    } else {
                        segments[p.segment as usize].end
                    };
                    (frame.transform(p.at), Matrix2::zeros())
                } else {
                    let off = distal(&self.segments, fi, p.segment as usize).transform(p.at);
                    let local = eq.point_compliance(off);
                    let r2 = r.fixed_view::<2, 2>(0, 0).into_owned();
                    (start.transform(eq.point(off)), r2 * local * r2.transpose())
                };
                ProbeResult::new(position, &c, compliance_scale(&self.chain))
            })
            .collect();
        SolveResult {
            status: match eq.status {
                Status::Converged => "converged",
                Status::NotConverged => "not_converged",
            },
            message: eq.message.clone(),
            model: self.model.name(),
            stable: eq.stable,
            energy: eq.energy,
            iterations: eq.iterations,
            tip: segments.last().map(|s| s.end).unwrap_or(tip_world),
            segments,
            base_moment: eq.base_moment,
            tip_compliance: [
                [cw[(0, 0)], cw[(0, 1)], cw[(0, 2)]],
                [cw[(1, 0)], cw[(1, 1)], cw[(1, 2)]],
                [cw[(2, 0)], cw[(2, 1)], cw[(2, 2)]],
            ],
            probes,
            tendon: None,
            state: State {
                q: eq.state.clone(),
            },
        }
    }
}

fn rotation3(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Validate and solve a scenario (the core of the JS `solve`).
///
/// ```
/// let s: flexlab::Scenario = serde_json::from_str(r#"{
///   "model": "scm",
///   "segments": [ { "flexure": { "length": 1.0, "ei": 1.0 } } ],
///   "loads": [ { "segment": 0, "at": [0, 0], "force": [0.0, 0.001], "moment": 0.0 } ],
///   "probes": [ { "segment": 0, "at": [0, 0] } ] }"#).unwrap();
/// let r = flexlab::solve(&s, None).unwrap();
/// assert_eq!(r.status, "converged");
/// assert!((r.tip.y - 0.001 / 3.0).abs() < 1e-6);
/// ```
pub fn solve(scenario: &Scenario, warm: Option<&[f64]>) -> Result<SolveResult, FlexlabError> {
    Ok(scenario.validate()?.solve(warm))
}
