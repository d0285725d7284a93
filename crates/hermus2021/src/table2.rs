//! Table II of the paper: the gains of its controllers, as [`ControllerConfig`] presets.
//!
//! `paper-1d` controls the 6D pose of the iiwa7's tool (1D nullspace), `paper-4d` its
//! translation (4D nullspace); the `-low` versions use the low joint stiffness of Table II
//! (0.1 K_q, √0.1 B_q for 1D; 0.3 K_q, √0.3 B_q for 4D). All: W = I, the crank (a 0.1 m
//! horizontal circle about the tool's position at q₀, 13 s per revolution, the tool pointing
//! down).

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
            rest_deg: None,
        },
        levels: Vec::new(),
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
