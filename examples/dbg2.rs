use flexlab::*;
fn main() {
    let f = Flexure::new(1.0, 1.0).unwrap();
    for (fx, fy, m) in [(0.0, 10.0, 8.0), (0.0, 20.0, -10.0)] {
        let e = ExactElastica.equilibrium(&f, &[TipLoad::at_tip(fx, fy, m)], None);
        println!(
            "{:?} {:?} stable={} k0={} {:?}",
            e.status, e.tip, e.stable, e.base_moment, e.message
        );
        let s = shapes::all_equilibria(&f, &[TipLoad::at_tip(fx, fy, m)], 100.0);
        for (e, a) in s.equilibria.iter().zip(&s.max_angles) {
            println!(
                "   k0={:.5} stable={} tip=({:.4},{:.4},{:.4}) E={:.4} maxθ={:.3}",
                e.base_moment, e.stable, e.tip.x, e.tip.y, e.tip.angle, e.energy, a
            );
        }
    }
}
