//! Helpers shared by the integration tests (`mod common;` in each file that uses them): the
//! unit flexure, scenario parsing, and complete elliptic integrals computed independently of
//! the solver.

// Each test file is its own crate and uses only some of these.
#![allow(dead_code)]

use flexlab::{Flexure, Scenario};
use std::f64::consts::PI;

/// The unit flexure: L = 1, EI = 1.
pub fn unit() -> Flexure {
    Flexure::new(1.0, 1.0).unwrap()
}

/// A scenario from JSON (panics on a bad one).
pub fn parse(json: &str) -> Scenario {
    serde_json::from_str(json).unwrap()
}

/// K(k) and E(k), complete elliptic integrals by the arithmetic–geometric mean (computed
/// here independently of the solver).
pub fn elliptic_ke(k: f64) -> (f64, f64) {
    let (mut a, mut b) = (1.0f64, (1.0 - k * k).sqrt());
    let mut c2sum = 0.5 * k * k;
    let mut pow = 0.5;
    for _ in 0..30 {
        let an = 0.5 * (a + b);
        let c = 0.5 * (a - b);
        b = (a * b).sqrt();
        a = an;
        pow *= 2.0;
        c2sum += pow * c * c;
    }
    let kk = PI / (2.0 * a);
    (kk, kk * (1.0 - c2sum))
}

/// One figure the README states, as measured by a test: the measured `value`, the text the
/// README shows for it (`shown`, at the digits the README prints) and the bounds the test
/// asserts (`lo ≤ value ≤ hi`, `None` where one side is not asserted). `scripts/checks.mjs`
/// fails when a bound is wider than one unit in the last digit shown (times `slack`, a
/// stated safety factor with its reason `why`, where floating-point noise needs it), or when
/// a lower bound is missing on a figure that is not a "within" claim (`upper`).
pub struct Figure {
    pub name: &'static str,
    pub value: f64,
    pub shown: String,
    pub lo: Option<f64>,
    pub hi: Option<f64>,
    pub upper: bool,
    pub slack: f64,
    pub why: &'static str,
}

impl Figure {
    /// A figure asserted to lie in `lo ..= hi` (the Node check judges the bounds).
    pub fn new(
        name: &'static str,
        value: f64,
        shown: String,
        lo: Option<f64>,
        hi: Option<f64>,
    ) -> Self {
        Figure {
            name,
            value,
            shown,
            upper: lo.is_none(),
            lo,
            hi,
            slack: 1.0,
            why: "",
        }
    }

    /// A measured figure pinned at the digits the README prints: `shown` ± one unit in its
    /// last digit (`shown` in the README's formats, `shown_value`).
    pub fn pin(name: &'static str, value: f64, shown: &str) -> Self {
        let (s, u) = shown_value(shown);
        Figure::new(name, value, shown.to_string(), Some(s - u), Some(s + u))
    }

    /// A "within"/"≤" figure: the value at most `shown` plus one unit in its last digit.
    pub fn max(name: &'static str, value: f64, shown: &str) -> Self {
        let (s, u) = shown_value(shown);
        Figure::new(name, value, shown.to_string(), None, Some(s + u))
    }

    /// The bounds widened `k` times about the shown figure, for the reason `why` (recorded
    /// with the figure; the Node check requires the reason).
    pub fn slack(mut self, k: f64, why: &'static str) -> Self {
        let (s, u) = shown_value(&self.shown);
        self.slack = k;
        self.why = why;
        self.lo = self.lo.map(|_| s - k * u);
        self.hi = self.hi.map(|_| s + k * u);
        self
    }
}

/// A figure as the README writes it (`3.1·10⁻¹¹`, `9.3e-3`, `−0.019`, `+0.257`, `2.00`):
/// its value and one unit in its last digit.
pub fn shown_value(text: &str) -> (f64, f64) {
    let t = text.replace('−', "-");
    let (mant, exp) = if let Some((m, e)) = t.split_once("·10") {
        let e: String = e
            .chars()
            .map(|c| match c {
                '⁻' => '-',
                c => char::from_digit(
                    "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c).unwrap() as u32,
                    10,
                )
                .unwrap(),
            })
            .collect();
        (m.to_string(), e.parse::<i32>().unwrap())
    } else if let Some((m, e)) = t.split_once('e') {
        (m.to_string(), e.parse::<i32>().unwrap())
    } else {
        (t.clone(), 0)
    };
    let decimals = mant.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    let m: f64 = mant.trim_start_matches('+').parse().unwrap();
    (m * 10f64.powi(exp), 10f64.powi(exp - decimals))
}

/// The figures a test measured for the README, written to `target/checks/<id>.json` (or
/// `$FLEXLAB_CHECKS_DIR`) for `scripts/checks.mjs`: a row of the Checks table (`id` in its
/// `ROWS`; `result` is the cell, built from the figures' `shown` texts) or figures of the
/// README's prose, each marked there by `<!--c:id-->` right after the number. `mentions`
/// are further phrases of the README that state a figure. `test` is `file::function` of the
/// test that writes it. Native only (a wasm32 test has no file system).
pub struct CheckRow<'a> {
    pub id: &'a str,
    pub check: &'a str,
    pub result: String,
    pub paper: &'a str,
    pub test: &'a str,
    pub figures: Vec<Figure>,
    pub mentions: Vec<String>,
}

impl CheckRow<'_> {
    /// Prose figures of test `test` (no table cell).
    pub fn prose<'a>(id: &'a str, test: &'a str, figures: Vec<Figure>) -> CheckRow<'a> {
        let result = figures
            .iter()
            .map(|f| f.shown.clone())
            .collect::<Vec<_>>()
            .join(", ");
        CheckRow {
            id,
            check: "",
            result,
            paper: "",
            test,
            figures,
            mentions: vec![],
        }
    }

    /// Writes the record, then asserts every figure within its bounds (written first, so
    /// that a failing run still shows what it measured).
    pub fn check(&self) {
        self.write();
        for f in &self.figures {
            assert!(
                f.value.is_finite()
                    && f.lo.is_none_or(|lo| f.value >= lo)
                    && f.hi.is_none_or(|hi| f.value <= hi),
                "{} {}: measured {:e}, the README shows {} (asserted {:?} ..= {:?})",
                self.id,
                f.name,
                f.value,
                f.shown,
                f.lo,
                f.hi
            );
        }
    }

    pub fn write(&self) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let dir = std::env::var_os("FLEXLAB_CHECKS_DIR")
                .map(std::path::PathBuf::from)
                .unwrap_or_else(|| {
                    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/checks")
                });
            std::fs::create_dir_all(&dir).unwrap();
            let figures: Vec<_> = self
                .figures
                .iter()
                .map(|f| {
                    serde_json::json!({
                        "name": f.name, "value": f.value, "shown": f.shown, "lo": f.lo,
                        "hi": f.hi, "upper": f.upper, "slack": f.slack, "why": f.why,
                    })
                })
                .collect();
            let json = serde_json::json!({
                "id": self.id, "check": self.check, "result": self.result, "paper": self.paper,
                "test": self.test, "figures": figures, "mentions": self.mentions,
            });
            let path = dir.join(format!("{}.json", self.id));
            std::fs::write(&path, serde_json::to_string_pretty(&json).unwrap() + "\n").unwrap();
        }
    }
}

/// `v` with `sig` significant digits as the README writes it: `3.1·10⁻¹¹` (Unicode minus
/// and superscripts; a plain `2.7` when the exponent is 0).
pub fn sci(v: f64, sig: usize) -> String {
    let s = format!("{:.*e}", sig.saturating_sub(1), v);
    let (m, e) = s.split_once('e').unwrap();
    let e: i32 = e.parse().unwrap();
    let m = m.replace('-', "−");
    if e == 0 {
        return m;
    }
    let sup: String =
        e.to_string()
            .chars()
            .map(|c| match c {
                '-' => '⁻',
                d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹']
                    [d.to_digit(10).unwrap() as usize],
            })
            .collect();
    format!("{m}·10{sup}")
}

/// `v` with `dp` decimals, Unicode minus, and `+` in front of a positive value when `signed`.
pub fn fixed(v: f64, dp: usize, signed: bool) -> String {
    let s = if signed {
        format!("{:+.*}", dp, v)
    } else {
        format!("{:.*}", dp, v)
    };
    s.replace('-', "−")
}
