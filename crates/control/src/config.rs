//! The controller as data: a TOML/serde description, the paper's presets (Table II), and
//! validation whose errors name the field and the value.

use crate::controller::{Controller, FrictionCompensation, TargetSource};
use crate::impedance::{damping_from_ratio, JointImpedance, TaskImpedance};
use crate::projector::{
    Projector, WeightingError, WeightingMatrix, DEFAULT_MIN_RECIPROCAL_CONDITION,
};
use crate::trajectory::CrankTrajectory;
use nalgebra::{DMatrix, DVector, Vector6};
use rbd::{Data, Directions, Model, Reference};
use serde::{Deserialize, Serialize};

/// The full controller description.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerConfig {
    /// Task 1.
    pub task: TaskConfig,
    /// Task 2.
    pub joint: JointConfig,
    /// Composition.
    #[serde(default)]
    pub projector: ProjectorConfig,
    /// Compensation from the controller's model.
    #[serde(default)]
    pub compensation: CompensationConfig,
    /// Limits.
    #[serde(default)]
    pub limits: LimitsConfig,
    /// The crank trajectory of the target.
    #[serde(default)]
    pub trajectory: TrajectoryConfig,
}

/// Task 1: a task impedance on a frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskConfig {
    /// Frame name.
    #[serde(default = "default_frame")]
    pub frame: String,
    /// Controlled directions, any of x, y, z, rx, ry, rz.
    pub directions: Vec<String>,
    /// Stiffness per direction [N/m or N·m/rad].
    pub stiffness: Vec<f64>,
    /// Damping per direction [N·s/m or N·m·s/rad]; or give `damping_ratio`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<Vec<f64>>,
    /// Damping ratio ζ, b = 2ζ√(k m) with m from the diagonal of Λ at the rest pose (12), (13).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    /// Damp velocity relative to the target's (the paper: false, absolute velocity).
    #[serde(default)]
    pub track_target_velocity: bool,
}

/// Task 2: the joint impedance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointConfig {
    /// K_q diagonal [N·m/rad].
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
            weighting: WeightingSpec::Name("I".into()),
            min_reciprocal_condition: DEFAULT_MIN_RECIPROCAL_CONDITION,
        }
    }
}

/// A weighting matrix by name or by value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum WeightingSpec {
    /// 0, I, M, B or K.
    Name(String),
    /// A user matrix, by rows.
    Matrix(Vec<Vec<f64>>),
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
}

/// The crank trajectory: circle of `radius` about the frame's position at q₀, period `period`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryConfig {
    /// Radius [m].
    pub radius: f64,
    /// Period [s].
    pub period: f64,
}

impl Default for TrajectoryConfig {
    fn default() -> Self {
        Self {
            radius: 0.1,
            period: 13.0,
        }
    }
}

fn default_frame() -> String {
    "tool".into()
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

fn bad(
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

/// The names of the built-in presets (Table II).
pub const PRESETS: [&str; 4] = ["paper-1d", "paper-4d", "paper-1d-low", "paper-4d-low"];

const KX: [f64; 6] = [1800.0, 1800.0, 2000.0, 260.0, 260.0, 100.0];
const BX: [f64; 6] = [43.3, 31.68, 37.19, 3.0, 3.4, 1.6];
const KQ: [f64; 7] = [10.0, 10.0, 10.0, 10.0, 5.0, 5.0, 1.0];
const BQ: [f64; 7] = [2.5, 3.6, 2.1, 2.1, 0.3, 0.2, 0.1];

impl ControllerConfig {
    /// A preset of Table II: `paper-1d` (6D task, 1D nullspace), `paper-4d` (translation
    /// only, 4D nullspace), and their low-stiffness versions (0.1 K_q, √0.1 B_q for 1D; 0.3 K_q,
    /// √0.3 B_q for 4D). Weighting W = I, period 13 s.
    pub fn preset(name: &str) -> Result<Self, ConfigError> {
        let (dims, scale) = match name {
            "paper-1d" => (6, 1.0),
            "paper-4d" => (3, 1.0),
            "paper-1d-low" => (6, 0.1),
            "paper-4d-low" => (3, 0.3),
            other => {
                return Err(bad(
                    "preset",
                    other,
                    format!("unknown preset; expected one of {}", PRESETS.join(", ")),
                ))
            }
        };
        let names = ["x", "y", "z", "rx", "ry", "rz"];
        Ok(Self {
            task: TaskConfig {
                frame: default_frame(),
                directions: names[..dims].iter().map(|s| s.to_string()).collect(),
                stiffness: KX[..dims].to_vec(),
                damping: Some(BX[..dims].to_vec()),
                damping_ratio: None,
                track_target_velocity: false,
            },
            joint: JointConfig {
                stiffness: KQ.iter().map(|k| k * scale).collect(),
                damping: Some(BQ.iter().map(|b| b * f64::sqrt(scale)).collect()),
                damping_ratio: None,
                rest_deg: None,
            },
            projector: ProjectorConfig::default(),
            compensation: CompensationConfig::default(),
            limits: LimitsConfig::default(),
            trajectory: TrajectoryConfig::default(),
        })
    }

    /// A controller for any arm, sized from its model at its home configuration: Task 1 on the
    /// tip of the longest chain ([`Model::tip_frame`]) in the directions the arm can move there
    /// (translation first, at most n), 500 N/m and 50 N·m/rad, damping ratio 0.7 through the
    /// task inertia (12); Task 2 with k_j = (2π · 0.5 Hz)² M_jj(q_home) — each joint alone would
    /// swing at 0.5 Hz — and damping ratio 0.7 (13); W = I; a 0.1 m, 13 s circle.
    pub fn generic(model: &Model) -> Self {
        let names = ["x", "y", "z", "rx", "ry", "rz"];
        let home = default_rest(model);
        let mut data = Data::new(model);
        let frame = model.tip_frame();
        rbd::forward_kinematics(model, &mut data, &home);
        rbd::frame_jacobian(model, &mut data, frame, Reference::Base);
        let scale = data.jacobian.abs().max().max(1e-12);
        let movable: Vec<usize> = (0..6)
            .filter(|&r| data.jacobian.row(r).norm() > 1e-9 * scale)
            .take(model.nv())
            .collect();
        rbd::crba_from_kinematics(model, &mut data);
        let omega = 2.0 * std::f64::consts::PI * 0.5;
        Self {
            task: TaskConfig {
                frame: model.frames[frame].name.clone(),
                directions: movable.iter().map(|&r| names[r].to_string()).collect(),
                stiffness: movable
                    .iter()
                    .map(|&r| if r < 3 { 500.0 } else { 50.0 })
                    .collect(),
                damping: None,
                damping_ratio: Some(0.7),
                track_target_velocity: false,
            },
            joint: JointConfig {
                stiffness: (0..model.nv())
                    .map(|j| omega * omega * data.mass_matrix[(j, j)].max(1e-6))
                    .collect(),
                damping: None,
                damping_ratio: Some(0.7),
                rest_deg: None,
            },
            projector: ProjectorConfig::default(),
            compensation: CompensationConfig::default(),
            limits: LimitsConfig::default(),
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
            WeightingSpec::Name(s) => match s.as_str() {
                "0" => WeightingMatrix::Superposition,
                "I" => WeightingMatrix::Identity,
                "M" => WeightingMatrix::MassMatrix,
                "B" | "Bq" => WeightingMatrix::JointDamping,
                "K" | "Kq" => WeightingMatrix::JointStiffness,
                other => {
                    return Err(bad(
                        field,
                        format!("\"{other}\""),
                        "unknown weighting; expected 0, I, M, B, K or a matrix",
                    ))
                }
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
        let frame = model.frame_id(&self.task.frame).map_err(|e| {
            bad(
                "task.frame",
                format!("\"{}\"", self.task.frame),
                e.to_string(),
            )
        })?;
        let mut rows = Vec::new();
        for (i, d) in self.task.directions.iter().enumerate() {
            let r = match d.as_str() {
                "x" => 0,
                "y" => 1,
                "z" => 2,
                "rx" => 3,
                "ry" => 4,
                "rz" => 5,
                _ => {
                    return Err(bad(
                        format!("task.directions[{i}]"),
                        format!("\"{d}\""),
                        "unknown direction; expected x, y, z, rx, ry or rz",
                    ))
                }
            };
            if rows.contains(&r) {
                return Err(bad(
                    format!("task.directions[{i}]"),
                    format!("\"{d}\""),
                    "direction listed twice",
                ));
            }
            rows.push(r);
        }
        let directions = Directions::from_rows(&rows)
            .ok_or_else(|| bad("task.directions", "[]", "at least one direction is needed"))?;
        let m = rows.len();
        let kx = positive("task.stiffness", &self.task.stiffness, m)?;
        let rest = match &self.joint.rest_deg {
            Some(v) => DVector::from_iterator(
                n,
                finite("joint.rest_deg", v, n)?
                    .iter()
                    .map(|d| d.to_radians()),
            ),
            None => default_rest(model),
        };
        let kq = positive("joint.stiffness", &self.joint.stiffness, n)?;
        let mut data = Data::new(model);
        rbd::forward_kinematics(model, &mut data, &rest);
        let pose_q0 = rbd::frame_jacobian(model, &mut data, frame, Reference::Base);
        rbd::crba_from_kinematics(model, &mut data);
        rbd::factor_mass_matrix(&mut data).map_err(|e| bad("model", &model.name, e.to_string()))?;
        let bx = match (&self.task.damping, self.task.damping_ratio) {
            (Some(b), None) => non_negative("task.damping", b, m)?,
            (None, Some(z)) => {
                let z = ratio("task.damping_ratio", z)?;
                let jac = data.jacobian.clone();
                let lam = rbd::task_inertia(&mut data, &jac, directions).map_err(|e| {
                    bad(
                        "task.damping_ratio",
                        z,
                        format!("task inertia at the rest pose: {e}"),
                    )
                })?;
                (0..m)
                    .map(|i| damping_from_ratio(kx[i], lam[(i, i)], z))
                    .collect()
            }
            _ => {
                return Err(bad(
                    "task.damping",
                    "(missing or doubled)",
                    "give exactly one of task.damping and task.damping_ratio",
                ))
            }
        };
        let bq = match (&self.joint.damping, self.joint.damping_ratio) {
            (Some(b), None) => non_negative("joint.damping", b, n)?,
            (None, Some(z)) => {
                let z = ratio("joint.damping_ratio", z)?;
                (0..n)
                    .map(|j| damping_from_ratio(kq[j], data.mass_matrix[(j, j)], z))
                    .collect()
            }
            _ => {
                return Err(bad(
                    "joint.damping",
                    "(missing or doubled)",
                    "give exactly one of joint.damping and joint.damping_ratio",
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
        let tr = &self.trajectory;
        if !(tr.radius.is_finite() && tr.radius >= 0.0) {
            return Err(bad(
                "trajectory.radius",
                tr.radius,
                "must be a non-negative number",
            ));
        }
        if !(tr.period.is_finite() && tr.period > 0.0) {
            return Err(bad("trajectory.period", tr.period, "must be positive"));
        }
        let mut stiffness = Vector6::zeros();
        let mut damping = Vector6::zeros();
        for (i, &r) in rows.iter().enumerate() {
            stiffness[r] = kx[i];
            damping[r] = bx[i];
        }
        let task = TaskImpedance {
            frame,
            directions,
            stiffness,
            damping,
            track_target_velocity: self.task.track_target_velocity,
        };
        let joint = JointImpedance {
            stiffness: DVector::from_vec(kq),
            damping: DVector::from_vec(bq),
            rest,
        };
        let target = TargetSource::Crank(CrankTrajectory::new(&pose_q0, tr.radius, tr.period));
        let mut c = Controller::new(model.clone(), task, joint, target, projector);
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
        Ok(c)
    }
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
