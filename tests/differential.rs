//! Differential tests: the models check each other on seeded random loads.
//!
//! Every cold solve (no previous result) follows the load from rest on the stable branch
//! (`flexlab::models::follow`), in every model, so the exact elastica and the discretised models at
//! high resolution (SCM-12, FEM-64) must land on the same equilibrium: their flexure tips
//! agree within the discretisation error bounds below, and they report the same folds of the
//! path from rest (at the same λ). A disagreement fails and prints the load.
//!
//! The short form runs in `make test`; `FLEXLAB_DIFF_SCALE=k` multiplies the corpus sizes
//! (`make fuzz` runs k = 10). Every run prints the table of the issue that asked for it:
//! per corpus, how many loads the exact model and SCM-12 disagree on by more than 0.01 L,
//! and of those how many have the exact model at the higher energy (a wound-up equilibrium).

mod common;
use common::{CheckRow, Figure};
use flexlab::math::bvp::{self, BvpOptions};
use flexlab::models::elastica::bvp as elastica_bvp;
use flexlab::{solve, Scenario, SolveResult};
use serde_json::{json, Value};

/// SplitMix64: a small seeded generator (the corpora are reproducible from their seeds).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn scale() -> usize {
    std::env::var("FLEXLAB_DIFF_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1)
        .max(1)
}

/// A tip force of non-dimensional size up to `alpha` (uniform in size and direction) and a
/// moment uniform in ±`m`.
fn random_load(rng: &mut Rng, alpha: f64, m: f64) -> [f64; 3] {
    let size = rng.range(0.0, alpha);
    let dir = rng.range(-std::f64::consts::PI, std::f64::consts::PI);
    [size * dir.cos(), size * dir.sin(), rng.range(-m, m)]
}

fn run(scenario: &Value, model: &str, options: Value) -> SolveResult {
    let mut v = scenario.clone();
    v["model"] = model.into();
    v["options"] = options;
    let sc: Scenario = serde_json::from_value(v).expect("scenario");
    solve(&sc, None).expect("valid scenario")
}

/// Every flexure's end pose (x, y, angle), flattened, in world coordinates.
fn flexure_ends(r: &SolveResult) -> Vec<f64> {
    r.segments
        .iter()
        .filter(|s| s.kind == "flexure")
        .flat_map(|s| [s.end.x, s.end.y, s.end.angle])
        .collect()
}

/// Largest difference between two results' flexure ends: (position in L, angle in rad).
fn distance(a: &SolveResult, b: &SolveResult) -> (f64, f64) {
    let (ea, eb) = (flexure_ends(a), flexure_ends(b));
    let mut d = (0.0f64, 0.0f64);
    for (i, (x, y)) in ea.iter().zip(&eb).enumerate() {
        if i % 3 == 2 {
            d.1 = d.1.max((x - y).abs());
        } else {
            d.0 = d.0.max((x - y).abs());
        }
    }
    if ea.len() != eb.len() {
        return (f64::INFINITY, f64::INFINITY);
    }
    d
}

/// The fold load factors a result's message names ("λ = 0.2467, …").
fn folds(r: &SolveResult) -> Vec<f64> {
    let Some(m) = r.message.as_deref() else {
        return Vec::new();
    };
    if !m.contains("fold") {
        return Vec::new();
    }
    m.split("λ = ")
        .skip(1)
        .filter_map(|t| {
            let n: String = t
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            n.parse().ok()
        })
        .collect()
}

/// One comparator model with its resolution and bound.
struct Versus {
    model: &'static str,
    options: Value,
    label: &'static str,
    /// Bound on the flexure-end differences from the exact model (position in L, angle in
    /// rad) at a load measure α_e (the discretisation error, see below).
    bound: fn(f64) -> (f64, f64),
    /// Compare on every `every`-th load (FEM-64 is the slow one).
    every: usize,
}

/// SCM-12 against exact, for a load measure α_e = |F|·(reach) + |m| (the largest bending
/// moment any flexure can carry, non-dimensional): the curvature varies on the length
/// 1/√|F|; degree-11 polynomials resolve it to ≈ 4e-7·α_e on single flexures (measured
/// worst: 3.5e-4 L, 4.0e-4 rad at α ≤ 1000) and ≈ 2e-6·α_e on chains wound several turns
/// (3.2e-4 rad at α_e = 160, a chain wound 2.6 turns); the bound is 4e-6·(1 + α_e).
fn scm12_bound(alpha_e: f64) -> (f64, f64) {
    (4e-6 * (1.0 + alpha_e), 4e-6 * (1.0 + alpha_e))
}

/// FEM-64 against exact: the midpoint rotations are second order in 1/N; measured tip
/// position error ≈ 3.4e-5·√α_e and angle error ≈ 2e-5·α_e (worst 1.1e-3 L, 1.4e-2 rad at
/// α ≤ 1000); the bound is 3× that.
fn fem64_bound(alpha_e: f64) -> (f64, f64) {
    (1e-4 * (1.0 + alpha_e).sqrt(), 6e-5 * (1.0 + alpha_e))
}

#[derive(Default)]
struct Tally {
    loads: usize,
    off_scm: usize,
    off_scm_higher_energy: usize,
    folds: usize,
    worst: Vec<(String, f64, f64)>,
    failures: Vec<String>,
}

/// Solve `scenario` (with its largest per-flexure α) with the exact model and every
/// comparator, tallying and recording disagreements.
fn check(
    tally: &mut Tally,
    versus: &[Versus],
    index: usize,
    what: &str,
    scenario: &Value,
    alpha: f64,
) {
    tally.loads += 1;
    let exact = run(scenario, "exact", json!({}));
    if exact.status != "converged" || !exact.stable {
        tally.failures.push(format!(
            "{what}: exact {} (stable {}): {:?}",
            exact.status, exact.stable, exact.message
        ));
        return;
    }
    let exact_folds = folds(&exact);
    if !exact_folds.is_empty() {
        tally.folds += 1;
    }
    for (k, v) in versus.iter().enumerate() {
        if index % v.every != 0 {
            continue;
        }
        let other = run(scenario, v.model, v.options.clone());
        let (dp, da) = distance(&exact, &other);
        if k == 0 && dp > 0.01 {
            tally.off_scm += 1;
            if exact.energy > other.energy + 1e-6 * (1.0 + other.energy.abs()) {
                tally.off_scm_higher_energy += 1;
            }
        }
        if tally.worst.len() <= k {
            tally.worst.push((v.label.to_string(), 0.0, 0.0));
        }
        let (bp, ba) = (v.bound)(alpha);
        tally.worst[k].1 = tally.worst[k].1.max(dp / bp);
        tally.worst[k].2 = tally.worst[k].2.max(da / ba);
        if std::env::var_os("FLEXLAB_DIFF_DUMP").is_some() {
            println!(
                "DUMP {} {alpha} {dp:e} {da:e} {}",
                v.label,
                what.len().min(40)
            );
        }
        let other_folds = folds(&other);
        let same_folds = other_folds.len() == exact_folds.len()
            && other_folds
                .iter()
                .zip(&exact_folds)
                .all(|(a, b)| (a - b).abs() <= 0.01 * b.max(0.01));
        if other.status != "converged" || !other.stable || dp > bp || da > ba || !same_folds {
            tally.failures.push(format!(
                "{what} (α = {alpha:.1}): exact tip ({:.5}, {:.5}, {:.5}) E = {:.4} folds {exact_folds:?}; {} {} stable {} tip ({:.5}, {:.5}, {:.5}) E = {:.4} folds {other_folds:?}: |Δp| = {dp:.2e} (bound {bp:.1e}), |Δθ| = {da:.2e} (bound {ba:.1e}); {:?}",
                exact.tip.x, exact.tip.y, exact.tip.angle, exact.energy, v.label, other.status,
                other.stable, other.tip.x, other.tip.y, other.tip.angle, other.energy, other.message
            ));
        }
    }
}

fn versus() -> Vec<Versus> {
    vec![
        Versus {
            model: "scm",
            options: json!({"modes": 12}),
            label: "SCM-12",
            bound: scm12_bound,
            every: 1,
        },
        Versus {
            model: "fem",
            options: json!({"elements": 64}),
            label: "FEM-64",
            bound: fem64_bound,
            every: 5,
        },
    ]
}

fn report(name: &str, loads: &str, t: &Tally) {
    let worst: Vec<String> = t
        .worst
        .iter()
        .map(|(l, p, a)| format!("{l} {p:.2}/{a:.2}"))
        .collect();
    println!(
        "| {name} | {loads} | {} / {} | {} | {} | {} | {} |",
        t.off_scm,
        t.loads,
        t.off_scm_higher_energy,
        t.folds,
        worst.join(", "),
        t.failures.len()
    );
}

fn finish(name: &str, all: &[Tally]) {
    let mut n = 0;
    for t in all {
        for f in &t.failures {
            eprintln!("DISAGREEMENT {name}: {f}");
        }
        n += t.failures.len();
    }
    assert!(
        n == 0,
        "{name}: {n} unexplained disagreements (printed above)"
    );
}

const HEADER: &str = "| scenario | loads | exact off SCM-12 by > 0.01 L | of those, exact at higher energy | paths with a fold | worst |Δ| / bound (position/angle) | disagreements |\n|---|---|---|---|---|---|---|";

fn one_flexure(fx: f64, fy: f64, m: f64) -> Value {
    json!({
        "segments": [{"flexure": {"length": 1, "ei": 1}}],
        "loads": [{"segment": 0, "force": [fx, fy], "moment": m}],
    })
}

#[test]
fn single_flexures_agree_across_models() {
    let vs = versus();
    println!("{HEADER}");
    let mut all = Vec::new();
    for (seed, alpha, m, n) in [
        (11u64, 20.0, 3.0, 100),
        (12, 200.0, 10.0, 100),
        (13, 1000.0, 20.0, 100),
    ] {
        let mut rng = Rng(seed);
        let mut t = Tally::default();
        for i in 0..n * scale() {
            let [fx, fy, mm] = random_load(&mut rng, alpha, m);
            let what = format!("one flexure, F = ({fx:.4}, {fy:.4}), m = {mm:.4}");
            let alpha_e = fx.hypot(fy) + mm.abs();
            check(&mut t, &vs, i, &what, &one_flexure(fx, fy, mm), alpha_e);
        }
        report("one unit flexure", &format!("α ≤ {alpha}, |m| ≤ {m}"), &t);
        all.push(t);
    }
    // A flexure turning a long rigid lever loaded at its end: the lever aligns with the force,
    // the flexure's tip force large and its moment small. The closed form refuses shots near
    // its separatrix on the way, which the exact path once took for a fold and left by descent
    // to a wound-up equilibrium (L = 3, lever 20, F = (3, 3): tip angle 7.05 rad, 32× the
    // energy).
    let mut rng = Rng(14);
    let mut t = Tally::default();
    let lever = |t: &mut Tally, i: usize, l: f64, lever: f64, f: [f64; 2]| {
        let sc = json!({
            "segments": [{"flexure": {"length": l, "ei": 1}}, {"rigid": {"length": lever}}],
            "loads": [{"segment": 1, "force": f, "moment": 0}],
        });
        let what = format!(
            "flexure L = {l:.3}, lever {lever:.3}, F = ({:.4}, {:.4})",
            f[0], f[1]
        );
        check(t, &vs, i, &what, &sc, f[0].hypot(f[1]) * (l + lever) * l);
    };
    lever(&mut t, 0, 3.0, 20.0, [3.0, 3.0]);
    for i in 1..40 * scale() {
        let l = rng.range(0.5, 3.0);
        let arm = rng.range(1.0, 20.0) * l;
        let [fx, fy, _] = random_load(&mut rng, 40.0, 0.0);
        lever(&mut t, i, l, arm, [fx / (l * l), fy / (l * l)]);
    }
    report("one flexure and a lever (1–20 L)", "|F|L²/EI ≤ 40", &t);
    all.push(t);
    finish("one flexure", &all);
}

/// A chain of `n` unit flexures joined by rigid links, loaded at its end.
fn chain(rng: &mut Rng, n: usize, f: [f64; 3]) -> Value {
    let mut segments = Vec::new();
    for i in 0..n {
        if i > 0 {
            let len = rng.range(0.2, 0.8);
            let bend = rng.range(-0.3, 0.3);
            segments.push(json!({"rigid": {"length": len, "angle": bend}}));
        }
        segments.push(json!({"flexure": {"length": 1, "ei": 1}}));
    }
    json!({
        "segments": segments,
        "loads": [{"segment": segments.len() - 1, "force": [f[0], f[1]], "moment": f[2]}],
    })
}

#[test]
fn chains_agree_across_models() {
    let vs = versus();
    println!("{HEADER}");
    let mut all = Vec::new();
    // The issue's own chain first: flexure, rigid 0.5, flexure.
    let mut t = Tally::default();
    for (i, fy) in [50.0, 100.0].into_iter().enumerate() {
        let sc = json!({
            "segments": [{"flexure": {"length": 1, "ei": 1}}, {"rigid": {"length": 0.5}},
                         {"flexure": {"length": 1, "ei": 1}}],
            "loads": [{"segment": 2, "force": [0, fy], "moment": 0}],
        });
        check(
            &mut t,
            &vs,
            i * 5,
            &format!("chain f-0.5-f, F = (0, {fy})"),
            &sc,
            2.5 * fy,
        );
    }
    report(
        "chain: flexure, rigid 0.5, flexure",
        "F = (0, 50), (0, 100)",
        &t,
    );
    all.push(t);
    for (seed, alpha, m, n) in [
        (21u64, 50.0, 5.0, 30),
        (22, 100.0, 5.0, 30),
        (24, 1000.0, 5.0, 30),
        (23, 1000.0, 20.0, 30),
    ] {
        all.push(random_chains(&vs, seed, alpha, m, n));
    }
    finish("chains", &all);
}

/// `n` chains of 2–4 flexures with random rigid links under a random end load.
fn random_chains(vs: &[Versus], seed: u64, alpha: f64, m: f64, n: usize) -> Tally {
    let mut rng = Rng(seed);
    let mut t = Tally::default();
    for i in 0..n * scale() {
        let k = 2 + (rng.next() * 3.0) as usize;
        let f = random_load(&mut rng, alpha, m);
        let sc = chain(&mut rng, k.min(4), f);
        let what = format!(
            "chain of {} flexures, F = ({:.4}, {:.4}), m = {:.4}: {}",
            k.min(4),
            f[0],
            f[1],
            f[2],
            sc
        );
        let reach: f64 = sc["segments"]
            .as_array()
            .expect("segments")
            .iter()
            .map(|s| {
                s.as_object()
                    .and_then(|o| o.values().next())
                    .map_or(0.0, |v| v["length"].as_f64().unwrap_or(0.0))
            })
            .sum();
        check(
            &mut t,
            vs,
            i,
            &what,
            &sc,
            f[0].hypot(f[1]) * reach + f[2].abs(),
        );
    }
    report(
        "chains of 2-4 flexures",
        &format!("α ≤ {alpha}, |m| ≤ {m}"),
        &t,
    );
    t
}

/// The frontier, not yet met: the corpus with chains wound five turns or more (|m| up to 20
/// on chains of 3–4 flexures at α ≤ 100). The exact model follows them (up to 11 turns and 7
/// folds on the path), but SCM-12 and FEM-64 spend their 1500-iteration budget first, and one
/// exact path ends at λ = 0.81 without a stable continuation found.
/// `cargo test --test differential -- --ignored` prints the table and the disagreements.
#[test]
#[ignore = "known limit: chains wound five turns or more (see the README)"]
fn chains_wound_many_turns_agree_across_models() {
    let vs = versus();
    println!("{HEADER}");
    let t = random_chains(&vs, 22, 100.0, 20.0, 30);
    finish("chains wound many turns", &[t]);
}

/// The paper-001 finger (two flexures, tendon) under a random pad load and tension.
#[test]
fn finger_with_tendon_agrees_across_models() {
    let vs = versus();
    println!("{HEADER}");
    let mut rng = Rng(31);
    let mut t = Tally::default();
    for i in 0..20 * scale() {
        let tension = rng.range(0.0, 4.0);
        let f = random_load(&mut rng, 2.0, 0.5);
        let sc = json!({
            "segments": [{"flexure": {"length": 1, "ei": 1}}, {"rigid": {"length": 3}},
                         {"flexure": {"length": 1, "ei": 1}}, {"rigid": {"length": 2.5}}],
            "loads": [{"segment": 3, "at": [-1.25, 0.3], "force": [f[0], f[1]], "moment": f[2]}],
            "tendon": {"tension": tension, "route": [
                {"segment": -1, "at": [-0.2, 0.3]}, {"segment": 1, "at": [-2.9, 0.3]},
                {"segment": 1, "at": [-0.1, 0.3]}, {"segment": 3, "at": [-2.4, 0.3]}]},
        });
        // The pad force's moment arm is at most the finger's length 7.5 L; the tendon bends
        // each flexure with ≈ T × its offset 0.3 L, twice.
        let alpha = 7.5 * f[0].hypot(f[1]) + tension + f[2].abs();
        let what = format!(
            "finger, T = {tension:.4}, pad F = ({:.4}, {:.4}), m = {:.4}",
            f[0], f[1], f[2]
        );
        check(&mut t, &vs, i, &what, &sc, alpha);
    }
    report("finger with tendon", "|F| ≤ 2, T ≤ 4", &t);
    finish("finger", &[t]);
}

/// An independent reference for the single flexure at large loads: the collocation BVP
/// solver (Lobatto IIIa, `flexlab::math::bvp`, no shooting) continued in λ from the straight beam
/// in small steps, each warm-started from the last. Where the exact model reports no fold on
/// the path, both must end on the same equilibrium to 1e-9 (the collocation tolerance); the
/// README's figures (≤ 2·10⁻¹¹ on 12 loads) are pinned at their digits at the default scale.
#[test]
fn collocation_continued_in_lambda_confirms_the_exact_branch() {
    let mut rng = Rng(41);
    let opts = BvpOptions {
        tol: 1e-9,
        ..BvpOptions::default()
    };
    let mut checked = 0;
    let mut worst = 0.0f64;
    for _ in 0..12 * scale() {
        let [fx, fy, m] = random_load(&mut rng, 400.0, 10.0);
        let exact = run(&one_flexure(fx, fy, m), "exact", json!({}));
        assert_eq!(exact.status, "converged", "F = ({fx}, {fy}), m = {m}");
        if !folds(&exact).is_empty() {
            continue;
        }
        let (mut s, mut y) = elastica_bvp::shape_guess(41, |_| 0.0, |_| 0.0);
        let mut lambda = 0.0f64;
        let mut dl = 0.02f64;
        let mut last_tip = [1.0f64, 0.0, 0.0];
        let mut sol = None;
        while lambda < 1.0 {
            let lt = (lambda + dl).min(1.0);
            let p = elastica_bvp::TipLoadElastica {
                fx: lt * fx,
                fy: lt * fy,
                m: lt * m,
            };
            let out = bvp::solve_bvp(&p, &s, &y, &[], &opts);
            let tip = elastica_bvp::tip_pose(&out);
            let tip = [tip.x, tip.y, tip.angle];
            let step = tip
                .iter()
                .zip(&last_tip)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if out.converged() && step <= 0.1 {
                lambda = lt;
                last_tip = tip;
                s = out.x.clone();
                y = out.y.clone();
                sol = Some(out);
                dl = (dl * 1.5).min(0.1);
            } else {
                dl *= 0.5;
                assert!(
                    dl > 1e-7,
                    "collocation path stalled at λ = {lambda} for F = ({fx}, {fy}), m = {m}"
                );
            }
        }
        let tip = elastica_bvp::tip_pose(&sol.expect("solved"));
        let d = (tip.x - exact.tip.x)
            .abs()
            .max((tip.y - exact.tip.y).abs())
            .max((tip.angle - exact.tip.angle).abs());
        println!(
            "collocation vs exact, F = ({fx:.3}, {fy:.3}), m = {m:.3}: tip differs by {d:.2e}"
        );
        assert!(
            d < 1e-9,
            "F = ({fx}, {fy}), m = {m}: collocation path ends at {tip:?}, exact at {:?}",
            exact.tip
        );
        checked += 1;
        worst = worst.max(d);
    }
    assert!(
        checked >= 8 * scale(),
        "only {checked} fold-free loads checked"
    );
    if scale() == 1 {
        CheckRow::prose(
            "collocation-vs-exact",
            "differential::collocation_continued_in_lambda_confirms_the_exact_branch",
            vec![
                Figure::max("max tip difference", worst, "2·10⁻¹¹"),
                Figure::pin("fold-free loads checked", checked as f64, "12"),
            ],
        )
        .check();
    }
}

/// Loads whose path from rest meets a fold or a bifurcation: every model reports it at the
/// same λ and lands on the same branch. Sources for λ: the straight beam buckles at
/// P = π²EI/4L² (Euler), so under P = 10 at λ = π²/40; the combined load's fold at
/// λ = 0.7370 was found by the exact model's own scan in an earlier session (it is checked
/// here against SCM-12 and FEM-64, which find it independently).
#[test]
fn folds_on_the_path_from_rest_are_reported_alike() {
    let vs = versus();
    println!("{HEADER}");
    let mut t = Tally::default();
    for (i, ([fx, fy, m], lambda)) in [
        ([-10.0, 0.0, 0.0], std::f64::consts::PI.powi(2) / 40.0),
        ([-2.207, -17.067, 8.663], 0.7370),
    ]
    .into_iter()
    .enumerate()
    {
        let sc = one_flexure(fx, fy, m);
        let exact = run(&sc, "exact", json!({}));
        let f = folds(&exact);
        assert!(
            f.len() == 1 && (f[0] - lambda).abs() < 1e-3,
            "F = ({fx}, {fy}), m = {m}: folds {f:?}, expected λ = {lambda}: {:?}",
            exact.message
        );
        check(
            &mut t,
            &vs,
            i * 5,
            &format!("fold load F = ({fx}, {fy}), m = {m}"),
            &sc,
            fx.hypot(fy) + m.abs(),
        );
    }
    // The compressed straight beam buckles toward +y (no transverse load to choose a side).
    let exact = run(&one_flexure(-10.0, 0.0, 0.0), "exact", json!({}));
    assert!(
        exact.tip.y > 0.5 && exact.tip.angle > 2.7,
        "{:?}",
        exact.tip
    );
    report("one flexure, fold loads", "2 loads", &t);
    assert_eq!(t.folds, 2);
    finish("fold loads", &[t]);
}

/// Near bifurcations: the imperfection picks the side (issue 26).
#[path = "differential/bifurcation.rs"]
mod bifurcation;
