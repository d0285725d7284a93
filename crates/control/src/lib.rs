//! # control — composable impedance controllers for redundant arms
//!
//! The controllers of Hermus et al., *Exploiting Redundancy to Facilitate Physical Interaction*
//! (T-RO 2021): task-space spring-dampers on a frame, (9) and (10), and a joint-space one (14),
//! combined by superposition (7) or by nullspace projection (3), (5), (16) with any weighting
//! matrix of Table I, plus a priority [`Stack`] of three or more levels. The [`Controller`]
//! turns a measured state into a finite, saturated torque; its description is data
//! ([`ControllerConfig`], TOML). No simulation here; nothing allocates in a step.

mod config;
mod controller;
mod impedance;
mod projector;
mod stack;
mod trajectory;

pub use config::{
    default_rest, CompensationConfig, ConfigError, ControllerConfig, FrictionConfig, JointConfig,
    LimitsConfig, ProjectorConfig, TaskConfig, TrajectoryConfig, WeightingSpec, PRESETS,
};
pub use controller::{Command, ControlError, Controller, FrictionCompensation, TargetSource};
pub use impedance::{damping_from_ratio, JointImpedance, Target, TaskImpedance};
pub use projector::{
    Projector, ProjectorStatus, WeightingError, WeightingMatrix, DEFAULT_MIN_RECIPROCAL_CONDITION,
};
pub use rbd::spatial::rotation_vector;
pub use stack::{Level, Stack, StackMethod};
pub use trajectory::{downward_orientation, CrankTrajectory};
