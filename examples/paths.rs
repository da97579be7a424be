use flexlab::analysis::paths;
use flexlab::*;
fn main() {
    let f = Flexure::new(1.0, 1.0).unwrap();
    for (name, load, max) in [
        ("vertical", TipLoad::at_tip(0.0, 1.0, 0.0), 20.0),
        ("axial", TipLoad::at_tip(-1.0, 0.0, 0.0), 10.0),
        ("moment+force", TipLoad::at_tip(0.0, 1.0, -0.6), 20.0),
    ] {
        let t = std::time::Instant::now();
        let p = paths::exact_path(&f, &[load], max, 60);
        println!(
            "{name}: {:?} branches {} bifs {:?} folds {}",
            t.elapsed(),
            p.branches.len(),
            p.bifurcations.iter().map(|b| b.lambda).collect::<Vec<_>>(),
            p.folds.len()
        );
        for b in &p.branches {
            let last = b.points.last().unwrap();
            println!(
                "   {} {} pts, last λ={:.3} tip=({:.4},{:.4},{:.4}) stable={}",
                b.kind,
                b.points.len(),
                last.lambda,
                last.tip.x,
                last.tip.y,
                last.tip.angle,
                last.stable
            );
        }
    }
}
