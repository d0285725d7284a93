//! A trial declared in TOML: the robot, the controller, the environment, the plant, the timing.
//! Every key is checked; the message names the key, the value and what is allowed.
//!
//! ```toml
//! duration = 13.0                   # simulated time [s]
//! seed = 1                          # the hardware plant's robot (kinematic, inertial errors)
//! [robot]
//! model = "examples/ur5/ur5.urdf"   # a built-in name or a URDF file
//! [controller]                      # control::ControllerConfig; default: generic, from the model
//! [environment]
//! kind = "plane"                    # free | handle | plane | spring
//! [plant]
//! kind = "hardware"                 # ideal | hardware; any sim::PlantParams key overrides
//! ```

use crate::environment::{Environment, FreeSpace, HandleParams, PlanarHandle, Plane, Spring};
use crate::plant::{in_range, PlantKind, PlantParams};
use crate::ClientConfig;
use control::ControllerConfig;
use nalgebra::Vector3;
use rbd::Model;
use serde::{Deserialize, Serialize};

/// The most simulated time of one trial [s].
pub const MAX_DURATION: f64 = 3600.0;

/// The largest configuration, study or fault file read [bytes]: 4 MiB (the largest example is
/// a few KiB).
pub const MAX_CONFIG_BYTES: u64 = 4 << 20;

/// Everything one trial needs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrialConfig {
    /// Simulated time [s].
    pub duration: f64,
    /// Time at the start left out of the measures [s].
    #[serde(default)]
    pub settle: f64,
    /// Seed of the robot's errors (hardware plant).
    #[serde(default = "one")]
    pub seed: u64,
    /// Repetition: draws what changes between trials (friction level, sensor offsets, noise).
    #[serde(default)]
    pub replicate: u32,
    /// The arm.
    pub robot: RobotConfig,
    /// The controller; default [`ControllerConfig::generic`] of the robot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub controller: Option<ControllerConfig>,
    /// What the task frame touches.
    #[serde(default)]
    pub environment: EnvironmentConfig,
    /// The plant: `kind` and any [`PlantParams`] key to override its model-sized default.
    #[serde(default)]
    pub plant: toml::Table,
    /// The robot-side client (velocity estimate, command averaging).
    #[serde(default)]
    pub client: ClientConfig,
    /// Physics step [s].
    #[serde(default = "physics_dt")]
    pub physics_dt: f64,
    /// Control period [s], a multiple of the physics step.
    #[serde(default = "control_dt")]
    pub control_dt: f64,
    /// Keep every k-th control sample in the series (0: none).
    #[serde(default = "one_usize")]
    pub record_every: usize,
}

fn one() -> u64 {
    1
}
fn one_usize() -> usize {
    1
}
fn physics_dt() -> f64 {
    0.001
}
fn control_dt() -> f64 {
    0.005
}

/// The arm: a built-in model (`rbd::builtin::NAMES`) or a URDF file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    /// Built-in name or URDF path.
    pub model: String,
    /// Tool length of a built-in model with a tool frame [m]; default
    /// [`rbd::builtin::DEFAULT_TOOL_LENGTH`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool_length: Option<f64>,
    /// The model's home configuration [deg, or m for prismatic joints]: the rest pose of the
    /// generic controller and where it is sized; default the model's own (`rbd::Model::home`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub home_deg: Option<Vec<f64>>,
}

impl RobotConfig {
    /// The model (its load warnings in `Model::warnings`).
    pub fn load(&self) -> Result<Model, String> {
        let mut model = self.named()?;
        if let Some(home) = &self.home_deg {
            if home.len() != model.nv() {
                return Err(format!(
                    "robot.home_deg has {} values: expected {} (one per joint: {})",
                    home.len(),
                    model.nv(),
                    model
                        .joints
                        .iter()
                        .map(|j| j.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ));
            }
            for (j, (v, joint)) in home.iter().zip(&model.joints).enumerate() {
                let x = if joint.joint_type == rbd::JointType::Prismatic {
                    *v
                } else {
                    v.to_radians()
                };
                let (lo, hi) = (joint.limits.lower, joint.limits.upper);
                if !(x.is_finite() && x >= lo && x <= hi) {
                    return Err(format!(
                        "robot.home_deg[{j}] = {v}: joint {} must stay within its limits [{lo:.4}, {hi:.4}] (rad or m)",
                        joint.name
                    ));
                }
                model.home[j] = x;
            }
        }
        Ok(model)
    }

    fn named(&self) -> Result<Model, String> {
        rbd::builtin::resolve(&self.model, self.tool_length).map_err(|e| match e {
            rbd::ModelError::UnknownModel { .. } => format!("robot.model = {e}"),
            rbd::ModelError::BadToolLength { .. } => format!("robot.tool_length: {e}"),
            e => format!("robot.model: {e}"),
        })
    }
}

/// What the task frame's origin touches. Offsets are from its position at the rest pose.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EnvironmentConfig {
    /// Nothing (a struct variant, so that serde refuses keys it does not have).
    Free {},
    /// A planar handle coupled in x–y ([`PlanarHandle`]), on a circular constraint about the
    /// trajectory's circle centre (the rest position for other paths) when `constrained`.
    Handle {
        /// Render the circular constraint.
        #[serde(default)]
        constrained: bool,
        /// The handle's parameters; default [`HandleParams::ideal`].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        params: Option<HandleParams>,
    },
    /// A stiff one-sided plane ([`Plane`]).
    Plane {
        /// A point of the plane, offset from the rest position [m]; default 0 (touching).
        #[serde(default)]
        offset: [f64; 3],
        /// Outward normal (normalised); default +z (a table under the tool).
        #[serde(default = "up")]
        normal: [f64; 3],
        /// Contact stiffness [N/m]; default 2e4.
        #[serde(default = "plane_stiffness")]
        stiffness: f64,
        /// Contact damping [N·s/m]; default 100.
        #[serde(default = "plane_damping")]
        damping: f64,
    },
    /// A spring-damper to a point ([`Spring`]).
    Spring {
        /// The anchor, offset from the rest position [m]; default 0.
        #[serde(default)]
        anchor: [f64; 3],
        /// Stiffness [N/m]; default 500.
        #[serde(default = "spring_stiffness")]
        stiffness: f64,
        /// Damping [N·s/m]; default 20.
        #[serde(default = "spring_damping")]
        damping: f64,
    },
}

impl Default for EnvironmentConfig {
    fn default() -> Self {
        Self::Free {}
    }
}

fn up() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}
fn plane_stiffness() -> f64 {
    2e4
}
fn plane_damping() -> f64 {
    100.0
}
fn spring_stiffness() -> f64 {
    500.0
}
fn spring_damping() -> f64 {
    20.0
}

impl EnvironmentConfig {
    /// Its name: free, handle, plane or spring.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Free {} => "free",
            Self::Handle { .. } => "handle",
            Self::Plane { .. } => "plane",
            Self::Spring { .. } => "spring",
        }
    }

    /// The environment about `rest` (the task frame's position at the rest pose); `center` is
    /// the trajectory's circle centre, if it is a circle.
    pub fn build(
        &self,
        rest: Vector3<f64>,
        center: Option<Vector3<f64>>,
    ) -> Result<Box<dyn Environment>, String> {
        let finite3 = |key: &str, v: &[f64; 3], max: f64| {
            for (i, x) in v.iter().enumerate() {
                in_range(&format!("environment.{key}[{i}]"), *x, -max, max)?;
            }
            Ok::<_, String>(Vector3::from(*v))
        };
        Ok(match self {
            Self::Free {} => Box::new(FreeSpace),
            Self::Handle {
                constrained,
                params,
            } => {
                let mut p = params.clone().unwrap_or_else(HandleParams::ideal);
                p.validate()
                    .map_err(|e| format!("environment.params: {e}"))?;
                p.constrained = *constrained;
                let reg = p.registration_error;
                Box::new(PlanarHandle {
                    params: p,
                    center: center.unwrap_or(rest) + Vector3::new(reg[0], reg[1], 0.0),
                })
            }
            Self::Plane {
                offset,
                normal,
                stiffness,
                damping,
            } => {
                let n = finite3("normal", normal, 1e3)?;
                let n = n
                    .try_normalize(1e-9)
                    .ok_or_else(|| format!("environment.normal = {normal:?}: must not be zero"))?;
                in_range("environment.stiffness", *stiffness, 1.0, 1e8)?;
                in_range("environment.damping", *damping, 0.0, 1e5)?;
                Box::new(Plane {
                    point: rest + finite3("offset", offset, 10.0)?,
                    normal: n,
                    stiffness: *stiffness,
                    damping: *damping,
                })
            }
            Self::Spring {
                anchor,
                stiffness,
                damping,
            } => {
                in_range("environment.stiffness", *stiffness, 0.0, 1e8)?;
                in_range("environment.damping", *damping, 0.0, 1e5)?;
                Box::new(Spring {
                    anchor: rest + finite3("anchor", anchor, 10.0)?,
                    stiffness: *stiffness,
                    damping: *damping,
                })
            }
        })
    }
}

impl TrialConfig {
    /// A trial of `duration` s of the generic controller on `model` in free space, ideal plant.
    pub fn new(model: &str, duration: f64) -> Self {
        Self {
            duration,
            settle: 0.0,
            seed: 1,
            replicate: 0,
            robot: RobotConfig {
                model: model.into(),
                tool_length: None,
                home_deg: None,
            },
            controller: None,
            environment: EnvironmentConfig::Free {},
            plant: toml::Table::new(),
            client: ClientConfig::default(),
            physics_dt: physics_dt(),
            control_dt: control_dt(),
            record_every: 1,
        }
    }

    /// Parses TOML; syntax errors carry the line and column.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        toml::from_str(text).map_err(|e| e.to_string())
    }

    /// Reads a TOML file (at most [`MAX_CONFIG_BYTES`]); a URDF or waypoint file named relative to it is found next to it
    /// (unless it exists relative to the working directory).
    pub fn from_file(path: &std::path::Path) -> Result<Self, String> {
        let text = rbd::read_text(path, MAX_CONFIG_BYTES, "a configuration file")
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let mut cfg = Self::from_toml(&text).map_err(|e| format!("in {}: {e}", path.display()))?;
        cfg.resolve_paths(path.parent().unwrap_or(std::path::Path::new(".")));
        Ok(cfg)
    }

    /// Finds a URDF or waypoint file named relative to `dir` there, unless it exists relative
    /// to the working directory.
    pub fn resolve_paths(&mut self, dir: &std::path::Path) {
        let beside = |f: &mut String| {
            let p = std::path::Path::new(f.as_str());
            if p.is_relative() && !p.exists() && dir.join(p).exists() {
                *f = dir.join(p).to_string_lossy().into_owned();
            }
        };
        if rbd::builtin::by_name(&self.robot.model, 0.0).is_none() {
            beside(&mut self.robot.model);
        }
        if let Some(f) = self
            .controller
            .as_mut()
            .and_then(|c| c.trajectory.file.as_mut())
        {
            beside(f);
        }
    }

    /// The plant kind (`plant.kind`, default ideal).
    pub fn plant_kind(&self) -> Result<PlantKind, String> {
        match self.plant.get("kind") {
            None => Ok(PlantKind::Ideal),
            Some(v) => v
                .clone()
                .try_into()
                .map_err(|_| format!("plant.kind = {v}: expected \"ideal\" or \"hardware\"")),
        }
    }

    /// The plant's parameters for `model`: the kind's model-sized defaults with the file's keys
    /// on top.
    pub fn plant_params(&self, model: &Model) -> Result<PlantParams, String> {
        let base = PlantParams::for_kind(self.plant_kind()?, model);
        let mut table = toml::Table::try_from(&base).map_err(|e| e.to_string())?;
        for (k, v) in &self.plant {
            if !table.contains_key(k) {
                return Err(format!(
                    "plant.{k}: no such key (the plant has: {})",
                    table.keys().cloned().collect::<Vec<_>>().join(", ")
                ));
            }
            table.insert(k.clone(), v.clone());
        }
        let p: PlantParams = toml::Value::Table(table)
            .try_into()
            .map_err(|e| format!("plant: {e}"))?;
        p.validate(model.nv())?;
        Ok(p)
    }

    /// The controller's description for `model`.
    pub fn controller_config(&self, model: &Model) -> ControllerConfig {
        self.controller
            .clone()
            .unwrap_or_else(|| ControllerConfig::generic(model))
    }

    /// Checks the timing.
    pub fn validate_timing(&self) -> Result<(), String> {
        in_range("duration", self.duration, 1e-3, MAX_DURATION)?;
        in_range("settle", self.settle, 0.0, self.duration)?;
        in_range("physics_dt", self.physics_dt, 1e-5, 0.01)?;
        in_range("control_dt", self.control_dt, self.physics_dt, 0.1)?;
        let ratio = self.control_dt / self.physics_dt;
        if (ratio - ratio.round()).abs() > 1e-9 {
            return Err(format!(
                "control_dt = {} is not a multiple of physics_dt = {}",
                self.control_dt, self.physics_dt
            ));
        }
        if self.client.torque_average == 0 || self.client.torque_average > 100 {
            return Err(format!(
                "client.torque_average = {}: must be 1 to 100",
                self.client.torque_average
            ));
        }
        in_range(
            "client.last_inertia_scale",
            self.client.last_inertia_scale,
            0.1,
            1000.0,
        )?;
        if let Some(c) = &self.controller {
            c.trajectory
                .check_sampling(self.control_dt)
                .map_err(|e| format!("controller.{e}"))?;
        }
        Ok(())
    }
}
