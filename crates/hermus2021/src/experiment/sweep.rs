//! The sweep: all 60 conditions of Table III for each plant, each repeated, in parallel.

use crate::experiment::crank::Weighting::{Identity as WI, Zero as W0};
use crate::experiment::crank::{
    set_revolutions, Condition, ControllerKind, Nullspace, Sample, Trial, TrialError, TrialSummary,
};
use serde::Serialize;
use sim::PlantKind;
use std::sync::Arc;

/// The weighting matrices of Table I, in the paper's order.
pub const WEIGHTINGS: [crate::experiment::crank::Weighting; 5] =
    crate::experiment::crank::Weighting::ALL;
/// The nullspace dimensions.
pub const NULLSPACES: [Nullspace; 2] = [Nullspace::OneD, Nullspace::FourD];
/// The controller conditions.
pub const CONTROLLERS: [ControllerKind; 3] = [
    ControllerKind::Standard,
    ControllerKind::Fast,
    ControllerKind::Low,
];

/// A change applied to every trial's configuration (a sensitivity level, a diagnostic).
pub type Adjust = Arc<dyn Fn(&mut sim::TrialConfig) + Send + Sync>;

/// Sets one parameter of a trial's configuration to a value (a swept error, a fitted knob).
pub type SetValue = fn(&mut sim::TrialConfig, f64);

/// What to run.
#[derive(Clone)]
pub struct SweepConfig {
    /// Plants to run.
    pub plants: Vec<PlantKind>,
    /// Seed of the hardware robot's errors.
    pub seed: u64,
    /// Shortened protocol (2 revolutions per motion, the first discarded) for smoke tests.
    pub quick: bool,
    /// Trials per condition on the hardware-like plant. The ideal plant is deterministic (its
    /// repetitions would be identical), so it always runs one.
    pub replicates: u32,
    /// Keep the decimated series of the conditions drawn in Figs. 3–6.
    pub keep_series: bool,
    /// Applied to every trial's configuration last.
    pub adjust: Option<Adjust>,
}

impl SweepConfig {
    /// The plain reproduction on `plants`: seed 1, full protocol, `replicates` repetitions.
    pub fn new(plants: Vec<PlantKind>, replicates: u32) -> Self {
        Self {
            plants,
            seed: 1,
            quick: false,
            replicates,
            keep_series: true,
            adjust: None,
        }
    }

    /// Repetitions run on `plant`.
    pub fn replicates_for(&self, plant: PlantKind) -> u32 {
        match plant {
            PlantKind::Ideal => 1,
            PlantKind::Hardware => self.replicates.max(1),
        }
    }
}

/// One run: a trial of the sweep.
#[derive(Clone, Debug, Serialize)]
pub struct Run {
    /// The condition.
    pub condition: Condition,
    /// The summary, if the trial finished.
    pub summary: Option<TrialSummary>,
    /// The error, if it did not.
    pub error: Option<String>,
    /// The decimated time series of the first motion, for the figures that need it.
    #[serde(skip)]
    pub series: Vec<Sample>,
    /// Its replay page's data, where one was written and is kept to be shown again.
    #[serde(skip)]
    pub replay: Option<replay::Encoded>,
}

/// The 60 conditions for a plant.
pub fn conditions(plant: PlantKind, seed: u64) -> Vec<Condition> {
    let mut out = Vec::new();
    for constrained in [false, true] {
        for controller in CONTROLLERS {
            for nullspace in NULLSPACES {
                for w in WEIGHTINGS {
                    out.push(Condition {
                        weighting: w,
                        nullspace,
                        controller,
                        constrained,
                        plant,
                        seed,
                        replicate: 0,
                    });
                }
            }
        }
    }
    out
}

/// Whether a condition's series is drawn (Figs. 3–6: W = 0 and I, first trial).
pub fn drawn(c: &Condition) -> bool {
    c.replicate == 0 && (c.weighting == W0 || c.weighting == WI)
}

/// The trial configuration of a condition in a sweep.
pub fn trial_config(c: &Condition, cfg: &SweepConfig) -> Trial {
    let mut t = c.job();
    t.config.record_every = if cfg.keep_series && drawn(c) { 10 } else { 0 };
    if cfg.quick {
        set_revolutions(&mut t.config, 2);
    }
    if let Some(f) = &cfg.adjust {
        f(&mut t.config);
    }
    t
}

/// Every trial of the sweep, in a fixed order.
pub fn jobs(cfg: &SweepConfig) -> Vec<Trial> {
    let mut out = Vec::new();
    for &plant in &cfg.plants {
        for r in 0..cfg.replicates_for(plant) {
            for mut c in conditions(plant, cfg.seed) {
                c.replicate = r;
                out.push(trial_config(&c, cfg));
            }
        }
    }
    out
}

/// Runs the trials in parallel; results in the order given. `each(i, run)` is called on the
/// i-th job's run as it finishes, then `tick`, from any thread.
pub fn run_jobs(
    jobs: Vec<Trial>,
    each: &(dyn Fn(usize, &Trial, &mut Run) + Sync),
    tick: &(dyn Fn() + Sync),
) -> Vec<Run> {
    study::run::largest_first(
        &jobs,
        |t| t.config.physics_steps(),
        |i, tc| {
            let condition = tc.condition.clone();
            let mut run = match crate::experiment::crank::run_trial(tc, &mut |_| {}) {
                Ok(r) => Run {
                    condition,
                    summary: Some(r.summary),
                    error: None,
                    series: r.samples.into_iter().filter(|s| s.motion == 0).collect(),
                    replay: None,
                },
                Err(e) => {
                    let series = match &e {
                        TrialError::Diverged { partial, .. }
                        | TrialError::Faults { partial, .. } => partial.samples.clone(),
                        _ => Vec::new(),
                    };
                    Run {
                        condition,
                        summary: None,
                        error: Some(e.to_string()),
                        series,
                        replay: None,
                    }
                }
            };
            each(i, tc, &mut run);
            tick();
            run
        },
    )
}

/// Every trial of the sweep.
pub fn run_sweep(cfg: &SweepConfig, tick: &(dyn Fn() + Sync)) -> Vec<Run> {
    run_jobs(jobs(cfg), &|_, _, _| {}, tick)
}
