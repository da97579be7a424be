//! Native benchmark of `flexlab::solve` on the cases of `tools/bench-js-scipy/cases.mjs` (the Node and
//! Chromium benches), cold and warm-started (a page-like drag), and on the exact elastica
//! cases of `tools/bench-js-scipy/elastica-cases.json`. Prints a table; with BENCH_JSON=path also writes
//! JSON, which `tools/bench-js-scipy/table.mjs` puts beside the Node and Chromium (wasm) figures as ratios.

use std::time::Instant;

mod common;

use flexlab::{solve, Scenario};

fn scenario(model: &str, fy: f64, opts: Option<&str>) -> Scenario {
    let opts = opts
        .map(|o| format!(r#""options": {{ {o} }},"#))
        .unwrap_or_default();
    serde_json::from_str(&format!(
        r#"{{ "model": "{model}", {opts} "segments": [ {{ "flexure": {{ "length": 1.0, "ei": 1.0 }} }} ],
             "loads": [ {{ "segment": 0, "at": [0, 0], "force": [0.0, {fy}], "moment": 0.0 }} ],
             "probes": [ {{ "segment": 0, "at": [0, 0] }} ] }}"#
    ))
    .unwrap()
}

struct Stats {
    median_us: f64,
    p90_us: f64,
    calls: usize,
}

fn measure(budget_s: f64, mut f: impl FnMut(usize)) -> Stats {
    for i in 0..3 {
        f(i);
    }
    let mut times = Vec::new();
    let start = Instant::now();
    let mut i = 0;
    while start.elapsed().as_secs_f64() < budget_s || times.len() < 5 {
        let t = Instant::now();
        f(i);
        i += 1;
        times.push(t.elapsed().as_secs_f64() * 1e6);
    }
    times.sort_by(f64::total_cmp);
    let q = |p: f64| times[((p * times.len() as f64) as usize).min(times.len() - 1)];
    Stats {
        median_us: q(0.5),
        p90_us: q(0.9),
        calls: times.len(),
    }
}

/// Print a table row and return its JSON.
fn row(name: &str, cold: &Stats, warm: &Stats) -> String {
    println!(
        "{name:<22}  {:>11.1}  {:>8.1}  {:>11.1}  {:>8.1}",
        cold.median_us, cold.p90_us, warm.median_us, warm.p90_us
    );
    format!(
        r#"{{"case":"{name}","cold":{{"median_us":{},"p90_us":{},"calls":{}}},"warm":{{"median_us":{},"p90_us":{},"calls":{}}}}}"#,
        cold.median_us, cold.p90_us, cold.calls, warm.median_us, warm.p90_us, warm.calls
    )
}

fn main() {
    let budget: f64 = std::env::var("BENCH_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.5);
    let cases: [(&str, &str, f64, Option<&str>); 6] = [
        ("exact, fy=1", "exact", 1.0, None),
        ("exact, fy=5", "exact", 5.0, None),
        ("scm modes=3, fy=1", "scm", 1.0, Some(r#""modes": 3"#)),
        ("scm modes=12, fy=5", "scm", 5.0, Some(r#""modes": 12"#)),
        ("cc, fy=1", "cc", 1.0, None),
        (
            "fem elements=16, fy=1",
            "fem",
            1.0,
            Some(r#""elements": 16"#),
        ),
    ];
    let mut json = Vec::new();
    println!(
        "{:<22}  {:>11}  {:>8}  {:>11}  {:>8}",
        "case (native)", "cold med µs", "cold p90", "warm med µs", "warm p90"
    );
    for (name, model, fy, modes) in cases {
        let s = scenario(model, fy, modes);
        let cold = measure(budget, |_| {
            std::hint::black_box(solve(&s, None).unwrap());
        });
        let frames = 60.0;
        let mut moving = scenario(model, 0.9 * fy, modes);
        let mut prev = solve(&moving, None).unwrap().state.q;
        let warm = measure(budget, |i| {
            moving.loads[0].force[1] = fy * (0.9 + 0.1 * (i as f64 % frames) / frames);
            let r = solve(&moving, Some(&prev)).unwrap();
            prev = r.state.q;
        });
        json.push(row(name, &cold, &warm));
    }
    // The two-link finger (paper 001 Fig. 7): equilibrium and both pad compliances, per model.
    let finger = |model: &str| -> Scenario {
        serde_json::from_str(&format!(
            r#"{{ "model": "{model}", "options": {{ "modes": 3, "elements": 16 }},
  "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 3 }} }},
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 2.5 }} }} ],
  "loads":  [ {{ "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.05], "moment": 0 }} ],
  "tendon": {{ "tension": 1.5, "route": [ {{ "segment": -1, "at": [-0.2, 0.3] }},
              {{ "segment": 1, "at": [-2.9, 0.3] }}, {{ "segment": 1, "at": [-0.1, 0.3] }},
              {{ "segment": 3, "at": [-2.4, 0.3] }} ] }},
  "probes": [ {{ "segment": 1, "at": [-1.5, 0.3] }}, {{ "segment": 3, "at": [-1.25, 0.3] }} ] }}"#
        ))
        .unwrap()
    };
    for model in ["exact", "scm", "cc", "prb", "fem"] {
        let name = format!("finger {model}");
        let s = finger(model);
        let cold = measure(budget, |_| {
            std::hint::black_box(solve(&s, None).unwrap());
        });
        let mut moving = finger(model);
        moving.loads[0].force[1] = -0.05 * 0.9;
        let mut prev = solve(&moving, None).unwrap().state.q;
        let warm = measure(budget, |i| {
            moving.loads[0].force[1] = -0.05 * (0.9 + 0.1 * (i as f64 % 60.0) / 60.0);
            let r = solve(&moving, Some(&prev)).unwrap();
            prev = r.state.q;
        });
        json.push(row(&name, &cold, &warm));
    }
    // Mechanisms (tools/bench-js-scipy/cases.mjs: parallelogram, crossPivot), exact and SCM-3,
    // cold and warm (the drive or moment moving over 0.9…1.0 × nominal in 60 frames).
    let mechanism = |model: &str, kind: &str, k: f64| -> flexlab::scenario::MechanismScenario {
        let opts = if model == "scm" {
            r#""options": { "modes": 3 },"#
        } else {
            ""
        };
        let h = 0.5 / 2f64.sqrt();
        let body = if kind == "parallelogram" {
            format!(
                r#""bodies": [ {{ "pose": {{ "x": 1, "y": 0.25, "angle": 0 }} }} ],
  "flexures": [ {{ "length": 1, "ei": 1, "base": {{ "body": -1, "at": [0, 0], "angle": 0 }}, "tip": {{ "body": 0 }} }},
                {{ "length": 1, "ei": 1, "base": {{ "body": -1, "at": [0, 0.5], "angle": 0 }}, "tip": {{ "body": 0 }} }} ],
  "drives": [ {{ "body": 0, "at": [0, 0], "y": {} }} ]"#,
                0.25 + 0.1 * k
            )
        } else {
            format!(
                r#""bodies": [ {{ "pose": {{ "x": 0, "y": 0, "angle": 0 }} }} ],
  "flexures": [ {{ "length": 1, "ei": 1, "base": {{ "body": -1, "at": [{}, {}], "angle": {} }}, "tip": {{ "body": 0 }} }},
                {{ "length": 1, "ei": 1, "base": {{ "body": -1, "at": [{}, {}], "angle": {} }}, "tip": {{ "body": 0 }} }} ],
  "loads": [ {{ "body": 0, "at": [0, 0], "force": [0, 0], "moment": {} }} ]"#,
                -h,
                -h,
                std::f64::consts::FRAC_PI_4,
                h,
                -h,
                3.0 * std::f64::consts::FRAC_PI_4,
                0.5 * k
            )
        };
        serde_json::from_str(&format!(
            r#"{{ "model": "{model}", {opts} {body}, "probes": [ {{ "body": 0, "at": [0, 0] }} ] }}"#
        ))
        .unwrap()
    };
    for (kind, label) in [("parallelogram", "drive 0.1"), ("cross", "m=0.5")] {
        for model in ["exact", "scm"] {
            let name = if kind == "parallelogram" {
                format!("parallelogram {model}, {label}")
            } else {
                format!("cross pivot {model}, {label}")
            };
            let s = mechanism(model, kind, 1.0);
            let r = flexlab::scenario::solve_mechanism(&s, None).unwrap();
            assert_eq!(r.status, "converged", "{name}: {:?}", r.message);
            let cold = measure(budget, |_| {
                std::hint::black_box(flexlab::scenario::solve_mechanism(&s, None).unwrap());
            });
            let frames: Vec<_> = (0..60)
                .map(|i| mechanism(model, kind, 0.9 + 0.1 * i as f64 / 60.0))
                .collect();
            let mut prev = flexlab::scenario::solve_mechanism(&frames[0], None)
                .unwrap()
                .state
                .q;
            let warm = measure(budget, |i| {
                let r = flexlab::scenario::solve_mechanism(&frames[i % 60], Some(&prev)).unwrap();
                prev = r.state.q;
            });
            json.push(row(&name, &cold, &warm));
        }
    }
    // The exact single-flexure elastica cases (tools/bench-js-scipy/elastica-cases.json): cold, and warm from
    // the solution at warm_factor × the load (the same previous for every call).
    let spec: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tools/bench-js-scipy/elastica-cases.json"
        ))
        .expect("tools/bench-js-scipy/elastica-cases.json"),
    )
    .expect("elastica-cases.json is JSON");
    let warm_factor = spec["warm_factor"].as_f64().unwrap_or(0.99);
    let mut elastica = Vec::new();
    for c in spec["cases"].as_array().expect("cases") {
        let name = c["name"].as_str().unwrap_or("?");
        let (fx, fy, m) = (
            c["fx"].as_f64().unwrap_or(0.0),
            c["fy"].as_f64().unwrap_or(0.0),
            c["m"].as_f64().unwrap_or(0.0),
        );
        let make = |k: f64| -> Scenario {
            serde_json::from_str(&format!(
                r#"{{ "model": "exact", "segments": [ {{ "flexure": {{ "length": 1.0, "ei": 1.0 }} }} ],
                     "loads": [ {{ "segment": 0, "at": [0, 0], "force": [{}, {}], "moment": {} }} ] }}"#,
                k * fx,
                k * fy,
                k * m
            ))
            .unwrap()
        };
        let s = make(1.0);
        let r = solve(&s, None).unwrap();
        let cold = measure(budget, |_| {
            std::hint::black_box(solve(&s, None).unwrap());
        });
        let prev = solve(&make(warm_factor), None).unwrap().state.q;
        let warm = measure(budget, |_| {
            std::hint::black_box(solve(&s, Some(&prev)).unwrap());
        });
        println!(
            "{name:<22}  {:>11.1}  {:>8.1}  {:>11.1}  {:>8.1}",
            cold.median_us, cold.p90_us, warm.median_us, warm.p90_us
        );
        elastica.push(format!(
            r#"{{"case":"{name}","status":"{}","tip":{{"x":{},"y":{},"angle":{}}},"cold":{{"median_us":{},"p90_us":{},"calls":{}}},"warm":{{"median_us":{},"p90_us":{},"calls":{}}}}}"#,
            r.status, r.tip.x, r.tip.y, r.tip.angle,
            cold.median_us, cold.p90_us, cold.calls, warm.median_us, warm.p90_us, warm.calls
        ));
    }
    common::write_json(&format!(
        r#"{{"rows":[{}],"elastica":[{}]}}"#,
        json.join(","),
        elastica.join(",")
    ));
}
