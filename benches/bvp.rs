//! Native timing of the collocation BVP solver on the elastica, against the shooting solver
//! (`ExactElastica`), cold and warm-started. Prints a table (median of repeated runs).
//!
//! `cargo bench --bench bvp` (needs `[[bench]] name = "bvp" harness = false`).

use std::time::Instant;

use flexlab::bvp::elastica::{solve_rectangular, solve_tip_load, tip_pose, TipLoadElastica};
use flexlab::bvp::{solve_bvp_from, BvpOptions, BvpSolution};
use flexlab::{ExactElastica, Flexure, FlexureModel, TipLoad};

/// Median wall time of `f` in microseconds, over at least `reps` runs and ~0.2 s.
fn median_us(reps: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut t = Vec::new();
    let start = Instant::now();
    while t.len() < reps || start.elapsed().as_secs_f64() < 0.2 {
        let s = Instant::now();
        f();
        t.push(s.elapsed().as_secs_f64() * 1e6);
    }
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn main() {
    let unit = Flexure::new(1.0, 1.0).expect("unit flexure");
    let cases: [(&str, f64, f64, f64); 8] = [
        ("vertical a=0.5", 0.0, 0.5, 0.0),
        ("vertical a=1", 0.0, 1.0, 0.0),
        ("vertical a=2", 0.0, 2.0, 0.0),
        ("vertical a=5", 0.0, 5.0, 0.0),
        ("vertical a=10", 0.0, 10.0, 0.0),
        ("combined", -1.0, 2.0, 0.5),
        ("pure moment 1", 0.0, 0.0, 1.0),
        ("pure moment pi", 0.0, 0.0, std::f64::consts::PI),
    ];
    println!(
        "{:<16} {:>10} | {:>5} {:>9} {:>8} | {:>5} {:>9} {:>8} | {:>9} {:>6}",
        "case",
        "shoot µs",
        "nodes",
        "bvp8 µs",
        "err",
        "nodes",
        "bvp6 µs",
        "err",
        "warm8 µs",
        "newton"
    );
    for (name, fx, fy, m) in cases {
        let loads = [TipLoad::at_tip(fx, fy, m)];
        let eq = ExactElastica.equilibrium(&unit, &loads, None);
        let t_shoot = median_us(20, || {
            std::hint::black_box(ExactElastica.equilibrium(&unit, &loads, None));
        });
        let err = |s: &BvpSolution| {
            let t = tip_pose(s);
            (t.x - eq.tip.x)
                .abs()
                .max((t.y - eq.tip.y).abs())
                .max((t.angle - eq.tip.angle).abs())
        };
        let mut row = Vec::new();
        let mut sol8 = None;
        for tol in [1e-8, 1e-6] {
            let o = BvpOptions {
                tol,
                bc_tol: 1e-11,
                ..BvpOptions::default()
            };
            let sol = solve_tip_load(fx, fy, m, &o);
            let t = median_us(20, || {
                std::hint::black_box(solve_tip_load(fx, fy, m, &o));
            });
            row.push((sol.nodes(), t, err(&sol)));
            if tol == 1e-8 {
                sol8 = Some((sol, o));
            }
        }
        // Warm start: the load changed by 1 %, from the previous solution.
        let (prev, o) = sol8.expect("tol 1e-8 solved");
        let next = TipLoadElastica {
            fx: 1.01 * fx,
            fy: 1.01 * fy,
            m: 1.01 * m,
        };
        let warm = solve_bvp_from(&next, &prev, &o);
        let t_warm = median_us(20, || {
            std::hint::black_box(solve_bvp_from(&next, &prev, &o));
        });
        println!(
            "{:<16} {:>10.1} | {:>5} {:>9.1} {:>8.1e} | {:>5} {:>9.1} {:>8.1e} | {:>9.1} {:>6}",
            name,
            t_shoot,
            row[0].0,
            row[0].1,
            row[0].2,
            row[1].0,
            row[1].1,
            row[1].2,
            t_warm,
            warm.iterations
        );
    }
    let o = BvpOptions {
        tol: 1e-8,
        bc_tol: 1e-11,
        ..BvpOptions::default()
    };
    let sol = solve_rectangular(std::f64::consts::FRAC_PI_2, &o);
    let t = median_us(20, || {
        std::hint::black_box(solve_rectangular(std::f64::consts::FRAC_PI_2, &o));
    });
    println!(
        "Bernoulli rectangular elastica (fx unknown): {t:.1} µs, {} nodes, fx = {:.10}",
        sol.nodes(),
        sol.p[0]
    );
}
