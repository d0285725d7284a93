//! The paper's crank-turning experiment (docs/design.md §2–§6) on the general simulator: the
//! conditions of Table III, the iiwa7 plant, and the preset that makes a condition a general
//! trial with the measures (17) and (18) per revolution.

mod condition;
mod config;
pub mod plant;
mod trial;

pub use condition::{Condition, ControllerKind, Nullspace};
pub use config::{
    handle, plant, sensors, set_revolutions, PlantEdit, Trial, DEFAULT_MODEL, DISCARD, MOTIONS,
    REVOLUTIONS, TRIAL_MODELS,
};
pub use control::Weighting;
pub use plant::IIWA7_REFLECTED_ROTOR_INERTIA;
pub use sim::Sample;
pub use trial::{
    crank_angle, handle_reading, run_trial, Measure, PeriodMeasures, Revolutions, TrialError,
    TrialResult, TrialSummary,
};
