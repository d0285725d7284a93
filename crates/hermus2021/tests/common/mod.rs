//! Helpers shared by the integration tests.

use hermus2021::experiment::sweep::{jobs, Adjust, SweepConfig};
use sim::PlantKind;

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
