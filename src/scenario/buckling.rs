//! `buckling(scenario, {count})` in the JS API's format: the critical load factors of a
//! chain's loads (and tendon tension) about the equilibrium path from rest, with their modes
//! in the format of `modes` ([`crate::analysis::buckling`]).

use serde::{Deserialize, Serialize};

use super::modes::{ModeShape, MAX_MODES};
use super::{Shape, Validated};
use crate::analysis::buckling::chain_buckling;
use crate::error::FlexlabError;
use crate::mechanism::chain::Link;

/// Largest non-dimensional load scanned, λ·max(|F|L²/EI + |m|L/EI + T L²/EI) summed over the
/// loads (the range the models are validated over).
pub const MAX_LOAD: f64 = 1000.0;

/// Options of `buckling`.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BucklingOptions {
    /// How many of the lowest critical loads (1…64, default 3).
    #[serde(default = "three")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub count: f64,
}

fn three() -> f64 {
    3.0
}

impl Default for BucklingOptions {
    fn default() -> Self {
        Self { count: three() }
    }
}

/// One critical load.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BucklingMode {
    /// The critical load factor λ: the scenario's loads times λ buckle.
    pub factor: f64,
    /// The buckling mode (`segments` as in `modes`, largest |δp| = 1).
    pub shape: ModeShape,
}

/// The result of `buckling`.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BucklingResult {
    /// "converged" when the path from rest was followed to the last critical load asked for
    /// or to the end of the scanned range, else "not_converged".
    pub status: &'static str,
    /// What is worth saying (fewer critical loads than asked in the scanned range, …).
    pub message: Option<String>,
    /// The critical load factors, ascending.
    pub factors: Vec<f64>,
    /// The modes, in the same order.
    pub modes: Vec<BucklingMode>,
}

impl Validated {
    /// The lowest `options.count` critical load factors of the chain with this (discretised)
    /// model; the exact model is refused (field `model`).
    pub fn buckling(&self, options: &BucklingOptions) -> Result<BucklingResult, FlexlabError> {
        let c = options.count;
        if !(c.is_finite() && c >= 1.0 && c <= MAX_MODES as f64 && c.fract() == 0.0) {
            return Err(FlexlabError::invalid(
                "options.count",
                format!("must be an integer in 1..={MAX_MODES}, got {c}"),
            ));
        }
        let Some(d) = self.model.discretisation() else {
            return Err(FlexlabError::invalid(
                "model",
                "buckling needs a discretised model (scm, cc, fem, prb, prb3r): the exact model's is not built yet",
            ));
        };
        let size = self.load_measure();
        if size <= 0.0 {
            return Ok(BucklingResult {
                status: "converged",
                message: Some("no load: nothing to scale".into()),
                factors: Vec::new(),
                modes: Vec::new(),
            });
        }
        let out = chain_buckling(&self.chain, d, c as usize, MAX_LOAD / size);
        let lost = out.message.as_deref().is_some_and(|m| m.contains("lost"));
        Ok(BucklingResult {
            status: if lost { "not_converged" } else { "converged" },
            message: out.message,
            factors: out.critical.iter().map(|k| k.lambda).collect(),
            modes: out
                .critical
                .iter()
                .map(|k| BucklingMode {
                    factor: k.lambda,
                    shape: ModeShape {
                        bodies: Vec::new(),
                        segments: k
                            .segments
                            .iter()
                            .map(|pts| Shape {
                                x: pts.iter().map(|p| p[0]).collect(),
                                y: pts.iter().map(|p| p[1]).collect(),
                            })
                            .collect(),
                        flexures: Vec::new(),
                    },
                })
                .collect(),
        })
    }

    /// Σ over loads of |F| L²/EI + |m| L/EI, plus the tendon's T L²/EI, with L the longest
    /// flexure and EI the softest (non-dimensional load size at λ = 1).
    fn load_measure(&self) -> f64 {
        let flexures: Vec<_> = self
            .chain
            .links
            .iter()
            .filter_map(|l| match l {
                Link::Flexure(f) => Some((f.length(), f.ei())),
                _ => None,
            })
            .collect();
        let l = flexures.iter().map(|f| f.0).fold(0.0, f64::max);
        let ei = flexures.iter().map(|f| f.1).fold(f64::INFINITY, f64::min);
        if !(l > 0.0 && ei.is_finite() && ei > 0.0) {
            return 0.0;
        }
        let loads: f64 = self
            .loads
            .iter()
            .map(|p| p.force[0].hypot(p.force[1]) * l * l / ei + p.moment.abs() * l / ei)
            .sum();
        let tension = self.chain.tendon.as_ref().map_or(0.0, |t| t.tension);
        loads + tension * l * l / ei
    }
}
