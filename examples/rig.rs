use flexlab::rig::*;
fn main() {
    let rig = Rig::new(RigParams::default()).unwrap();
    let nom = rig.nominal_rods();
    println!("nominal rods {:?}", nom);
    let t = std::time::Instant::now();
    let s = rig.statics(nom, None).unwrap();
    println!(
        "static at nominal ({:?}): end {:?} tips {:?} forces {:?} stable {}",
        t.elapsed(),
        s.end,
        s.flexure_tips,
        s.forces,
        s.stable
    );
    for d in [(-0.02, 0.0), (0.02, 0.0), (0.0, 0.02), (0.0, -0.02)] {
        let r = [nom[0] + d.0, nom[1] + d.1];
        let s2 = rig.statics(r, Some(&s.unknowns)).unwrap();
        println!(
            "  rods {:?}: end {:?} θ1={:.4} θ2={:.4} F={:?}",
            r, s2.end, s2.flexure_tips[0][2], s2.flexure_tips[1][2], s2.forces
        );
    }
    // Dynamics at rest
    let mut sim = Simulator::new(&rig, s.clone(), 0.0, 0.002, Scheme::Trapezoidal);
    let t = std::time::Instant::now();
    for _ in 0..100 {
        sim.step(nom).unwrap();
    }
    println!(
        "rest 100 steps {:?}: end {:?}",
        t.elapsed(),
        sim.sample().state.end
    );
    // Inverse
    let g = rig.inverse_guess(&s);
    let inv = rig.inverse([s.end[0] - 0.03, s.end[1] + 0.01], &g).unwrap();
    println!("inverse: rods {:?} end {:?}", inv.rods, inv.end);
    let h = HingeModel::new(&rig);
    println!(
        "hinge rods for end {:?}: {:?}",
        s.end,
        h.rods(s.end, [s.flexure_tips[0][2], s.flexure_tips[1][2]])
    );
}
#[allow(dead_code)]
fn dbg() {}

#[allow(dead_code)]
fn feedforward_demo() {}
