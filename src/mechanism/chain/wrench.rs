//! Wrench mode, for loads beyond what simple shooting resolves: each flexure's parameters are
//! its tip wrench and it is solved by multiple shooting under it, its nodes carried with the
//! chain's state.

use nalgebra::Matrix3;

use super::kinematics::FlexureLinearisation;
use super::Chain;
use crate::flexure::load::TipLoad;
use crate::flexure::Flexure;
use crate::models::elastica::multishoot;
use crate::models::elastica::{ExactElastica, Shot};

impl Chain {
    /// Wrench mode: each flexure's tip force bound (Σ|load forces| + tension × route points,
    /// non-dimensional) exceeds what simple shooting resolves
    /// ([`crate::models::elastica::CLOSED_SINGLE_MAX_FORCE`]); then each flexure is solved by
    /// multiple shooting under its tip wrench, with these segment counts.
    pub(super) fn node_counts(&self) -> Option<Vec<usize>> {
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
        bounds
            .iter()
            .any(|&b| b > crate::models::elastica::CLOSED_SINGLE_MAX_FORCE)
            .then(|| {
                bounds
                    .iter()
                    .map(|&b| multishoot::segment_count(&[TipLoad::at_tip(b, 0.0, 0.0)]).max(2))
                    .collect()
            })
    }

    /// Wrench mode: multiple-shooting nodes for wrenches p, each flexure solved cold under
    /// its own tip wrench (the load path from rest); empty in shooting mode.
    pub(super) fn wrench_nodes(&self, p: &[f64]) -> Option<Vec<Vec<f64>>> {
        let Some(counts) = self.node_counts() else {
            return Some(Vec::new());
        };
        let unit = Flexure::new(1.0, 1.0).ok()?;
        counts
            .iter()
            .enumerate()
            .map(|(e, &m)| {
                let load = [TipLoad::at_tip(p[3 * e], p[3 * e + 1], p[3 * e + 2])];
                let eq = ExactElastica.multiple_shooting(&unit, &load, None);
                (eq.status == crate::models::model::Status::Converged)
                    .then(|| multishoot::resample(&eq.state, m))
            })
            .collect()
    }

    /// Wrench mode at rest: straight flexures.
    pub(super) fn rest_nodes(&self) -> Vec<Vec<f64>> {
        self.node_counts()
            .map(|c| c.iter().map(|&m| vec![0.0; 2 * m - 1]).collect())
            .unwrap_or_default()
    }
}

/// One flexure under its tip wrench p = (fx, fy, m) (non-dimensional, base frame) by multiple
/// shooting from the nodes `z0`: the nodes and the system.
pub(super) fn wrench_flexure(
    z0: &[f64],
    p: [f64; 3],
    work: &mut usize,
) -> Option<(Vec<f64>, multishoot::System)> {
    let load = [TipLoad::at_tip(p[0], p[1], p[2])];
    let tol = 1e-11 * (1.0 + p[0].hypot(p[1]) + p[2].abs());
    let mut iters = 1;
    let out = multishoot::newton(z0, &load, tol, &mut iters);
    *work += iters * z0.len().div_ceil(2);
    out
}

/// The linearisation of a flexure solved under its tip wrench p (wrench mode): g, ∂g/∂p =
/// its tip compliance, w = p in user units; with a shot-like record of its tip, energy and
/// shape for drawing.
pub(super) fn linearise_wrench(
    f: &Flexure,
    sys: &multishoot::System,
    p: [f64; 3],
) -> Option<(FlexureLinearisation, Shot)> {
    let (l, fs, ms) = (f.length(), f.force_scale(), f.moment_scale());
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
        conjugate_free: sys.stable(),
        shape: sys.shape(),
        max_angle: 0.0,
    };
    Some((lin, shot))
}
