//! Projector identities for every W, spring gradients and signs, singular configurations,
//! faults and saturation.

use control::*;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use proptest::prelude::*;
use rbd::{Data, Directions, Reference};

mod common;

fn weightings() -> Vec<WeightingMatrix> {
    let b = DMatrix::from_fn(7, 7, |i, j| ((i * 3 + j * 5) % 7) as f64 * 0.1);
    vec![
        WeightingMatrix::Identity,
        WeightingMatrix::MassMatrix,
        WeightingMatrix::JointDamping,
        WeightingMatrix::JointStiffness,
        WeightingMatrix::Custom(&b * b.transpose() + DMatrix::identity(7, 7)),
    ]
}

fn q_strategy() -> impl Strategy<Value = DVector<f64>> {
    proptest::collection::vec(-0.6..0.6f64, 7)
        .prop_map(|d| rbd::builtin::iiwa7_home() + DVector::from_vec(d))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn projector_identities_hold_for_every_weighting(q in q_strategy()) {
        let model = rbd::builtin::iiwa7(0.06);
        let mut data = Data::new(&model);
        let tool = model.frame_id("tool").unwrap();
        rbd::compute_frame_jacobian(&model, &mut data, &q, tool, Reference::Base);
        rbd::crba_from_kinematics(&model, &mut data);
        rbd::factor_mass_matrix(&mut data).unwrap();
        let mass = data.mass_matrix.clone();
        let kq = DVector::from_vec(vec![10.0, 10.0, 10.0, 10.0, 5.0, 5.0, 1.0]);
        let bq = DVector::from_vec(vec![2.5, 3.6, 2.1, 2.1, 0.3, 0.2, 0.1]);
        for dirs in [Directions::ALL, Directions::TRANSLATION] {
            let m = dirs.len();
            let j = DMatrix::from_fn(m, 7, |r, c| data.jacobian[(dirs.rows().nth(r).unwrap(), c)]);
            for w in weightings() {
                let mut p = Projector::new(w.clone(), 7, 6).unwrap();
                let status = p.update(&j, m, &data.mass_cholesky, &kq, &bq);
                prop_assert!(!status.is_damped());
                let n = p.matrix().clone();
                let winv = match &w {
                    WeightingMatrix::Identity => DMatrix::identity(7, 7),
                    WeightingMatrix::MassMatrix => mass.clone().try_inverse().unwrap(),
                    WeightingMatrix::JointDamping => DMatrix::from_diagonal(&bq.map(|b| 1.0 / b)),
                    WeightingMatrix::JointStiffness => DMatrix::from_diagonal(&kq.map(|k| 1.0 / k)),
                    WeightingMatrix::Custom(w) => w.clone().try_inverse().unwrap(),
                    WeightingMatrix::Superposition => unreachable!(),
                };
                let jsharp = &winv * j.transpose() * (&j * &winv * j.transpose()).try_inverse().unwrap();
                // A projected torque makes no task force: (J#)ᵀ N = 0.
                let leak = (jsharp.transpose() * &n).abs().max();
                prop_assert!(leak < 1e-9, "W={}: (J#)ᵀN = {leak:e}", w.symbol());
                let idem = (&n * &n - &n).abs().max();
                prop_assert!(idem < 1e-9, "W={}: N² − N = {idem:e}", w.symbol());
                if w == WeightingMatrix::MassMatrix {
                    let dc = (&j * mass.clone().try_inverse().unwrap() * &n).abs().max();
                    prop_assert!(dc < 1e-9, "J M⁻¹ N = {dc:e}");
                }
            }
            let mut p = Projector::new(WeightingMatrix::Superposition, 7, 6).unwrap();
            p.update(&j, m, &data.mass_cholesky, &kq, &bq);
            prop_assert_eq!(p.matrix(), &DMatrix::identity(7, 7));
        }
    }

    #[test]
    fn springs_are_minus_the_gradient_of_their_potential(q in q_strategy()) {
        let model = rbd::builtin::iiwa7(0.06);
        let mut data = Data::new(&model);
        let tool = model.frame_id("tool").unwrap();
        let target = Target::fixed(Vector3::new(-0.5, 0.1, 0.4), downward_orientation(&Matrix3::identity()));
        // Translations and an isotropic rotational stiffness: an exact potential.
        let task = TaskImpedance {
            frame: tool,
            directions: Directions::ALL,
            stiffness: nalgebra::Vector6::new(1800.0, 1500.0, 2000.0, 200.0, 200.0, 200.0),
            damping: nalgebra::Vector6::zeros(),
            track_target_velocity: false,
        };
        let joint = JointImpedance {
            stiffness: DVector::from_vec(vec![10.0, 10.0, 10.0, 10.0, 5.0, 5.0, 1.0]),
            damping: DVector::zeros(7),
            rest: rbd::builtin::iiwa7_home(),
            avoidance: None,
        };
        let zero = DVector::zeros(7);
        let mut tau = DVector::zeros(7);
        let pose = rbd::compute_frame_jacobian(&model, &mut data, &q, tool, Reference::Base);
        task.torque(&data.jacobian.clone(), &pose, &zero, &target, &mut tau);
        let mut tq = DVector::zeros(7);
        joint.torque(&q, &zero, &mut tq);
        let h = 1e-6;
        let mut potential = |q: &DVector<f64>| {
            rbd::forward_kinematics(&model, &mut data, q);
            let p = rbd::frame_pose(&model, &data, tool);
            (task.potential(&p, &target), joint.potential(q))
        };
        for k in 0..7 {
            let mut qp = q.clone();
            qp[k] += h;
            let mut qm = q.clone();
            qm[k] -= h;
            let (vp, jp) = potential(&qp);
            let (vm, jm) = potential(&qm);
            let gt = -(vp - vm) / (2.0 * h);
            let gj = -(jp - jm) / (2.0 * h);
            prop_assert!((tau[k] - gt).abs() < 1e-5 * (1.0 + gt.abs()), "task τ[{k}] = {} vs −∂V/∂q = {gt}", tau[k]);
            prop_assert!((tq[k] - gj).abs() < 1e-6 * (1.0 + gj.abs()), "joint τ[{k}]");
        }
    }
}

#[test]
fn rotational_spring_at_small_angles_is_k_times_the_angle_and_pulls_back() {
    let task = TaskImpedance {
        frame: 0,
        directions: Directions::ALL,
        stiffness: nalgebra::Vector6::new(1800.0, 1800.0, 2000.0, 260.0, 260.0, 100.0),
        damping: nalgebra::Vector6::zeros(),
        track_target_velocity: false,
    };
    let r0 = downward_orientation(&Matrix3::identity());
    let target = Target::fixed(Vector3::new(0.1, 0.2, 0.3), r0);
    let dphi = Vector3::new(1e-4, -2e-4, 3e-4);
    // Frame rotated by −δφ from the target (Rₑ = exp(−δφ) R₀) and displaced by −δx.
    let re = rbd::spatial::axis_angle_to_matrix(&(-dphi.normalize()), dphi.norm()) * r0;
    let dx = Vector3::new(0.01, -0.02, 0.005);
    let pose = rbd::Pose {
        rotation: re,
        translation: target.position - dx,
    };
    let f = task.wrench(&pose, &nalgebra::Vector6::zeros(), &target);
    for k in 0..3 {
        assert!(
            (f[k] - task.stiffness[k] * dx[k]).abs() < 1e-12,
            "force pulls toward the target"
        );
        assert!(
            (f[k + 3] - task.stiffness[k + 3] * dphi[k]).abs() < 1e-9 * task.stiffness[k + 3],
            "m = Kθ δφ"
        );
    }
}

#[test]
fn singular_configuration_gives_finite_torques_and_reports_the_fallback() {
    let model = rbd::builtin::iiwa7(0.06);
    for (preset, dims) in [("6D task", 6), ("3D task", 3)] {
        for w in ["I", "M", "B", "K"] {
            let mut cfg = common::config(&model, dims);
            cfg.projector.weighting = WeightingSpec::Name(w.parse().unwrap());
            let mut c = cfg.build(&model).unwrap();
            // Stretched straight up: A1, A3, A5, A7 collinear, the arm at its workspace boundary.
            let q = DVector::zeros(7);
            c.step(&q, &DVector::zeros(7), 0.0).unwrap();
            let cmd = c.command();
            assert!(cmd.tau.iter().all(|x| x.is_finite()));
            let lim = model.effort_limits();
            assert!(cmd.tau.iter().zip(lim.iter()).all(|(t, l)| t.abs() <= *l));
            assert!(
                cmd.projector.is_damped(),
                "{preset} W={w}: fallback not reported: {:?}",
                cmd.projector
            );
            assert!(cmd.tau_joint_projected.norm() < 10.0 * cmd.tau_joint.norm() + 1e-9);
            // Near (not at) the singularity the torque varies smoothly with q.
            let q1 = DVector::from_element(7, 1e-3);
            let q2 = DVector::from_element(7, 1.001e-3);
            c.step(&q1, &DVector::zeros(7), 0.0).unwrap();
            let t1 = c.command().tau_joint_projected.clone();
            c.step(&q2, &DVector::zeros(7), 0.0).unwrap();
            let t2 = c.command().tau_joint_projected.clone();
            assert!(
                (t1 - t2).norm() < 0.1,
                "{preset} W={w}: jump near the singularity"
            );
        }
    }
}

#[test]
fn non_finite_input_gives_the_safe_torque() {
    let model = rbd::builtin::iiwa7(0.06);
    let mut c = common::config(&model, 6).build(&model).unwrap();
    let q = rbd::builtin::iiwa7_home();
    c.step(&q, &DVector::zeros(7), 1.0).unwrap();
    let g = c.command().tau_gravity.clone();
    let mut bad = q.clone();
    bad[3] = f64::NAN;
    let e = c.step(&bad, &DVector::zeros(7), 1.1).unwrap_err();
    assert!(e.to_string().contains("q[3] = NaN"), "{e}");
    assert_eq!(
        c.command().tau,
        g,
        "safe torque = gravity compensation at the last valid q"
    );
    let e = c
        .step(&q, &DVector::from_element(7, f64::INFINITY), 1.2)
        .unwrap_err();
    assert!(e.to_string().contains("qd[0]"));
    assert!(c.command().tau.iter().all(|x| x.is_finite()));
}

#[test]
fn torques_saturate_at_the_limits_and_the_rate_limit_holds() {
    let model = rbd::builtin::iiwa7(0.06);
    let mut cfg = common::config(&model, 6);
    cfg.limits.torque_rate = Some(100.0);
    let mut c = cfg.build(&model).unwrap();
    let q = rbd::builtin::iiwa7_home();
    c.step(&q, &DVector::zeros(7), 0.0).unwrap();
    let first = c.command().tau.clone();
    // A huge velocity asks for huge damping torques.
    let qd = DVector::from_element(7, 50.0);
    c.step(&q, &qd, 0.005).unwrap();
    let cmd = c.command();
    assert!(cmd.saturated);
    for j in 0..7 {
        assert!((cmd.tau[j] - first[j]).abs() <= 100.0 * 0.005 + 1e-12);
        assert!(cmd.tau[j].abs() <= model.joints[j].limits.effort);
    }
    let mut c = common::config(&model, 6).build(&model).unwrap();
    c.step(&q, &qd, 0.0).unwrap();
    for j in 0..7 {
        assert!(c.command().tau[j].abs() <= model.joints[j].limits.effort);
    }
    assert!(c.command().saturated);
}

#[test]
fn config_errors_name_the_field_and_the_value() {
    let model = rbd::builtin::iiwa7(0.06);
    let base = common::config(&model, 6);
    let mut cases: Vec<(ControllerConfig, &str)> = Vec::new();
    let mut c = base.clone();
    c.task.stiffness[2] = -5.0;
    cases.push((c, "task.stiffness[2] = -5: must be positive"));
    let mut c = base.clone();
    c.joint.stiffness.pop();
    cases.push((c, "joint.stiffness"));
    let mut c = base.clone();
    c.task.frame = Some("hand".into());
    cases.push((c, "task.frame = \"hand\": unknown frame"));
    let mut c = base.clone();
    c.projector.weighting = WeightingSpec::Matrix(vec![vec![0.0; 7]; 7]);
    cases.push((c, "not positive definite"));
    let mut c = base.clone();
    let mut w = vec![vec![0.0; 7]; 7];
    (0..7).for_each(|i| w[i][i] = 1.0);
    w[0][1] = 0.5;
    c.projector.weighting = WeightingSpec::Matrix(w);
    cases.push((c, "not symmetric"));
    let mut c = base.clone();
    c.task.directions[5] = "yaw".into();
    cases.push((c, "task.directions[5] = \"yaw\""));
    for (cfg, want) in cases {
        let e = cfg.build(&model).unwrap_err().to_string();
        assert!(e.contains(want), "{e}\nwanted: {want}");
    }
    let e = ControllerConfig::from_toml("[task]\nstiffness = [1, 2\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("line"), "{e}");
    let text = toml::to_string(&base).unwrap();
    assert!(text.contains("weighting = \"I\""), "{text}");
    let e = ControllerConfig::from_toml(&text.replace("weighting = \"I\"", "weighting = \"Q\""));
    let e = e.unwrap_err().to_string();
    assert!(e.contains("\"Q\" is not 0, I, M, B or K"), "{e}");
}
