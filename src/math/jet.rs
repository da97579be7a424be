//! Second-order forward-mode differentiation: a value with its gradient and Hessian with
//! respect to n variables. Chain kinematics, loads and the tendon are written once in this
//! arithmetic, which gives the exact Jacobians and Hessians of paper 001 eqs 13–22 for whole
//! chains.
//!
//! Jets are the inner loop of every discretised chain solve, so their storage avoids the
//! heap for the sizes that matter (n ≤ 6: up to two flexures, e.g. the two-link finger):
//! gradient and Hessian live in one inline buffer; larger n falls back to a
//! heap buffer with the same layout.

use nalgebra::{DMatrixView, DVectorView};

/// Largest n held inline: n + n² ≤ INLINE.
const INLINE_N: usize = 6;
const INLINE: usize = INLINE_N + INLINE_N * INLINE_N;

/// Gradient (n entries) then Hessian (n² entries, column-major) in one buffer.
// Inline on purpose: the point is to keep small jets off the heap.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
enum Store {
    Inline([f64; INLINE]),
    Heap(Vec<f64>),
}

/// A scalar with gradient and Hessian in n variables.
#[derive(Debug, Clone)]
pub struct Jet {
    /// Value.
    pub v: f64,
    n: usize,
    d: Store,
}

impl PartialEq for Jet {
    fn eq(&self, o: &Jet) -> bool {
        self.v == o.v && self.n == o.n && self.data() == o.data()
    }
}

impl Jet {
    /// A constant in n variables.
    pub fn constant(v: f64, n: usize) -> Self {
        let m = n + n * n;
        let d = if m <= INLINE {
            Store::Inline([0.0; INLINE])
        } else {
            Store::Heap(vec![0.0; m])
        };
        Self { v, n, d }
    }

    /// The variable number `i` of n, at value v (gradient eᵢ, Hessian 0).
    pub fn variable(v: f64, i: usize, n: usize) -> Self {
        let mut j = Self::constant(v, n);
        j.data_mut()[i] = 1.0;
        j
    }

    /// A function of the k variables `offset..offset + k` of n, given its value v, gradient
    /// (k entries) and Hessian (k × k, symmetric) in them.
    pub fn embedded(
        v: f64,
        n: usize,
        offset: usize,
        grad: impl Fn(usize) -> f64,
        hess: impl Fn(usize, usize) -> f64,
        k: usize,
    ) -> Self {
        let mut j = Self::constant(v, n);
        let d = j.data_mut();
        for a in 0..k {
            d[offset + a] = grad(a);
            for b in 0..k {
                d[n + (offset + a) * n + offset + b] = hess(a, b);
            }
        }
        j
    }

    /// Number of variables.
    pub fn dim(&self) -> usize {
        self.n
    }

    fn data(&self) -> &[f64] {
        let m = self.n + self.n * self.n;
        match &self.d {
            Store::Inline(a) => &a[..m],
            Store::Heap(v) => &v[..m],
        }
    }

    fn data_mut(&mut self) -> &mut [f64] {
        let m = self.n + self.n * self.n;
        match &mut self.d {
            Store::Inline(a) => &mut a[..m],
            Store::Heap(v) => &mut v[..m],
        }
    }

    /// Gradient, as a slice of n entries.
    pub fn grad(&self) -> &[f64] {
        &self.data()[..self.n]
    }

    /// Gradient.
    pub fn g(&self) -> DVectorView<'_, f64> {
        DVectorView::from_slice(self.grad(), self.n)
    }

    /// Hessian (symmetric).
    pub fn h(&self) -> DMatrixView<'_, f64> {
        DMatrixView::from_slice(&self.data()[self.n..], self.n, self.n)
    }

    /// A jet in the same variables from value v and a rule for each buffer entry.
    fn build(&self, v: f64, f: impl Fn(&[f64], &mut [f64])) -> Jet {
        let mut out = Jet::constant(v, self.n);
        f(self.data(), out.data_mut());
        out
    }

    /// Entry-wise combination of two jets in the same variables.
    fn zip(&self, o: &Jet, v: f64, f: impl Fn(f64, f64) -> f64) -> Jet {
        debug_assert_eq!(self.n, o.n, "jets in different variables");
        let b = o.data();
        self.build(v, |a, out| {
            for ((r, x), y) in out.iter_mut().zip(a).zip(b) {
                *r = f(*x, *y);
            }
        })
    }

    /// self + other.
    pub fn add(&self, o: &Jet) -> Jet {
        self.zip(o, self.v + o.v, |x, y| x + y)
    }

    /// self − other.
    pub fn sub(&self, o: &Jet) -> Jet {
        self.zip(o, self.v - o.v, |x, y| x - y)
    }

    /// self · s for a constant s.
    pub fn scale(&self, s: f64) -> Jet {
        self.build(self.v * s, |a, out| {
            for (r, x) in out.iter_mut().zip(a) {
                *r = x * s;
            }
        })
    }

    /// self + c for a constant c.
    pub fn offset(&self, c: f64) -> Jet {
        let mut out = self.clone();
        out.v += c;
        out
    }

    /// self · other: ∇(ab) = a∇b + b∇a, ∇²(ab) = a∇²b + b∇²a + ∇a∇bᵀ + ∇b∇aᵀ.
    pub fn mul(&self, o: &Jet) -> Jet {
        debug_assert_eq!(self.n, o.n, "jets in different variables");
        let n = self.n;
        let (av, bv) = (self.v, o.v);
        let b = o.data();
        self.build(av * bv, |a, out| {
            let (ga, gb) = (&a[..n], &b[..n]);
            for i in 0..n {
                out[i] = av * gb[i] + bv * ga[i];
            }
            for j in 0..n {
                for i in 0..n {
                    let k = n + i + n * j;
                    out[k] = av * b[k] + bv * a[k] + ga[i] * gb[j] + gb[i] * ga[j];
                }
            }
        })
    }

    /// f(self) given f, f′, f″ at the value.
    pub fn map(&self, f: f64, df: f64, d2f: f64) -> Jet {
        let n = self.n;
        self.build(f, |a, out| {
            let g = &a[..n];
            for i in 0..n {
                out[i] = df * g[i];
            }
            for j in 0..n {
                for i in 0..n {
                    let k = n + i + n * j;
                    out[k] = df * a[k] + d2f * g[i] * g[j];
                }
            }
        })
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

    /// The fixed pose `local` (constants) in the parent frame: self ∘ local.
    pub fn compose_fixed(&self, local: crate::math::pose::Pose) -> PoseJet {
        let (x, y) = self.point([local.x, local.y]);
        PoseJet {
            x,
            y,
            angle: self.angle.offset(local.angle),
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
        Jet::variable(v, i, n)
    }

    #[test]
    fn product_rule_and_chain_rule() {
        // f = sin(x·y) + √(x): check against hand derivatives at (0.7, 1.3).
        let (x, y) = (var(0.7, 0, 2), var(1.3, 1, 2));
        let f = x.mul(&y).sin_cos().0.add(&x.sqrt());
        let (a, b) = (0.7f64, 1.3f64);
        let c = (a * b).cos();
        let s = (a * b).sin();
        assert!((f.g()[0] - (b * c + 0.5 / a.sqrt())).abs() < 1e-14);
        assert!((f.g()[1] - a * c).abs() < 1e-14);
        assert!((f.h()[(0, 0)] - (-b * b * s - 0.25 * a.powf(-1.5))).abs() < 1e-13);
        assert!((f.h()[(0, 1)] - (c - a * b * s)).abs() < 1e-14);
        assert!((f.h()[(1, 0)] - f.h()[(0, 1)]).abs() < 1e-15);
        assert!((f.h()[(1, 1)] - (-a * a * s)).abs() < 1e-14);
    }

    #[test]
    fn heap_jets_match_inline_jets() {
        // The same expression in 2 variables and embedded in 12 (heap storage).
        let f = |n: usize| {
            let (x, y) = (var(0.7, 0, n), var(1.3, 1, n));
            let (s, c) = x.mul(&y).sin_cos();
            s.mul(&c).add(&x.sqrt().scale(2.0)).sub(&y.offset(0.5))
        };
        let (small, big) = (f(2), f(12));
        assert_eq!(small.v, big.v);
        for i in 0..2 {
            assert_eq!(small.g()[i], big.g()[i]);
            for j in 0..2 {
                assert_eq!(small.h()[(i, j)], big.h()[(i, j)]);
            }
        }
        assert!(big.g().rows(2, 10).iter().all(|&x| x == 0.0));
        assert!(big.h().columns(2, 10).iter().all(|&x| x == 0.0));
    }
}
