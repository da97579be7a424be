//! A validated flexure: a slender, inextensible Euler–Bernoulli strip of length L and
//! bending stiffness EI, clamped at its base with its tangent along +x.

use nalgebra::Matrix3;

use crate::error::{positive, FlexlabError};

/// A flexure of length `length` > 0 and bending stiffness `ei` > 0 (both finite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flexure {
    length: f64,
    ei: f64,
}

impl Flexure {
    /// Validate and build a flexure. `length` in length units (e.g. m), `ei` in
    /// force × length² (e.g. N·m²).
    ///
    /// ```
    /// use flexlab::Flexure;
    /// assert!(Flexure::new(1.0, 1.0).is_ok());
    /// assert!(Flexure::new(-1.0, 1.0).is_err());
    /// ```
    pub fn new(length: f64, ei: f64) -> Result<Self, FlexlabError> {
        Ok(Self {
            length: positive("length", length)?,
            ei: positive("ei", ei)?,
        })
    }

    /// Length L.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Bending stiffness EI.
    pub fn ei(&self) -> f64 {
        self.ei
    }

    /// Force scale EI/L²: a force f is `f / force_scale()` in non-dimensional units.
    pub fn force_scale(&self) -> f64 {
        self.ei / (self.length * self.length)
    }

    /// Moment (and energy) scale EI/L.
    pub fn moment_scale(&self) -> f64 {
        self.ei / self.length
    }

    /// The critical (Euler) buckling load of the cantilever, π²EI/(4L²).
    pub fn buckling_load(&self) -> f64 {
        std::f64::consts::PI.powi(2) / 4.0 * self.force_scale()
    }

    /// Scale a non-dimensional 3×3 compliance d(x, y, angle)/d(fx, fy, m) to user units:
    /// position/force by L³/EI, position/moment and angle/force by L²/EI, angle/moment by L/EI.
    pub fn scale_compliance(&self, c: &Matrix3<f64>) -> Matrix3<f64> {
        let (l, ei) = (self.length, self.ei);
        let len = [l, l, 1.0];
        let per = [l * l, l * l, l];
        Matrix3::from_fn(|i, j| c[(i, j)] * len[i] * per[j] / ei)
    }
}
