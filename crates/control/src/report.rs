//! A step's command and its parts as plain data, for printing and for other languages.

use crate::Controller;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// What one [`Controller::step`] commanded at (q, q̇, t), every part of
/// τ = Jᵀf + N τ_q + g(q) (+ τ_f) [N·m], the projector's state and the frame and target
/// positions [m]. Allocates: for reports, not for the loop.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepReport {
    /// The measured joint positions.
    pub q: Vec<f64>,
    /// The measured joint velocities.
    pub qd: Vec<f64>,
    /// Time on the trajectory [s].
    pub t: f64,
    /// The weighting matrix's symbol (0, I, M, B, K or W).
    pub weighting: String,
    /// The commanded torque after saturation.
    pub tau: Vec<f64>,
    /// Task 1: Jᵀ f.
    pub tau_task: Vec<f64>,
    /// Task 2 before projection: τ_q.
    pub tau_joint: Vec<f64>,
    /// Task 2 projected: N τ_q.
    pub tau_joint_projected: Vec<f64>,
    /// Gravity compensation g(q).
    pub tau_gravity: Vec<f64>,
    /// The nullspace projector N (n × n, by rows).
    pub nullspace_projector: Vec<Vec<f64>>,
    /// The target position x₀.
    pub target_position: Vec<f64>,
    /// The frame's position x.
    pub frame_position: Vec<f64>,
    /// The task wrench (f, m).
    pub wrench: Vec<f64>,
    /// Whether a joint hit its torque (or torque-rate) limit.
    pub saturated: bool,
    /// The projector's reciprocal condition number ρ of J W⁻¹ Jᵀ.
    pub projector_reciprocal_condition: f64,
    /// The projector's damping δ (0 unless it fell back to its damped form).
    pub projector_damping: f64,
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

impl StepReport {
    /// The report of the controller's last step, which was taken at (q, q̇, t).
    pub fn new(controller: &mut Controller, q: &DVector<f64>, qd: &DVector<f64>, t: f64) -> Self {
        let n = rows(controller.nullspace_projector());
        let c = controller.command();
        Self {
            q: q.as_slice().to_vec(),
            qd: qd.as_slice().to_vec(),
            t,
            weighting: controller.projector.weighting.symbol().into(),
            tau: c.tau.as_slice().to_vec(),
            tau_task: c.tau_task.as_slice().to_vec(),
            tau_joint: c.tau_joint.as_slice().to_vec(),
            tau_joint_projected: c.tau_joint_projected.as_slice().to_vec(),
            tau_gravity: c.tau_gravity.as_slice().to_vec(),
            nullspace_projector: n,
            target_position: c.target.position.as_slice().to_vec(),
            frame_position: c.pose.translation.as_slice().to_vec(),
            wrench: c.wrench.as_slice().to_vec(),
            saturated: c.saturated,
            projector_reciprocal_condition: c.projector.reciprocal_condition,
            projector_damping: c.projector.damping,
        }
    }
}
