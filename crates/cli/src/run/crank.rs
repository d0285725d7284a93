//! The crank condition of `run`'s flags (`--weighting`, `--nullspace`, `--controller`,
//! `--constrained`, `--plant`, `--seed`, `--replicate`): the default base of a trial, expanded
//! by `hermus2021`'s preset into the one trial schema.

use super::RunArgs;
use anyhow::{bail, Result};
use hermus2021::experiment::crank::{Condition, ControllerKind, Nullspace, Weighting};
use sim::PlantKind;

/// The condition of the flags (default W = I, 1D, standard, free, hardware-like, seed 1).
pub fn condition(a: &RunArgs) -> Result<Condition> {
    let mut c = Condition {
        weighting: Weighting::Identity,
        nullspace: Nullspace::OneD,
        controller: ControllerKind::Standard,
        constrained: a.constrained,
        plant: PlantKind::Hardware,
        seed: a.seed.unwrap_or(1),
        replicate: a.replicate.unwrap_or(0),
    };
    if let Some(w) = &a.weighting {
        c.weighting = w.parse().map_err(|e| anyhow::anyhow!("--weighting: {e}"))?;
    }
    if let Some(n) = &a.nullspace {
        c.nullspace = match n.as_str() {
            "1d" => Nullspace::OneD,
            "4d" => Nullspace::FourD,
            _ => bail!("--nullspace: \"{n}\" is not 1d or 4d"),
        };
    }
    if let Some(k) = &a.controller {
        c.controller = match k.as_str() {
            "standard" => ControllerKind::Standard,
            "fast" => ControllerKind::Fast,
            "low" => ControllerKind::Low,
            _ => bail!("--controller: \"{k}\" is not standard, fast or low"),
        };
    }
    if let Some(p) = &a.plant {
        c.plant = match p.as_str() {
            "ideal" => PlantKind::Ideal,
            "hardware" => PlantKind::Hardware,
            _ => bail!("--plant: \"{p}\" is not ideal or hardware"),
        };
    }
    Ok(c)
}
