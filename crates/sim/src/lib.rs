//! # sim — physics of a torque-controlled arm and what it touches
//!
//! The arm's true model integrated with its environment (Dormand–Prince 5(4) with error
//! control, or RK4; the controller sampled with a zero-order hold), an ideal and a hardware-like [`Plant`] sized from the arm's own model,
//! environments (free space, a handle on a circular constraint, a stiff plane, a spring to a
//! point), and a [`trial`](run_trial) of any controller on any arm along any trajectory,
//! declared in TOML ([`TrialConfig`]).

#![warn(missing_docs)]

mod client;
mod environment;
pub mod interrupt;
mod plant;
mod simulator;
mod stops;
mod trial;

pub use client::{Client, ClientConfig};
pub use environment::{
    EndEffector, Environment, FreeSpace, HandleParams, Linearization, PlanarHandle, Plane, Reading,
    Spring, Wrench,
};
pub use plant::{in_range, Plant, PlantKind, PlantParams};
pub use simulator::{
    end_effector, kinetic_energy_bound, ContactTally, Divergence, Integrator, IntegratorStats,
    Simulator, Snapshot, MAX_STEPS_PER_PERIOD, MIN_STEP, SPEED_WITHOUT_LIMIT,
};
pub use stops::{
    AtLimit, JointStops, LimitTally, STOP_DEFLECTION_PRISMATIC, STOP_DEFLECTION_REVOLUTE,
    STOP_FREQUENCY_WITHOUT_EFFORT,
};
pub use trial::{
    engine, equilibrium, nonsingular_rest, run_trial, series_columns, setup, task_conditioning,
    write_series, Accumulator, Counts, EnergyAccount, EnergyLedger, EnvironmentConfig,
    ExpectedForce, FaultConfig, Head, IntegratorKind, Measure, Measures, MeasuresConfig,
    Observation, PerPeriod, PeriodMeasures, PeriodTally, PeriodWindow, Protocol, Quantity,
    RobotConfig, Sample, SensorNoise, Sensors, SeriesRow, Stability, StabilityTally, Start,
    StartAt, Step, Stepper, TaskMeasures, TrialConfig, TrialError, TrialResult, TrialSetup,
    TrialSummary, DEFAULT_STEP, DEFAULT_TOLERANCE, MAX_CONFIG_BYTES, MAX_DURATION, MAX_MOTIONS,
    MAX_SAMPLES, ROSENBROCK_TOLERANCE, SINGULAR_REST, WELL_CONDITIONED_REST,
};
