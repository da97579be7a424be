//! Flexlab: large-deflection planar flexures and flexure mechanisms — the exact elastica
//! and the models that approximate it, compared on the same load.
//!
//! # The map
//!
//! The folders are layers; each uses only the ones listed before it.
//!
//! | layer | what lives there |
//! |---|---|
//! | [`math`] | numerics that know nothing of flexures: poses, second-order jets, Dormand–Prince, Gauss–Legendre, shifted Legendre, elliptic functions with duals, Newton minimisation with step-off, damped Newton on equations (`math::newton`), the collocation BVP solver |
//! | [`flexure`] | one flexure ([`Flexure`]: length, EI, scales), its rectangular section and material when given instead of EI (`flexure::section`, `flexure::material` with presets, `flexure::strip`: EI = E w t³/12, σ = M c / I), dead tip-frame loads ([`TipLoad`]), compliance ellipses ([`Ellipse`]) |
//! | [`models`] | the [`FlexureModel`] interface; the exact elastica ([`ExactElastica`]: closed-form and integrated shooting, multiple shooting, the collocation posing), the models in generalised coordinates ([`SmoothCurvature`] and constant curvature — Odhner & Dollar, paper 001 — [`PseudoRigidBody`] after Howell, [`PseudoRigidBody3R`] after Su, [`ManyElement`]); the cold-solve rule every model follows ([`models::follow`]); curvature, moment and stress along a solved flexure ([`models::profile`]); the registry that names them all ([`models::registry`]) |
//! | [`mechanism`] | serial chains of flexures and rigid links with loads and a tendon (paper 001's finger); exact chains with constraints and unknown parameters (paper 002's rig); mechanism graphs — rigid bodies joined by flexures, closed loops, displacement drives (`mechanism::graph`); a flexure's distributed mass in its model's coordinates (`mechanism::mass`) |
//! | [`analysis`] | every equilibrium under one load, load paths with folds and bifurcations, critical load factors and buckling modes along the path from rest (`analysis::buckling`), mechanism paths, natural frequencies and mode shapes: of a mechanism with massless flexures ([`analysis::modes`]) or massive ones ([`analysis::flexure_mass`]), of a chain with its flexures' own mass ([`analysis::chain_modes`]) |
//! | [`rig`] | paper 002: the double flexure–rigid-body system, statics, dynamics, feedforward, the actuator linkage, its natural frequencies with the rods locked ([`rig::rig_modes`]) |
//! | [`scenario`] | the JS API's data format, validated, and its dispatch to the models ([`solve`]); strict input, every unknown field an error naming its path with the nearest known name (`scenario::strict`); the mechanism format (`scenario::mechanism`), `modes` (`scenario::modes`), `buckling` (`scenario::buckling`) and the material presets (`scenario::materials`) |
//! | [`bindings`] | the wasm boundary (the only module with wasm imports) |
//!
//! [`error`] holds the one error type, [`FlexlabError`] (a field path and a reason). Nothing
//! in the core panics on user input; non-convergence is a value ([`Status`]).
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

// The layers, each using only those above it in this list.
pub mod analysis;
pub mod bindings;
pub mod error;
pub mod flexure;
pub mod math;
pub mod mechanism;
pub mod models;
pub mod rig;
pub mod scenario;

pub use error::FlexlabError;
pub use flexure::ellipse::Ellipse;
pub use flexure::load::TipLoad;
pub use flexure::Flexure;
pub use math::pose::Pose;
pub use models::elastica::ExactElastica;
pub use models::fem::ManyElement;
pub use models::model::{Equilibrium, FlexureModel, Status};
pub use models::prb::PseudoRigidBody;
pub use models::prb3r::PseudoRigidBody3R;
pub use models::scm::SmoothCurvature;
pub use scenario::{solve, Scenario, SolveResult};
