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

pub use super::environment_config::{EnvironmentConfig, SensorNoise};
pub use super::robot_config::RobotConfig;
use crate::environment::HandleParams;
use crate::plant::{in_range, PlantKind, PlantParams};
use crate::ClientConfig;
use control::ControllerConfig;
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
    /// How the plant is integrated over each control period: `"dopri5"` (Dormand–Prince 5(4)
    /// with error control, the default), `"rosenbrock"` (the Rosenbrock-W method ROS34PW2,
    /// linearly implicit in the environment's coupling and the joints' friction: one step a
    /// period where a stiff coupling is the only fast mode, as on an ideal plant's 1e6 N/m handle) or
    /// `"rk4"` (classic RK4 at a fixed step; faster, less accurate where the hardware-like
    /// plant's friction turns over). All measured against a converged reference (`dopri5` at
    /// 1e-10) in BENCHMARKS.md, "the integration step".
    #[serde(default)]
    pub integrator: IntegratorKind,
    /// The integrator's largest step [s]: RK4 steps each control period in the fewest equal
    /// steps no longer than this, Dormand–Prince never steps further.
    #[serde(default = "physics_dt")]
    pub physics_dt: f64,
    /// The adaptive integrators' local error tolerance (absolute on small state components,
    /// relative on large; default [`DEFAULT_TOLERANCE`] for `dopri5`,
    /// [`ROSENBROCK_TOLERANCE`] for `rosenbrock`); refused with `rk4`, which has none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Control period [s].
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
    /// Kinetic energy above which the plant is declared diverged [J]; default derived from
    /// the model ([`crate::kinetic_energy_bound`]: what it can hold at twice its velocity
    /// limits).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_kinetic_energy: Option<f64>,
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

/// The most motions of one trial.
pub const MAX_MOTIONS: usize = 1000;

fn one() -> u64 {
    1
}
fn one_usize() -> usize {
    1
}
/// Dormand–Prince's default local error tolerance (ours, measured: the loosest of 1e-6, 1e-5,
/// 2e-5, 3e-5, 5e-5 and 1e-4 that holds every force RMSE of the reproduction's grid within
/// 0.5 % or 0.01 N of the converged reference, BENCHMARKS.md, "the integration step").
pub const DEFAULT_TOLERANCE: f64 = 3e-5;

/// ROS34PW2's default local error tolerance (ours, measured like [`DEFAULT_TOLERANCE`] on the
/// ideal plant, where it takes one step a period: BENCHMARKS.md). Looser than Dormand–Prince's
/// because its error estimate is of order 2, not 4.
pub const ROSENBROCK_TOLERANCE: f64 = 1e-4;

fn physics_dt() -> f64 {
    DEFAULT_STEP
}

/// The default largest step [s] (ours: inside both integrators' stability limit for the
/// stiffest coupling of the built-in environments, 1e6 N/m on a 2 kg handle).
pub const DEFAULT_STEP: f64 = 0.0025;

/// How a trial integrates its plant ([`crate::Integrator`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum IntegratorKind {
    /// Dormand–Prince 5(4), adaptive.
    #[default]
    Dopri5,
    /// Classic RK4 at a fixed step.
    Rk4,
    /// The Rosenbrock-W method ROS34PW2, linearly implicit in the stiff couplings, adaptive.
    Rosenbrock,
}
fn control_dt() -> f64 {
    0.005
}
fn one_f64() -> f64 {
    1.0
}

impl TrialConfig {
    /// The sections and keys (top-level, or a dotted path) a trial file may leave out, which a
    /// study may still set (a misspelt key is refused when the configuration is read).
    pub const OPTIONAL: &'static [&'static str] = &[
        "controller",
        "plant",
        "environment",
        "client",
        "faults",
        "measures",
        "tolerance",
        "max_kinetic_energy",
        "robot.tool_length",
        "robot.home_deg",
        "robot.lock",
    ];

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
                lock: None,
                tool_mass: 0.0,
            },
            controller: None,
            environment: EnvironmentConfig::Free {},
            plant: toml::Table::new(),
            client: ClientConfig::default(),
            integrator: IntegratorKind::default(),
            physics_dt: physics_dt(),
            tolerance: None,
            control_dt: control_dt(),
            record_every: 1,
            label: String::new(),
            motions: 1,
            start: StartAt::Rest,
            max_kinetic_energy: None,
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

    /// The integrator and its largest step [s] (at most a control period; how a period is
    /// split is [`crate::Simulator::advance`]'s).
    pub fn integration(&self) -> (crate::Integrator, f64) {
        let integrator = match self.integrator {
            IntegratorKind::Rk4 => crate::Integrator::Rk4,
            IntegratorKind::Dopri5 => crate::Integrator::Dopri5 {
                tolerance: self.tolerance.unwrap_or(DEFAULT_TOLERANCE),
            },
            IntegratorKind::Rosenbrock => crate::Integrator::Rosenbrock {
                tolerance: self.tolerance.unwrap_or(ROSENBROCK_TOLERANCE),
            },
        };
        (integrator, self.physics_dt.min(self.control_dt))
    }

    /// What the trial costs to run, in largest steps (motions × duration / step): the order
    /// in which a batch runs its trials, the costliest first.
    pub fn physics_steps(&self) -> f64 {
        self.motions as f64 * self.duration / self.integration().1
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
        if let Some(e) = self.max_kinetic_energy {
            in_range("max_kinetic_energy", e, 1e-6, 1e12)?;
        }
        in_range("max_fault_share", self.max_fault_share, 0.0, 1.0)?;
        in_range("settle", self.settle, 0.0, self.duration)?;
        in_range("control_dt", self.control_dt, 1e-5, 0.1)?;
        in_range("physics_dt", self.physics_dt, 1e-5, 0.01)?;
        match (self.integrator, self.tolerance) {
            (IntegratorKind::Rk4, Some(t)) => {
                return Err(format!(
                    "tolerance = {t}: integrator = \"rk4\" steps a fixed physics_dt and has no tolerance (use \"dopri5\")"
                ));
            }
            (IntegratorKind::Dopri5 | IntegratorKind::Rosenbrock, Some(t)) => {
                in_range("tolerance", t, 1e-12, 1e-2)?
            }
            _ => {}
        }
        self.client.validate()?;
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
