//! A single flexure bent by a lead-screw actuator through a linkage (paper 002, Section 3a,
//! Fig. 5b, eqs 3.6–3.8): the relations between actuator force F_A, rod extension l₀ and tip
//! angle θ_f (the model curves of Fig. 7).
//!
//! Two posings, cross-checked in the tests:
//! * **By force** (the paper's): F_A given; the flexure BVP (3.4–3.5) with the tip wrench of
//!   the linkage (3.6–3.7) and the closure (3.8) as boundary conditions, the rod extension l₀
//!   and link angle φ as unknown parameters, solved by 3-stage Lobatto IIIa collocation
//!   ([`crate::math::bvp`]).
//! * **By extension**: l₀ given; the exact flexure with the link as a constraint of fixed
//!   length, solved by the constrained exact-chain Newton of `crate::mechanism::system`, which returns
//!   F_A as the link's force.
//!
//! Geometry as in [`crate::rig`] (one flexure, its clamp l_p, link l₁, l₂, l_v, rod offset κ);
//! no gravity. The rod offset defaults to κ = −161.5 mm, so that θ_f = 0 at l₀ = 111.6 mm as
//! in Fig. 6a (the single-flexure rig's κ is not given in the text).

use serde::{Deserialize, Serialize};

use crate::error::FlexlabError;
use crate::flexure::Flexure;
use crate::math::bvp::{guess_from_fn, solve_bvp, BvpOptions, BvpProblem};
use crate::math::jet::{Jet, PoseJet};
use crate::math::pose::Pose;
use crate::mechanism::chain::{Chain, Link, PointRef};
use crate::mechanism::system::{self, Problem, Terms};

/// The linkage rig of Fig. 5 (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(default)]
pub struct LinkageParams {
    /// Flexure length (m).
    pub flexure_length: f64,
    /// Flexure E I (N m²).
    pub flexure_ei: f64,
    /// Flexure clamp length l_p (m).
    pub clamp: f64,
    /// Link length l₁ (m).
    pub link: f64,
    /// l₂ (m).
    pub l2: f64,
    /// l_v (m).
    pub lv: f64,
    /// Rod offset κ (m).
    pub rod_offset: f64,
}

impl Default for LinkageParams {
    fn default() -> Self {
        Self {
            flexure_length: 0.030,
            flexure_ei: 193e9 * 1.6e-13,
            clamp: 0.0346,
            link: 0.093,
            l2: 0.0215,
            lv: 0.073,
            rod_offset: 0.030 + 0.0346 - 0.0215 - 0.093 - 0.1116,
        }
    }
}

/// A state of the linkage rig.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct LinkageState {
    /// Rod extension l₀ (m).
    pub extension: f64,
    /// Actuator force F_A (N), pushing positive.
    pub force: f64,
    /// Flexure tip angle θ_f (rad).
    pub tip_angle: f64,
    /// Link angle φ (rad).
    pub link_angle: f64,
}

/// The linkage rig.
#[derive(Debug, Clone)]
pub struct Linkage {
    p: LinkageParams,
    flexure: Flexure,
    chain: Chain,
}

impl Linkage {
    /// Validate and build.
    pub fn new(p: LinkageParams) -> Result<Self, FlexlabError> {
        let flexure = Flexure::new(p.flexure_length, p.flexure_ei)?;
        for (name, v) in [
            ("link", p.link),
            ("clamp", p.clamp),
            ("l2", p.l2),
            ("lv", p.lv),
            ("rod_offset", p.rod_offset),
        ] {
            if !v.is_finite() {
                return Err(FlexlabError::invalid(
                    format!("params.{name}"),
                    format!("must be finite, got {v}"),
                ));
            }
        }
        let chain = Chain {
            base: Pose::default(),
            links: vec![
                Link::Flexure(flexure),
                Link::Rigid {
                    length: p.clamp,
                    angle: 0.0,
                },
            ],
            loads: Vec::new(),
            tendon: None,
            probes: Vec::new(),
            weight: None,
        };
        Ok(Self { p, flexure, chain })
    }

    /// The rod extension with the flexure straight and unloaded.
    pub fn nominal_extension(&self) -> f64 {
        let p = &self.p;
        p.flexure_length + p.clamp - p.l2 - p.link - p.rod_offset
    }

    /// State for a given actuator force, by collocation (the paper's posing), from a guess
    /// of the state (e.g. the previous point of a curve).
    pub fn by_force(&self, force: f64, guess: &LinkageState) -> Option<LinkageState> {
        let (l, ei) = (self.flexure.length(), self.flexure.ei());
        let pb = ForcePosed {
            p: self.p,
            fa: force * l * l / ei,
            l,
        };
        let x: Vec<f64> = (0..=20).map(|i| i as f64 / 20.0).collect();
        let th = guess.tip_angle;
        let y = guess_from_fn(&x, |s| {
            vec![
                th * s,
                th,
                s * (th * 0.5 * s).cos(),
                s * (th * 0.5 * s).sin(),
            ]
        });
        let opts = BvpOptions {
            tol: 1e-9,
            bc_tol: 1e-12,
            ..BvpOptions::default()
        };
        let sol = solve_bvp(&pb, &x, &y, &[guess.extension / l, guess.link_angle], &opts);
        if !sol.converged() {
            return None;
        }
        let end = sol.sample(1.0);
        Some(LinkageState {
            extension: sol.p[0] * l,
            force,
            tip_angle: end[0],
            link_angle: sol.p[1],
        })
    }

    /// State for a given rod extension, by the constrained exact solver (warm-started from the
    /// previous unknowns, updated in place).
    pub fn by_extension(&self, extension: f64, warm: &mut Vec<f64>) -> Option<LinkageState> {
        let pb = ExtensionPosed {
            linkage: self,
            extension,
        };
        let sol = system::solve(&pb, warm, 1e-11, 40)?;
        *warm = sol.y.clone();
        // Force on P from the multiplier μ of |P − R|² − l₁²: 2μ(P − R); F_A is minus its x part.
        let frames: Vec<PoseJet> = sol
            .ends
            .iter()
            .map(|e| PoseJet::constant(e[0], e[1], e[2], 0))
            .collect();
        let (px, py) = self.chain.point(&frames, &self.attachment(), 0);
        let r = self.rod_end(extension);
        let mu = sol.y[3];
        let force = -2.0 * mu * (px.v - r[0]);
        let phi = (py.v - r[1]).atan2(px.v - r[0]);
        Some(LinkageState {
            extension,
            force,
            tip_angle: sol.tips[0][2],
            link_angle: phi,
        })
    }

    fn attachment(&self) -> PointRef {
        PointRef {
            segment: 1,
            at: [-self.p.l2, -self.p.lv],
        }
    }

    fn rod_end(&self, extension: f64) -> [f64; 2] {
        [self.p.rod_offset + extension, -self.p.lv]
    }

    /// The curves of Fig. 7: states for rod extensions from `from` to `to` (m) in `n` steps,
    /// by extension (continuation from the straight state).
    pub fn curve(&self, from: f64, to: f64, n: usize) -> Vec<LinkageState> {
        let nom = self.nominal_extension();
        let mut warm = vec![0.0; 4];
        let mut out = Vec::new();
        // Walk from the nominal extension to each end, so every point is warm-started.
        let n = n.max(2);
        let pts: Vec<f64> = (0..=n)
            .map(|i| from + (to - from) * i as f64 / n as f64)
            .collect();
        let split = pts.iter().position(|&e| e >= nom).unwrap_or(pts.len());
        let mut up: Vec<LinkageState> = Vec::new();
        let mut w = warm.clone();
        for &e in &pts[split..] {
            if let Some(s) = self.walk(nom, e, &mut w) {
                up.push(s);
            }
        }
        let mut down: Vec<LinkageState> = Vec::new();
        for &e in pts[..split].iter().rev() {
            if let Some(s) = self.walk(nom, e, &mut warm) {
                down.push(s);
            }
        }
        down.reverse();
        out.extend(down);
        out.extend(up);
        out
    }

    /// Reach extension `e` from the current warm state (or from the straight state at the
    /// nominal extension) in small steps.
    fn walk(&self, nominal: f64, e: f64, warm: &mut Vec<f64>) -> Option<LinkageState> {
        if let Some(s) = self.by_extension(e, &mut warm.clone()) {
            let _ = self.by_extension(e, warm);
            return Some(s);
        }
        *warm = vec![0.0; 4];
        let steps = 20;
        let mut last = None;
        for i in 1..=steps {
            let x = nominal + (e - nominal) * i as f64 / steps as f64;
            last = self.by_extension(x, warm);
            last?;
        }
        last
    }
}

struct ExtensionPosed<'a> {
    linkage: &'a Linkage,
    extension: f64,
}

impl Problem for ExtensionPosed<'_> {
    fn chain(&self) -> &Chain {
        &self.linkage.chain
    }
    fn terms(&self, frames: &[PoseJet], _xi: &[Jet], n: usize) -> Terms {
        let (px, py) = self
            .linkage
            .chain
            .point(frames, &self.linkage.attachment(), n);
        let r = self.linkage.rod_end(self.extension);
        let dx = px.offset(-r[0]);
        let dy = py.offset(-r[1]);
        let c = dx
            .mul(&dx)
            .add(&dy.mul(&dy))
            .offset(-self.linkage.p.link.powi(2));
        Terms {
            potential: Jet::constant(0.0, n),
            constraints: vec![c],
            equations: Vec::new(),
        }
    }
    fn constraint_scale(&self, _i: usize) -> f64 {
        self.linkage.p.link.powi(2)
    }
}

/// The paper's BVP (3.4–3.8), non-dimensional (lengths / L, force × L²/EI); state
/// (θ, κ, x, y), parameters (l₀/L, φ).
struct ForcePosed {
    p: LinkageParams,
    fa: f64,
    l: f64,
}

impl BvpProblem for ForcePosed {
    fn n(&self) -> usize {
        4
    }
    fn k(&self) -> usize {
        2
    }
    fn rhs(&self, _s: f64, y: &[f64], p: &[f64], d: &mut [f64]) {
        let (fx, fy) = (self.fa, self.fa * p[1].tan());
        let (s, c) = y[0].sin_cos();
        d[0] = y[1];
        d[1] = fx * s - fy * c;
        d[2] = c;
        d[3] = s;
    }
    fn bc(&self, ya: &[f64], yb: &[f64], p: &[f64], r: &mut [f64]) {
        let l = self.l;
        let (lp, l1, l2, lv, kap) = (
            self.p.clamp / l,
            self.p.link / l,
            self.p.l2 / l,
            self.p.lv / l,
            self.p.rod_offset / l,
        );
        let (th, phi) = (yb[0], p[1]);
        // Eqs 3.6–3.7: the linkage's wrench on the flexure tip.
        let (fnn, fm) = (self.fa, self.fa * phi.tan());
        let mc = self.fa * (l2 * (th - phi).sin() + lv * (th - phi).cos()) / phi.cos();
        let m = mc + fm * lp * th.cos() - fnn * lp * th.sin();
        r[0] = ya[0];
        r[1] = ya[2];
        r[2] = ya[3];
        r[3] = yb[1] - m;
        // Eq. 3.8: closure of the linkage.
        r[4] = p[0] + kap + l1 * phi.cos() - (yb[2] + (lp - l2) * th.cos() + lv * th.sin());
        r[5] = l1 * phi.sin() + lv * th.cos() - (yb[3] + (lp - l2) * th.sin() + lv);
    }
}
