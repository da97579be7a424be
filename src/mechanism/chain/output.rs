//! A solved chain's outputs in world coordinates: segment start poses and centre lines, probe
//! and tip compliances, the tendon's path, the exact chain's [`ChainSolution`], the wrench
//! on every segment's end and the profiles (curvature, moment) along the flexures.

use nalgebra::{DMatrix, Matrix2, Matrix3};

use super::exact::ExactEval;
use super::{Chain, ChainModel, ChainSolution, Link, ProbeCompliance};
use crate::flexure::Flexure;
use crate::math::jet::PoseJet;
use crate::math::pose::{cross, Pose};
use crate::models::profile::{profile, Profile};

pub(super) fn value(p: &PoseJet) -> Pose {
    Pose::new(p.x.v, p.y.v, p.angle.v)
}

impl Chain {
    /// Start pose and world centre line of every segment, from the segments' end frames: a
    /// rigid link's centre line is its two ends; flexure e's is `unit_shape(e, flexure)` (its
    /// centre line in its base frame, in units of its length, called once per flexure in
    /// order) placed at the segment's start.
    pub(super) fn segment_shapes<S: AsRef<[[f64; 2]]>>(
        &self,
        frames: &[PoseJet],
        mut unit_shape: impl FnMut(usize, &Flexure) -> S,
    ) -> (Vec<Pose>, Vec<Vec<[f64; 2]>>) {
        let mut shapes = Vec::with_capacity(self.links.len());
        let mut starts = Vec::with_capacity(self.links.len());
        let mut e = 0;
        let mut start = self.base;
        for (i, l) in self.links.iter().enumerate() {
            let end = value(&frames[i]);
            let shape = match l {
                Link::Flexure(f) => {
                    let s = unit_shape(e, f);
                    e += 1;
                    s.as_ref()
                        .iter()
                        .map(|p| start.transform([p[0] * f.length(), p[1] * f.length()]))
                        .collect()
                }
                Link::Rigid { .. } => vec![[start.x, start.y], [end.x, end.y]],
            };
            shapes.push(shape);
            starts.push(start);
            start = end;
        }
        (starts, shapes)
    }

    pub(super) fn tendon_path(&self, frames: &[PoseJet]) -> Option<(Vec<[f64; 2]>, f64)> {
        self.tendon.as_ref()?;
        let pts = self.route_points(frames);
        let len = pts
            .windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .sum();
        Some((pts, len))
    }

    /// Every probe's position and 2×2 compliance, and the 3×3 compliance of the last segment's
    /// end frame, from `compliance`, which maps rows of ∂(point)/∂g (jets of dimension n) to
    /// J K⁻¹ Jᵀ for the model at hand.
    pub(super) fn compliances(
        &self,
        frames: &[PoseJet],
        n: usize,
        compliance: &dyn Fn(&[&[f64]]) -> DMatrix<f64>,
    ) -> (Vec<ProbeCompliance>, DMatrix<f64>) {
        let probes = self
            .probes
            .iter()
            .map(|p| {
                let (px, py) = self.point(frames, p, n);
                let c = compliance(&[px.grad(), py.grad()]);
                (
                    [px.v, py.v],
                    Matrix2::new(c[(0, 0)], c[(0, 1)], c[(1, 0)], c[(1, 1)]),
                )
            })
            .collect();
        let tip = frames.last().expect("a chain has segments");
        (
            probes,
            compliance(&[tip.x.grad(), tip.y.grad(), tip.angle.grad()]),
        )
    }

    pub(super) fn exact_solution(
        &self,
        p: &[f64],
        ev: Option<ExactEval>,
        converged: bool,
        stable: bool,
        message: Option<String>,
        iterations: usize,
    ) -> ChainSolution {
        let fl = self.flexures();
        let n = 3 * fl.len();
        let nan = Matrix2::from_element(f64::NAN);
        let Some(ev) = ev else {
            return ChainSolution {
                converged: false,
                stable: false,
                message,
                iterations,
                starts: vec![self.base; self.links.len()],
                ends: vec![self.base; self.links.len()],
                shapes: vec![Vec::new(); self.links.len()],
                energy: f64::NAN,
                base_moment: f64::NAN,
                probes: self.probes.iter().map(|_| ([f64::NAN; 2], nan)).collect(),
                tip_compliance: Matrix3::from_element(f64::NAN),
                tendon: None,
                state: p.to_vec(),
                profiles: Vec::new(),
            };
        };
        let mut blk_jp = DMatrix::zeros(n, n);
        for e in 0..fl.len() {
            blk_jp
                .fixed_view_mut::<3, 3>(3 * e, 3 * e)
                .copy_from(&ev.jp[e]);
        }
        let lu = ev.drdp.clone().lu();
        let compliance = |rows: &[&[f64]]| -> DMatrix<f64> {
            let j = DMatrix::from_fn(rows.len(), n, |r, c| rows[r][c]);
            match lu.solve(&j.transpose()) {
                Some(x) => &j * &blk_jp * x,
                None => DMatrix::from_element(rows.len(), rows.len(), f64::NAN),
            }
        };
        let frames = &ev.frames;
        let mut energy = 0.0;
        let (starts, shapes) = self.segment_shapes(frames, |e, f| {
            let shot = &ev.shots[e];
            energy += shot.y[4] * f.moment_scale();
            &shot.shape
        });
        let (probes, ct) = self.compliances(frames, n, &compliance);
        ChainSolution {
            converged,
            stable,
            message,
            iterations,
            starts,
            ends: frames.iter().map(value).collect(),
            shapes,
            energy,
            base_moment: fl
                .first()
                .map_or(0.0, |(_, f)| ev.base_kappa[0] * f.moment_scale()),
            probes,
            tip_compliance: Matrix3::from_fn(|i, j| ct[(i, j)]),
            tendon: self.tendon_path(frames),
            state: p.iter().chain(ev.nodes.iter().flatten()).copied().collect(),
            profiles: Vec::new(),
        }
    }
}

impl Chain {
    /// The wrench that everything beyond the end of each segment applies there, in world
    /// axes, moment about the segment's end point: the dead loads on segments from that one
    /// outward, and the tendon's pull T (û to the previous + û to the next route point) on
    /// its route points there. `ends` are the segments' end poses, `tendon` the route's world
    /// points. At equilibrium it is the tip wrench a flexure segment carries.
    pub fn end_wrenches(&self, ends: &[Pose], tendon: Option<&[[f64; 2]]>) -> Vec<[f64; 3]> {
        let frame = |segment: i64| {
            if segment < 0 {
                self.base
            } else {
                ends[segment as usize]
            }
        };
        // (segment, world point, force, moment) of every point load.
        let mut point_loads: Vec<(i64, [f64; 2], [f64; 2], f64)> = self
            .loads
            .iter()
            .map(|l| {
                let p = frame(l.point.segment).transform(l.point.at);
                (l.point.segment, p, l.force, l.moment)
            })
            .collect();
        if let (Some(t), Some(pts)) = (&self.tendon, tendon) {
            let unit = |a: [f64; 2], b: [f64; 2]| {
                let d = [b[0] - a[0], b[1] - a[1]];
                let n = d[0].hypot(d[1]);
                if n > 0.0 {
                    [d[0] / n, d[1] / n]
                } else {
                    [0.0, 0.0]
                }
            };
            for (k, r) in t.route.iter().enumerate().take(pts.len()) {
                let mut f = [0.0, 0.0];
                for j in [k.wrapping_sub(1), k + 1] {
                    if let Some(&q) = pts.get(j) {
                        let u = unit(pts[k], q);
                        f[0] += t.tension * u[0];
                        f[1] += t.tension * u[1];
                    }
                }
                point_loads.push((r.segment, pts[k], f, 0.0));
            }
        }
        (0..self.links.len())
            .map(|i| {
                let at = [ends[i].x, ends[i].y];
                let mut w = [0.0; 3];
                for &(segment, p, f, m) in &point_loads {
                    if segment >= i as i64 {
                        w[0] += f[0];
                        w[1] += f[1];
                        w[2] += m + cross([p[0] - at[0], p[1] - at[1]], f);
                    }
                }
                w
            })
            .collect()
    }

    /// Curvature and moment along every flexure of a solution (empty for rigid links and
    /// for a solution without shapes), by [`profile`] with each flexure's coordinates and
    /// the wrench on its tip ([`Chain::end_wrenches`]).
    pub(super) fn profiles(&self, model: ChainModel, sol: &ChainSolution) -> Vec<Profile> {
        if sol.ends.len() != self.links.len() || sol.shapes.len() != self.links.len() {
            return vec![Profile::default(); self.links.len()];
        }
        let tendon = sol.tendon.as_ref().map(|(pts, _)| pts.as_slice());
        let wrenches = self.end_wrenches(&sol.ends, tendon);
        let d = match model {
            ChainModel::Exact => None,
            ChainModel::Discretised(d) => Some(d),
        };
        let mut e = 0;
        self.links
            .iter()
            .enumerate()
            .map(|(i, l)| match l {
                Link::Rigid { .. } => Profile::default(),
                Link::Flexure(f) => {
                    let q = d
                        .and_then(|d| sol.state.get(e * d.dofs()..(e + 1) * d.dofs()))
                        .unwrap_or(&[]);
                    e += 1;
                    let w = wrenches[i];
                    profile(d, f, q, [w[0], w[1]], w[2], &sol.shapes[i])
                }
            })
            .collect()
    }
}
