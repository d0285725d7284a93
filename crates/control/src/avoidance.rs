//! Joint-limit avoidance: a repulsive joint-space potential in a zone inside each position
//! limit. Its torque is added to the joint impedance's (14), so it is the lowest priority level:
//! projected with it into the nullspace of every task above, it uses the redundancy to keep the
//! joints off their stops and leaves the task's force untouched.

use nalgebra::DVector;

/// A one-sided spring-damper at each end of every limited joint's range [q̲ⱼ, q̄ⱼ], in a zone of
/// width ρⱼ: with aⱼ = q̲ⱼ + ρⱼ and cⱼ = q̄ⱼ − ρⱼ the zone's inner edges,
///
/// V = Σⱼ ½ kⱼ (min(0, qⱼ − aⱼ)² + max(0, qⱼ − cⱼ)²),
/// τⱼ = −∂V/∂qⱼ − bⱼ sⱼ q̇ⱼ, sⱼ = min(1, dⱼ / ρⱼ),
///
/// dⱼ ≥ 0 the depth into the zone. The spring's torque is continuous at the zone's edge
/// (V is C¹) and so is the damping, which ramps in with the depth. A joint without finite limits
/// (or with kⱼ = 0) has no zone.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitAvoidance {
    /// aⱼ = q̲ⱼ + ρⱼ [rad or m] (−∞ without a limit).
    pub lower: DVector<f64>,
    /// cⱼ = q̄ⱼ − ρⱼ [rad or m] (+∞ without a limit).
    pub upper: DVector<f64>,
    /// ρⱼ, the zone's width [rad or m].
    pub zone: DVector<f64>,
    /// kⱼ [N·m/rad or N/m].
    pub stiffness: DVector<f64>,
    /// bⱼ at full depth [N·m·s/rad or N·s/m].
    pub damping: DVector<f64>,
}

impl LimitAvoidance {
    /// Zones of `fraction` of each range (q̲, q̄ per joint; infinite where a joint has no limit)
    /// with gains k, b. `fraction` must be in (0, ½).
    pub fn new(
        lower_limits: &DVector<f64>,
        upper_limits: &DVector<f64>,
        fraction: f64,
        stiffness: DVector<f64>,
        damping: DVector<f64>,
    ) -> Self {
        let n = lower_limits.len();
        let zone = DVector::from_fn(n, |j, _| {
            let range = upper_limits[j] - lower_limits[j];
            if range.is_finite() {
                fraction * range
            } else {
                0.0
            }
        });
        let active = |j: usize| zone[j] > 0.0;
        Self {
            lower: DVector::from_fn(n, |j, _| {
                if active(j) {
                    lower_limits[j] + zone[j]
                } else {
                    f64::NEG_INFINITY
                }
            }),
            upper: DVector::from_fn(n, |j, _| {
                if active(j) {
                    upper_limits[j] - zone[j]
                } else {
                    f64::INFINITY
                }
            }),
            zone,
            stiffness,
            damping,
        }
    }

    /// qⱼ − aⱼ where negative, qⱼ − cⱼ where positive, else 0: the signed depth into a zone.
    fn depth(&self, j: usize, q: f64) -> f64 {
        if q < self.lower[j] {
            q - self.lower[j]
        } else if q > self.upper[j] {
            q - self.upper[j]
        } else {
            0.0
        }
    }

    /// Adds τ to `tau` (allocates nothing).
    pub fn add_torque(&self, q: &DVector<f64>, qd: &DVector<f64>, tau: &mut DVector<f64>) {
        for j in 0..q.len() {
            let d = self.depth(j, q[j]);
            if d != 0.0 {
                let s = (d.abs() / self.zone[j]).min(1.0);
                tau[j] -= self.stiffness[j] * d + self.damping[j] * s * qd[j];
            }
        }
    }

    /// V.
    pub fn potential(&self, q: &DVector<f64>) -> f64 {
        (0..q.len())
            .map(|j| 0.5 * self.stiffness[j] * self.depth(j, q[j]).powi(2))
            .sum()
    }

    /// Whether joint j is inside its zone at q.
    pub fn in_zone(&self, j: usize, q: f64) -> bool {
        self.depth(j, q) != 0.0
    }
}
