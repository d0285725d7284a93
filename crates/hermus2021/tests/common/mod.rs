//! Helpers shared by the integration tests.
// Each test binary that includes this module uses only some of it.
#![allow(dead_code)]

use hermus2021::experiment::crank::{set_revolutions, Condition, ControllerKind, Nullspace, Trial};
use hermus2021::experiment::sweep::{jobs, Adjust, SweepConfig};
use sim::PlantKind;

/// A short crank trial: the condition (weighting `w`, 1D, robot seed 1) in one motion of two
/// revolutions, the first discarded; nothing recorded.
pub fn short_trial(
    w: &str,
    plant: PlantKind,
    constrained: bool,
    controller: ControllerKind,
) -> Trial {
    let mut c = Condition {
        weighting: w.parse().unwrap(),
        nullspace: Nullspace::OneD,
        controller,
        constrained,
        plant,
        seed: 1,
        replicate: 0,
    }
    .job();
    c.config.motions = 1;
    set_revolutions(&mut c.config, 2);
    c.config.record_every = 0;
    c
}

/// The trial configurations of one quick sweep of `plant` (seed 1, one repetition), with
/// `adjust` applied, each serialized: two sweeps compare trial by trial.
pub fn sweep_configs(plant: PlantKind, adjust: Option<Adjust>) -> Vec<String> {
    let cfg = SweepConfig {
        plants: vec![plant],
        seed: 1,
        quick: true,
        replicates: 1,
        keep_series: false,
        adjust,
    };
    jobs(&cfg)
        .into_iter()
        .map(|t| toml::to_string(&t.config).unwrap())
        .collect()
}
