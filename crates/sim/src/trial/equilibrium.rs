//! A start at rest (`start = "equilibrium"`): the arm, and a handle if there is one, where the
//! controller's torque, the environment and gravity balance with the target held at its pose
//! at t = 0.

use crate::environment::{Environment, PlanarHandle};
use crate::simulator::{end_effector, Simulator};
use control::Controller;
use nalgebra::{DVector, Vector2};

/// (q, s) at rest where the controller's torque (through the torque-sensor offset and seen
/// through the elastic joints' deflection), the environment and gravity balance with the
/// target at its pose at t = 0 (and, on a handle's constraint, the handle is in equilibrium on
/// the circle); `handle` is the simulator's environment where it is a handle.
///
/// Found by continuation from q₀, each step solved by damped Newton on the static residual with
/// a finite-difference Jacobian: first the target moves from the frame's pose at q₀ to its pose
/// at φ = 0 with the constraint off (the handle follows the end-effector), then the constraint
/// stiffness ramps up from zero. Going straight to the end would start 0.1 m and 22° away,
/// where the torques saturate, and could settle the handle on the wrong side of the circle.
/// Another environment is taken as it is through the target's continuation.
pub fn equilibrium(
    sim: &mut Simulator,
    controller: &mut Controller,
    handle: Option<&PlanarHandle>,
) -> Result<(DVector<f64>, Vec<f64>), String> {
    let constrained = handle.is_some_and(|h| h.params.constrained);
    let n = sim.q.len();
    let model = sim.plant.model.clone();
    let mut data = rbd::Data::new(&model);
    let offset = sim.plant.joint_offset.clone();
    let sensor = sim.plant.torque_sensor_offset.clone();
    let compliance = sim.plant.joint_compliance.clone();
    let frame = sim.frame;
    let original = controller.target.clone();
    let goal = original.at(0.0);
    let start = rbd::frame_pose_at(
        controller.model(),
        controller.task.frame,
        &(&sim.q + &offset),
    );
    let turn = control::rotation_vector(&(goal.orientation * start.rotation.transpose()));
    let axis = turn.try_normalize(0.0).unwrap_or(nalgebra::Vector3::z());
    // (target fraction, constraint fraction) per continuation step.
    let steps = 40;
    let mut stages: Vec<(f64, f64)> = (1..=steps)
        .map(|k| (k as f64 / steps as f64, 0.0))
        .collect();
    if constrained {
        stages.extend((1..=steps).map(|k| (1.0, k as f64 / steps as f64)));
    }
    let mut q = sim.q.clone();
    let mut at = Vector2::zeros();
    let other: &dyn Environment = &*sim.env;
    let len = other.state_len();
    let mut norm = f64::INFINITY;
    for &(l, mu) in &stages {
        let with_handle = mu > 0.0;
        let dim = n + if with_handle { 2 } else { 0 };
        let rot = rbd::spatial::axis_angle_to_matrix(&axis, turn.norm() * l) * start.rotation;
        controller.target = control::TargetSource::Fixed(control::Target::fixed(
            start.translation * (1.0 - l) + goal.position * l,
            rot,
        ));
        let env_l = handle.map(|h| {
            let mut e = h.clone();
            e.params.constrained = with_handle;
            e.params.constraint_stiffness = h.params.constraint_stiffness * mu;
            e.params.constraint_damping = h.params.constraint_damping * mu;
            e
        });
        let env: &dyn Environment = match &env_l {
            Some(h) => h,
            None => other,
        };
        if let (true, Some(h)) = (with_handle, handle) {
            if mu == stages.iter().find(|s| s.1 > 0.0).map_or(0.0, |s| s.1) {
                // The constraint switches on with the handle where the end-effector left it.
                let ee = end_effector(&model, &mut data, frame, &q, &DVector::zeros(n));
                at = Vector2::new(ee.position.x - h.center.x, ee.position.y - h.center.y);
            }
        }
        let mut residual = |z: &DVector<f64>, controller: &mut Controller| -> DVector<f64> {
            let q = z.rows(0, n).clone_owned();
            let zero = DVector::zeros(n);
            let ee = end_effector(&model, &mut data, frame, &q, &zero);
            let mut s = vec![0.0; len];
            env.initial_state(&ee, &mut s);
            if with_handle {
                s[0] = z[n];
                s[1] = z[n + 1];
            }
            let mut ds = vec![0.0; len];
            let w = env.evaluate(&ee, &s, &mut ds);
            let jac = data.jacobian.clone();
            let g = rbd::gravity(&model, &mut data, &q).clone();
            let ext = DVector::from_fn(n, |j, _| {
                jac[(0, j)] * w.force.x + jac[(1, j)] * w.force.y + jac[(2, j)] * w.force.z
            });
            // At rest the joints transmit τ_J = g − τ_ext, which the encoders see as τ_J / K_J.
            let measured = &q + &offset + (&g - &ext).component_mul(&compliance);
            controller.reset();
            let _ = controller.step(&measured, &zero, 0.0);
            let mut r = DVector::zeros(dim);
            for j in 0..n {
                r[j] = controller.command().tau[j] - sensor[j] + ext[j] - g[j];
            }
            if let (true, Some(h)) = (with_handle, handle) {
                r[n] = ds[2] * h.params.mass;
                r[n + 1] = ds[3] * h.params.mass;
            }
            r
        };
        let mut z = DVector::zeros(dim);
        z.rows_mut(0, n).copy_from(&q);
        if with_handle {
            z[n] = at.x;
            z[n + 1] = at.y;
        }
        let last = l == 1.0 && (mu == 1.0 || !constrained);
        let tol = if last { 1e-10 } else { 1e-6 };
        let solved = rbd::damped_newton(&mut |z| residual(z, controller), z, tol, 50, 1e-4);
        let z = match solved {
            Ok((z, r)) => {
                norm = r;
                z
            }
            Err(r) => {
                controller.target = original;
                return Err(format!("singular static Jacobian (residual {r:.3e})"));
            }
        };
        q = z.rows(0, n).clone_owned();
        if with_handle {
            at = Vector2::new(z[n], z[n + 1]);
        }
    }
    controller.target = original;
    controller.reset();
    if norm > 1e-7 {
        return Err(format!("Newton stalled with residual {norm:.3e}"));
    }
    sim.q.copy_from(&q);
    sim.qd.fill(0.0);
    let ee = sim.end_effector();
    let mut s = vec![0.0; sim.s.len()];
    sim.env.initial_state(&ee, &mut s);
    if constrained {
        s[0] = at.x;
        s[1] = at.y;
    }
    Ok((q, s))
}
