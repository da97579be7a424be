//! The demanded end-point trajectories of paper 002, Section 5: the circle (a) and the
//! vertical line (b).

use serde::{Deserialize, Serialize};

/// The centre we use for the circular trajectory (a): 1000 mm out, level with the base,
/// inside the reach of the arm (paper 002 does not give its centre).
pub const CIRCLE_CENTRE: [f64; 2] = [1.0, 0.0];

/// Demanded end-point trajectories of paper 002, Section 5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum Trajectory {
    /// (a) a circle of `radius` (m) around `centre` in `period` (s), starting at the bottom:
    /// x = c + r cos(2πt/T − π/2), y = c + r sin(2πt/T − π/2).
    Circle {
        /// Centre (m).
        centre: [f64; 2],
        /// Radius (m).
        radius: f64,
        /// Period (s).
        period: f64,
    },
    /// (b) a vertical line x = `x`, y = `amplitude`·sin(2πt/T − π/2) over `period` (s).
    Line {
        /// x (m).
        x: f64,
        /// Amplitude (m).
        amplitude: f64,
        /// Period (s).
        period: f64,
    },
}

impl Trajectory {
    /// The paper's circle (a): radius 25 mm in 5 s about `centre`.
    pub fn circle(centre: [f64; 2]) -> Self {
        Trajectory::Circle {
            centre,
            radius: 0.025,
            period: 5.0,
        }
    }

    /// The paper's line (b): x = 1000 mm, y = 200 sin(2πt/13 − π/2) mm over 13 s.
    pub fn line() -> Self {
        Trajectory::Line {
            x: 1.0,
            amplitude: 0.2,
            period: 13.0,
        }
    }

    /// Duration (s).
    pub fn period(&self) -> f64 {
        match *self {
            Trajectory::Circle { period, .. } | Trajectory::Line { period, .. } => period,
        }
    }

    /// Demanded point at time t.
    pub fn at(&self, t: f64) -> [f64; 2] {
        match *self {
            Trajectory::Circle {
                centre,
                radius,
                period,
            } => {
                let a = 2.0 * std::f64::consts::PI * t / period - std::f64::consts::FRAC_PI_2;
                [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()]
            }
            Trajectory::Line {
                x,
                amplitude,
                period,
            } => {
                let a = 2.0 * std::f64::consts::PI * t / period - std::f64::consts::FRAC_PI_2;
                [x, amplitude * a.sin()]
            }
        }
    }
}
