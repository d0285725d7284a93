//! Impedance elements: task-space spring-dampers on a frame (9), (10) and the joint-space
//! spring-damper (14), with damping from a damping ratio (12), (13).

use crate::avoidance::LimitAvoidance;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3, Vector6};
use rbd::spatial::rotation_vector;
use rbd::{Directions, Pose};

/// Where Task 1 wants the frame: position x₀, orientation R₀ and, optionally used, their rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Target {
    /// Zero-force position x₀ in the base frame [m].
    pub position: Vector3<f64>,
    /// Zero-force orientation R₀ (base ← Σ₀).
    pub orientation: Matrix3<f64>,
    /// ẋ₀ [m/s].
    pub velocity: Vector3<f64>,
    /// ω₀ [rad/s].
    pub angular_velocity: Vector3<f64>,
}

impl Target {
    /// A target at rest.
    pub fn fixed(position: Vector3<f64>, orientation: Matrix3<f64>) -> Self {
        Self {
            position,
            orientation,
            velocity: Vector3::zeros(),
            angular_velocity: Vector3::zeros(),
        }
    }
}

/// A spring-damper between a frame Σₑ and its target Σ₀ in any subset of the six directions:
/// translation (9), f = Kₓ(x₀ − x) − Bₓ(ẋ − ẋ₀), and rotation by axis-angle (10),
/// m = K_θ û θ − B_θ(ω − ω₀), with (û, θ) the rotation taking Σₑ to Σ₀, R₀Rₑᵀ, in base
/// coordinates. Stiffness and damping are diagonal in the base frame; the
/// velocity terms use the target's rates only if `track_target_velocity` (by default the
/// absolute velocity is damped).
#[derive(Clone, Debug, PartialEq)]
pub struct TaskImpedance {
    /// Index of the controlled frame.
    pub frame: usize,
    /// The directions it controls (rows of the 6-row Jacobian).
    pub directions: Directions,
    /// Diagonal stiffness (Kₓ; K_θ) [N/m; N·m/rad], one entry per row, unused rows ignored.
    pub stiffness: Vector6<f64>,
    /// Diagonal damping (Bₓ; B_θ) [N·s/m; N·m·s/rad].
    pub damping: Vector6<f64>,
    /// Damp the velocity relative to the target instead of the absolute velocity.
    pub track_target_velocity: bool,
}

impl TaskImpedance {
    /// The pose error (x₀ − x, û θ) in base coordinates.
    pub fn error(pose: &Pose, target: &Target) -> Vector6<f64> {
        let dx = target.position - pose.translation;
        let dr = rotation_vector(&(target.orientation * pose.rotation.transpose()));
        Vector6::new(dx.x, dx.y, dx.z, dr.x, dr.y, dr.z)
    }

    /// The wrench (f, m) on the frame, zero in directions not controlled. `twist` = J q̇.
    pub fn wrench(&self, pose: &Pose, twist: &Vector6<f64>, target: &Target) -> Vector6<f64> {
        let e = Self::error(pose, target);
        let mut rate = *twist;
        if self.track_target_velocity {
            rate -= Vector6::new(
                target.velocity.x,
                target.velocity.y,
                target.velocity.z,
                target.angular_velocity.x,
                target.angular_velocity.y,
                target.angular_velocity.z,
            );
        }
        let mut f = Vector6::zeros();
        for r in 0..6 {
            if self.directions.contains(r) {
                f[r] = self.stiffness[r] * e[r] - self.damping[r] * rate[r];
            }
        }
        f
    }

    /// τ = Jᵀ f over the controlled rows (9)+(10)=(11), into `tau`; `jacobian` is the frame's
    /// 6 × n Jacobian in base coordinates. Returns the wrench.
    pub fn torque(
        &self,
        jacobian: &DMatrix<f64>,
        pose: &Pose,
        qd: &DVector<f64>,
        target: &Target,
        tau: &mut DVector<f64>,
    ) -> Vector6<f64> {
        // Column j of the 6 × n Jacobian is the slice [6j, 6j + 6).
        let cols = jacobian.as_slice().chunks_exact(6);
        let mut twist = Vector6::zeros();
        for (col, v) in cols.clone().zip(qd.iter()) {
            for r in 0..6 {
                twist[r] += col[r] * v;
            }
        }
        // Unselected rows of f are zero, so Jᵀ f sums the controlled rows only.
        let f = self.wrench(pose, &twist, target);
        for (col, t) in cols.zip(tau.iter_mut()) {
            *t = (0..6).map(|r| col[r] * f[r]).sum();
        }
        f
    }

    /// The spring's potential energy ½ Σ kᵢ eᵢ² over the controlled rows. Its negative
    /// gradient is the stiffness torque exactly for translations and for an isotropic
    /// rotational stiffness, and to second order in θ otherwise.
    pub fn potential(&self, pose: &Pose, target: &Target) -> f64 {
        let e = Self::error(pose, target);
        self.directions
            .rows()
            .map(|r| 0.5 * self.stiffness[r] * e[r] * e[r])
            .sum()
    }
}

/// The joint-space spring-damper (14): τ_q = K_q (q₀ − q) − B_q q̇, diagonal gains, plus the
/// optional joint-limit avoidance, which shares its level (and so its projection).
#[derive(Clone, Debug, PartialEq)]
pub struct JointImpedance {
    /// Diagonal of K_q [N·m/rad].
    pub stiffness: DVector<f64>,
    /// Diagonal of B_q [N·m·s/rad].
    pub damping: DVector<f64>,
    /// Rest configuration q₀ [rad].
    pub rest: DVector<f64>,
    /// Repulsion from the position limits, added to τ_q.
    pub avoidance: Option<LimitAvoidance>,
}

impl JointImpedance {
    /// τ_q (and the avoidance's torque) into `tau`.
    pub fn torque(&self, q: &DVector<f64>, qd: &DVector<f64>, tau: &mut DVector<f64>) {
        for j in 0..q.len() {
            tau[j] = self.stiffness[j] * (self.rest[j] - q[j]) - self.damping[j] * qd[j];
        }
        if let Some(a) = &self.avoidance {
            a.add_torque(q, qd, tau);
        }
    }

    /// ½ (q₀ − q)ᵀ K_q (q₀ − q), plus the avoidance's potential.
    pub fn potential(&self, q: &DVector<f64>) -> f64 {
        let spring: f64 = (0..q.len())
            .map(|j| 0.5 * self.stiffness[j] * (self.rest[j] - q[j]).powi(2))
            .sum();
        spring + self.avoidance.as_ref().map_or(0.0, |a| a.potential(q))
    }
}

/// Damping for damping ratio ζ (12): b = 2 ζ √(k m).
pub fn damping_from_ratio(stiffness: f64, mass: f64, zeta: f64) -> f64 {
    2.0 * zeta * (stiffness * mass).sqrt()
}
