//! Joint-limit avoidance: the potential and its torque, its projection with the joint
//! impedance, and every key of `[controller.limit_avoidance]`.

use control::*;
use nalgebra::DVector;

mod common;

fn iiwa() -> (rbd::Model, DVector<f64>) {
    (rbd::builtin::iiwa7(0.06), rbd::builtin::iiwa7_home())
}

/// A configuration with joint 4 (index 3) 3° from its lower limit, inside a 10 % zone.
fn near_limit(model: &rbd::Model) -> DVector<f64> {
    let mut q = rbd::builtin::iiwa7_home();
    q[3] = model.lower_limits()[3] + 3f64.to_radians();
    q
}

#[test]
fn the_torque_is_minus_the_gradient_of_the_potential_zero_outside_and_pushes_inward() {
    let lower = DVector::from_vec(vec![-1.0, -2.0, f64::NEG_INFINITY]);
    let upper = DVector::from_vec(vec![1.0, 2.0, f64::INFINITY]);
    let k = DVector::from_vec(vec![10.0, 4.0, 7.0]);
    let a = LimitAvoidance::new(&lower, &upper, 0.1, k, DVector::zeros(3));
    assert_eq!(a.zone.as_slice(), &[0.2, 0.4, 0.0]);
    let zero = DVector::zeros(3);
    let mut tau = DVector::zeros(3);
    for q in [
        [-0.95, 1.9, 1e9],
        [-0.81, -1.7, -1e9],
        [0.9, 0.0, 0.0],
        [0.0, 1.61, 3.0],
    ] {
        let q = DVector::from_row_slice(&q);
        tau.fill(0.0);
        a.add_torque(&q, &zero, &mut tau);
        for j in 0..3 {
            let h = 1e-6;
            let (mut p, mut m) = (q.clone(), q.clone());
            p[j] += h;
            m[j] -= h;
            let grad = (a.potential(&p) - a.potential(&m)) / (2.0 * h);
            assert!(
                (tau[j] + grad).abs() < 1e-6,
                "joint {j} at {q}: {} vs {grad}",
                tau[j]
            );
            // Towards the middle of the range, or nothing.
            assert!(tau[j] * q[j] <= 0.0, "joint {j} at {q}: {}", tau[j]);
        }
    }
    // Inside: nothing; the unlimited joint never.
    let q = DVector::from_row_slice(&[0.79, -1.59, 1e300]);
    tau.fill(0.0);
    a.add_torque(&q, &zero, &mut tau);
    assert_eq!(tau, zero);
    // Continuous at the zone's edge: 1e-9 inside gives 1e-8 N·m.
    let q = DVector::from_row_slice(&[-0.8 - 1e-9, 0.0, 0.0]);
    a.add_torque(&q, &zero, &mut tau);
    assert!(tau[0] > 0.0 && tau[0] < 1.1e-8, "{}", tau[0]);
}

#[test]
fn its_damping_ramps_in_with_the_depth_and_only_dissipates() {
    let one = DVector::from_element(1, 1.0);
    let a = LimitAvoidance::new(&(-&one), &one, 0.25, DVector::zeros(1), one.clone() * 8.0);
    let mut tau = DVector::zeros(1);
    for (q, s) in [(0.4, 0.0), (0.6, 0.2), (0.9, 0.8), (1.2, 1.0), (-0.75, 0.5)] {
        for v in [-0.5, 0.5] {
            tau.fill(0.0);
            a.add_torque(
                &DVector::from_element(1, q),
                &DVector::from_element(1, v),
                &mut tau,
            );
            assert!(
                (tau[0] + 8.0 * s * v).abs() < 1e-12,
                "q {q}, v {v}: {}",
                tau[0]
            );
            assert!(tau[0] * v <= 0.0);
        }
    }
}

#[test]
fn projected_with_w_m_it_moves_joints_without_a_task_force() {
    let (model, _) = iiwa();
    let q = near_limit(&model);
    let qd = DVector::zeros(7);
    let mut cfg = common::config(&model, 3);
    cfg.projector.weighting = WeightingSpec::Name(Weighting::Mass);
    let mut off = cfg.build(&model).unwrap();
    cfg.limit_avoidance = Some(LimitAvoidanceConfig::default());
    let mut on = cfg.build(&model).unwrap();
    off.step(&q, &qd, 0.0).unwrap();
    on.step(&q, &qd, 0.0).unwrap();
    let extra = &on.command().tau_joint_projected - &off.command().tau_joint_projected;
    // It pushes joint 4 up, out of its zone (k ρ-scaled: several N·m)...
    let push = &on.command().tau_joint - &off.command().tau_joint;
    assert!(push[3] > 1.0, "{push}");
    assert!(push.iter().enumerate().all(|(j, x)| j == 3 || *x == 0.0));
    assert!(extra.norm() > 0.1, "{extra}");
    // ...and, dynamically consistent, accelerates the task frame by nothing: J M⁻¹ N τ = 0.
    let mut data = rbd::Data::new(&model);
    rbd::forward_kinematics(&model, &mut data, &q);
    rbd::frame_jacobian(&model, &mut data, model.tip_frame(), rbd::Reference::Base);
    rbd::crba_from_kinematics(&model, &mut data);
    let minv = data.mass_matrix.clone().cholesky().unwrap().inverse();
    let xdd = data.jacobian.rows(0, 3) * (&minv * &extra);
    assert!(xdd.norm() < 1e-9 * (&minv * &extra).norm(), "{xdd}");
    // The task's own torque is the same.
    assert_eq!(on.command().tau_task, off.command().tau_task);
}

#[test]
fn in_a_stack_it_joins_the_lowest_level() {
    let (model, _) = iiwa();
    let q = near_limit(&model);
    let qd = DVector::zeros(7);
    let mut cfg = common::config(&model, 3);
    cfg.levels = vec![TaskConfig {
        frame: Some("link_4".into()),
        directions: vec!["z".into()],
        ..Default::default()
    }];
    cfg.limits.damping_rate = None; // the damping guard is not available with levels
    let mut off = cfg.build(&model).unwrap();
    cfg.limit_avoidance = Some(LimitAvoidanceConfig::default());
    let mut on = cfg.build(&model).unwrap();
    off.step(&q, &qd, 0.0).unwrap();
    on.step(&q, &qd, 0.0).unwrap();
    let d = &on.command().tau_joint_projected - &off.command().tau_joint_projected;
    assert!(d.norm() > 0.1, "{d}");
    assert_eq!(on.command().tau_task, off.command().tau_task);
}

#[test]
fn every_key_changes_what_it_names() {
    let (model, _) = iiwa();
    let q = near_limit(&model);
    let qd = DVector::from_element(7, 0.2);
    let torque = |a: Option<LimitAvoidanceConfig>| {
        let mut cfg = common::config(&model, 6);
        cfg.limit_avoidance = a;
        let mut c = cfg.build(&model).unwrap();
        c.step(&q, &qd, 0.0).unwrap();
        c.command().tau_joint.clone()
    };
    let base = LimitAvoidanceConfig::default();
    let off = torque(None);
    let sized = torque(Some(base.clone()));
    assert_ne!(sized, off, "the section turns it on");
    assert_eq!(
        torque(Some(LimitAvoidanceConfig {
            zone: 0.0,
            ..base.clone()
        })),
        off
    );
    let wide = torque(Some(LimitAvoidanceConfig {
        zone: 0.2,
        ..base.clone()
    }));
    assert!(wide[3] > sized[3], "zone: {} vs {}", wide[3], sized[3]);
    let gains = |k: f64, b: f64| LimitAvoidanceConfig {
        stiffness: vec![k; 7],
        damping: Some(vec![b; 7]),
        ..base.clone()
    };
    let (soft, stiff, damped) = (
        torque(Some(gains(10.0, 0.0))),
        torque(Some(gains(20.0, 0.0))),
        torque(Some(gains(10.0, 5.0))),
    );
    // Depth into the 10 % zone: ρ − 3°; the spring doubles, the damper opposes q̇ = 0.2.
    let depth = 0.1 * (model.upper_limits()[3] - model.lower_limits()[3]) - 3f64.to_radians();
    assert!(((soft[3] - off[3]) - 10.0 * depth).abs() < 1e-9);
    assert!(((stiff[3] - off[3]) - 20.0 * depth).abs() < 1e-9);
    assert!(damped[3] < soft[3]);
    for j in [0, 1, 2, 4, 5, 6] {
        assert_eq!(soft[j], off[j], "joint {j} is not in its zone");
    }
}

#[test]
fn bad_values_are_refused_by_name() {
    let (model, _) = iiwa();
    let refused = |a: LimitAvoidanceConfig| {
        let mut cfg = common::config(&model, 6);
        cfg.limit_avoidance = Some(a);
        cfg.build(&model).unwrap_err().to_string()
    };
    let base = LimitAvoidanceConfig::default();
    for z in [0.5, -0.1, f64::NAN] {
        let e = refused(LimitAvoidanceConfig {
            zone: z,
            ..base.clone()
        });
        assert!(
            e.starts_with("limit_avoidance.zone = ") && e.contains("[0, 0.5)"),
            "{e}"
        );
    }
    let e = refused(LimitAvoidanceConfig {
        zone: 0.0,
        stiffness: vec![1.0; 7],
        damping: Some(vec![0.0; 7]),
    });
    assert!(e.contains("turns the avoidance off"), "{e}");
    let e = refused(LimitAvoidanceConfig {
        stiffness: vec![1.0; 7],
        ..base.clone()
    });
    assert!(e.starts_with("limit_avoidance.damping"), "{e}");
    let e = refused(LimitAvoidanceConfig {
        stiffness: vec![1.0, 1.0, -1.0, 1.0, 1.0, 1.0, 1.0],
        damping: Some(vec![0.0; 7]),
        ..base.clone()
    });
    assert!(e.starts_with("limit_avoidance.stiffness[2] = -1"), "{e}");
    let e = refused(LimitAvoidanceConfig {
        stiffness: vec![1.0; 6],
        damping: Some(vec![0.0; 7]),
        ..base.clone()
    });
    assert!(e.contains("expected 7 values"), "{e}");
    let toml = "[limit_avoidance]\nzone = 0.1\nwidth = 3\n";
    let e = ControllerConfig::from_toml(toml).unwrap_err().to_string();
    assert!(e.contains("width"), "{e}");
}

#[test]
fn a_joint_without_limits_takes_no_gain() {
    // A continuous joint: the planar 3R arm's joints have no URDF limits.
    let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="1"/>
      <origin xyz="0.5 0 0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>
      </inertial></link><link name="c"><inertial><mass value="1"/><origin xyz="0.5 0 0"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
      <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
      <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="1 0 0"/>
      <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint></robot>"#;
    let model = rbd::load_urdf_str(urdf, "two.urdf").unwrap();
    let mut cfg = ControllerConfig::generic(&model);
    cfg.limit_avoidance = Some(LimitAvoidanceConfig {
        stiffness: vec![1.0, 1.0],
        damping: Some(vec![0.0, 0.0]),
        ..Default::default()
    });
    let e = cfg.build(&model).unwrap_err().to_string();
    assert!(
        e.contains("stiffness[0]") && e.contains("j1 has no position limits"),
        "{e}"
    );
    cfg.limit_avoidance = Some(LimitAvoidanceConfig::default());
    let c = cfg.build(&model).unwrap();
    let a = c.joint.avoidance.as_ref().unwrap();
    assert_eq!((a.stiffness[0], a.zone[0]), (0.0, 0.0));
    assert!(a.stiffness[1] > 0.0 && (a.zone[1] - 0.4).abs() < 1e-12);
}
