//! A three-level priority stack: lower levels make no force in the directions of higher ones.

use control::*;
use nalgebra::{DMatrix, DVector, Vector6};
use rbd::{Data, Directions, Reference};

fn levels(model: &rbd::Model) -> Vec<Level> {
    let tool = model.frame_id("tool").unwrap();
    let link4 = model.frame_id("link_4").unwrap();
    let mut data = Data::new(model);
    let q0 = rbd::builtin::iiwa7_home();
    rbd::forward_kinematics(model, &mut data, &q0);
    let p = rbd::frame_pose(model, &data, tool);
    let e = rbd::frame_pose(model, &data, link4);
    let task = |frame, directions, k: f64| TaskImpedance {
        frame,
        directions,
        stiffness: Vector6::from_element(k),
        damping: Vector6::from_element(0.1 * k),
        track_target_velocity: false,
    };
    vec![
        Level::Task(
            task(tool, Directions::TRANSLATION, 1500.0),
            TargetSource::Fixed(Target::fixed(p.translation, p.rotation)),
        ),
        // the elbow (link 4) holds its height
        Level::Task(
            task(link4, Directions::from_rows(&[2]).unwrap(), 800.0),
            TargetSource::Fixed(Target::fixed(
                e.translation + nalgebra::Vector3::new(0.0, 0.0, 0.05),
                e.rotation,
            )),
        ),
        Level::Joint(JointImpedance {
            stiffness: DVector::from_element(7, 10.0),
            damping: DVector::from_element(7, 1.0),
            rest: q0,
            avoidance: None,
        }),
    ]
}

fn dyn_inverse_transpose(j: &DMatrix<f64>, winv: &DMatrix<f64>) -> DMatrix<f64> {
    // (J#)ᵀ = (J W⁻¹ Jᵀ)⁻¹ J W⁻¹
    (j * winv * j.transpose()).try_inverse().unwrap() * j * winv
}

#[test]
fn lower_levels_do_not_disturb_higher_ones() {
    let model = rbd::builtin::iiwa7(0.06);
    let mut data = Data::new(&model);
    let q = rbd::builtin::iiwa7_home() + DVector::from_fn(7, |i, _| 0.1 * (i as f64 - 3.0));
    let qd = DVector::from_fn(7, |i, _| 0.05 * i as f64);
    for method in [StackMethod::Successive, StackMethod::Augmented] {
        for w in [WeightingMatrix::Identity, WeightingMatrix::MassMatrix] {
            let mut stack = Stack::new(levels(&model), method, w.clone(), 7).unwrap();
            let mut tau = DVector::zeros(7);
            stack.torque(&model, &mut data, &q, &qd, 0.0, &mut tau);
            assert!(stack.status().iter().all(|s| !s.is_damped()));
            rbd::crba(&model, &mut data, &q);
            let winv = match w {
                WeightingMatrix::MassMatrix => data.mass_matrix.clone().try_inverse().unwrap(),
                _ => DMatrix::identity(7, 7),
            };
            let tool = model.frame_id("tool").unwrap();
            rbd::compute_frame_jacobian(&model, &mut data, &q, tool, Reference::Base);
            let j1 = data.jacobian.rows(0, 3).clone_owned();
            let rest = &tau - stack.level_torque(0);
            let leak = (dyn_inverse_transpose(&j1, &winv) * &rest).abs().max();
            assert!(
                leak < 1e-9,
                "{method:?} W={}: levels 2–3 push on level 1 with {leak:e} N",
                w.symbol()
            );
            assert!(rest.norm() > 1e-3, "the lower levels do act");
            if method == StackMethod::Augmented {
                // level 3 alone, projected, pushes on neither level 1 nor level 2
                let link4 = model.frame_id("link_4").unwrap();
                rbd::compute_frame_jacobian(&model, &mut data, &q, link4, Reference::Base);
                let j2 = data.jacobian.rows(2, 1).clone_owned();
                let mut aug = DMatrix::zeros(4, 7);
                aug.rows_mut(0, 3).copy_from(&j1);
                aug.rows_mut(3, 1).copy_from(&j2);
                let t3 = stack.level_torque(2).clone();
                let tau3 = stack.projector(1) * t3;
                let leak = (dyn_inverse_transpose(&aug, &winv) * tau3).abs().max();
                assert!(leak < 1e-9, "level 3 leaks {leak:e}");
            }
        }
    }
}

#[test]
fn superposition_of_any_number_of_levels_is_their_sum() {
    let model = rbd::builtin::iiwa7(0.06);
    let mut data = Data::new(&model);
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_element(7, 0.1);
    let mut stack = Stack::new(
        levels(&model),
        StackMethod::Successive,
        WeightingMatrix::Superposition,
        7,
    )
    .unwrap();
    let mut tau = DVector::zeros(7);
    stack.torque(&model, &mut data, &q, &qd, 0.0, &mut tau);
    let sum = stack.level_torque(0) + stack.level_torque(1) + stack.level_torque(2);
    assert!(
        (tau - sum).abs().max() < 1e-12,
        "eq. (7): τ = Σ Jᵢᵀ Z{{x}}ᵢ + Σ Z{{q}}ⱼ"
    );
}

#[test]
fn the_controllers_conflict_power_is_the_one_from_scratch() {
    // Controller::conflict_power reuses its step's kinematics (and M's factor for W = M); it
    // must equal conflict_power computed afresh at the step's state, with a stack or without.
    let model = rbd::builtin::iiwa7(0.06);
    let q = rbd::builtin::iiwa7_home() + DVector::from_fn(7, |i, _| 0.1 * (i as f64 - 3.0));
    let qd = DVector::from_fn(7, |i, _| 0.05 * i as f64 - 0.1);
    for w in ["0", "I", "M", "K"] {
        for stacked in [false, true] {
            let mut cfg = ControllerConfig::generic(&model);
            cfg.projector.weighting = WeightingSpec::Name(w.parse().unwrap());
            let mut ctl = cfg.build(&model).unwrap();
            if stacked {
                let weighting = ctl.projector.weighting.clone();
                let stack = Stack::new(levels(&model), StackMethod::Augmented, weighting, 7);
                ctl.stack = Some(stack.unwrap());
            }
            ctl.step(&q, &qd, 0.0).unwrap();
            let reused = ctl.conflict_power(&qd).unwrap();
            let mut data = Data::new(&model);
            rbd::forward_kinematics(&model, &mut data, &q);
            rbd::frame_jacobian(&model, &mut data, ctl.task.frame, Reference::Base);
            let jacobian = data.jacobian.clone();
            rbd::crba_from_kinematics(&model, &mut data);
            rbd::factor_mass_matrix(&mut data).unwrap();
            let tau2 = &ctl.command().tau_joint_projected;
            let fresh =
                conflict_power(&mut data, &jacobian, ctl.task.directions, &qd, tau2).unwrap();
            assert_eq!(reused, fresh, "W = {w}, stack {stacked}");
            if w != "M" && !stacked {
                assert!(
                    fresh.abs() > 1e-9,
                    "W = {w}: a conflict to compare, {fresh}"
                );
            }
        }
    }
}
