//! The double flexure–rigid-body system of paper 002 (Sections 3a, 4, 5; Table 1): two steel
//! flexures and two rigid bodies in series under gravity, each flexure bent by a lead-screw
//! actuator through a linkage (eqs 3.6–3.9, 4.8–4.9), with statics, dynamics and
//! feedforward trajectory control against an idealised-hinge model (Section 5, Figs 12–15).
//!
//! **Geometry (SI units; the paper's figures are lost, so these choices are ours).** Flexure 1
//! is clamped at the origin along +x; gravity is −y. Body 1 runs from flexure 1's tip a length
//! l_p1 + l_r1 along its axis to flexure 2's base; body 2 runs l_p2 + l_r2 from flexure 2's tip
//! to the end point whose trajectory is controlled (paper 002, Section 5). Body k's centre of
//! mass is x_ak along and y_ak below the centreline from flexure k's tip (eq. 4.1). Actuator k's
//! rod runs parallel to the axis of flexure k's base, l_vk below it, its end R_k at x = κ_k + l_0k
//! from flexure k's fixed end; a link of length l_1k joins R_k to the point P_k of body k at
//! l_pk − l_2k along and l_vk below the centreline from flexure k's tip (eq. 3.8). The link is a
//! two-force member: the actuator force F_Ak is the component of its force along the rod
//! (eq. 3.6), and the link force is the multiplier of the constraint |P_k − R_k| = l_1k.
//! Actuator 2 is carried by body 1 (eq. 4.9), so its reaction acts on body 1.
//!
//! **Dynamics.** Massless flexures (each an exact elastica at every instant) and rigid bodies
//! with mass and inertia (eqs 4.1–4.7, Appendix A). Rather than the paper's BVP in arc length
//! with backward differences in time, each time step adds the body inertia as an incremental
//! potential Π = Σ (c m/Δt²)|x_c − x̃|² + (c I/Δt²)(θ − θ̃)² to the static problem, so one step is
//! one exact static solve (see `crate::mechanism::system`). Two schemes: the paper's second-order
//! backward differences (eq. 4.5, `Bdf2`) and the trapezoidal rule (average acceleration,
//! `Trapezoidal`), which conserves energy; they agree as Δt → 0.
//!
//! **Idealised hinges.** The comparison model replaces each flexure by a rigid link of the
//! same length with a frictionless pin at its middle; its kinematics alone fix the rod
//! extensions for a demanded end point.
//!
//! The files: [`RigParams`] (`params.rs`); the rig, its linkage and states (`geometry.rs`);
//! statics and the inverse problem (`statics.rs`); time stepping (`dynamics.rs`); the demanded
//! trajectories (`trajectory.rs`); the idealised-hinge model (`hinge.rs`); feedforward
//! tracking runs (`tracking.rs`); natural frequencies with the rods locked (`modes.rs`); and the
//! actuator linkage alone ([`linkage`]).

mod dynamics;
mod geometry;
mod hinge;
pub mod linkage;
mod modes;
mod params;
mod statics;
mod tracking;
mod trajectory;

pub use dynamics::{Sample, Scheme, Simulator};
pub use geometry::{Rig, RigState};
pub use hinge::HingeModel;
pub use modes::{rig_modes, rig_modes_with};
pub use params::RigParams;
pub use tracking::{Feedforward, Simulation, TrackOptions, Tracker, Tracking};
pub use trajectory::{Trajectory, CIRCLE_CENTRE};
