//! The factors of one trial of Table III: weighting, nullspace, controller, constraint, plant,
//! and which robot and which repetition it is.

use control::{ControllerConfig, Weighting, WeightingSpec};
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

    /// The controller of this condition: Table II's preset (with the paper's q₀ as rest pose),
    /// the weighting, the period.
    pub fn controller_config(&self) -> ControllerConfig {
        let preset = match (self.nullspace, self.controller) {
            (Nullspace::OneD, ControllerKind::Low) => "paper-1d-low",
            (Nullspace::FourD, ControllerKind::Low) => "paper-4d-low",
            (Nullspace::OneD, _) => "paper-1d",
            (Nullspace::FourD, _) => "paper-4d",
        };
        let mut c = crate::experiment::table2::preset(preset).expect("built-in preset");
        c.projector.weighting = WeightingSpec::Name(self.weighting);
        c.trajectory.period = Some(self.controller.period());
        c
    }
}
