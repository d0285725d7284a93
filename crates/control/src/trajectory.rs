//! The zero-force trajectory of the crank experiment (SPEC §2).

use crate::impedance::Target;
use nalgebra::{Matrix3, Vector3};
use rbd::Pose;

/// Σ₀ moving on the crank circle: x₀(t) = c + r (cos φ, sin φ, 0), φ = 2π t / T (counter-
/// clockwise seen from above), and a constant R₀ whose z axis points straight down and whose x
/// axis is the horizontal projection of the frame's x axis at q₀. Held at φ = 0 for t < 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrankTrajectory {
    /// Centre c: the origin of Σ_b, the frame's position at q₀ [m].
    pub center: Vector3<f64>,
    /// Radius r [m] (0.1 in the paper).
    pub radius: f64,
    /// Period T [s] (13 slow, 4 fast).
    pub period: f64,
    /// R₀.
    pub orientation: Matrix3<f64>,
}

impl CrankTrajectory {
    /// The trajectory about the frame pose `at_q0` (the controlled frame at the rest pose).
    pub fn new(at_q0: &Pose, radius: f64, period: f64) -> Self {
        Self {
            center: at_q0.translation,
            radius,
            period,
            orientation: downward_orientation(&at_q0.rotation),
        }
    }

    /// Crank angle φ(t) [rad]; 0 before the start.
    pub fn angle(&self, t: f64) -> f64 {
        2.0 * std::f64::consts::PI * t.max(0.0) / self.period
    }

    /// The target at time t.
    pub fn target(&self, t: f64) -> Target {
        let phi = self.angle(t);
        let (s, c) = phi.sin_cos();
        let speed = if t > 0.0 {
            2.0 * std::f64::consts::PI * self.radius / self.period
        } else {
            0.0
        };
        Target {
            position: self.center + Vector3::new(c, s, 0.0) * self.radius,
            orientation: self.orientation,
            velocity: Vector3::new(-s, c, 0.0) * speed,
            angular_velocity: Vector3::zeros(),
        }
    }
}

/// R₀: z axis along −z of the base, x axis the horizontal projection of `r`'s x axis.
pub fn downward_orientation(r: &Matrix3<f64>) -> Matrix3<f64> {
    let x = Vector3::new(r[(0, 0)], r[(1, 0)], 0.0);
    let x = if x.norm() > 1e-9 {
        x.normalize()
    } else {
        Vector3::x()
    };
    let z = -Vector3::z();
    let y = z.cross(&x);
    Matrix3::from_columns(&[x, y, z])
}
