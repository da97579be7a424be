//! The exact chain's flexures in wrench mode: each flexure's parameters are its tip wrench
//! (fx, fy, m) and it is solved under it by the single-flexure machinery — simple shooting
//! on κ₀ (in closed form where it applies) up to
//! [`crate::models::elastica::CLOSED_SINGLE_MAX_FORCE`], multiple shooting beyond — its
//! nodes (κ₀ alone, or the multiple-shooting unknowns) carried with the chain's state. The
//! chain's Newton then solves w + ∂Φ/∂g(g(w)) = 0, whose Jacobian diag(scales) + ∇²Φ C
//! (C the flexures' tip compliances) stays well conditioned under any load, where the
//! shooting parameters' does not (∂κ(1)/∂κ₀ grows like e^√|F|).

use nalgebra::Matrix3;

use super::kinematics::FlexureLinearisation;
use super::Chain;
use crate::flexure::load::TipLoad;
use crate::flexure::Flexure;
use crate::models::elastica::multishoot;
use crate::models::elastica::{ExactElastica, Root, Shot};
use crate::models::model::FlexureModel;

/// One flexure solved under its tip wrench: by simple shooting (a root of the shooting
/// residual in κ₀) or by multiple shooting.
#[derive(Clone)]
pub(super) enum FlexureSystem {
    /// Simple shooting, tip load without offset (geometric stiffness G = 0).
    Single(Root),
    /// Multiple shooting.
    Multi(multishoot::System),
}

impl FlexureSystem {
    /// No conjugate point with the tip pose held (h > 0 on (0, 1]).
    pub(super) fn conjugate_free(&self) -> bool {
        match self {
            FlexureSystem::Single(r) => r.shot.conjugate_free,
            FlexureSystem::Multi(s) => s.conjugate_free(),
        }
    }
}

/// A discretised model's equilibrium shape of one flexure, seeding its exact solve
/// ([`Chain::seed_nodes`]).
pub(super) struct FlexureSeed {
    /// Base curvature κ(0)·L.
    pub(super) kappa0: f64,
    /// Tip angle (rad).
    pub(super) tip_angle: f64,
    /// Multiple-shooting nodes of the model's shape ([`nodes_from_curvature`]), for a
    /// flexure solved by multiple shooting whose model has a curvature field.
    pub(super) nodes: Option<Vec<f64>>,
}

/// Multiple-shooting nodes (κ₀, then θₖ, κₖ at s = k/m, k = 1 … m − 1; non-dimensional) of
/// a centre line with curvature field κ(s)·L, s/L ∈ [0, 1]: θ by Simpson's rule on 16
/// intervals per segment (exact for the smooth-curvature model's polynomials up to cubic
/// per interval); `None` where κ is not given or not finite.
pub(super) fn nodes_from_curvature(
    kappa: impl Fn(f64) -> Option<f64>,
    m: usize,
) -> Option<Vec<f64>> {
    const SUB: usize = 16;
    let mut z = vec![kappa(0.0)?];
    let mut theta = 0.0;
    let h = 1.0 / (m * SUB) as f64;
    for k in 1..m {
        for j in 0..SUB {
            let s0 = ((k - 1) * SUB + j) as f64 * h;
            theta += h / 6.0 * (kappa(s0)? + 4.0 * kappa(s0 + 0.5 * h)? + kappa(s0 + h)?);
        }
        z.push(theta);
        z.push(kappa(k as f64 / m as f64)?);
    }
    z.iter().all(|v| v.is_finite()).then_some(z)
}

impl Chain {
    /// Nodes per flexure: 1 (κ₀, simple shooting) where its tip force bound (Σ|load forces| +
    /// tension × route points, non-dimensional) is within
    /// [`crate::models::elastica::CLOSED_SINGLE_MAX_FORCE`], else 2m − 1 for m ≥ 2
    /// multiple-shooting segments ([`multishoot::segment_count`]); as segment counts m (1 for
    /// simple shooting).
    pub(super) fn node_counts(&self) -> Vec<usize> {
        let total: f64 = self
            .loads
            .iter()
            .map(|l| l.force[0].hypot(l.force[1]))
            .sum::<f64>()
            + self
                .tendon
                .as_ref()
                .map_or(0.0, |t| t.tension * t.route.len() as f64);
        let bounds: Vec<f64> = self
            .flexures()
            .iter()
            .map(|(_, f)| total / f.force_scale())
            .collect();
        let single = crate::models::elastica::CLOSED_FORM;
        bounds
            .iter()
            .map(|&b| {
                if single && b <= crate::models::elastica::CLOSED_SINGLE_MAX_FORCE {
                    1
                } else {
                    multishoot::segment_count(&[TipLoad::at_tip(b, 0.0, 0.0)]).max(2)
                }
            })
            .collect()
    }

    /// Nodes for wrenches p, each flexure solved cold under its own tip wrench (the single
    /// flexure's load path from rest, [`flexure_nodes`]).
    pub(super) fn wrench_nodes(&self, p: &[f64], work: &mut usize) -> Option<Vec<Vec<f64>>> {
        (self.node_counts().iter().enumerate())
            .map(|(e, &m)| flexure_nodes(m, [p[3 * e], p[3 * e + 1], p[3 * e + 2]], None, work))
            .collect()
    }

    /// Nodes for a discretised seed: each flexure under the tip force of p, its base
    /// curvature found by Newton from the model's `seeds[e].kappa0` so that its tip angle is
    /// the model's `seeds[e].tip_angle`, and the tip moment of p replaced by the one it then
    /// carries. The tip angle, not the tip moment: under a large force pulling the flexure
    /// straight, equilibria with nearly the same tip moment lie within e^−√|F| in κ₀ of each
    /// other, but their tip angles differ. With `shapes`, flexures solved by multiple
    /// shooting take the model's own shape as nodes (`seeds[e].nodes`: a cold solve under
    /// the wrench can land on another branch, wound turns away); the others get
    /// [`flexure_nodes`] from the model's κ₀. `work` counts the shots and integrations.
    pub(super) fn seed_nodes(
        &self,
        p: &mut [f64],
        seeds: &[FlexureSeed],
        shapes: bool,
        work: &mut usize,
    ) -> Option<Vec<Vec<f64>>> {
        let counts = self.node_counts();
        let mut out = Vec::with_capacity(counts.len());
        for (e, &m) in counts.iter().enumerate() {
            let (a, b) = (p[3 * e], p[3 * e + 1]);
            if m > 1 && shapes {
                if let Some(z) = seeds[e].nodes.as_ref().filter(|z| z.len() == 2 * m - 1) {
                    out.push(z.clone());
                    continue;
                }
            }
            // Simple shooting only: partial shots for multiple-shooting nodes would integrate
            // from the base, amplifying κ₀'s rounding by e^√|F| where the closed form does
            // not apply.
            let matched = (m == 1)
                .then(|| kappa0_for_tip_angle(seeds[e].kappa0, a, b, seeds[e].tip_angle))
                .flatten()
                .and_then(|k| {
                    let end = crate::models::elastica::shoot(k, a, b, false).ok()?;
                    end.kappa().is_finite().then_some((end.kappa(), vec![k]))
                });
            match matched {
                Some((mu, z)) => {
                    p[3 * e + 2] = mu;
                    out.push(z);
                }
                None => {
                    let pe = [a, b, p[3 * e + 2]];
                    out.push(flexure_nodes(m, pe, Some(seeds[e].kappa0), work)?);
                }
            }
        }
        Some(out)
    }

    /// Nodes at rest: straight flexures.
    pub(super) fn rest_nodes(&self) -> Vec<Vec<f64>> {
        self.node_counts()
            .iter()
            .map(|&m| vec![0.0; 2 * m - 1])
            .collect()
    }
}

/// Nodes of one flexure (`m` segments; 1: simple shooting) under its tip wrench p
/// (non-dimensional): by simple shooting, κ₀ by Newton from `kappa0` when given (nearest it,
/// stable or not); else cold, the single flexure's load path from rest. `work` counts its
/// iterations.
fn flexure_nodes(m: usize, p: [f64; 3], kappa0: Option<f64>, work: &mut usize) -> Option<Vec<f64>> {
    let [fx, fy, mu] = p;
    if m == 1 {
        if let Some(k) =
            kappa0.and_then(|k| crate::models::elastica::kappa0_for_tip_moment(k, fx, fy, mu))
        {
            return Some(vec![k]);
        }
    }
    let unit = Flexure::new(1.0, 1.0).ok()?;
    let load = [TipLoad::at_tip(fx, fy, mu)];
    let eq = if m == 1 {
        ExactElastica.equilibrium(&unit, &load, None)
    } else {
        ExactElastica.multiple_shooting(&unit, &load, None)
    };
    *work += eq.iterations;
    (eq.status == crate::models::model::Status::Converged && !eq.state.is_empty()).then(|| {
        if m == 1 {
            vec![eq.state[0]]
        } else {
            multishoot::resample(&eq.state, m)
        }
    })
}

/// One flexure under its tip wrench p = (fx, fy, m) (non-dimensional, base frame) from the
/// nodes `z0`: Newton on κ₀ by simple shooting (one node) or multiple shooting; the nodes
/// and the system. `work` counts shots, or segment integrations.
pub(super) fn wrench_flexure(
    z0: &[f64],
    p: [f64; 3],
    work: &mut usize,
) -> Option<(Vec<f64>, FlexureSystem)> {
    let load = [TipLoad::at_tip(p[0], p[1], p[2])];
    if z0.len() == 1 {
        let mut shots = 0;
        let root = crate::models::elastica::newton_by(z0[0], &load, &mut shots, |k, a, b| {
            crate::models::elastica::shoot(k, a, b, false).ok()
        });
        *work += shots;
        let root = root?;
        return Some((vec![root.kappa0], FlexureSystem::Single(root)));
    }
    let tol = 1e-11 * (1.0 + p[0].hypot(p[1]) + p[2].abs());
    let mut iters = 1;
    let out = multishoot::newton(z0, &load, tol, &mut iters);
    *work += iters * z0.len().div_ceil(2);
    out.map(|(z, s)| (z, FlexureSystem::Multi(s)))
}

/// The linearisation of a flexure solved under its tip wrench p: g, ∂g/∂p = its tip
/// compliance, w = p in user units; with a shot-like record of its tip and energy (and, by
/// multiple shooting, its shape; by simple shooting the shape is added to the solution
/// only, [`shape_single`]).
pub(super) fn linearise_wrench(
    f: &Flexure,
    sys: &FlexureSystem,
    p: [f64; 3],
) -> Option<(FlexureLinearisation, Shot)> {
    let (l, fs, ms) = (f.length(), f.force_scale(), f.moment_scale());
    let sys = match sys {
        FlexureSystem::Multi(s) => s,
        FlexureSystem::Single(root) => {
            let s = &root.shot;
            // Tip load without offset: G = 0.
            let c = crate::models::elastica::tip_compliance(s, root.dr, 0.0);
            let lin = FlexureLinearisation {
                g: [l * s.y[2], l * s.y[3], s.y[0]],
                jp: Matrix3::from_fn(|i, j| if i < 2 { l * c[(i, j)] } else { c[(i, j)] }),
                w: [p[0] * fs, p[1] * fs, p[2] * ms],
                dwdp: Matrix3::new(fs, 0.0, 0.0, 0.0, fs, 0.0, 0.0, 0.0, ms),
            };
            return lin.jp.iter().all(|v| v.is_finite()).then(|| {
                (
                    lin,
                    Shot {
                        shape: Vec::new(),
                        ..s.clone()
                    },
                )
            });
        }
    };
    let t = sys.tip();
    let c = sys.tip_compliance()?;
    let lin = FlexureLinearisation {
        g: [l * t[0], l * t[1], t[2]],
        jp: Matrix3::from_fn(|i, j| if i < 2 { l * c[(i, j)] } else { c[(i, j)] }),
        w: [p[0] * fs, p[1] * fs, p[2] * ms],
        dwdp: Matrix3::new(fs, 0.0, 0.0, 0.0, fs, 0.0, 0.0, 0.0, ms),
    };
    let mut y = [0.0; 17];
    y[0] = t[2];
    y[1] = p[2];
    y[2] = t[0];
    y[3] = t[1];
    y[4] = sys.energy();
    let shot = Shot {
        y,
        conjugate_free: sys.conjugate_free(),
        shape: sys.shape(),
        max_angle: 0.0,
    };
    Some((lin, shot))
}

/// The centre line (non-dimensional) of a flexure solved by simple shooting with base
/// curvature κ₀ under tip force (a, b): in closed form where it applies, else a recorded
/// shot.
pub(super) fn shape_single(kappa0: f64, a: f64, b: f64) -> Vec<[f64; 2]> {
    let closed = crate::models::elastica::CLOSED_FORM
        .then(|| crate::models::elastica::closed::shape_closed(kappa0, a, b))
        .flatten();
    closed.unwrap_or_else(|| {
        crate::models::elastica::shoot(kappa0, a, b, true)
            .map(|s| s.shape)
            .unwrap_or_default()
    })
}

/// The base curvature nearest `k0` of the elastica under tip force (a, b)
/// (non-dimensional) whose tip angle is `theta1`: bracketed from `k0` outward (steps
/// doubling from 1 % of 1 + |k0|, within the first-integral bound), then safeguarded Newton
/// (θ(1) can saturate within e^−√|F| of the separatrix, where plain Newton overshoots);
/// `None` when no bracket is found.
fn kappa0_for_tip_angle(k0: f64, a: f64, b: f64, theta1: f64) -> Option<f64> {
    let bound = crate::models::elastica::kappa_bound(&[TipLoad::at_tip(a, b, 0.0)]);
    let eval = |k: f64| {
        let s = crate::models::elastica::shoot(k, a, b, false).ok()?;
        let r = s.angle() - theta1;
        r.is_finite().then_some((r, s.d(0, 0)))
    };
    let (r0, d0) = eval(k0)?;
    if r0 == 0.0 {
        return Some(k0);
    }
    // Toward the target along the slope (θ(1) rises with κ₀ where h(1) > 0).
    let dir = if (r0 > 0.0) == (d0 > 0.0) { -1.0 } else { 1.0 };
    let (mut lo, mut rlo) = (k0, r0);
    let mut step = 0.01 * (1.0 + k0.abs());
    let mut hi = None;
    for _ in 0..40 {
        let k = lo + dir * step;
        if k.abs() > bound + step {
            break;
        }
        let (r, _) = eval(k)?;
        if (r > 0.0) != (rlo > 0.0) {
            hi = Some(k);
            break;
        }
        (lo, rlo) = (k, r);
        step *= 2.0;
    }
    let mut hi = hi?;
    let mut k = 0.5 * (lo + hi);
    for _ in 0..100 {
        let (r, d) = eval(k)?;
        if r.abs() <= 1e-13 || (hi - lo).abs() <= 1e-15 * (1.0 + k.abs()) {
            return Some(k);
        }
        if (r > 0.0) == (rlo > 0.0) {
            (lo, rlo) = (k, r);
        } else {
            hi = k;
        }
        let kn = k - r / d;
        let (x, y) = if lo < hi { (lo, hi) } else { (hi, lo) };
        k = if d != 0.0 && kn > x && kn < y {
            kn
        } else {
            0.5 * (lo + hi)
        };
    }
    None
}

#[cfg(test)]
mod tests {
    use super::nodes_from_curvature;

    /// Nodes of κ(s) = 1 + 2s − 3s² (θ = s + s² − s³): κ₀, then θ and κ at k/m.
    #[test]
    fn nodes_integrate_the_curvature() {
        let z = nodes_from_curvature(|s| Some(1.0 + 2.0 * s - 3.0 * s * s), 4).unwrap();
        assert_eq!(z.len(), 7);
        assert_eq!(z[0], 1.0);
        for k in 1..4 {
            let s = k as f64 / 4.0;
            assert!((z[2 * k - 1] - (s + s * s - s * s * s)).abs() < 1e-14);
            assert!((z[2 * k] - (1.0 + 2.0 * s - 3.0 * s * s)).abs() < 1e-14);
        }
        assert!(nodes_from_curvature(|_| None, 4).is_none());
        assert!(nodes_from_curvature(|_| Some(f64::NAN), 4).is_none());
    }
}
