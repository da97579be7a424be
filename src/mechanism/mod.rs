//! Mechanisms: serial chains of flexures and rigid links from a clamp, with dead loads and a
//! tendon (`chain`, paper 001's finger), and exact chains with extra potentials,
//! constraints and unknown parameters (`system`, behind paper 002's rig); a flexure's
//! distributed mass in its model's coordinates (`mass`). Uses the layers
//! beneath ([`crate::models`] and down).

pub(crate) mod chain;
pub mod graph;
pub(crate) mod mass;
pub(crate) mod system;
