//! Every trial key does what it names (it changes the result, or is refused with a message
//! naming it), and bad values are refused with the field, the value and the range.

use hermus2021::experiment::crank::Revolutions;
use hermus2021::experiment::crank::*;
use sim::{HandleParams, PlantKind, PlantParams};

mod common;

fn short(w: &str, plant: PlantKind, constrained: bool) -> Trial {
    short_at(w, plant, constrained, ControllerKind::Fast)
}

fn short_at(w: &str, plant: PlantKind, constrained: bool, controller: ControllerKind) -> Trial {
    common::short_trial(w, plant, constrained, controller)
}

fn rmse(c: &Trial) -> Vec<f64> {
    match run_trial(c, &mut |_| {}) {
        Ok(r) => r.summary.crank().rmse.clone(),
        Err(e) => panic!("{e}\n{}", toml::to_string(c).unwrap()),
    }
}

#[test]
fn every_new_key_changes_the_result() {
    type Edit = fn(&mut Trial);
    let cases: Vec<(&str, &str, Edit)> = vec![
        ("robot.model", "I", |c| {
            c.config.robot.model = "iiwa7".into()
        }),
        ("robot.tool_length", "I", |c| {
            c.config.robot.tool_length = Some(0.12)
        }),
        ("robot.tool_mass", "I", |c| c.config.robot.tool_mass = 1.0),
        ("plant.rotor_inertia", "I", |c| {
            plant(&mut c.config).rotor_inertia[6] *= 3.0
        }),
        ("plant.inertia_rel_std", "M", |c| {
            plant(&mut c.config).inertia_rel_std = 0.2
        }),
        ("plant.command_delay", "I", |c| {
            plant(&mut c.config).command_delay = 0
        }),
        // 6 ms with the one-period delay destabilises the fast trial since the lag is solved
        // exactly (it used to lead by a physics step).
        ("plant.torque_loop_time_constant", "I", |c| {
            plant(&mut c.config).torque_loop_time_constant = 0.004
        }),
        ("plant.joint_stiffness", "I", |c| {
            plant(&mut c.config).joint_stiffness.clear()
        }),
        ("plant.stiction_ratio", "I", |c| {
            plant(&mut c.config).stiction_ratio = 2.0
        }),
        ("plant.stribeck_velocity", "I", |c| {
            plant(&mut c.config).stribeck_velocity = 0.2
        }),
        ("plant.friction_trial_rel_std", "I", |c| {
            plant(&mut c.config).friction_trial_rel_std = 0.3
        }),
        ("plant.disturbance_std", "I", |c| {
            plant(&mut c.config).disturbance_std = 0.0
        }),
        ("plant.disturbance_time_constant", "I", |c| {
            plant(&mut c.config).disturbance_time_constant = 0.2
        }),
        ("plant.torque_sensor_offset_std", "I", |c| {
            plant(&mut c.config).torque_sensor_offset_std = 0.5
        }),
        ("handle.registration_error", "I", |c| {
            handle(&mut c.config).registration_error = [0.002, 0.0]
        }),
        ("handle_noise.position_quantum", "I", |c| {
            sensors(&mut c.config).position_quantum = 1e-3
        }),
        ("client.finite_difference_velocity", "I", |c| {
            c.config.client.finite_difference_velocity = true
        }),
        ("client.last_inertia_scale", "M", |c| {
            c.config.client.last_inertia_scale = 45.0
        }),
        ("replicate", "I", |c| c.config.replicate = 1),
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
    c.config.client.torque_filter = vec![1.0 / 3.0; 3];
    let mean = rmse(&c);
    assert_ne!(mean, plain, "client.torque_filter changed nothing");
    c.config.client.torque_filter = sim::ClientConfig::explicit_fri_filter();
    let fri = rmse(&c);
    assert!(
        fri != plain && fri != mean,
        "client.torque_filter's weights changed nothing"
    );
}

#[test]
fn the_robots_joint_impedance_keys_change_the_trial() {
    // Each key of the robot's joint impedance about the client's set point changes what it
    // names: its stiffness, its damping ratio (only with a stiffness), the set point's filter.
    let base = short("I", PlantKind::Hardware, true);
    let plain = rmse(&base);
    let mut stiff = base.clone();
    plant(&mut stiff.config).setpoint_stiffness = vec![20.0; 7];
    let k_only = rmse(&stiff);
    assert_ne!(k_only, plain, "plant.setpoint_stiffness changed nothing");
    let mut damped = stiff.clone();
    plant(&mut damped.config).setpoint_damping_ratio = 0.7;
    let kd = rmse(&damped);
    assert_ne!(kd, k_only, "plant.setpoint_damping_ratio changed nothing");
    let mut filtered = damped.clone();
    filtered.config.client.position_filter = sim::ClientConfig::EXPLICIT_FRI_POSITION_FILTER;
    assert_ne!(
        rmse(&filtered),
        kd,
        "client.position_filter changed nothing"
    );
    // Without a stiffness neither the damping ratio nor the filter acts: bit for bit the plain
    // trial.
    let mut idle = base.clone();
    plant(&mut idle.config).setpoint_damping_ratio = 0.7;
    idle.config.client.position_filter = sim::ClientConfig::EXPLICIT_FRI_POSITION_FILTER;
    assert_eq!(rmse(&idle), plain);
}

#[test]
fn the_authors_client_rings_on_a_pure_torque_overlay_and_not_on_the_robots_joint_impedance() {
    // MyLBRClient (q̇ by finite difference, (τₖ + 2τₖ₋₁)/3, M₇₇ × 45) on the hardware-like plant,
    // constrained, 1D: as a pure torque overlay the radial force rings (at 20–45 Hz, several
    // times the RMSE without the client); on the robot's joint impedance about
    // the set point MyLBRClient sends (K = 20 N·m/rad, ζ = 0.7) the ringing is gone.
    for controller in [ControllerKind::Standard, ControllerKind::Fast] {
        let base = short_at("I", PlantKind::Hardware, true, controller);
        let plain = mean(&rmse(&base));
        let mut authors = base.clone();
        authors.config.client = sim::ClientConfig::explicit_fri();
        let ringing = mean(&rmse(&authors));
        plant::robot_joint_impedance(&mut authors.config, 20.0);
        let held = mean(&rmse(&authors));
        assert!(
            ringing > 4.0 * plain,
            "{controller:?}: {ringing} vs {plain} N"
        );
        assert!(held < 2.0 * plain, "{controller:?}: {held} vs {plain} N");
    }
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn the_circle_is_registered_to_the_real_end_effector() {
    // With joint offsets only, the registration moves the circle with the arm: the mean
    // radius error stays near the ideal one, while a 2 mm misregistration shows up in full.
    let mut c = short_at("I", PlantKind::Ideal, false, ControllerKind::Standard);
    let ideal = run_trial(&c, &mut |_| {})
        .unwrap()
        .summary
        .crank()
        .mean_radius_m;
    handle(&mut c.config).registration_error = [0.0, 0.002];
    let off = run_trial(&c, &mut |_| {}).unwrap().summary;
    assert!((ideal - 0.1).abs() < 0.5e-3, "ideal mean radius {ideal}");
    assert!(
        off.crank().rmse_mean > 1.0e-3,
        "2 mm misregistration: {}",
        off.crank().rmse_mean
    );
}

#[test]
fn a_given_controller_is_used_as_given_and_must_agree_with_the_condition() {
    let mut c = short("I", PlantKind::Ideal, false);
    let implicit = rmse(&c);
    c.config.controller = Some(c.condition.controller_config());
    assert_eq!(rmse(&c), implicit, "the same controller, bit for bit");
    // A different gain in the section is used.
    let mut gains = c.clone();
    gains.config.controller.as_mut().unwrap().joint.stiffness[0] = 40.0;
    assert_ne!(rmse(&gains), implicit);
    let refused = |edit: fn(&mut Trial), field: &str| {
        let mut x = c.clone();
        edit(&mut x);
        let e = run_trial(&x, &mut |_| {}).unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    };
    refused(
        |x| x.config.controller.as_mut().unwrap().trajectory.period = Some(13.0),
        "controller.trajectory.period = 13",
    );
    refused(
        |x| {
            x.config.controller.as_mut().unwrap().projector.weighting =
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
    let mut c = short("I", PlantKind::Ideal, false);
    if let sim::EnvironmentConfig::Handle { constrained, .. } = &mut c.config.environment {
        *constrained = true;
    }
    let e = run_trial(&c, &mut |_| {}).unwrap_err().to_string();
    assert!(
        e.contains("the condition is off the handle's constraint"),
        "{e}"
    );
}

#[test]
fn bad_values_are_refused_naming_the_field() {
    type Edit = fn(&mut Trial);
    let cases: Vec<(Edit, &str)> = vec![
        (
            |c| plant(&mut c.config).joint_offset_std = f64::INFINITY,
            "plant.joint_offset_std = inf",
        ),
        (
            |c| plant(&mut c.config).torque_noise_std = -0.1,
            "plant.torque_noise_std = -0.1",
        ),
        (
            |c| plant(&mut c.config).coulomb = vec![1.0, 2.0],
            "plant.coulomb has 2 values: expected 7",
        ),
        (
            |c| plant(&mut c.config).command_delay = 3,
            "plant.command_delay = 3",
        ),
        (
            |c| handle(&mut c.config).free_play = -1.0,
            "handle.free_play = -1",
        ),
        (
            |c| sensors(&mut c.config).force_std = -1.0,
            "environment.sensors.force_std = -1",
        ),
        (|c| c.config.motions = 0, "motions = 0: must be 1 to 1000"),
        (
            |c| c.config.motions = 100_000,
            "motions = 100000: must be 1 to 1000",
        ),
        (
            |c| {
                set_revolutions(&mut c.config, 600);
                c.config.motions = 2;
            },
            "exceeds the limit of 3600 s",
        ),
        (
            |c| c.config.physics_dt = 0.02,
            "physics_dt = 0.02: must be a finite number in [0.00001, 0.01]",
        ),
        (
            |c| {
                c.config.integrator = sim::IntegratorKind::Rk4;
                c.config.tolerance = Some(1e-6);
            },
            "integrator = \"rk4\" steps a fixed physics_dt and has no tolerance",
        ),
        (
            |c| c.config.robot.tool_length = Some(f64::NAN),
            "robot.tool_length: tool length NaN m",
        ),
        (
            |c| c.config.robot.model = "ur5".into(),
            "robot.model = \"ur5\"",
        ),
        (
            |c| c.config.client.torque_filter = vec![0.5, 0.6],
            "client.torque_filter = [0.5, 0.6]",
        ),
        (
            |c| {
                let ctl = c.config.controller.as_mut().unwrap();
                ctl.trajectory.period = Some(0.05);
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
    c.config.faults.nan_state_every = 100;
    c.config.max_fault_share = 0.05;
    let s = run_trial(&c, &mut |_| {}).unwrap().summary;
    assert_eq!(s.counts.fault_steps, 16, "every 100th of 1600 steps");
    assert!(s
        .counts
        .first_fault
        .as_deref()
        .unwrap()
        .contains("non-finite input: q[0]"));
    assert_ne!(
        s.crank().rmse,
        clean.crank().rmse,
        "the safe torque was sent at those steps"
    );
    c.config.max_fault_share = 0.005;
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
    c.config.replicate = 1;
    let b = rmse(&c);
    assert_ne!(a, b);
    // Without the per-trial and per-step variation the repetitions coincide.
    plant(&mut c.config).friction_trial_rel_std = 0.0;
    plant(&mut c.config).torque_sensor_offset_std = 0.0;
    plant(&mut c.config).torque_noise_std = 0.0;
    plant(&mut c.config).disturbance_std = 0.0;
    plant(&mut c.config).position_noise_std = 0.0;
    plant(&mut c.config).velocity_noise_std = 0.0;
    sensors(&mut c.config).position_std = 0.0;
    sensors(&mut c.config).force_std = 0.0;
    let r1 = rmse(&c);
    c.config.replicate = 0;
    assert_eq!(rmse(&c), r1);
}

#[test]
fn the_registration_includes_the_joints_elastic_deflection() {
    // Only soft joints (K = 2000 N·m/rad: ~10 mrad under gravity). Registered to where the
    // deflected arm really puts the end-effector the RMSE is 2.07 mm (what remains is the
    // controller's wrong belief of q along the path); registered without the deflection, as
    // before, it was 2.83 mm.
    let mut c = short_at("I", PlantKind::Hardware, false, ControllerKind::Standard);
    let k = plant(&mut c.config).joint_stiffness.len();
    let soft = plant(&mut c.config).clone();
    c.config.plant = toml::Table::try_from(PlantParams {
        joint_stiffness: vec![2000.0; k],
        ..plant::ideal()
    })
    .unwrap();
    plant(&mut c.config).kind = PlantKind::Hardware;
    plant(&mut c.config).controller_knows_rotor = soft.controller_knows_rotor;
    *handle(&mut c.config) = HandleParams::ideal();
    *sensors(&mut c.config) = sim::SensorNoise {
        position_std: 0.0,
        force_std: 0.0,
        position_quantum: 0.0,
    };
    let r = run_trial(&c, &mut |_| {}).unwrap().summary;
    assert!(
        r.crank().rmse_mean < 2.4e-3,
        "RMSE {} m",
        r.crank().rmse_mean
    );
}
