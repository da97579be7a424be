//! Native timing of the collocation BVP solver on the elastica cases of
//! `tools/bench-js-scipy/elastica-cases.json`, against the shooting solver (`ExactElastica`), cold and
//! warm-started; the same cases, guesses and accuracy as SciPy's solve_bvp in
//! `tools/bench-js-scipy/scipy_bvp.py`. Prints a table (median of repeated runs); with BENCH_JSON=path also
//! writes JSON for `tools/bench-js-scipy/table.mjs`.
//!
//! Collocation is run at the largest `tol` in 1e-3 … 1e-10 whose tip error (against
//! shooting, itself ~3e-11 from the closed forms) is at most `target_error` (matched
//! accuracy), from a straight beam on 11 nodes (a bent one, θ = 2s − s², for the axial case
//! and wherever the straight guess leads to another equilibrium), and warm from the solution
//! at `warm_factor` × the load.
//!
//! Work–precision (SciML format, `tools/bench-js-scipy/work-precision.mjs` draws it): for the
//! cases marked `work_precision` in that file, collocation at every tol in 1e-3 … 1e-12
//! (time, tip, nodes; meshes capped at 10 000 nodes, as SciPy's side), and the shooting solver at its own fixed settings (Dormand–Prince
//! 5(4) at 1e-12, Newton to 1e-11 × the load scale: no tolerance parameter) by both of its
//! methods (single shooting as `solve` takes it, and multiple shooting), time and tip.
//!
//! `cargo bench --bench bvp` (needs `[[bench]] name = "bvp" harness = false`).

use std::time::Instant;

mod common;

use flexlab::math::bvp::{solve_bvp, solve_bvp_from, BvpOptions, BvpSolution};
use flexlab::models::elastica::bvp::{shape_guess, solve_rectangular, tip_pose, TipLoadElastica};
use flexlab::{ExactElastica, Flexure, FlexureModel, Pose, TipLoad};

/// Median wall time of `f` in microseconds, over at least `reps` runs and ~`budget` s.
fn median_us(reps: usize, budget: f64, mut f: impl FnMut()) -> f64 {
    f();
    let mut t = Vec::new();
    let start = Instant::now();
    while t.len() < reps || start.elapsed().as_secs_f64() < budget {
        let s = Instant::now();
        f();
        t.push(s.elapsed().as_secs_f64() * 1e6);
    }
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn err(a: &Pose, b: &Pose) -> f64 {
    (a.x - b.x)
        .abs()
        .max((a.y - b.y).abs())
        .max((a.angle - b.angle).abs())
}

fn pose_json(p: &Pose) -> String {
    format!(r#"{{"x":{},"y":{},"angle":{}}}"#, p.x, p.y, p.angle)
}

fn main() {
    let budget: f64 = std::env::var("BENCH_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(0.5)
        .min(0.5);
    let spec: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tools/bench-js-scipy/elastica-cases.json"
        ))
        .expect("tools/bench-js-scipy/elastica-cases.json"),
    )
    .expect("elastica-cases.json is JSON");
    let warm_factor = spec["warm_factor"].as_f64().unwrap_or(0.99);
    let target = spec["target_error"].as_f64().unwrap_or(1e-10);
    let unit = Flexure::new(1.0, 1.0).expect("unit flexure");
    println!(
        "{:<20} {:>9} {:>9} | {:>6} {:>5} {:>9} {:>8} {:>9} {:>8} | guess",
        "case", "shoot µs", "warm µs", "tol", "nodes", "bvp µs", "err", "warm µs", "err"
    );
    let mut json = Vec::new();
    for c in spec["cases"].as_array().expect("cases") {
        let name = c["name"].as_str().unwrap_or("?");
        let (fx, fy, m) = (
            c["fx"].as_f64().unwrap_or(0.0),
            c["fy"].as_f64().unwrap_or(0.0),
            c["m"].as_f64().unwrap_or(0.0),
        );
        let bent = c["bent_guess"].as_bool().unwrap_or(false);
        // Shooting (the model, without the scenario layer), cold and warm.
        let loads = [TipLoad::at_tip(fx, fy, m)];
        let eq = ExactElastica.equilibrium(&unit, &loads, None);
        let t_shoot = median_us(20, budget, || {
            std::hint::black_box(ExactElastica.equilibrium(&unit, &loads, None));
        });
        let before = [TipLoad::at_tip(
            warm_factor * fx,
            warm_factor * fy,
            warm_factor * m,
        )];
        let prev = ExactElastica.equilibrium(&unit, &before, None).state;
        let t_shoot_warm = median_us(20, budget, || {
            std::hint::black_box(ExactElastica.equilibrium(&unit, &loads, Some(&prev)));
        });
        // Collocation from the same guesses as SciPy.
        let guess = |bent: bool| {
            if bent {
                shape_guess(11, |s| 2.0 * s - s * s, |s| 2.0 - 2.0 * s)
            } else {
                shape_guess(11, |_| 0.0, |_| 0.0)
            }
        };
        let problem = TipLoadElastica { fx, fy, m };
        let opts = |tol: f64| BvpOptions {
            tol,
            bc_tol: 1e-12,
            max_nodes: 200_000,
            ..BvpOptions::default()
        };
        let mut use_bent = bent;
        let (s0, y0) = guess(false);
        if !bent {
            let first = solve_bvp(&problem, &s0, &y0, &[], &opts(1e-8));
            if !first.converged() || err(&tip_pose(&first), &eq.tip) > 1e-3 {
                use_bent = true;
            }
        }
        let (s0, y0) = guess(use_bent);
        let tols = [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10];
        let mut chosen = None;
        let mut best = (f64::INFINITY, 1e-8);
        for tol in tols {
            let sol = solve_bvp(&problem, &s0, &y0, &[], &opts(tol));
            let e = err(&tip_pose(&sol), &eq.tip);
            if sol.converged() && e < best.0 {
                best = (e, tol);
            }
            if sol.converged() && e <= target {
                chosen = Some(tol);
                break;
            }
        }
        let tol = chosen.unwrap_or(best.1);
        let o = opts(tol);
        let sol: BvpSolution = solve_bvp(&problem, &s0, &y0, &[], &o);
        let t_bvp = median_us(20, budget, || {
            std::hint::black_box(solve_bvp(&problem, &s0, &y0, &[], &o));
        });
        let prev_problem = TipLoadElastica {
            fx: warm_factor * fx,
            fy: warm_factor * fy,
            m: warm_factor * m,
        };
        let prev_sol = solve_bvp(&prev_problem, &s0, &y0, &[], &o);
        let warm = solve_bvp_from(&problem, &prev_sol, &o);
        let t_warm = median_us(20, budget, || {
            std::hint::black_box(solve_bvp_from(&problem, &prev_sol, &o));
        });
        let (e_cold, e_warm) = (
            err(&tip_pose(&sol), &eq.tip),
            err(&tip_pose(&warm), &eq.tip),
        );
        let guess_name = if use_bent { "bent" } else { "straight" };
        println!(
            "{:<20} {:>9.1} {:>9.1} | {:>6.0e} {:>5} {:>9.1} {:>8.1e} {:>9.1} {:>8.1e} | {}",
            name,
            t_shoot,
            t_shoot_warm,
            tol,
            sol.nodes(),
            t_bvp,
            e_cold,
            t_warm,
            e_warm,
            guess_name
        );
        json.push(format!(
            r#"{{"case":"{name}","shooting":{{"cold_us":{t_shoot},"warm_us":{t_shoot_warm},"tip":{},"status":"{:?}"}},"collocation":{{"tol":{tol},"guess":"{guess_name}","converged":{},"nodes":{},"cold_us":{t_bvp},"warm_us":{t_warm},"tip":{},"warm_tip":{},"warm_converged":{}}}}}"#,
            pose_json(&eq.tip),
            eq.status,
            sol.converged(),
            sol.nodes(),
            pose_json(&tip_pose(&sol)),
            pose_json(&tip_pose(&warm)),
            warm.converged()
        ));
    }
    let o = BvpOptions {
        tol: 1e-8,
        bc_tol: 1e-11,
        ..BvpOptions::default()
    };
    // Work–precision: collocation over tol 1e-3 … 1e-12, shooting at its settings.
    let mut wp = Vec::new();
    let wp_budget = budget.min(0.2);
    for c in spec["cases"].as_array().expect("cases") {
        if !c["work_precision"].as_bool().unwrap_or(false) {
            continue;
        }
        let name = c["name"].as_str().unwrap_or("?");
        let (fx, fy, m) = (
            c["fx"].as_f64().unwrap_or(0.0),
            c["fy"].as_f64().unwrap_or(0.0),
            c["m"].as_f64().unwrap_or(0.0),
        );
        let loads = [TipLoad::at_tip(fx, fy, m)];
        let single = ExactElastica.equilibrium(&unit, &loads, None);
        let t_single = median_us(20, wp_budget, || {
            std::hint::black_box(ExactElastica.equilibrium(&unit, &loads, None));
        });
        let multi = ExactElastica.multiple_shooting(&unit, &loads, None);
        let t_multi = median_us(20, wp_budget, || {
            std::hint::black_box(ExactElastica.multiple_shooting(&unit, &loads, None));
        });
        let bent = c["bent_guess"].as_bool().unwrap_or(false);
        let (s0, y0) = if bent {
            shape_guess(11, |s| 2.0 * s - s * s, |s| 2.0 - 2.0 * s)
        } else {
            shape_guess(11, |_| 0.0, |_| 0.0)
        };
        let problem = TipLoadElastica { fx, fy, m };
        let mut pts = Vec::new();
        for k in 3..=12 {
            let tol = 10f64.powi(-k);
            let o = BvpOptions {
                tol,
                bc_tol: 1e-13,
                // the mesh cap of the sweep (SciPy's side: WP_MAX_NODES, the same)
                max_nodes: 10_000,
                ..BvpOptions::default()
            };
            let t0 = Instant::now();
            let sol = solve_bvp(&problem, &s0, &y0, &[], &o);
            let once = t0.elapsed().as_secs_f64() * 1e6;
            // (a solve over 0.2 s is timed once: the sweep stays bounded)
            let t = if once > 2e5 {
                once
            } else {
                median_us(3, wp_budget, || {
                    std::hint::black_box(solve_bvp(&problem, &s0, &y0, &[], &o));
                })
            };
            println!(
                "work-precision {name:<20} collocation tol {tol:>6.0e}: {t:>9.1} µs, {} nodes, err vs shooting {:.1e}{}",
                sol.nodes(),
                err(&tip_pose(&sol), &single.tip),
                if sol.converged() { "" } else { " (not converged)" }
            );
            pts.push(format!(
                r#"{{"tol":{tol},"us":{t},"nodes":{},"converged":{},"tip":{}}}"#,
                sol.nodes(),
                sol.converged(),
                pose_json(&tip_pose(&sol))
            ));
        }
        println!(
            "work-precision {name:<20} shooting {t_single:.1} µs ({:?}), multiple shooting {t_multi:.1} µs ({:?}), tips differ {:.1e}",
            single.status,
            multi.status,
            err(&single.tip, &multi.tip)
        );
        wp.push(format!(
            r#"{{"case":"{name}","shooting":{{"us":{t_single},"tip":{},"status":"{:?}"}},"multiple_shooting":{{"us":{t_multi},"tip":{},"status":"{:?}"}},"collocation":[{}]}}"#,
            pose_json(&single.tip),
            single.status,
            pose_json(&multi.tip),
            multi.status,
            pts.join(",")
        ));
    }
    let sol = solve_rectangular(std::f64::consts::FRAC_PI_2, &o);
    let t = median_us(20, budget, || {
        std::hint::black_box(solve_rectangular(std::f64::consts::FRAC_PI_2, &o));
    });
    println!(
        "Bernoulli rectangular elastica (fx unknown): {t:.1} µs, {} nodes, fx = {:.10}",
        sol.nodes(),
        sol.p[0]
    );
    common::write_json(&format!(
        r#"{{"rows":[{}],"work_precision":[{}]}}"#,
        json.join(","),
        wp.join(",")
    ));
}
