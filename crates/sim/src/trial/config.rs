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
//!
//! A protocol of several motions from one start (`motions`, `start = "equilibrium"`) and
//! measures per period of a circular path (`[measures.per_period]`) describe a repeated
//! experiment in the same schema (`docs/design.md` §6).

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
    /// The trial's name: with `seed` and `replicate` it seeds the noise streams, so that
    /// differently named trials of one design are runs of their own.
    #[serde(default)]
    pub label: String,
    /// Motions, each `duration` long from the same start (the controller reset, its clock at 0).
    #[serde(default = "one_usize")]
    pub motions: usize,
    /// Where each motion starts.
    #[serde(default)]
    pub start: StartAt,
    /// Kinetic energy above which the plant is declared diverged [J].
    #[serde(default = "max_kinetic_energy")]
    pub max_kinetic_energy: f64,
    /// Share of control steps with a controller fault above which the trial fails.
    #[serde(default = "one_f64")]
    pub max_fault_share: f64,
    /// Faults injected to exercise the controller's fault path.
    #[serde(default)]
    pub faults: FaultConfig,
    /// Measures taken besides the task measures.
    #[serde(default)]
    pub measures: MeasuresConfig,
}

/// Where each motion starts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StartAt {
    /// At rest at the controller's rest pose (where the robot's encoders read it).
    #[default]
    Rest,
    /// At rest where the controller's torque, the environment and gravity balance with the
    /// target held at its pose at t = 0 ([`crate::trial::equilibrium`]).
    Equilibrium,
}

/// Faults injected into a trial.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultConfig {
    /// Every k-th control step the measured joint state is NaN (a sensor dropout); 0: never.
    #[serde(default)]
    pub nan_state_every: usize,
}

/// Measures besides the task measures.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuresConfig {
    /// Per period of a circular trajectory, from the handle's sensors
    /// ([`crate::trial::PeriodMeasures`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub per_period: Option<PerPeriod>,
}

/// The per-period measures' window.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerPeriod {
    /// Periods left out at the start of each motion.
    #[serde(default)]
    pub discard: usize,
}

/// What the handle's sensors add to what they measure: white noise and an encoder's
/// quantisation.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorNoise {
    /// Position noise [m].
    #[serde(default)]
    pub position_std: f64,
    /// Force noise [N].
    #[serde(default)]
    pub force_std: f64,
    /// Quantum of the position per axis [m] (0: none).
    #[serde(default)]
    pub position_quantum: f64,
}

impl SensorNoise {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), String> {
        in_range(
            "environment.sensors.position_std",
            self.position_std,
            0.0,
            0.01,
        )?;
        in_range("environment.sensors.force_std", self.force_std, 0.0, 100.0)?;
        in_range(
            "environment.sensors.position_quantum",
            self.position_quantum,
            0.0,
            0.01,
        )
    }
}

/// The most motions of one trial.
pub const MAX_MOTIONS: usize = 1000;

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
fn one_f64() -> f64 {
    1.0
}
fn max_kinetic_energy() -> f64 {
    1e3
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
    /// Mass of a tool as a point at the model's tip frame ([`rbd::Model::tip_frame`]) [kg];
    /// the controller knows it, as a user who enters the load data would.
    #[serde(default)]
    pub tool_mass: f64,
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
        in_range("robot.tool_mass", self.tool_mass, 0.0, 100.0)?;
        if self.tool_mass > 0.0 {
            let tool = &model.frames[model.tip_frame()];
            let Some(body) = tool.body else {
                return Err(format!(
                    "robot.tool_mass = {}: the tip frame {} is not on a moving link",
                    self.tool_mass, tool.name
                ));
            };
            let point = rbd::spatial::Inertia {
                mass: self.tool_mass,
                com: tool.placement.translation,
                inertia_com: nalgebra::Matrix3::zeros(),
            };
            model.inertias[body] = model.inertias[body].merged(&point);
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
        /// What its sensors add to the position and force they read; default none.
        #[serde(default)]
        sensors: SensorNoise,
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

    /// The handle, if the environment is one: its centre at `center` (the rest position
    /// `rest` without one) plus its registration error, its sensors checked.
    pub fn handle(
        &self,
        rest: Vector3<f64>,
        center: Option<Vector3<f64>>,
    ) -> Result<Option<PlanarHandle>, String> {
        let Self::Handle {
            constrained,
            params,
            sensors,
        } = self
        else {
            return Ok(None);
        };
        let mut p = params.clone().unwrap_or_else(HandleParams::ideal);
        p.validate()
            .map_err(|e| format!("environment.params: {e}"))?;
        sensors.validate()?;
        p.constrained = *constrained;
        let reg = p.registration_error;
        Ok(Some(PlanarHandle {
            params: p,
            center: center.unwrap_or(rest) + Vector3::new(reg[0], reg[1], 0.0),
        }))
    }

    /// The handle's sensors (none for other environments).
    pub fn sensors(&self) -> SensorNoise {
        match self {
            Self::Handle { sensors, .. } => sensors.clone(),
            _ => SensorNoise::default(),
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
            Self::Handle { .. } => Box::new(self.handle(rest, center)?.expect("a handle")),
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
                tool_mass: 0.0,
            },
            controller: None,
            environment: EnvironmentConfig::Free {},
            plant: toml::Table::new(),
            client: ClientConfig::default(),
            physics_dt: physics_dt(),
            control_dt: control_dt(),
            record_every: 1,
            label: String::new(),
            motions: 1,
            start: StartAt::Rest,
            max_kinetic_energy: max_kinetic_energy(),
            max_fault_share: 1.0,
            faults: FaultConfig::default(),
            measures: MeasuresConfig::default(),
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

    /// Leaves out what only the in-process trial runs, for a loop that puts a wire between the
    /// controller and the plant (one motion, timed by the robot's clock; the loop's own task
    /// measures; no sensors' reading on the wire): repeated motions, per-period measures and
    /// injected faults. Returns one note per key left out, to say so where it runs.
    pub fn for_a_wire(&mut self) -> Vec<String> {
        let mut notes = Vec::new();
        if self.motions > 1 {
            notes.push(format!(
                "motions = {}: a loop over the wire runs one motion",
                self.motions
            ));
            self.motions = 1;
        }
        if self.measures.per_period.take().is_some() {
            notes.push(
                "measures.per_period: taken by the in-process trial (run) only; the loop over the wire measures the task".into(),
            );
        }
        if self.faults.nan_state_every > 0 {
            notes.push(format!(
                "faults.nan_state_every = {}: injected by the in-process trial only (robot-sim --faults injects faults on the wire)",
                self.faults.nan_state_every
            ));
            self.faults = FaultConfig::default();
        }
        notes
    }

    /// Changes the plant's parameters through `f`: the table is written out whole (every key
    /// of the kind's defaults for this robot, with the file's on top), then edited.
    pub fn edit_plant(&mut self, f: impl FnOnce(&mut PlantParams)) -> Result<(), String> {
        let model = self.robot.load()?;
        let mut p = self.plant_params(&model)?;
        f(&mut p);
        self.plant = toml::Table::try_from(&p).map_err(|e| e.to_string())?;
        Ok(())
    }

    /// The handle's parameters, written out (its defaults) if the file gave none; None if
    /// the environment is not a handle.
    pub fn handle_mut(&mut self) -> Option<&mut HandleParams> {
        match &mut self.environment {
            EnvironmentConfig::Handle { params, .. } => {
                Some(params.get_or_insert_with(HandleParams::ideal))
            }
            _ => None,
        }
    }

    /// The handle's sensors; None if the environment is not a handle.
    pub fn sensors_mut(&mut self) -> Option<&mut SensorNoise> {
        match &mut self.environment {
            EnvironmentConfig::Handle { sensors, .. } => Some(sensors),
            _ => None,
        }
    }

    /// The controller's description for `model`.
    pub fn controller_config(&self, model: &Model) -> ControllerConfig {
        self.controller
            .clone()
            .unwrap_or_else(|| ControllerConfig::generic(model))
    }

    /// Checks the timing and the protocol.
    pub fn validate_timing(&self) -> Result<(), String> {
        in_range("duration", self.duration, 1e-3, MAX_DURATION)?;
        if !(1..=MAX_MOTIONS).contains(&self.motions) {
            return Err(format!(
                "motions = {}: must be 1 to {MAX_MOTIONS}",
                self.motions
            ));
        }
        if self.motions as f64 * self.duration > MAX_DURATION {
            return Err(format!(
                "motions × duration = {} × {} s exceeds the limit of {MAX_DURATION} s of simulated time",
                self.motions, self.duration
            ));
        }
        in_range("max_kinetic_energy", self.max_kinetic_energy, 1e-6, 1e12)?;
        in_range("max_fault_share", self.max_fault_share, 0.0, 1.0)?;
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
