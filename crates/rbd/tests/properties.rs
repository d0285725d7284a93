//! Physical properties of the algorithms on random states (proptest).

use nalgebra::{DMatrix, DVector, Vector3};
use proptest::prelude::*;
use rbd::*;

fn models() -> Vec<Model> {
    let awkward = format!("{}/tests/models/awkward.urdf", env!("CARGO_MANIFEST_DIR"));
    // the third: the iiwa7 with the reflected rotor inertias as armature
    let mut geared = builtin::iiwa7(0.06);
    geared.armature = vec![0.0459, 0.1112, 0.0810, 0.0454, 0.0348, 0.0350, 0.0348];
    vec![
        builtin::iiwa7(0.06),
        load_urdf_file(awkward).unwrap(),
        geared,
    ]
}

/// A model index and (q, q̇, x) with x an acceleration or torque, all of the model's size.
fn state() -> impl Strategy<Value = (usize, DVector<f64>, DVector<f64>, DVector<f64>)> {
    (0usize..3).prop_flat_map(|m| {
        let n = models()[m].nv();
        let v = |lim: f64| proptest::collection::vec(-lim..lim, n).prop_map(DVector::from_vec);
        (Just(m), v(2.0), v(1.5), v(3.0))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn mass_matrix_is_symmetric_positive_definite((m, q, _v, _x) in state()) {
        let model = &models()[m];
        let mut data = Data::new(model);
        crba(model, &mut data, &q);
        let mm = data.mass_matrix.clone();
        // Exactly: the fill writes both triangles from one value, and the body inertias
        // R I Rᵀ are formed by their six distinct entries.
        prop_assert_eq!(&mm, &mm.transpose());
        for ic in &data.composite {
            prop_assert_eq!(ic.inertia_o, ic.inertia_o.transpose());
        }
        let eig = mm.symmetric_eigenvalues();
        prop_assert!(eig.min() > 0.0, "eigenvalues {eig}");
        minv(model, &mut data, &q).unwrap();
        let err = (&data.mass_inverse * &mm - DMatrix::identity(model.nv(), model.nv())).abs().max();
        prop_assert!(err < 1e-9, "M⁻¹ M − I = {err:e}");
    }

    #[test]
    fn aba_undoes_rnea((m, q, v, a) in state()) {
        let model = &models()[m];
        let mut data = Data::new(model);
        let tau = rnea(model, &mut data, &q, &v, &a).clone();
        let ddq = aba(model, &mut data, &q, &v, &tau).clone();
        let err = (&ddq - &a).abs().max();
        prop_assert!(err < 1e-9 * (1.0 + a.abs().max()), "ABA(RNEA(a)) − a = {err:e}");
        // and RNEA = M q̈ + C q̇ + g
        crba(model, &mut data, &q);
        let mm = data.mass_matrix.clone();
        let nle = nonlinear_effects(model, &mut data, &q, &v).clone();
        prop_assert!((&mm * &a + nle - tau).abs().max() < 1e-9);
        // g(q) = RNEA(q, 0, 0)
        let z = DVector::zeros(model.nv());
        let g0 = rnea(model, &mut data, &q, &z, &z).clone();
        prop_assert!((gravity(model, &mut data, &q) - g0).abs().max() < 1e-10);
    }

    #[test]
    fn jacobian_is_the_derivative_of_forward_kinematics((m, q, _v, _x) in state()) {
        let model = &models()[m];
        let mut data = Data::new(model);
        let tool = model.frame_id("tool").unwrap();
        let pose = compute_frame_jacobian(model, &mut data, &q, tool, Reference::Base);
        let jac = data.jacobian.clone();
        let h = 1e-6;
        for j in 0..model.nv() {
            let mut qp = q.clone();
            qp[j] += h;
            let mut qm = q.clone();
            qm[j] -= h;
            forward_kinematics(model, &mut data, &qp);
            let pp = frame_pose(model, &data, tool);
            forward_kinematics(model, &mut data, &qm);
            let pm = frame_pose(model, &data, tool);
            let dv = (pp.translation - pm.translation) / (2.0 * h);
            let dw = rbd::spatial::rotation_vector(&(pp.rotation * pm.rotation.transpose())) / (2.0 * h);
            for k in 0..3 {
                prop_assert!((jac[(k, j)] - dv[k]).abs() < 1e-7, "J[{k},{j}]");
                prop_assert!((jac[(k + 3, j)] - dw[k]).abs() < 1e-7, "J[{},{j}]", k + 3);
            }
        }
        // the local Jacobian is the base one rotated into the frame
        compute_frame_jacobian(model, &mut data, &q, tool, Reference::Local);
        let rt = pose.rotation.transpose();
        for j in 0..model.nv() {
            let v = rt * Vector3::new(jac[(0, j)], jac[(1, j)], jac[(2, j)]);
            let w = rt * Vector3::new(jac[(3, j)], jac[(4, j)], jac[(5, j)]);
            for k in 0..3 {
                prop_assert!((data.jacobian[(k, j)] - v[k]).abs() < 1e-12);
                prop_assert!((data.jacobian[(k + 3, j)] - w[k]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn jdot_qdot_is_the_rate_of_the_jacobian((m, q, v, _x) in state()) {
        let model = &models()[m];
        let mut data = Data::new(model);
        let tool = model.frame_id("tool").unwrap();
        let h = 1e-6;
        compute_frame_jacobian(model, &mut data, &(&q + &v * h), tool, Reference::Base);
        let jp = data.jacobian.clone();
        compute_frame_jacobian(model, &mut data, &(&q - &v * h), tool, Reference::Base);
        let jm = data.jacobian.clone();
        let fd = (jp - jm) / (2.0 * h) * &v;
        let got = frame_jdot_qdot(model, &mut data, &q, &v, tool);
        for k in 0..6 {
            prop_assert!((got[k] - fd[k]).abs() < 1e-6, "J̇q̇[{k}] = {} vs {}", got[k], fd[k]);
        }
    }

    #[test]
    fn mdot_minus_two_c_is_skew_symmetric((m, q, v, _x) in state()) {
        let model = &models()[m];
        let mut data = Data::new(model);
        let h = 1e-6;
        let mp = crba(model, &mut data, &(&q + &v * h)).clone();
        let mm = crba(model, &mut data, &(&q - &v * h)).clone();
        let mdot = (mp - mm) / (2.0 * h);
        let c = coriolis_matrix(model, &mut data, &q, &v).clone();
        let s = &mdot - &c * 2.0;
        let asym = (&s + s.transpose()).abs().max();
        prop_assert!(asym < 1e-7, "Ṁ − 2C not skew: {asym:e}");
        let cqd = &c * &v;
        let want = coriolis_torque(model, &mut data, &q, &v).clone();
        prop_assert!((cqd - want).abs().max() < 1e-10);
    }

    #[test]
    fn energy_rate_is_the_power_of_the_joint_torques((m, q, v, tau) in state()) {
        let model = &models()[m];
        let mut data = Data::new(model);
        let ddq = aba(model, &mut data, &q, &v, &tau).clone();
        let h = 1e-6;
        let mut energy = |q: &DVector<f64>, v: &DVector<f64>| {
            kinetic_energy(model, &mut data, q, v) + potential_energy(model, &mut data, q)
        };
        let ep = energy(&(&q + &v * h), &(&v + &ddq * h));
        let em = energy(&(&q - &v * h), &(&v - &ddq * h));
        let rate = (ep - em) / (2.0 * h);
        let power = v.dot(&tau);
        prop_assert!((rate - power).abs() < 1e-6 * (1.0 + power.abs()), "dE/dt = {rate}, q̇ᵀτ = {power}");
    }
}
