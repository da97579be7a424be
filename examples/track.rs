use flexlab::rig::*;
fn main() {
    for traj in [Trajectory::circle([1.0, 0.0]), Trajectory::line()] {
        for scheme in [Scheme::Bdf2, Scheme::Trapezoidal] {
            for (ff, sim) in [
                (Feedforward::Flexure, Simulation::Static),
                (Feedforward::Hinge, Simulation::Static),
                (Feedforward::Flexure, Simulation::Dynamic),
                (Feedforward::FlexureDynamic, Simulation::Dynamic),
                (Feedforward::Hinge, Simulation::Dynamic),
            ] {
                if scheme == Scheme::Trapezoidal && sim == Simulation::Static {
                    continue;
                }
                let t = std::time::Instant::now();
                let opts = TrackOptions {
                    trajectory: traj,
                    dt: 0.01,
                    scheme,
                    feedforward: ff,
                    simulation: sim,
                };
                let tr = Tracker::new(RigParams::default(), opts).unwrap();
                let r = tr.run();
                println!("{:?} {:?} {:?} {:?}: {} samples in {:?}; max err x {:.3e} y {:.3e} m; rms {:.3e} {:.3e}; {:?}", match traj { Trajectory::Circle{..} => "circle", _ => "line" }, scheme, ff, sim, r.t.len(), t.elapsed(), r.max_error[0], r.max_error[1], r.rms_error[0], r.rms_error[1], r.message);
            }
        }
    }
}
