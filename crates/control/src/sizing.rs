//! Gains sized from the model, for any arm: each spring-damper swings at its own frequency with
//! damping ratio ζ = 0.7 on the inertia it moves when it moves alone, the mobility a:
//! a_i = (J M⁻¹ Jᵀ)_ii for task direction i, (M⁻¹)_jj for joint j; k = ω² / a,
//! b = 2 ζ √(k a) / a. ω = 2π · 5 Hz for the task, 2π · 0.5 Hz for the joints, a joint spring at
//! least 0.01 τ̄_j N·m/rad (τ̄_j its effort limit) so that a light wrist is not left to drift,
//! never faster than 10 Hz; a joint-limit avoidance spring at 2 Hz in a zone of 10 % of the range.
//! All numbers are ours.
//!
//! Sizing on the mobility (not by a fixed N/m, nor by the diagonal of Λ or M, which overstate
//! how light a coupled wrist is) bounds every closed-loop mode of the task below 5√m Hz and its
//! damping rate, so a 200 Hz loop stays stable on any arm.

use nalgebra::{DMatrix, DVector};
use rbd::Model;
use std::f64::consts::PI;

/// ζ of every sized spring-damper.
pub const DAMPING_RATIO: f64 = 0.7;
/// ω of a sized task direction [rad/s].
pub const TASK_OMEGA: f64 = 2.0 * PI * 5.0;
/// ω of a sized joint [rad/s].
pub const JOINT_OMEGA: f64 = 2.0 * PI * 0.5;
/// The fastest a sized joint spring may swing alone [rad/s] (10 Hz: a 200 Hz loop has 20
/// samples per period).
pub const JOINT_OMEGA_MAX: f64 = 2.0 * PI * 10.0;

/// The rows (0–5: x, y, z, rx, ry, rz) in which the frame can move, translation first, at most
/// n, from its 6 × n `jacobian`.
pub fn movable_rows(jacobian: &DMatrix<f64>, n: usize) -> Vec<usize> {
    let scale = jacobian.abs().max().max(1e-12);
    (0..6)
        .filter(|&r| jacobian.row(r).norm() > 1e-9 * scale)
        .take(n)
        .collect()
}

/// M⁻¹, if M is positive definite.
fn inverse(mass: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    mass.clone().cholesky().map(|c| c.inverse())
}

fn mobility(minv: &Option<DMatrix<f64>>, row: &DVector<f64>) -> Option<f64> {
    minv.as_ref()
        .map(|m| row.dot(&(m * row)))
        .filter(|x| x.is_finite() && *x > 0.0)
}

/// (k, b) of each task row in `rows` at the pose of `jacobian` and `mass`; where M is not
/// positive definite, 500 N/m, 40 N·s/m (translation) and 50 N·m/rad, 4 N·m·s/rad.
pub fn task(jacobian: &DMatrix<f64>, mass: &DMatrix<f64>, rows: &[usize]) -> (Vec<f64>, Vec<f64>) {
    let minv = inverse(mass);
    rows.iter()
        .map(|&r| match mobility(&minv, &jacobian.row(r).transpose()) {
            Some(a) => (
                TASK_OMEGA * TASK_OMEGA / a,
                2.0 * DAMPING_RATIO * TASK_OMEGA / a,
            ),
            None if r < 3 => (500.0, 40.0),
            None => (50.0, 4.0),
        })
        .unzip()
}

/// (k, b) of each joint at the pose of `mass`, at ω = [`JOINT_OMEGA`].
pub fn joint(model: &Model, mass: &DMatrix<f64>) -> (Vec<f64>, Vec<f64>) {
    joint_at(model, mass, JOINT_OMEGA)
}

/// [`joint`] at ω = `omega` [rad/s] (still at most [`JOINT_OMEGA_MAX`], at least the floor).
pub fn joint_at(model: &Model, mass: &DMatrix<f64>, omega: f64) -> (Vec<f64>, Vec<f64>) {
    let effort = model.effort_limits();
    joint_springs(mass, omega, |j| {
        if effort[j].is_finite() {
            0.01 * effort[j]
        } else {
            0.0
        }
    })
}

/// ω of a sized joint-limit avoidance spring [rad/s]: 2 Hz, four times the joint spring's, so
/// that in its zone the repulsion outweighs the pull towards the rest pose.
pub const AVOIDANCE_OMEGA: f64 = 2.0 * PI * 2.0;

/// The fraction of a joint's range its avoidance zone takes at each end, when not given.
pub const AVOIDANCE_ZONE: f64 = 0.1;

/// (k, b) of each joint's limit avoidance ([`crate::LimitAvoidance`]) at the pose of `mass`:
/// ω = [`AVOIDANCE_OMEGA`] on the joint's mobility, ζ = 0.7 at full depth.
pub fn limit_avoidance(mass: &DMatrix<f64>) -> (Vec<f64>, Vec<f64>) {
    joint_springs(mass, AVOIDANCE_OMEGA, |_| 0.0)
}

/// k = ω²/a (at least `floor(j)`, at most [`JOINT_OMEGA_MAX`]²/a), b = 2ζ√(k a)/a per joint.
fn joint_springs(
    mass: &DMatrix<f64>,
    omega: f64,
    floor: impl Fn(usize) -> f64,
) -> (Vec<f64>, Vec<f64>) {
    let n = mass.nrows();
    let minv = inverse(mass);
    (0..n)
        .map(|j| {
            let a = mobility(&minv, &DVector::from_fn(n, |i, _| (i == j) as u8 as f64))
                .unwrap_or(1.0 / mass[(j, j)].max(1e-6));
            let k = (omega * omega / a)
                .max(floor(j))
                .min(JOINT_OMEGA_MAX * JOINT_OMEGA_MAX / a);
            (k, 2.0 * DAMPING_RATIO * (k * a).sqrt() / a)
        })
        .unzip()
}
