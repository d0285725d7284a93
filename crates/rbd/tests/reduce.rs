//! rbd::lock_joints against Pinocchio's buildReducedModel (fixtures/rbd/reduce.json from
//! scripts/make_reduce_fixture.py): the Panda with its fingers locked and the TALOS left arm
//! with its gripper locked, M(q), g(q) and frame placements at random configurations.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use serde_json::Value;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn vec(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn load(urdf: &str) -> rbd::Model {
    rbd::load_urdf_file(format!("{ROOT}/{urdf}")).unwrap()
}

#[test]
fn locked_models_match_pinocchios_reduced_models() {
    let text = std::fs::read_to_string(format!("{ROOT}/fixtures/rbd/reduce.json")).unwrap();
    let fixture: Value = serde_json::from_str(&text).unwrap();
    for case in fixture["cases"].as_array().unwrap() {
        let full = load(case["urdf"].as_str().unwrap());
        let lock: Vec<(usize, f64)> = case["locked"]
            .as_object()
            .unwrap()
            .iter()
            .map(|(name, q)| {
                let j = full.joints.iter().position(|j| &j.name == name).unwrap();
                (j, q.as_f64().unwrap())
            })
            .collect();
        let model = rbd::lock_joints(&full, &lock).unwrap();
        let names: Vec<&str> = model.joints.iter().map(|j| j.name.as_str()).collect();
        let expected: Vec<String> = case["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap().to_string())
            .collect();
        assert_eq!(names, expected);
        assert_eq!(model.locked.len(), lock.len());
        let mut data = rbd::Data::new(&model);
        let n = model.nv();
        let mut worst: f64 = 0.0;
        for s in case["samples"].as_array().unwrap() {
            let q = DVector::from_vec(vec(&s["q"]));
            let m = DMatrix::from_row_iterator(
                n,
                n,
                s["mass_matrix"].as_array().unwrap().iter().flat_map(vec),
            );
            worst = worst.max((rbd::crba(&model, &mut data, &q) - &m).amax());
            let g = DVector::from_vec(vec(&s["gravity"]));
            worst = worst.max((rbd::gravity(&model, &mut data, &q) - &g).amax());
            rbd::forward_kinematics(&model, &mut data, &q);
            for (name, pose) in s["frames"].as_object().unwrap() {
                let f = model.frame_id(name).unwrap();
                let ours = rbd::frame_pose(&model, &data, f);
                let t = Vector3::from_vec(vec(&pose["translation"]));
                let r = Matrix3::from_row_iterator(
                    pose["rotation"].as_array().unwrap().iter().flat_map(vec),
                );
                worst = worst.max((ours.translation - t).amax());
                worst = worst.max((ours.rotation - r).amax());
            }
        }
        eprintln!("{}: largest difference {worst:.1e}", case["urdf"]);
        assert!(worst < 1e-10, "{}: {worst:e}", case["urdf"]);
    }
}

#[test]
fn a_grippers_joints_are_found_locked_and_passed_over_for_the_tip() {
    let name = |m: &rbd::Model| m.frames[m.tip_frame()].name.clone();
    for (urdf, gripper, tip) in [
        (
            "fixtures/rbd/panda_fingers.urdf",
            vec!["panda_finger_joint1", "panda_finger_joint2"],
            "panda_hand_tcp",
        ),
        (
            "fixtures/rbd/talos_left_arm.urdf",
            vec!["gripper_left_joint"],
            "gripper_left_base_link",
        ),
    ] {
        let full = load(urdf);
        let found = rbd::end_effector_joints(&full);
        let names: Vec<&str> = found
            .iter()
            .map(|&j| full.joints[j].name.as_str())
            .collect();
        assert_eq!(names, gripper, "{urdf}");
        let lock: Vec<(usize, f64)> = found.iter().map(|&j| (j, full.home[j])).collect();
        let model = rbd::lock_joints(&full, &lock).unwrap();
        assert_eq!(model.nv(), full.nv() - gripper.len());
        assert_eq!(name(&model), tip, "{urdf}: the arm's tip, not a fingertip");
        // The total mass is kept.
        let mass = |m: &rbd::Model| m.inertias.iter().map(|i| i.mass).sum::<f64>();
        assert!((mass(&model) - mass(&full)).abs() < 1e-12);
    }
}

#[test]
fn locking_refuses_what_cannot_be() {
    let full = load("fixtures/rbd/panda_fingers.urdf");
    let all: Vec<(usize, f64)> = (0..full.nv()).map(|j| (j, full.home[j])).collect();
    let e = rbd::lock_joints(&full, &all).unwrap_err().to_string();
    assert!(e.contains("every joint"), "{e}");
    let e = rbd::lock_joints(&full, &[(7, 0.5)])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("panda_finger_joint1 locked at 0.5, outside its range"),
        "{e}"
    );
    let e = rbd::lock_joints(&full, &[(99, 0.0)])
        .unwrap_err()
        .to_string();
    assert!(e.contains("no joint 99"), "{e}");
}
