//! Every trial key does what it names (it changes the result, or is refused with a message
//! naming it), and bad values are refused with the field, the value and the range.

use hermus2021::experiment::crank::*;
use sim::{HandleParams, PlantKind, PlantParams};

fn short(w: &str, plant: PlantKind, constrained: bool) -> TrialConfig {
    let mut c = TrialConfig::new(Condition {
        weighting: w.parse().unwrap(),
        nullspace: Nullspace::OneD,
        controller: ControllerKind::Fast,
        constrained,
        plant,
        seed: 1,
        replicate: 0,
    });
    c.protocol.motions = 1;
    c.protocol.revolutions = 2;
    c.protocol.record_every = 0;
    c
}

fn rmse(c: &TrialConfig) -> Vec<f64> {
    match run_trial(c, &mut |_| {}) {
        Ok(r) => r.summary.measures.rmse,
        Err(e) => panic!("{e}\n{}", toml::to_string(c).unwrap()),
    }
}

#[test]
fn every_new_key_changes_the_result() {
    type Edit = fn(&mut TrialConfig);
    let cases: Vec<(&str, &str, Edit)> = vec![
        ("robot.model", "I", |c| c.robot.model = "iiwa7".into()),
        ("robot.tool_length", "I", |c| c.robot.tool_length = 0.12),
        ("robot.tool_mass", "I", |c| c.robot.tool_mass = 1.0),
        ("plant.rotor_inertia", "I", |c| {
            c.plant.rotor_inertia[6] *= 3.0
        }),
        ("plant.command_delay", "I", |c| c.plant.command_delay = 0),
        ("plant.torque_loop_time_constant", "I", |c| {
            c.plant.torque_loop_time_constant = 0.006
        }),
        ("plant.joint_stiffness", "I", |c| {
            c.plant.joint_stiffness.clear()
        }),
        ("plant.stiction_ratio", "I", |c| {
            c.plant.stiction_ratio = 2.0
        }),
        ("plant.stribeck_velocity", "I", |c| {
            c.plant.stribeck_velocity = 0.2
        }),
        ("plant.friction_trial_rel_std", "I", |c| {
            c.plant.friction_trial_rel_std = 0.3
        }),
        ("plant.disturbance_std", "I", |c| {
            c.plant.disturbance_std = 0.0
        }),
        ("plant.disturbance_time_constant", "I", |c| {
            c.plant.disturbance_time_constant = 0.2
        }),
        ("plant.torque_sensor_offset_std", "I", |c| {
            c.plant.torque_sensor_offset_std = 0.5
        }),
        ("handle.registration_error", "I", |c| {
            c.handle.registration_error = [0.002, 0.0]
        }),
        ("handle_noise.position_quantum", "I", |c| {
            c.handle_noise.position_quantum = 1e-3
        }),
        ("client.finite_difference_velocity", "I", |c| {
            c.client.finite_difference_velocity = true
        }),
        ("client.last_inertia_scale", "M", |c| {
            c.client.last_inertia_scale = 45.0
        }),
        ("condition.replicate", "I", |c| c.condition.replicate = 1),
    ];
    let mut base: Vec<(String, Vec<f64>)> = Vec::new();
    for (key, w, edit) in cases {
        let cfg = short(w, PlantKind::Hardware, false);
        let reference = match base.iter().find(|b| b.0 == w) {
            Some(b) => b.1.clone(),
            None => {
                let r = rmse(&cfg);
                base.push((w.into(), r.clone()));
                r
            }
        };
        let mut changed = cfg.clone();
        edit(&mut changed);
        assert_ne!(rmse(&changed), reference, "{key} changed nothing");
    }
    // The 3-sample average on top of the hardware plant's delay and torque lag destabilises the
    // fast rotational damping (see the sensitivity section); on the ideal plant it runs.
    let mut c = short("I", PlantKind::Ideal, false);
    let plain = rmse(&c);
    c.client.torque_average = 3;
    assert_ne!(rmse(&c), plain, "client.torque_average changed nothing");
}

#[test]
fn the_circle_is_registered_to_the_real_end_effector() {
    // With joint offsets only, the registration moves the circle with the arm: the mean
    // radius error stays near the ideal one, while a 2 mm misregistration shows up in full.
    let mut c = short("I", PlantKind::Ideal, false);
    c.condition.controller = ControllerKind::Standard;
    let ideal = run_trial(&c, &mut |_| {})
        .unwrap()
        .summary
        .measures
        .mean_radius_m;
    c.handle.registration_error = [0.0, 0.002];
    let off = run_trial(&c, &mut |_| {}).unwrap().summary;
    assert!((ideal - 0.1).abs() < 0.5e-3, "ideal mean radius {ideal}");
    assert!(
        off.measures.rmse_mean > 1.0e-3,
        "2 mm misregistration: {}",
        off.measures.rmse_mean
    );
}

#[test]
fn a_given_controller_is_used_as_given_and_must_agree_with_the_condition() {
    let mut c = short("I", PlantKind::Ideal, false);
    let implicit = rmse(&c);
    c.controller = Some(c.condition.controller_config());
    assert_eq!(rmse(&c), implicit, "the same controller, bit for bit");
    // A different gain in the section is used.
    let mut gains = c.clone();
    gains.controller.as_mut().unwrap().joint.stiffness[0] = 40.0;
    assert_ne!(rmse(&gains), implicit);
    let refused = |edit: fn(&mut TrialConfig), field: &str| {
        let mut x = c.clone();
        edit(&mut x);
        let e = run_trial(&x, &mut |_| {}).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    };
    refused(
        |x| x.controller.as_mut().unwrap().trajectory.period = Some(13.0),
        "controller.trajectory.period = 13",
    );
    refused(
        |x| {
            x.controller.as_mut().unwrap().projector.weighting =
                control::WeightingSpec::Name(Weighting::Mass)
        },
        "controller.projector.weighting = \"M\"",
    );
    refused(
        |x| x.condition.nullspace = Nullspace::FourD,
        "controller.task.directions has 6 directions",
    );
}

#[test]
fn the_handle_constraint_is_the_conditions_and_cannot_be_set_apart() {
    let c = short("I", PlantKind::Ideal, false);
    let text = toml::to_string(&c).unwrap();
    assert!(
        !text.contains("constrained = false\nconstraint_radius"),
        "not written"
    );
    let bad = text.replace("[handle]\n", "[handle]\nconstrained = true\n");
    let e = toml::from_str::<TrialConfig>(&bad).unwrap_err().to_string();
    assert!(e.contains("constrained"), "{e}");
}

#[test]
fn bad_values_are_refused_naming_the_field() {
    type Edit = fn(&mut TrialConfig);
    let cases: Vec<(Edit, &str)> = vec![
        (
            |c| c.plant.joint_offset_std = f64::INFINITY,
            "plant.joint_offset_std = inf",
        ),
        (
            |c| c.plant.torque_noise_std = -0.1,
            "plant.torque_noise_std = -0.1",
        ),
        (
            |c| c.plant.coulomb = vec![1.0, 2.0],
            "plant.coulomb has 2 values: expected 7",
        ),
        (|c| c.plant.command_delay = 3, "plant.command_delay = 3"),
        (|c| c.handle.free_play = -1.0, "handle.free_play = -1"),
        (
            |c| c.handle_noise.force_std = -1.0,
            "handle_noise.force_std = -1",
        ),
        (|c| c.protocol.motions = 0, "protocol.motions = 0"),
        (
            |c| c.protocol.motions = 100_000,
            "exceeds the limit of 1000 revolutions",
        ),
        (
            |c| {
                c.protocol.revolutions = 700;
                c.protocol.record_every = 1;
            },
            "over the limit of 500000",
        ),
        (|c| c.protocol.control_dt = 0.0055, "protocol.control_dt"),
        (
            |c| c.robot.tool_length = f64::NAN,
            "robot.tool_length = NaN",
        ),
        (|c| c.robot.model = "ur5".into(), "robot.model = \"ur5\""),
        (|c| c.client.torque_average = 0, "client.torque_average = 0"),
        (
            |c| {
                let mut ctl = c.controller_config();
                ctl.trajectory.period = Some(0.05);
                c.controller = Some(ctl);
            },
            "controller.trajectory.period = 0.05: shorter than 20 control periods",
        ),
    ];
    for (edit, msg) in cases {
        let mut c = short("I", PlantKind::Hardware, false);
        edit(&mut c);
        match run_trial(&c, &mut |_| {}) {
            Err(TrialError::Config(e)) => assert!(e.contains(msg), "{e} (wanted {msg})"),
            other => panic!("{msg}: expected a config error, got {other:?}"),
        }
    }
}

#[test]
fn controller_faults_are_counted_and_fail_the_trial_beyond_their_share() {
    let mut c = short("I", PlantKind::Ideal, false);
    let clean = run_trial(&c, &mut |_| {}).unwrap().summary;
    assert_eq!(clean.counts.fault_steps, 0);
    assert_eq!(clean.counts.control_steps, 2 * 4 * 200);
    c.faults.nan_state_every = 100;
    c.protocol.max_fault_share = 0.05;
    let s = run_trial(&c, &mut |_| {}).unwrap().summary;
    assert_eq!(s.counts.fault_steps, 16, "every 100th of 1600 steps");
    assert!(s
        .counts
        .first_fault
        .as_deref()
        .unwrap()
        .contains("non-finite input: q[0]"));
    assert_ne!(
        s.measures.rmse, clean.measures.rmse,
        "the safe torque was sent at those steps"
    );
    c.protocol.max_fault_share = 0.005;
    match run_trial(&c, &mut |_| {}) {
        Err(TrialError::Faults {
            faults,
            steps,
            partial,
            ..
        }) => {
            assert_eq!((faults, steps), (16, 1600));
            assert_eq!(partial.summary.counts.fault_steps, 16);
        }
        other => panic!("expected a fault failure, got {other:?}"),
    }
}

#[test]
fn repetitions_differ_for_a_physical_reason_and_repeat_exactly() {
    let mut c = short("I", PlantKind::Hardware, true);
    let a = rmse(&c);
    assert_eq!(rmse(&c), a, "bit-identical");
    c.condition.replicate = 1;
    let b = rmse(&c);
    assert_ne!(a, b);
    // Without the per-trial and per-step variation the repetitions coincide.
    c.plant.friction_trial_rel_std = 0.0;
    c.plant.torque_sensor_offset_std = 0.0;
    c.plant.torque_noise_std = 0.0;
    c.plant.disturbance_std = 0.0;
    c.plant.position_noise_std = 0.0;
    c.plant.velocity_noise_std = 0.0;
    c.handle_noise.position_std = 0.0;
    c.handle_noise.force_std = 0.0;
    let r1 = rmse(&c);
    c.condition.replicate = 0;
    assert_eq!(rmse(&c), r1);
}

#[test]
fn the_registration_includes_the_joints_elastic_deflection() {
    // Only soft joints (K = 2000 N·m/rad: ~10 mrad under gravity). Registered to where the
    // deflected arm really puts the end-effector the RMSE is 2.07 mm (what remains is the
    // controller's wrong belief of q along the path); registered without the deflection, as
    // before, it was 2.83 mm.
    let mut c = short("I", PlantKind::Hardware, false);
    c.condition.controller = ControllerKind::Standard;
    let k = c.plant.joint_stiffness.len();
    let soft = c.plant.clone();
    c.plant = PlantParams {
        joint_stiffness: vec![2000.0; k],
        ..plant::ideal()
    };
    c.plant.kind = PlantKind::Hardware;
    c.plant.controller_knows_rotor = soft.controller_knows_rotor;
    c.handle = HandleParams::ideal();
    c.handle_noise = SensorNoise {
        position_std: 0.0,
        force_std: 0.0,
        position_quantum: 0.0,
    };
    let r = run_trial(&c, &mut |_| {}).unwrap().summary;
    assert!(
        r.measures.rmse_mean < 2.4e-3,
        "RMSE {} m",
        r.measures.rmse_mean
    );
}
