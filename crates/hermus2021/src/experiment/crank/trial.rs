//! One trial of the crank experiment, exactly docs/design.md §6: static equilibrium with the target at
//! φ = 0, two motions of three revolutions, the first revolution of each discarded, and the
//! measures (17) and (18) per revolution.

use crate::experiment::crank::condition::Condition;
use crate::experiment::crank::config::TrialConfig;
use serde::{Deserialize, Serialize};

/// What is measured: position (17) unconstrained, force (18) constrained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// Δx = 0.1 − r_n [m].
    PositionM,
    /// Δf = f_expected − f_n [N].
    ForceN,
}

/// What the crank trial measured.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CrankMeasures {
    /// The condition.
    pub condition: Condition,
    /// What was measured.
    pub measure: Measure,
    /// RMSE of each kept revolution, in motion order [m or N].
    pub rmse: Vec<f64>,
    /// Their mean.
    pub rmse_mean: f64,
    /// f_expected [N].
    pub f_expected_n: f64,
    /// Largest |Δx| or |Δf| over the kept revolutions [m or N].
    pub peak_error: f64,
    /// Mean of f_n over the kept revolutions [N].
    pub mean_normal_force_n: f64,
    /// Minimum of f_n over the kept revolutions [N] (negative: pushing inward).
    pub min_normal_force_n: f64,
    /// Mean distance of the handle from the centre over the kept revolutions [m].
    pub mean_radius_m: f64,
    /// Time-averaged natural frequencies of M(q)⁻¹K_q of the controller's link model (no
    /// armature) along the kept revolutions [Hz], ascending (Appendix A).
    pub natural_frequencies_hz: Vec<f64>,
}

/// The outcome of a crank trial.
pub type TrialSummary = sim::TrialSummary<CrankMeasures>;
/// A crank trial's summary and samples.
pub type TrialResult = sim::TrialResult<CrankMeasures>;
/// A crank trial that could not run or finish.
pub type TrialError = sim::TrialError<CrankMeasures>;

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

/// Runs one trial; `progress(fraction)` is called now and then.
pub fn run_trial(
    cfg: &TrialConfig,
    progress: &mut dyn FnMut(f64),
) -> Result<TrialResult, TrialError> {
    let nominal = cfg.robot.model().map_err(TrialError::Config)?;
    cfg.validate(nominal.nv()).map_err(TrialError::Config)?;
    let general = cfg.general().map_err(TrialError::Config)?;
    let condition = cfg.condition.clone();
    let wrap = |s: sim::TrialSummary| {
        let p = s.measures.periods.expect("the crank measures per period");
        sim::TrialSummary {
            head: s.head,
            counts: s.counts,
            measures: CrankMeasures {
                condition: condition.clone(),
                measure: match p.measure {
                    sim::Quantity::PositionM => Measure::PositionM,
                    sim::Quantity::ForceN => Measure::ForceN,
                },
                rmse: p.rmse,
                rmse_mean: p.rmse_mean,
                f_expected_n: p.f_expected_n,
                peak_error: p.peak_error,
                mean_normal_force_n: p.mean_normal_force_n,
                min_normal_force_n: p.min_normal_force_n,
                mean_radius_m: p.mean_radius_m,
                natural_frequencies_hz: p.natural_frequencies_hz,
            },
        }
    };
    let result = |r: sim::TrialResult| TrialResult {
        summary: wrap(r.summary),
        samples: r.samples,
    };
    sim::run_trial(&general, progress)
        .map(result)
        .map_err(|e| match e {
            sim::TrialError::Diverged {
                motion,
                reason,
                partial,
            } => TrialError::Diverged {
                motion,
                reason,
                partial: Box::new(result(*partial)),
            },
            sim::TrialError::Faults {
                faults,
                steps,
                limit_percent,
                first,
                partial,
            } => TrialError::Faults {
                faults,
                steps,
                limit_percent,
                first,
                partial: Box::new(result(*partial)),
            },
            sim::TrialError::Config(e) => TrialError::Config(e),
            sim::TrialError::Equilibrium(e) => TrialError::Equilibrium(e),
            sim::TrialError::Interrupted { motion, t } => TrialError::Interrupted { motion, t },
        })
}
