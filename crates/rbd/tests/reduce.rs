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

/// A two-link arm whose hand carries two light fingers on their own joints, no `<mimic>`.
fn fingered(finger_mass: f64) -> String {
    let inertial = |m: f64| {
        format!(
            r#"<inertial><mass value="{m}"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>"#
        )
    };
    let joint = |name: &str, parent: &str, child: &str, kind: &str| {
        format!(
            r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>"#
        )
    };
    format!(
        r#"<robot name="f"><link name="base"/><link name="upper">{}</link><link name="hand">{}</link>
        <link name="left">{}</link><link name="right">{}</link>{}{}{}{}</robot>"#,
        inertial(3.0),
        inertial(1.0),
        inertial(finger_mass),
        inertial(finger_mass),
        joint("shoulder", "base", "upper", "revolute"),
        joint("wrist", "upper", "hand", "revolute"),
        joint("left_finger", "hand", "left", "prismatic"),
        joint("right_finger", "hand", "right", "prismatic"),
    )
}

#[test]
fn light_fingers_without_mimic_are_an_end_effector_heavy_branches_are_not() {
    let names = |m: &rbd::Model| -> Vec<String> {
        rbd::end_effector_joints(m)
            .iter()
            .map(|&j| m.joints[j].name.clone())
            .collect()
    };
    // 0.02 kg each of 4.04 kg: under 5 %, a hand's fingers.
    let light = rbd::load_urdf_str(&fingered(0.02), "light.urdf").unwrap();
    assert_eq!(names(&light), ["left_finger", "right_finger"]);
    // 0.5 kg each of 5 kg: 10 %, more than an end effector's branch.
    let heavy = rbd::load_urdf_str(&fingered(0.5), "heavy.urdf").unwrap();
    assert!(names(&heavy).is_empty());
    // Two arms from one torso are not an end effector; nor is a single chain.
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    for urdf in [
        "examples/dual_panda/dual_panda.urdf",
        "examples/ur5/ur5.urdf",
    ] {
        let m = rbd::load_urdf_file(format!("{root}/{urdf}")).unwrap();
        assert!(names(&m).is_empty(), "{urdf}: {:?}", names(&m));
    }
}

#[test]
fn a_hands_rigid_fingers_are_passed_over_for_the_tip() {
    // A hand with a massless TCP and two rigid fingers (fixed joints, with mass) defined after
    // it, as a Kinova Jaco's URDF has them: the tip is the TCP, not the last fingertip.
    let inertial = |m: f64| {
        format!(
            r#"<inertial><mass value="{m}"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>"#
        )
    };
    let fixed = |name: &str, parent: &str, child: &str| {
        format!(
            r#"<joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/><origin xyz="0 0 0.05"/></joint>"#
        )
    };
    let urdf = |fingers: bool| {
        let mut links = format!(
            r#"<link name="base"/><link name="hand">{}</link><link name="tcp"/>"#,
            inertial(1.0)
        );
        let mut joints = String::from(
            r#"<joint name="wrist" type="revolute"><parent link="base"/><child link="hand"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>"#,
        );
        // Named to come first: the fingers' frames are defined after the TCP's.
        joints += &fixed("a_to_tcp", "hand", "tcp");
        if fingers {
            for f in ["finger_1", "finger_2"] {
                links += &format!(
                    r#"<link name="{f}">{}</link><link name="{f}_tip"/>"#,
                    inertial(0.05)
                );
                joints += &fixed(&format!("to_{f}"), "hand", f);
                joints += &fixed(&format!("to_{f}_tip"), f, &format!("{f}_tip"));
            }
        }
        format!(r#"<robot name="h">{links}{joints}</robot>"#)
    };
    for (fingers, tip) in [(true, "tcp"), (false, "tcp")] {
        let m = rbd::load_urdf_str(&urdf(fingers), "hand.urdf").unwrap();
        if fingers {
            assert_eq!(
                m.frames.last().unwrap().name,
                "finger_2_tip",
                "defined last"
            );
        }
        assert_eq!(m.frames[m.tip_frame()].name, tip, "fingers: {fingers}");
        let f = m.frame_id("tcp").unwrap();
        assert_eq!(m.frames[f].parent, Some(m.frame_id("hand").unwrap()));
        assert_eq!(
            (m.frames[f].mass, m.frames[m.frame_id("hand").unwrap()].mass),
            (0.0, 1.0)
        );
    }
    // One massive branch beside a massless one is a tool, not fingers: its tip stays the tip.
    let tool = urdf(true).replace(
        r#"<joint name="to_finger_2" type="fixed"><parent link="hand"/>"#,
        r#"<joint name="to_finger_2" type="fixed"><parent link="finger_1_tip"/>"#,
    );
    let m = rbd::load_urdf_str(&tool, "tool.urdf").unwrap();
    assert_eq!(m.frames[m.tip_frame()].name, "finger_2_tip");
    // An added frame hangs from the frame it was added to.
    let iiwa = rbd::builtin::iiwa7(0.06);
    let tool = &iiwa.frames[iiwa.frame_id("tool").unwrap()];
    assert_eq!(tool.parent, Some(iiwa.frame_id("flange").unwrap()));
}
