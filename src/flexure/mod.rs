//! One flexure and what acts on it: the validated flexure (length, EI, its scales), its
//! rectangular section and material when given instead of EI (bending stress), dead
//! tip-frame loads and their resultant, and compliance ellipses. Uses [`crate::math`].

mod beam;
pub mod ellipse;
pub mod load;
pub mod material;
pub mod section;
pub mod strip;

pub use beam::Flexure;
