//! The controller as data: a TOML/serde description, one sized from any model
//! ([`ControllerConfig::generic`]), and validation whose errors name the field and the value.

use crate::avoidance::LimitAvoidance;
use crate::controller::{Controller, FrictionCompensation, TargetSource};
use crate::impedance::{damping_from_ratio, JointImpedance, Target, TaskImpedance};
use crate::projector::{
    Projector, WeightingError, WeightingMatrix, DEFAULT_MIN_RECIPROCAL_CONDITION,
};
use crate::sizing;
use crate::stack::{Level, Stack, StackMethod};
pub use crate::trajectory_config::{
    TrajectoryConfig, TrajectoryKind, MAX_WAYPOINTS, MAX_WAYPOINT_BYTES, MIN_STEPS_PER_MOTION,
};
use nalgebra::{DMatrix, DVector, Vector6};
use rbd::{Data, Directions, Model, Reference};
use serde::{Deserialize, Serialize};

/// The full controller description.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerConfig {
    /// Task 1; left out: the directions the frame can move in, sized from the model.
    #[serde(default)]
    pub task: TaskConfig,
    /// Task 2; left out: sized from the model.
    #[serde(default)]
    pub joint: JointConfig,
    /// Task levels between Task 1 and the joint impedance, highest priority first, each
    /// holding its frame's pose at the rest pose (e.g. an elbow): a priority stack, each level
    /// in the nullspace of all above it (augmented, with `projector.weighting`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub levels: Vec<TaskConfig>,
    /// Joint-limit avoidance, added to Task 2 and projected with it; left out: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limit_avoidance: Option<LimitAvoidanceConfig>,
    /// An energy tank on the torque below Task 1 ([`EnergyTank`](crate::EnergyTank)); left
    /// out: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tank: Option<TankConfig>,
    /// Composition.
    #[serde(default)]
    pub projector: ProjectorConfig,
    /// Compensation from the controller's model.
    #[serde(default)]
    pub compensation: CompensationConfig,
    /// Limits.
    #[serde(default)]
    pub limits: LimitsConfig,
    /// The target's trajectory.
    #[serde(default)]
    pub trajectory: TrajectoryConfig,
}

/// Task 1: a task impedance on a frame.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskConfig {
    /// Frame name; default the tip of the model's longest chain ([`Model::tip_frame`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame: Option<String>,
    /// Controlled directions, any of x, y, z, rx, ry, rz; none given: every direction the
    /// frame can move in at the rest pose (translation first, at most n).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub directions: Vec<String>,
    /// Stiffness per direction [N/m or N·m/rad]; none given: sized from the model
    /// ([`crate::sizing`]), with its damping unless one is given.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stiffness: Vec<f64>,
    /// Damping per direction [N·s/m or N·m·s/rad]; or give `damping_ratio`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<Vec<f64>>,
    /// Damping ratio ζ, b = 2ζ√(k m) with m from the diagonal of Λ at the rest pose (12), (13).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    /// Damp velocity relative to the target's (default false: absolute velocity).
    #[serde(default)]
    pub track_target_velocity: bool,
}

/// Task 2: the joint impedance.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointConfig {
    /// K_q diagonal [N·m/rad]; none given: sized from the model ([`crate::sizing`]), with
    /// its damping unless one is given.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stiffness: Vec<f64>,
    /// B_q diagonal [N·m·s/rad]; or give `damping_ratio`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<Vec<f64>>,
    /// ζ with m from the diagonal of M(q₀).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    /// Rest pose q₀ [deg]; default the model's home configuration.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rest_deg: Option<Vec<f64>>,
    /// The frequency each sized joint spring swings at on its mobility [Hz], in (0, 10];
    /// default 0.5 ([`crate::sizing`]). Only where the stiffness is sized.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frequency_hz: Option<f64>,
}

/// The energy tank below Task 1 ([`crate::EnergyTank`]). Its defaults are ours: a floor and a
/// ceiling as in Ferraguti et al.'s experiment (0.1 J, 10 J), 1 J at the start.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TankConfig {
    /// Energy at the start of each motion [J].
    #[serde(default = "tank_initial")]
    pub initial: f64,
    /// The valve keeps the tank above this [J].
    #[serde(default = "tank_floor")]
    pub floor: f64,
    /// Energy returned beyond this is dissipated, not stored [J].
    #[serde(default = "tank_ceiling")]
    pub ceiling: f64,
}

fn tank_initial() -> f64 {
    1.0
}
fn tank_floor() -> f64 {
    0.1
}
fn tank_ceiling() -> f64 {
    10.0
}

impl Default for TankConfig {
    fn default() -> Self {
        Self {
            initial: tank_initial(),
            floor: tank_floor(),
            ceiling: tank_ceiling(),
        }
    }
}

impl TankConfig {
    /// The tank for `n` joints, its numbers checked: 0 ≤ floor ≤ initial ≤ ceiling, finite.
    fn build(&self, n: usize) -> Result<crate::EnergyTank, ConfigError> {
        for (k, v) in [
            ("initial", self.initial),
            ("floor", self.floor),
            ("ceiling", self.ceiling),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(
                    format!("tank.{k}"),
                    v,
                    "must be a finite number ≥ 0 [J]",
                ));
            }
        }
        if self.floor > self.initial || self.initial > self.ceiling {
            return Err(bad(
                "tank",
                format!(
                    "floor {} J, initial {} J, ceiling {} J",
                    self.floor, self.initial, self.ceiling
                ),
                "needs floor ≤ initial ≤ ceiling",
            ));
        }
        Ok(crate::EnergyTank::new(
            n,
            self.initial,
            self.floor,
            self.ceiling,
        ))
    }
}

/// Joint-limit avoidance ([`LimitAvoidance`]): a one-sided spring-damper in a zone at each end
/// of every limited joint's range, in Task 2's level.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitAvoidanceConfig {
    /// The zone's width as a fraction of the joint's range, in [0, 0.5); 0 turns it off.
    /// Default 0.1 ([`sizing::AVOIDANCE_ZONE`], ours).
    #[serde(default = "default_zone")]
    pub zone: f64,
    /// k per joint [N·m/rad]; 0 for a joint without limits; none given: sized from the model
    /// ([`sizing::limit_avoidance`]), with its damping unless one is given.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stiffness: Vec<f64>,
    /// b per joint at full depth [N·m·s/rad].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<Vec<f64>>,
}

impl Default for LimitAvoidanceConfig {
    fn default() -> Self {
        Self {
            zone: sizing::AVOIDANCE_ZONE,
            stiffness: Vec::new(),
            damping: None,
        }
    }
}

fn default_zone() -> f64 {
    sizing::AVOIDANCE_ZONE
}

impl LimitAvoidanceConfig {
    /// The avoidance on `model` with M at the rest pose `mass`; None if the zone is 0.
    fn build(
        &self,
        model: &Model,
        mass: &DMatrix<f64>,
    ) -> Result<Option<LimitAvoidance>, ConfigError> {
        let n = model.nv();
        let f = "limit_avoidance";
        if !(self.zone.is_finite() && (0.0..0.5).contains(&self.zone)) {
            return Err(bad(
                format!("{f}.zone"),
                self.zone,
                "must be in [0, 0.5) (a fraction of each joint's range)",
            ));
        }
        let (lower, upper) = (model.lower_limits(), model.upper_limits());
        let limited = |j: usize| (upper[j] - lower[j]).is_finite();
        if self.zone == 0.0 {
            if !self.stiffness.is_empty() || self.damping.is_some() {
                return Err(bad(
                    format!("{f}.zone"),
                    0,
                    "zone = 0 turns the avoidance off, but gains are given",
                ));
            }
            return Ok(None);
        }
        let sized = self.stiffness.is_empty();
        let (k, sized_b) = if sized {
            sizing::limit_avoidance(mass)
        } else {
            (
                non_negative(&format!("{f}.stiffness"), &self.stiffness, n)?,
                Vec::new(),
            )
        };
        let b = match &self.damping {
            Some(b) => non_negative(&format!("{f}.damping"), b, n)?,
            None if sized => sized_b,
            None => {
                return Err(bad(
                    format!("{f}.damping"),
                    "(missing)",
                    "give the damping with the stiffness (or leave out both, to size them from the model)",
                ))
            }
        };
        for j in (0..n).filter(|&j| !limited(j)) {
            if !sized && (k[j] > 0.0 || b[j] > 0.0) {
                return Err(bad(
                    format!("{f}.stiffness[{j}]"),
                    k[j],
                    format!(
                        "joint {} has no position limits, so no zone: give 0",
                        model.joints[j].name
                    ),
                ));
            }
        }
        // A joint without limits gets no zone, so its gains are never used: store 0.
        let gain = |v: Vec<f64>| {
            DVector::from_iterator(
                n,
                v.into_iter()
                    .enumerate()
                    .map(|(j, x)| if limited(j) { x } else { 0.0 }),
            )
        };
        Ok(Some(LimitAvoidance::new(
            &lower,
            &upper,
            self.zone,
            gain(k),
            gain(b),
        )))
    }
}

/// The projector.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProjectorConfig {
    /// "0", "I", "M", "B", "K", or a symmetric positive definite matrix (rows).
    pub weighting: WeightingSpec,
    /// ρ₀ of the damped fallback.
    #[serde(default = "default_rho0")]
    pub min_reciprocal_condition: f64,
}

impl Default for ProjectorConfig {
    fn default() -> Self {
        Self {
            weighting: WeightingSpec::Name(Weighting::Identity),
            min_reciprocal_condition: DEFAULT_MIN_RECIPROCAL_CONDITION,
        }
    }
}

/// A weighting matrix by name or by value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged, try_from = "RawWeighting")]
pub enum WeightingSpec {
    /// 0, I, M, B or K.
    Name(Weighting),
    /// A user matrix, by rows.
    Matrix(Vec<Vec<f64>>),
}

/// What a file may hold for a weighting, before the name is checked.
#[derive(Deserialize)]
#[serde(untagged)]
enum RawWeighting {
    Name(String),
    Matrix(Vec<Vec<f64>>),
}

impl TryFrom<RawWeighting> for WeightingSpec {
    type Error = String;
    fn try_from(raw: RawWeighting) -> Result<Self, String> {
        match raw {
            RawWeighting::Name(s) => s
                .parse()
                .map(WeightingSpec::Name)
                .map_err(|e| format!("{e} (or a matrix, by rows)")),
            RawWeighting::Matrix(m) => Ok(WeightingSpec::Matrix(m)),
        }
    }
}

/// A weighting matrix by name, one spelling: "0" (superposition, W⁻¹ = 0),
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
    /// All five: 0, I, M, B, K.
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

/// Gravity and friction compensation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompensationConfig {
    /// Add g(q).
    #[serde(default = "yes")]
    pub gravity: bool,
    /// Optional friction compensation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction: Option<FrictionConfig>,
}

impl Default for CompensationConfig {
    fn default() -> Self {
        Self {
            gravity: true,
            friction: None,
        }
    }
}

/// τ_f = f_c tanh(q̇/v_s) + f_v q̇.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionConfig {
    /// Coulomb friction per joint [N·m].
    pub coulomb: Vec<f64>,
    /// Viscous friction per joint [N·m·s/rad].
    pub viscous: Vec<f64>,
    /// Smoothing velocity [rad/s].
    pub velocity_scale: f64,
}

/// Torque limits.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsConfig {
    /// Per-joint torque limit [N·m]; default the model's effort limits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torque: Option<Vec<f64>>,
    /// Torque-rate limit [N·m/s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torque_rate: Option<f64>,
    /// The damping guard's bound on T λ_max(M⁻¹ D) ([`crate::DampingGuard`]), 0 off. Default:
    /// 1 (ours, half the divergence bound of a held damper) where a gain is sized from the
    /// model, which the guard then checks the gains against away from the rest pose; off where
    /// every gain is given, as they were tuned on a robot whose inertia the model may miss
    /// (rotor inertia, which a URDF leaves out: `docs/design.md`, damping guard). Not available with `levels`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_rate: Option<f64>,
}

fn default_rho0() -> f64 {
    DEFAULT_MIN_RECIPROCAL_CONDITION
}
fn yes() -> bool {
    true
}

/// An invalid configuration: the field, the value and what is wrong.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field} = {value}: {problem}")]
pub struct ConfigError {
    /// Dotted field path, e.g. `task.stiffness[2]`.
    pub field: String,
    /// The offending value as written.
    pub value: String,
    /// What is wrong with it.
    pub problem: String,
}

pub(crate) fn bad(
    field: impl Into<String>,
    value: impl std::fmt::Display,
    problem: impl Into<String>,
) -> ConfigError {
    ConfigError {
        field: field.into(),
        value: value.to_string(),
        problem: problem.into(),
    }
}

impl ControllerConfig {
    /// A controller for any arm, sized from its model at its home configuration
    /// ([`crate::sizing`]): Task 1 on the tip of the longest chain ([`Model::tip_frame`]) in
    /// the directions the arm can move there (translation first, at most n) at 5 Hz, Task 2 on
    /// every joint at 0.5 Hz, ζ = 0.7; W = I; the damping guard on (`limits.damping_rate` = 1);
    /// a 0.1 m, 13 s circle through the rest position in the base x–y plane. The same as a
    /// config that leaves the gains out.
    pub fn generic(model: &Model) -> Self {
        Self::generic_at(model, model.tip_frame())
    }

    /// [`Self::generic`] on the frame with index `frame`.
    pub fn generic_at(model: &Model, frame: usize) -> Self {
        let names = ["x", "y", "z", "rx", "ry", "rz"];
        let home = default_rest(model);
        let mut data = Data::new(model);
        rbd::forward_kinematics(model, &mut data, &home);
        rbd::frame_jacobian(model, &mut data, frame, Reference::Base);
        let movable = sizing::movable_rows(&data.jacobian, model.nv());
        rbd::crba_from_kinematics(model, &mut data);
        let (kx, bx) = sizing::task(&data.jacobian, &data.mass_matrix, &movable);
        let (kq, bq) = sizing::joint(model, &data.mass_matrix);
        Self {
            task: TaskConfig {
                frame: Some(model.frames[frame].name.clone()),
                directions: movable.iter().map(|&r| names[r].to_string()).collect(),
                stiffness: kx,
                damping: Some(bx),
                damping_ratio: None,
                track_target_velocity: false,
            },
            joint: JointConfig {
                stiffness: kq,
                damping: Some(bq),
                damping_ratio: None,
                rest_deg: None,
                frequency_hz: None,
            },
            levels: Vec::new(),
            limit_avoidance: None,
            tank: None,
            projector: ProjectorConfig::default(),
            compensation: CompensationConfig::default(),
            limits: LimitsConfig {
                damping_rate: Some(crate::DampingGuard::DEFAULT_BOUND),
                ..LimitsConfig::default()
            },
            trajectory: TrajectoryConfig::default(),
        }
    }

    /// Parses TOML; syntax errors carry the line and column.
    pub fn from_toml(text: &str) -> Result<Self, ConfigError> {
        toml::from_str(text).map_err(|e| bad("config", "(TOML)", e.to_string()))
    }

    /// The weighting matrix this config names.
    pub fn weighting(&self, n: usize) -> Result<WeightingMatrix, ConfigError> {
        let field = "projector.weighting";
        Ok(match &self.projector.weighting {
            WeightingSpec::Name(w) => match w {
                Weighting::Zero => WeightingMatrix::Superposition,
                Weighting::Identity => WeightingMatrix::Identity,
                Weighting::Mass => WeightingMatrix::MassMatrix,
                Weighting::Damping => WeightingMatrix::JointDamping,
                Weighting::Stiffness => WeightingMatrix::JointStiffness,
            },
            WeightingSpec::Matrix(rows) => {
                if rows.len() != n || rows.iter().any(|r| r.len() != n) {
                    return Err(bad(
                        field,
                        format!("{} rows", rows.len()),
                        format!("W must be {n}×{n}"),
                    ));
                }
                WeightingMatrix::Custom(DMatrix::from_fn(n, n, |i, j| rows[i][j]))
            }
        })
    }

    /// Validates against `model` and builds the controller.
    pub fn build(&self, model: &Model) -> Result<Controller, ConfigError> {
        let n = model.nv();
        let rest = match &self.joint.rest_deg {
            Some(v) => DVector::from_iterator(
                n,
                finite("joint.rest_deg", v, n)?
                    .iter()
                    .map(|d| d.to_radians()),
            ),
            None => default_rest(model),
        };
        let mut data = Data::new(model);
        rbd::forward_kinematics(model, &mut data, &rest);
        rbd::crba_from_kinematics(model, &mut data);
        rbd::factor_mass_matrix(&mut data).map_err(|e| {
            let massless = model.massless_joints();
            let why = if massless.is_empty() {
                e.to_string()
            } else {
                format!(
                    "{e}: joints {} move no mass (no <inertial> on their links or below: a kinematics-only URDF?); the controller needs the arm's masses",
                    massless.join(", ")
                )
            };
            bad("model", &model.name, why)
        })?;
        let (task, pose_q0) = task_impedance(&self.task, "task", model, &mut data)?;
        let sized_task = self.task.stiffness.is_empty();
        let sized_joint = self.joint.stiffness.is_empty();
        let omega = match self.joint.frequency_hz {
            None => sizing::JOINT_OMEGA,
            Some(f) if !sized_joint => {
                return Err(bad(
                    "joint.frequency_hz",
                    f,
                    "sizes the joint springs: leave out joint.stiffness (and its damping), or leave out this key",
                ))
            }
            Some(f) if f > 0.0 && f <= sizing::JOINT_OMEGA_MAX / (2.0 * std::f64::consts::PI) => {
                2.0 * std::f64::consts::PI * f
            }
            Some(f) => return Err(bad("joint.frequency_hz", f, "must be in (0, 10] Hz")),
        };
        let (kq, sized_bq) = if sized_joint {
            sizing::joint_at(model, &data.mass_matrix, omega)
        } else {
            (
                positive("joint.stiffness", &self.joint.stiffness, n)?,
                Vec::new(),
            )
        };
        let bq = match (&self.joint.damping, self.joint.damping_ratio) {
            (Some(b), None) => non_negative("joint.damping", b, n)?,
            (None, Some(z)) => {
                let z = ratio("joint.damping_ratio", z)?;
                (0..n)
                    .map(|j| damping_from_ratio(kq[j], data.mass_matrix[(j, j)], z))
                    .collect()
            }
            (None, None) if sized_joint => sized_bq,
            _ => {
                return Err(bad(
                    "joint.damping",
                    "(missing or doubled)",
                    "give exactly one of joint.damping and joint.damping_ratio (or leave out the stiffness too, to size both from the model)",
                ))
            }
        };
        let weighting = self.weighting(n)?;
        if weighting == WeightingMatrix::JointDamping {
            if let Some(j) = bq.iter().position(|b| *b <= 0.0) {
                return Err(bad(
                    format!("joint.damping[{j}]"),
                    bq[j],
                    "W = B_q needs positive joint damping",
                ));
            }
        }
        let mut projector = Projector::new(weighting, n, 6)
            .map_err(|e: WeightingError| bad("projector.weighting", "(matrix)", e.to_string()))?;
        let rho0 = self.projector.min_reciprocal_condition;
        if !(rho0 > 0.0 && rho0 < 1.0) {
            return Err(bad(
                "projector.min_reciprocal_condition",
                rho0,
                "must be in (0, 1)",
            ));
        }
        projector.min_reciprocal_condition = rho0;
        let trajectory = self.trajectory.build(&pose_q0)?;
        let avoidance = match &self.limit_avoidance {
            Some(a) => a.build(model, &data.mass_matrix)?,
            None => None,
        };
        let joint = JointImpedance {
            stiffness: DVector::from_vec(kq),
            damping: DVector::from_vec(bq),
            rest,
            avoidance,
        };
        let target = TargetSource::Trajectory(trajectory);
        // Intermediate levels: each holds its frame's pose at the rest pose.
        let mut levels = vec![Level::Task(task.clone(), target.clone())];
        for (i, cfg) in self.levels.iter().enumerate() {
            let (t, pose) = task_impedance(cfg, &format!("levels[{i}]"), model, &mut data)?;
            let held = TargetSource::Fixed(Target::fixed(pose.translation, pose.rotation));
            levels.push(Level::Task(t, held));
        }
        let stack = if self.levels.is_empty() {
            None
        } else {
            levels.push(Level::Joint(joint.clone()));
            let mut s = Stack::new(
                levels,
                StackMethod::Augmented,
                projector.weighting.clone(),
                n,
            )
            .map_err(|e| bad("projector.weighting", "(matrix)", e.to_string()))?;
            s.set_min_reciprocal_condition(rho0);
            Some(s)
        };
        let mut c = Controller::new(model.clone(), task, joint, target, projector);
        c.stack = stack;
        c.gravity_compensation = self.compensation.gravity;
        if let Some(f) = &self.compensation.friction {
            if !(f.velocity_scale.is_finite() && f.velocity_scale > 0.0) {
                return Err(bad(
                    "compensation.friction.velocity_scale",
                    f.velocity_scale,
                    "must be positive",
                ));
            }
            c.friction = Some(FrictionCompensation {
                coulomb: DVector::from_vec(non_negative(
                    "compensation.friction.coulomb",
                    &f.coulomb,
                    n,
                )?),
                viscous: DVector::from_vec(non_negative(
                    "compensation.friction.viscous",
                    &f.viscous,
                    n,
                )?),
                velocity_scale: f.velocity_scale,
            });
        }
        if let Some(t) = &self.limits.torque {
            c.torque_limit = DVector::from_vec(positive("limits.torque", t, n)?);
        }
        if let Some(r) = self.limits.torque_rate {
            if r.is_nan() || r <= 0.0 {
                return Err(bad("limits.torque_rate", r, "must be positive"));
            }
            c.torque_rate_limit = Some(r);
        }
        c.tank = self.tank.as_ref().map(|t| t.build(n)).transpose()?;
        c.damping_guard = match self.limits.damping_rate {
            Some(b) if !(b.is_finite() && b >= 0.0) => {
                return Err(bad(
                    "limits.damping_rate",
                    b,
                    "must be a finite number ≥ 0 (0 turns the guard off)",
                ))
            }
            Some(b) if b > 0.0 && !self.levels.is_empty() => {
                return Err(bad(
                    "limits.damping_rate",
                    b,
                    "the damping guard acts on Task 1 and the joint impedance only: leave it out (or 0) with levels",
                ))
            }
            Some(0.0) => None,
            _ if !self.levels.is_empty() => None,
            Some(b) => Some(crate::DampingGuard::new(n, b)),
            None if sized_task || sized_joint => {
                Some(crate::DampingGuard::new(n, crate::DampingGuard::DEFAULT_BOUND))
            }
            None => None,
        };
        Ok(c)
    }
}

/// A task impedance from its config (`field` names it in errors: `task`, `levels[0]`, …) and
/// its frame's pose at the rest pose, sized from the model where the gains are left out;
/// `data` holds the kinematics and the factored M at the rest pose (its Jacobian and task
/// buffers are overwritten).
fn task_impedance(
    cfg: &TaskConfig,
    field: &str,
    model: &Model,
    data: &mut Data,
) -> Result<(TaskImpedance, rbd::Pose), ConfigError> {
    let n = model.nv();
    let frame = match &cfg.frame {
        Some(name) => model.frame_id(name).map_err(|e| {
            bad(
                format!("{field}.frame"),
                format!("\"{name}\""),
                e.to_string(),
            )
        })?,
        None => model.tip_frame(),
    };
    let mut rows = Vec::new();
    for (i, d) in cfg.directions.iter().enumerate() {
        let r = ["x", "y", "z", "rx", "ry", "rz"]
            .iter()
            .position(|x| x == d)
            .ok_or_else(|| {
                bad(
                    format!("{field}.directions[{i}]"),
                    format!("\"{d}\""),
                    "unknown direction; expected x, y, z, rx, ry or rz",
                )
            })?;
        if rows.contains(&r) {
            return Err(bad(
                format!("{field}.directions[{i}]"),
                format!("\"{d}\""),
                "direction listed twice",
            ));
        }
        rows.push(r);
    }
    let pose = rbd::frame_jacobian(model, data, frame, Reference::Base);
    // Left out: the directions the frame can move in, gains sized from the model at the rest
    // pose (crate::sizing).
    if rows.is_empty() {
        rows = sizing::movable_rows(&data.jacobian, n);
    }
    let directions = Directions::from_rows(&rows).ok_or_else(|| {
        bad(
            format!("{field}.directions"),
            "[]",
            "the frame cannot move at the rest pose",
        )
    })?;
    let m = rows.len();
    let sized = cfg.stiffness.is_empty();
    let (kx, sized_bx) = if sized {
        sizing::task(&data.jacobian, &data.mass_matrix, &rows)
    } else {
        (
            positive(&format!("{field}.stiffness"), &cfg.stiffness, m)?,
            Vec::new(),
        )
    };
    let bx = match (&cfg.damping, cfg.damping_ratio) {
        (Some(b), None) => non_negative(&format!("{field}.damping"), b, m)?,
        (None, Some(z)) => {
            let z = ratio(&format!("{field}.damping_ratio"), z)?;
            let jac = data.jacobian.clone();
            let lam = rbd::task_inertia(data, &jac, directions).map_err(|e| {
                bad(
                    format!("{field}.damping_ratio"),
                    z,
                    format!("task inertia at the rest pose: {e}"),
                )
            })?;
            (0..m)
                .map(|i| damping_from_ratio(kx[i], lam[(i, i)], z))
                .collect()
        }
        (None, None) if sized => sized_bx,
        _ => {
            return Err(bad(
                format!("{field}.damping"),
                "(missing or doubled)",
                format!("give exactly one of {field}.damping and {field}.damping_ratio (or leave out the stiffness too, to size both from the model)"),
            ))
        }
    };
    let mut stiffness = Vector6::zeros();
    let mut damping = Vector6::zeros();
    for (i, &r) in rows.iter().enumerate() {
        stiffness[r] = kx[i];
        damping[r] = bx[i];
    }
    Ok((
        TaskImpedance {
            frame,
            directions,
            stiffness,
            damping,
            track_target_velocity: cfg.track_target_velocity,
        },
        pose,
    ))
}

/// The rest pose used when the config gives none: the model's home configuration.
pub fn default_rest(model: &Model) -> DVector<f64> {
    DVector::from_fn(model.nv(), |j, _| model.home.get(j).copied().unwrap_or(0.0))
}

fn finite(field: &str, v: &[f64], n: usize) -> Result<Vec<f64>, ConfigError> {
    if v.len() != n {
        return Err(bad(
            field,
            format!("{v:?}"),
            format!("expected {n} values, got {}", v.len()),
        ));
    }
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(bad(format!("{field}[{i}]"), v[i], "not a finite number"));
    }
    Ok(v.to_vec())
}

fn positive(field: &str, v: &[f64], n: usize) -> Result<Vec<f64>, ConfigError> {
    let v = finite(field, v, n)?;
    if let Some(i) = v.iter().position(|x| *x <= 0.0) {
        return Err(bad(format!("{field}[{i}]"), v[i], "must be positive"));
    }
    Ok(v)
}

fn non_negative(field: &str, v: &[f64], n: usize) -> Result<Vec<f64>, ConfigError> {
    let v = finite(field, v, n)?;
    if let Some(i) = v.iter().position(|x| *x < 0.0) {
        return Err(bad(format!("{field}[{i}]"), v[i], "must not be negative"));
    }
    Ok(v)
}

fn ratio(field: &str, z: f64) -> Result<f64, ConfigError> {
    if z.is_finite() && z > 0.0 {
        Ok(z)
    } else {
        Err(bad(field, z, "must be positive"))
    }
}
