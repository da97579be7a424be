//! `modes(scenario, {count})` in the JS API's format: the natural frequencies and mode shapes
//! about the equilibrium `solve` finds, of a mechanism ([`crate::analysis::modes`]: rigid
//! bodies with `mass`, `inertia`, `com`; with a discretised model also the flexures' own
//! mass, [`crate::analysis::flexure_mass`]) or of a chain with the flexures' own mass and a
//! discretised model ([`crate::analysis::chain_modes`]).

use serde::{Deserialize, Serialize};

use super::mechanism::ValidatedMechanism;
use super::{Shape, Validated};
use crate::analysis::chain_modes::chain_modes;
use crate::analysis::flexure_mass::massive_modes;
use crate::analysis::modes::modes;
use crate::error::FlexlabError;
use crate::mechanism::chain::ChainModel;
use crate::mechanism::graph;

/// Most modes one call returns.
pub const MAX_MODES: usize = 64;

/// Options of `modes`.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ModesOptions {
    /// How many of the lowest modes (1…64, default 6).
    #[serde(default = "six")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub count: f64,
}

fn six() -> f64 {
    6.0
}

impl Default for ModesOptions {
    fn default() -> Self {
        Self { count: six() }
    }
}

/// One body's displacement pattern in a mode.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BodyMotion {
    /// δx of the body's origin.
    pub x: f64,
    /// δy of the body's origin.
    pub y: f64,
    /// δ angle (rad).
    pub angle: f64,
}

/// A mode shape.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ModeShape {
    /// A mechanism's bodies' motion, scaled so the largest component (angles times the
    /// longest flexure's length) is 1 (empty for a chain).
    pub bodies: Vec<BodyMotion>,
    /// A chain's segments' motion: δx, δy at the points of the solution's
    /// `segments[i].shape`, scaled so that the largest |δp| is 1 (empty for a mechanism).
    pub segments: Vec<Shape>,
    /// A mechanism's flexures' motion (discretised models with flexure mass): δx, δy at the
    /// points of the solution's `flexures[i].shape`, on the bodies' scale (empty otherwise).
    pub flexures: Vec<Shape>,
}

/// One mode.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ModeResult {
    /// Frequency (cycles per unit time: Hz for SI).
    pub frequency: f64,
    /// Its shape.
    pub shape: ModeShape,
}

/// The result of `modes`.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ModesResult {
    /// "converged" when the equilibrium was found, else "not_converged".
    pub status: &'static str,
    /// What is worth saying (unstable, fewer finite frequencies than asked, …).
    pub message: Option<String>,
    /// The equilibrium is stable.
    pub stable: bool,
    /// The frequencies, ascending.
    pub frequencies: Vec<f64>,
    /// The modes, in the same order.
    pub modes: Vec<ModeResult>,
}

impl ValidatedMechanism {
    /// The lowest `options.count` modes about the equilibrium that [`Self::solve`] finds
    /// (warm-started from `warm`): the bodies' inertia, and with a discretised model the
    /// flexures' own mass ([`crate::analysis::flexure_mass`]). The exact model treats flexures as massless:
    /// with a flexure mass given, an error naming it.
    pub fn modes(
        &self,
        options: &ModesOptions,
        warm: Option<&[f64]>,
    ) -> Result<ModesResult, FlexlabError> {
        let c = count(options)?;
        let m = self.mechanism();
        let massive = self.masses().iter().enumerate().find(|(_, w)| w.0 > 0.0);
        let model = self.model();
        let d = model.discretisation();
        if let (Some((i, w)), None) = (massive, d) {
            return Err(FlexlabError::invalid(
                format!("flexures[{i}].{}", w.1),
                MASSLESS_EXACT,
            ));
        }
        let sol = graph::solve(m, &model, warm);
        let length = m
            .flexures
            .iter()
            .map(|f| f.flexure.length())
            .fold(0.0, f64::max);
        let (results, mut message) = match (massive, d) {
            (Some(_), Some(d)) if sol.converged => {
                let mu: Vec<f64> = self.masses().iter().map(|w| w.0).collect();
                let out = massive_modes(m, d, &sol, &self.inertia, &mu, c, length);
                let r = out
                    .modes
                    .iter()
                    .map(|k| ModeResult {
                        frequency: k.frequency,
                        shape: ModeShape {
                            bodies: body_motion(&k.bodies),
                            segments: Vec::new(),
                            flexures: shapes(&k.flexures),
                        },
                    })
                    .collect::<Vec<_>>();
                (r, out.message)
            }
            _ => {
                let out = modes(&sol, &self.inertia, c, length);
                let r = out
                    .modes
                    .iter()
                    .map(|k| ModeResult {
                        frequency: k.frequency,
                        shape: ModeShape {
                            bodies: body_motion(&k.bodies),
                            segments: Vec::new(),
                            flexures: Vec::new(),
                        },
                    })
                    .collect::<Vec<_>>();
                (r, out.message)
            }
        };
        if let Some(s) = sol.message.as_deref().filter(|_| !sol.converged) {
            message = Some(s.to_string());
        }
        Ok(ModesResult {
            status: if sol.converged {
                "converged"
            } else {
                "not_converged"
            },
            message,
            stable: sol.converged && sol.stable,
            frequencies: results.iter().map(|m| m.frequency).collect(),
            modes: results,
        })
    }
}

/// Why the exact model takes no flexure mass.
const MASSLESS_EXACT: &str = "the exact model treats flexures as massless (quasi-static): use model \"scm\" or \"fem\" for a flexure's own mass";

fn body_motion(bodies: &[[f64; 3]]) -> Vec<BodyMotion> {
    bodies
        .iter()
        .map(|b| BodyMotion {
            x: b[0],
            y: b[1],
            angle: b[2],
        })
        .collect()
}

/// Point displacements as shapes {x: δx, y: δy}.
fn shapes(parts: &[Vec<[f64; 2]>]) -> Vec<Shape> {
    parts
        .iter()
        .map(|pts| Shape {
            x: pts.iter().map(|p| p[0]).collect(),
            y: pts.iter().map(|p| p[1]).collect(),
        })
        .collect()
}

/// `options.count`, validated.
fn count(options: &ModesOptions) -> Result<usize, FlexlabError> {
    let c = options.count;
    if !(c.is_finite() && c >= 1.0 && c <= MAX_MODES as f64 && c.fract() == 0.0) {
        return Err(FlexlabError::invalid(
            "options.count",
            format!("must be an integer in 1..={MAX_MODES}, got {c}"),
        ));
    }
    Ok(c as usize)
}

impl Validated {
    /// The lowest `options.count` modes of the chain about the equilibrium the chain solver
    /// finds with this (discretised) model, warm-started from `warm`; the flexures' own mass
    /// is the only mass. The exact model treats flexures as massless: with a flexure mass
    /// given, an error naming it.
    pub fn modes(
        &self,
        options: &ModesOptions,
        warm: Option<&[f64]>,
    ) -> Result<ModesResult, FlexlabError> {
        let c = count(options)?;
        let mu: Vec<f64> = self.masses.iter().map(|m| m.0).collect();
        let empty = |status: &'static str, message: String| ModesResult {
            status,
            message: Some(message),
            stable: false,
            frequencies: Vec::new(),
            modes: Vec::new(),
        };
        let Some(d) = self.model.discretisation() else {
            if let Some((i, m)) = self.masses.iter().enumerate().find(|(_, m)| m.0 > 0.0) {
                return Err(FlexlabError::invalid(
                    format!("segments[{i}].flexure.{}", m.1),
                    MASSLESS_EXACT,
                ));
            }
            return Ok(empty(
                "converged",
                "the exact model's flexures are massless and a chain has no other mass: no modes (use scm or fem with a flexure mass)".into(),
            ));
        };
        let warm = warm.filter(|w| w.len() == d.dofs() * self.chain.flexures().len());
        let sol = self.chain.solve(ChainModel::Discretised(d), warm);
        if !sol.converged {
            return Ok(empty(
                "not_converged",
                sol.message
                    .unwrap_or_else(|| "no equilibrium to vibrate about".into()),
            ));
        }
        let out = chain_modes(&self.chain, d, &sol.state, &mu, c);
        let message = out
            .message
            .or_else(|| (!sol.stable).then(|| "the equilibrium is unstable".to_string()));
        Ok(ModesResult {
            status: "converged",
            message,
            stable: sol.stable,
            frequencies: out.modes.iter().map(|m| m.frequency).collect(),
            modes: out
                .modes
                .iter()
                .map(|m| ModeResult {
                    frequency: m.frequency,
                    shape: ModeShape {
                        bodies: Vec::new(),
                        segments: shapes(&m.segments),
                        flexures: Vec::new(),
                    },
                })
                .collect(),
        })
    }
}
