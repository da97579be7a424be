//! Compliance ellipses of a 2×2 translational compliance (paper 001, Figs 6–7, Table 1).

use nalgebra::Matrix2;
use serde::Serialize;

/// Principal compliances and the major-axis direction of a symmetric 2×2 compliance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Ellipse {
    /// Largest eigenvalue (length/force).
    pub major: f64,
    /// Smallest eigenvalue (length/force).
    pub minor: f64,
    /// Angle of the major axis from +x (rad), in (−π/2, π/2].
    pub angle: f64,
}

impl Ellipse {
    /// The ellipse of `c` (symmetrised first). Closed form: for [[a, b], [b, d]],
    /// λ = (a + d)/2 ± √(((a − d)/2)² + b²), angle = ½ atan2(2b, a − d).
    ///
    /// ```
    /// use flexlab::Ellipse;
    /// use nalgebra::Matrix2;
    /// let e = Ellipse::of(&Matrix2::new(1.0, 0.0, 0.0, 3.0));
    /// assert_eq!((e.major, e.minor), (3.0, 1.0));
    /// assert!((e.angle - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    pub fn of(c: &Matrix2<f64>) -> Self {
        let a = c[(0, 0)];
        let d = c[(1, 1)];
        let b = 0.5 * (c[(0, 1)] + c[(1, 0)]);
        let mean = 0.5 * (a + d);
        let rad = (0.5 * (a - d)).hypot(b);
        let mut angle = 0.5 * (2.0 * b).atan2(a - d);
        if angle <= -std::f64::consts::FRAC_PI_2 {
            angle += std::f64::consts::PI;
        }
        Self {
            major: mean + rad,
            minor: mean - rad,
            angle,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotated_ellipse() {
        let t: f64 = 0.3;
        let (s, c) = t.sin_cos();
        let r = Matrix2::new(c, -s, s, c);
        let m = r * Matrix2::new(5.0, 0.0, 0.0, 2.0) * r.transpose();
        let e = Ellipse::of(&m);
        assert!((e.major - 5.0).abs() < 1e-14 && (e.minor - 2.0).abs() < 1e-14);
        assert!((e.angle - t).abs() < 1e-14);
        let e = Ellipse::of(&(r * Matrix2::new(2.0, 0.0, 0.0, 5.0) * r.transpose()));
        // t + π/2 lies outside (−π/2, π/2]: the same axis is reported as t − π/2.
        assert!((e.angle - (t - std::f64::consts::FRAC_PI_2)).abs() < 1e-14);
    }
}
