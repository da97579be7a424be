fn main() {
    let base = r#"{ "model": "MODEL", "options": { "modes": 3, "elements": 16 },
  "base": { "x": 0, "y": 0, "angle": 0 },
  "segments": [ { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 3 } },
                { "flexure": { "length": 1, "ei": 1 } }, { "rigid": { "length": 2.5 } } ],
  "loads":  [ { "segment": 3, "at": [-1.25, 0.3], "force": [0, -0.2], "moment": 0 } ],
  "tendon": { "tension": 0.5, "route": [ { "segment": -1, "at": [-0.2, 0.3] },
              { "segment": 1, "at": [-2.9, 0.3] }, { "segment": 1, "at": [-0.1, 0.3] },
              { "segment": 3, "at": [-2.4, 0.3] } ] },
  "probes": [ { "segment": 1, "at": [-1.5, 0.3] }, { "segment": 3, "at": [-1.25, 0.3] } ] }"#;
    for m in ["exact", "scm", "fem", "cc", "prb"] {
        let s: flexlab::Scenario = serde_json::from_str(&base.replace("MODEL", m)).unwrap();
        let t = std::time::Instant::now();
        let r = flexlab::solve(&s, None).unwrap();
        let el = t.elapsed();
        println!(
            "{m}: {} stable={} it={} msg={:?} tip=({:.6},{:.6},{:.6}) {:?}",
            r.status, r.stable, r.iterations, r.message, r.tip.x, r.tip.y, r.tip.angle, el
        );
        for p in &r.probes {
            println!(
                "   probe {:?} major {:.6e} minor {:.6e} angle {:.4}",
                p.position,
                p.ellipse.major,
                p.ellipse.minor,
                p.ellipse.angle.to_degrees()
            );
        }
        let t = std::time::Instant::now();
        let r2 = flexlab::solve(&s, Some(&r.state.q)).unwrap();
        println!(
            "   warm it={} {:?} {}",
            r2.iterations,
            t.elapsed(),
            r2.status
        );
    }
}
