//! The sweep: all 60 conditions of Table III for each plant, in parallel.

use rayon::prelude::*;
use serde::Serialize;
use sim::{
    Condition, ControllerKind, Nullspace, PlantKind, Sample, TrialConfig, TrialError, TrialSummary,
};

/// The weighting matrices of Table I, in the paper's order.
pub const WEIGHTINGS: [&str; 5] = ["0", "I", "M", "B", "K"];
/// The nullspace dimensions.
pub const NULLSPACES: [Nullspace; 2] = [Nullspace::OneD, Nullspace::FourD];
/// The controller conditions.
pub const CONTROLLERS: [ControllerKind; 3] = [
    ControllerKind::Standard,
    ControllerKind::Fast,
    ControllerKind::Low,
];

/// What to run.
#[derive(Clone, Debug)]
pub struct SweepConfig {
    /// Plants to run.
    pub plants: Vec<PlantKind>,
    /// Seed of the hardware robot's errors (and, mixed with each condition, of its noise).
    pub seed: u64,
    /// Shortened protocol (2 revolutions per motion, the first discarded) for smoke tests.
    pub quick: bool,
}

/// One run: a condition of Table III, or an extra diagnostic run.
#[derive(Clone, Debug, Serialize)]
pub struct Run {
    /// The condition.
    pub condition: Condition,
    /// A diagnostic variant, e.g. `ideal-coupling`; `None` for the 60 conditions.
    pub variant: Option<String>,
    /// The summary, if the trial finished.
    pub summary: Option<TrialSummary>,
    /// The error, if it did not.
    pub error: Option<String>,
    /// The decimated time series of the first motion, for the figures that need it.
    #[serde(skip)]
    pub series: Vec<Sample>,
}

/// The 60 conditions for a plant.
pub fn conditions(plant: PlantKind, seed: u64) -> Vec<Condition> {
    let mut out = Vec::new();
    for constrained in [false, true] {
        for controller in CONTROLLERS {
            for nullspace in NULLSPACES {
                for w in WEIGHTINGS {
                    out.push(Condition {
                        weighting: w.into(),
                        nullspace,
                        controller,
                        constrained,
                        plant,
                        seed,
                    });
                }
            }
        }
    }
    out
}

/// Whether a condition's time series is kept for the figures (Figs. 3 and 4).
fn keeps_series(c: &Condition) -> bool {
    c.controller == ControllerKind::Standard && (c.weighting == "0" || c.weighting == "I")
}

fn trial_config(c: &Condition, quick: bool, variant: Option<&str>) -> TrialConfig {
    let mut cfg = TrialConfig::new(c.clone());
    cfg.protocol.record_every = if keeps_series(c) && variant.is_none() {
        10
    } else {
        0
    };
    if quick {
        cfg.protocol.revolutions = 2;
    }
    if variant == Some("ideal-coupling") {
        // The hardware plant with the coupling of the ideal plant: no free play, 1e6 N/m.
        let ideal = sim::HandleParams::ideal();
        cfg.handle.free_play = 0.0;
        cfg.handle.coupling_stiffness = ideal.coupling_stiffness;
        cfg.handle.coupling_damping = ideal.coupling_damping;
    }
    cfg
}

/// Every run of the sweep: for each plant the 60 conditions and, for the hardware plant, the
/// standard W = I 1D trials again with the ideal coupling (finding 7). `tick` is called once per
/// finished run, from any thread.
pub fn run_sweep(cfg: &SweepConfig, tick: &(dyn Fn() + Sync)) -> Vec<Run> {
    let mut jobs: Vec<(Condition, Option<&'static str>)> = Vec::new();
    for &plant in &cfg.plants {
        jobs.extend(conditions(plant, cfg.seed).into_iter().map(|c| (c, None)));
        if plant == PlantKind::Hardware {
            for constrained in [false, true] {
                let c = Condition {
                    weighting: "I".into(),
                    nullspace: Nullspace::OneD,
                    controller: ControllerKind::Standard,
                    constrained,
                    plant,
                    seed: cfg.seed,
                };
                jobs.push((c, Some("ideal-coupling")));
            }
        }
    }
    // Longest first (the slow trials take three times the fast ones); results in job order.
    let mut jobs: Vec<(usize, Condition, Option<&str>)> = jobs
        .into_iter()
        .enumerate()
        .map(|(i, (c, v))| (i, c, v))
        .collect();
    jobs.sort_by_key(|(_, c, _)| c.controller == ControllerKind::Fast);
    let mut runs: Vec<(usize, Run)> = jobs
        .into_par_iter()
        .map(|(i, c, variant)| {
            let tc = trial_config(&c, cfg.quick, variant);
            let run = match sim::run_trial(&tc, &mut |_| {}) {
                Ok(r) => Run {
                    condition: c,
                    variant: variant.map(String::from),
                    summary: Some(r.summary),
                    error: None,
                    series: r.samples.into_iter().filter(|s| s.motion == 0).collect(),
                },
                Err(e) => {
                    let series = match &e {
                        TrialError::Diverged { partial, .. } => partial.samples.clone(),
                        _ => Vec::new(),
                    };
                    Run {
                        condition: c,
                        variant: variant.map(String::from),
                        summary: None,
                        error: Some(e.to_string()),
                        series,
                    }
                }
            };
            tick();
            (i, run)
        })
        .collect();
    runs.sort_by_key(|(i, _)| *i);
    runs.into_iter().map(|(_, r)| r).collect()
}
