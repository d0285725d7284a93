//! An energy tank for the levels below Task 1 (Ferraguti et al., T-RO 2015, the tank with a
//! floor and a ceiling; Dietrich et al., RA-L 2017, a tank per lower level of a hierarchy;
//! `docs/energy-tanks.md`). Projection makes the joint level non-passive: its torque N τ_q
//! does work q̇ᵀ N τ_q = −V̇_q − q̇ᵀ B_q q̇ − q̇ᵀ (I − N) τ_q on the arm, and the last term, the
//! power the projection removes from τ_q, has no fixed sign. Routed through a tank, every
//! joule the level puts into the arm is drawn from the tank and every joule it takes out is
//! returned to it, so the level can never give more than the tank holds: the closed loop's
//! storage (the arm's, Task 1's springs and the tank) is bounded by the energy supplied.
//!
//! Sampled: the level's torque τₖ is held from qₖ to qₖ₊₁, so its work over the period is
//! exactly τₖᵀ (qₖ₊₁ − qₖ), booked at the next step. Before a new torque is applied, the valve
//! scales it by γ ∈ [0, 1] where the work it would do over the coming period, predicted as
//! T τᵀ q̇, would take the tank below its floor.

use nalgebra::DVector;

/// A tank and its valve on one port (the torque below Task 1). Allocates nothing per step.
#[derive(Clone, Debug, PartialEq)]
pub struct EnergyTank {
    /// Energy at the start [J].
    pub initial: f64,
    /// The floor ε [J]: the valve keeps the tank above it.
    pub floor: f64,
    /// The ceiling T̄ [J]: energy returned beyond it is dissipated (spilled), not stored.
    pub ceiling: f64,
    energy: f64,
    spilled: f64,
    drawn: f64,
    valve: f64,
    last_q: DVector<f64>,
    last_tau: DVector<f64>,
    booked: bool,
}

impl EnergyTank {
    /// A tank for `n` joints holding `initial` J, kept in [`floor`, `ceiling`].
    pub fn new(n: usize, initial: f64, floor: f64, ceiling: f64) -> Self {
        Self {
            initial,
            floor,
            ceiling,
            energy: initial,
            spilled: 0.0,
            drawn: 0.0,
            valve: 1.0,
            last_q: DVector::zeros(n),
            last_tau: DVector::zeros(n),
            booked: false,
        }
    }

    /// The energy it holds [J].
    pub fn energy(&self) -> f64 {
        self.energy
    }

    /// The energy spilled at the ceiling so far [J].
    pub fn spilled(&self) -> f64 {
        self.spilled
    }

    /// The net work the port did on the arm so far, Σ τₖᵀ (qₖ₊₁ − qₖ) [J].
    pub fn drawn(&self) -> f64 {
        self.drawn
    }

    /// The valve's factor at the last step (1: open).
    pub fn valve(&self) -> f64 {
        self.valve
    }

    /// The port applies nothing until the next step (a faulted step sends the safe torque):
    /// the period's work is not booked.
    pub fn hold_nothing(&mut self) {
        self.booked = false;
    }

    /// Back to its initial energy, nothing booked (a new motion).
    pub fn reset(&mut self) {
        self.energy = self.initial;
        self.spilled = 0.0;
        self.drawn = 0.0;
        self.valve = 1.0;
        self.booked = false;
    }

    /// One step at measured (q, q̇), `period` [s] the time the new torque will be held (0 if
    /// unknown): books the last torque's work to q, then scales `tau` by the valve. Returns γ.
    pub fn step(
        &mut self,
        q: &DVector<f64>,
        qd: &DVector<f64>,
        period: f64,
        tau: &mut DVector<f64>,
    ) -> f64 {
        if self.booked {
            let mut work = 0.0;
            for j in 0..q.len() {
                work += self.last_tau[j] * (q[j] - self.last_q[j]);
            }
            self.drawn += work;
            self.energy -= work;
            if self.energy > self.ceiling {
                self.spilled += self.energy - self.ceiling;
                self.energy = self.ceiling;
            }
        }
        let draw = period.max(0.0) * tau.dot(qd);
        let room = self.energy - self.floor;
        self.valve = if draw > 0.0 && draw > room {
            (room / draw).clamp(0.0, 1.0)
        } else {
            1.0
        };
        if self.valve < 1.0 {
            *tau *= self.valve;
        }
        self.last_q.copy_from(q);
        self.last_tau.copy_from(tau);
        self.booked = true;
        self.valve
    }
}
