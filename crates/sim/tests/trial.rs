//! The general trial on three arms from URDF files (a 7-joint Panda-like arm, a 6-joint
//! UR5-like arm, a 15-joint two-armed tree), in free space and against a constraint, with
//! superposition and projection: finite, within the torque limits, deterministic, and in the
//! order the theory predicts.

use sim::*;
use std::path::PathBuf;

fn example(name: &str) -> TrialConfig {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name)
        .join(format!("{name}.toml"));
    TrialConfig::from_file(&path).unwrap()
}

/// (name, the example with `weighting`, free or constrained, ideal plant, half a revolution).
fn variant(name: &str, weighting: &str, constrained: bool) -> TrialConfig {
    let mut c = example(name);
    let model = c.robot.load().unwrap();
    let mut ctl = c.controller_config(&model);
    ctl.projector.weighting = control::WeightingSpec::Name(weighting.parse().unwrap());
    if name == "ur5" {
        // The example's minimum-jerk reach; the others turn their circle.
        c.duration = 3.0;
    } else {
        c.duration = 6.5;
    }
    c.controller = Some(ctl);
    c.plant = toml::Table::new();
    c.environment = match (constrained, name) {
        (false, _) => EnvironmentConfig::Free {},
        (true, "ur5") => c.environment.clone(),
        (true, _) => EnvironmentConfig::Handle {
            constrained: true,
            params: None,
            sensors: Default::default(),
        },
    };
    c
}

fn check_finite_and_limited(r: &TrialResult, model: &rbd::Model, what: &str) {
    let m = &r.summary.measures;
    for x in [m.task_rmse_m, m.task_peak_m, m.force_rmse_n, m.mean_force_n]
        .into_iter()
        .flatten()
        .chain([m.joint_rmse_rad, m.conflict_energy_j, m.conflict_work_j])
    {
        assert!(x.is_finite(), "{what}: {m:?}");
    }
    assert!(m.peak_torque_ratio <= 1.0 + 1e-12, "{what}: {m:?}");
    let limit = model.effort_limits();
    for s in &r.samples {
        assert!(s.q.iter().chain(&s.qd).chain(&s.tau).all(|x| x.is_finite()));
        for (t, l) in s.tau.iter().zip(limit.iter()) {
            assert!(t.abs() <= *l + 1e-9, "{what}: |τ| = {t} > {l}");
        }
    }
    assert_eq!(r.summary.counts.fault_steps, 0, "{what}");
}

#[test]
fn three_urdf_arms_free_and_constrained_projection_beats_superposition() {
    // The tree's example holds its left hand as a second level: 15 − 6 − 6 = 3 left.
    for (name, joints, nullspace) in [("panda", 7, 1), ("ur5", 6, 1), ("dual_panda", 15, 3)] {
        for constrained in [false, true] {
            let mut rmse = Vec::new();
            for w in ["0", "I", "M"] {
                let cfg = variant(name, w, constrained);
                let model = cfg.robot.load().unwrap();
                assert_eq!(model.nv(), joints);
                let r = run_trial(&cfg, &mut |_| {}).unwrap();
                let what = format!("{name} W={w} constrained={constrained}");
                check_finite_and_limited(&r, &model, &what);
                let s = &r.summary;
                assert_eq!(s.head.nullspace_dimension, nullspace, "{what}");
                assert_eq!(s.head.joints.len(), joints);
                let m = &s.measures;
                let measure = if constrained {
                    m.force_rmse_n.unwrap()
                } else {
                    m.task_rmse_m.unwrap()
                };
                eprintln!(
                    "{what}: {measure:.5} (task {:.2} mm)",
                    1e3 * m.task_rmse_m.unwrap()
                );
                rmse.push(measure);
                if w == "M" {
                    // W = M is dynamically consistent: the joint level does no work on the task.
                    assert!(
                        m.conflict_energy_j < 1e-6 * (1.0 + m.conflict_energy_j),
                        "{what}: ∫|P_conf| = {}",
                        m.conflict_energy_j
                    );
                }
            }
            // Projection (I, M) removes the joint spring's pull on the task: its error is at
            // most superposition's (with 1 % for the integration's noise).
            let what = format!("{name} constrained={constrained}: 0, I, M = {rmse:?}");
            assert!(rmse[1] <= rmse[0] * 1.01, "{what}");
            assert!(rmse[2] <= rmse[0] * 1.01, "{what}");
        }
    }
}

#[test]
fn same_seed_same_trial_other_seed_other_robot() {
    for name in ["panda", "ur5", "dual_panda"] {
        let mut c = example(name);
        c.duration = 1.5;
        c.plant.insert("kind".into(), "hardware".into());
        let a = run_trial(&c, &mut |_| {}).unwrap();
        let b = run_trial(&c, &mut |_| {}).unwrap();
        assert_eq!(a, b, "{name}: bit-identical");
        c.seed = 2;
        let d = run_trial(&c, &mut |_| {}).unwrap();
        assert_ne!(a.summary.measures, d.summary.measures, "{name}: seed");
        c.seed = 1;
        c.replicate = 1;
        let e = run_trial(&c, &mut |_| {}).unwrap();
        assert_ne!(a.summary.measures, e.summary.measures, "{name}: replicate");
    }
}

#[test]
fn every_key_changes_the_trial_and_bad_ones_are_named() {
    let mut base = example("panda");
    base.duration = 1.0;
    let run = |c: &TrialConfig| run_trial(c, &mut |_| {}).unwrap().summary.measures;
    let reference = run(&base);
    let mut c = base.clone();
    c.plant.insert(
        "coulomb".into(),
        toml::Value::try_from(vec![2.0; 7]).unwrap(),
    );
    assert_ne!(run(&c), reference, "plant.coulomb");
    let mut c = base.clone();
    c.settle = 0.5;
    assert_ne!(run(&c), reference, "settle");
    let mut c = base.clone();
    c.client.finite_difference_velocity = true;
    assert_ne!(run(&c), reference, "client.finite_difference_velocity");
    let mut c = base.clone();
    c.robot.home_deg = Some(vec![0.0, -40.0, 0.0, -130.0, 0.0, 90.0, 45.0]);
    c.controller = None;
    assert_ne!(run(&c), reference, "robot.home_deg");

    let refused = |c: &TrialConfig, want: &str| {
        let e = run_trial(c, &mut |_| {}).unwrap_err().to_string();
        assert!(e.contains(want), "{e}\nwanted: {want}");
    };
    let mut c = base.clone();
    c.plant.insert("colomb".into(), 1.0.into());
    refused(&c, "plant.colomb: no such key");
    let mut c = base.clone();
    c.plant.insert("kind".into(), "real".into());
    refused(&c, "plant.kind");
    let mut c = base.clone();
    c.robot.home_deg = Some(vec![0.0; 3]);
    refused(&c, "robot.home_deg has 3 values: expected 7");
    let mut c = base.clone();
    c.robot.home_deg = Some(vec![0.0; 7]);
    refused(
        &c,
        "robot.home_deg[3] = 0: joint panda_joint4 must stay within its limits",
    );
    let mut c = base.clone();
    c.robot.model = "no/such/arm.urdf".into();
    refused(&c, "neither a built-in model");
    let mut c = base.clone();
    c.integrator = sim::IntegratorKind::Rk4;
    c.tolerance = Some(1e-6);
    refused(&c, "has no tolerance");
    let mut c = base.clone();
    c.tolerance = Some(0.5);
    refused(&c, "tolerance = 0.5");
    let mut c = base.clone();
    let mut ctl = c.controller.clone().unwrap();
    ctl.trajectory.displacement = Some([0.1, 0.0, 0.0]);
    c.controller = Some(ctl);
    refused(&c, "trajectory.displacement");
    // A path the controller cannot follow at its rate: refused before anything runs.
    let mut c = base.clone();
    let mut ctl = c.controller.clone().unwrap();
    ctl.trajectory.kind = control::TrajectoryKind::Circle;
    ctl.trajectory.period = Some(0.001);
    c.controller = Some(ctl);
    refused(
        &c,
        "controller.trajectory.period = 0.001: shorter than 20 control periods of 0.005 s (0.1 s)",
    );
    let e = TrialConfig::from_toml(
        "duration = 1\n[robot]\nmodel = \"planar3r\"\n[environment]\nkind = \"wall\"\n",
    )
    .unwrap_err();
    assert!(e.contains("wall"), "{e}");
}

#[test]
fn every_trajectory_and_environment_runs_on_a_built_in_arm() {
    let kinds = [
        "kind = \"circle\"\nradius = 0.05\nperiod = 4.0\nplane = \"zx\"",
        "kind = \"line\"\ndisplacement = [0.05, 0.0, 0.02]\nperiod = 2.0",
        "kind = \"minimum_jerk\"\ndisplacement = [0.0, 0.05, 0.0]\nduration = 1.0",
        "kind = \"hold\"",
        "kind = \"waypoints\"\npoints = [[0, 0, 0, 0], [1, 0.03, 0, 0], [2, 0.03, 0.03, 0]]",
    ];
    let envs = [
        "kind = \"free\"",
        "kind = \"handle\"\nconstrained = true",
        "kind = \"plane\"\noffset = [0.0, 0.0, 0.01]",
        "kind = \"spring\"\nanchor = [0.02, 0.0, 0.0]\nstiffness = 300.0",
    ];
    let model = rbd::builtin::iiwa7_explicit(0.06);
    let generic = toml::to_string(&control::ControllerConfig::generic(&model)).unwrap();
    let generic: toml::Table = toml::from_str(&generic).unwrap();
    for tr in kinds {
        for env in envs {
            let text = format!(
                "duration = 2.0\n[robot]\nmodel = \"iiwa7-explicit\"\n[environment]\n{env}\n"
            );
            let mut c = TrialConfig::from_toml(&text).unwrap();
            let mut ctl = generic.clone();
            ctl.insert(
                "trajectory".into(),
                toml::from_str::<toml::Value>(tr).unwrap(),
            );
            c.controller = Some(toml::Value::Table(ctl).try_into().unwrap());
            let r = run_trial(&c, &mut |_| {}).unwrap_or_else(|e| panic!("{tr} / {env}: {e}"));
            check_finite_and_limited(&r, &model, &format!("{tr} / {env}"));
            let m = &r.summary.measures;
            assert_eq!(m.force_rmse_n.is_some(), env != "kind = \"free\"", "{env}");
            // Every path moves the target by what it declares.
            let first = r.samples.first().unwrap().target;
            let moved = r
                .samples
                .iter()
                .map(|s| {
                    (0..3)
                        .map(|i| (s.target[i] - first[i]).powi(2))
                        .sum::<f64>()
                        .sqrt()
                })
                .fold(0.0, f64::max);
            if tr.contains("hold") {
                assert_eq!(moved, 0.0);
            } else {
                assert!(moved > 0.02, "{tr}: the target moved {moved} m");
            }
        }
    }
}

#[test]
fn a_rest_pose_singular_for_the_task_is_said() {
    // planar3r stretched along x (its home, given: the default rest would move it): its x row
    // vanishes, and the task asks for x.
    let mut c = TrialConfig::new("planar3r", 0.2);
    c.robot.home_deg = Some(vec![0.0; 3]);
    c.controller = Some(
        control::ControllerConfig::from_toml("[task]\ndirections = [\"x\", \"y\"]\n").unwrap(),
    );
    let r = run_trial(&c, &mut |_| {}).unwrap();
    assert!(
        r.summary
            .head
            .warnings
            .iter()
            .any(|w| w.contains("singular")),
        "{:?}",
        r.summary.head.warnings
    );
    c.robot.home_deg = Some(vec![20.0, 40.0, 30.0]);
    let r = run_trial(&c, &mut |_| {}).unwrap();
    assert!(
        r.summary.head.warnings.is_empty(),
        "{:?}",
        r.summary.head.warnings
    );
}

#[test]
fn every_trajectory_and_environment_key_changes_the_trial() {
    // Each edit against its base, on the iiwa7 with the generic controller: the measures move.
    let base = |tr: &str, env: &str| {
        let text =
            format!("duration = 1.5\n[robot]\nmodel = \"iiwa7-explicit\"\n[controller.trajectory]\n{tr}\n[environment]\n{env}\n");
        TrialConfig::from_toml(&text).unwrap()
    };
    let run = |c: &TrialConfig| run_trial(c, &mut |_| {}).unwrap().summary.measures;
    let circle = "kind = \"circle\"\nradius = 0.05\nperiod = 3.0";
    let pairs: Vec<(&str, TrialConfig, TrialConfig)> = vec![
        (
            "trajectory.radius",
            base(circle, "kind = \"free\""),
            base(
                "kind = \"circle\"\nradius = 0.08\nperiod = 3.0",
                "kind = \"free\"",
            ),
        ),
        (
            "trajectory.period",
            base(circle, "kind = \"free\""),
            base(
                "kind = \"circle\"\nradius = 0.05\nperiod = 2.0",
                "kind = \"free\"",
            ),
        ),
        (
            "trajectory.plane",
            base(circle, "kind = \"free\""),
            base(&format!("{circle}\nplane = \"yz\""), "kind = \"free\""),
        ),
        (
            "trajectory.centered_at_rest",
            base(circle, "kind = \"free\""),
            base(
                &format!("{circle}\ncentered_at_rest = true"),
                "kind = \"free\"",
            ),
        ),
        (
            "trajectory.orientation",
            base(circle, "kind = \"free\""),
            base(
                &format!("{circle}\norientation = \"down\""),
                "kind = \"free\"",
            ),
        ),
        (
            "trajectory.displacement",
            base(
                "kind = \"line\"\ndisplacement = [0.05, 0, 0]\nperiod = 2.0",
                "kind = \"free\"",
            ),
            base(
                "kind = \"line\"\ndisplacement = [0, 0.05, 0]\nperiod = 2.0",
                "kind = \"free\"",
            ),
        ),
        (
            "trajectory.duration",
            base(
                "kind = \"minimum_jerk\"\ndisplacement = [0.05, 0, 0]\nduration = 1.0",
                "kind = \"free\"",
            ),
            base(
                "kind = \"minimum_jerk\"\ndisplacement = [0.05, 0, 0]\nduration = 0.5",
                "kind = \"free\"",
            ),
        ),
        (
            "trajectory.points",
            base(
                "kind = \"waypoints\"\npoints = [[0, 0, 0, 0], [1, 0.03, 0, 0]]",
                "kind = \"free\"",
            ),
            base(
                "kind = \"waypoints\"\npoints = [[0, 0, 0, 0], [1, 0, 0.03, 0]]",
                "kind = \"free\"",
            ),
        ),
        (
            "environment.constrained",
            base(circle, "kind = \"handle\""),
            base(circle, "kind = \"handle\"\nconstrained = true"),
        ),
        (
            "environment.offset",
            base(circle, "kind = \"plane\""),
            base(circle, "kind = \"plane\"\noffset = [0, 0, 0.01]"),
        ),
        (
            "environment.normal",
            base(circle, "kind = \"plane\"\noffset = [0, 0, 0.01]"),
            base(
                circle,
                "kind = \"plane\"\noffset = [0, 0, 0.01]\nnormal = [0, 0.2, 1]",
            ),
        ),
        (
            "environment.stiffness (plane)",
            base(circle, "kind = \"plane\"\noffset = [0, 0, 0.01]"),
            base(
                circle,
                "kind = \"plane\"\noffset = [0, 0, 0.01]\nstiffness = 5000.0",
            ),
        ),
        (
            "environment.damping (plane)",
            base(circle, "kind = \"plane\"\noffset = [0, 0, 0.01]"),
            base(
                circle,
                "kind = \"plane\"\noffset = [0, 0, 0.01]\ndamping = 400.0",
            ),
        ),
        (
            "environment.anchor",
            base(circle, "kind = \"spring\""),
            base(circle, "kind = \"spring\"\nanchor = [0.02, 0, 0]"),
        ),
        (
            "environment.stiffness (spring)",
            base(circle, "kind = \"spring\""),
            base(circle, "kind = \"spring\"\nstiffness = 100.0"),
        ),
        (
            "environment.damping (spring)",
            base(circle, "kind = \"spring\""),
            base(circle, "kind = \"spring\"\ndamping = 80.0"),
        ),
    ];
    for (key, a, b) in pairs {
        assert_ne!(run(&a), run(&b), "{key} changed nothing");
    }
}

#[test]
fn the_robot_and_timing_keys_change_the_trial() {
    let mut base = TrialConfig::new("iiwa7-explicit", 1.0);
    base.record_every = 1;
    let run = |c: &TrialConfig| run_trial(c, &mut |_| {}).unwrap();
    let r0 = run(&base);
    let mut c = base.clone();
    c.robot.tool_length = Some(0.15);
    assert_ne!(
        run(&c).summary.measures,
        r0.summary.measures,
        "robot.tool_length"
    );
    let mut c = base.clone();
    c.physics_dt = 0.0005;
    assert_ne!(run(&c).summary.measures, r0.summary.measures, "physics_dt");
    // The tolerance, where it and not the largest step bounds the step.
    let mut c = base.clone();
    c.physics_dt = 0.005;
    c.tolerance = Some(1e-12);
    let tight = run(&c).summary;
    c.tolerance = Some(1e-3);
    let loose = run(&c).summary;
    assert_ne!(
        loose.measures, tight.measures,
        "tolerance: {} and {} steps",
        loose.counts.physics_steps, tight.counts.physics_steps
    );
    assert!(
        loose.counts.physics_steps < tight.counts.physics_steps,
        "{} steps at 1e-3, {} at 1e-12",
        loose.counts.physics_steps,
        tight.counts.physics_steps
    );
    let mut c = base.clone();
    c.integrator = sim::IntegratorKind::Rk4;
    assert_ne!(run(&c).summary.measures, r0.summary.measures, "integrator");
    c.integrator = sim::IntegratorKind::Rosenbrock;
    c.physics_dt = 0.005;
    let implicit = run(&c).summary;
    assert_ne!(implicit.measures, r0.summary.measures, "integrator");
    // Its own default tolerance, and the key changes it.
    c.tolerance = Some(1e-12);
    let tight = run(&c).summary;
    assert_ne!(tight.measures, implicit.measures, "rosenbrock tolerance");
    assert!(tight.counts.physics_steps > implicit.counts.physics_steps);
    c.tolerance = Some(ROSENBROCK_TOLERANCE);
    assert_eq!(
        run(&c).summary.measures,
        implicit.measures,
        "the default tolerance"
    );
    let mut c = base.clone();
    c.control_dt = 0.002;
    assert_ne!(run(&c).summary.measures, r0.summary.measures, "control_dt");
    let mut c = base.clone();
    c.record_every = 10;
    let r = run(&c);
    assert_eq!(r.summary, r0.summary, "recording changes nothing measured");
    assert_eq!(r.samples.len(), r0.samples.len().div_ceil(10));
    let mut c = base.clone();
    c.environment = EnvironmentConfig::Handle {
        constrained: true,
        params: Some(HandleParams {
            constraint_stiffness: 1000.0,
            ..HandleParams::ideal()
        }),
        sensors: Default::default(),
    };
    let mut d = c.clone();
    d.environment = EnvironmentConfig::Handle {
        constrained: true,
        params: None,
        sensors: Default::default(),
    };
    assert_ne!(
        run(&c).summary.measures,
        run(&d).summary.measures,
        "environment.params"
    );
}

#[test]
fn the_series_decomposes_the_torque_into_its_parts() {
    // τ = Jᵀf + N τ_q + g(q) where nothing saturates (ideal plant: measured q = true q; no
    // friction compensation), for superposition (N = I) and projection; a row of every column.
    for w in ["0", "M"] {
        let cfg = variant("panda", w, false);
        let model = cfg.robot.load().unwrap();
        let r = run_trial(&cfg, &mut |_| {}).unwrap();
        let mut data = rbd::Data::new(&model);
        let width = series_columns(&model).len();
        let n = model.nv();
        for s in r.samples.iter().step_by(50) {
            assert_eq!(s.values().count(), width);
            if s.saturated {
                continue;
            }
            let q = nalgebra::DVector::from_column_slice(&s.q);
            let g = rbd::gravity(&model, &mut data, &q).clone();
            for j in 0..n {
                let sum = s.tau_task[j] + s.tau_null[j] + g[j];
                assert!(
                    (s.tau[j] - sum).abs() < 1e-9,
                    "W = {w}, joint {j}: {} vs {sum}",
                    s.tau[j]
                );
            }
            if w == "0" {
                assert!(!s.damped);
            }
        }
    }
}

#[test]
fn the_controllers_friction_table_is_what_runs() {
    // Without a table, the plant's compensated fraction of its friction (none on the ideal
    // plant); a table replaces it.
    let mut base = example("panda");
    base.duration = 1.0;
    let run = |c: &TrialConfig| {
        run_trial(c, &mut |_| {})
            .map_err(|e| e.to_string())
            .unwrap()
    };
    let reference = run(&base);
    let mut c = base.clone();
    let mut ctl = c.controller.clone().unwrap();
    ctl.compensation.friction = Some(control::FrictionConfig {
        coulomb: vec![0.005; 7],
        viscous: vec![0.0; 7],
        velocity_scale: 0.1,
    });
    c.controller = Some(ctl.clone());
    let with_table = run(&c);
    assert_ne!(with_table.summary.measures, reference.summary.measures);
    ctl.compensation.friction.as_mut().unwrap().coulomb = vec![0.0; 7];
    c.controller = Some(ctl);
    assert_ne!(run(&c).summary.measures, with_table.summary.measures);
}

#[test]
fn every_environment_kind_refuses_keys_it_does_not_have() {
    for kind in ["free", "handle", "plane", "spring"] {
        let text = format!(
            "duration = 1\n[robot]\nmodel = \"planar3r\"\n[environment]\nkind = \"{kind}\"\nstifness = 20000\n"
        );
        let e = TrialConfig::from_toml(&text).unwrap_err();
        assert!(e.contains("stifness"), "{kind}: {e}");
    }
    let ok = "duration = 1\n[robot]\nmodel = \"planar3r\"\n[environment]\nkind = \"free\"\n";
    assert_eq!(
        TrialConfig::from_toml(ok).unwrap().environment,
        EnvironmentConfig::Free {}
    );
}

#[test]
fn the_handles_registration_error_moves_its_centre() {
    let mut base = TrialConfig::new("iiwa7-explicit", 1.0);
    let handle = |reg: [f64; 2]| EnvironmentConfig::Handle {
        constrained: true,
        params: Some(HandleParams {
            registration_error: reg,
            ..HandleParams::ideal()
        }),
        sensors: Default::default(),
    };
    base.environment = handle([0.0, 0.0]);
    let run = |c: &TrialConfig| run_trial(c, &mut |_| {}).unwrap().summary.measures;
    let centred = run(&base);
    base.environment = handle([0.01, 0.0]);
    let off = run(&base);
    // A constraint 1 cm off the circle's centre pushes on the arm differently.
    let force = |m: &Measures| m.mean_force_n.unwrap();
    assert!(
        (force(&off) - force(&centred)).abs() > 1.0,
        "{centred:?}\n{off:?}"
    );
    assert_ne!(off.force_rmse_n, centred.force_rmse_n);
}

/// A gain far stiffer than the sampled loop tolerates ends the trial within its first
/// periods, saying why, instead of stepping at ever smaller steps without end.
#[test]
fn a_stiffness_beyond_the_loop_fails_fast_and_says_why() {
    let cfg = TrialConfig::from_toml(
        "duration = 100.0\n[robot]\nmodel = \"planar3r\"\n[controller.task]\n\
         directions = [\"x\", \"y\"]\nstiffness = [1e9, 1e9]\ndamping = [0.0, 0.0]\n\
         [controller.limits]\ntorque = [1e12, 1e12, 1e12]\n",
    )
    .unwrap();
    match run_trial(&cfg, &mut |_| {}) {
        Err(TrialError::Diverged { partial, .. }) => {
            assert!(
                partial.summary.counts.simulated_s < 0.1,
                "{:?}",
                partial.summary.counts
            );
        }
        other => panic!("expected a divergence, got {other:?}"),
    }
}

/// An environment stiffer than the adaptive integrator resolves at its tolerance: the period's
/// step budget ends the run (bounded work), named as too stiff.
#[test]
fn the_adaptive_step_budget_bounds_a_stiff_period() {
    let nominal = rbd::builtin::iiwa7(0.06);
    let plant = Plant::new(&nominal, &PlantParams::ideal(&nominal), 0, 0);
    let frame = plant.model.frame_id("tool").unwrap();
    let q = rbd::builtin::iiwa7_home();
    let anchor = rbd::frame_pose_at(&plant.model, frame, &q).translation;
    let env = Spring::fixed(anchor + nalgebra::Vector3::new(1e-6, 0.0, 0.0), 1e10, 0.0);
    let mut s = Simulator::new(plant, Box::new(env), frame, 0.005, &q, 0);
    s.integrator = Integrator::Dopri5 { tolerance: 1e-12 };
    match s.advance(0.005) {
        Err(Divergence::Stiff { steps, .. }) => assert!(steps <= MAX_STEPS_PER_PERIOD),
        other => panic!("expected too stiff, got {other:?}"),
    }
    assert!(s.stats.steps + s.stats.rejected <= MAX_STEPS_PER_PERIOD);
}

/// Each control period starts with a jump in the command and the noise, and a fast transient
/// after it (the hardware-like friction on a light chain). The adaptive step starts a period
/// where the last period's first step proposed, not at the smooth end's step, which the jump
/// would reject: on the generated 7-joint chain that was 3 210 rejections in 2 600 periods.
#[test]
fn the_adaptive_step_is_not_rejected_at_each_periods_start() {
    let dir = std::env::temp_dir().join(format!("redundancy-adaptive-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("chain7.urdf");
    std::fs::write(&path, rbd::builtin::spatial_chain_urdf(7)).unwrap();
    let mut cfg = TrialConfig::new(path.to_str().unwrap(), 13.0);
    cfg.plant.insert("kind".into(), "hardware".into());
    cfg.record_every = 0;
    let result = run_trial(&cfg, &mut |_| {});
    let _ = std::fs::remove_dir_all(&dir);
    let c = result.unwrap().summary.counts;
    assert!(c.rejected_steps * 2 < c.control_steps as u64, "{c:?}");
}

#[test]
fn robot_lock_locks_what_it_names() {
    // The Panda of example-robot-data with its fingers: by default they are locked (a
    // gripper's <mimic> pair), a glob names them, a list that frees one of the pair, an unknown
    // name or a bad glob is refused by name.
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let text = |lock: &str| {
        format!(
            "duration = 0.5\n[robot]\nmodel = \"{root}/fixtures/rbd/panda_fingers.urdf\"\n{lock}\n"
        )
    };
    let run = |lock: &str| {
        let cfg = TrialConfig::from_toml(&text(lock)).map_err(|e| e.to_string())?;
        run_trial(&cfg, &mut |_| {})
            .map(|r| r.summary)
            .map_err(|e| e.to_string())
    };
    let default = run("").unwrap();
    assert_eq!(default.head.joints.len(), 7);
    assert_eq!(default.head.frame, "panda_hand_tcp");
    assert_eq!(default.head.locked.len(), 2, "{:?}", default.head.locked);
    let globbed = run("lock = [\"panda_finger_joint*\"]").unwrap();
    assert_eq!(globbed.head, default.head);
    // The follower locked, its master free: 8 joints; the master locked, its follower free,
    // or neither locked: refused, the coupling is not simulated.
    let one = run("lock = [\"panda_finger_joint2\"]").unwrap();
    assert_eq!(one.head.joints.len(), 8);
    assert_ne!(one.measures, default.measures);
    let e = run("lock = [\"panda_finger_joint1\"]").unwrap_err();
    assert!(
        e.contains(
            "joint panda_finger_joint2 follows panda_finger_joint1 by <mimic>, which is locked"
        ),
        "{e}"
    );
    let e = run("lock = []").unwrap_err();
    assert!(e.contains("which stays free"), "{e}");
    // `[]` on an arm without a gripper: every joint stays.
    let plain = format!("duration = 0.5\n[robot]\nmodel = \"{root}/examples/panda/panda.urdf\"\n");
    let cfg = TrialConfig::from_toml(&format!("{plain}lock = []\n")).unwrap();
    let none = run_trial(&cfg, &mut |_| {}).unwrap().summary;
    assert_eq!(none.head.joints.len(), 7);
    assert!(none.head.locked.is_empty());
    let wrist = run("lock = [\"panda_joint7\", \"panda_finger_*\"]").unwrap();
    assert_eq!(wrist.head.joints.len(), 6);
    assert_ne!(wrist.measures, default.measures);
    let e = run("lock = [\"gripper_*\"]").unwrap_err();
    assert!(
        e.contains("robot.lock[0] = \"gripper_*\" names no joint of panda"),
        "{e}"
    );
    let e = run("lock = [\"panda_[joint\"]").unwrap_err();
    assert!(
        e.contains("robot.lock[0] = \"panda_[joint\": not a glob"),
        "{e}"
    );
}

#[test]
fn a_singular_home_gets_a_default_rest_that_moves_the_fewest_joints() {
    // TALOS's left arm of example-robot-data: straight at home, its 6D task singular there.
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let talos = format!("{root}/fixtures/rbd/talos_left_arm.urdf");
    let default = RobotConfig {
        model: talos.clone(),
        tool_length: None,
        home_deg: None,
        lock: None,
        tool_mass: 0.0,
    };
    let model = default.load().unwrap();
    let warning = model
        .warnings
        .iter()
        .find(|w| w.contains("home is singular"))
        .unwrap();
    let full = rbd::load_urdf_file(&talos).unwrap();
    let gripper: Vec<(usize, f64)> = rbd::end_effector_joints(&full)
        .iter()
        .map(|&j| (j, full.home[j]))
        .collect();
    let home = rbd::lock_joints(&full, &gripper).unwrap().home;
    let moved: Vec<usize> = (0..model.nv())
        .filter(|&j| model.home[j] != home[j])
        .collect();
    assert_eq!(moved.len(), 1, "{warning}");
    let j = moved[0];
    let limits = &model.joints[j].limits;
    assert!(model.home[j] > limits.lower && model.home[j] < limits.upper);
    assert!(warning.contains(&model.joints[j].name), "{warning}");
    let q = nalgebra::DVector::from_vec(model.home.clone());
    let rows: Vec<usize> = (0..6).collect();
    let c = sim::task_conditioning(&model, model.tip_frame(), &rows, &q);
    assert!(c >= sim::WELL_CONDITIONED_REST, "{c}");
    // A home the user gives is kept, singular or not; a well-conditioned home is not moved.
    let mut given = default.clone();
    given.home_deg = Some(full.home.iter().map(|q| q.to_degrees()).collect());
    let kept = given.load().unwrap();
    assert_eq!(kept.home, home);
    assert!(sim::nonsingular_rest(&kept).is_some());
    assert!(kept
        .warnings
        .iter()
        .all(|w| !w.contains("home is singular")));
    let iiwa = RobotConfig {
        model: "iiwa7".into(),
        ..default
    };
    assert!(iiwa.load().unwrap().warnings.is_empty());
    // The trial runs from that rest without the singular warning.
    let cfg =
        TrialConfig::from_toml(&format!("duration = 0.2\n[robot]\nmodel = \"{talos}\"\n")).unwrap();
    let r = run_trial(&cfg, &mut |_| {}).unwrap().summary;
    assert!(
        r.head.warnings.iter().all(|w| !w.contains("singular")),
        "{:?}",
        r.head.warnings
    );
}
