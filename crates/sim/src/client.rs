//! The robot-side client between the controller and the robot, as a FRI client does it
//! ([`ClientConfig`]): joint velocity by finite difference, a filter and one period of delay of
//! the command. Preallocated: it allocates nothing per step.

use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// What the robot-side client does with the measurements and the command, as a real client can
/// (e.g. explicit-robotics/Explicit-FRI, `Client_Applications/*/src/MyLBRClient.cpp`, on a KUKA
/// iiwa). Every option is off by default.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClientConfig {
    /// q̇ by backward difference of the measured positions over one control period, instead of
    /// the velocity sensor (MyLBRClient: `dq = (q − q_old) / dt`).
    pub finite_difference_velocity: bool,
    /// Send Σᵢ wᵢ τₖ₋ᵢ, the weights of the commands newest first (1 to 100 of them,
    /// non-negative, summing to 1); default `[1.0]` (off). A 3-sample mean is
    /// `[1/3, 1/3, 1/3]`. MyLBRClient means to send that, but shifts its history after
    /// overwriting it (`tau_previous = tau_motion; tau_prev_prev = tau_previous;`), so both
    /// past slots hold τₖ₋₁ and it sends (τₖ + 2 τₖ₋₁)/3: `[1/3, 2/3]`.
    pub torque_filter: Vec<f64>,
    /// Scale the last diagonal entry of the controller's M (MyLBRClient: 45; 1: off). Applied
    /// as armature on the last joint, exact for the last joint of a serial chain, whose M_nn
    /// does not depend on q.
    pub last_inertia_scale: f64,
}

impl Default for ClientConfig {
    fn default() -> Self {
        Self {
            finite_difference_velocity: false,
            torque_filter: vec![1.0],
            last_inertia_scale: 1.0,
        }
    }
}

impl ClientConfig {
    /// MyLBRClient's whole configuration: q̇ by finite difference, its filter
    /// ([`explicit_fri_filter`](Self::explicit_fri_filter)) and M_nn × 45.
    pub fn explicit_fri() -> Self {
        Self {
            finite_difference_velocity: true,
            torque_filter: Self::explicit_fri_filter(),
            last_inertia_scale: 45.0,
        }
    }

    /// The filter as MyLBRClient runs it: (τₖ + 2 τₖ₋₁)/3 ([`torque_filter`](Self::torque_filter)).
    pub fn explicit_fri_filter() -> Vec<f64> {
        vec![1.0 / 3.0, 2.0 / 3.0]
    }

    /// Checks the filter: 1 to 100 finite, non-negative weights summing to 1 (within 1e-9).
    pub fn validate(&self) -> Result<(), String> {
        let w = &self.torque_filter;
        let sum: f64 = w.iter().sum();
        if w.is_empty()
            || w.len() > 100
            || w.iter().any(|x| !(x.is_finite() && *x >= 0.0))
            || (sum - 1.0).abs() > 1e-9
        {
            return Err(format!(
                "client.torque_filter = {w:?}: must be 1 to 100 non-negative weights summing to 1 (newest first; [1.0] is off)"
            ));
        }
        Ok(())
    }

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
/// the command's filter and delay. Preallocated.
pub struct Client {
    finite_difference: bool,
    dt: f64,
    q_prev: DVector<f64>,
    weights: Vec<f64>,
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
            weights: cfg.torque_filter.clone(),
            window: vec![DVector::zeros(n); cfg.torque_filter.len().max(1)],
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

    /// The torque the robot receives at step k: the filtered commands, one period late if
    /// delayed (the current one at the start of a motion, from rest).
    pub fn send(&mut self, k: usize, tau: &DVector<f64>, out: &mut DVector<f64>) {
        let w = self.window.len();
        if k == 0 {
            self.window.iter_mut().for_each(|x| x.copy_from(tau));
        } else {
            self.window[k % w].copy_from(tau);
        }
        // Slot (k − i) mod w holds τₖ₋ᵢ.
        let filter = |out: &mut DVector<f64>, window: &[DVector<f64>], weights: &[f64]| {
            out.fill(0.0);
            for (i, wi) in weights.iter().enumerate() {
                out.axpy(*wi, &window[(k + w - i) % w], 1.0);
            }
        };
        if self.delay && k > 0 {
            out.copy_from(&self.delayed);
            filter(&mut self.delayed, &self.window, &self.weights);
        } else {
            filter(out, &self.window, &self.weights);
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
            torque_filter: vec![1.0 / 3.0; 3],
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
        // MyLBRClient's filter as it runs: (τₖ + 2 τₖ₋₁)/3, here undelayed.
        let cfg = ClientConfig {
            torque_filter: ClientConfig::explicit_fri_filter(),
            ..ClientConfig::default()
        };
        let mut client = Client::new(&cfg, 1, 0, 0.005);
        let mut out = DVector::zeros(1);
        let sent: Vec<f64> = [3.0, 6.0, 0.0, 9.0]
            .iter()
            .enumerate()
            .map(|(k, t)| {
                client.send(k, &DVector::from_element(1, *t), &mut out);
                out[0]
            })
            .collect();
        for (got, want) in sent.iter().zip([3.0, 4.0, 4.0, 3.0]) {
            assert!((got - want).abs() < 1e-12, "{sent:?}");
        }
    }

    #[test]
    fn a_filter_that_is_not_a_weighted_mean_is_refused() {
        for w in [
            vec![],
            vec![0.5],
            vec![1.5, -0.5],
            vec![f64::NAN],
            vec![0.01; 101],
        ] {
            let cfg = ClientConfig {
                torque_filter: w.clone(),
                ..ClientConfig::default()
            };
            let e = cfg.validate().unwrap_err();
            assert!(e.contains("client.torque_filter"), "{w:?}: {e}");
        }
        assert!(ClientConfig::default().validate().is_ok());
        let fri = ClientConfig {
            torque_filter: ClientConfig::explicit_fri_filter(),
            ..ClientConfig::default()
        };
        assert!(fri.validate().is_ok());
    }
}
