//! Elliptic integrals and Jacobi elliptic functions, generic over a scalar type so that the
//! same code gives values (`f64`) and exact first derivatives ([`DualN`], forward mode in N
//! directions) — the closed-form elastica ([`crate::models::elastica::closed`]) needs both.
//!
//! Everything is in the parameter m = k² together with its complement m_c = 1 − m, passed
//! separately so that m close to 1 loses nothing to cancellation.
//!
//! * Carlson's symmetric integrals R_F and R_D by duplication (Carlson 1995, *Numer.
//!   Algorithms* 10; DLMF 19.36.1 and 19.36.2), relative error ≈ 1e-16. The first
//!   duplication step takes the square roots of the arguments from the caller, so that an
//!   argument written as a square (cos²φ) keeps a finite derivative where it vanishes.
//! * Legendre's forms (DLMF 19.25.5, 19.25.7–19.25.10), for |φ| ≤ π/2:
//!   F(φ|m) = s R_F(c², Δ², 1), D(φ|m) = ∫₀^φ sin²t/Δ dt = (F − E)/m = (s³/3) R_D(c², Δ², 1),
//!   B(φ|m) = ∫₀^φ cos²t/Δ dt = (E − m_c F)/m = (m_c s³/3) R_D(c², 1, Δ²) + s c/Δ,
//!   with s = sin φ, c = cos φ, Δ² = 1 − m s² = c² + m_c s². B + D = F; E = B + m_c D.
//!   Any φ by quasi-periodicity: with φ = jπ + r, |r| ≤ π/2, G(φ) = 2j G(π/2) + G(r) for G
//!   in {F, D, B}; the complete values are K = R_F(0, m_c, 1), D(π/2) = R_D(0, m_c, 1)/3,
//!   B(π/2) = m_c R_D(0, 1, m_c)/3 (DLMF 19.25.1).
//! * sn, cn, dn by the descending Landen (Gauss) transformation in Bulirsch's form, which
//!   works from m_c directly (Bulirsch 1965, *Numer. Math.* 7; the `sncndn` of Numerical
//!   Recipes), and the continuous amplitude am(u) = atan2(sn, cn) + 2πn with n fixed by
//!   am(u) − πu/(2K) ∈ (−π/2, π/2).
//!
//! In the arc-length integrals of the elastica these appear as ∫₀^u sn² = D(am u) and
//! ∫₀^u cn² = B(am u) (du = dφ/Δ), which carry no cancellation for any m.

use std::f64::consts::PI;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// A scalar the elliptic functions can be evaluated in: `f64`, or [`Dual`] for derivatives.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant.
    fn cst(v: f64) -> Self;
    /// The value (derivatives dropped).
    fn val(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// (sin, cos).
    fn sin_cos(self) -> (Self, Self);
    /// Four-quadrant arctangent of self / x.
    fn atan2(self, x: Self) -> Self;
    /// Absolute value (by the sign of the value).
    fn abs(self) -> Self {
        if self.val() < 0.0 {
            -self
        } else {
            self
        }
    }
}

impl Real for f64 {
    fn cst(v: f64) -> Self {
        v
    }
    fn val(self) -> f64 {
        self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    fn atan2(self, x: Self) -> Self {
        f64::atan2(self, x)
    }
}

/// A value with its derivatives in N directions (forward-mode automatic differentiation):
/// exact first derivatives of whatever is computed with it. Each direction's derivative is
/// computed by the same operations whatever N, so a [`DualN<1>`] seeded in one variable gives
/// bit for bit that variable's derivative of a [`Dual`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DualN<const N: usize> {
    /// Value.
    pub v: f64,
    /// Derivatives.
    pub d: [f64; N],
}

/// Three directions: the closed-form elastica's (κ₀, a, b).
pub type Dual = DualN<3>;

impl<const N: usize> DualN<N> {
    /// The independent variable number `i` (0..N) at value `v`.
    pub fn var(v: f64, i: usize) -> Self {
        let mut d = [0.0; N];
        d[i] = 1.0;
        Self { v, d }
    }
    /// Value v with derivatives scaled from `self`'s: the chain rule with f(self) = v and
    /// f′(self) = slope.
    #[inline(always)]
    fn chain(self, v: f64, slope: f64) -> Self {
        Self {
            v,
            d: self.d.map(|x| x * slope),
        }
    }
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> [f64; N] {
        std::array::from_fn(|i| f(self.d[i], o.d[i]))
    }
}

impl<const N: usize> Add for DualN<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self {
            v: self.v + o.v,
            d: self.zip(o, |x, y| x + y),
        }
    }
}
impl<const N: usize> Sub for DualN<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self {
            v: self.v - o.v,
            d: self.zip(o, |x, y| x - y),
        }
    }
}
impl<const N: usize> Mul for DualN<N> {
    type Output = Self;
    #[inline(always)]
    // The product rule.
    #[allow(clippy::suspicious_arithmetic_impl)]
    fn mul(self, o: Self) -> Self {
        let (a, b) = (self.v, o.v);
        Self {
            v: a * b,
            d: self.zip(o, |x, y| x * b + a * y),
        }
    }
}
impl<const N: usize> Div for DualN<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let r = 1.0 / o.v;
        // The value as f64 computes it, so values agree bit for bit with the f64 path.
        let v = self.v / o.v;
        Self {
            v,
            d: self.zip(o, |x, y| (x - v * y) * r),
        }
    }
}
impl<const N: usize> Neg for DualN<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self {
            v: -self.v,
            d: self.d.map(|x| -x),
        }
    }
}
impl<const N: usize> Add<f64> for DualN<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: f64) -> Self {
        Self {
            v: self.v + o,
            d: self.d,
        }
    }
}
impl<const N: usize> Sub<f64> for DualN<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: f64) -> Self {
        Self {
            v: self.v - o,
            d: self.d,
        }
    }
}
impl<const N: usize> Mul<f64> for DualN<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: f64) -> Self {
        self.chain(self.v * o, o)
    }
}
impl<const N: usize> Div<f64> for DualN<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: f64) -> Self {
        self.chain(self.v / o, 1.0 / o)
    }
}

impl<const N: usize> Real for DualN<N> {
    fn cst(v: f64) -> Self {
        Self { v, d: [0.0; N] }
    }
    fn val(self) -> f64 {
        self.v
    }
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        self.chain(r, 0.5 / r)
    }
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.v.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    fn atan2(self, x: Self) -> Self {
        // d atan2(y, x) = (x dy − y dx)/(x² + y²).
        let r = 1.0 / (self.v * self.v + x.v * x.v);
        let (a, b) = (x.v * r, -self.v * r);
        Self {
            v: self.v.atan2(x.v),
            d: self.zip(x, |dy, dx| a * dy + b * dx),
        }
    }
}

/// Carlson's R_F(x, y, z) = ½∫₀^∞ dt/√((t+x)(t+y)(t+z)), with the square roots of the
/// arguments given (sx² = x etc.). Arguments ≥ 0, at most one zero.
pub fn rf<T: Real>(x: T, y: T, z: T, sx: T, sy: T, sz: T) -> T {
    let (x0, y0, z0) = (x.val(), y.val(), z.val());
    let (xi, yi) = (x, y);
    let a0 = (x + y + z) / 3.0;
    // Stop when 4⁻ⁿ Q < |Aₙ|, Q = (3r)^(−1/6) max|A₀ − ·|, r = 1e-16 (Carlson 1995 eq. 2.2).
    let mut q = 1.0 / (3e-16f64).powf(1.0 / 6.0)
        * (a0.val() - x0)
            .abs()
            .max((a0.val() - y0).abs())
            .max((a0.val() - z0).abs());
    let (mut x, mut y, mut z, mut a) = (x, y, z, a0);
    let (mut sx, mut sy, mut sz) = (sx, sy, sz);
    let mut pow = 1.0;
    for _ in 0..40 {
        if q < a.val().abs() {
            break;
        }
        let lam = sx * sy + sx * sz + sy * sz;
        x = (x + lam) * 0.25;
        y = (y + lam) * 0.25;
        z = (z + lam) * 0.25;
        a = (a + lam) * 0.25;
        q *= 0.25;
        pow *= 0.25;
        sx = x.sqrt();
        sy = y.sqrt();
        sz = z.sqrt();
    }
    let _ = z;
    let xx = (a0 - xi) * pow / a;
    let yy = (a0 - yi) * pow / a;
    let zz = -(xx + yy);
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    (e2 * (-1.0 / 10.0) + e3 * (1.0 / 14.0) + e2 * e2 * (1.0 / 24.0) - e2 * e3 * (3.0 / 44.0) + 1.0)
        / a.sqrt()
}

/// Carlson's R_D(x, y, z) = (3/2)∫₀^∞ dt/((t+z)√((t+x)(t+y)(t+z))), with the square roots of
/// the arguments given. x, y ≥ 0 (at most one zero), z > 0.
pub fn rd<T: Real>(x: T, y: T, z: T, sx: T, sy: T, sz: T) -> T {
    let (x0, y0, z0) = (x.val(), y.val(), z.val());
    let (xi, yi) = (x, y);
    let a0 = (x + y + z * 3.0) / 5.0;
    let mut q = 1.0 / (1e-16f64 / 4.0).powf(1.0 / 6.0)
        * (a0.val() - x0)
            .abs()
            .max((a0.val() - y0).abs())
            .max((a0.val() - z0).abs());
    let (mut x, mut y, mut z, mut a) = (x, y, z, a0);
    let (mut sx, mut sy, mut sz) = (sx, sy, sz);
    let mut pow = 1.0;
    let mut sum = T::cst(0.0);
    for _ in 0..40 {
        if q < a.val().abs() {
            break;
        }
        let lam = sx * sy + sx * sz + sy * sz;
        sum = sum + T::cst(pow) / (sz * (z + lam));
        x = (x + lam) * 0.25;
        y = (y + lam) * 0.25;
        z = (z + lam) * 0.25;
        a = (a + lam) * 0.25;
        q *= 0.25;
        pow *= 0.25;
        sx = x.sqrt();
        sy = y.sqrt();
        sz = z.sqrt();
    }
    let xx = (a0 - xi) * pow / a;
    let yy = (a0 - yi) * pow / a;
    let zz = -(xx + yy) / 3.0;
    let xy = xx * yy;
    let z2 = zz * zz;
    let e2 = xy - z2 * 6.0;
    let e3 = (xy * 3.0 - z2 * 8.0) * zz;
    let e4 = (xy - z2) * z2 * 3.0;
    let e5 = xy * z2 * zz;
    let poly = e2 * (-3.0 / 14.0) + e3 * (1.0 / 6.0) + e2 * e2 * (9.0 / 88.0)
        - e4 * (3.0 / 22.0)
        - e2 * e3 * (9.0 / 52.0)
        + e5 * (3.0 / 26.0)
        + 1.0;
    poly * pow / (a * a.sqrt()) + sum * 3.0
}

/// Complete integral of the first kind K(m) = R_F(0, m_c, 1).
pub fn ellip_k<T: Real>(mc: T) -> T {
    let one = T::cst(1.0);
    rf(T::cst(0.0), mc, one, T::cst(0.0), mc.sqrt(), one)
}

#[cfg(test)]
/// Complete integral of the second kind E(m) = K − (m/3) R_D(0, m_c, 1).
pub fn ellip_e<T: Real>(m: T, mc: T) -> T {
    let one = T::cst(1.0);
    let (z, smc) = (T::cst(0.0), mc.sqrt());
    rf(z, mc, one, z, smc, one) - m * rd(z, mc, one, z, smc, one) / 3.0
}

/// Which of (F, D, B) to compute.
type Want = [bool; 3];

/// The incomplete integrals (F, D, B) of the module docs at |φ| ≤ π/2 (zero where not
/// wanted).
fn fdb_reduced<T: Real>(phi: T, mc: T, want: Want) -> (T, T, T) {
    let (s, c) = phi.sin_cos();
    let c = c.abs();
    let (s2, c2) = (s * s, c * c);
    let d2 = c2 + mc * s2;
    let dl = d2.sqrt();
    let (one, zero) = (T::cst(1.0), T::cst(0.0));
    let s3 = s2 * s;
    let f = if want[0] {
        s * rf(c2, d2, one, c, dl, one)
    } else {
        zero
    };
    let dd = if want[1] {
        s3 * rd(c2, d2, one, c, dl, one) / 3.0
    } else {
        zero
    };
    let bb = if want[2] {
        mc * s3 * rd(c2, one, d2, c, one, dl) / 3.0 + s * c / dl
    } else {
        zero
    };
    (f, dd, bb)
}

fn integrals<T: Real>(phi: T, mc: T, want: Want) -> (T, T, T) {
    let j = (phi.val() / PI).round();
    if j == 0.0 {
        return fdb_reduced(phi, mc, want);
    }
    let (f, d, b) = fdb_reduced(phi - j * PI, mc, want);
    let (kf, kd, kb) = complete_wanted(mc, want);
    (f + kf * (2.0 * j), d + kd * (2.0 * j), b + kb * (2.0 * j))
}

#[cfg(test)]
/// Incomplete integrals for any real φ: F(φ|m), D(φ|m) = ∫₀^φ sin²/Δ and
/// B(φ|m) = ∫₀^φ cos²/Δ (see the module docs). `m` is implied by `mc`.
pub fn incomplete<T: Real>(phi: T, m: T, mc: T) -> (T, T, T) {
    let _ = m;
    integrals(phi, mc, [true; 3])
}

/// D(φ|m) alone (any real φ).
pub fn incomplete_d<T: Real>(phi: T, mc: T) -> T {
    integrals(phi, mc, [false, true, false]).1
}

/// (D, B)(φ|m) alone (any real φ).
pub fn incomplete_db<T: Real>(phi: T, mc: T) -> (T, T) {
    let (_, d, b) = integrals(phi, mc, [false, true, true]);
    (d, b)
}

fn complete_wanted<T: Real>(mc: T, want: Want) -> (T, T, T) {
    let (z, one, smc) = (T::cst(0.0), T::cst(1.0), mc.sqrt());
    let k = if want[0] {
        rf(z, mc, one, z, smc, one)
    } else {
        z
    };
    let d = if want[1] {
        rd(z, mc, one, z, smc, one) / 3.0
    } else {
        z
    };
    let b = if want[2] {
        mc * rd(z, one, mc, z, one, smc) / 3.0
    } else {
        z
    };
    (k, d, b)
}

/// Incomplete integral of the first kind F(φ|m), any real φ.
pub fn ellip_f<T: Real>(phi: T, m: T, mc: T) -> T {
    let _ = m;
    let j = (phi.val() / PI).round();
    let (s, c) = (phi - j * PI).sin_cos();
    let c = c.abs();
    let one = T::cst(1.0);
    let d2 = c * c + mc * s * s;
    let f = s * rf(c * c, d2, one, c, d2.sqrt(), one);
    if j == 0.0 {
        f
    } else {
        f + ellip_k(mc) * (2.0 * j)
    }
}

#[cfg(test)]
/// Incomplete integral of the second kind E(φ|m), any real φ.
pub fn ellip_e_inc<T: Real>(phi: T, m: T, mc: T) -> T {
    let (f, d, _) = incomplete(phi, m, mc);
    f - m * d
}

/// Jacobi elliptic functions at u for parameter m (0 ≤ m < 1, complement `mc` = 1 − m > 0):
/// (sn, cn, dn, am), am continuous in u.
pub fn jacobi<T: Real>(u: T, m: T, mc: T) -> (T, T, T, T) {
    let _ = m;
    // Descending Landen: AGM(1, √m_c) with the intermediate values kept.
    const CA: f64 = 1e-9;
    let mut em = [T::cst(0.0); 16];
    let mut en = [T::cst(0.0); 16];
    let mut a = T::cst(1.0);
    let mut emc = mc;
    let mut c = a;
    let mut l = 0;
    for i in 0..16 {
        l = i;
        em[i] = a;
        emc = emc.sqrt();
        en[i] = emc;
        c = (a + emc) * 0.5;
        if (a.val() - emc.val()).abs() <= CA * a.val() {
            break;
        }
        emc = emc * a;
        a = c;
    }
    // c = AGM = π/(2K); uc = πu/(2K).
    let uc = u * c;
    let (s0, c0) = uc.sin_cos();
    let (sn, cn, dn);
    if s0.val() != 0.0 {
        let mut a = c0 / s0;
        let mut cc = c * a;
        let mut dn_ = T::cst(1.0);
        for ii in (0..=l).rev() {
            let b = em[ii];
            a = a * cc;
            cc = cc * dn_;
            dn_ = (en[ii] + a) / (b + a);
            a = cc / b;
        }
        let r = T::cst(1.0) / (cc * cc + 1.0).sqrt();
        let s = if s0.val() >= 0.0 { r } else { -r };
        sn = s;
        cn = cc * s;
        dn = dn_;
    } else {
        // u c = jπ: sn = 0, cn = ±1, dn = 1 (sin(uc)/c keeps d sn/du = cn).
        sn = s0 / c;
        cn = c0;
        dn = T::cst(1.0);
    }
    let base = sn.atan2(cn);
    let n = ((uc.val() - base.val()) / (2.0 * PI)).round();
    (sn, cn, dn, base + 2.0 * PI * n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
        // Composite Gauss–Legendre 5-point on 200 panels.
        let x = [
            0.0,
            0.538_469_310_105_683_1,
            -0.538_469_310_105_683_1,
            0.906_179_845_938_664,
            -0.906_179_845_938_664,
        ];
        let w = [
            0.568_888_888_888_888_9,
            0.478_628_670_499_366_5,
            0.478_628_670_499_366_5,
            0.236_926_885_056_189_1,
            0.236_926_885_056_189_1,
        ];
        let n = 2000;
        let h = (b - a) / n as f64;
        let mut s = 0.0;
        for i in 0..n {
            let c = a + (i as f64 + 0.5) * h;
            for j in 0..5 {
                s += w[j] * f(c + 0.5 * h * x[j]);
            }
        }
        0.5 * h * s
    }

    #[test]
    fn complete_integrals_known_values() {
        // K(1/2), E(1/2) (m = 1/2) and Legendre's relation E K' + E' K − K K' = π/2.
        let k = ellip_k(0.5);
        let e = ellip_e(0.5, 0.5);
        assert!((k - 1.854_074_677_301_372).abs() < 2e-15, "{k}");
        assert!((e - 1.350_643_881_047_675_5).abs() < 2e-15, "{e}");
        for &m in &[1e-6, 0.1, 0.3, 0.7, 0.9, 0.999_999] {
            let mc = 1.0 - m;
            let (k, e, kp, ep) = (ellip_k(mc), ellip_e(m, mc), ellip_k(m), ellip_e(mc, m));
            let l = e * kp + ep * k - k * kp;
            assert!((l - PI / 2.0).abs() < 1e-14, "m={m}: {l}");
            // Series K = π/2 (1 + m/4 + 9m²/64 + …) for small m.
        }
        let m: f64 = 1e-3;
        let series = PI / 2.0
            * (1.0
                + m / 4.0
                + 9.0 * m * m / 64.0
                + 25.0 * m.powi(3) / 256.0
                + 1225.0 * m.powi(4) / 16384.0);
        assert!((ellip_k(1.0 - m) - series).abs() < 1e-15);
        // Near m = 1: K ≈ ln(4/k′) + (ln(4/k′) − 1) m_c/4.
        let mc: f64 = 1e-12;
        let l = (4.0 / mc.sqrt()).ln();
        assert!((ellip_k(mc) - (l + (l - 1.0) * mc / 4.0)).abs() < 1e-13);
    }

    #[test]
    fn incomplete_integrals_match_quadrature() {
        for &m in &[0.0, 0.2, 0.5, 0.9, 0.999] {
            let mc = 1.0 - m;
            for &phi in &[0.3, 1.0, 1.5, FRAC_PI_2_, 2.5, -4.0, 7.0] {
                let (f, d, b) = incomplete(phi, m, mc);
                assert_eq!(incomplete_d(phi, mc), d);
                assert_eq!(incomplete_db(phi, mc), (d, b));
                let del = |t: f64| (1.0 - m * t.sin().powi(2)).sqrt();
                let fq = quad(|t| 1.0 / del(t), 0.0, phi);
                let dq = quad(|t| t.sin().powi(2) / del(t), 0.0, phi);
                let bq = quad(|t| t.cos().powi(2) / del(t), 0.0, phi);
                // (The quadrature itself is good to a few 1e-14.)
                assert!((f - fq).abs() < 1e-12, "F m={m} φ={phi}: {f} vs {fq}");
                assert!((d - dq).abs() < 1e-12, "D m={m} φ={phi}: {d} vs {dq}");
                assert!((b - bq).abs() < 1e-12, "B m={m} φ={phi}: {b} vs {bq}");
                let eq = quad(del, 0.0, phi);
                assert!((ellip_e_inc(phi, m, mc) - eq).abs() < 1e-12);
                assert!((b + d - f).abs() < 1e-14 * (1.0 + f.abs()));
            }
        }
    }
    const FRAC_PI_2_: f64 = std::f64::consts::FRAC_PI_2;

    #[test]
    fn jacobi_identities_and_inverse() {
        for &m in &[0.0, 1e-8, 0.3, 0.8, 0.99, 1.0 - 1e-10] {
            let mc = 1.0 - m;
            for &u in &[0.0, 0.1, 0.9, 1.7, 3.0, -2.2, 11.0, 40.0] {
                let (sn, cn, dn, am) = jacobi(u, m, mc);
                assert!((sn * sn + cn * cn - 1.0).abs() < 1e-15);
                assert!((dn * dn + m * sn * sn - 1.0).abs() < 1e-15);
                assert!((am.sin() - sn).abs() < 1e-14 && (am.cos() - cn).abs() < 1e-14);
                // F(am u) = u (the amplitude is the inverse of F; dF/dφ = 1/dn).
                let back = ellip_f(am, m, mc);
                assert!(
                    (back - u).abs() < 1e-14 * (1.0 + u.abs()) / dn,
                    "m={m} u={u}: {back}"
                );
                // d sn/du = cn dn, d cn/du = −sn dn, d dn/du = −m sn cn, d am/du = dn.
                let (s, c, d, a) = jacobi(Dual::var(u, 0), Dual::cst(m), Dual::cst(mc));
                assert!((s.d[0] - cn * dn).abs() < 1e-13, "m={m} u={u}");
                assert!((c.d[0] + sn * dn).abs() < 1e-13);
                assert!((d.d[0] + m * sn * cn).abs() < 1e-13);
                assert!((a.d[0] - dn).abs() < 1e-13);
            }
        }
        // m = 0: circular functions; m → 1: hyperbolic.
        let (sn, cn, dn, _) = jacobi(0.7, 0.0, 1.0);
        assert!((sn - 0.7f64.sin()).abs() < 1e-15 && (cn - 0.7f64.cos()).abs() < 1e-15);
        assert_eq!(dn, 1.0);
        let (sn, cn, dn, _) = jacobi(0.7, 1.0 - 1e-14, 1e-14);
        assert!((sn - 0.7f64.tanh()).abs() < 1e-13 && (cn - 1.0 / 0.7f64.cosh()).abs() < 1e-13);
        assert!((dn - cn).abs() < 1e-13);
        // sn(K) = 1.
        let k = ellip_k(0.5);
        let (sn, cn, _, am) = jacobi(k, 0.5, 0.5);
        assert!((sn - 1.0).abs() < 1e-15 && cn.abs() < 1e-15 && (am - FRAC_PI_2_).abs() < 1e-15);
    }

    #[test]
    fn derivatives_in_the_parameter_match_differences() {
        // ∂/∂m of K, E, F, D, B, sn by central differences.
        let h = 1e-6;
        for &m in &[0.1, 0.5, 0.95] {
            let dm = Dual::var(m, 0);
            let dmc = Dual::cst(1.0) - dm;
            let k = ellip_k(dmc);
            let fd = (ellip_k(1.0 - m - h) - ellip_k(1.0 - m + h)) / (2.0 * h);
            assert!(
                (k.d[0] - fd).abs() < 1e-8 * (1.0 + fd.abs()),
                "{} {fd}",
                k.d[0]
            );
            let (f, d, b) = incomplete(Dual::cst(2.0), dm, dmc);
            let p = incomplete(2.0, m + h, 1.0 - m - h);
            let q = incomplete(2.0, m - h, 1.0 - m + h);
            for (x, (pp, qq)) in [(f, (p.0, q.0)), (d, (p.1, q.1)), (b, (p.2, q.2))] {
                let fd = (pp - qq) / (2.0 * h);
                assert!((x.d[0] - fd).abs() < 1e-8 * (1.0 + fd.abs()));
            }
            let (sn, _, _, _) = jacobi(Dual::cst(2.3), dm, dmc);
            let fd =
                (jacobi(2.3, m + h, 1.0 - m - h).0 - jacobi(2.3, m - h, 1.0 - m + h).0) / (2.0 * h);
            assert!((sn.d[0] - fd).abs() < 1e-8 * (1.0 + fd.abs()));
        }
    }
}
