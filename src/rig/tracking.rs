//! Feedforward trajectory tracking (paper 002, Section 5, Figs 12–15): rod extensions from a
//! feedforward model (flexure quasi-static, flexure dynamic, idealised hinges) drive the
//! simulated flexure system along a demanded trajectory; the run records the tracking error.

use serde::{Deserialize, Serialize};

use super::{HingeModel, Rig, RigParams, RigState, Scheme, Simulator, Trajectory};
use crate::error::FlexlabError;

/// Which model computes the feedforward rod extensions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Feedforward {
    /// The flexure model at rest at every instant (quasi-static).
    Flexure,
    /// The flexure model with the bodies' inertia (the same time scheme as the simulation).
    FlexureDynamic,
    /// The idealised-hinge model (kinematics only).
    Hinge,
}

/// How the driven flexure system is simulated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Simulation {
    /// With the bodies' inertia.
    Dynamic,
    /// At rest at every instant.
    Static,
}

/// Options of a tracking run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TrackOptions {
    /// Demanded end-point trajectory.
    pub trajectory: Trajectory,
    /// Time step (s); default 0.01.
    #[serde(default = "default_dt")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub dt: f64,
    /// Time scheme of the simulation; default BDF2 (the paper's).
    #[serde(default = "default_scheme")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub scheme: Scheme,
    /// Feedforward model.
    pub feedforward: Feedforward,
    /// Simulation of the driven system; default dynamic.
    #[serde(default = "default_simulation")]
    #[cfg_attr(feature = "ts", ts(as = "Option<_>", optional))]
    pub simulation: Simulation,
}

fn default_dt() -> f64 {
    0.01
}
fn default_scheme() -> Scheme {
    Scheme::Bdf2
}
fn default_simulation() -> Simulation {
    Simulation::Dynamic
}

/// Time series of a tracking run (SI units).
#[derive(Debug, Clone, Default, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Tracking {
    /// Times.
    pub t: Vec<f64>,
    /// Demanded end point.
    pub demand: Vec<[f64; 2]>,
    /// Feedforward rod extensions.
    pub rods: Vec<[f64; 2]>,
    /// Simulated end point.
    pub end: Vec<[f64; 2]>,
    /// Tracking error (Δx, Δy) = simulated − demanded.
    pub error: Vec<[f64; 2]>,
    /// Actuator forces in the simulation.
    pub forces: Vec<[f64; 2]>,
    /// Largest |Δx|, |Δy|.
    pub max_error: [f64; 2],
    /// RMS of Δx, Δy.
    pub rms_error: [f64; 2],
    /// Why the run stopped early, if it did.
    pub message: Option<String>,
}

/// A tracking run advanced in chunks (so a caller can report progress): feedforward rod
/// extensions from a model, and the flexure system driven by them.
#[derive(Debug, Clone)]
pub struct Tracker {
    rig: Rig,
    opts: TrackOptions,
    steps: usize,
    k: usize,
    ff: RigState,
    ff_sim: Option<Simulator>,
    near: [f64; 2],
    sim: Option<Simulator>,
    last: Option<RigState>,
    out: Tracking,
    done: bool,
}

impl Tracker {
    /// Set up a run: the rig at rest, then the feedforward's initial state at the demand at
    /// t = 0 (reached from the rig at nominal rods by moving the target in small steps).
    pub fn new(params: RigParams, opts: TrackOptions) -> Result<Self, FlexlabError> {
        let rig = Rig::new(params)?;
        if !(opts.dt.is_finite() && opts.dt >= 1e-4 && opts.dt <= 1.0) {
            return Err(FlexlabError::invalid(
                "options.dt",
                format!("must be from 1e-4 to 1 s, got {}", opts.dt),
            ));
        }
        let period = opts.trajectory.period();
        if !(period.is_finite() && period > 0.0 && period / opts.dt <= 100_000.0) {
            return Err(FlexlabError::invalid(
                "options.trajectory.period",
                format!("must be positive and at most 100000 time steps, got {period}"),
            ));
        }
        let steps = (period / opts.dt).round() as usize;
        let start = rig.statics(rig.nominal_rods(), None).ok_or_else(|| {
            FlexlabError::invalid(
                "params",
                "no static equilibrium at the nominal rod extensions",
            )
        })?;
        let goal = opts.trajectory.at(0.0);
        // Walk the inverse from a static state's end point to the goal in small steps.
        let walk = |from: &RigState| {
            let mut guess = rig.inverse_guess(from);
            let mut ff = None;
            let n = 20;
            for i in 1..=n {
                let w = i as f64 / n as f64;
                let target = [
                    from.end[0] + w * (goal[0] - from.end[0]),
                    from.end[1] + w * (goal[1] - from.end[1]),
                ];
                let s = rig.inverse(target, &guess)?;
                guess = s.unknowns.clone();
                ff = Some(s);
            }
            ff
        };
        // The rest pose at nominal rods is the straight arm, a kinematic singularity of the
        // inverse (the end point's reach is stationary there): when the walk from it fails,
        // step off it in rod space, to the statics at the idealised-hinge model's rods for
        // the goal (the branch nearest the rest pose), and walk from there.
        let ff = walk(&start).or_else(|| {
            let near = [start.flexure_tips[0][2], start.flexure_tips[1][2]];
            let (rods, _) = HingeModel::new(&rig).rods(goal, near)?;
            walk(&rig.statics(rods, Some(&start.unknowns))?)
        });
        let Some(ff) = ff else {
            return Err(FlexlabError::invalid(
                "options.trajectory",
                format!("the demanded start point ({:.4}, {:.4}) m cannot be reached from the rig's rest position", goal[0], goal[1]),
            ));
        };
        let near = [ff.flexure_tips[0][2], ff.flexure_tips[1][2]];
        Ok(Self {
            rig,
            opts,
            steps,
            k: 0,
            ff,
            ff_sim: None,
            near,
            sim: None,
            last: None,
            out: Tracking::default(),
            done: false,
        })
    }

    /// Total number of steps.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Finished (all steps, or stopped early).
    pub fn done(&self) -> bool {
        self.done
    }

    /// The results so far.
    pub fn result(&self) -> &Tracking {
        &self.out
    }

    fn feedforward(&mut self, t: f64) -> Option<[f64; 2]> {
        let target = self.opts.trajectory.at(t);
        match self.opts.feedforward {
            Feedforward::Flexure => {
                if t > 0.0 {
                    self.ff = self.rig.inverse(target, &self.ff.unknowns)?;
                }
                Some(self.ff.rods)
            }
            Feedforward::FlexureDynamic => {
                if self.ff_sim.is_none() {
                    // Dynamic inversion with BDF2, whose numerical damping (as in the paper)
                    // keeps the inverse's oscillatory internal dynamics bounded; the
                    // trapezoidal rule lets them grow.
                    let hist = self.approach(|tr, t| {
                        tr.rig.inverse(tr.opts.trajectory.at(t), &tr.ff.unknowns)
                    })?;
                    self.ff_sim = Some(Simulator::with_history(
                        &self.rig,
                        hist,
                        0.0,
                        self.opts.dt,
                        Scheme::Bdf2,
                    ));
                    return Some(self.ff.rods);
                }
                let s = self.ff_sim.as_mut()?.step_inverse(target)?;
                Some(s.state.rods)
            }
            Feedforward::Hinge => {
                let (rods, th) = HingeModel::new(&self.rig).rods(target, self.near)?;
                self.near = th;
                Some(rods)
            }
        }
    }

    /// Advance up to `chunk` steps; returns the fraction done.
    pub fn advance(&mut self, chunk: usize) -> f64 {
        for _ in 0..chunk {
            if self.done {
                break;
            }
            let t = self.k as f64 * self.opts.dt;
            let Some(rods) = self.feedforward(t) else {
                self.stop(format!(
                    "the feedforward model found no rod extensions at t = {t:.3} s"
                ));
                break;
            };
            let state = match (self.k, self.opts.simulation) {
                (0, _) => {
                    let guess = self.ff_unknowns_static();
                    let s = self
                        .rig
                        .statics(rods, Some(&guess))
                        .or_else(|| self.rig.statics(rods, None));
                    if let (Some(s0), Simulation::Dynamic) = (&s, self.opts.simulation) {
                        // Start on the quasi-static motion the feedforward drives, with its
                        // velocity: no impulse at t = 0.
                        let warm = s0.unknowns.clone();
                        let hist = self.approach(|tr, t| {
                            let r = tr.feedforward_static(t)?;
                            tr.rig.statics(r, Some(&warm))
                        });
                        self.sim = Some(match hist {
                            Some(h) => Simulator::with_history(
                                &self.rig,
                                h,
                                0.0,
                                self.opts.dt,
                                self.opts.scheme,
                            ),
                            None => Simulator::new(
                                &self.rig,
                                s0.clone(),
                                0.0,
                                self.opts.dt,
                                self.opts.scheme,
                            ),
                        });
                    }
                    s
                }
                (_, Simulation::Dynamic) => self
                    .sim
                    .as_mut()
                    .and_then(|sim| sim.step(rods))
                    .map(|s| s.state),
                (_, Simulation::Static) => self
                    .rig
                    .statics(rods, self.last.as_ref().map(|s| s.unknowns.as_slice())),
            };
            let Some(state) = state else {
                self.stop(format!(
                    "the simulation found no equilibrium at t = {t:.3} s"
                ));
                break;
            };
            let d = self.opts.trajectory.at(t);
            self.out.t.push(t);
            self.out.demand.push(d);
            self.out.rods.push(rods);
            self.out.end.push(state.end);
            self.out
                .error
                .push([state.end[0] - d[0], state.end[1] - d[1]]);
            self.out.forces.push(state.forces);
            self.last = Some(state);
            self.k += 1;
            if self.k > self.steps {
                self.finish();
            }
        }
        (self.k as f64 / (self.steps + 1) as f64).min(1.0)
    }

    /// States at t = −3Δt, −2Δt, −Δt, 0 from `at(t)`.
    fn approach(&self, at: impl Fn(&Self, f64) -> Option<RigState>) -> Option<[RigState; 4]> {
        let dt = self.opts.dt;
        Some([
            at(self, -3.0 * dt)?,
            at(self, -2.0 * dt)?,
            at(self, -dt)?,
            at(self, 0.0)?,
        ])
    }

    /// Quasi-static feedforward rods at time t (without advancing any state).
    fn feedforward_static(&self, t: f64) -> Option<[f64; 2]> {
        let target = self.opts.trajectory.at(t);
        match self.opts.feedforward {
            Feedforward::Hinge => HingeModel::new(&self.rig)
                .rods(target, self.near)
                .map(|r| r.0),
            _ => self.rig.inverse(target, &self.ff.unknowns).map(|s| s.rods),
        }
    }

    /// Static unknowns (p, μ) of the feedforward state, for the first simulated state.
    fn ff_unknowns_static(&self) -> Vec<f64> {
        let u = &self.ff.unknowns;
        if u.len() == 10 {
            vec![u[0], u[1], u[2], u[3], u[4], u[5], u[8], u[9]]
        } else {
            u.clone()
        }
    }

    fn stop(&mut self, msg: String) {
        self.out.message = Some(msg);
        self.finish();
    }

    fn finish(&mut self) {
        self.done = true;
        let n = self.out.error.len().max(1) as f64;
        for i in 0..2 {
            self.out.max_error[i] = self
                .out
                .error
                .iter()
                .map(|e| e[i].abs())
                .fold(0.0, f64::max);
            self.out.rms_error[i] =
                (self.out.error.iter().map(|e| e[i] * e[i]).sum::<f64>() / n).sqrt();
        }
    }

    /// Run to the end.
    pub fn run(mut self) -> Tracking {
        while !self.done {
            self.advance(1000);
        }
        self.out
    }
}
