//! The factors of one trial of Table III: weighting, nullspace, controller, constraint, plant,
//! and which robot and which repetition it is.

use control::{ControllerConfig, WeightingSpec};
use serde::{Deserialize, Serialize};
use sim::PlantKind;

/// Nullspace dimension of the iiwa7 task: 6D task (1D nullspace) or translation only (4D).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Nullspace {
    /// 6D task.
    #[serde(rename = "1d")]
    OneD,
    /// 3D task.
    #[serde(rename = "4d")]
    FourD,
}

impl Nullspace {
    /// The task's number of controlled directions on a 7-joint arm.
    pub fn task_directions(&self) -> usize {
        match self {
            Nullspace::OneD => 6,
            Nullspace::FourD => 3,
        }
    }

    /// "1D" or "4D".
    pub fn name(&self) -> &'static str {
        match self {
            Nullspace::OneD => "1D",
            Nullspace::FourD => "4D",
        }
    }
}

/// The controller condition of Table III.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    /// K_q, 13 s/rev.
    Standard,
    /// K_q, 4 s/rev.
    Fast,
    /// K_q,low, 13 s/rev.
    Low,
}

impl ControllerKind {
    /// The condition's name: standard, fast or low.
    pub fn name(&self) -> &'static str {
        match self {
            ControllerKind::Standard => "standard",
            ControllerKind::Fast => "fast",
            ControllerKind::Low => "low",
        }
    }

    /// The crank period of this condition [s]: 4 s fast, 13 s otherwise (Table III).
    pub fn period(&self) -> f64 {
        if *self == ControllerKind::Fast {
            4.0
        } else {
            13.0
        }
    }
}

/// The weighting matrix of a condition (Table I), one spelling: "0" (superposition, W⁻¹ = 0),
/// "I", "M" (the mass matrix), "B" (the joint damping B_q), "K" (the joint stiffness K_q).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Weighting {
    /// W⁻¹ = 0: superposition, N = I.
    #[serde(rename = "0")]
    Zero,
    /// W = I.
    #[serde(rename = "I")]
    Identity,
    /// W = M(q).
    #[serde(rename = "M")]
    Mass,
    /// W = B_q.
    #[serde(rename = "B")]
    Damping,
    /// W = K_q.
    #[serde(rename = "K")]
    Stiffness,
}

impl Weighting {
    /// All five, in the paper's order.
    pub const ALL: [Weighting; 5] = [
        Weighting::Zero,
        Weighting::Identity,
        Weighting::Mass,
        Weighting::Damping,
        Weighting::Stiffness,
    ];

    /// Its one spelling: 0, I, M, B or K.
    pub fn name(&self) -> &'static str {
        match self {
            Weighting::Zero => "0",
            Weighting::Identity => "I",
            Weighting::Mass => "M",
            Weighting::Damping => "B",
            Weighting::Stiffness => "K",
        }
    }
}

impl std::fmt::Display for Weighting {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Weighting {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Weighting::ALL
            .into_iter()
            .find(|w| w.name() == s)
            .ok_or_else(|| format!("\"{s}\" is not 0, I, M, B or K"))
    }
}

/// One cell of Table III, plus the plant, the robot (its seed) and the repetition.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    /// Weighting matrix.
    pub weighting: Weighting,
    /// Nullspace dimension.
    pub nullspace: Nullspace,
    /// Controller.
    pub controller: ControllerKind,
    /// Circular constraint on.
    pub constrained: bool,
    /// Plant.
    pub plant: PlantKind,
    /// Seed of the robot: its kinematic and inertial errors (the same robot for every trial).
    pub seed: u64,
    /// Repetition of the trial (0, 1, …): draws what changes between trials (friction level,
    /// torque-sensor offsets, the noise and disturbance).
    #[serde(default)]
    pub replicate: u32,
}

impl Condition {
    /// The condition's name fields as text, e.g. `W=I 1d standard unconstrained ideal`
    /// (with ` #r` for repetitions after the first).
    pub fn label(&self) -> String {
        let rep = if self.replicate > 0 {
            format!(" #{}", self.replicate)
        } else {
            String::new()
        };
        format!(
            "W={} {} {} {} {}{rep}",
            self.weighting,
            match self.nullspace {
                Nullspace::OneD => "1d",
                Nullspace::FourD => "4d",
            },
            self.controller.name(),
            if self.constrained {
                "constrained"
            } else {
                "unconstrained"
            },
            self.plant.name()
        )
    }

    /// The controller of this condition: Table II's preset, the weighting, the period, the
    /// paper's q₀ as rest pose.
    pub fn controller_config(&self) -> ControllerConfig {
        let preset = match (self.nullspace, self.controller) {
            (Nullspace::OneD, ControllerKind::Low) => "paper-1d-low",
            (Nullspace::FourD, ControllerKind::Low) => "paper-4d-low",
            (Nullspace::OneD, _) => "paper-1d",
            (Nullspace::FourD, _) => "paper-4d",
        };
        let mut c = ControllerConfig::preset(preset).expect("built-in preset");
        c.projector.weighting = WeightingSpec::Name(self.weighting.name().into());
        c.trajectory.period = self.controller.period();
        c.joint.rest_deg = Some(rbd::builtin::IIWA7_Q0_DEG.to_vec());
        c
    }
}
