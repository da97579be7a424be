//! Paper 002 Section 3a (Fig. 7): the flexure driven through the actuator linkage, posed by
//! force (collocation BVP with unknowns l₀ and φ, as the paper does) and by extension (the
//! constrained exact solver); the two agree.

use flexlab::rig::linkage::{Linkage, LinkageParams};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn force_and_extension_posings_agree_along_fig7() {
    let lk = Linkage::new(LinkageParams::default()).unwrap();
    let nom = lk.nominal_extension();
    assert!((nom - 0.1116).abs() < 1e-12);
    let curve = lk.curve(0.0566, 0.1666, 11);
    assert_eq!(curve.len(), 12);
    // θ_f rises monotonically with l₀, through zero at 111.6 mm, like Fig. 7a.
    for w in curve.windows(2) {
        assert!(w[1].tip_angle > w[0].tip_angle && w[1].extension > w[0].extension);
    }
    let mut worst: f64 = 0.0;
    for s in &curve {
        let b = lk.by_force(s.force, s).expect("BVP converges");
        worst = worst
            .max((b.extension - s.extension).abs())
            .max((b.tip_angle - s.tip_angle).abs() * 0.03);
        assert!(
            (b.extension - s.extension).abs() < 1e-7,
            "l0 {} vs {}",
            b.extension,
            s.extension
        );
        assert!(
            (b.tip_angle - s.tip_angle).abs() < 1e-6,
            "θ {} vs {}",
            b.tip_angle,
            s.tip_angle
        );
        assert!((b.link_angle - s.link_angle).abs() < 1e-6);
    }
    let first = curve.first().unwrap();
    let last = curve.last().unwrap();
    println!(
        "Fig. 7 model curve: l0 {:.1} mm -> θf {:.2} deg, FA {:.1} N; l0 {:.1} mm -> θf {:.2} deg, FA {:.1} N; posings agree to {worst:.1e} m",
        first.extension * 1e3, first.tip_angle.to_degrees(), first.force,
        last.extension * 1e3, last.tip_angle.to_degrees(), last.force
    );
}
