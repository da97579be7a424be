//! Solve one scenario (JSON, first argument) with every model, cold: tip, energy, message.
//! `cargo run --example case -- '{"segments": …}'`.
use flexlab::{solve, Scenario};

fn main() {
    let json = std::env::args().nth(1).expect("a scenario as JSON");
    for (model, options) in [
        ("exact", serde_json::json!({})),
        ("scm", serde_json::json!({"modes": 12})),
        ("scm", serde_json::json!({"modes": 8})),
        ("fem", serde_json::json!({"elements": 64})),
    ] {
        let mut v: serde_json::Value = serde_json::from_str(&json).expect("JSON");
        v["model"] = model.into();
        v["options"] = options.clone();
        let sc: Scenario = serde_json::from_value(v).expect("scenario");
        let t = std::time::Instant::now();
        let r = solve(&sc, None).expect("valid");
        println!(
            "{model} {options}: {} stable {} tip ({:.5}, {:.5}, {:.5}) E {:.4} it {} {:?}: {:?}",
            r.status,
            r.stable,
            r.tip.x,
            r.tip.y,
            r.tip.angle,
            r.energy,
            r.iterations,
            t.elapsed(),
            r.message
        );
    }
}
