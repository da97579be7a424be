//! The many-element model: a flexure of N rigid links joined by N rotational springs, the
//! "16 rotational elements" finite-element beam of paper 001 (after Bayo, ref. \[11\]).
//!
//! Hinge k (k = 1..N) sits at s = (k − ½)L/N with stiffness EI N/L; the links between hinges
//! have length L/N, the first and last half that. This is the midpoint rule applied to the
//! curvature, qₖ ≈ κ(sₖ)L/N, so the tip pose converges to the exact elastica at second
//! order in 1/N. Coordinates q are the hinge rotations; the tip angle is Σ qₖ.

use nalgebra::{DMatrix, Matrix3xX};

use crate::error::FlexlabError;
use crate::models::generalised::{Discretisation, Kinematics};

/// Most elements per flexure.
pub const MAX_ELEMENTS: usize = 256;

/// The many-element (rotational-spring) model with `elements` hinges.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ManyElement {
    elements: usize,
}

impl ManyElement {
    /// A model with `elements` hinges, 1 ≤ elements ≤ [`MAX_ELEMENTS`] (paper 001: 16).
    pub fn new(elements: usize) -> Result<Self, FlexlabError> {
        if (1..=MAX_ELEMENTS).contains(&elements) {
            Ok(Self { elements })
        } else {
            Err(FlexlabError::invalid(
                "options.elements",
                format!("must be an integer from 1 to {MAX_ELEMENTS}, got {elements}"),
            ))
        }
    }

    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.elements
    }

    /// x₀ + Σ ℓ_k f(k) (cos φ_k, sin φ_k) over the links after each hinge (φ_k = Σ_{i≤k} qᵢ),
    /// with its Jacobian and Hessians: the tip for f = 1 (angle Σ qᵢ), other weightings (the
    /// centroid) alike.
    fn weighted(&self, q: &[f64], x0: f64, factor: impl Fn(usize) -> f64) -> Kinematics {
        let n = self.elements;
        let mut phi = 0.0;
        let mut ws = vec![0.0; n];
        let mut wc = vec![0.0; n];
        let (mut x, mut y) = (x0, 0.0);
        for k in 0..n {
            phi += q[k];
            let (s, c) = phi.sin_cos();
            let w = self.weight(k) * factor(k);

            ws[k] = w * s;
            wc[k] = w * c;
            x += wc[k];
            y += ws[k];
        }
        // Suffix sums S_j = Σ_{k≥j} w sin φ_k, C_j likewise.
        for k in (0..n.saturating_sub(1)).rev() {
            ws[k] += ws[k + 1];
            wc[k] += wc[k + 1];
        }
        let mut jac = Matrix3xX::zeros(n);
        for j in 0..n {
            jac[(0, j)] = -ws[j];
            jac[(1, j)] = wc[j];
            jac[(2, j)] = 1.0;
        }
        let hess_x = DMatrix::from_fn(n, n, |i, j| -wc[i.max(j)]);
        let hess_y = DMatrix::from_fn(n, n, |i, j| -ws[i.max(j)]);
        Kinematics {
            tip: [x, y, phi],
            jac,
            hess_x,
            hess_y,
        }
    }

    /// Weight (length) of the link after hinge k.
    fn weight(&self, k: usize) -> f64 {
        let h = 1.0 / self.elements as f64;
        if k + 1 == self.elements {
            0.5 * h
        } else {
            h
        }
    }
}

impl Discretisation for ManyElement {
    fn name(&self) -> &'static str {
        "fem"
    }

    fn dofs(&self) -> usize {
        self.elements
    }

    fn stiffness(&self, _i: usize) -> f64 {
        self.elements as f64
    }

    fn kinematics(&self, q: &[f64]) -> Kinematics {
        let h = 1.0 / self.elements as f64;
        self.weighted(q, 0.5 * h, |_| 1.0)
    }

    /// The centroid: link k (from s_k, length ℓ_k, direction φ_k) adds ℓ_k (1 − s_k − ℓ_k/2)
    /// (cos φ_k, sin φ_k); the fixed first half-link (h/2)(1 − h/4) along x.
    fn centroid(&self, q: &[f64]) -> Kinematics {
        let h = 1.0 / self.elements as f64;
        self.weighted(q, 0.5 * h * (1.0 - 0.25 * h), |k| {
            1.0 - (k as f64 + 0.5) * h - 0.5 * self.weight(k)
        })
    }

    /// Under-resolved where a hinge turns by more than 0.35 rad (20°): the midpoint rule's
    /// error grows as the square of the hinge rotation κL/N.
    fn validity(&self, q: &[f64]) -> Option<String> {
        let max = q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        (max > 0.35).then(|| {
            format!(
                "FEM-{} is coarse here: a hinge turns by {:.0}° (more elements would change the shape noticeably)",
                self.elements,
                max.to_degrees()
            )
        })
    }

    fn shape(&self, q: &[f64]) -> Vec<[f64; 2]> {
        let h = 1.0 / self.elements as f64;
        let mut out = vec![[0.0, 0.0], [0.5 * h, 0.0]];
        let (mut x, mut y, mut phi) = (0.5 * h, 0.0, 0.0);
        for k in 0..self.elements {
            phi += q[k];
            let w = self.weight(k);
            x += w * phi.cos();
            y += w * phi.sin();
            out.push([x, y]);
        }
        out
    }

    /// The base, every hinge (k − ½)/N and the tip.
    fn shape_arc(&self, _q: &[f64]) -> Vec<f64> {
        let n = self.elements;
        let mut s = vec![0.0];
        s.extend((0..n).map(|k| (k as f64 + 0.5) / n as f64));
        s.push(1.0);
        s
    }

    /// The element curvatures: qₖ N (the midpoint rule, qₖ ≈ κ(sₖ) L/N) on element k,
    /// s/L ∈ [(k − 1)/N, k/N) (the last element through the tip), so that each hinge carries
    /// its own spring's moment EI N qₖ / L.
    fn curvature(&self, q: &[f64], s: f64) -> Option<f64> {
        let n = self.elements;
        let k = ((s * n as f64).floor().max(0.0) as usize).min(n - 1);
        Some(q[k] * n as f64)
    }

    /// Moment in the first hinge (at s = L/2N).
    fn base_moment(&self, q: &[f64]) -> f64 {
        q[0] * self.elements as f64
    }
}
