//! Vibrations of chains with the flexures' own mass (`modes` of a `segments` scenario, SCM and
//! FEM) against the Euler–Bernoulli cantilever, f_n = β_n² / (2π) √(EI / (μ L⁴)) with
//! β₁L = 1.875104, β₂L = 4.694091 (1 + cos βL cosh βL = 0), and against the beam-column
//! cantilever under a dead axial load P, whose frequency equation is solved here from
//! EI w'''' + P w'' = μ ω² w with w(0) = w'(0) = 0, w''(L) = 0, EI w'''(L) + P w'(L) = 0:
//! its first frequency falls to zero at P_cr = π² EI / (4 L²). Runs natively and under Node.

mod common;
use common::{CheckRow, Figure};
use flexlab::scenario::modes::{ModesOptions, ModesResult};
use flexlab::scenario::Scenario;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const BETA: [f64; 2] = [1.875_104_068_711_96, 4.694_091_132_974_17];

/// A cantilever of length `l`, stiffness `ei`, mass per length `mu`, in `parts` equal
/// flexures in series, with a dead tip force `force`.
fn cantilever(
    model: &str,
    option: &str,
    l: f64,
    ei: f64,
    mu: f64,
    parts: usize,
    force: [f64; 2],
) -> Scenario {
    let seg = format!(
        r#"{{"flexure": {{"length": {}, "ei": {ei}, "mass_per_length": {mu}}}}}"#,
        l / parts as f64
    );
    let segs = vec![seg; parts].join(",");
    let json = format!(
        r#"{{"model": "{model}", "options": {option}, "segments": [{segs}],
            "loads": [{{"segment": {}, "force": [{}, {}]}}]}}"#,
        parts - 1,
        force[0],
        force[1]
    );
    serde_json::from_str(&json).unwrap()
}

fn modes(s: &Scenario, count: usize) -> ModesResult {
    s.validate()
        .unwrap()
        .modes(
            &ModesOptions {
                count: count as f64,
            },
            None,
        )
        .unwrap()
}

fn euler_bernoulli(n: usize, l: f64, ei: f64, mu: f64) -> f64 {
    BETA[n] * BETA[n] / (2.0 * std::f64::consts::PI) * (ei / (mu * l.powi(4))).sqrt()
}

/// SCM-N converges spectrally and FEM-N at second order to the Euler–Bernoulli cantilever's
/// first two frequencies (L = 0.05, EI = 0.0309, μ = 0.0946: the paper-002 flexure in SI).
#[test]
fn unloaded_cantilever_converges_to_euler_bernoulli() {
    let (l, ei, mu) = (0.05, 0.030_88, 0.094_56);
    let f = [euler_bernoulli(0, l, ei, mu), euler_bernoulli(1, l, ei, mu)];
    let err = |r: &ModesResult| [0, 1].map(|k| (r.frequencies[k] / f[k] - 1.0).abs());
    let mut scm = Vec::new();
    for n in [3, 5, 7, 9] {
        let r = modes(
            &cantilever(
                "scm",
                &format!(r#"{{"modes": {n}}}"#),
                l,
                ei,
                mu,
                1,
                [0.0, 0.0],
            ),
            2,
        );
        assert_eq!(r.status, "converged");
        assert!(r.stable && r.message.is_none(), "{:?}", r.message);
        let e = err(&r);
        println!(
            "SCM-{n}: f1 {:.9} f2 {:.9}  errors {:.2e} {:.2e}",
            r.frequencies[0], r.frequencies[1], e[0], e[1]
        );
        scm.push(e);
    }
    // spectral: each two extra modes gain more than a factor 10 on f1 until the floor
    const FLOOR: &str =
        "at the floating-point floor (f₁ to ≈ 1e-13 relative): its last digit is noise";
    let scm_figures = vec![
        Figure::pin("SCM-3 f₁ relative error", scm[0][0], "3.0e-4"),
        Figure::pin("SCM-5 f₁ relative error", scm[1][0], "3.8e-8"),
        Figure::pin("SCM-7 f₁ relative error", scm[2][0], "1.1e-12").slack(3.0, FLOOR),
        Figure::pin("SCM-9 f₁ relative error", scm[3][0], "4e-14").slack(3.0, FLOOR),
    ];
    assert!(scm[3][1] < 1e-5, "{scm:?}");
    let mut fem = Vec::new();
    for n in [8, 16, 32, 64] {
        let r = modes(
            &cantilever(
                "fem",
                &format!(r#"{{"elements": {n}}}"#),
                l,
                ei,
                mu,
                1,
                [0.0, 0.0],
            ),
            2,
        );
        let e = err(&r);
        println!(
            "FEM-{n}: f1 {:.9} f2 {:.9}  errors {:.2e} {:.2e}",
            r.frequencies[0], r.frequencies[1], e[0], e[1]
        );
        fem.push(e);
    }
    let mut orders = Vec::new();
    for w in fem.windows(2) {
        for (k, (a, b)) in w[0].iter().zip(&w[1]).enumerate() {
            let order = (a / b).log2();
            println!("FEM order (mode {}): {order:.3}", k + 1);
            if k == 0 {
                orders.push(order);
            }
        }
    }
    let lo = orders.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = orders.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // The README's figures (its modes table), at their digits.
    let mut figures = scm_figures;
    figures.extend([
        Figure::pin("FEM-8 f₁ relative error", fem[0][0], "3.6e-3"),
        Figure::pin("FEM-16 f₁ relative error", fem[1][0], "9.0e-4"),
        Figure::pin("FEM-32 f₁ relative error", fem[2][0], "2.2e-4"),
        Figure::pin("FEM-64 f₁ relative error", fem[3][0], "5.6e-5"),
        Figure::pin("FEM lowest observed order (f₁)", lo, "2.00"),
        Figure::pin("FEM highest observed order (f₁)", hi, "2.00"),
    ]);
    CheckRow::prose(
        "modes-cantilever",
        "chain_modes::unloaded_cantilever_converges_to_euler_bernoulli",
        figures,
    )
    .check();
}

/// The same beam as four flexures in series (the chain's coupling: each flexure moves with
/// the frames before it) has the same frequencies.
#[test]
fn a_cantilever_in_four_parts_vibrates_as_one() {
    let one = modes(
        &cantilever("scm", r#"{"modes": 8}"#, 1.0, 1.0, 1.0, 1, [0.0, 0.0]),
        3,
    );
    let four = modes(
        &cantilever("scm", r#"{"modes": 5}"#, 1.0, 1.0, 1.0, 4, [0.0, 0.0]),
        3,
    );
    let mut worst = 0.0f64;
    for k in 0..2 {
        let f = euler_bernoulli(k, 1.0, 1.0, 1.0);
        assert!(
            (four.frequencies[k] / f - 1.0).abs() < 1e-6,
            "{:?}",
            four.frequencies
        );
        worst = worst.max((one.frequencies[k] / four.frequencies[k] - 1.0).abs());
    }
    println!("four flexures vs one: f₁, f₂ within {worst:.2e}");
    CheckRow::prose(
        "modes-four-parts",
        "chain_modes::a_cantilever_in_four_parts_vibrates_as_one",
        vec![Figure::max(
            "four flexures vs one, f₁ and f₂",
            worst,
            "9e-9",
        )],
    )
    .check();
    // the mode shape: four segments, the tip moving most (first mode), base fixed
    let s = &four.modes[0].shape.segments;
    assert_eq!(s.len(), 4);
    assert!(s[0].x[0].abs() < 1e-12 && s[0].y[0].abs() < 1e-12);
    let tip = s[3].y[s[3].y.len() - 1];
    assert!((tip - 1.0).abs() < 1e-9, "{tip}");
    assert!(four.modes[0].shape.bodies.is_empty());
}

/// The first frequency of the beam-column cantilever, from its frequency equation: the
/// determinant of the free end's conditions in the clamped solution's two constants.
fn beam_column(l: f64, ei: f64, mu: f64, p: f64) -> f64 {
    let a = p / ei;
    let det = |omega: f64| {
        let b4 = mu * omega * omega / ei;
        let r = (a * a + 4.0 * b4).sqrt();
        let (s1, s2) = (((r - a) / 2.0).sqrt(), ((r + a) / 2.0).sqrt());
        let (ch, sh) = ((s1 * l).cosh(), (s1 * l).sinh());
        let (c, sn) = ((s2 * l).cos(), (s2 * l).sin());
        // w = A (cosh s1x − cos s2x) + B (sinh s1x − s1/s2 sin s2x)
        let m = [s1 * s1 * ch + s2 * s2 * c, s1 * s1 * sh + s1 * s2 * sn];
        let v = [
            s1.powi(3) * sh - s2.powi(3) * sn + a * (s1 * sh + s2 * sn),
            s1.powi(3) * ch + s1 * s2 * s2 * c + a * (s1 * ch - s1 * c),
        ];
        m[0] * v[1] - m[1] * v[0]
    };
    // scan up from a small frequency to the first sign change, then bisect
    let f0 = euler_bernoulli(0, l, ei, mu) * 2.0 * std::f64::consts::PI;
    let (mut lo, mut hi) = (1e-6 * f0, 1e-6 * f0);
    while det(lo).signum() == det(hi).signum() {
        lo = hi;
        hi *= 1.01;
        assert!(hi < 3.0 * f0, "no root");
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if det(mid).signum() == det(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi) / (2.0 * std::f64::consts::PI)
}

/// Under a dead axial load the first frequency follows the beam-column frequency equation:
/// rising in tension, falling to zero as compression reaches π² EI / (4L²).
#[test]
fn axial_load_shifts_the_first_frequency_to_zero_at_buckling() {
    let (l, ei, mu) = (1.0, 1.0, 1.0);
    let pcr = std::f64::consts::PI.powi(2) / 4.0;
    assert!((beam_column(l, ei, mu, 0.0) / euler_bernoulli(0, l, ei, mu) - 1.0).abs() < 1e-12);
    let free = beam_column(l, ei, mu, 0.0);
    let mut last = f64::INFINITY;
    let mut worst = 0.0f64;
    for ratio in [-1.0, 0.0, 0.3, 0.6, 0.9, 0.99] {
        let p = ratio * pcr;
        let want = beam_column(l, ei, mu, p);
        let r = modes(
            &cantilever("scm", r#"{"modes": 10}"#, l, ei, mu, 1, [-p, 0.0]),
            1,
        );
        assert!(r.stable);
        let got = r.frequencies[0];
        println!(
            "P/Pcr {ratio:5.2}: f1 {got:.9}  beam column {want:.9}  ({:.1e})",
            got / want - 1.0
        );
        assert!((got / want - 1.0).abs() < 1e-6, "{ratio}: {got} vs {want}");
        worst = worst.max((got / want - 1.0).abs());
        assert!(want < last);
        last = want;
        let fem = modes(
            &cantilever("fem", r#"{"elements": 64}"#, l, ei, mu, 1, [-p, 0.0]),
            1,
        );
        assert!((fem.frequencies[0] / want - 1.0).abs() < 2e-3 / (1.0 - ratio.min(0.9)));
    }
    assert!(last < 0.11 * free, "{last} vs {free}");
    CheckRow::prose(
        "modes-beam-column",
        "chain_modes::axial_load_shifts_the_first_frequency_to_zero_at_buckling",
        vec![
            Figure::pin(
                "SCM-10 f₁ vs the frequency equation, max relative error",
                worst,
                "2e-11",
            )
            .slack(
                3.0,
                "near the floating-point floor of the frequency equation's root",
            ),
            Figure::pin("f₁(0.99 P_cr) / f₁(0)", last / free, "0.104"),
        ],
    )
    .check();
}

/// Input: the exact model with a flexure mass says it treats flexures as massless, naming
/// the field; both a mass per length and a density is an error; no mass gives no modes.
#[test]
fn mass_inputs_and_the_massless_exact_model() {
    let exact = cantilever("exact", "null", 1.0, 1.0, 1.0, 2, [0.0, 0.1]);
    let e = exact
        .validate()
        .unwrap()
        .modes(&ModesOptions::default(), None)
        .unwrap_err();
    assert!(
        e.to_string().starts_with(
            "segments[0].flexure.mass_per_length: the exact model treats flexures as massless"
        ),
        "{e}"
    );
    let both: Scenario = serde_json::from_str(
        r#"{"model": "scm", "segments": [{"flexure": {"length": 0.05, "section": {"width": 0.03, "thickness": 0.0004},
            "material": {"E": 193e9, "density": 7880}, "mass_per_length": 0.1}}]}"#,
    )
    .unwrap();
    let e = both.validate().unwrap_err();
    assert!(
        e.to_string()
            .starts_with("segments[0].flexure.mass_per_length:"),
        "{e}"
    );
    // density × section: the same frequencies as the equivalent mass per length
    let by_density: Scenario = serde_json::from_str(
        r#"{"model": "scm", "options": {"modes": 6}, "segments": [{"flexure": {"length": 0.05,
            "section": {"width": 0.03, "thickness": 0.0004}, "material": {"E": 193e9, "density": 7880}}}]}"#,
    )
    .unwrap();
    let a = modes(&by_density, 2);
    let mu = 7880.0 * 0.03 * 0.0004;
    let b = modes(
        &cantilever(
            "scm",
            r#"{"modes": 6}"#,
            0.05,
            193e9 * 0.03 * 0.0004f64.powi(3) / 12.0,
            mu,
            1,
            [0.0, 0.0],
        ),
        2,
    );
    assert!((a.frequencies[0] / b.frequencies[0] - 1.0).abs() < 1e-9);
    println!(
        "paper-002 flexure as a cantilever: f1 = {:.2} Hz, f2 = {:.2} Hz",
        a.frequencies[0], a.frequencies[1]
    );
    CheckRow::prose(
        "modes-paper-flexure",
        "chain_modes::mass_inputs_and_the_massless_exact_model",
        vec![
            Figure::pin("paper-002 flexure f₁, Hz", a.frequencies[0], "127.9"),
            Figure::pin("paper-002 flexure f₂, Hz", a.frequencies[1], "801.6"),
        ],
    )
    .check();
    let none: Scenario = serde_json::from_str(
        r#"{"model": "fem", "segments": [{"flexure": {"length": 1, "ei": 1}}]}"#,
    )
    .unwrap();
    let r = modes(&none, 3);
    assert!(
        r.frequencies.is_empty()
            && r.message
                .as_deref()
                .unwrap()
                .contains("no flexure has mass")
    );
    let bad = ModesOptions { count: 0.5 };
    assert!(none
        .validate()
        .unwrap()
        .modes(&bad, None)
        .unwrap_err()
        .to_string()
        .starts_with("options.count"));
}

/// A cantilever under its own weight (`gravity` with the flexures' mass): at small weight the
/// tip sags by μ g L⁴ / (8 EI) (SCM and FEM-64); a standing column buckles under its own
/// weight at Greenhill's μ g L³ / EI = (9/4) j², j = 1.8663509 the first zero of J₋₁/₃
/// (7.837347), where its first frequency falls to zero.
#[test]
fn own_weight_sag_and_greenhills_column() {
    let column = |model: &str, option: &str, angle: f64, g: f64| -> Scenario {
        serde_json::from_str(&format!(
            r#"{{"model": "{model}", "options": {option}, "base": {{"x": 0, "y": 0, "angle": {angle}}},
                "segments": [{{"flexure": {{"length": 1, "ei": 1, "mass_per_length": 1}}}}], "gravity": [0, {g}]}}"#
        ))
        .unwrap()
    };
    let w = 0.01;
    let mut figures = vec![];
    for (model, option, tol) in [
        ("scm", r#"{"modes": 8}"#, 1e-4),
        ("fem", r#"{"elements": 64}"#, 2e-3),
    ] {
        let r = flexlab::solve(&column(model, option, 0.0, -w), None).unwrap();
        assert_eq!(r.status, "converged");
        let sag = -w / 8.0;
        println!("{model}: tip y {:.9} vs μgL⁴/8EI {sag:.9}", r.tip.y);
        assert!((r.tip.y / sag - 1.0).abs() < tol, "{model}: {}", r.tip.y);
        let e = (r.tip.y / sag - 1.0).abs();
        figures.push(if model == "scm" {
            Figure::pin("SCM-8 sag relative error", e, "1.2e-6")
        } else {
            Figure::pin("FEM-64 sag relative error", e, "1.2e-4")
        });
    }
    let j = 1.866_350_858_873_895_f64;
    let pcr = 2.25 * j * j;
    let f1 = |ratio: f64| {
        let r = modes(
            &column(
                "scm",
                r#"{"modes": 10}"#,
                std::f64::consts::FRAC_PI_2,
                -ratio * pcr,
            ),
            1,
        );
        assert!(r.stable, "{ratio}");
        r.frequencies[0]
    };
    let (a, b) = (f1(0.98), f1(0.99));
    // f₁² is linear in the load near the critical one: extrapolate its zero
    let zero = 0.98 + (0.99 - 0.98) * a * a / (a * a - b * b);
    println!("Greenhill: f1 {a:.6} at 0.98, {b:.6} at 0.99 Pcr; f1² vanishes at {zero:.6} Pcr");
    figures.push(Figure::pin("Greenhill: f₁² zero / P_cr", zero, "1.000001"));
    CheckRow::prose(
        "modes-own-weight",
        "chain_modes::own_weight_sag_and_greenhills_column",
        figures,
    )
    .check();
    assert!(f1(0.5) > a && a > b && b < 0.15 * f1(0.0));
    // hanging down, the weight stiffens it
    let hanging = modes(
        &column(
            "scm",
            r#"{"modes": 10}"#,
            -std::f64::consts::FRAC_PI_2,
            -pcr,
        ),
        1,
    );
    assert!(hanging.frequencies[0] > f1(0.0));
}
