//! One trial of the crank experiment, exactly docs/design.md §6, run as the general trial
//! ([`sim::run_trial`]): static equilibrium with the target at φ = 0, two motions of three
//! revolutions, the first revolution of each discarded, and the measures (17) and (18) per
//! revolution ([`sim::PeriodMeasures`]).

use crate::experiment::crank::config::Trial;
pub use sim::Quantity as Measure;
pub use sim::{PeriodMeasures, TrialError, TrialResult, TrialSummary};

/// The crank angle of the target at `t` into a motion of revolutions of `period` [rad].
pub fn crank_angle(t: f64, period: f64) -> f64 {
    2.0 * std::f64::consts::PI * t / period
}

/// The handle's position (x, y) relative to the centre [m] and f_n [N] in a crank sample, as
/// its sensors read them (NaN in a sample without a reading).
pub fn handle_reading(s: &sim::Sample) -> ([f64; 2], f64) {
    match s.reading {
        Some(r) => (
            [r.position.x, r.position.y],
            r.normal_force.unwrap_or(f64::NAN),
        ),
        None => ([f64::NAN; 2], f64::NAN),
    }
}

/// The per-revolution measures of a crank trial's summary.
pub trait Revolutions {
    /// The measures per revolution (every crank trial takes them).
    fn crank(&self) -> &PeriodMeasures;
}

impl Revolutions for TrialSummary {
    fn crank(&self) -> &PeriodMeasures {
        self.measures
            .periods
            .as_ref()
            .expect("a crank trial measures per revolution")
    }
}

/// Runs one trial (checked against its condition); `progress(fraction)` is called now and
/// then.
pub fn run_trial(t: &Trial, progress: &mut dyn FnMut(f64)) -> Result<TrialResult, TrialError> {
    t.validate().map_err(TrialError::Config)?;
    sim::run_trial(&t.config, progress)
}
