//! Discretised chain speed figures (issue: chain solve speed): an N-flexure SCM-3 chain
//! (N = 1, 2, 4, …, 32 and 63 — a scenario holds 64 segments, one is the loaded rigid link — each flexure of length 1/N, EI = 1, tip force (0, −3)) cold and warm;
//! the page's finger preset (tension 2.5) load sweep of 25 λ with every model; and a
//! 100-point load path of one flexure. `cargo run --release --example chain_speed`.
use flexlab::analysis::{load_path, PathOptions};
use flexlab::Scenario;
use std::time::Instant;

fn best<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut t = f64::INFINITY;
    let mut out = None;
    for _ in 0..reps {
        let c = Instant::now();
        let r = f();
        t = t.min(c.elapsed().as_secs_f64() * 1e3);
        out = Some(r);
    }
    (t, out.unwrap())
}

fn main() {
    for n in [1usize, 2, 4, 8, 16, 32, 63] {
        let segs: Vec<String> = (0..n)
            .map(|_| {
                format!(
                    r#"{{ "flexure": {{ "length": {}, "ei": 1 }} }}"#,
                    1.0 / n as f64
                )
            })
            .collect();
        // one rigid link of zero length at the end carries the load, so that N = 1 is a chain
        let json = format!(
            r#"{{ "model": "scm", "options": {{ "modes": 3 }}, "segments": [ {}, {{ "rigid": {{ "length": 0 }} }} ],
  "loads": [ {{ "segment": {n}, "at": [0, 0], "force": [0, -3], "moment": 0 }} ] }}"#,
            segs.join(", ")
        );
        let s: Scenario = serde_json::from_str(&json).unwrap();
        let v = s.validate().unwrap();
        let (cold, r) = best(3, || v.solve(None));
        let (warm, w) = best(5, || v.solve(Some(&r.state.q)));
        println!(
            "SCM-3 chain N = {n:2}: cold {cold:8.3} ms ({} its, {}), warm {warm:8.3} ms ({} its)",
            r.iterations, r.status, w.iterations
        );
    }
    let mut total = 0.0;
    for (model, opts) in [
        ("exact", "{}"),
        ("scm", r#"{"modes": 3}"#),
        ("fem", r#"{"elements": 16}"#),
        ("prb", "{}"),
        ("cc", "{}"),
        ("prb3r", "{}"),
    ] {
        let json = format!(
            r#"{{ "model": "{model}", "options": {opts},
  "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 3 }} }},
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 2.5 }} }} ],
  "loads":  [ {{ "segment": 1, "at": [-1.5, 0.3], "force": [0, -0.05], "moment": 0 }},
              {{ "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.05], "moment": 0 }} ],
  "tendon": {{ "tension": 2.5, "route": [ {{ "segment": -1, "at": [-0.2, 0.3] }},
              {{ "segment": 1, "at": [-2.9, 0.3] }}, {{ "segment": 1, "at": [-0.1, 0.3] }},
              {{ "segment": 3, "at": [-2.4, 0.3] }} ] }} }}"#
        );
        let s: Scenario = serde_json::from_str(&json).unwrap();
        let v = s.validate().unwrap();
        let opts = PathOptions {
            max: 1.0,
            steps: 24.0,
        };
        let (t, p) = best(3, || load_path(&v, &opts).unwrap());
        total += t;
        println!(
            "finger sweep 25 λ {model} {opts:?}: {t:8.3} ms ({} points)",
            p.branches[0].points.len(),
            opts = opts.steps
        );
    }
    println!("finger sweep, all models: {total:.3} ms");
    let json = r#"{ "model": "scm", "options": { "modes": 3 }, "segments": [ { "flexure": { "length": 1, "ei": 1 } } ],
  "loads": [ { "segment": 0, "at": [0, 0], "force": [0, -3], "moment": 0 } ] }"#;
    let v = serde_json::from_str::<Scenario>(json)
        .unwrap()
        .validate()
        .unwrap();
    let opts = PathOptions {
        max: 1.0,
        steps: 99.0,
    };
    let (t, p) = best(5, || load_path(&v, &opts).unwrap());
    println!(
        "one flexure SCM-3, 100-point load path: {t:.3} ms ({} points)",
        p.branches[0].points.len()
    );
}
