//! `modes(scenario, {count})` in the JS API's format: the natural frequencies and mode shapes
//! of a mechanism about the equilibrium `solve` finds ([`crate::analysis::modes`]: rigid
//! bodies with `mass`, `inertia`, `com`; massless flexures).

use serde::{Deserialize, Serialize};

use super::mechanism::ValidatedMechanism;
use crate::analysis::modes::modes;
use crate::error::FlexlabError;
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
    /// Each body's motion, scaled so the largest component (angles times the longest
    /// flexure's length) is 1.
    pub bodies: Vec<BodyMotion>,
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
    /// (warm-started from `warm`).
    pub fn modes(
        &self,
        options: &ModesOptions,
        warm: Option<&[f64]>,
    ) -> Result<ModesResult, FlexlabError> {
        let c = options.count;
        if !(c.is_finite() && c >= 1.0 && c <= MAX_MODES as f64 && c.fract() == 0.0) {
            return Err(FlexlabError::invalid(
                "options.count",
                format!("must be an integer in 1..={MAX_MODES}, got {c}"),
            ));
        }
        let m = self.mechanism();
        let sol = graph::solve(m, &self.model(), warm);
        let length = m
            .flexures
            .iter()
            .map(|f| f.flexure.length())
            .fold(0.0, f64::max);
        let out = modes(&sol, &self.inertia, c as usize, length);
        let mut message = out.message;
        if let Some(s) = sol.message.as_deref().filter(|_| !sol.converged) {
            message = Some(s.to_string());
        }
        if let Some(i) = self.flexure_with_density() {
            let note = format!(
                "flexures[{i}].material.density: the flexures are massless here (quasi-static, as paper 002's rig); only the bodies' inertia vibrates"
            );
            message = Some(match message {
                Some(m) => format!("{m}; {note}"),
                None => note,
            });
        }
        Ok(ModesResult {
            status: if sol.converged {
                "converged"
            } else {
                "not_converged"
            },
            message,
            stable: sol.converged && sol.stable,
            frequencies: out.modes.iter().map(|m| m.frequency).collect(),
            modes: out
                .modes
                .iter()
                .map(|m| ModeResult {
                    frequency: m.frequency,
                    shape: ModeShape {
                        bodies: m
                            .bodies
                            .iter()
                            .map(|b| BodyMotion {
                                x: b[0],
                                y: b[1],
                                angle: b[2],
                            })
                            .collect(),
                    },
                })
                .collect(),
        })
    }
}
