//! Scaling of `flexlab::solve` (native): time against chain length N = 1, 2, 4, …, 64
//! flexures for every model (each flexure length 1/N, EI 1, tip force (0, −3) on the last),
//! cold and warm (a drag: the load moves 0.9…1.0× over 60 calls, the previous result passed),
//! and against SCM modes (3…16) and FEM elements (4…128) on one unit flexure with the same
//! load. Prints each series with the least-squares exponent p of log t = p log N + c; a case
//! the coordinate cap (`MAX_DOFS`) refuses prints "refused (cap)"; once one solve of a series
//! takes over 2 s its larger sizes are skipped (and said so). With BENCH_JSON=path also writes
//! JSON for `tools/bench-js-scipy/table.mjs`. `cargo bench --bench scaling`.

use std::time::Instant;

mod common;

use flexlab::{solve, Scenario};

/// The chain of `n` flexures of length 1/n (model and options JSON), tip force (0, k·−3).
fn chain(model: &str, opts: &str, n: usize, k: f64) -> Scenario {
    let seg = format!(
        r#"{{ "flexure": {{ "length": {}, "ei": 1.0 }} }}"#,
        1.0 / n as f64
    );
    let segs = vec![seg; n].join(",");
    serde_json::from_str(&format!(
        r#"{{ "model": "{model}", "options": {{ {opts} }}, "segments": [ {segs} ],
             "loads": [ {{ "segment": {}, "at": [0, 0], "force": [0.0, {}], "moment": 0.0 }} ] }}"#,
        n - 1,
        -3.0 * k
    ))
    .expect("chain scenario")
}

/// Median µs of `f` over ≥ 3 calls and ~`budget` s (one untimed call first).
fn median_us(budget: f64, mut f: impl FnMut(usize)) -> f64 {
    f(0);
    let mut t = Vec::new();
    let start = Instant::now();
    let mut i = 1;
    while t.len() < 3 || (start.elapsed().as_secs_f64() < budget && t.len() < 10_000) {
        let s = Instant::now();
        f(i);
        i += 1;
        t.push(s.elapsed().as_secs_f64() * 1e6);
    }
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

/// Least-squares slope of log t on log n over the measured points.
fn exponent(pts: &[(f64, f64)]) -> Option<f64> {
    if pts.len() < 2 {
        return None;
    }
    let k = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), (n, t)| (a + n.ln(), b + t.ln()));
    let (mx, my) = (mx / k, my / k);
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), (n, t)| {
        (a + (n.ln() - mx) * (t.ln() - my), b + (n.ln() - mx).powi(2))
    });
    Some(sxy / sxx)
}

/// One series: `make(size, load factor)` for each size; JSON of its points and exponents.
fn series(
    label: &str,
    sizes: &[usize],
    budget: f64,
    make: impl Fn(usize, f64) -> Scenario,
) -> String {
    let mut pts = Vec::new();
    let (mut fit_cold, mut fit_warm) = (Vec::new(), Vec::new());
    let mut skip = false;
    for &n in sizes {
        if skip {
            println!("{label:<12} {n:>4}  skipped (a smaller size took over 2 s a solve)");
            pts.push(format!(r#"{{"n":{n},"skipped":true}}"#));
            continue;
        }
        let s = make(n, 1.0);
        let t0 = Instant::now();
        let first = match solve(&s, None) {
            Ok(r) => r,
            Err(e) => {
                let msg = e.to_string();
                let cap = msg.contains("at most 512");
                println!(
                    "{label:<12} {n:>4}  {}",
                    if cap {
                        "refused (cap)".into()
                    } else {
                        msg.clone()
                    }
                );
                pts.push(format!(
                    r#"{{"n":{n},"refused":{},"error":{}}}"#,
                    cap,
                    serde_json::to_string(&msg).unwrap_or_default()
                ));
                continue;
            }
        };
        let once = t0.elapsed().as_secs_f64();
        let b = if once > 0.2 { 0.0 } else { budget };
        let cold = median_us(b, |_| {
            std::hint::black_box(solve(&s, None).ok());
        });
        let frames: Vec<Scenario> = (0..60)
            .map(|i| make(n, 0.9 + 0.1 * i as f64 / 60.0))
            .collect();
        let mut prev = solve(&frames[0], None).ok().map(|r| r.state.q);
        let warm = median_us(b, |i| {
            let r = solve(&frames[i % 60], prev.as_deref()).ok();
            prev = r.map(|r| r.state.q);
        });
        println!(
            "{label:<12} {n:>4}  cold {cold:>11.1} µs  warm {warm:>11.1} µs  {} ({} it)",
            first.status, first.iterations
        );
        if first.status == "converged" {
            fit_cold.push((n as f64, cold));
            fit_warm.push((n as f64, warm));
        }
        pts.push(format!(
            r#"{{"n":{n},"status":"{}","iterations":{},"cold_us":{cold},"warm_us":{warm}}}"#,
            first.status, first.iterations
        ));
        if once.max(cold * 1e-6) > 2.0 {
            skip = true;
        }
    }
    let (pc, pw) = (exponent(&fit_cold), exponent(&fit_warm));
    let f = |p: Option<f64>| p.map_or("null".into(), |p| format!("{p:.3}"));
    println!(
        "{label:<12} fitted exponent: cold {}, warm {}",
        f(pc),
        f(pw)
    );
    format!(
        r#"{{"series":"{label}","points":[{}],"exponent_cold":{},"exponent_warm":{}}}"#,
        pts.join(","),
        f(pc),
        f(pw)
    )
}

fn main() {
    let budget: f64 = std::env::var("BENCH_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(0.5)
        .min(0.5);
    let ns = [1, 2, 4, 8, 16, 32, 64];
    let models: [(&str, &str, &str); 6] = [
        ("exact", "exact", ""),
        ("SCM-3", "scm", r#""modes": 3"#),
        ("CC", "cc", ""),
        ("PRB", "prb", ""),
        ("PRB-3R", "prb3r", ""),
        ("FEM-4", "fem", r#""elements": 4"#),
    ];
    let mut chains = Vec::new();
    println!("chain of N flexures (length 1/N each, EI 1, tip force (0, -3)):");
    for (label, model, opts) in models {
        chains.push(series(label, &ns, budget, |n, k| chain(model, opts, n, k)));
    }
    println!("one unit flexure, tip force (0, -3):");
    let modes = series("SCM modes", &[3, 4, 6, 8, 12, 16], budget, |m, k| {
        chain("scm", &format!(r#""modes": {m}"#), 1, k)
    });
    let elements = series("FEM elements", &[4, 8, 16, 32, 64, 128], budget, |e, k| {
        chain("fem", &format!(r#""elements": {e}"#), 1, k)
    });
    common::write_json(&format!(
        r#"{{"chains":[{}],"scm_modes":{modes},"fem_elements":{elements}}}"#,
        chains.join(",")
    ));
}
