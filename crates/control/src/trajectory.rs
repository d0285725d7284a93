//! Zero-force trajectories of the task frame: where the task impedance pulls the frame at time t.
//!
//! Every path starts at the frame's position at the rest pose, p₀, and is held there for t < 0;
//! the orientation target R₀ is constant. Evaluating a trajectory allocates nothing.

use crate::impedance::Target;
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;

/// The shape of a path in space.
#[derive(Clone, Debug, PartialEq)]
pub enum Path {
    /// Stay at `point`.
    Hold {
        /// The point [m].
        point: Vector3<f64>,
    },
    /// A circle through p₀: x(t) = c + r (cos φ u + sin φ v), φ = 2π t / T, with c = p₀ − r u,
    /// turning from u towards v (counter-clockwise about u × v).
    Circle {
        /// Centre c [m].
        center: Vector3<f64>,
        /// Radius r [m].
        radius: f64,
        /// Period T [s].
        period: f64,
        /// First in-plane axis u (unit).
        u: Vector3<f64>,
        /// Second in-plane axis v (unit, ⟂ u).
        v: Vector3<f64>,
    },
    /// Back and forth along a segment, x(t) = p₀ + d (1 − cos(2π t / T)) / 2: at rest at both
    /// ends, period T.
    Line {
        /// Start p₀ [m].
        start: Vector3<f64>,
        /// Displacement d to the far end [m].
        displacement: Vector3<f64>,
        /// Period T of one out-and-back [s].
        period: f64,
    },
    /// Minimum jerk from p₀ to p₀ + d in time D (Flash & Hogan 1985),
    /// x = p₀ + d (10 s³ − 15 s⁴ + 6 s⁵), s = t / D, then held.
    MinimumJerk {
        /// Start p₀ [m].
        start: Vector3<f64>,
        /// Displacement d [m].
        displacement: Vector3<f64>,
        /// Duration D [s].
        duration: f64,
    },
    /// Piecewise linear through p₀ + wᵢ at times tᵢ (t₀ = 0, increasing), held after the last.
    Waypoints {
        /// Start p₀ [m].
        start: Vector3<f64>,
        /// Times tᵢ [s].
        times: Vec<f64>,
        /// Offsets wᵢ from p₀ [m].
        offsets: Vec<Vector3<f64>>,
    },
}

/// A path and a constant orientation target.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// Where the frame's origin goes.
    pub path: Path,
    /// R₀.
    pub orientation: Matrix3<f64>,
}

impl Trajectory {
    /// A circle of `radius` and `period` centred at `center` in the horizontal plane, starting at φ = 0 on the +x side, counter-clockwise seen from above.
    pub fn horizontal_circle(
        center: Vector3<f64>,
        radius: f64,
        period: f64,
        orientation: Matrix3<f64>,
    ) -> Self {
        Self {
            path: Path::Circle {
                center,
                radius,
                period,
                u: Vector3::x(),
                v: Vector3::y(),
            },
            orientation,
        }
    }

    /// The phase: the angle φ [rad] along a circle, 2π t / T of a line, and t / D (0…1) of a
    /// minimum-jerk motion; 0 otherwise and before the start.
    pub fn phase(&self, t: f64) -> f64 {
        let t = t.max(0.0);
        match &self.path {
            Path::Circle { period, .. } | Path::Line { period, .. } => 2.0 * PI * t / period,
            Path::MinimumJerk { duration, .. } => (t / duration).min(1.0),
            _ => 0.0,
        }
    }

    /// The target at time t.
    pub fn target(&self, t: f64) -> Target {
        let (position, velocity) = self.point(t);
        Target {
            position,
            orientation: self.orientation,
            velocity,
            angular_velocity: Vector3::zeros(),
        }
    }

    /// Position [m] and velocity [m/s] at time t.
    pub fn point(&self, t: f64) -> (Vector3<f64>, Vector3<f64>) {
        let moving = t > 0.0;
        let t = t.max(0.0);
        match &self.path {
            Path::Hold { point } => (*point, Vector3::zeros()),
            Path::Circle {
                center,
                radius,
                period,
                u,
                v,
            } => {
                let (s, c) = (2.0 * PI * t / period).sin_cos();
                let speed = if moving {
                    2.0 * PI * radius / period
                } else {
                    0.0
                };
                (center + (u * c + v * s) * *radius, (v * c - u * s) * speed)
            }
            Path::Line {
                start,
                displacement,
                period,
            } => {
                let w = 2.0 * PI / period;
                let (s, c) = (w * t).sin_cos();
                (
                    start + displacement * (0.5 * (1.0 - c)),
                    displacement * (0.5 * w * s),
                )
            }
            Path::MinimumJerk {
                start,
                displacement,
                duration,
            } => {
                let s = (t / duration).min(1.0);
                let p = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
                let dp = if s < 1.0 {
                    30.0 * s * s * (1.0 - s) * (1.0 - s) / duration
                } else {
                    0.0
                };
                (start + displacement * p, displacement * dp)
            }
            Path::Waypoints {
                start,
                times,
                offsets,
            } => {
                let last = times.len() - 1;
                if !moving {
                    return (start + offsets[0], Vector3::zeros());
                }
                if t >= times[last] {
                    return (start + offsets[last], Vector3::zeros());
                }
                // times[0] = 0 ≤ t < times[last]: the segment [i, i + 1] holding t.
                let i = times.partition_point(|&ti| ti <= t).saturating_sub(1);
                let (t0, t1) = (times[i], times[i + 1]);
                let slope = (offsets[i + 1] - offsets[i]) / (t1 - t0);
                (start + offsets[i] + slope * (t - t0), slope)
            }
        }
    }
}

/// R₀ pointing down: z axis along −z of the base, x axis the horizontal projection of `r`'s x
/// axis (the base x axis when that is vertical).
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

#[cfg(test)]
mod tests {
    use super::*;

    fn fd_velocity(tr: &Trajectory, t: f64) -> Vector3<f64> {
        let h = 1e-6;
        (tr.point(t + h).0 - tr.point(t - h).0) / (2.0 * h)
    }

    #[test]
    fn every_path_starts_at_its_start_and_its_velocity_is_the_derivative() {
        let p0 = Vector3::new(0.4, -0.1, 0.3);
        let d = Vector3::new(0.1, 0.05, -0.02);
        let r = Matrix3::identity();
        let paths = [
            Path::Circle {
                center: p0 - Vector3::x() * 0.1,
                radius: 0.1,
                period: 4.0,
                u: Vector3::x(),
                v: Vector3::z(),
            },
            Path::Line {
                start: p0,
                displacement: d,
                period: 3.0,
            },
            Path::MinimumJerk {
                start: p0,
                displacement: d,
                duration: 2.0,
            },
            Path::Waypoints {
                start: p0,
                times: vec![0.0, 1.0, 2.5],
                offsets: vec![Vector3::zeros(), d, d * 0.5],
            },
            Path::Hold { point: p0 },
        ];
        for path in paths {
            let tr = Trajectory {
                path,
                orientation: r,
            };
            assert!((tr.point(0.0).0 - p0).norm() < 1e-12, "{:?}", tr.path);
            assert_eq!(tr.point(-1.0).1, Vector3::zeros());
            for t in [0.3, 0.77, 1.6, 2.2] {
                let (_, v) = tr.point(t);
                assert!(
                    (v - fd_velocity(&tr, t)).norm() < 1e-6,
                    "{:?} t={t}",
                    tr.path
                );
            }
        }
    }

    #[test]
    fn ends_are_where_they_are_declared() {
        let p0 = Vector3::new(0.4, -0.1, 0.3);
        let d = Vector3::new(0.1, 0.05, -0.02);
        let mj = Trajectory {
            path: Path::MinimumJerk {
                start: p0,
                displacement: d,
                duration: 2.0,
            },
            orientation: Matrix3::identity(),
        };
        assert!((mj.point(2.0).0 - (p0 + d)).norm() < 1e-12);
        assert!((mj.point(5.0).0 - (p0 + d)).norm() < 1e-12);
        assert!((mj.point(1.0).0 - (p0 + d * 0.5)).norm() < 1e-12);
        let line = Trajectory {
            path: Path::Line {
                start: p0,
                displacement: d,
                period: 3.0,
            },
            orientation: Matrix3::identity(),
        };
        assert!((line.point(1.5).0 - (p0 + d)).norm() < 1e-12);
        assert!((line.point(3.0).0 - p0).norm() < 1e-12);
        let c = Trajectory::horizontal_circle(p0, 0.1, 4.0, Matrix3::identity());
        assert!((c.point(1.0).0 - (p0 + Vector3::y() * 0.1)).norm() < 1e-12);
        assert!((c.phase(2.0) - PI).abs() < 1e-12);
    }
}
