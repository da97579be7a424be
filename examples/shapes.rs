use flexlab::analysis::shapes;
use flexlab::*;
fn main() {
    let f = Flexure::new(1.0, 1.0).unwrap();
    for (fx, fy, m) in [
        (0.0, 2.0, 0.0),
        (0.0, 5.0, -3.0),
        (0.0, 10.0, 8.0),
        (-10.0, 0.0, 0.0),
        (0.0, 20.0, -10.0),
        (0.0, 3.0, 6.0),
    ] {
        let t = std::time::Instant::now();
        let s = shapes::all_equilibria(
            &f,
            &[TipLoad::at_tip(fx, fy, m)],
            2.0 * std::f64::consts::PI,
        );
        println!(
            "({fx},{fy},{m}): {} shapes in {:?}",
            s.equilibria.len(),
            t.elapsed()
        );
        for (e, a) in s.equilibria.iter().zip(&s.max_angles) {
            println!(
                "   k0={:.5} stable={} tip=({:.4},{:.4},{:.4}) E={:.4} maxθ={:.3}",
                e.base_moment, e.stable, e.tip.x, e.tip.y, e.tip.angle, e.energy, a
            );
        }
    }
}
