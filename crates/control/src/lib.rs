//! # control — composable impedance controllers for redundant arms
//!
//! Task-space spring-dampers on a frame and a joint-space one, combined by superposition or by
//! nullspace projection with any weighting matrix (0, I, M, B_q, K_q or a user's), plus a
//! priority [`Stack`] of three or more levels; the target moves along a [`Trajectory`]. The
//! [`Controller`] turns a measured state into a finite, saturated torque; its description is
//! data ([`ControllerConfig`], TOML), sized from any model when not given. No simulation here;
//! nothing allocates in a step. The notation and the equation numbers follow the method's
//! source, Hermus et al., *Exploiting Redundancy to Facilitate Physical Interaction* (IEEE
//! T-RO, 2021).

#![warn(missing_docs)]

mod avoidance;
mod config;
mod conflict;
mod controller;
mod guard;
mod impedance;
mod projector;
mod report;
pub mod sizing;
mod stack;
mod tank;
mod trajectory;
mod trajectory_config;

pub use avoidance::LimitAvoidance;
pub use config::{
    default_rest, CompensationConfig, ConfigError, ControllerConfig, FrictionConfig, JointConfig,
    LimitAvoidanceConfig, LimitsConfig, ProjectorConfig, TankConfig, TaskConfig, TrajectoryConfig,
    TrajectoryKind, Weighting, WeightingSpec, MAX_WAYPOINTS, MAX_WAYPOINT_BYTES,
    MIN_STEPS_PER_MOTION,
};
pub use conflict::conflict_power;
pub use controller::{Command, ControlError, Controller, FrictionCompensation, TargetSource};
pub use guard::DampingGuard;
pub use impedance::{damping_from_ratio, JointImpedance, Target, TaskImpedance};
pub use projector::{
    Projector, ProjectorStatus, WeightingError, WeightingMatrix, DEFAULT_MIN_RECIPROCAL_CONDITION,
};
pub use rbd::spatial::rotation_vector;
pub use report::StepReport;
pub use stack::{Level, Stack, StackMethod};
pub use tank::EnergyTank;
pub use trajectory::{downward_orientation, Path, Trajectory};
