//! Table II of the paper: the gains of its controllers, as [`ControllerConfig`] presets that
//! carry their own rest pose, the paper's q₀ ([`Q0_DEG`]).
//!
//! `paper-1d` controls the 6D pose of the iiwa7's tool (1D nullspace), `paper-4d` its
//! translation (4D nullspace); the `-low` versions use the low joint stiffness of Table II
//! (0.1 K_q, √0.1 B_q for 1D; 0.3 K_q, √0.3 B_q for 4D). All: W = I, rest pose q₀, the crank
//! (a 0.1 m horizontal circle about the tool's position at q₀, 13 s per revolution, the tool
//! pointing down). A preset is the same controller on any model of the arm, built-in or
//! URDF; on a model with another joint count it is refused ([`for_model`]).

use control::{
    CompensationConfig, ConfigError, ControllerConfig, JointConfig, LimitsConfig, ProjectorConfig,
    TaskConfig, TrajectoryConfig,
};

/// The names of the presets.
pub const PRESETS: [&str; 4] = ["paper-1d", "paper-4d", "paper-1d-low", "paper-4d-low"];

/// K_x of Table II: x, y, z [N/m], rx, ry, rz [N·m/rad].
pub const KX: [f64; 6] = [1800.0, 1800.0, 2000.0, 260.0, 260.0, 100.0];
/// B_x of Table II [N·s/m, N·m·s/rad].
pub const BX: [f64; 6] = [43.3, 31.68, 37.19, 3.0, 3.4, 1.6];
/// K_q of Table II [N·m/rad].
pub const KQ: [f64; 7] = [10.0, 10.0, 10.0, 10.0, 5.0, 5.0, 1.0];
/// B_q of Table II [N·m·s/rad].
pub const BQ: [f64; 7] = [2.5, 3.6, 2.1, 2.1, 0.3, 0.2, 0.1];

/// The paper's nominal joint configuration q₀ [deg] (Table II): the presets' rest pose and the
/// anchor of their circle.
pub const Q0_DEG: [f64; 7] = [-56.16, -47.4, 87.7, 83.2, -42.1, -71.9, 28.8];

/// q₀ in radians.
pub fn q0() -> nalgebra::DVector<f64> {
    nalgebra::DVector::from_iterator(7, Q0_DEG.iter().map(|d| d.to_radians()))
}

/// The controller a command builds for `model` from `preset`: a Table II preset (checked
/// against the model's joint count), `generic` (sized from the model), or — none given —
/// `paper-1d` on an arm named `iiwa7…` and `generic` on any other. One resolver for the CLI
/// and the Python package.
pub fn for_model(
    preset: Option<&str>,
    spec: &str,
    model: &rbd::Model,
) -> Result<ControllerConfig, ConfigError> {
    let name = preset.unwrap_or(if spec.starts_with("iiwa7") {
        "paper-1d"
    } else {
        "generic"
    });
    if name == "generic" {
        return Ok(ControllerConfig::generic(model));
    }
    let c = self::preset(name)?;
    if model.nv() != Q0_DEG.len() {
        return Err(ConfigError {
            field: "preset".into(),
            value: name.into(),
            problem: format!(
                "Table II's controller of the {}-joint iiwa7 (its q₀ has {} angles); the model {} has {} joints",
                Q0_DEG.len(),
                Q0_DEG.len(),
                model.name,
                model.nv()
            ),
        });
    }
    Ok(c)
}

/// A preset by name; the error lists the names.
pub fn preset(name: &str) -> Result<ControllerConfig, ConfigError> {
    let (dims, scale) = match name {
        "paper-1d" => (6, 1.0),
        "paper-4d" => (3, 1.0),
        "paper-1d-low" => (6, 0.1),
        "paper-4d-low" => (3, 0.3),
        other => {
            return Err(ConfigError {
                field: "preset".into(),
                value: other.into(),
                problem: format!("unknown preset; expected one of {}", PRESETS.join(", ")),
            })
        }
    };
    let names = ["x", "y", "z", "rx", "ry", "rz"];
    Ok(ControllerConfig {
        task: TaskConfig {
            frame: Some("tool".into()),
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
            rest_deg: Some(Q0_DEG.to_vec()),
            frequency_hz: None,
        },
        levels: Vec::new(),
        limit_avoidance: None,
        tank: None,
        projector: ProjectorConfig::default(),
        compensation: CompensationConfig::default(),
        limits: LimitsConfig::default(),
        trajectory: TrajectoryConfig {
            radius: Some(0.1),
            period: Some(13.0),
            centered_at_rest: Some(true),
            orientation: Some("down".into()),
            ..TrajectoryConfig::default()
        },
    })
}
