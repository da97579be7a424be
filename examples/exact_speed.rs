//! Where the time of one exact single-flexure solve goes: warm (a drag, and the bench's
//! warm start from 0.99 × the load) and cold, per case: µs per call of `flexlab::solve`, of
//! the model's `equilibrium` alone, shots (iterations) per solve, and the cost of one
//! closed-form shot (with derivatives), one value-only tip evaluation and one shape.
//! `cargo run --release --example exact_speed [-- seconds-per-figure]`; `-- loop` runs a
//! 5 s drag for `perf record -g`.
use std::hint::black_box;
use std::time::Instant;

use flexlab::models::elastica::closed::{shape_closed, shoot_closed, tip_closed, tip_dk};
use flexlab::{solve, ExactElastica, Flexure, FlexureModel, Scenario, TipLoad};

/// Median µs per call of `f` over `budget` seconds (batches of 20 calls).
fn time(budget: f64, mut f: impl FnMut(usize)) -> f64 {
    for i in 0..20 {
        f(i);
    }
    let mut per = Vec::new();
    let start = Instant::now();
    let mut i = 0;
    while start.elapsed().as_secs_f64() < budget || per.len() < 5 {
        let t = Instant::now();
        for _ in 0..20 {
            f(i);
            i += 1;
        }
        per.push(t.elapsed().as_secs_f64() * 1e6 / 20.0);
    }
    per.sort_by(f64::total_cmp);
    per[per.len() / 2]
}

fn scenario(fx: f64, fy: f64, m: f64) -> Scenario {
    serde_json::from_str(&format!(
        r#"{{ "model": "exact", "segments": [ {{ "flexure": {{ "length": 1.0, "ei": 1.0 }} }} ],
             "loads": [ {{ "segment": 0, "at": [0, 0], "force": [{fx}, {fy}], "moment": {m} }} ],
             "probes": [ {{ "segment": 0, "at": [0, 0] }} ] }}"#
    ))
    .unwrap()
}

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_default();
    if arg == "loop" {
        // A drag of the tip force (0, 0.9…1.0) for 5 s, for `perf record`.
        let mut moving = scenario(0.0, 0.9, 0.0);
        let mut prev = solve(&moving, None).unwrap().state.q;
        let t = Instant::now();
        let mut i = 0;
        while t.elapsed().as_secs_f64() < 5.0 {
            moving.loads[0].force[1] = 0.9 + 0.1 * (i % 60) as f64 / 60.0;
            prev = solve(&moving, Some(&prev)).unwrap().state.q;
            i += 1;
        }
        println!("{:.2} µs per warm solve", 5e6 / i as f64);
        return;
    }
    let budget: f64 = arg.parse().unwrap_or(0.3);
    let rest = time(budget, |_| {
        black_box(flexlab::models::elastica::shoot_ode(black_box(0.0), 0.0, 0.0, false).ok());
    });
    println!("the straight beam at rest, integrated (the cold path's start): {rest:.2} µs");
    let fl = Flexure::new(1.0, 1.0).unwrap();
    println!(
        "{:<20} {:>8} {:>8} {:>6} {:>8} {:>8} {:>6} {:>8} {:>8} {:>6} {:>7} {:>7} {:>7} {:>7}",
        "case",
        "drag µs",
        "model",
        "shots",
        "w.99 µs",
        "model",
        "shots",
        "cold µs",
        "model",
        "shots",
        "shot µs",
        "tip µs",
        "tip_dk",
        "shape"
    );
    let cases = [
        ("drag fy 0.9..1", 0.0, 1.0, 0.0),
        ("drag fy 4.5..5", 0.0, 5.0, 0.0),
        ("vertical a=0.5", 0.0, 0.5, 0.0),
        ("vertical a=1", 0.0, 1.0, 0.0),
        ("vertical a=2", 0.0, 2.0, 0.0),
        ("vertical a=5", 0.0, 5.0, 0.0),
        ("vertical a=10", 0.0, 10.0, 0.0),
        ("vertical a=20", 0.0, 20.0, 0.0),
        ("axial post-buckled", -3.4375929, 0.0, 0.0),
        ("combined", -1.0, 2.0, 0.5),
    ];
    for (name, fx, fy, m) in cases {
        let model = |k: f64, warm: Option<&[f64]>| {
            ExactElastica.equilibrium(&fl, &[TipLoad::at_tip(k * fx, k * fy, k * m)], warm)
        };
        // The drag: 0.9…1.0 × the load in 60 frames, each warm from the last.
        let frame = |i: usize| 0.9 + 0.1 * (i % 60) as f64 / 60.0;
        let mut moving = scenario(0.9 * fx, 0.9 * fy, 0.9 * m);
        let mut prev = solve(&moving, None).unwrap().state.q;
        let drag = time(budget, |i| {
            let k = frame(i);
            moving.loads[0].force = [k * fx, k * fy];
            moving.loads[0].moment = k * m;
            prev = solve(&moving, Some(&prev)).unwrap().state.q;
        });
        let mut prev_m = model(0.9, None).state;
        let mut shots = 0;
        let mut n = 0;
        let drag_model = time(budget, |i| {
            let eq = model(frame(i), Some(&prev_m));
            shots += eq.iterations;
            n += 1;
            prev_m = eq.state;
        });
        let drag_shots = shots as f64 / n as f64;
        // Warm from 0.99 × the load (the bench's elastica rows).
        let s = scenario(fx, fy, m);
        let w99 = solve(&scenario(0.99 * fx, 0.99 * fy, 0.99 * m), None)
            .unwrap()
            .state
            .q;
        let warm = time(budget, |_| {
            black_box(solve(&s, Some(&w99)).unwrap());
        });
        let warm_model = time(budget, |_| {
            black_box(model(1.0, Some(&w99)));
        });
        let warm_shots = model(1.0, Some(&w99)).iterations;
        let cold = time(budget, |_| {
            black_box(solve(&s, None).unwrap());
        });
        let cold_model = time(budget, |_| {
            black_box(model(1.0, None));
        });
        let eq = model(1.0, None);
        let k0 = eq.state[0];
        let shot = time(budget, |_| {
            black_box(shoot_closed(black_box(k0), fx, fy, false));
        });
        let tip = time(budget, |_| {
            black_box(tip_closed(black_box(k0), fx, fy));
        });
        let dk = time(budget, |_| {
            black_box(tip_dk(black_box(k0), fx, fy));
        });
        let shape = time(budget, |_| {
            black_box(shape_closed(black_box(k0), fx, fy));
        });
        println!(
            "{name:<20} {drag:>8.2} {drag_model:>8.2} {drag_shots:>6.2} {warm:>8.2} {warm_model:>8.2} {warm_shots:>6} {cold:>8.1} {cold_model:>8.1} {:>6} {shot:>7.3} {tip:>7.3} {dk:>7.3} {shape:>7.3}",
            eq.iterations
        );
    }
}
