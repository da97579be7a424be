//! One flexure and what acts on it: the validated flexure (length, EI, its scales), dead
//! tip-frame loads and their resultant, and compliance ellipses. Uses [`crate::math`].

mod beam;
pub mod ellipse;
pub mod load;

pub use beam::Flexure;
