//! The integrators of [`Simulator`]: classic RK4 at a fixed step, and Dormand–Prince 5(4)
//! with error control (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4–5). Both hold the
//! command and the noise over a control period, so every step integrates a smooth right-hand
//! side; the adaptive one shortens its step only where the dynamics ask (a joint's friction
//! turning over near q̇ = 0 is the stiffest part of the hardware-like plant).

use super::{Divergence, Simulator};
use nalgebra::DVector;

/// The adaptive step's floor [s].
pub const MIN_STEP: f64 = 1e-9;

/// The most adaptive steps (accepted or not) in one control period, so that no input makes a
/// trial run without end: at a 5 ms period, 2e6 steps per simulated second at worst.
pub const MAX_STEPS_PER_PERIOD: u64 = 10_000;

/// Stage buffers: Dormand–Prince's seven (RK4 uses four).
pub(crate) const STAGES: usize = 7;

/// How [`Simulator::advance`] integrates a control period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Classic RK4, each period in the fewest equal steps no longer than `Simulator::dt`.
    Rk4,
    /// Dormand–Prince 5(4) with local error control: a step is accepted when the RMS of its
    /// error estimate, each component scaled by `tolerance` (1 + |y|), is ≤ 1 — an absolute
    /// error of `tolerance` on small components (rad, rad/s, m, m/s), relative on large ones.
    /// Steps never exceed `Simulator::dt` nor cross the period's end.
    Dopri5 {
        /// The local error tolerance.
        tolerance: f64,
    },
    /// The Rosenbrock-W method ROS34PW2 (order 3(2), L-stable), linearly implicit in the
    /// environment's coupling and the joints' friction (`rosenbrock.rs`), with the error
    /// control of `Dopri5` (exponent 1/3) and its norm scaled by the step's start only. The
    /// stiff modes do not bound its step.
    Rosenbrock {
        /// The local error tolerance.
        tolerance: f64,
    },
}

/// What the integrator has done so far.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IntegratorStats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected (repeated) adaptive steps.
    pub rejected: u64,
}

// Dormand–Prince 5(4): nodes, the lower triangle of A, the 5th-order weights (= A's last row)
// and the error weights b − b̂.
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

impl Simulator {
    /// One RK4 step of length dt with its own noise draw (for a caller that steps the plant
    /// itself), then the divergence checks.
    pub fn step(&mut self) -> Result<(), Divergence> {
        self.draw_noise(self.dt);
        self.rk4(self.dt)
    }

    /// The plant `period` [s] on under the held command (one control period): the noise is
    /// drawn once for it, then the [`Integrator`] steps; the divergence checks after every
    /// step.
    pub fn advance(&mut self, period: f64) -> Result<(), Divergence> {
        self.draw_noise(period);
        match self.integrator {
            Integrator::Rk4 => {
                let n = ((period / self.dt * (1.0 - 1e-9)).ceil() as usize).max(1);
                let h = period / n as f64;
                for _ in 0..n {
                    self.rk4(h)?;
                }
                Ok(())
            }
            Integrator::Dopri5 { tolerance } => self.dopri5(period, tolerance),
            Integrator::Rosenbrock { tolerance } => self.rosenbrock(period, tolerance),
        }
    }

    fn rk4(&mut self, h: f64) -> Result<(), Divergence> {
        self.derivative(0, false, 0.0);
        self.tau_joint.copy_from(&self.tau_eval);
        for (stage, c) in [(1, 0.5 * h), (2, 0.5 * h), (3, h)] {
            let prev = stage - 1;
            for j in 0..self.q.len() {
                self.q_tmp[j] = self.q[j] + c * self.kq[prev][j];
                self.v_tmp[j] = self.qd[j] + c * self.kv[prev][j];
            }
            for i in 0..self.s.len() {
                self.s_tmp[i] = self.s[i] + c * self.ks[prev][i];
            }
            self.derivative(stage, true, c);
        }
        let w = h / 6.0;
        let (kq, kv, ks) = (&self.kq, &self.kv, &self.ks);
        for j in 0..self.q.len() {
            self.q[j] += w * (kq[0][j] + 2.0 * kq[1][j] + 2.0 * kq[2][j] + kq[3][j]);
            self.qd[j] += w * (kv[0][j] + 2.0 * kv[1][j] + 2.0 * kv[2][j] + kv[3][j]);
        }
        for (i, s) in self.s.iter_mut().enumerate() {
            *s += w * (ks[0][i] + 2.0 * ks[1][i] + 2.0 * ks[2][i] + ks[3][i]);
        }
        self.settle_lag(h);
        self.t += h;
        self.stats.steps += 1;
        self.check(h)
    }

    /// Dormand–Prince over `period`: the first stage is reused from the last accepted step
    /// (FSAL) within the period, the step controlled by [`adaptive`](Self::adaptive).
    pub(super) fn dopri5(&mut self, period: f64, tol: f64) -> Result<(), Divergence> {
        self.adaptive(
            period,
            0.2,
            |sim, h, fresh| {
                if !*fresh {
                    sim.derivative(0, false, 0.0);
                    sim.tau_joint.copy_from(&sim.tau_eval);
                    *fresh = true;
                }
                for stage in 1..STAGES {
                    let a = &A[stage][..stage];
                    combine(&mut sim.q_tmp, &sim.q, h, a, &sim.kq);
                    combine(&mut sim.v_tmp, &sim.qd, h, a, &sim.kv);
                    combine(&mut sim.s_tmp, &sim.s, h, a, &sim.ks);
                    sim.derivative(stage, true, C[stage] * h);
                }
                sim.error_norm(&E, h, tol, (&sim.q_tmp, &sim.v_tmp, &sim.s_tmp))
            },
            |sim, _| {
                // The 5th-order solution is stage 7's argument (A's last row = b), and stage
                // 7 was evaluated there: the next step's first (FSAL).
                sim.q.copy_from(&sim.q_tmp);
                sim.qd.copy_from(&sim.v_tmp);
                sim.s.copy_from_slice(&sim.s_tmp);
                let (k0, k6) = sim.kq.split_at_mut(6);
                k0[0].copy_from(&k6[0]);
                let (k0, k6) = sim.kv.split_at_mut(6);
                k0[0].copy_from(&k6[0]);
                let (k0, k6) = sim.ks.split_at_mut(6);
                k0[0].copy_from_slice(&k6[0]);
                sim.tau_joint.copy_from(&sim.tau_eval);
                true
            },
        )
    }

    /// An error-controlled integrator over `period`: `attempt(sim, h, fresh)` tries a step of
    /// length h from the current state (its first evaluation already done if `fresh`; it sets
    /// `fresh` when it does it) and returns its error norm, ≤ 1 to accept; `commit(sim, last)`
    /// takes the accepted step's state (the lag already settled) and says whether the next
    /// step's first evaluation is already done. The step follows the standard controller
    /// h ← h · clamp(0.9 err^{−exponent}, 0.2, 5) (not above 1 right after a rejection); what
    /// is left of the period goes in the fewest equal steps no longer than 1.1 h; the next
    /// period starts at what this period's first accepted step proposed (the command jumps
    /// at each period's start). (Hairer's PI controller was tried on Dormand–Prince: it
    /// halved the steps' oscillation but not the evaluations.)
    pub(super) fn adaptive(
        &mut self,
        period: f64,
        exponent: f64,
        mut attempt: impl FnMut(&mut Self, f64, &mut bool) -> f64,
        mut commit: impl FnMut(&mut Self, bool) -> bool,
    ) -> Result<(), Divergence> {
        let end = self.t + period;
        let h_max = self.dt.min(period);
        let mut h = self.h_next.clamp(MIN_STEP, h_max);
        let mut first = true;
        let mut fresh = false;
        let mut rejected = false;
        let mut left = period;
        let mut tries = 0u64;
        while left > 1e-12 * period {
            tries += 1;
            if tries > MAX_STEPS_PER_PERIOD {
                return Err(Divergence::Stiff {
                    t: self.t,
                    min: h,
                    steps: MAX_STEPS_PER_PERIOD,
                });
            }
            // What is left of the period in the fewest equal steps no longer than 1.1 h nor
            // h_max: no sliver of a step at its end.
            let m = (left / (1.1 * h) * (1.0 - 1e-9))
                .ceil()
                .max((left / h_max * (1.0 - 1e-9)).ceil());
            let last = m <= 1.0;
            h = if last { left } else { left / m };
            let err = attempt(self, h, &mut fresh);
            if err <= 1.0 {
                self.settle_lag(h);
                fresh = commit(self, last);
                left -= h;
                self.t = if last { end } else { self.t + h };
                self.stats.steps += 1;
                self.check(h)?;
                let grow = if err > 0.0 {
                    0.9 * err.powf(-exponent)
                } else {
                    5.0
                };
                let next = (h * grow.clamp(0.2, if rejected { 1.0 } else { 5.0 })).min(h_max);
                rejected = false;
                // A step shortened to end the period does not shrink the next period's.
                if first {
                    self.h_next = if last { next.max(h) } else { next };
                    first = false;
                }
                h = next;
            } else {
                self.stats.rejected += 1;
                rejected = true;
                h *= if err.is_finite() {
                    (0.9 * err.powf(-exponent)).max(0.2)
                } else {
                    0.2
                };
                if h < MIN_STEP {
                    let t = self.t;
                    return Err(if err.is_finite() {
                        Divergence::Stiff {
                            t,
                            min: MIN_STEP,
                            steps: tries,
                        }
                    } else {
                        Divergence::NonFinite { t }
                    });
                }
            }
        }
        Ok(())
    }

    /// RMS over the state of the error estimate h Σ_p e_p k_p (the stage buffers k_p, weights
    /// `e`), each component scaled by tol (1 + max(|y₀|, |y₁|)) (Hairer's norm), y₁ the step's
    /// end given as (q, q̇, s).
    pub(super) fn error_norm(
        &self,
        e: &[f64],
        h: f64,
        tol: f64,
        y1: (&DVector<f64>, &DVector<f64>, &[f64]),
    ) -> f64 {
        let mut sum = 0.0;
        let scaled = |e: f64, y0: f64, y1: f64| e / (tol * (1.0 + y0.abs().max(y1.abs())));
        for j in 0..self.q.len() {
            let (mut eq, mut ev) = (0.0, 0.0);
            for (p, ep) in e.iter().enumerate() {
                eq += ep * self.kq[p][j];
                ev += ep * self.kv[p][j];
            }
            sum += scaled(h * eq, self.q[j], y1.0[j]).powi(2);
            sum += scaled(h * ev, self.qd[j], y1.1[j]).powi(2);
        }
        for i in 0..self.s.len() {
            let mut es = 0.0;
            for (p, ep) in e.iter().enumerate() {
                es += ep * self.ks[p][i];
            }
            sum += scaled(h * es, self.s[i], y1.2[i]).powi(2);
        }
        let n = 2 * self.q.len() + self.s.len();
        (sum / n as f64).sqrt()
    }
}

/// out = y + h Σ_p a_p k_p (a stage's argument; the sum in the order of p), over slices so
/// that the loops carry no bounds checks.
pub(super) fn combine<K: Slice>(out: &mut impl Slice, y: &impl Slice, h: f64, a: &[f64], k: &[K]) {
    let y = y.slice();
    for (i, o) in out.slice_mut().iter_mut().enumerate() {
        let mut acc = 0.0;
        for (ap, kp) in a.iter().zip(k) {
            acc += ap * kp.slice()[i];
        }
        *o = y[i] + h * acc;
    }
}

/// A state vector's storage as a slice.
pub(super) trait Slice {
    fn slice(&self) -> &[f64];
    fn slice_mut(&mut self) -> &mut [f64];
}

impl Slice for nalgebra::DVector<f64> {
    fn slice(&self) -> &[f64] {
        self.as_slice()
    }
    fn slice_mut(&mut self) -> &mut [f64] {
        self.as_mut_slice()
    }
}

impl Slice for Vec<f64> {
    fn slice(&self) -> &[f64] {
        self
    }
    fn slice_mut(&mut self) -> &mut [f64] {
        self
    }
}
