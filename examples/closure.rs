//! Scan the page's "finger-closing" preset (pad loads (0, −0.05) at both pads) over the tendon
//! tension with one model, warm-started, and print the tip and each tendon route segment's
//! length: `cargo run --release --example closure -- scm '{"modes": 3}' 0 12 0.25` (with
//! `PRECISE=1` also the tip to full precision, for regression values; one tension, t0 = t1,
//! is a cold solve).
use flexlab::Scenario;

fn scenario(model: &str, opts: &str, t: f64) -> Scenario {
    let json = format!(
        r#"{{ "model": "{model}", "options": {opts},
  "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 3 }} }},
                {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 2.5 }} }} ],
  "loads":  [ {{ "segment": 1, "at": [-1.5, 0.3], "force": [0, -0.05], "moment": 0 }},
              {{ "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.05], "moment": 0 }} ],
  "tendon": {{ "tension": {t}, "route": [ {{ "segment": -1, "at": [-0.2, 0.3] }},
              {{ "segment": 1, "at": [-2.9, 0.3] }}, {{ "segment": 1, "at": [-0.1, 0.3] }},
              {{ "segment": 3, "at": [-2.4, 0.3] }} ] }} }}"#
    );
    serde_json::from_str(&json).unwrap()
}

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let model = a.first().map_or("scm", |s| s.as_str());
    let opts = a.get(1).map_or(r#"{"modes": 3}"#, |s| s.as_str());
    let num = |i: usize, d: f64| a.get(i).map_or(d, |s| s.parse().unwrap());
    let (t0, t1, dt) = (num(2, 0.0), num(3, 12.0), num(4, 0.25));
    let mut warm: Option<Vec<f64>> = None;
    let mut t = t0;
    while t <= t1 + 1e-12 {
        let v = scenario(model, opts, t).validate().unwrap();
        let c = std::time::Instant::now();
        let r = v.solve(warm.as_deref());
        let el = c.elapsed();
        let segs: Vec<String> = r.tendon.as_ref().map_or(vec![], |td| {
            let p = &td.path;
            (1..p.x.len())
                .map(|i| format!("{:.4}", (p.x[i] - p.x[i - 1]).hypot(p.y[i] - p.y[i - 1])))
                .collect()
        });
        println!(
            "T {t:6.3} {} it {:4} {el:?} tip ({:.3}, {:.3}, {:.3}) segs {segs:?} {:?}",
            r.status, r.iterations, r.tip.x, r.tip.y, r.tip.angle, r.message
        );
        if std::env::var("PRECISE").is_ok() {
            println!("{t} {:?} {:?} {:?}", r.tip.x, r.tip.y, r.tip.angle);
        }
        if r.status == "converged" {
            warm = Some(r.state.q.clone());
        }
        t += dt;
    }
}
