//! The integrator and the plant: energy conservation, agreement with MuJoCo, every imperfection
//! switchable alone.

use nalgebra::DVector;
use serde_json::Value;
use sim::*;

fn free_arm(q: &DVector<f64>, qd: &DVector<f64>, armature: Option<&[f64]>) -> Simulator {
    let nominal = rbd::builtin::iiwa7(0.06);
    let mut params = PlantParams::ideal(&nominal);
    if let Some(a) = armature {
        params.rotor_inertia = a.to_vec();
        params.rotor_fraction = 1.0;
    }
    let plant = Plant::new(&nominal, &params, 0, 0);
    let frame = plant.model.frame_id("tool").unwrap();
    let mut s = Simulator::new(plant, Box::new(FreeSpace), frame, 0.001, q, 0);
    s.qd.copy_from(qd);
    // No joint limits: a free swing passes through them.
    s.plant.stops = sim::JointStops::none(7);
    s
}

fn mujoco_fixture() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/sim/mujoco_free_swing.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// The iiwa7 with the MuJoCo fixture's armature (3 % of its reflected rotor inertia).
#[test]
fn unforced_undamped_arm_conserves_energy_over_80_s() {
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_vec(vec![0.3, -0.2, 0.4, 0.1, -0.5, 0.6, -0.8]);
    let armature = mujoco_fixture()["armature"].clone();
    let armature: Vec<f64> = serde_json::from_value(armature).unwrap();
    let mut s = free_arm(&q, &qd, Some(&armature));
    let e0 = s.energy();
    let mut worst: f64 = 0.0;
    for k in 0..80_000 {
        s.step().unwrap();
        if k % 100 == 0 {
            worst = worst.max((s.energy() - e0).abs());
        }
    }
    worst = worst.max((s.energy() - e0).abs());
    eprintln!("RK4 1 ms, 80 s: E0 = {e0:.6} J, max |ΔE| = {worst:.3e} J");
    // RK4 at 1 ms: measured 1.05e-5 J over 80 s; the bound leaves a margin of 3.
    assert!(worst < 3e-5, "|ΔE| = {worst:e} J");
}

/// The trial's integrations on the same swing, a control period (5 ms) at a time: the default
/// Dormand–Prince at its tolerance and RK4 at the default largest step. MuJoCo's RK4 at 1 ms
/// drifts by 1.2e-3 J here (BENCHMARKS.md).
#[test]
fn the_trial_integrators_conserve_energy_over_80_s() {
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_vec(vec![0.3, -0.2, 0.4, 0.1, -0.5, 0.6, -0.8]);
    let armature: Vec<f64> = serde_json::from_value(mujoco_fixture()["armature"].clone()).unwrap();
    for (integrator, bound) in [
        (
            Integrator::Dopri5 {
                tolerance: DEFAULT_TOLERANCE,
            },
            // Measured 2.0e-6 J (1.5e-6 J at 1e-5).
            5e-6,
        ),
        // Measured 1.1e-4 J: still under MuJoCo's RK4 at 1 ms.
        (Integrator::Rk4, 1e-3),
        // Largest step a whole period, as the crank's ideal plant runs it: with nothing stiff
        // here it is an order-3 method that dissipates, measured 0.15 J of 88 (8.4e-2 J at a
        // tolerance of 1e-5, 5.2e-3 J at 1e-6): the price of its one step a period, paid
        // where a coupling's damping dissipates far more (BENCHMARKS.md).
        (
            Integrator::Rosenbrock {
                tolerance: ROSENBROCK_TOLERANCE,
            },
            0.3,
        ),
    ] {
        let mut s = free_arm(&q, &qd, Some(&armature));
        s.dt = if matches!(integrator, Integrator::Rosenbrock { .. }) {
            0.005
        } else {
            DEFAULT_STEP
        };
        s.integrator = integrator;
        let e0 = s.energy();
        let mut worst: f64 = 0.0;
        for _ in 0..16_000 {
            s.advance(0.005).unwrap();
            worst = worst.max((s.energy() - e0).abs());
        }
        eprintln!(
            "{integrator:?}, largest step {} s, 80 s: max |ΔE| = {worst:.3e} J, {:?}",
            s.dt, s.stats
        );
        assert!(worst < bound, "{integrator:?}: |ΔE| = {worst:e} J");
        assert!((s.t - 80.0).abs() < 1e-9, "t = {}", s.t);
    }
}

#[test]
fn free_swing_matches_mujoco() {
    let fx = mujoco_fixture();
    let v = |x: &Value| {
        DVector::from_iterator(7, x.as_array().unwrap().iter().map(|a| a.as_f64().unwrap()))
    };
    let armature = v(&fx["armature"]);
    let mut s = free_arm(&v(&fx["q0"]), &v(&fx["qd0"]), Some(armature.as_slice()));
    assert_eq!(s.plant.model.armature, v(&fx["armature"]).as_slice());
    let mut worst: f64 = 0.0;
    for (k, sample) in fx["samples"].as_array().unwrap().iter().enumerate() {
        let err = (&s.q - v(&sample["q"])).abs().max();
        worst = worst.max(err);
        // Same model, same integrator and step: the two agree to round-off growing along the
        // chaotic swing; measured 2e-10 rad after 3 s.
        assert!(err < 1e-7, "t = {} s: |Δq| = {err:e} rad", sample["t"]);
        if k + 1 < fx["samples"].as_array().unwrap().len() {
            for _ in 0..10 {
                s.step().unwrap();
            }
        }
    }
    eprintln!("worst |Δq| vs MuJoCo over 3 s: {worst:e} rad");
}

#[test]
fn every_imperfection_switches_off_alone() {
    let nominal = rbd::builtin::iiwa7(0.06);
    let mut p = PlantParams::hardware(&nominal);
    p.joint_offset_std = 0.0;
    let plant = Plant::new(&nominal, &p, 3, 0);
    assert!(plant.joint_offset.iter().all(|x| *x == 0.0));
    assert_ne!(plant.model.inertias, nominal.inertias);
    let mut p = PlantParams::hardware(&nominal);
    p.mass_rel_std = 0.0;
    p.com_std = 0.0;
    let plant = Plant::new(&nominal, &p, 3, 0);
    assert_eq!(plant.model.inertias, nominal.inertias);
    assert!(
        plant.nominal.armature.iter().all(|a| *a == 0.0),
        "the hardware controller does not know the rotor"
    );
    let ideal = Plant::new(&nominal, &PlantParams::ideal(&nominal), 3, 0);
    assert_eq!(ideal.model.inertias, nominal.inertias);
    assert_eq!(ideal.nominal.armature, ideal.model.armature);
}

#[test]
fn inertia_error_changes_only_the_shape_of_the_links() {
    // plant.inertia_rel_std scales each link's rotational inertia about its CoM from a stream
    // of its own: masses, CoMs, link lengths and joint offsets are the robot's as without it.
    let nominal = rbd::builtin::iiwa7(0.06);
    let base = PlantParams::hardware(&nominal);
    let mut p = base.clone();
    p.inertia_rel_std = 0.2;
    p.validate(7).unwrap();
    let (a, b) = (
        Plant::new(&nominal, &base, 3, 0),
        Plant::new(&nominal, &p, 3, 0),
    );
    assert_eq!(a.joint_offset, b.joint_offset);
    for (j, (x, y)) in a.model.inertias.iter().zip(&b.model.inertias).enumerate() {
        assert_eq!((x.mass, x.com), (y.mass, y.com), "link {j}");
        if x.mass > 0.0 {
            // A positive scalar factor: the same principal axes, still a physical inertia.
            let r = y.inertia_com[(0, 0)] / x.inertia_com[(0, 0)];
            assert!(r > 0.0 && r != 1.0, "link {j}: ratio {r}");
            assert!((y.inertia_com - x.inertia_com * r).norm() < 1e-12 * x.inertia_com.norm());
        }
    }
    for (x, y) in a.model.joints.iter().zip(&b.model.joints) {
        assert_eq!(x.placement, y.placement);
    }
    // The same σ ξ at twice the std: the error grows linearly with it.
    p.inertia_rel_std = 0.1;
    let c = Plant::new(&nominal, &p, 3, 0);
    for ((x, y), z) in a
        .model
        .inertias
        .iter()
        .zip(&b.model.inertias)
        .zip(&c.model.inertias)
    {
        if x.mass > 0.0 {
            let (rb, rc) = (
                y.inertia_com[(0, 0)] / x.inertia_com[(0, 0)] - 1.0,
                z.inertia_com[(0, 0)] / x.inertia_com[(0, 0)] - 1.0,
            );
            if rb > -0.9 {
                assert!((rb - 2.0 * rc).abs() < 1e-12, "{rb} vs 2 × {rc}");
            }
        }
    }
    p.inertia_rel_std = 0.6;
    assert!(p
        .validate(7)
        .unwrap_err()
        .contains("plant.inertia_rel_std = 0.6"));
}

#[test]
fn hardware_imperfections_are_sized_from_the_arm() {
    // Two arms of very different size get friction and elasticity in proportion to their
    // effort limits, not one arm's numbers.
    let big = rbd::builtin::iiwa7(0.06);
    let small = rbd::builtin::planar3r();
    let pb = PlantParams::hardware(&big);
    let ps = PlantParams::hardware(&small);
    assert_eq!(pb.coulomb.len(), 7);
    assert_eq!(ps.coulomb.len(), 3);
    pb.validate(7).unwrap();
    ps.validate(3).unwrap();
    for (p, m) in [(&pb, &big), (&ps, &small)] {
        // planar3r gives no effort limits: 2 max |g(home)| or 10 N·m stands in.
        let e = m.effort_limits().map(|e| {
            if e.is_finite() {
                e
            } else {
                p.coulomb[0] / 0.005
            }
        });
        for j in 0..m.nv() {
            let ratio = p.coulomb[j] / e[j];
            assert!((ratio - 0.005).abs() < 0.0001, "joint {j}: {ratio}");
            assert!(p.joint_stiffness[j] > 10.0 * e[j]);
            assert!(p.rotor_inertia[j] > 0.0);
        }
    }
    // A tiny arm (a 1 kg, 30-joint chain whose distal joints are limited to 0.01 N·m) still
    // gets a plant that validates.
    let urdf = rbd::builtin::spatial_chain_urdf(30).replace("effort=\"100\"", "effort=\"0.01\"");
    let tiny = rbd::load_urdf_str(&urdf, "tiny").unwrap();
    PlantParams::hardware(&tiny).validate(30).unwrap();
}

#[test]
fn an_ideal_torque_source_applies_a_new_command_from_the_periods_start() {
    // T = 0: the period's trajectory depends on its command only, not on the one before it
    // (at the period's first stage too: the right-hand limit of the step in the command).
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_element(7, 0.1);
    let run = |previous: f64, integrator: Integrator| {
        let mut s = free_arm(&q, &qd, None);
        s.integrator = integrator;
        s.tau_command.fill(previous);
        s.settle_actuators();
        s.tau_command.fill(2.0);
        s.advance(0.005).unwrap();
        (s.q.clone(), s.qd.clone())
    };
    for integrator in [
        Integrator::Rk4,
        Integrator::Dopri5 {
            tolerance: DEFAULT_TOLERANCE,
        },
        Integrator::Rosenbrock {
            tolerance: ROSENBROCK_TOLERANCE,
        },
    ] {
        assert_eq!(
            run(0.0, integrator),
            run(-5.0, integrator),
            "{integrator:?}"
        );
    }
}

#[test]
fn the_divergence_bound_is_derived_from_the_model() {
    // ½ λ̄ Σ (2 q̇̄)², λ̄ ≥ λ_max(M): above what the arm holds at twice its velocity limits.
    let model = rbd::builtin::iiwa7(0.06);
    let bound = kinetic_energy_bound(&model);
    let lambda = rbd::inertia_bound(&model);
    let v2: f64 = model
        .joints
        .iter()
        .map(|j| (2.0 * j.limits.velocity).powi(2))
        .sum();
    assert_eq!(bound, 0.5 * lambda * v2);
    // Every joint at its velocity limit, in the worst direction: still below the bound.
    let mut data = rbd::Data::new(&model);
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_fn(7, |j, _| model.joints[j].limits.velocity);
    let at_limits = rbd::kinetic_energy(&model, &mut data, &q, &qd);
    assert!(
        at_limits < bound / 4.0,
        "{at_limits} J at the limits, bound {bound} J"
    );
    let s = free_arm(&q, &qd, None);
    assert_eq!(s.max_kinetic_energy, kinetic_energy_bound(&s.plant.model));
    eprintln!("iiwa7: bound {bound:.1} J, {at_limits:.1} J at the velocity limits");
}
