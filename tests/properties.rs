//! Property tests: the analytic SCM Jacobian and Hessian against finite differences, and
//! compliance symmetric positive definite at stable equilibria (Maxwell–Betti).
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::needless_range_loop)]

use flexlab::{ExactElastica, Flexure, FlexureModel, SmoothCurvature, TipLoad};
use proptest::prelude::*;

fn coords() -> impl Strategy<Value = Vec<f64>> {
    (1usize..=8).prop_flat_map(|n| prop::collection::vec(-3.0f64..3.0, n))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn scm_jacobian_matches_finite_differences(q in coords()) {
        let m = SmoothCurvature::new(q.len()).unwrap();
        let k = m.kinematics(&q);
        let h = 1e-6;
        for j in 0..q.len() {
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[j] += h;
            qm[j] -= h;
            let (kp, km) = (m.kinematics(&qp), m.kinematics(&qm));
            for i in 0..3 {
                let fd = (kp.tip[i] - km.tip[i]) / (2.0 * h);
                prop_assert!((k.jac[(i, j)] - fd).abs() < 1e-8, "J[{i}{j}] {} vs {fd}", k.jac[(i, j)]);
            }
            for i in 0..q.len() {
                let fdx = (kp.jac[(0, i)] - km.jac[(0, i)]) / (2.0 * h);
                let fdy = (kp.jac[(1, i)] - km.jac[(1, i)]) / (2.0 * h);
                prop_assert!((k.hess_x[(i, j)] - fdx).abs() < 1e-7);
                prop_assert!((k.hess_y[(i, j)] - fdy).abs() < 1e-7);
            }
        }
    }

    #[test]
    fn scm_potential_gradient_matches_finite_differences(
        q in prop::collection::vec(-2.0f64..2.0, 3),
        f in prop::array::uniform2(-3.0f64..3.0),
        m in -2.0f64..2.0,
        off in prop::array::uniform2(-0.5f64..0.5),
    ) {
        let model = SmoothCurvature::new(3).unwrap();
        let loads = [TipLoad { offset: off, force: f, moment: m }];
        let e = model.potential(&q, &loads);
        let h = 1e-6;
        for j in 0..3 {
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[j] += h;
            qm[j] -= h;
            let (ep, em) = (model.potential(&qp, &loads), model.potential(&qm, &loads));
            let fd = (ep.value - em.value) / (2.0 * h);
            prop_assert!((e.grad[j] - fd).abs() < 1e-7, "grad {j}");
            for i in 0..3 {
                let fdh = (ep.grad[i] - em.grad[i]) / (2.0 * h);
                prop_assert!((e.hess[(i, j)] - fdh).abs() < 1e-6, "hess {i}{j}");
            }
        }
    }

    #[test]
    fn compliance_is_symmetric_positive_definite_when_stable(
        f in prop::array::uniform2(-4.0f64..4.0),
        m in -2.0f64..2.0,
        off in prop::array::uniform2(-0.3f64..0.3),
        which in 0usize..3,
    ) {
        let fl = Flexure::new(1.0, 1.0).unwrap();
        let model: Box<dyn FlexureModel> = match which {
            0 => Box::new(ExactElastica),
            1 => Box::new(SmoothCurvature::new(3).unwrap()),
            _ => Box::new(SmoothCurvature::new(5).unwrap()),
        };
        let eq = model.equilibrium(&fl, &[TipLoad { offset: off, force: f, moment: m }], None);
        prop_assume!(eq.stable);
        let c = eq.tip_compliance;
        prop_assert!((c - c.transpose()).amax() <= 1e-8 * c.amax(), "asymmetric {c}");
        let eig = ((c + c.transpose()) * 0.5).symmetric_eigen();
        prop_assert!(eig.eigenvalues.min() > 0.0, "not positive definite: {}", eig.eigenvalues);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    /// The many-element and pseudo-rigid-body Jacobians and Hessians against finite differences.
    #[test]
    fn discretisation_derivatives_match_finite_differences(
        q in (1usize..=12).prop_flat_map(|n| prop::collection::vec(-1.0f64..1.0, n)),
        prb in any::<bool>(),
    ) {
        use flexlab::models::generalised::Discretisation;
        let d: Box<dyn Discretisation> = if prb {
            Box::new(flexlab::PseudoRigidBody)
        } else {
            Box::new(flexlab::ManyElement::new(q.len()).unwrap())
        };
        let q = if prb { vec![q[0]] } else { q };
        let k = d.kinematics(&q);
        let h = 1e-6;
        for j in 0..q.len() {
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[j] += h;
            qm[j] -= h;
            let (kp, km) = (d.kinematics(&qp), d.kinematics(&qm));
            for i in 0..3 {
                prop_assert!((k.jac[(i, j)] - (kp.tip[i] - km.tip[i]) / (2.0 * h)).abs() < 1e-8);
            }
            for i in 0..q.len() {
                prop_assert!((k.hess_x[(i, j)] - (kp.jac[(0, i)] - km.jac[(0, i)]) / (2.0 * h)).abs() < 1e-7);
                prop_assert!((k.hess_y[(i, j)] - (kp.jac[(1, i)] - km.jac[(1, i)]) / (2.0 * h)).abs() < 1e-7);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// The chain potential's gradient and Hessian (kinematics, loads and the tendon) against
    /// finite differences.
    #[test]
    fn chain_potential_derivatives_match_finite_differences(
        q in prop::collection::vec(-0.8f64..0.8, 6),
        t in 0.0f64..2.0,
        f in prop::array::uniform2(-1.0f64..1.0),
    ) {
        let s: flexlab::Scenario = serde_json::from_str(&format!(r#"{{ "model": "scm",
          "segments": [ {{ "flexure": {{ "length": 1, "ei": 1 }} }}, {{ "rigid": {{ "length": 3 }} }},
                        {{ "flexure": {{ "length": 0.8, "ei": 2 }} }}, {{ "rigid": {{ "length": 2.5, "angle": 0.2 }} }} ],
          "loads":  [ {{ "segment": 3, "at": [-1.25, 0.3], "force": [{}, {}], "moment": 0.1 }} ],
          "tendon": {{ "tension": {t}, "route": [ {{ "segment": -1, "at": [-0.2, 0.3] }},
                      {{ "segment": 1, "at": [-2.9, 0.3] }}, {{ "segment": 1, "at": [-0.1, 0.3] }},
                      {{ "segment": 3, "at": [-2.4, 0.3] }} ] }} }}"#, f[0], f[1])).unwrap();
        let v = s.validate().unwrap();
        let scm = SmoothCurvature::new(3).unwrap();
        let ev = |q: &[f64]| v.chain().discretised_potential(&scm, 1.0, q).0;
        let e = ev(&q);
        let h = 1e-6;
        for j in 0..6 {
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[j] += h;
            qm[j] -= h;
            let (ep, em) = (ev(&qp), ev(&qm));
            prop_assert!((e.grad[j] - (ep.value - em.value) / (2.0 * h)).abs() < 1e-6);
            for i in 0..6 {
                prop_assert!((e.hess[(i, j)] - (ep.grad[i] - em.grad[i]) / (2.0 * h)).abs() < 1e-5, "H[{i}{j}]");
            }
        }
    }
}
