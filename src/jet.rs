//! Second-order forward-mode differentiation: a value with its gradient and Hessian with
//! respect to n variables. Chain kinematics, loads and the tendon are written once in this
//! arithmetic, which gives the exact Jacobians and Hessians of paper 001 eqs 13–22 for whole
//! chains.

use nalgebra::{DMatrix, DVector};

/// A scalar with gradient and Hessian in n variables.
#[derive(Debug, Clone, PartialEq)]
pub struct Jet {
    /// Value.
    pub v: f64,
    /// Gradient.
    pub g: DVector<f64>,
    /// Hessian (symmetric).
    pub h: DMatrix<f64>,
}

impl Jet {
    /// A constant in n variables.
    pub fn constant(v: f64, n: usize) -> Self {
        Self {
            v,
            g: DVector::zeros(n),
            h: DMatrix::zeros(n, n),
        }
    }

    /// Number of variables.
    pub fn dim(&self) -> usize {
        self.g.len()
    }

    /// self + other.
    pub fn add(&self, o: &Jet) -> Jet {
        Jet {
            v: self.v + o.v,
            g: &self.g + &o.g,
            h: &self.h + &o.h,
        }
    }

    /// self − other.
    pub fn sub(&self, o: &Jet) -> Jet {
        Jet {
            v: self.v - o.v,
            g: &self.g - &o.g,
            h: &self.h - &o.h,
        }
    }

    /// self · s for a constant s.
    pub fn scale(&self, s: f64) -> Jet {
        Jet {
            v: self.v * s,
            g: &self.g * s,
            h: &self.h * s,
        }
    }

    /// self + c for a constant c.
    pub fn offset(&self, c: f64) -> Jet {
        Jet {
            v: self.v + c,
            g: self.g.clone(),
            h: self.h.clone(),
        }
    }

    /// self · other.
    pub fn mul(&self, o: &Jet) -> Jet {
        let gg = &self.g * o.g.transpose();
        Jet {
            v: self.v * o.v,
            g: &o.g * self.v + &self.g * o.v,
            h: &o.h * self.v + &self.h * o.v + &gg + gg.transpose(),
        }
    }

    /// f(self) given f, f′, f″ at the value.
    pub fn map(&self, f: f64, df: f64, d2f: f64) -> Jet {
        Jet {
            v: f,
            g: &self.g * df,
            h: &self.h * df + (&self.g * self.g.transpose()) * d2f,
        }
    }

    /// (sin self, cos self).
    pub fn sin_cos(&self) -> (Jet, Jet) {
        let (s, c) = self.v.sin_cos();
        (self.map(s, c, -s), self.map(c, -s, -c))
    }

    /// √self (self > 0).
    pub fn sqrt(&self) -> Jet {
        let r = self.v.sqrt();
        self.map(r, 0.5 / r, -0.25 / (r * self.v))
    }
}

/// A planar pose whose components are jets.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseJet {
    /// x.
    pub x: Jet,
    /// y.
    pub y: Jet,
    /// Angle.
    pub angle: Jet,
}

impl PoseJet {
    /// A constant pose in n variables.
    pub fn constant(x: f64, y: f64, angle: f64, n: usize) -> Self {
        Self {
            x: Jet::constant(x, n),
            y: Jet::constant(y, n),
            angle: Jet::constant(angle, n),
        }
    }

    /// The point `local` (a pose in this frame) in the parent frame: self ∘ local.
    pub fn compose(&self, local: &PoseJet) -> PoseJet {
        let (s, c) = self.angle.sin_cos();
        PoseJet {
            x: self.x.add(&c.mul(&local.x)).sub(&s.mul(&local.y)),
            y: self.y.add(&s.mul(&local.x)).add(&c.mul(&local.y)),
            angle: self.angle.add(&local.angle),
        }
    }

    /// The point (u, v) fixed in this frame, in the parent frame.
    pub fn point(&self, p: [f64; 2]) -> (Jet, Jet) {
        let (s, c) = self.angle.sin_cos();
        (
            self.x.add(&c.scale(p[0])).sub(&s.scale(p[1])),
            self.y.add(&s.scale(p[0])).add(&c.scale(p[1])),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(v: f64, i: usize, n: usize) -> Jet {
        let mut j = Jet::constant(v, n);
        j.g[i] = 1.0;
        j
    }

    #[test]
    fn product_rule_and_chain_rule() {
        // f = sin(x·y) + √(x): check against hand derivatives at (0.7, 1.3).
        let (x, y) = (var(0.7, 0, 2), var(1.3, 1, 2));
        let f = x.mul(&y).sin_cos().0.add(&x.sqrt());
        let (a, b) = (0.7f64, 1.3f64);
        let c = (a * b).cos();
        let s = (a * b).sin();
        assert!((f.g[0] - (b * c + 0.5 / a.sqrt())).abs() < 1e-14);
        assert!((f.g[1] - a * c).abs() < 1e-14);
        assert!((f.h[(0, 0)] - (-b * b * s - 0.25 * a.powf(-1.5))).abs() < 1e-13);
        assert!((f.h[(0, 1)] - (c - a * b * s)).abs() < 1e-14);
        assert!((f.h[(1, 0)] - f.h[(0, 1)]).abs() < 1e-15);
        assert!((f.h[(1, 1)] - (-a * a * s)).abs() < 1e-14);
    }
}
