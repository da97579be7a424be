//! Structured solve of the collocation Jacobian: block-bidiagonal rows plus bordering
//! boundary-condition rows and parameter columns, in O(m·n³) work and O(m·n²) storage.
//!
//! **Layout.** Unknowns are the node values Y₀ … Y_{m−1} (n each) and the parameters p (k).
//! Rows are the m − 1 collocation residuals Φᵢ(Yᵢ, Yᵢ₊₁, p) (n each) followed by the n + k
//! boundary conditions g(Y₀, Y_{m−1}, p). The Jacobian is therefore
//!
//! ```text
//!   A₀ B₀                P₀
//!      A₁ B₁             P₁
//!         ⋱  ⋱           ⋮
//!            A_{m−2} B_{m−2} P_{m−2}
//!   Ca           Cb      Cp
//! ```
//!
//! **Method: stabilised condensation by orthogonal transformations** (structured QR, the
//! sequential form of Wright's "structured orthogonal factorisation"). A running block row
//! `E Y₀ + F Yᵢ + G p = r` (initially Φ₀'s) is stacked on Φᵢ's block row; a Householder QR of
//! the 2n × n column block of Yᵢ, `[F; Aᵢ]`, splits the 2n rows into n pivot rows
//! `Rᵢ Yᵢ + Sᵢ Yᵢ₊₁ + Tᵢ Y₀ + Uᵢ p = wᵢ` (kept for back substitution) and n rows free of Yᵢ,
//! which become the running row for Yᵢ₊₁. After the last interior node the running row and
//! the boundary rows form a dense (2n + k) system in (Y₀, Y_{m−1}, p), solved by Gaussian
//! elimination with row and column equilibration and partial pivoting; the interior values
//! follow by back substitution. Orthogonal transformations never amplify the entries, so the
//! march is stable also for problems with strongly growing or decaying modes (boundary
//! layers), where condensation by block inverses (multiple shooting) would overflow.
//!
//! The factorisation is kept, so further right-hand sides (the affine-invariant Newton test
//! and the simplified Newton steps) cost O(m·n²) each.

/// The Jacobian blocks of one collocation system (all row-major).
#[derive(Debug, Clone)]
pub(crate) struct Blocks {
    /// State dimension.
    pub n: usize,
    /// Parameter count.
    pub k: usize,
    /// Node count (≥ 2).
    pub m: usize,
    /// ∂Φᵢ/∂Yᵢ, m − 1 blocks of n × n.
    pub a: Vec<f64>,
    /// ∂Φᵢ/∂Yᵢ₊₁, m − 1 blocks of n × n.
    pub b: Vec<f64>,
    /// ∂Φᵢ/∂p, m − 1 blocks of n × k.
    pub p: Vec<f64>,
    /// ∂g/∂Y₀, (n + k) × n.
    pub ca: Vec<f64>,
    /// ∂g/∂Y_{m−1}, (n + k) × n.
    pub cb: Vec<f64>,
    /// ∂g/∂p, (n + k) × k.
    pub cp: Vec<f64>,
}

impl Blocks {
    /// Zeroed blocks for `m` nodes.
    pub fn new(n: usize, k: usize, m: usize) -> Self {
        let iv = m.saturating_sub(1);
        Self {
            n,
            k,
            m,
            a: vec![0.0; iv * n * n],
            b: vec![0.0; iv * n * n],
            p: vec![0.0; iv * n * k],
            ca: vec![0.0; (n + k) * n],
            cb: vec![0.0; (n + k) * n],
            cp: vec![0.0; (n + k) * k],
        }
    }

    fn all_finite(&self) -> bool {
        [&self.a, &self.b, &self.p, &self.ca, &self.cb, &self.cp]
            .iter()
            .all(|v| v.iter().all(|x| x.is_finite()))
    }
}

/// Why a factorisation failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FactorError {
    /// The Jacobian is singular to working precision.
    Singular,
    /// A Jacobian entry is NaN or infinite.
    NonFinite,
}

/// A factorised collocation Jacobian, ready to solve J z = r for any r.
#[derive(Debug, Clone)]
pub(crate) struct Factor {
    n: usize,
    k: usize,
    m: usize,
    /// Per interior step: the 2n × n Householder block (vectors below the diagonal, unit
    /// leading entry implied), column-major.
    v: Vec<f64>,
    /// Per interior step: n Householder scalars.
    tau: Vec<f64>,
    /// Per interior step: n × n upper-triangular Rᵢ (coefficient of Yᵢ in the pivot rows).
    r: Vec<f64>,
    /// Per interior step: n × n Sᵢ (coefficient of Yᵢ₊₁).
    s: Vec<f64>,
    /// Per interior step: n × n Tᵢ (coefficient of Y₀).
    t: Vec<f64>,
    /// Per interior step: n × k Uᵢ (coefficient of p).
    u: Vec<f64>,
    /// The final dense system: LU factors (row-major, d × d with d = 2n + k).
    lu: Vec<f64>,
    /// Row permutation of the final system.
    piv: Vec<usize>,
    /// Row scales of the final system (applied before the permutation).
    row_scale: Vec<f64>,
    /// Column scales of the final system.
    col_scale: Vec<f64>,
}

/// Relative size below which a pivot counts as zero.
const SINGULAR: f64 = 1e-13;

impl Factor {
    /// Factorise the Jacobian held in `bl`.
    pub fn new(bl: &Blocks) -> Result<Self, FactorError> {
        if !bl.all_finite() {
            return Err(FactorError::NonFinite);
        }
        let (n, k, m) = (bl.n, bl.k, bl.m);
        let steps = m.saturating_sub(2);
        let nn = n * n;
        let mut fac = Factor {
            n,
            k,
            m,
            v: vec![0.0; steps * 2 * nn],
            tau: vec![0.0; steps * n],
            r: vec![0.0; steps * nn],
            s: vec![0.0; steps * nn],
            t: vec![0.0; steps * nn],
            u: vec![0.0; steps * n * k],
            lu: Vec::new(),
            piv: Vec::new(),
            row_scale: Vec::new(),
            col_scale: Vec::new(),
        };

        // Running row: E Y₀ + F Y_cur + G p.
        let mut e = bl.a[..nn].to_vec();
        let mut f = bl.b[..nn].to_vec();
        let mut g = bl.p[..n * k].to_vec();

        // Working matrix, 2n rows, column-major; columns [Yᵢ (n) | Yᵢ₊₁ (n) | Y₀ (n) | p (k)].
        let rows = 2 * n;
        let nc = 3 * n + k;
        let mut w = vec![0.0; rows * nc];
        for step in 0..steps {
            let i = step + 1; // the node being eliminated
            let (ai, bi) = (&bl.a[i * nn..(i + 1) * nn], &bl.b[i * nn..(i + 1) * nn]);
            let pi = &bl.p[i * n * k..(i + 1) * n * k];
            for c in 0..n {
                for r in 0..n {
                    w[c * rows + r] = f[r * n + c];
                    w[c * rows + n + r] = ai[r * n + c];
                    w[(n + c) * rows + r] = 0.0;
                    w[(n + c) * rows + n + r] = bi[r * n + c];
                    w[(2 * n + c) * rows + r] = e[r * n + c];
                    w[(2 * n + c) * rows + n + r] = 0.0;
                }
            }
            for c in 0..k {
                for r in 0..n {
                    w[(3 * n + c) * rows + r] = g[r * k + c];
                    w[(3 * n + c) * rows + n + r] = pi[r * k + c];
                }
            }
            let scale = w[..n * rows].iter().map(|x| x * x).sum::<f64>().sqrt();
            let tau = &mut fac.tau[step * n..(step + 1) * n];
            householder_qr(&mut w, rows, nc, n, tau);
            for j in 0..n {
                if not_above(w[j * rows + j].abs(), SINGULAR * scale) {
                    return Err(FactorError::Singular);
                }
            }
            // Save the reflectors and the pivot rows.
            fac.v[step * 2 * nn..(step + 1) * 2 * nn].copy_from_slice(&w[..n * rows]);
            let (rs, ss) = (&mut fac.r[step * nn..], &mut fac.s[step * nn..]);
            let ts = &mut fac.t[step * nn..];
            for r in 0..n {
                for c in 0..n {
                    rs[r * n + c] = if c >= r { w[c * rows + r] } else { 0.0 };
                    ss[r * n + c] = w[(n + c) * rows + r];
                    ts[r * n + c] = w[(2 * n + c) * rows + r];
                    // The rows free of Yᵢ become the running row for Yᵢ₊₁.
                    f[r * n + c] = w[(n + c) * rows + n + r];
                    e[r * n + c] = w[(2 * n + c) * rows + n + r];
                }
                for c in 0..k {
                    fac.u[step * n * k + r * k + c] = w[(3 * n + c) * rows + r];
                    g[r * k + c] = w[(3 * n + c) * rows + n + r];
                }
            }
        }

        // Final dense system in (Y₀, Y_{m−1}, p).
        let d = 2 * n + k;
        let mut a = vec![0.0; d * d];
        for r in 0..n {
            let row = &mut a[r * d..(r + 1) * d];
            row[..n].copy_from_slice(&e[r * n..(r + 1) * n]);
            row[n..2 * n].copy_from_slice(&f[r * n..(r + 1) * n]);
            row[2 * n..].copy_from_slice(&g[r * k..(r + 1) * k]);
        }
        for r in 0..n + k {
            let row = &mut a[(n + r) * d..(n + r + 1) * d];
            row[..n].copy_from_slice(&bl.ca[r * n..(r + 1) * n]);
            row[n..2 * n].copy_from_slice(&bl.cb[r * n..(r + 1) * n]);
            row[2 * n..].copy_from_slice(&bl.cp[r * k..(r + 1) * k]);
        }
        let (piv, row_scale, col_scale) = lu_equilibrated(&mut a, d)?;
        fac.lu = a;
        fac.piv = piv;
        fac.row_scale = row_scale;
        fac.col_scale = col_scale;
        Ok(fac)
    }

    /// Solve J z = `rhs` (rows: (m − 1)·n collocation, then n + k boundary) into `z`
    /// (m·n node values, then k parameters). `work` is scratch space.
    pub fn solve(&self, rhs: &[f64], z: &mut [f64], work: &mut Vec<f64>) {
        let (n, k, m) = (self.n, self.k, self.m);
        let steps = m.saturating_sub(2);
        let nn = n * n;
        work.clear();
        work.resize(steps * n + 2 * n, 0.0);
        let (wsave, cur) = work.split_at_mut(steps * n);
        // cur holds [running rhs (n) | incoming Φᵢ rhs (n)].
        cur[..n].copy_from_slice(&rhs[..n]);
        for step in 0..steps {
            let i = step + 1;
            cur[n..2 * n].copy_from_slice(&rhs[i * n..(i + 1) * n]);
            let v = &self.v[step * 2 * nn..(step + 1) * 2 * nn];
            let tau = &self.tau[step * n..(step + 1) * n];
            for j in 0..n {
                let vj = &v[j * 2 * n + j + 1..(j + 1) * 2 * n];
                let (head, tail) = cur[j..2 * n].split_at_mut(1);
                let s = tau[j] * (head[0] + dot(vj, tail));
                head[0] -= s;
                for (c, vr) in tail.iter_mut().zip(vj) {
                    *c -= s * vr;
                }
            }
            wsave[step * n..(step + 1) * n].copy_from_slice(&cur[..n]);
            cur.copy_within(n..2 * n, 0);
        }
        // Final dense system.
        let d = 2 * n + k;
        let mut b = vec![0.0; d];
        b[..n].copy_from_slice(&cur[..n]);
        b[n..].copy_from_slice(&rhs[(m - 1) * n..(m - 1) * n + n + k]);
        lu_solve(
            &self.lu,
            d,
            &self.piv,
            &self.row_scale,
            &self.col_scale,
            &mut b,
        );
        z[..n].copy_from_slice(&b[..n]);
        z[(m - 1) * n..m * n].copy_from_slice(&b[n..2 * n]);
        z[m * n..m * n + k].copy_from_slice(&b[2 * n..]);
        // Back substitution for the interior nodes, last to first.
        let mut rhs_i = vec![0.0; n];
        for step in (0..steps).rev() {
            let i = step + 1;
            for r in 0..n {
                let mut acc = wsave[step * n + r];
                let srow = &self.s[step * nn + r * n..step * nn + (r + 1) * n];
                let trow = &self.t[step * nn + r * n..step * nn + (r + 1) * n];
                for c in 0..n {
                    acc -= srow[c] * z[(i + 1) * n + c] + trow[c] * z[c];
                }
                let urow = &self.u[step * n * k + r * k..step * n * k + (r + 1) * k];
                for c in 0..k {
                    acc -= urow[c] * z[m * n + c];
                }
                rhs_i[r] = acc;
            }
            let rblk = &self.r[step * nn..(step + 1) * nn];
            for r in (0..n).rev() {
                let mut acc = rhs_i[r];
                for c in r + 1..n {
                    acc -= rblk[r * n + c] * z[i * n + c];
                }
                z[i * n + r] = acc / rblk[r * n + r];
            }
        }
    }
}

/// `x ≤ threshold`, or `x` is NaN.
fn not_above(x: f64, threshold: f64) -> bool {
    x.is_nan() || x <= threshold
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// In-place Householder QR of the first `ncols_qr` columns of the column-major
/// `rows × nc` matrix `w`, applying the reflectors to all its columns. On return the upper
/// triangle holds R, the part below the diagonal the reflector vectors (unit leading entry
/// implied), and `tau` the scalars: Hⱼ = I − τⱼ vⱼ vⱼᵀ.
fn householder_qr(w: &mut [f64], rows: usize, nc: usize, ncols_qr: usize, tau: &mut [f64]) {
    for j in 0..ncols_qr {
        let (left, right) = w.split_at_mut((j + 1) * rows);
        let col = &mut left[j * rows..];
        let alpha = col[j];
        let sigma = dot(&col[j + 1..], &col[j + 1..]);
        if sigma == 0.0 {
            tau[j] = 0.0;
            continue;
        }
        let norm = (alpha * alpha + sigma).sqrt();
        let beta = if alpha >= 0.0 { -norm } else { norm };
        tau[j] = (beta - alpha) / beta;
        let scale = 1.0 / (alpha - beta);
        col[j + 1..].iter_mut().for_each(|x| *x *= scale);
        col[j] = beta;
        let v = &col[j + 1..];
        for c in 0..nc - j - 1 {
            let other = &mut right[c * rows + j..(c + 1) * rows];
            let (head, tail) = other.split_at_mut(1);
            let s = tau[j] * (head[0] + dot(v, tail));
            head[0] -= s;
            for (x, vr) in tail.iter_mut().zip(v) {
                *x -= s * vr;
            }
        }
    }
}

type Scaled = (Vec<usize>, Vec<f64>, Vec<f64>);

/// LU with partial pivoting of the d × d row-major `a`, after scaling its rows and then its
/// columns to unit max-norm. Returns (pivots, row scales, column scales).
fn lu_equilibrated(a: &mut [f64], d: usize) -> Result<Scaled, FactorError> {
    let mut row_scale = vec![1.0; d];
    for r in 0..d {
        let mx = a[r * d..(r + 1) * d]
            .iter()
            .fold(0.0f64, |acc, x| acc.max(x.abs()));
        if not_above(mx, 0.0) || !mx.is_finite() {
            return Err(FactorError::Singular);
        }
        row_scale[r] = 1.0 / mx;
        for c in 0..d {
            a[r * d + c] *= row_scale[r];
        }
    }
    let mut col_scale = vec![1.0; d];
    for c in 0..d {
        let mx = (0..d).fold(0.0f64, |acc, r| acc.max(a[r * d + c].abs()));
        if not_above(mx, 0.0) {
            return Err(FactorError::Singular);
        }
        col_scale[c] = 1.0 / mx;
        for r in 0..d {
            a[r * d + c] *= col_scale[c];
        }
    }
    let mut piv: Vec<usize> = (0..d).collect();
    for j in 0..d {
        let mut best = j;
        for r in j + 1..d {
            if a[r * d + j].abs() > a[best * d + j].abs() {
                best = r;
            }
        }
        if not_above(a[best * d + j].abs(), SINGULAR) {
            return Err(FactorError::Singular);
        }
        if best != j {
            for c in 0..d {
                a.swap(j * d + c, best * d + c);
            }
            piv.swap(j, best);
        }
        let pv = a[j * d + j];
        for r in j + 1..d {
            let l = a[r * d + j] / pv;
            a[r * d + j] = l;
            if l != 0.0 {
                for c in j + 1..d {
                    a[r * d + c] -= l * a[j * d + c];
                }
            }
        }
    }
    Ok((piv, row_scale, col_scale))
}

/// Solve with the factors of [`lu_equilibrated`]; `b` is overwritten by the solution.
fn lu_solve(lu: &[f64], d: usize, piv: &[usize], rs: &[f64], cs: &[f64], b: &mut [f64]) {
    let scaled: Vec<f64> = (0..d).map(|r| b[r] * rs[r]).collect();
    let mut y: Vec<f64> = piv.iter().map(|&p| scaled[p]).collect();
    for r in 0..d {
        let mut acc = y[r];
        for c in 0..r {
            acc -= lu[r * d + c] * y[c];
        }
        y[r] = acc;
    }
    for r in (0..d).rev() {
        let mut acc = y[r];
        for c in r + 1..d {
            acc -= lu[r * d + c] * y[c];
        }
        y[r] = acc / lu[r * d + r];
    }
    for c in 0..d {
        b[c] = y[c] * cs[c];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    /// Deterministic pseudo-random numbers in (−1, 1).
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// Dense copy of the structured Jacobian.
    fn dense(bl: &Blocks) -> Vec<Vec<f64>> {
        let (n, k, m) = (bl.n, bl.k, bl.m);
        let dim = m * n + k;
        let mut j = vec![vec![0.0; dim]; dim];
        for i in 0..m - 1 {
            for r in 0..n {
                for c in 0..n {
                    j[i * n + r][i * n + c] = bl.a[i * n * n + r * n + c];
                    j[i * n + r][(i + 1) * n + c] = bl.b[i * n * n + r * n + c];
                }
                for c in 0..k {
                    j[i * n + r][m * n + c] = bl.p[i * n * k + r * k + c];
                }
            }
        }
        for r in 0..n + k {
            for c in 0..n {
                j[(m - 1) * n + r][c] = bl.ca[r * n + c];
                j[(m - 1) * n + r][(m - 1) * n + c] = bl.cb[r * n + c];
            }
            for c in 0..k {
                j[(m - 1) * n + r][m * n + c] = bl.cp[r * k + c];
            }
        }
        j
    }

    #[test]
    fn structured_solve_matches_the_dense_product() {
        for &(n, k, m) in &[(1, 0, 2), (2, 1, 3), (3, 2, 7), (4, 0, 25), (2, 3, 5)] {
            let mut st = 12345 + (n * 100 + k * 10 + m) as u64;
            let mut bl = Blocks::new(n, k, m);
            for x in bl.a.iter_mut().chain(bl.b.iter_mut()) {
                *x = lcg(&mut st);
            }
            // Collocation-like blocks: −I + small, I + small.
            for i in 0..m - 1 {
                for r in 0..n {
                    bl.a[i * n * n + r * n + r] -= 2.0;
                    bl.b[i * n * n + r * n + r] += 2.0;
                }
            }
            for x in
                bl.p.iter_mut()
                    .chain(bl.ca.iter_mut())
                    .chain(bl.cb.iter_mut())
                    .chain(bl.cp.iter_mut())
            {
                *x = lcg(&mut st);
            }
            let dim = m * n + k;
            let zt: Vec<f64> = (0..dim).map(|_| lcg(&mut st)).collect();
            let j = dense(&bl);
            let rhs: Vec<f64> = (0..dim)
                .map(|r| (0..dim).map(|c| j[r][c] * zt[c]).sum())
                .collect();
            let fac = Factor::new(&bl).expect("nonsingular");
            let mut z = vec![0.0; dim];
            let mut work = Vec::new();
            fac.solve(&rhs, &mut z, &mut work);
            for c in 0..dim {
                assert!(
                    (z[c] - zt[c]).abs() < 1e-10,
                    "{n} {k} {m}: {c} {} {}",
                    z[c],
                    zt[c]
                );
            }
        }
    }

    #[test]
    fn dependent_boundary_rows_are_singular() {
        let mut bl = Blocks::new(2, 0, 4);
        for i in 0..3 {
            for r in 0..2 {
                bl.a[i * 4 + r * 2 + r] = -1.0;
                bl.b[i * 4 + r * 2 + r] = 1.0;
            }
        }
        bl.ca[0] = 1.0; // y₀(a)
        bl.ca[2] = 1.0; // y₀(a) again
        assert_eq!(Factor::new(&bl).err(), Some(FactorError::Singular));
        bl.ca[0] = f64::NAN;
        assert_eq!(Factor::new(&bl).err(), Some(FactorError::NonFinite));
    }
}
