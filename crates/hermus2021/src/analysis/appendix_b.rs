//! Appendix B: the planar 3R arm under superposition (23a/b), 0D nullspace (task x, y, θ) vs
//! 1D (task x, y), tracking y₀ = 0.5 cos(2πt/35 s) at x₀ = 0.75 m, gains of Table IV.

use control::{JointImpedance, Target, TaskImpedance};
use nalgebra::{DVector, Matrix3, Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rayon::prelude::*;
use rbd::{Data, Directions, Reference};
use serde::Serialize;

/// The chosen q₀ (Fig. 9 draws it; the paper gives no numbers) [deg].
pub const Q0_DEG: [f64; 3] = [0.0, 45.0, 45.0];
/// Cycle period [s].
pub const PERIOD: f64 = 35.0;

/// How many random q₀ the sweep of finding 8 draws (ours; the issue asks for at least 200).
pub const SWEEP_COUNT: usize = 200;
/// The most a sweep may draw.
pub const MAX_SWEEP: usize = 100_000;

/// Finding 8 over q₀ drawn uniformly within the planar arm's joint limits (its joints are
/// continuous: each over the whole circle).
#[derive(Clone, Debug, Serialize)]
pub struct Q0Sweep {
    /// The seed of the draw.
    pub seed: u64,
    /// Each q₀ [deg] and its RMSE_x(0D) / RMSE_x(1D).
    pub ratios: Vec<([f64; 3], f64)>,
}

impl Q0Sweep {
    /// Draws `count` q₀ (at most [`MAX_SWEEP`]) with `seed` and runs both nullspaces at each,
    /// in parallel.
    pub fn run(count: usize, seed: u64) -> Result<Self, String> {
        if count == 0 || count > MAX_SWEEP {
            return Err(format!("{count} q₀: the sweep draws 1 to {MAX_SWEEP}"));
        }
        let model = rbd::builtin::planar3r();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let q0s: Vec<[f64; 3]> = (0..count)
            .map(|_| {
                std::array::from_fn(|j| {
                    // The planar arm's joints are continuous: no limit but the circle.
                    let l = &model.joints[j].limits;
                    let pi = std::f64::consts::PI;
                    let (lo, hi) = (l.lower.max(-pi), l.upper.min(pi));
                    rng.random_range(lo..hi).to_degrees()
                })
            })
            .collect();
        let ratios = q0s
            .par_iter()
            .map(|q0| {
                let r = run(*q0);
                (*q0, r[0].rmse_x / r[1].rmse_x)
            })
            .collect();
        Ok(Self { seed, ratios })
    }

    /// The share of q₀ whose ratio exceeds `x`.
    pub fn share_above(&self, x: f64) -> f64 {
        let n = self.ratios.iter().filter(|(_, r)| *r > x).count();
        n as f64 / self.ratios.len() as f64
    }

    /// The median ratio.
    pub fn median(&self) -> f64 {
        let mut r: Vec<f64> = self.ratios.iter().map(|x| x.1).collect();
        r.sort_by(f64::total_cmp);
        r[r.len() / 2]
    }
}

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
    let z = || DVector::<f64>::zeros(3);
    let (mut tau, mut tq) = (z(), z());
    let dt = 1e-3;
    // q̈ at (q, q̇, t) into `out`; every buffer preallocated (the q₀ sweep runs this 10⁸ times).
    let mut accel =
        |q: &DVector<f64>, qd: &DVector<f64>, t: f64, data: &mut Data, out: &mut DVector<f64>| {
            let pose = rbd::compute_frame_jacobian(&model, data, q, tip, Reference::Base);
            task.torque(&data.jacobian, &pose, qd, &target(t.max(0.0)), &mut tau);
            joint.torque(q, qd, &mut tq);
            tau += &tq;
            out.copy_from(rbd::aba(&model, data, q, qd, &tau));
        };
    let (mut a1, mut a2, mut a3, mut a4) = (z(), z(), z(), z());
    let (mut q2, mut v2, mut q3, mut v3, mut q4, mut v4) = (z(), z(), z(), z(), z(), z());
    let mut sum_v = z();
    // Start at rest at the static equilibrium with the target held at t = 0: settle for 20 s.
    let (mut sum, mut count, mut path) = (0.0, 0usize, Vec::new());
    let settle = (20.0 / dt) as i64;
    // x + h y, in place, as `&x + &y * h` rounds.
    let step = |out: &mut DVector<f64>, x: &DVector<f64>, y: &DVector<f64>, h: f64| {
        for j in 0..3 {
            out[j] = x[j] + y[j] * h;
        }
    };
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
        accel(&q, &qd, t, &mut data, &mut a1);
        step(&mut q2, &q, &qd, dt / 2.0);
        step(&mut v2, &qd, &a1, dt / 2.0);
        accel(&q2, &v2, t + dt / 2.0, &mut data, &mut a2);
        step(&mut q3, &q, &v2, dt / 2.0);
        step(&mut v3, &qd, &a2, dt / 2.0);
        accel(&q3, &v3, t + dt / 2.0, &mut data, &mut a3);
        step(&mut q4, &q, &v3, dt);
        step(&mut v4, &qd, &a3, dt);
        accel(&q4, &v4, t + dt, &mut data, &mut a4);
        for j in 0..3 {
            sum_v[j] = qd[j] + v2[j] * 2.0 + v3[j] * 2.0 + v4[j];
        }
        q.axpy(dt / 6.0, &sum_v, 1.0);
        for j in 0..3 {
            sum_v[j] = a1[j] + a2[j] * 2.0 + a3[j] * 2.0 + a4[j];
        }
        qd.axpy(dt / 6.0, &sum_v, 1.0);
    }
    PlanarRun {
        nullspace: name.into(),
        q0_deg,
        rmse_x: (sum / count as f64).sqrt(),
        path,
    }
}
