use flexlab::*;
fn main() {
    let f = Flexure::new(1.0, 1.0).unwrap();
    let p = -3.437592909;
    for (name, m) in [
        ("exact", &ExactElastica as &dyn FlexureModel),
        ("scm", &SmoothCurvature::new(3).unwrap()),
        ("cc", &SmoothCurvature::constant_curvature()),
    ] {
        let t = std::time::Instant::now();
        let eq = m.equilibrium(&f, &[TipLoad::at_tip(p, 0.0, 0.0)], None);
        println!(
            "{name} rect: {:?} {:?} stable={} it={} msg={:?} {:?}",
            eq.status,
            eq.tip,
            eq.stable,
            eq.iterations,
            eq.message,
            t.elapsed()
        );
        let eq = m.equilibrium(
            &f,
            &[TipLoad::at_tip(0.0, 0.0, std::f64::consts::FRAC_PI_2)],
            None,
        );
        let c = eq.point_compliance([0.0, 0.0]);
        let e = Ellipse::of(&c);
        println!("{name} moment: {:?} ellipse {:?}", eq.tip, e);
        let t = std::time::Instant::now();
        let eq = m.equilibrium(&f, &[TipLoad::at_tip(0.0, 2.0, 0.0)], None);
        println!(
            "{name} fy=2: {:?} stable={} it={} {:?}",
            eq.tip,
            eq.stable,
            eq.iterations,
            t.elapsed()
        );
        let t = std::time::Instant::now();
        let eq2 = m.equilibrium(&f, &[TipLoad::at_tip(0.0, 2.01, 0.0)], Some(&eq.state));
        println!(
            "{name} warm fy=2.01: {:?} it={} {:?}",
            eq2.tip,
            eq2.iterations,
            t.elapsed()
        );
    }
}
