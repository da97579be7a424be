//! A flexure's rectangular cross-section: width w (across the plane of bending) and
//! thickness t (in it), with the second moment of area I = w t³/12 and the extreme-fibre
//! distance c = t/2 of Euler–Bernoulli bending.

use crate::error::{positive, FlexlabError};

/// A validated rectangular section: `width` w > 0 and `thickness` t > 0 (length units, e.g.
/// m), both finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    width: f64,
    thickness: f64,
}

impl Section {
    /// Validate and build a section; errors name `width` or `thickness`.
    ///
    /// ```
    /// use flexlab::flexure::section::Section;
    /// // The paper-002 flexure: 30 mm wide, 0.4 mm thick (I = 1.6e-13 m⁴).
    /// let s = Section::new(0.030, 0.4e-3).unwrap();
    /// assert!((s.second_moment() - 1.6e-13).abs() < 1e-27);
    /// assert!(Section::new(0.0, 1.0).is_err());
    /// ```
    pub fn new(width: f64, thickness: f64) -> Result<Self, FlexlabError> {
        Ok(Self {
            width: positive("width", width)?,
            thickness: positive("thickness", thickness)?,
        })
    }

    /// Width w (length).
    pub fn width(&self) -> f64 {
        self.width
    }

    /// Thickness t (length), the dimension in the plane of bending.
    pub fn thickness(&self) -> f64 {
        self.thickness
    }

    /// Area A = w t (length²).
    pub fn area(&self) -> f64 {
        self.width * self.thickness
    }

    /// Second moment of area about the neutral axis, I = w t³/12 (length⁴).
    pub fn second_moment(&self) -> f64 {
        self.width * self.thickness.powi(3) / 12.0
    }

    /// Distance from the neutral axis to the outer fibre, c = t/2 (length).
    pub fn extreme_fibre(&self) -> f64 {
        0.5 * self.thickness
    }

    /// Magnitude of the bending stress at the outer fibres under bending moment `moment`
    /// (force × length): |σ| = |M| c / I = 6 |M| / (w t²) (Euler–Bernoulli; tension on one
    /// face, compression on the other), in force/length² (Pa for N and m).
    pub fn bending_stress(&self, moment: f64) -> f64 {
        moment.abs() * self.extreme_fibre() / self.second_moment()
    }
}
