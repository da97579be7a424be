//! The wound-up equilibria of issue 11: cold solves of the exact model against SCM-12 and
//! FEM-128 on the issue's examples. `cargo run --release --example wound`.
use flexlab::{solve, Scenario};

fn run(label: &str, json: &str) {
    for model in ["exact", "scm", "fem"] {
        let mut v: serde_json::Value = serde_json::from_str(json).unwrap();
        v["model"] = model.into();
        v["options"] = serde_json::json!({"modes": 12, "elements": 128});
        let sc: Scenario = serde_json::from_value(v).unwrap();
        let t = std::time::Instant::now();
        let r = solve(&sc, None).unwrap();
        println!(
            "{label:>28} {model:>5}: {} tip ({:.5}, {:.5}, {:.5}) energy {:.4} stable {} it {} {:?} {:?}",
            r.status, r.tip.x, r.tip.y, r.tip.angle, r.energy, r.stable, r.iterations, t.elapsed(), r.message
        );
    }
}

fn main() {
    let one = |fx: f64, fy: f64, m: f64| {
        format!(
            r#"{{"segments":[{{"flexure":{{"length":1,"ei":1}}}}],"loads":[{{"segment":0,"force":[{fx},{fy}],"moment":{m}}}]}}"#
        )
    };
    let chain = |fx: f64, fy: f64, m: f64| {
        format!(
            r#"{{"segments":[{{"flexure":{{"length":1,"ei":1}}}},{{"rigid":{{"length":0.5}}}},{{"flexure":{{"length":1,"ei":1}}}}],"loads":[{{"segment":2,"force":[{fx},{fy}],"moment":{m}}}]}}"#
        )
    };
    run("one (51.66, 50.28, 0.13)", &one(51.66, 50.28, 0.13));
    run("one (0, 50, 0)", &one(0.0, 50.0, 0.0));
    run("one (0, 500, 0)", &one(0.0, 500.0, 0.0));
    run("one (-10, 0, 0)", &one(-10.0, 0.0, 0.0));
    run("one (-300, 20, 5)", &one(-300.0, 20.0, 5.0));
    run("chain (0, 50, 0)", &chain(0.0, 50.0, 0.0));
    run("chain (0, 100, 0)", &chain(0.0, 100.0, 0.0));
}
