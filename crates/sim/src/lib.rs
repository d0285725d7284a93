//! # sim — physics of the crank-turning experiment
//!
//! The arm's true model integrated with its environment (RK4 at 1 ms, controller sampled at
//! 200 Hz with zero-order hold), an ideal and a hardware-like [`Plant`], the InMotion2 handle
//! with its free play and circular constraint, and one trial of the protocol of SPEC §6.

mod client;
mod condition;
mod config;
mod environment;
mod equilibrium;
mod plant;
mod simulator;
mod trial;

pub use condition::{Condition, ControllerKind, Nullspace, Weighting};
pub use config::{
    in_range, ClientConfig, FaultConfig, Protocol, RobotConfig, SensorNoise, TrialConfig,
    DEFAULT_MODEL, MAX_RECORDED_SAMPLES, MAX_REVOLUTIONS, TRIAL_MODELS,
};
pub use environment::{
    EndEffector, Environment, FreeSpace, HandleParams, HandleReading, InMotionHandle, Wrench,
};
pub use equilibrium::equilibrium;
pub use plant::{Plant, PlantKind, PlantParams, IIWA7_REFLECTED_ROTOR_INERTIA};
pub use simulator::{end_effector, Divergence, Simulator};
pub use trial::{run_trial, Measure, Sample, TrialError, TrialResult, TrialSummary};
