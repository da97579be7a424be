//! An adaptive Dormand–Prince 5(4) Runge–Kutta integrator for small fixed-size systems.
//!
//! Used to integrate the elastica and its variational equations. Error control is on a
//! chosen leading block of the state (the physical variables); the variational block rides
//! along on the same steps, so its values are the exact derivatives of the discrete map.

/// Integration settings.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Largest step.
    pub h_max: f64,
    /// Most steps before giving up.
    pub max_steps: usize,
    /// How many leading state components the error estimate covers.
    pub controlled: usize,
}

/// Why an integration failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OdeError {
    /// The step limit was reached.
    TooManySteps,
    /// The state became non-finite.
    NonFinite,
}

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights (equal to the last row of A: first same as last).
const B: [f64; 7] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
    0.0,
];
/// Fourth-order embedded weights.
const E: [f64; 7] = [
    5179.0 / 57600.0,
    0.0,
    7571.0 / 16695.0,
    393.0 / 640.0,
    -92097.0 / 339200.0,
    187.0 / 2100.0,
    1.0 / 40.0,
];

/// Integrate y' = f(t, y) from t = 0 to `t1` > 0. `observe(t, y)` is called at t = 0 and
/// after every accepted step. Returns the state at `t1`.
pub fn integrate<const D: usize>(
    f: impl Fn(f64, &[f64; D]) -> [f64; D],
    y0: [f64; D],
    t1: f64,
    h0: f64,
    s: &Settings,
    mut observe: impl FnMut(f64, &[f64; D]),
) -> Result<[f64; D], OdeError> {
    let mut t = 0.0;
    let mut y = y0;
    let mut h = h0.min(s.h_max).min(t1);
    let mut k = [[0.0; D]; 7];
    k[0] = f(t, &y);
    observe(t, &y);
    let mut steps = 0;
    while t < t1 {
        steps += 1;
        if steps > s.max_steps {
            return Err(OdeError::TooManySteps);
        }
        let last = t + h >= t1 * (1.0 - 1e-14);
        if last {
            h = t1 - t;
        }
        for i in 1..7 {
            let mut yi = y;
            for (j, kj) in k.iter().enumerate().take(i) {
                let a = A[i][j];
                if a != 0.0 {
                    for d in 0..D {
                        yi[d] += h * a * kj[d];
                    }
                }
            }
            k[i] = f(t + C[i] * h, &yi);
        }
        let mut yn = y;
        for d in 0..D {
            let mut acc = 0.0;
            for i in 0..7 {
                acc += B[i] * k[i][d];
            }
            yn[d] += h * acc;
        }
        let mut err = 0.0;
        for d in 0..s.controlled.min(D) {
            let mut e = 0.0;
            for i in 0..7 {
                e += (B[i] - E[i]) * k[i][d];
            }
            let sc = s.atol + s.rtol * y[d].abs().max(yn[d].abs());
            err += (h * e / sc).powi(2);
        }
        let err = (err / s.controlled.min(D).max(1) as f64).sqrt();
        if !err.is_finite() || yn.iter().any(|v| !v.is_finite()) {
            if h < 1e-14 * t1 {
                return Err(OdeError::NonFinite);
            }
            h *= 0.1;
            continue;
        }
        if err <= 1.0 {
            t = if last { t1 } else { t + h };
            y = yn;
            k[0] = k[6];
            observe(t, &y);
            let fac = if err == 0.0 {
                5.0
            } else {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            };
            h = (h * fac).min(s.h_max);
        } else {
            h *= (0.9 * err.powf(-0.2)).clamp(0.1, 0.9);
        }
    }
    Ok(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonic_oscillator_to_tolerance() {
        let s = Settings {
            rtol: 1e-12,
            atol: 1e-12,
            h_max: 1.0,
            max_steps: 100_000,
            controlled: 2,
        };
        let y = integrate(
            |_, y: &[f64; 2]| [y[1], -y[0]],
            [1.0, 0.0],
            10.0,
            0.01,
            &s,
            |_, _| {},
        )
        .unwrap();
        assert!((y[0] - 10f64.cos()).abs() < 1e-10, "{}", y[0]);
        assert!((y[1] + 10f64.sin()).abs() < 1e-10);
    }

    #[test]
    fn fixed_steps_converge_at_fifth_order() {
        // With tolerances loose enough never to reject, h_max fixes the step.
        let run = |h: f64| {
            let s = Settings {
                rtol: 1e3,
                atol: 1e3,
                h_max: h,
                max_steps: 100_000,
                controlled: 1,
            };
            let y = integrate(
                |t, y: &[f64; 1]| [y[0] * t.cos()],
                [1.0],
                2.0,
                h,
                &s,
                |_, _| {},
            )
            .unwrap();
            (y[0] - 2f64.sin().exp()).abs()
        };
        let (e1, e2) = (run(0.1), run(0.05));
        let order = (e1 / e2).log2();
        assert!(order > 4.6 && order < 6.5, "observed order {order}");
    }
}
