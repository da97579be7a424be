//! Time the finger (tests/chain.rs) at one tendon tension with every model, cold, and its
//! load path: `cargo run --example tension -- 10`.
use flexlab::analysis::{load_path, PathOptions};
use flexlab::Scenario;

fn main() {
    let t: f64 = std::env::args().nth(1).map_or(10.0, |s| s.parse().unwrap());
    for (model, opts) in [
        ("exact", "{}"),
        ("scm", r#"{"modes": 3}"#),
        ("fem", r#"{"elements": 4}"#),
        ("fem", r#"{"elements": 16}"#),
        ("prb", "{}"),
        ("cc", "{}"),
        ("prb3r", "{}"),
    ] {
        let json = format!(
            r#"{{ "model": "{model}", "options": {opts},
  "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 3 }} }},
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 2.5 }} }} ],
  "loads":  [ {{ "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.5], "moment": 0 }} ],
  "tendon": {{ "tension": {t}, "route": [ {{ "segment": -1, "at": [-0.2, 0.3] }},
              {{ "segment": 1, "at": [-2.9, 0.3] }}, {{ "segment": 1, "at": [-0.1, 0.3] }},
              {{ "segment": 3, "at": [-2.4, 0.3] }} ] }} }}"#
        );
        let s: Scenario = serde_json::from_str(&json).unwrap();
        let v = s.validate().unwrap();
        let t0 = std::time::Instant::now();
        let r = v.solve(None);
        let solve = t0.elapsed();
        let t1 = std::time::Instant::now();
        let p = load_path(
            &v,
            &PathOptions {
                max: 1.0,
                steps: 25.0,
            },
        )
        .unwrap();
        println!(
            "{model} {opts}: {} tip ({:.3}, {:.3}, {:.3}) {:?} | path {} points {:?} {:?} | {:?}",
            r.status,
            r.tip.x,
            r.tip.y,
            r.tip.angle,
            solve,
            p.branches[0].points.len(),
            t1.elapsed(),
            p.message,
            r.message
        );
    }
}
