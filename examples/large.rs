use flexlab::*;
fn main() {
    let f = Flexure::new(1.0, 1.0).unwrap();
    for (fx, fy) in [
        (0.0, 8.0),
        (0.0, 12.0),
        (0.0, 50.0),
        (0.0, 100.0),
        (0.0, 1e3),
        (0.0, 1e4),
        (0.0, 1e6),
        (-30.0, 0.0),
        (-1000.0, 0.0),
        (-1000.0, 1.0),
        (300.0, 300.0),
    ] {
        let t = std::time::Instant::now();
        let eq = ExactElastica.equilibrium(&f, &[TipLoad::at_tip(fx, fy, 0.0)], None);
        let el = t.elapsed();
        let t2 = std::time::Instant::now();
        let w =
            ExactElastica.equilibrium(&f, &[TipLoad::at_tip(fx, fy * 1.01, 0.0)], Some(&eq.state));
        let scm =
            SmoothCurvature::new(8)
                .unwrap()
                .equilibrium(&f, &[TipLoad::at_tip(fx, fy, 0.0)], None);
        println!("({fx},{fy}): {:?} stable={} it={} tip=({:.6},{:.6},{:.4}) m={} {:?} msg={:?} | warm {:?} it={} | scm8 tip ({:.4},{:.4},{:.4})",
            eq.status, eq.stable, eq.iterations, eq.tip.x, eq.tip.y, eq.tip.angle, eq.state.len(), el, eq.message, t2.elapsed(), w.iterations, scm.tip.x, scm.tip.y, scm.tip.angle);
    }
}
