//! The configuration of one trial (the TOML of `redundancy run`) and its validation: every
//! field is checked, and the message names the field, the value and the allowed range.

use crate::experiment::crank::condition::{Condition, Nullspace};
use control::{ControllerConfig, WeightingSpec};
use serde::{Deserialize, Serialize};
use sim::HandleParams;
use sim::{in_range, ClientConfig};
use sim::{PlantKind, PlantParams};

/// The most control samples a trial may record (each ~0.4 kB): 500 000, 200 MB.
pub const MAX_RECORDED_SAMPLES: usize = 500_000;
/// The most revolutions (motions × revolutions) a trial may have.
pub const MAX_REVOLUTIONS: usize = 1_000;

/// The arm and what it carries.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    /// Built-in model: `iiwa7-explicit` (the paper's authors' parameters, Exp[licit]; its
    /// natural frequencies match the paper's Appendix A) or `iiwa7` (lbr-stack).
    pub model: String,
    /// Distance from the flange to the end-effector point, the centre of the U-joint [m].
    pub tool_length: f64,
    /// Mass of the tool (U-joint, sleeve) as a point at the end-effector point [kg]; the
    /// controller knows it, as a user who enters the load data would.
    pub tool_mass: f64,
}

impl Default for RobotConfig {
    fn default() -> Self {
        Self {
            model: DEFAULT_MODEL.into(),
            tool_length: rbd::builtin::DEFAULT_TOOL_LENGTH,
            tool_mass: 0.0,
        }
    }
}

/// The model the reproduction runs on: the one whose Appendix A matches the paper's.
pub const DEFAULT_MODEL: &str = "iiwa7-explicit";
/// The models a trial can run on (the crank experiment is built for the iiwa7).
pub const TRIAL_MODELS: [&str; 2] = ["iiwa7-explicit", "iiwa7"];

impl RobotConfig {
    /// The nominal model (the controller's), with the tool mass on the last link.
    pub fn model(&self) -> Result<rbd::Model, String> {
        if !TRIAL_MODELS.contains(&self.model.as_str()) {
            return Err(format!(
                "robot.model = \"{}\": the crank trial runs on {}",
                self.model,
                TRIAL_MODELS.join(" or ")
            ));
        }
        in_range("robot.tool_length", self.tool_length, 0.0, 0.5)?;
        in_range("robot.tool_mass", self.tool_mass, 0.0, 7.0)?;
        let mut m = rbd::builtin::by_name(&self.model, self.tool_length).expect("listed model");
        if self.tool_mass > 0.0 {
            let tool = &m.frames[m.frame_id("tool").expect("iiwa7 has a tool frame")];
            let body = tool.body.expect("the tool is on a moving link");
            let point = rbd::spatial::Inertia {
                mass: self.tool_mass,
                com: tool.placement.translation,
                inertia_com: nalgebra::Matrix3::zeros(),
            };
            m.inertias[body] = m.inertias[body].merged(&point);
        }
        Ok(m)
    }
}

/// Timing and protocol of a trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Protocol {
    /// Physics time step [s].
    pub physics_dt: f64,
    /// Controller sample time, zero-order hold [s] (a multiple of `physics_dt`).
    pub control_dt: f64,
    /// Motions per trial.
    pub motions: usize,
    /// Revolutions per motion.
    pub revolutions: usize,
    /// Revolutions discarded at the start of each motion.
    pub discard: usize,
    /// Keep every k-th control sample in the time series (0: keep none).
    pub record_every: usize,
    /// Kinetic energy above which the run is declared diverged [J].
    pub max_kinetic_energy: f64,
    /// Share of control steps with a controller fault above which the trial fails.
    pub max_fault_share: f64,
}

impl Default for Protocol {
    fn default() -> Self {
        Self {
            physics_dt: 0.001,
            control_dt: 0.005,
            motions: 2,
            revolutions: 3,
            discard: 1,
            record_every: 1,
            max_kinetic_energy: 1e3,
            max_fault_share: 0.01,
        }
    }
}

/// Measurement of the InMotion's sensors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorNoise {
    /// Handle position noise [m].
    pub position_std: f64,
    /// Force sensor noise [N].
    pub force_std: f64,
    /// Encoder quantisation of the handle position per axis [m] (0: none). Hardware default
    /// 2e-5 m: a 17-bit encoder on a ≈0.4 m link; an assumption, the paper gives none.
    #[serde(default)]
    pub position_quantum: f64,
}

/// Faults injected into a trial, to show what the controller and the trial do with them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultConfig {
    /// Every k-th control step the measured joint state is NaN (a sensor dropout); 0: never.
    pub nan_state_every: usize,
}

/// Everything one trial needs; the TOML config of `redundancy run`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrialConfig {
    /// The condition.
    pub condition: Condition,
    /// The arm.
    #[serde(default)]
    pub robot: RobotConfig,
    /// The plant's imperfections.
    pub plant: PlantParams,
    /// The handle and its coupling (constrained or not is the condition's).
    pub handle: HandleParams,
    /// The InMotion's measurement noise.
    pub handle_noise: SensorNoise,
    /// The robot-side client.
    #[serde(default)]
    pub client: ClientConfig,
    /// Injected faults.
    #[serde(default)]
    pub faults: FaultConfig,
    /// Timing.
    pub protocol: Protocol,
    /// The controller. Absent: the condition's preset. Present: used as given, and it must
    /// agree with the condition's weighting, nullspace and period (checked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub controller: Option<ControllerConfig>,
}

impl TrialConfig {
    /// The defaults for a condition: its plant's parameters, coupling and sensors, the
    /// condition's own controller.
    pub fn new(condition: Condition) -> Self {
        let hardware = condition.plant == PlantKind::Hardware;
        let mut handle = if hardware {
            HandleParams::hardware()
        } else {
            HandleParams::ideal()
        };
        handle.constrained = condition.constrained;
        Self {
            plant: crate::experiment::crank::plant::for_kind(condition.plant),
            robot: RobotConfig::default(),
            handle,
            handle_noise: SensorNoise {
                position_std: if hardware { 1e-5 } else { 0.0 },
                force_std: if hardware { 0.1 } else { 0.0 },
                position_quantum: if hardware { 2e-5 } else { 0.0 },
            },
            client: ClientConfig::default(),
            faults: FaultConfig::default(),
            protocol: Protocol::default(),
            controller: None,
            condition,
        }
    }

    /// The controller description in force: the given one, or the condition's preset.
    pub fn controller_config(&self) -> ControllerConfig {
        self.controller
            .clone()
            .unwrap_or_else(|| self.condition.controller_config())
    }

    /// f_expected = (r₀ − r_c) k_x k_c / (k_x + k_c): the static normal force of the task spring
    /// in series with the constraint, from the gains in force (docs/design.md §6).
    pub fn f_expected(&self) -> f64 {
        let c = self.controller_config();
        let kx = c.task.stiffness[0];
        let kc = self.handle.constraint_stiffness;
        (c.trajectory.radius() - self.handle.constraint_radius) * kx * kc / (kx + kc)
    }

    /// The general trial this condition's trial is (`sim::TrialConfig`): the protocol as
    /// motions from static equilibrium, the revolutions as the duration, the measures per
    /// revolution.
    pub fn general(&self) -> Result<sim::TrialConfig, String> {
        let p = &self.protocol;
        let controller = self.controller_config();
        let condition = Condition {
            replicate: 0,
            ..self.condition.clone()
        };
        Ok(sim::TrialConfig {
            duration: p.revolutions as f64 * controller.trajectory.period(),
            settle: 0.0,
            seed: self.condition.seed,
            replicate: self.condition.replicate,
            robot: sim::RobotConfig {
                model: self.robot.model.clone(),
                tool_length: Some(self.robot.tool_length),
                home_deg: None,
                tool_mass: self.robot.tool_mass,
            },
            controller: Some(controller),
            environment: sim::EnvironmentConfig::Handle {
                constrained: self.condition.constrained,
                params: Some(self.handle.clone()),
                sensors: sim::SensorNoise {
                    position_std: self.handle_noise.position_std,
                    force_std: self.handle_noise.force_std,
                    position_quantum: self.handle_noise.position_quantum,
                },
            },
            plant: toml::Table::try_from(&self.plant).map_err(|e| e.to_string())?,
            client: self.client.clone(),
            physics_dt: p.physics_dt,
            control_dt: p.control_dt,
            record_every: p.record_every,
            label: condition.label(),
            motions: p.motions,
            start: sim::StartAt::Equilibrium,
            max_kinetic_energy: p.max_kinetic_energy,
            max_fault_share: p.max_fault_share,
            faults: sim::FaultConfig {
                nan_state_every: self.faults.nan_state_every,
            },
            measures: sim::MeasuresConfig {
                per_period: Some(sim::PerPeriod { discard: p.discard }),
            },
        })
    }

    /// Checks every field for an arm of `n` joints.
    pub fn validate(&self, n: usize) -> Result<(), String> {
        if self.plant.kind != self.condition.plant {
            return Err(format!(
                "plant.kind = {} but condition.plant = {}: they must agree",
                self.plant.kind.name(),
                self.condition.plant.name()
            ));
        }
        self.plant.validate(n)?;
        self.handle.validate()?;
        let s = &self.handle_noise;
        in_range("handle_noise.position_std", s.position_std, 0.0, 0.01)?;
        in_range("handle_noise.force_std", s.force_std, 0.0, 100.0)?;
        in_range(
            "handle_noise.position_quantum",
            s.position_quantum,
            0.0,
            0.01,
        )?;
        let c = &self.client;
        if !(1..=100).contains(&c.torque_average) {
            return Err(format!(
                "client.torque_average = {}: must be 1 (off) to 100 samples",
                c.torque_average
            ));
        }
        in_range(
            "client.last_inertia_scale",
            c.last_inertia_scale,
            1.0,
            1000.0,
        )?;
        self.validate_protocol()?;
        if let Some(ctl) = &self.controller {
            self.agrees(ctl, n)?;
        }
        Ok(())
    }

    fn validate_protocol(&self) -> Result<(), String> {
        let p = &self.protocol;
        in_range("protocol.physics_dt", p.physics_dt, 1e-5, 0.01)?;
        in_range("protocol.control_dt", p.control_dt, 1e-5, 0.1)?;
        let ratio = p.control_dt / p.physics_dt;
        if (ratio - ratio.round()).abs() > 1e-9 || ratio.round() < 1.0 {
            return Err(format!(
                "protocol.control_dt = {} must be a positive multiple of protocol.physics_dt = {}",
                p.control_dt, p.physics_dt
            ));
        }
        if p.motions == 0 || p.revolutions == 0 {
            return Err(format!(
                "protocol.motions = {} and protocol.revolutions = {} must both be at least 1",
                p.motions, p.revolutions
            ));
        }
        if p.motions.saturating_mul(p.revolutions) > MAX_REVOLUTIONS {
            return Err(format!(
                "protocol.motions × protocol.revolutions = {} × {} exceeds the limit of {MAX_REVOLUTIONS} revolutions",
                p.motions, p.revolutions
            ));
        }
        if p.discard >= p.revolutions {
            return Err(format!(
                "protocol.discard = {} leaves no revolution of {}",
                p.discard, p.revolutions
            ));
        }
        self.controller_config()
            .trajectory
            .check_sampling(p.control_dt)
            .map_err(|e| format!("controller.{e}"))?;
        if p.record_every > 0 {
            let period = self.controller_config().trajectory.period();
            let steps = (p.motions * p.revolutions) as f64 * period / p.control_dt;
            let recorded = steps / p.record_every as f64;
            if recorded > MAX_RECORDED_SAMPLES as f64 {
                return Err(format!(
                    "protocol.record_every = {}: the trial would record {recorded:.0} samples, over the limit of {MAX_RECORDED_SAMPLES}; record less often or set 0",
                    p.record_every
                ));
            }
        }
        if !(p.max_kinetic_energy > 0.0 && p.max_kinetic_energy.is_finite()) {
            return Err(format!(
                "protocol.max_kinetic_energy = {}: must be positive and finite",
                p.max_kinetic_energy
            ));
        }
        in_range("protocol.max_fault_share", p.max_fault_share, 0.0, 1.0)
    }

    /// A given controller must describe the same condition the label names.
    fn agrees(&self, ctl: &ControllerConfig, n: usize) -> Result<(), String> {
        let cond = &self.condition;
        let hint =
            "change the condition to match, or drop [controller] to use the condition's preset";
        let w = match &ctl.projector.weighting {
            WeightingSpec::Name(w) => w.name().to_string(),
            WeightingSpec::Matrix(_) => "(matrix)".into(),
        };
        if w != cond.weighting.name() {
            return Err(format!(
                "controller.projector.weighting = \"{w}\" but condition.weighting = \"{}\": {hint}",
                cond.weighting
            ));
        }
        let dims = ctl.task.directions.len();
        let expected = match cond.nullspace {
            Nullspace::OneD => n.saturating_sub(1),
            Nullspace::FourD => n.saturating_sub(4),
        };
        if dims != expected {
            return Err(format!(
                "controller.task.directions has {dims} directions (a {}D nullspace on {n} joints) but condition.nullspace = {}: {hint}",
                n.saturating_sub(dims),
                cond.nullspace.name()
            ));
        }
        let period = cond.controller.period();
        if ctl.trajectory.period() != period {
            return Err(format!(
                "controller.trajectory.period = {} but condition.controller = {} runs at {period} s/rev: {hint}",
                ctl.trajectory.period(),
                cond.controller.name()
            ));
        }
        Ok(())
    }
}
