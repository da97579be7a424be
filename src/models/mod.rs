//! Flexure models: the interface ([`model::FlexureModel`]) and its implementations — the
//! exact elastica ([`elastica`]: shooting in closed form or by integration, multiple
//! shooting, the collocation posing), and the models in generalised coordinates
//! ([`generalised`]: smooth curvature [`scm`] with constant curvature as its one-mode case,
//! pseudo-rigid-body 1R [`prb`] and 3R [`prb3r`], many-element [`fem`]) — the rule by which
//! every model picks an equilibrium without a previous one ([`follow`]), curvature, moment and
//! stress along a solved flexure ([`profile`]), and the one table that names them
//! ([`registry`]). Uses [`crate::math`] and [`crate::flexure`].

pub mod elastica;
pub mod fem;
pub mod follow;
pub mod generalised;
pub mod model;
pub mod prb;
pub mod prb3r;
pub mod profile;
pub mod registry;
pub mod scm;
