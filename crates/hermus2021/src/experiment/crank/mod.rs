//! The paper's crank-turning experiment (docs/design.md §2–§6) on the general simulator: the conditions of
//! Table III, the iiwa7 plant, the start from static equilibrium and one
//! trial of the protocol with the measures (17) and (18).

mod condition;
mod config;
pub mod plant;
mod trial;

pub use condition::{Condition, ControllerKind, Nullspace};
pub use config::{
    FaultConfig, Protocol, RobotConfig, SensorNoise, TrialConfig, DEFAULT_MODEL,
    MAX_RECORDED_SAMPLES, MAX_REVOLUTIONS, TRIAL_MODELS,
};
pub use control::Weighting;
pub use plant::IIWA7_REFLECTED_ROTOR_INERTIA;
pub use sim::equilibrium;
pub use sim::Sample;
pub use trial::{
    crank_angle, handle_reading, run_trial, CrankMeasures, Measure, TrialError, TrialResult,
    TrialSummary,
};
