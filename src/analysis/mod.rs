//! Scenario-level analyses beyond one equilibrium: every shape under one load
//! ([`crate::analysis::shapes`]) and load paths ([`crate::analysis::paths`]), in the JS API's result format.

pub mod buckling;
pub mod chain_modes;
pub mod flexure_mass;
pub mod mechanism;
pub mod modes;
pub mod paths;
pub mod shapes;

use serde::{Deserialize, Serialize};

use crate::analysis::paths::{exact_path, PathPoint};
use crate::analysis::shapes::all_equilibria;
use crate::error::FlexlabError;
use crate::math::pose::Pose;
use crate::scenario::{ModelKind, Shape, Validated};

/// Options of [`equilibria`].
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct EquilibriaOptions {
    /// Keep shapes whose |θ(s)| stays below this (rad); default 2π.
    #[serde(default = "two_pi")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub max_angle: f64,
}

fn two_pi() -> f64 {
    2.0 * std::f64::consts::PI
}

impl Default for EquilibriaOptions {
    fn default() -> Self {
        Self {
            max_angle: two_pi(),
        }
    }
}

/// One of several shapes.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ShapeResult {
    /// Stable.
    pub stable: bool,
    /// Elastic energy.
    pub energy: f64,
    /// Tip pose (world).
    pub tip: Pose,
    /// Bending moment at the base.
    pub base_moment: f64,
    /// Largest |θ(s)| relative to the base tangent (rad).
    pub max_angle: f64,
    /// Centre line (world).
    pub shape: Shape,
}

/// Every equilibrium under the scenario's load.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct EquilibriaResult {
    /// The search is believed complete.
    pub complete: bool,
    /// A note, or null.
    pub message: Option<String>,
    /// The shapes, by increasing base moment.
    pub equilibria: Vec<ShapeResult>,
}

/// Every equilibrium of a single-flexure scenario (exact elastica) with |θ| ≤ max_angle.
pub fn equilibria(
    v: &Validated,
    opts: &EquilibriaOptions,
) -> Result<EquilibriaResult, FlexlabError> {
    if !v.is_single() {
        return Err(FlexlabError::invalid(
            "segments",
            "equilibria needs a single flexure and no tendon",
        ));
    }
    if !(opts.max_angle.is_finite() && opts.max_angle > 0.0) {
        return Err(FlexlabError::invalid(
            "options.max_angle",
            format!("must be a positive number, got {}", opts.max_angle),
        ));
    }
    let (flexure, start, loads) = v.single_frame();
    let search = all_equilibria(&flexure, &loads, opts.max_angle);
    let equilibria = search
        .equilibria
        .iter()
        .zip(&search.max_angles)
        .map(|(e, a)| {
            let mut shape = Shape::default();
            for p in &e.shape {
                let w = start.transform(*p);
                shape.x.push(w[0]);
                shape.y.push(w[1]);
            }
            ShapeResult {
                stable: e.stable,
                energy: e.energy,
                tip: start.compose(&e.tip),
                base_moment: e.base_moment,
                max_angle: *a,
                shape,
            }
        })
        .collect();
    Ok(EquilibriaResult {
        complete: search.complete,
        message: search.message,
        equilibria,
    })
}

/// Options of [`load_path`].
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PathOptions {
    /// Largest load factor λ (the scenario's loads and tension times λ); default 1.
    #[serde(default = "one")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub max: f64,
    /// Points per branch, about; default 60.
    #[serde(default = "sixty")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub steps: f64,
}

fn one() -> f64 {
    1.0
}
fn sixty() -> f64 {
    60.0
}

impl Default for PathOptions {
    fn default() -> Self {
        Self {
            max: 1.0,
            steps: 60.0,
        }
    }
}

/// A load-path point (world tip pose of the last segment).
#[derive(Debug, Clone, Copy, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PointResult {
    /// Load factor.
    pub lambda: f64,
    /// Tip x.
    pub x: f64,
    /// Tip y.
    pub y: f64,
    /// Tip angle.
    pub angle: f64,
    /// Stable.
    pub stable: bool,
}

/// A branch.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BranchResult {
    /// "primary" or "secondary".
    #[cfg_attr(feature = "ts", ts(type = r#""primary" | "secondary""#))]
    pub kind: &'static str,
    /// Points.
    pub points: Vec<PointResult>,
}

/// A load path.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PathResult {
    /// Model used.
    #[cfg_attr(feature = "ts", ts(as = "crate::scenario::ModelName"))]
    pub model: &'static str,
    /// "arclength" (exact, one flexure: folds passed, bifurcations switched) or "natural"
    /// (a warm-started solve at each λ, following the stable solution).
    #[cfg_attr(feature = "ts", ts(type = r#""arclength" | "natural""#))]
    pub method: &'static str,
    /// Branches.
    pub branches: Vec<BranchResult>,
    /// Bifurcation points.
    pub bifurcations: Vec<PointResult>,
    /// Fold points.
    pub folds: Vec<PointResult>,
    /// Where and why a natural path stopped early, when it did.
    pub message: Option<String>,
}

/// Consecutive failed steps after which a natural load path stops.
pub const PATH_FAILURES: usize = 3;

/// Trace the load path of a scenario: its loads (and tendon tension) times λ ∈ [0, max].
pub fn load_path(v: &Validated, opts: &PathOptions) -> Result<PathResult, FlexlabError> {
    if !(opts.max.is_finite() && opts.max > 0.0) {
        return Err(FlexlabError::invalid(
            "options.max",
            format!("must be a positive number, got {}", opts.max),
        ));
    }
    if !(opts.steps.is_finite() && (2.0..=2000.0).contains(&opts.steps)) {
        return Err(FlexlabError::invalid(
            "options.steps",
            format!("must be a number from 2 to 2000, got {}", opts.steps),
        ));
    }
    let steps = opts.steps as usize;
    if v.is_single() && v.model() == ModelKind::Exact {
        let (flexure, start, loads) = v.single_frame();
        let p = exact_path(&flexure, &loads, opts.max, steps);
        let conv = |q: &PathPoint| {
            let t = start.compose(&q.tip);
            PointResult {
                lambda: q.lambda,
                x: t.x,
                y: t.y,
                angle: t.angle,
                stable: q.stable,
            }
        };
        return Ok(PathResult {
            model: "exact",
            method: "arclength",
            branches: p
                .branches
                .iter()
                .map(|b| BranchResult {
                    kind: b.kind,
                    points: b.points.iter().map(conv).collect(),
                })
                .collect(),
            bifurcations: p.bifurcations.iter().map(conv).collect(),
            folds: p.folds.iter().map(conv).collect(),
            message: None,
        });
    }
    let mut warm: Option<Vec<f64>> = None;
    let mut points = Vec::with_capacity(steps + 1);
    let mut failures = 0;
    let mut message = None;
    for i in 0..=steps {
        let lambda = opts.max * i as f64 / steps as f64;
        let r = v.scaled(lambda).solve(warm.as_deref());
        if r.status != "converged" {
            failures += 1;
            if failures == PATH_FAILURES && i < steps {
                message = Some(format!(
                    "stopped at λ = {lambda:.4}: {PATH_FAILURES} steps in a row did not converge (last converged λ = {})",
                    points
                        .last()
                        .map_or("none".to_string(), |p: &PointResult| format!("{:.4}", p.lambda))
                ));
                break;
            }
        } else {
            failures = 0;
            warm = Some(r.state.q.clone());
            points.push(PointResult {
                lambda,
                x: r.tip.x,
                y: r.tip.y,
                angle: r.tip.angle,
                stable: r.stable,
            });
        }
    }
    Ok(PathResult {
        model: v.model().name(),
        method: "natural",
        branches: vec![BranchResult {
            kind: "primary",
            points,
        }],
        bifurcations: Vec::new(),
        folds: Vec::new(),
        message,
    })
}
