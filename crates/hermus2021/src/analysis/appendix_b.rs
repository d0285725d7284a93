//! Appendix B: the planar 3R arm under superposition (23a/b), 0D nullspace (task x, y, θ) vs
//! 1D (task x, y), tracking y₀ = 0.5 cos(2πt/35 s) at x₀ = 0.75 m, gains of Table IV.

use control::{JointImpedance, Target, TaskImpedance};
use nalgebra::{DVector, Matrix3, Vector3, Vector6};
use rbd::{Data, Directions, Reference};
use serde::Serialize;

/// The chosen q₀ (Fig. 9 draws it; the paper gives no numbers) [deg].
pub const Q0_DEG: [f64; 3] = [0.0, 45.0, 45.0];
/// Cycle period [s].
pub const PERIOD: f64 = 35.0;

/// One run's result.
#[derive(Clone, Debug, Serialize)]
pub struct PlanarRun {
    /// "0D" or "1D".
    pub nullspace: String,
    /// RMSE of x over the cycle [m].
    pub rmse_x: f64,
    /// The rest pose q₀ [deg].
    pub q0_deg: [f64; 3],
    /// The end-effector path (x, y), every 50 ms.
    pub path: Vec<(f64, f64)>,
}

/// Both runs, with `q0_deg` the rest pose.
pub fn run(q0_deg: [f64; 3]) -> Vec<PlanarRun> {
    [
        (Directions::from_rows(&[0, 1, 5]).expect("rows"), "0D"),
        (Directions::from_rows(&[0, 1]).expect("rows"), "1D"),
    ]
    .into_iter()
    .map(|(dirs, name)| simulate(dirs, name, q0_deg))
    .collect()
}

fn simulate(directions: Directions, name: &str, q0_deg: [f64; 3]) -> PlanarRun {
    let model = rbd::builtin::planar3r();
    let mut data = Data::new(&model);
    let tip = model.frame_id("tip").expect("planar3r has a tip");
    let q0 = DVector::from_iterator(3, q0_deg.iter().map(|d| d.to_radians()));
    let (kx, kt, kq) = (500.0, 10.0, 5.0);
    let task = TaskImpedance {
        frame: tip,
        directions,
        stiffness: Vector6::new(kx, kx, 0.0, 0.0, 0.0, kt),
        damping: Vector6::new(0.1 * kx, 0.1 * kx, 0.0, 0.0, 0.0, 0.1 * kt),
        track_target_velocity: false,
    };
    let joint = JointImpedance {
        stiffness: DVector::from_element(3, kq),
        damping: DVector::from_element(3, 0.1 * kq),
        rest: q0.clone(),
        avoidance: None,
    };
    let target = |t: f64| {
        Target::fixed(
            Vector3::new(
                0.75,
                0.5 * (2.0 * std::f64::consts::PI * t / PERIOD).cos(),
                0.0,
            ),
            Matrix3::identity(),
        )
    };
    let mut q = q0;
    let mut qd = DVector::zeros(3);
    let (mut tau, mut tq) = (DVector::zeros(3), DVector::zeros(3));
    let dt = 1e-3;
    let mut accel =
        |q: &DVector<f64>, qd: &DVector<f64>, t: f64, data: &mut Data| -> DVector<f64> {
            let pose = rbd::compute_frame_jacobian(&model, data, q, tip, Reference::Base);
            let jac = data.jacobian.clone();
            task.torque(&jac, &pose, qd, &target(t.max(0.0)), &mut tau);
            joint.torque(q, qd, &mut tq);
            rbd::aba(&model, data, q, qd, &(&tau + &tq)).clone()
        };
    // Start at rest at the static equilibrium with the target held at t = 0: settle for 20 s.
    let (mut sum, mut count, mut path) = (0.0, 0usize, Vec::new());
    let settle = (20.0 / dt) as i64;
    for k in -settle..=(PERIOD / dt) as i64 {
        let t = k as f64 * dt;
        if k >= 0 {
            rbd::forward_kinematics(&model, &mut data, &q);
            let p = rbd::frame_pose(&model, &data, tip).translation;
            sum += (p.x - 0.75).powi(2);
            count += 1;
            if k % 50 == 0 {
                path.push((p.x, p.y));
            }
        }
        // RK4
        let a1 = accel(&q, &qd, t, &mut data);
        let (q2, v2) = (&q + &qd * (dt / 2.0), &qd + &a1 * (dt / 2.0));
        let a2 = accel(&q2, &v2, t + dt / 2.0, &mut data);
        let (q3, v3) = (&q + &v2 * (dt / 2.0), &qd + &a2 * (dt / 2.0));
        let a3 = accel(&q3, &v3, t + dt / 2.0, &mut data);
        let (q4, v4) = (&q + &v3 * dt, &qd + &a3 * dt);
        let a4 = accel(&q4, &v4, t + dt, &mut data);
        q += (&qd + &v2 * 2.0 + &v3 * 2.0 + &v4) * (dt / 6.0);
        qd += (&a1 + &a2 * 2.0 + &a3 * 2.0 + &a4) * (dt / 6.0);
    }
    PlanarRun {
        nullspace: name.into(),
        q0_deg,
        rmse_x: (sum / count as f64).sqrt(),
        path,
    }
}
