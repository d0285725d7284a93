//! The crank trial in the simulator: the paper's basic effects in the ideal plant, the static
//! force, determinism, divergence reporting.

use hermus2021::experiment::crank::Revolutions;
use hermus2021::experiment::crank::*;
use nalgebra::DVector;
use sim::{HandleParams, PlanarHandle, Plant, PlantKind, Simulator};

fn condition(
    w: &str,
    nullspace: Nullspace,
    constrained: bool,
    plant: PlantKind,
    seed: u64,
) -> Condition {
    Condition {
        weighting: w.parse().unwrap(),
        nullspace,
        controller: ControllerKind::Standard,
        constrained,
        plant,
        seed,
        replicate: 0,
    }
}

fn run(c: Condition) -> TrialResult {
    let mut cfg = c.job();
    cfg.config.record_every = 20;
    run_trial(&cfg, &mut |_| {}).unwrap()
}

#[test]
fn projection_removes_the_task_conflict_that_superposition_shows() {
    // Ideal plant, 13 s/rev, unconstrained, 1D nullspace.
    let proj = run(condition("I", Nullspace::OneD, false, PlantKind::Ideal, 1)).summary;
    let sup = run(condition("0", Nullspace::OneD, false, PlantKind::Ideal, 1)).summary;
    assert_eq!(proj.crank().rmse.len(), 4);
    // Projection: the residual comes from the handle's 2 kg and 2 N·s/m dragged around the
    // circle (measured 0.21 mm); superposition: the joint spring's quasi-static conflict
    // (docs/design.md §8: about 11.5 mm).
    assert!(
        proj.crank().rmse_mean < 0.5e-3,
        "projection RMSE {} m",
        proj.crank().rmse_mean
    );
    assert!(
        sup.crank().rmse_mean > 10e-3 && sup.crank().rmse_mean < 13e-3,
        "superposition RMSE {} m",
        sup.crank().rmse_mean
    );
    for w in ["M", "B", "K"] {
        let s = run(condition(w, Nullspace::OneD, false, PlantKind::Ideal, 1)).summary;
        assert!(
            s.crank().rmse_mean < 0.5e-3,
            "W={w}: {} m",
            s.crank().rmse_mean
        );
    }
}

#[test]
fn held_target_gives_the_expected_normal_force() {
    // The trial's start is the static equilibrium with the target held at φ = 0 (radius 0.1 m):
    // its first sample is that steady state.
    for w in ["I", "M"] {
        let r = run(condition(w, Nullspace::OneD, true, PlantKind::Ideal, 1));
        let first = &r.samples[0];
        let (_, f_n) = hermus2021::experiment::crank::handle_reading(first);
        let fe = r.summary.crank().f_expected_n.expect("constrained");
        assert!((fe - 20.930232558139537).abs() < 1e-9);
        // f_expected is the rigid-coupling value; the ideal coupling's 1e6 N/m adds a third
        // spring in series: 0.02 / (1/1800 + 1/2500 + 1/1e6) = 20.908 N, 0.1 % below it.
        let series = 0.02 / (1.0 / 1800.0 + 1.0 / 2500.0 + 1.0 / 1e6);
        assert!(
            (f_n - series).abs() < 1e-4 * series,
            "W={w}: f_n = {f_n} vs {series}"
        );
        assert!((f_n - fe).abs() < 0.002 * fe);
        assert!(first.qd.iter().all(|v| v.abs() < 1e-12), "starts at rest");
    }
}

#[test]
fn same_seed_same_result_other_seed_other_robot() {
    let a = run(condition(
        "I",
        Nullspace::OneD,
        true,
        PlantKind::Hardware,
        7,
    ));
    let b = run(condition(
        "I",
        Nullspace::OneD,
        true,
        PlantKind::Hardware,
        7,
    ));
    assert_eq!(a, b, "bit-identical");
    let nominal = rbd::builtin::iiwa7(0.06);
    let p7 = Plant::new(&nominal, &plant::hardware(), 7, 0);
    let p8 = Plant::new(&nominal, &plant::hardware(), 8, 0);
    assert_ne!(p7.joint_offset, p8.joint_offset);
    assert_ne!(p7.model.inertias, p8.model.inertias);
    assert_ne!(p7.model.joints[2].placement, p8.model.joints[2].placement);
    let c = run(condition(
        "I",
        Nullspace::OneD,
        true,
        PlantKind::Hardware,
        8,
    ));
    assert_ne!(a.summary.crank().rmse, c.summary.crank().rmse);
}

#[test]
fn a_diverging_trial_says_when_and_why_and_keeps_its_record() {
    let mut cfg = condition("I", Nullspace::OneD, false, PlantKind::Ideal, 1).job();
    // A fixed RK4 step far beyond its stability for the 1e6 N/m coupling.
    cfg.config.integrator = sim::IntegratorKind::Rk4;
    cfg.config.physics_dt = 0.005;
    match run_trial(&cfg, &mut |_| {}) {
        Err(TrialError::Diverged {
            reason, partial, ..
        }) => {
            let msg = reason.to_string();
            assert!(msg.contains("t = "), "{msg}");
            assert!(!partial.samples.is_empty());
        }
        other => panic!("expected a divergence, got {other:?}"),
    }
}

#[test]
fn held_target_force_is_steady_under_the_dynamics() {
    // The arm from q0, the target held at φ = 0 (radius 0.1 m), the constraint on, ideal plant,
    // W = I: after the transient the normal force settles at the series-spring value.
    let nominal = rbd::builtin::iiwa7(0.06);
    let plant = Plant::new(&nominal, &plant::ideal(), 0, 0);
    let mut controller = hermus2021::experiment::table2::preset("paper-1d")
        .unwrap()
        .build(&plant.nominal)
        .unwrap();
    let crank = match &controller.target {
        control::TargetSource::Trajectory(c) => c.clone(),
        _ => unreachable!(),
    };
    let center = match crank.path {
        control::Path::Circle { center, .. } => center,
        _ => unreachable!("the crank is a circle"),
    };
    controller.target = control::TargetSource::Fixed(crank.target(0.0));
    let mut params = HandleParams::ideal();
    params.constrained = true;
    let env = PlanarHandle { params, center };
    let frame = plant.model.frame_id("tool").unwrap();
    let q0 = hermus2021::experiment::table2::q0();
    let mut s = Simulator::new(plant, Box::new(env), frame, 0.001, &q0, 0);
    // The handle starts at the end-effector, at the centre: the transient carries both out.
    let (mut qm, mut qdm) = (DVector::zeros(7), DVector::zeros(7));
    let mut forces = Vec::new();
    for k in 0..2000 {
        s.measure_joints(&mut qm, &mut qdm);
        controller.step(&qm, &qdm, k as f64 * 0.005).unwrap();
        s.tau_command.copy_from(&controller.command().tau);
        for _ in 0..5 {
            s.step().unwrap();
        }
        if k >= 1600 {
            forces.push(s.reading().unwrap().normal_force.unwrap());
        }
    }
    let series = 0.02 / (1.0 / 1800.0 + 1.0 / 2500.0 + 1.0 / 1e6);
    let (lo, hi) = forces
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), f| {
            (a.min(*f), b.max(*f))
        });
    assert!(
        (lo - series).abs() < 0.01 * series && (hi - series).abs() < 0.01 * series,
        "f_n in [{lo}, {hi}] vs {series} N"
    );
}
