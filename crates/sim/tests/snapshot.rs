//! What the plant shows of its state is computed at that state: after every integrator's
//! period, and after the state was set from outside, the snapshot (task frame, wrench,
//! energies) and the frame's pose equal those of a fresh workspace, bit for bit, though the
//! simulator reuses the kinematics its last evaluation left.

use nalgebra::{DVector, Vector3};
use sim::*;

/// The iiwa7 on a stiff spring 2 cm below its tool, swinging.
fn sprung() -> Simulator {
    let nominal = rbd::builtin::iiwa7(0.06);
    let plant = Plant::new(&nominal, &PlantParams::hardware(&nominal), 1, 0);
    let frame = plant.model.frame_id("tool").unwrap();
    let q = rbd::builtin::iiwa7_home();
    let mut data = rbd::Data::new(&plant.model);
    rbd::forward_kinematics(&plant.model, &mut data, &q);
    let anchor = rbd::frame_pose(&plant.model, &data, frame).translation - 0.02 * Vector3::z();
    let mut s = Simulator::new(
        plant,
        Box::new(Spring::fixed(anchor, 3e3, 10.0)),
        frame,
        0.0025,
        &q,
        0,
    );
    s.qd.copy_from(&DVector::from_vec(vec![
        0.3, -0.2, 0.4, 0.1, -0.5, 0.6, -0.8,
    ]));
    s
}

/// The snapshot and pose as a fresh workspace computes them at `s`'s state.
fn fresh(s: &Simulator) -> (Snapshot, rbd::Pose) {
    let model = &s.plant.model;
    let mut data = rbd::Data::new(model);
    let ee = end_effector(model, &mut data, s.frame, &s.q, &s.qd);
    let pose = rbd::frame_pose(model, &data, s.frame);
    let mut ds = vec![0.0; s.s.len()];
    let wrench = s.env.evaluate(&ee, &s.s, &mut ds);
    let kinetic_j = rbd::kinetic_energy(model, &mut data, &s.q, &s.qd);
    let gravity = rbd::potential_energy(model, &mut data, &s.q);
    let snap = Snapshot {
        ee,
        wrench,
        kinetic_j,
        rest_j: gravity + s.env.energy(&ee, &s.s),
    };
    (snap, pose)
}

#[test]
fn the_snapshot_is_of_the_state_after_any_period_and_any_outside_change() {
    for integrator in [
        Integrator::Dopri5 { tolerance: 3e-5 },
        Integrator::Rk4,
        Integrator::Rosenbrock { tolerance: 1e-4 },
    ] {
        let mut s = sprung();
        s.integrator = integrator;
        for k in 0..40 {
            s.advance(0.005).unwrap();
            if k % 10 == 3 {
                // From outside: a new q and q̇ between periods.
                s.q[2] += 0.01;
                s.qd[4] -= 0.1;
            }
            let (want, pose) = fresh(&s);
            assert_eq!(s.snapshot(), want, "{integrator:?}, period {k}");
            assert_eq!(s.frame_pose(), pose, "{integrator:?}, period {k}");
            assert_eq!(s.wrench(), want.wrench, "{integrator:?}, period {k}");
        }
        assert!(s.snapshot().wrench.force.norm() > 1.0, "the spring pulls");
    }
}
