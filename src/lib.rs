//! Flexlab: large-deflection planar flexures.
//!
//! The core is pure Rust on nalgebra: a validated [`Flexure`], the [`FlexureModel`] trait
//! with the exact elastica ([`ExactElastica`]), the smooth curvature model of Odhner & Dollar
//! ([`SmoothCurvature`], paper 001) and its one-mode truncation, the constant-curvature
//! model; compliance ellipses; and the scenario format the JS API speaks ([`solve`]).
//!
//! ```
//! use flexlab::{ExactElastica, Flexure, FlexureModel, TipLoad};
//! let flexure = Flexure::new(1.0, 1.0).unwrap();
//! // Bernoulli's rectangular elastica: f L²/EI = −3.4376 bends the tip to 90°.
//! let eq = ExactElastica.equilibrium(&flexure, &[TipLoad::at_tip(-3.4375929, 0.0, 0.0)], None);
//! assert!((eq.tip.angle - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
//! ```
#![warn(missing_docs)]
// Index loops read better than iterator chains in the numerical kernels.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod bindings;
pub mod bvp;
pub mod chain;
pub mod elastica;
pub mod elastica_closed;
pub mod ellipse;
pub mod elliptic;
pub mod error;
pub mod fem;
pub mod flexure;
pub mod follow;
pub mod generalised;
pub mod jet;
pub mod legendre;
pub mod linkage;
pub mod load;
pub mod minimize;
pub mod model;
pub mod multishoot;
pub mod ode;
pub mod paths;
pub mod pose;
pub mod prb;
pub mod quadrature;
pub mod rig;
pub mod scenario;
pub mod scm;
pub mod shapes;
pub mod system;

pub use elastica::ExactElastica;
pub use ellipse::Ellipse;
pub use error::FlexlabError;
pub use fem::ManyElement;
pub use flexure::Flexure;
pub use load::TipLoad;
pub use model::{Equilibrium, FlexureModel, Status};
pub use pose::Pose;
pub use prb::PseudoRigidBody;
pub use scenario::{solve, Scenario, SolveResult};
pub use scm::SmoothCurvature;
