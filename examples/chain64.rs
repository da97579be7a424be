//! Profiling target: the 64-flexure SCM-3 chain of `benches/scaling.rs` (each flexure 1/64
//! long, EI 1, tip force (0, −3)), solved warm (the drag's load 0.9…1.0×) `REPS` times
//! (default 200; first argument), printing the median time per solve.
//! `cargo run --release --example chain64 -- 200`; model and options as second and third
//! arguments (default `scm` `"modes": 3`).
use flexlab::{solve, Scenario};
use std::time::Instant;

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

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let reps: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(200);
    let model = args.get(2).map_or("scm", |s| s.as_str());
    let opts = args.get(3).map_or(r#""modes": 3"#, |s| s.as_str());
    let frames: Vec<Scenario> = (0..60)
        .map(|i| chain(model, opts, 64, 0.9 + 0.1 * i as f64 / 60.0))
        .collect();
    let c = Instant::now();
    let first = solve(&frames[0], None).expect("solves");
    println!(
        "cold {:.3} ms, {} ({} it)",
        c.elapsed().as_secs_f64() * 1e3,
        first.status,
        first.iterations
    );
    let mut prev = Some(first.state.q);
    let mut t = Vec::with_capacity(reps);
    let mut its = 0;
    for i in 0..reps {
        let c = Instant::now();
        let r = solve(&frames[(i + 1) % 60], prev.as_deref()).expect("solves");
        t.push(c.elapsed().as_secs_f64() * 1e3);
        its += r.iterations;
        prev = Some(r.state.q);
    }
    t.sort_by(f64::total_cmp);
    println!(
        "warm median {:.3} ms over {reps} ({:.1} it each)",
        t[reps / 2],
        its as f64 / reps as f64
    );
}
