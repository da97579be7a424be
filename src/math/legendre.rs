//! Shifted Legendre polynomials on [0, 1] and their integrals: the curvature basis of the
//! smooth curvature model (paper 001, eqs 5–6).

/// Values of the shifted Legendre polynomials P̃ₙ(t) = Pₙ(2t − 1), n = 0..count, at t.
pub fn shifted(t: f64, count: usize, out: &mut [f64]) {
    let x = 2.0 * t - 1.0;
    if count == 0 {
        return;
    }
    out[0] = 1.0;
    if count > 1 {
        out[1] = x;
    }
    for n in 2..count {
        let k = n as f64;
        out[n] = ((2.0 * k - 1.0) * x * out[n - 1] - (k - 1.0) * out[n - 2]) / k;
    }
}

/// Integrals Φₙ(t) = ∫₀ᵗ P̃ₙ(τ) dτ, n = 0..count (eq. 6 in units of L): Φ₀ = t and
/// Φₙ = (Pₙ₊₁ − Pₙ₋₁)(2t − 1) / (2(2n + 1)) for n ≥ 1, which vanish at t = 1 (eq. 7).
pub fn integrated(t: f64, count: usize, out: &mut [f64]) {
    let mut p = [0.0f64; 32];
    let m = count + 1;
    debug_assert!(m <= p.len());
    shifted(t, m, &mut p[..m]);
    for n in 0..count {
        out[n] = if n == 0 {
            t
        } else {
            (p[n + 1] - p[n - 1]) / (2.0 * (2.0 * n as f64 + 1.0))
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_paper_eq6() {
        // φ basis of eq. 6 with L = 1: t, t² − t, 2t³ − 3t² + t.
        let t = 0.3;
        let mut phi = [0.0; 3];
        integrated(t, 3, &mut phi);
        assert!((phi[0] - t).abs() < 1e-15);
        assert!((phi[1] - (t * t - t)).abs() < 1e-15);
        assert!((phi[2] - (2.0 * t * t * t - 3.0 * t * t + t)).abs() < 1e-15);
        let mut end = [0.0; 8];
        integrated(1.0, 8, &mut end);
        assert!((end[0] - 1.0).abs() < 1e-15);
        for v in &end[1..] {
            assert!(v.abs() < 1e-14);
        }
    }

    #[test]
    fn matches_paper_eq5() {
        let t = 0.7;
        let mut p = [0.0; 3];
        shifted(t, 3, &mut p);
        assert!((p[1] - (2.0 * t - 1.0)).abs() < 1e-15);
        assert!((p[2] - (6.0 * t * t - 6.0 * t + 1.0)).abs() < 1e-15);
    }
}
