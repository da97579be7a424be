//! The exact elastica in closed form (Jacobi elliptic functions): a drop-in replacement for
//! the integration of [`crate::models::elastica::shoot`] that gives the same [`Shot`] — tip state,
//! energy, the variational blocks ∂(θ, κ, x, y)(1)/∂(κ₀, a, b), the conjugate-point test,
//! max |θ| and shape samples — in about a microsecond instead of a DOPRI5 run.
//!
//! # Derivation
//!
//! Non-dimensional (EI = L = 1), s ∈ [0, 1], θ(0) = 0, κ = θ′, total force (a, b):
//!
//! (1) θ″ = a sin θ − b cos θ (as in [`crate::models::elastica`]).
//!
//! With F = |(a, b)| and (a, b) = F(cos α, sin α), a sin θ − b cos θ = F sin(θ − α). Put
//! φ = θ − α − π; then
//!
//! (2) φ″ = −F sin φ, φ′ = κ, φ(0) = φ₀ = −α − π, i.e. (cos φ₀, sin φ₀) = (−a, b)/F,
//!
//! the pendulum with its stable rest (φ = 0) where the beam points against the force. We take
//! φ₀ ∈ (−π, π]; its half angle has c₀ = cos(φ₀/2) ≥ 0 and p = sin(φ₀/2), from
//! (c₀, p) ∝ (F − a, b) (a ≤ 0) or ∝ ±(b, F + a) (a > 0), which never cancels. The first
//! integral of (2) is φ′² = κ₀² + 4F(sin²(φ₀/2) − sin²(φ/2)); with ω = √F, q = κ₀/(2ω),
//!
//! (3) φ′² = 4F(m − sin²(φ/2)), m = k² = p² + q², m_c = 1 − m = (c₀ − q)(c₀ + q).
//!
//! **Inflectional case** (m < 1, libration): sin(φ/2) = k sn(u | m), cos(φ/2) = dn(u), and
//! φ′ = 2kω cn(u) with u = u₀ + ωs (differentiate sin(φ/2) and use (3)). At s = 0,
//! k sn u₀ = p, k cn u₀ = q, dn u₀ = c₀. The addition theorems (DLMF 22.8.1–3) then give the
//! tip, u₁ = u₀ + ω, from sn, cn, dn of ω alone (no u₀, which is undefined at k = 0):
//!
//! (4) P₁ = k sn u₁ = (p cn_ω dn_ω + q c₀ sn_ω)/Δ, Q₁ = k cn u₁ = (q cn_ω − p c₀ sn_ω dn_ω)/Δ,
//!     dn u₁ = √(m_c + Q₁²), Δ = 1 − p² sn_ω² = c₀² + p² cn_ω²,
//!
//! so κ(1) = 2ω Q₁ and θ(1) = φ(1) − φ₀ = 2[atan2(P₁, dn u₁) − atan2(p, c₀)] (both half
//! angles lie in (−π/2, π/2)). For the position, θ = φ − φ₀ gives
//! (x, y)(1) = (X cos φ₀ + Y sin φ₀, Y cos φ₀ − X sin φ₀) with X = ∫cos φ, Y = ∫sin φ:
//!
//! (5) Y = −∫φ″/F = (κ₀ − κ(1))/F,
//!     X = ∫(1 − 2m sn²) ds = 1 − (2/ω) m ΔS, m ΔS = m S(ω) + p sn_ω P₁,
//!
//! where S(u) = ∫₀^u sn² = D(am u | m) and the addition theorem of the epsilon function
//! (DLMF 22.16.27), ℰ(u + v) = ℰ(u) + ℰ(v) − m sn u sn v sn(u + v), gives
//! S(u + v) = S(u) + S(v) + sn u sn v sn(u + v). Likewise with C(u) = ∫₀^u cn² = B(am u | m)
//! and C(u + v) = C(u) + C(v) − sn u sn v sn(u + v), the strain energy is
//!
//! (6) U = ∫κ²/2 = 2ω (m C(ω) − p sn_ω P₁).
//!
//! **Non-inflectional case** (m > 1, rotation): κ keeps the sign σ of κ₀. With ψ = σφ,
//! W = ω√m = √(κ₀²/4 + F p²), m̃ = 1/m and m̃_c = −m_c/m: sin(ψ/2) = sn(v | m̃),
//! cos(ψ/2) = cn v, |κ| = 2W dn v, v = v₀ + Ws, v₀ = F(ψ₀/2 | m̃), dn v₀ = |q|/√m. Then
//!
//! (7) θ(1) = 2σ am v₁ − φ₀, κ(1) = 2σW dn v₁, X = 1 − (2/W)[D(am v₁) − D(ψ₀/2)],
//!     Y = σ(2/W)(sn² v₁ − sn² v₀)/(dn v₀ + dn v₁), U = 2W(W − m̃ [D(am v₁) − D(ψ₀/2)]),
//!
//! (the Y form avoids dividing dn v₀ − dn v₁ = m̃(sn² v₁ − sn² v₀)/(dn v₀ + dn v₁) by m̃,
//! which vanishes as F → 0). am v₁ runs continuously through as many turns as the load
//! produces.
//!
//! **Derivatives.** Everything above is evaluated in forward-mode dual numbers
//! (`Dual`) seeded in (κ₀, a, b), through the elliptic functions of `crate::math::elliptic`, so
//! the variational blocks are the exact derivatives of the closed form.
//!
//! **Stability (conjugate points).** h = ∂θ/∂κ₀ and κ = θ′ both solve the Jacobi equation
//! η″ = F cos(θ − α) η (differentiate (1) in κ₀ and in s). By Sturm's separation theorem
//! their zeros interlace. h(0) = 0, so h's first zero z₁ lies beyond κ's first zero s₁ and
//! before its second s₂. Hence, with n the number of zeros of κ in (0, 1]: n = 0 (always so
//! in the rotating case) ⇒ no conjugate point; n ≥ 2 ⇒ one at z₁ < s₂ ≤ 1; n = 1 ⇒ there is
//! one iff h(1) ≤ 0. The zeros of κ are at u = (2j + 1)K, counted from u₀ = F(atan2(p, q) | m).
//! The same points are θ's turning points, which gives max |θ| exactly.
//!
//! **Where it is not used.** Near the separatrix, where K → ∞ and the phase becomes
//! ill-conditioned, and at small force, where ∂/∂(a, b) of the force direction grows like 1/F
//! and cancels: the rounding error of the derivatives grows like 1e-16/(m_c min(F, 1)) (m̃_c
//! when rotating), so [`shoot_closed`] returns `None` when m_c min(F, 1) < [`SEPARATRIX`] or
//! F < [`F_MIN`], and the caller integrates the ODE. Measured against a tight reference, the
//! derivatives are then within 2e-11 of the exact ones (tests/closed_form_vs_integrated.rs).

use crate::math::elliptic::{
    ellip_f, ellip_k, incomplete_d, incomplete_db, jacobi, rf, Dual, DualN, Real,
};
use crate::models::elastica::Shot;

/// Smallest m_c min(F, 1) (m̃_c min(F, 1) when rotating) handled in closed form.
pub const SEPARATRIX: f64 = 1e-5;
/// Smallest total force |(a, b)| handled in closed form.
pub const F_MIN: f64 = 1e-2;

/// The tip state of the closed form, with what the stability test and the shape need.
#[derive(Debug, Clone, Copy)]
struct Tip<T> {
    theta: T,
    kappa: T,
    x: T,
    y: T,
    energy: T,
    phase: Phase,
}

/// The phase-plane parameters (values), per case.
#[derive(Debug, Clone, Copy)]
enum Phase {
    /// m < 1.
    Libration {
        m: f64,
        mc: f64,
        p: f64,
        q: f64,
        c0: f64,
        omega: f64,
    },
    /// m > 1, with m̃ = 1/m, m̃_c and σ = sign κ₀.
    Rotation {
        mr: f64,
        mcr: f64,
        sigma: f64,
        w: f64,
        sn0: f64,
        cn0: f64,
        dn0: f64,
    },
}

/// Common data for a case: (cos φ₀, sin φ₀), F, κ₀.
#[derive(Debug, Clone, Copy)]
struct Frame {
    cphi: f64,
    sphi: f64,
    f: f64,
    kappa0: f64,
}

/// The closed form at base curvature `k0` under force (a, b); with `POSITION` false only
/// θ(1), κ(1) and the phase (x, y and energy are left at zero, their elliptic integrals
/// skipped).
fn evaluate<T: Real, const POSITION: bool>(k0: T, a: T, b: T) -> Option<(Tip<T>, Frame)> {
    let f = (a * a + b * b).sqrt();
    if f.val().is_nan() || f.val() < F_MIN || !k0.val().is_finite() {
        return None;
    }
    // Half angle of φ₀ = atan2(b, −a) ∈ (−π, π]: c₀ = cos ≥ 0, p = sin.
    let (c0, p) = if a.val() <= 0.0 {
        let fa = f - a;
        let n = (f * fa * 2.0).sqrt();
        (fa / n, b / n)
    } else {
        let fa = f + a;
        let n = (f * fa * 2.0).sqrt();
        if b.val() >= 0.0 {
            (b / n, fa / n)
        } else {
            (-b / n, -fa / n)
        }
    };
    let (cphi, sphi) = (-a / f, b / f);
    let omega = f.sqrt();
    let q = k0 / (omega * 2.0);
    let m = p * p + q * q;
    let mc = (c0 - q) * (c0 + q);
    let one = T::cst(1.0);
    let (theta, kappa, xx, yy, energy, phase);
    if mc.val() > 0.0 {
        if mc.val() * f.val().min(1.0) < SEPARATRIX {
            return None;
        }
        let (sw, cw, dw, amw) = jacobi(omega, m, mc);
        let den = c0 * c0 + p * p * cw * cw;
        let p1 = (p * cw * dw + q * c0 * sw) / den;
        let q1 = (q * cw - p * c0 * sw * dw) / den;
        let d1 = (mc + q1 * q1).sqrt();
        // θ(1)/2 = φ(1)/2 − φ₀/2, both in (−π/2, π/2).
        let sd = p1 * c0 - d1 * p;
        let cd = d1 * c0 + p1 * p;
        theta = sd.atan2(cd) * 2.0;
        kappa = omega * q1 * 2.0;
        if POSITION {
            let (s_w, c_w) = incomplete_db(amw, mc);
            let ps = p * sw * p1;
            xx = one - (m * s_w + ps) * 2.0 / omega;
            yy = (k0 - kappa) / f;
            energy = omega * (m * c_w - ps) * 2.0;
        } else {
            (xx, yy, energy) = (T::cst(0.0), T::cst(0.0), T::cst(0.0));
        }
        phase = Phase::Libration {
            m: m.val(),
            mc: mc.val(),
            p: p.val(),
            q: q.val(),
            c0: c0.val(),
            omega: omega.val(),
        };
    } else {
        let mr = one / m;
        let mcr = -mc / m;
        if mcr.val().is_nan() || mcr.val() * f.val().min(1.0) < SEPARATRIX {
            return None;
        }
        let sigma = if k0.val() < 0.0 { -1.0 } else { 1.0 };
        let w = (f * m).sqrt();
        let sn0 = p * sigma;
        let dn0 = q.abs() / m.sqrt();
        // v₀ = F(ψ₀/2 | m̃), |ψ₀/2| ≤ π/2: sn v₀ R_F(cn² v₀, dn² v₀, 1).
        let v0 = sn0 * rf(c0 * c0, dn0 * dn0, one, c0, dn0, one);
        let (sn1, _, dn1, am1) = jacobi(v0 + w, mr, mcr);
        let half0 = p.atan2(c0);
        theta = am1 * (2.0 * sigma) - half0 * 2.0;
        kappa = w * dn1 * (2.0 * sigma);
        if POSITION {
            let d1 = incomplete_d(am1, mcr);
            let d0 = incomplete_d(half0 * sigma, mcr);
            let ds = d1 - d0;
            xx = one - ds * 2.0 / w;
            yy = (sn1 * sn1 - sn0 * sn0) * (2.0 * sigma) / (w * (dn0 + dn1));
            energy = w * (w - mr * ds) * 2.0;
        } else {
            (xx, yy, energy) = (T::cst(0.0), T::cst(0.0), T::cst(0.0));
        }
        phase = Phase::Rotation {
            mr: mr.val(),
            mcr: mcr.val(),
            sigma,
            w: w.val(),
            sn0: sn0.val(),
            cn0: c0.val(),
            dn0: dn0.val(),
        };
    }
    let x = xx * cphi + yy * sphi;
    let y = yy * cphi - xx * sphi;
    let tip = Tip {
        theta,
        kappa,
        x,
        y,
        energy,
        phase,
    };
    let frame = Frame {
        cphi: cphi.val(),
        sphi: sphi.val(),
        f: f.val(),
        kappa0: k0.val(),
    };
    Some((tip, frame))
}

/// Turning points of θ (zeros of κ) in (0, 1]: their count and the largest |θ| there.
fn turning(phase: &Phase) -> (u32, f64) {
    match *phase {
        Phase::Rotation { .. } => (0, 0.0),
        Phase::Libration {
            m,
            mc,
            p,
            q,
            c0,
            omega,
        } => {
            let kk = ellip_k(mc);
            let u0 = ellip_f(p.atan2(q), m, mc);
            let j_lo = ((u0 - kk) / (2.0 * kk)).floor() + 1.0;
            let j_hi = ((u0 + omega - kk) / (2.0 * kk)).floor();
            if j_hi < j_lo {
                return (0, 0.0);
            }
            let n = (j_hi - j_lo + 1.0).min(1e9) as u32;
            // At u = (2j + 1)K, sin(φ/2) = (−1)ʲ k: θ = ±φ_max − φ₀.
            let half_max = m.sqrt().atan2(mc.sqrt());
            let half0 = p.atan2(c0);
            let at = |even: bool| {
                let s = if even { 1.0 } else { -1.0 };
                (2.0 * (s * half_max - half0)).abs()
            };
            let even_lo = j_lo.rem_euclid(2.0) == 0.0;
            let top = if n >= 2 {
                at(true).max(at(false))
            } else {
                at(even_lo)
            };
            (n, top)
        }
    }
}

/// Shape samples (x, y) at s = i/n, i = 0..=n, by the addition theorems stepped in u
/// (values only), ending exactly at the tip.
fn shape(tip: &Tip<f64>, fr: &Frame) -> Vec<[f64; 2]> {
    let kmax = match tip.phase {
        Phase::Libration { m, omega, .. } => 2.0 * omega * m.sqrt(),
        Phase::Rotation { w, .. } => 2.0 * w,
    };
    let n = ((12.0 * kmax).ceil() as usize).clamp(32, 2048);
    let mut out = Vec::with_capacity(n + 1);
    out.push([0.0, 0.0]);
    let put = |out: &mut Vec<[f64; 2]>, xx: f64, yy: f64| {
        out.push([xx * fr.cphi + yy * fr.sphi, yy * fr.cphi - xx * fr.sphi]);
    };
    match tip.phase {
        Phase::Libration {
            m,
            mc,
            p,
            q,
            c0,
            omega,
        } => {
            let du = omega / n as f64;
            let (sd, cd, dd, amd) = jacobi(du, m, mc);
            let ms_d = m * incomplete_d(amd, mc);
            let (mut pp, mut qq, mut dn) = (p, q, c0);
            let mut ms = 0.0;
            for i in 1..n {
                let den = dn * dn + pp * pp * cd * cd;
                let pn = (pp * cd * dd + qq * dn * sd) / den;
                let qn = (qq * cd - pp * dn * sd * dd) / den;
                let dnn = (dn * dd - pp * qq * sd * cd) / den;
                ms += ms_d + pp * sd * pn;
                (pp, qq, dn) = (pn, qn, dnn);
                let s = i as f64 / n as f64;
                put(
                    &mut out,
                    s - 2.0 * ms / omega,
                    (fr.kappa0 - 2.0 * omega * qq) / fr.f,
                );
            }
        }
        Phase::Rotation {
            mr,
            mcr,
            sigma,
            w,
            sn0,
            cn0,
            dn0,
            ..
        } => {
            let dv = w / n as f64;
            let (sd, cd, dd, amd) = jacobi(dv, mr, mcr);
            let s_d = incomplete_d(amd, mcr);
            let (mut sn, mut cn, mut dn) = (sn0, cn0, dn0);
            let mut ss = 0.0;
            for i in 1..n {
                let den = dn * dn + mr * sn * sn * cd * cd;
                let snn = (sn * cd * dd + cn * dn * sd) / den;
                let cnn = (cn * cd - sn * sd * dn * dd) / den;
                let dnn = (dn * dd - mr * sn * sd * cn * cd) / den;
                ss += s_d + sn * sd * snn;
                (sn, cn, dn) = (snn, cnn, dnn);
                let s = i as f64 / n as f64;
                put(
                    &mut out,
                    s - 2.0 * ss / w,
                    sigma * 2.0 / w * (sn * sn - sn0 * sn0) / (dn0 + dn),
                );
            }
        }
    }
    out.push([tip.x, tip.y]);
    out
}

/// The elastica with base curvature `kappa0` under total force (a, b) (non-dimensional), in
/// closed form: the same [`Shot`] as [`crate::models::elastica::shoot`] (state with variational
/// blocks, conjugate-point test, max |θ|, and, when `record`, shape samples at equally spaced
/// s). `None` where the closed form is not used (see the module docs).
pub fn shoot_closed(kappa0: f64, a: f64, b: f64, record: bool) -> Option<Shot> {
    let (t, fr) = evaluate::<_, true>(Dual::var(kappa0, 0), Dual::var(a, 1), Dual::var(b, 2))?;
    let mut y = [0.0; 17];
    let comps = [t.theta, t.kappa, t.x, t.y];
    for (i, c) in comps.iter().enumerate() {
        y[i] = c.v;
        for j in 0..3 {
            y[5 + 4 * j + i] = c.d[j];
        }
    }
    y[4] = t.energy.v;
    if y.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let h1 = y[5];
    let (n, top) = turning(&t.phase);
    let conjugate_free = match t.phase {
        Phase::Libration { m: 0.0, omega, .. } => omega < std::f64::consts::PI,
        _ => n <= 1 && h1 > 0.0,
    };
    let max_angle = t.theta.v.abs().max(top);
    let shape = if record {
        let tv = Tip {
            theta: t.theta.v,
            kappa: t.kappa.v,
            x: t.x.v,
            y: t.y.v,
            energy: t.energy.v,
            phase: t.phase,
        };
        shape(&tv, &fr)
    } else {
        Vec::new()
    };
    Some(Shot {
        y,
        conjugate_free,
        shape,
        max_angle,
    })
}

/// Shape samples alone (values, no derivatives) of the elastica with base curvature `kappa0`
/// under force (a, b): the `shape` of [`shoot_closed`] with `record`, at a fraction of its
/// cost; `None` where the closed form is not used.
pub fn shape_closed(kappa0: f64, a: f64, b: f64) -> Option<Vec<[f64; 2]>> {
    let (t, fr) = evaluate::<_, true>(kappa0, a, b)?;
    let pts = shape(&t, &fr);
    pts.iter().flatten().all(|v| v.is_finite()).then_some(pts)
}

/// Tip angle θ(1), tip curvature κ(1) and max |θ| alone (values, no derivatives), or `None`
/// where the closed form is not used.
pub fn tip_closed(kappa0: f64, a: f64, b: f64) -> Option<(f64, f64, f64)> {
    let (t, _) = evaluate::<_, false>(kappa0, a, b)?;
    let (_, top) = turning(&t.phase);
    (t.theta.is_finite() && t.kappa.is_finite()).then_some((
        t.theta,
        t.kappa,
        t.theta.abs().max(top),
    ))
}

/// Tip angle and curvature with their derivatives in κ₀ alone, (θ, ∂θ/∂κ₀, κ, ∂κ/∂κ₀) at s = 1,
/// for the iterations of Newton's method on the shooting residual: bit for bit the same
/// numbers as the [`shoot_closed`] shot (forward mode in one direction, no stability test, no
/// position or energy), at about a quarter of its cost. `None` where the closed form is not
/// used or these values are not finite ([`shoot_closed`] is then `None` too).
pub fn tip_dk(kappa0: f64, a: f64, b: f64) -> Option<[f64; 4]> {
    let (t, _) = evaluate::<_, false>(DualN::<1>::var(kappa0, 0), DualN::cst(a), DualN::cst(b))?;
    let out = [t.theta.v, t.theta.d[0], t.kappa.v, t.kappa.d[0]];
    out.iter().all(|v| v.is_finite()).then_some(out)
}
