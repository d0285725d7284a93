//! The robot-side client between the controller and the robot, as the authors' FRI client does
//! it ([`ClientConfig`]): joint velocity by finite difference, moving average and one period
//! of delay of the command. Preallocated: it allocates nothing per step.

use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// What the robot-side client does with the measurements and the command, as a real client can
/// (e.g. explicit-robotics/Explicit-FRI, `Client_Applications/*/src/MyLBRClient.cpp`, on a KUKA
/// iiwa). Every option is off by default.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClientConfig {
    /// q̇ by backward difference of the measured positions over one control period, instead of
    /// the velocity sensor (MyLBRClient: `dq = (q − q_old) / dt`).
    pub finite_difference_velocity: bool,
    /// Send the mean of the last k commanded torques (MyLBRClient: 3; 1: off).
    pub torque_average: usize,
    /// Scale the last diagonal entry of the controller's M (MyLBRClient: 45; 1: off). Applied
    /// as armature on the last joint, exact for the last joint of a serial chain, whose M_nn
    /// does not depend on q.
    pub last_inertia_scale: f64,
}

impl Default for ClientConfig {
    fn default() -> Self {
        Self {
            finite_difference_velocity: false,
            torque_average: 1,
            last_inertia_scale: 1.0,
        }
    }
}

impl ClientConfig {
    /// The controller's model as the client holds it: M_nn scaled by `last_inertia_scale`
    /// through the last joint's armature.
    pub fn controller_model(&self, model: &rbd::Model) -> rbd::Model {
        let mut m = model.clone();
        if self.last_inertia_scale != 1.0 {
            let n = m.nv();
            let mut data = rbd::Data::new(&m);
            let mnn = rbd::crba(&m, &mut data, &DVector::zeros(n))[(n - 1, n - 1)];
            m.armature[n - 1] += (self.last_inertia_scale - 1.0) * mnn;
        }
        m
    }
}

/// The robot-side client between the controller and the wire: velocity by finite difference,
/// moving average and delay of the command. Preallocated.
pub struct Client {
    finite_difference: bool,
    dt: f64,
    q_prev: DVector<f64>,
    window: Vec<DVector<f64>>,
    delay: bool,
    delayed: DVector<f64>,
}

impl Client {
    /// A client for `n` joints: `delay` control periods (0 or 1) of command delay, control
    /// period `dt` [s].
    pub fn new(cfg: &ClientConfig, n: usize, delay: usize, dt: f64) -> Self {
        Self {
            finite_difference: cfg.finite_difference_velocity,
            dt,
            q_prev: DVector::zeros(n),
            window: vec![DVector::zeros(n); cfg.torque_average.max(1)],
            delay: delay > 0,
            delayed: DVector::zeros(n),
        }
    }

    /// Replaces the measured q̇ by (q_k − q_{k−1}) / Δt (zero at the first step of a motion,
    /// which starts at rest).
    pub fn velocity(&mut self, k: usize, q: &DVector<f64>, qd: &mut DVector<f64>) {
        if !self.finite_difference {
            return;
        }
        for j in 0..q.len() {
            qd[j] = if k == 0 {
                0.0
            } else {
                (q[j] - self.q_prev[j]) / self.dt
            };
        }
        self.q_prev.copy_from(q);
    }

    /// The torque the robot receives at step k: the mean of the last commands, one period late
    /// if delayed (the current one at the start of a motion, from rest).
    pub fn send(&mut self, k: usize, tau: &DVector<f64>, out: &mut DVector<f64>) {
        let w = self.window.len();
        if k == 0 {
            self.window.iter_mut().for_each(|x| x.copy_from(tau));
        } else {
            self.window[k % w].copy_from(tau);
        }
        let avg = |out: &mut DVector<f64>, window: &[DVector<f64>]| {
            out.fill(0.0);
            for x in window {
                *out += x;
            }
            *out /= window.len() as f64;
        };
        if self.delay && k > 0 {
            out.copy_from(&self.delayed);
            avg(&mut self.delayed, &self.window);
        } else {
            avg(out, &self.window);
            self.delayed.copy_from(out);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[global_allocator]
    static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

    #[test]
    fn the_client_allocates_nothing_and_delays_by_one_period() {
        let cfg = ClientConfig {
            finite_difference_velocity: true,
            torque_average: 3,
            last_inertia_scale: 1.0,
        };
        let mut client = Client::new(&cfg, 7, 1, 0.005);
        let (mut q, mut qd, mut out) = (DVector::zeros(7), DVector::zeros(7), DVector::zeros(7));
        let mut tau = DVector::zeros(7);
        let before = alloc_counter::allocations();
        let mut sent = [0.0; 6];
        for (k, slot) in sent.iter_mut().enumerate() {
            q.fill(0.01 * k as f64);
            client.velocity(k, &q, &mut qd);
            tau.fill(k as f64);
            client.send(k, &tau, &mut out);
            *slot = out[0];
        }
        assert_eq!(alloc_counter::allocations() - before, 0);
        assert!((qd[3] - 2.0).abs() < 1e-12, "(0.05 − 0.04) / 0.005");
        // Step k sends the 3-sample mean of the commands up to k − 1.
        assert_eq!(sent[0], 0.0);
        assert_eq!(sent[1], 0.0);
        assert!((sent[2] - 1.0 / 3.0).abs() < 1e-12);
        assert!((sent[5] - 3.0).abs() < 1e-12, "mean of 2, 3, 4");
    }
}
