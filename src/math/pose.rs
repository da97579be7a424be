//! Planar poses (x, y, angle) and their composition.
//!
//! Angles are in radians, counter-clockwise from +x. A pose maps points given in its local
//! frame (u along the tangent, v to its left) into the parent frame.

use serde::Serialize;

/// A planar pose: position (x, y) and tangent angle, in the parent frame.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Pose {
    /// x position (length units).
    pub x: f64,
    /// y position (length units).
    pub y: f64,
    /// Tangent angle (rad), counter-clockwise from +x.
    pub angle: f64,
}

impl Pose {
    /// A pose from its components.
    pub const fn new(x: f64, y: f64, angle: f64) -> Self {
        Self { x, y, angle }
    }

    /// Rotate a local vector (u, v) by this pose's angle.
    pub fn rotate(&self, v: [f64; 2]) -> [f64; 2] {
        rotate(self.angle, v)
    }

    /// Map a local point (u, v) into the parent frame.
    pub fn transform(&self, p: [f64; 2]) -> [f64; 2] {
        let r = self.rotate(p);
        [self.x + r[0], self.y + r[1]]
    }

    /// The pose `local` (given in this pose's frame) expressed in the parent frame.
    pub fn compose(&self, local: &Pose) -> Pose {
        let [x, y] = self.transform([local.x, local.y]);
        Pose::new(x, y, self.angle + local.angle)
    }

    /// Scale the position by `s` (the angle is unchanged).
    pub fn scaled(&self, s: f64) -> Pose {
        Pose::new(self.x * s, self.y * s, self.angle)
    }
}

/// Rotate the vector `v` by `angle` (rad).
pub fn rotate(angle: f64, v: [f64; 2]) -> [f64; 2] {
    let (s, c) = angle.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// The planar cross product a × b = a_x b_y − a_y b_x.
pub fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// The dot product a · b.
pub fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compose_rotates_then_translates() {
        let a = Pose::new(1.0, 2.0, std::f64::consts::FRAC_PI_2);
        let b = a.compose(&Pose::new(1.0, 0.0, 0.5));
        assert!((b.x - 1.0).abs() < 1e-15 && (b.y - 3.0).abs() < 1e-15);
        assert!((b.angle - (std::f64::consts::FRAC_PI_2 + 0.5)).abs() < 1e-15);
    }
}
