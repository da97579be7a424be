//! Serial chains of flexures and rigid links from a clamped base, driven by dead loads and a
//! frictionless tendon at constant tension (paper 001: the two-link SDM finger, Fig. 7,
//! Table 1).
//!
//! The total potential is V = Σ U_e + Φ with Φ = −Σ (f·p + m θ) + T·(tendon length)
//! (eqs 12, 19, 24 of paper 001, with the tendon's potential T·length). The chain kinematics,
//! the loads and the tendon are evaluated in second-order jets, which give the exact
//! gradients and Hessians through the whole chain.
//!
//! * Discretised models (SCM, CC, PRB, FEM): Newton on V in the stacked generalised
//!   coordinates, with line search, load continuation and step-off from unstable
//!   equilibria (see [`crate::models::generalised`]); stiffness K = ∇²V; probe compliance
//!   C = J K⁻¹ Jᵀ.
//! * Exact: each flexure is an exact elastica parameterised by the wrench p = (fx, fy, m) it
//!   carries at its tip, in its base frame, and solved under it: by simple shooting on κ₀
//!   (in closed form where it applies) up to |F|L²/EI = 100, by multiple shooting beyond.
//!   Equilibrium is w_e(p_e) + ∂Φ/∂g_e = 0 for every flexure e, where g_e is its tip pose:
//!   the elastica under exactly the wrench the rest of the chain transmits. Newton on these
//!   equations, seeded by the SCM-8 equilibrium (which supplies stability and
//!   continuation; each flexure's κ₀ matched to SCM-8's tip angle), gives the exact
//!   equilibrium; the exact compliance follows from the same linearisation,
//!   C = J (∂g/∂p)(∂R/∂p)⁻¹ Jᵀ. Where a flexure is past its cantilever limit its tip
//!   wrench does not fix its shape and Newton in wrenches can leave the seed's branch; the
//!   seed is then made exact in shooting parameters p_e = (κ₀, fx, fy) (simple shooting).
//!   Stability: every flexure has no conjugate point with its tip pose held, and the
//!   condensed stiffness blockdiag(C_e⁻¹) + ∇²Φ is positive definite (C_e = ∂g_e/∂w_e),
//!   tested as Σ + S ∇²Φ S ≻ 0 with S = |C_e|^½ and Σ = sign(C_e), which needs no inverse
//!   of the (at a straight flexure, singular) compliance and admits a flexure past its
//!   cantilever limit held by the rest of the chain (a tendon).
//!
//! **Eyelets that meet (the tendon closing the finger).** The tendon term T·|p_{k+1} − p_k|
//! of a route segment has a cone point where the segment's length is zero: a tendon curling
//! the finger far enough pulls two consecutive eyelets onto each other, and there V is not
//! smooth (Newton cannot settle: ∇²V ∝ T/|p_{k+1} − p_k|). Physically the eyelets touch and
//! the tendon holds them together: an equilibrium of the potential without that segment's
//! term, under the constraint p_{k+1} = p_k, whose multiplier F is the force holding them;
//! the subgradient of T·|c| at c = 0 is the disc |F| ≤ T, so the contact holds while
//! |F| ≤ T (else the eyelets part), and crossing through each other is excluded (no
//! contact of the links themselves is modelled). The discretised models detect a segment
//! shorter than `CLOSED_FRACTION` (10⁻³) of its rest length, or (in the constrained solve)
//! eyelets crossing between Newton iterates, stop the unconstrained Newton at once, and
//! continue in λ on ∇V_open + Jcᵀ F = 0, c = 0 (bordered Newton); the solution is then
//! converged with the message `closed: …` naming the route points, the load factor where
//! they met and the holding forces, its stability is the reduced Hessian's on ker Jc, and
//! its compliance the constrained one. Where the contact state is not found the status is
//! not_converged with a message `the finger closes: …`, a few milliseconds after the
//! closing. Limit: within about 10⁻³ of the closing tension an open equilibrium with a gap
//! shorter than the threshold may be reported as not converged.
//!
//! The files: the chain's types and [`Chain::solve`] (here); kinematics, the load and tendon
//! potential and one flexure's linearisation (`kinematics.rs`); the discretised models
//! (`discretised.rs`); the exact chain's evaluation, Newton, stability and solve (`exact.rs`);
//! wrench mode, each flexure by multiple shooting under its tip wrench (`wrench.rs`); the
//! exact chain's load path from rest and past folds (`path.rs`); and the solution's shapes,
//! compliances, tendon, the wrench on each flexure's tip and the profiles along the flexures
//! (`output.rs`); the distributed mass of a discretised chain, for its modes of vibration
//! (`inertia.rs`).

use nalgebra::{Matrix2, Matrix3};

use crate::flexure::Flexure;
use crate::math::pose::Pose;
use crate::models::generalised::{with_validity, Discretisation};
use crate::models::profile::Profile;

mod discretised;
mod exact;
mod inertia;
mod kinematics;
mod output;
mod path;
mod wrench;

pub(crate) use kinematics::{identity_jet, linearise};

/// A link of the chain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Link {
    /// An elastic flexure.
    Flexure(Flexure),
    /// A rigid link of `length`, after a fixed bend `angle` (rad) at its start.
    Rigid {
        /// Length.
        length: f64,
        /// Fixed bend at the start (rad).
        angle: f64,
    },
}

/// A point fixed in the end frame of a segment (−1: the base, world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointRef {
    /// Segment index, −1 for the base.
    pub segment: i64,
    /// (u, v) in that frame.
    pub at: [f64; 2],
}

/// A dead load at a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainLoad {
    /// Where it acts.
    pub point: PointRef,
    /// World-fixed force.
    pub force: [f64; 2],
    /// Moment on the segment carrying the point.
    pub moment: f64,
}

/// A frictionless tendon at constant tension, routed through points in order and anchored
/// at the last one.
#[derive(Debug, Clone, PartialEq)]
pub struct Tendon {
    /// Tension T ≥ 0.
    pub tension: f64,
    /// Route points.
    pub route: Vec<PointRef>,
}

/// A validated chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    /// World pose of the clamped base.
    pub base: Pose,
    /// Segments from the base outward.
    pub links: Vec<Link>,
    /// Dead loads.
    pub loads: Vec<ChainLoad>,
    /// Optional tendon.
    pub tendon: Option<Tendon>,
    /// Compliance probes.
    pub probes: Vec<PointRef>,
    /// The flexures' own weight (discretised models), when gravity is given.
    pub weight: Option<Weight>,
}

/// The flexures' own weight: a uniform gravity acting on each flexure's distributed mass,
/// V = −Σ μ_e L_e g·c_e with c_e the centroid of its centre line
/// ([`crate::models::generalised::Discretisation::centroid`]). A dead load like the others
/// (scaled by λ along a load path).
#[derive(Debug, Clone, PartialEq)]
pub struct Weight {
    /// Gravitational acceleration (world).
    pub gravity: [f64; 2],
    /// Mass per length of every segment (0 for rigid links and massless flexures).
    pub mass_per_length: Vec<f64>,
}

/// Which model every flexure of the chain uses.
#[derive(Clone, Copy)]
pub enum ChainModel<'a> {
    /// The exact elastica.
    Exact,
    /// A discretised model.
    Discretised(&'a dyn Discretisation),
}

/// A probe's world position and its 2×2 compliance.
pub type ProbeCompliance = ([f64; 2], Matrix2<f64>);

/// A solved chain, in world coordinates.
#[derive(Debug, Clone)]
pub struct ChainSolution {
    /// Equilibrium found to tolerance.
    pub converged: bool,
    /// It is stable.
    pub stable: bool,
    /// What happened, when worth saying.
    pub message: Option<String>,
    /// Newton iterations.
    pub iterations: usize,
    /// Start pose of every segment.
    pub starts: Vec<Pose>,
    /// End pose of every segment.
    pub ends: Vec<Pose>,
    /// Centre line of every segment.
    pub shapes: Vec<Vec<[f64; 2]>>,
    /// Elastic energy.
    pub energy: f64,
    /// Bending moment at the base of the first flexure.
    pub base_moment: f64,
    /// Position and 2×2 compliance of every probe.
    pub probes: Vec<ProbeCompliance>,
    /// 3×3 compliance of the last segment's end frame to a wrench applied there.
    pub tip_compliance: Matrix3<f64>,
    /// Tendon path (world points) and length.
    pub tendon: Option<(Vec<[f64; 2]>, f64)>,
    /// Stacked coordinates, for warm starts.
    pub state: Vec<f64>,
    /// Curvature and moment along every segment (empty for rigid links and unsolved
    /// flexures), at the points of `shapes` ([`crate::models::profile`]).
    pub profiles: Vec<Profile>,
}

impl Chain {
    /// Solve the chain with `model`, warm-starting from a previous `state` when given.
    pub fn solve(&self, model: ChainModel, warm: Option<&[f64]>) -> ChainSolution {
        let mut sol = match model {
            ChainModel::Discretised(d) => {
                let mut sol = self.solve_discretised(d, warm);
                sol.message = with_validity(d, sol.message.take(), sol.state.chunks(d.dofs()));
                sol
            }
            ChainModel::Exact => self.solve_exact(warm),
        };
        sol.profiles = self.profiles(model, &sol);
        sol
    }
}
