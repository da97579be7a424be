//! Dynamics of the rig: massless exact flexures and rigid bodies with inertia, stepped in
//! time by the paper's second-order backward differences or the trapezoidal rule, each step
//! one static solve with the step's incremental inertial potential.

use serde::{Deserialize, Serialize};

use super::statics::{Inertia, Inverse, Static, TOL};
use super::{Rig, RigState};
use crate::mechanism::system::{self, Problem, Solution};

/// Time-stepping scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum Scheme {
    /// Second-order backward differences (paper 002, eq. 4.5).
    Bdf2,
    /// Trapezoidal rule (average acceleration; energy conserving).
    Trapezoidal,
}

/// A simulated trajectory sample.
#[derive(Debug, Clone, Serialize)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// State.
    pub state: RigState,
    /// Body velocities [[ẋ_c, ẏ_c, θ̇]; 2].
    pub velocity: [[f64; 3]; 2],
}

/// Time integrator for the rig: body positions, velocities and accelerations, from which each
/// step's incremental inertial potential is formed.
#[derive(Debug, Clone)]
pub struct Simulator {
    rig: Rig,
    scheme: Scheme,
    dt: f64,
    /// History of body positions (newest last), for BDF2.
    hist: Vec<[[f64; 3]; 2]>,
    /// Velocities and accelerations (trapezoidal).
    vel: [[f64; 3]; 2],
    acc: [[f64; 3]; 2],
    last: RigState,
    /// Inertial target of the step that produced `last` (the bodies themselves for a state
    /// at rest): with it and `last.rods`, `last` solves the step problem exactly, which
    /// starts each step's homotopy.
    last_target: [[f64; 3]; 2],
    t: f64,
}

impl Simulator {
    /// Start at rest at the state `start` (a static equilibrium) at time t0.
    pub fn new(rig: &Rig, start: RigState, t0: f64, dt: f64, scheme: Scheme) -> Self {
        let b = rig.bodies(&start);
        Self {
            rig: rig.clone(),
            scheme,
            dt,
            hist: vec![b, b, b],
            vel: [[0.0; 3]; 2],
            acc: [[0.0; 3]; 2],
            last: start,
            last_target: b,
            t: t0,
        }
    }

    /// Start in motion: `states` are the rig at t0 − 3Δt, t0 − 2Δt, t0 − Δt and t0 (a
    /// quasi-static approach to the start), which give the history for BDF2 and the velocity
    /// and acceleration for the trapezoidal rule, so a run that begins mid-motion starts
    /// without an impulse.
    pub fn with_history(
        rig: &Rig,
        states: [RigState; 4],
        t0: f64,
        dt: f64,
        scheme: Scheme,
    ) -> Self {
        let b: Vec<[[f64; 3]; 2]> = states.iter().map(|s| rig.bodies(s)).collect();
        let vel = [0, 1].map(|k| {
            [0, 1, 2].map(|i| (1.5 * b[3][k][i] - 2.0 * b[2][k][i] + 0.5 * b[1][k][i]) / dt)
        });
        let acc = [0, 1].map(|k| {
            [0, 1, 2].map(|i| {
                (2.0 * b[3][k][i] - 5.0 * b[2][k][i] + 4.0 * b[1][k][i] - b[0][k][i]) / (dt * dt)
            })
        });
        let [_, _, _, last] = states;
        let last_target = b[3];
        Self {
            last_target,
            rig: rig.clone(),
            scheme,
            dt,
            hist: b,
            vel,
            acc,
            last,
            t: t0,
        }
    }

    /// The current sample.
    pub fn sample(&self) -> Sample {
        Sample {
            t: self.t,
            state: self.last.clone(),
            velocity: self.vel,
        }
    }

    /// The incremental inertial potential of the next step.
    fn inertia(&self) -> Inertia {
        let dt = self.dt;
        match self.scheme {
            Scheme::Trapezoidal => {
                // x̃ = x + Δt v + Δt²/4 a;  m a' = (4m/Δt²)(x' − x̃)  ⇒  Π with c = 2.
                let b = self.hist[self.hist.len() - 1];
                let target = [0, 1].map(|k| {
                    [0, 1, 2]
                        .map(|i| b[k][i] + dt * self.vel[k][i] + 0.25 * dt * dt * self.acc[k][i])
                });
                Inertia { c: 2.0, dt, target }
            }
            Scheme::Bdf2 => {
                // ẍ = (2x − 5x₋₁ + 4x₋₂ − x₋₃)/Δt² (eq. 4.5) ⇒ Π = (m/Δt²)(x − H/2)², H = 5x₋₁ − 4x₋₂ + x₋₃.
                let h = &self.hist;
                let k3 = h.len();
                let target = [0, 1].map(|k| {
                    [0, 1, 2].map(|i| {
                        0.5 * (5.0 * h[k3 - 1][k][i] - 4.0 * h[k3 - 2][k][i] + h[k3 - 3][k][i])
                    })
                });
                Inertia { c: 1.0, dt, target }
            }
        }
    }

    /// Accept the solved state of the step just taken.
    fn advance(&mut self, state: RigState, inertia: &Inertia) -> Sample {
        let dt = self.dt;
        let b = self.rig.bodies(&state);
        match self.scheme {
            Scheme::Trapezoidal => {
                let a_new = [0, 1]
                    .map(|k| [0, 1, 2].map(|i| 4.0 / (dt * dt) * (b[k][i] - inertia.target[k][i])));
                self.vel = [0, 1].map(|k| {
                    [0, 1, 2].map(|i| self.vel[k][i] + 0.5 * dt * (self.acc[k][i] + a_new[k][i]))
                });
                self.acc = a_new;
            }
            Scheme::Bdf2 => {
                let h = &self.hist;
                let k3 = h.len();
                self.vel = [0, 1].map(|k| {
                    [0, 1, 2].map(|i| {
                        (1.5 * b[k][i] - 2.0 * h[k3 - 1][k][i] + 0.5 * h[k3 - 2][k][i]) / dt
                    })
                });
            }
        }
        self.hist.push(b);
        if self.hist.len() > 4 {
            self.hist.remove(0);
        }
        self.t += dt;
        self.last = state;
        self.last_target = inertia.target;
        self.sample()
    }

    /// Advance one step driven by rod extensions `rods`; `None` when the step's solve fails.
    /// Solved from the previous state directly or by continuation in the rods and inertial
    /// target, and failing that (e.g. a step from rest) from the statics at `rods` by
    /// continuation in the inertia's weight.
    pub fn step(&mut self, rods: [f64; 2]) -> Option<Sample> {
        let inertia = self.inertia();
        let from = self.last.rods;
        let (rig, t0) = (&self.rig, self.last_target);
        let sol = ramp(&self.last.unknowns, |s| {
            let r = [
                from[0] + s * (rods[0] - from[0]),
                from[1] + s * (rods[1] - from[1]),
            ];
            Box::new(Static {
                rig,
                rods: r,
                gravity_scale: 1.0,
                inertia: Some(blend(&inertia, &t0, s)),
            })
        })
        .or_else(|| {
            let seed = rig.statics(rods, Some(&self.last.unknowns))?;
            stiffen(&seed.unknowns, &inertia, |inr| {
                Box::new(Static {
                    rig,
                    rods,
                    gravity_scale: 1.0,
                    inertia: Some(inr),
                })
            })
        })?;
        let state = self.rig.state(&sol, rods, [sol.y[6], sol.y[7]]);
        Some(self.advance(state, &inertia))
    }

    /// Advance one step with the end point held at `target`, solving for the rod extensions
    /// (dynamic flexure-model feedforward). The state's unknowns must be an inverse
    /// problem's (see [`Rig::inverse_guess`]). Solved as [`Simulator::step`], the fallback
    /// starting from the quasi-static inverse at `target`.
    pub fn step_inverse(&mut self, target: [f64; 2]) -> Option<Sample> {
        let inertia = self.inertia();
        let from = self.last.end;
        let (rig, t0) = (&self.rig, self.last_target);
        let sol = ramp(&self.last.unknowns, |s| {
            let t = [
                from[0] + s * (target[0] - from[0]),
                from[1] + s * (target[1] - from[1]),
            ];
            Box::new(Inverse {
                rig,
                target: t,
                inertia: Some(blend(&inertia, &t0, s)),
            })
        })
        .or_else(|| {
            let seed = rig.inverse(target, &self.last.unknowns)?;
            stiffen(&seed.unknowns, &inertia, |inr| {
                Box::new(Inverse {
                    rig,
                    target,
                    inertia: Some(inr),
                })
            })
        })?;
        let state = self
            .rig
            .state(&sol, [sol.y[6], sol.y[7]], [sol.y[8], sol.y[9]]);
        Some(self.advance(state, &inertia))
    }
}

/// Solve a step problem `at(inertia)` by continuation in the inertia's weight, from `seed`,
/// the solution without inertia (the static problem with the step's rods or end point), to
/// the step's full weight c/Δt².
///
/// The fallback of a step that [`ramp`] cannot take: from rest (or any state whose inertial
/// target is inconsistent with the new rods) the step's inertial stiffness, up to
/// m/Δt² ≈ 3·10⁴ N/m and I/Δt² ≈ 2·10³ N m/rad at Δt = 10 ms against the flexures'
/// EI/L ≈ 1 N m/rad, makes Newton in the flexures' shooting parameters so nonlinear that
/// its basin around the previous state shrinks below a micrometre of rod motion (near the
/// straight arm even a 10 µm rod step failed); the static solution at the new rods is well
/// posed, and raising the weight from zero moves it continuously to the step's solution.
fn stiffen<'p>(
    seed: &[f64],
    inertia: &Inertia,
    at: impl Fn(Inertia) -> Box<dyn Problem + 'p>,
) -> Option<Solution> {
    ramp(seed, |s| {
        at(Inertia {
            c: inertia.c * s,
            ..inertia.clone()
        })
    })
}

/// The inertial potential with its target moved a fraction s from `from` to the step's.
fn blend(step: &Inertia, from: &[[f64; 3]; 2], s: f64) -> Inertia {
    let target =
        [0, 1].map(|k| [0, 1, 2].map(|i| from[k][i] + s * (step.target[k][i] - from[k][i])));
    Inertia {
        c: step.c,
        dt: step.dt,
        target,
    }
}

/// Solve the problem `at(1)` from y0, where `at(0)` is solved by y0: directly, or if that
/// fails by continuation in s ∈ [0, 1] with adaptive increments (a displacement-controlled
/// step from rest can need large, strongly nonlinear impulsive forces).
fn ramp<'p>(y0: &[f64], at: impl Fn(f64) -> Box<dyn Problem + 'p>) -> Option<Solution> {
    if let Some(sol) = system::solve(at(1.0).as_ref(), y0, TOL, 30) {
        return Some(sol);
    }
    let (mut s, mut ds) = (0.0f64, 0.25f64);
    let mut y = y0.to_vec();
    while s < 1.0 {
        let st = (s + ds).min(1.0);
        match system::solve(at(st).as_ref(), &y, TOL, 30) {
            Some(sol) => {
                s = st;
                if s >= 1.0 {
                    return Some(sol);
                }
                y = sol.y;
                ds = (ds * 2.0).min(0.5);
            }
            None => {
                ds *= 0.5;
                if ds < 1.0 / 64.0 {
                    return None;
                }
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::RigParams;

    /// At rest, the first step's inertial potential has zero gradient: the static state is
    /// an equilibrium of the step problem with the same rods.
    #[test]
    fn rest_is_an_equilibrium_of_a_step() {
        let rig = Rig::new(RigParams::default()).unwrap();
        let s = rig.statics(rig.nominal_rods(), None).unwrap();
        for scheme in [Scheme::Trapezoidal, Scheme::Bdf2] {
            let sim = Simulator::new(&rig, s.clone(), 0.0, 0.01, scheme);
            let inr = sim.inertia();
            let pb = Static {
                rig: &rig,
                rods: s.rods,
                gravity_scale: 1.0,
                inertia: Some(inr.clone()),
            };
            let (f, _) = system::residual_and_jacobian(&pb, &s.unknowns).unwrap();
            assert!(f.amax() < 1e-8, "{scheme:?}: {f}");
        }
    }
}
