//! Gauss–Legendre quadrature on [0, 1], composite over equal panels.

/// Nodes and weights of the n-point Gauss–Legendre rule on [0, 1].
///
/// Nodes are the roots of Pₙ found by Newton's method from Chebyshev guesses
/// (accurate to machine precision for n ≤ 64).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = Vec::with_capacity(n);
    let mut weights = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre_and_derivative(n, x);
            dp = d;
            let dx = p / d;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let (_, d) = legendre_and_derivative(n, x);
        if d.is_finite() {
            dp = d;
        }
        nodes.push(0.5 * (1.0 - x));
        weights.push(1.0 / ((1.0 - x * x) * dp * dp));
    }
    (nodes, weights)
}

/// The n-point rule, computed once per n (n ≤ 16) and cached.
pub fn cached(n: usize) -> (Vec<f64>, Vec<f64>) {
    use std::sync::OnceLock;
    static RULES: [OnceLock<(Vec<f64>, Vec<f64>)>; 17] = [const { OnceLock::new() }; 17];
    match RULES.get(n) {
        Some(cell) => cell.get_or_init(|| gauss_legendre(n)).clone(),
        None => gauss_legendre(n),
    }
}

/// Pₙ(x) and Pₙ'(x) by the three-term recurrence.
fn legendre_and_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (x * p1 - p0) / (x * x - 1.0);
    (p1, d)
}

/// A composite Gauss–Legendre rule on [0, 1]: `panels` equal panels of `order` points.
#[derive(Debug, Clone)]
pub struct Composite {
    /// Quadrature nodes in [0, 1], increasing.
    pub nodes: Vec<f64>,
    /// Weights, summing to 1.
    pub weights: Vec<f64>,
}

impl Composite {
    /// Build the rule.
    pub fn new(order: usize, panels: usize) -> Self {
        let (x, w) = cached(order);
        let h = 1.0 / panels as f64;
        let mut nodes = Vec::with_capacity(order * panels);
        let mut weights = Vec::with_capacity(order * panels);
        for p in 0..panels {
            for i in (0..order).rev() {
                nodes.push((p as f64 + x[i]) * h);
                weights.push(w[i] * h);
            }
        }
        Self { nodes, weights }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly() {
        let (x, w) = gauss_legendre(10);
        for k in 0..20 {
            let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k)).sum();
            assert!((q - 1.0 / (k as f64 + 1.0)).abs() < 1e-14, "k={k}: {q}");
        }
    }

    #[test]
    fn composite_integrates_cosine() {
        let c = Composite::new(8, 4);
        let q: f64 = c
            .nodes
            .iter()
            .zip(&c.weights)
            .map(|(x, w)| w * (5.0 * x).cos())
            .sum();
        assert!((q - 5.0f64.sin() / 5.0).abs() < 1e-15);
    }
}
