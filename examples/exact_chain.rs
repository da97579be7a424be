//! The exact chain at large loads, cold and warm: iterations and native time per case, with
//! SCM-12's tip for comparison. `cargo run --release --example exact_chain`.
use flexlab::{solve, Scenario};
use std::time::Instant;

fn flex(l: f64) -> serde_json::Value {
    serde_json::json!({"flexure": {"length": l, "ei": 1}})
}

fn scenario(model: &str, segments: Vec<serde_json::Value>, loads: serde_json::Value) -> Scenario {
    let (model, modes) = match model {
        "scm" => ("scm", 12),
        "scm8" => ("scm", 8),
        m => (m, 8),
    };
    serde_json::from_value(serde_json::json!({
        "model": model, "options": {"modes": modes},
        "segments": segments, "loads": loads
    }))
    .expect("scenario")
}

/// Best of `reps` runs of a solve: (ms, result).
fn timed(s: &Scenario, warm: Option<&[f64]>, reps: usize) -> (f64, flexlab::SolveResult) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..reps {
        let t = Instant::now();
        let r = solve(s, warm).expect("valid");
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
        out = Some(r);
    }
    (best, out.expect("a run"))
}

fn main() {
    let only = std::env::args().nth(1);
    let mut cases: Vec<(String, Vec<serde_json::Value>, serde_json::Value)> = Vec::new();
    for f in [10.0, 50.0, 100.0, 200.0, 400.0, 1000.0] {
        cases.push((
            format!("two flexures, tip (0,-{f})"),
            vec![flex(1.0), flex(1.0)],
            serde_json::json!([{"segment": 1, "at": [0, 0], "force": [0, -f], "moment": 0}]),
        ));
    }
    for f in [100.0, 1000.0] {
        cases.push((
            format!("flexure, rigid 0.5, flexure, tip ({f},-{f}) and moment 5"),
            vec![flex(1.0), serde_json::json!({"rigid": {"length": 0.5, "angle": 0.3}}), flex(1.0)],
            serde_json::json!([{"segment": 2, "at": [0, 0], "force": [f / 2f64.sqrt(), -f / 2f64.sqrt()], "moment": 5}]),
        ));
    }
    cases.push((
        "flexure and a 20 L lever, tip (0,-3)".into(),
        vec![flex(1.0), serde_json::json!({"rigid": {"length": 20}})],
        serde_json::json!([{"segment": 1, "at": [0, 0], "force": [0, -3], "moment": 0}]),
    ));
    cases.push((
        "64 flexures of 1/64, tip (0,-3)".into(),
        (0..64).map(|_| flex(1.0 / 64.0)).collect(),
        serde_json::json!([{"segment": 63, "at": [0, 0], "force": [0, -3], "moment": 0}]),
    ));
    for (name, segs, loads) in cases {
        if only.as_ref().is_some_and(|o| !name.contains(o.as_str())) {
            continue;
        }
        let ex = scenario("exact", segs.clone(), loads.clone());
        let (ms, r) = timed(&ex, None, 1);
        // SCM-12 where the chain is small enough for it (else SCM-8).
        let d = solve(&scenario("scm", segs.clone(), loads.clone()), None)
            .or_else(|_| solve(&scenario("scm8", segs.clone(), loads.clone()), None))
            .map_or(f64::NAN, |s| {
                (r.tip.x - s.tip.x).abs().max((r.tip.y - s.tip.y).abs())
            });
        // Warm: the same scenario with the load 1 % larger, from this state.
        let mut wl = loads.clone();
        for l in wl.as_array_mut().expect("loads") {
            for k in 0..2 {
                l["force"][k] = (l["force"][k].as_f64().unwrap_or(0.0) * 1.01).into();
            }
        }
        let wex = scenario("exact", segs.clone(), wl);
        let (wms, wr) = timed(&wex, Some(&r.state.q), 5);
        println!(
            "{name}: cold {} it {} {ms:.2} ms (|tip − SCM| {d:.1e}) | warm {} it {} {wms:.3} ms | {:?}",
            r.status, r.iterations, wr.status, wr.iterations, r.message
        );
    }
}
