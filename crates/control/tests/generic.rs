//! The generic controller: sized from any model, it builds and drives the task it can.

use control::ControllerConfig;
use nalgebra::DVector;

#[test]
fn generic_gains_follow_the_model() {
    // A bent planar arm moves in x, y and about z; the iiwa7 in all six directions.
    let mut planar = rbd::builtin::planar3r();
    planar.home = vec![0.3, 0.8, 0.6];
    let c = ControllerConfig::generic(&planar);
    assert_eq!(c.task.frame.as_deref(), Some("tip"));
    assert_eq!(c.task.directions, ["x", "y", "rz"]);
    let mut data = rbd::Data::new(&planar);
    let m = rbd::crba(&planar, &mut data, &DVector::from_vec(planar.home.clone())).clone();
    let minv = m.clone().try_inverse().unwrap();
    let w = 2.0 * std::f64::consts::PI * 0.5;
    let damping = c.joint.damping.as_ref().unwrap();
    for j in 0..3 {
        // k = ω² / (M⁻¹)_jj and b = 2 ζ ω / (M⁻¹)_jj: joint j alone, the others free, swings at
        // 0.5 Hz with ζ = 0.7.
        assert!((c.joint.stiffness[j] * minv[(j, j)] - w * w).abs() < 1e-9);
        assert!((damping[j] * minv[(j, j)] - 1.4 * w).abs() < 1e-9);
        // planar3r gives no effort limits: no floor applies.
    }
    // The task directions likewise at 5 Hz on their mobility (J M⁻¹ Jᵀ)_ii.
    rbd::forward_kinematics(&planar, &mut data, &DVector::from_vec(planar.home.clone()));
    let frame = planar.frame_id("tip").unwrap();
    rbd::frame_jacobian(&planar, &mut data, frame, rbd::Reference::Base);
    let jac = data.jacobian.clone();
    let wt = 2.0 * std::f64::consts::PI * 5.0;
    for (i, r) in [0usize, 1, 5].into_iter().enumerate() {
        let row = jac.row(r).transpose();
        let a = row.dot(&(&minv * &row));
        assert!(
            (c.task.stiffness[i] * a - wt * wt).abs() < 1e-6 * wt * wt,
            "{i}"
        );
    }
    let mut ctl = c.build(&planar).unwrap();
    let q = DVector::from_vec(vec![0.35, 0.7, 0.65]);
    ctl.step(&q, &DVector::zeros(3), 1.0).unwrap();
    assert!(ctl.command().tau.iter().all(|x| x.is_finite()));
    let iiwa = rbd::builtin::iiwa7_explicit(0.06);
    let c = ControllerConfig::generic(&iiwa);
    assert_eq!(c.task.frame.as_deref(), Some("tool"));
    assert_eq!(c.task.directions.len(), 6);
    // At the paper's q₀ the joint spring sized from M is of the order of Table II's K_q.
    assert!(
        c.joint.stiffness.iter().all(|k| *k > 0.001 && *k < 100.0),
        "{:?}",
        c.joint.stiffness
    );
    c.build(&iiwa).unwrap();
    // The iiwa7's light wrist gets the floor 0.01 τ̄_j (40 N·m → 0.4 N·m/rad) or more.
    assert!(
        c.joint.stiffness[6] >= 0.4 - 1e-12,
        "{:?}",
        c.joint.stiffness
    );
}

#[test]
fn a_config_that_leaves_the_gains_out_is_the_generic_controller() {
    let mut planar = rbd::builtin::planar3r();
    planar.home = vec![0.3, 0.8, 0.6];
    for model in [planar, rbd::builtin::iiwa7_explicit(0.06)] {
        let n = model.nv();
        let q = DVector::from_fn(n, |j, _| model.home[j] + 0.05 * (j as f64 + 1.0).sin());
        let qd = DVector::from_fn(n, |j, _| 0.1 * (j as f64).cos());
        let mut a = ControllerConfig::generic(&model).build(&model).unwrap();
        let empty = ControllerConfig::from_toml("[projector]\nweighting = \"I\"\n").unwrap();
        let mut b = empty.build(&model).unwrap();
        a.step(&q, &qd, 0.7).unwrap();
        b.step(&q, &qd, 0.7).unwrap();
        assert_eq!(a.command().tau, b.command().tau, "{}", model.name);
        // Only the joint gains left out: sized, the task's as given.
        let mut c = ControllerConfig::generic(&model);
        c.joint.stiffness.clear();
        c.joint.damping = None;
        let mut c = c.build(&model).unwrap();
        c.step(&q, &qd, 0.7).unwrap();
        assert_eq!(a.command().tau, c.command().tau, "{}", model.name);
    }
    // A stiffness without its damping is still an error that says what to do.
    let mut c = ControllerConfig::generic(&rbd::builtin::planar3r());
    c.joint.damping = None;
    let e = c.build(&rbd::builtin::planar3r()).unwrap_err().to_string();
    assert!(
        e.contains("joint.damping") && e.contains("size both"),
        "{e}"
    );
}

#[test]
fn an_intermediate_level_is_a_three_level_stack_and_leaves_task_1_alone() {
    // The iiwa7: Task 1 the tool's position, a level holding the elbow (link_4) where it
    // is at the rest pose, then the joint impedance; W = M makes each level dynamically
    // consistent with those above.
    let model = rbd::builtin::iiwa7_explicit(0.06);
    let text = "[task]\nframe = \"tool\"\ndirections = [\"x\", \"y\", \"z\"]\n\
                [[levels]]\nframe = \"link_4\"\ndirections = [\"x\", \"y\"]\n\
                [projector]\nweighting = \"M\"\n";
    let cfg = ControllerConfig::from_toml(text).unwrap();
    let mut three = cfg.build(&model).unwrap();
    assert!(three.stack.is_some());
    let mut two_cfg = cfg.clone();
    two_cfg.levels.clear();
    let mut two = two_cfg.build(&model).unwrap();
    let n = 7;
    let q = DVector::from_fn(n, |j, _| model.home[j] + 0.1 * (j as f64 + 1.0).cos());
    let qd = DVector::from_fn(n, |j, _| 0.2 * (j as f64).sin());
    three.step(&q, &qd, 0.3).unwrap();
    two.step(&q, &qd, 0.3).unwrap();
    let (a, b) = (three.command(), two.command());
    assert!(a.tau.iter().all(|x| x.is_finite()));
    // Task 1's own torque is the same; what differs lies below it: J M⁻¹ (τ₃ − τ₂) = 0.
    assert_eq!(a.tau_task, b.tau_task);
    let diff = &a.tau_joint_projected - &b.tau_joint_projected;
    assert!(diff.norm() > 1e-6, "the level changes the torque");
    let mut data = rbd::Data::new(&model);
    rbd::forward_kinematics(&model, &mut data, &q);
    let tool = model.frame_id("tool").unwrap();
    rbd::frame_jacobian(&model, &mut data, tool, rbd::Reference::Base);
    let jt = data.jacobian.rows(0, 3).into_owned();
    let m = rbd::crba(&model, &mut data, &q).clone();
    let accel = &jt * m.clone().try_inverse().unwrap() * &diff;
    assert!(accel.norm() < 1e-9 * diff.norm(), "{accel}");
    // An unknown frame in a level is named with its index.
    let bad = text.replace("\"link_4\"", "\"elbow\"");
    let e = ControllerConfig::from_toml(&bad)
        .unwrap()
        .build(&model)
        .unwrap_err();
    assert!(e.to_string().contains("levels[0].frame"), "{e}");
}

#[test]
fn a_kinematics_only_urdf_is_refused_naming_the_massless_joints() {
    let urdf = r#"<robot name="bare">
      <link name="base"/><link name="a"/><link name="b"/>
      <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
        <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="a"/><child link="b"/>
        <origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
    </robot>"#;
    let model = rbd::load_urdf_str(urdf, "bare.urdf").unwrap();
    assert_eq!(model.massless_joints(), ["j1", "j2"]);
    let e = ControllerConfig::generic(&model)
        .build(&model)
        .unwrap_err()
        .to_string();
    assert!(e.contains("j1, j2 move no mass"), "{e}");
}

#[test]
fn joint_frequency_hz_sizes_the_joint_springs_and_only_them() {
    // k = ω²/a on each joint's mobility a: at 2 Hz sixteen times the 0.5 Hz spring wherever
    // the floor (0.01 τ̄) does not hold it up, and the damping four times (b = 2ζω/a).
    let model = rbd::builtin::iiwa7(0.06);
    let sized = |f: &str| {
        ControllerConfig::from_toml(&format!("[joint]\n{f}"))
            .unwrap()
            .build(&model)
            .unwrap()
    };
    let (slow, fast) = (sized(""), sized("frequency_hz = 2.0"));
    let effort = model.effort_limits();
    let mut scaled = 0;
    for j in 0..7 {
        let (k0, k1) = (slow.joint.stiffness[j], fast.joint.stiffness[j]);
        if k0 > 0.01 * effort[j] * (1.0 + 1e-12) {
            assert!((k1 / k0 - 16.0).abs() < 1e-9, "joint {j}: {k0} → {k1}");
            let (b0, b1) = (slow.joint.damping[j], fast.joint.damping[j]);
            assert!((b1 / b0 - 4.0).abs() < 1e-9, "joint {j}: {b0} → {b1}");
            scaled += 1;
        }
    }
    assert!(scaled >= 4, "{scaled}");
    assert_eq!(slow.task.stiffness, fast.task.stiffness);
    assert_eq!(
        sized("frequency_hz = 0.5").joint.stiffness,
        slow.joint.stiffness
    );
    // Given gains are not resized; out of range is refused by name.
    for (text, why) in [
        (
            "stiffness = [1, 1, 1, 1, 1, 1, 1]\ndamping_ratio = 0.7\nfrequency_hz = 2.0",
            "leave out joint.stiffness",
        ),
        ("frequency_hz = 0.0", "(0, 10]"),
        ("frequency_hz = 10.5", "(0, 10]"),
    ] {
        let e = ControllerConfig::from_toml(&format!("[joint]\n{text}"))
            .unwrap()
            .build(&model)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("joint.frequency_hz") && e.contains(why),
            "{text}: {e}"
        );
    }
}
