//! `redundancy reproduce`: the project's main job.

use crate::run::progress_bar;
use anyhow::{bail, Context, Result};
use clap::Args;
use experiment::reproduce::{reproduce, Options};
use experiment::sweep::SweepConfig;
use sim::PlantKind;
use std::path::PathBuf;

/// Options of `reproduce`.
#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// Plant(s): ideal, hardware or both.
    #[arg(long, default_value = "both")]
    plant: String,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long)]
    jobs: Option<usize>,
    /// Seed of the hardware robot's errors and the noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Shortened protocol for smoke tests (said so in the report).
    #[arg(long)]
    quick: bool,
    /// q₀ of the Appendix B planar 3R arm, degrees, comma-separated (default 0,45,45).
    #[arg(long, allow_hyphen_values = true)]
    planar_q0: Option<String>,
}

/// Runs `reproduce`.
pub fn run(a: &ReproduceArgs) -> Result<()> {
    let plants = match a.plant.as_str() {
        "ideal" => vec![PlantKind::Ideal],
        "hardware" => vec![PlantKind::Hardware],
        "both" => vec![PlantKind::Ideal, PlantKind::Hardware],
        other => bail!("--plant: \"{other}\" is not ideal, hardware or both"),
    };
    if a.jobs == Some(0) {
        bail!("--jobs: must be at least 1");
    }
    let trials = plants.len() * 60 + plants.contains(&PlantKind::Hardware) as usize * 2;
    let planar_q0_deg = match &a.planar_q0 {
        Some(t) => {
            let v = crate::args::numbers("--planar-q0", t, 3)?;
            [v[0], v[1], v[2]]
        }
        None => experiment::appendix_b::Q0_DEG,
    };
    let opts = Options {
        planar_q0_deg,
        sweep: SweepConfig {
            plants,
            seed: a.seed,
            quick: a.quick,
        },
        out: a.out.clone(),
        command: std::iter::once("redundancy".to_string())
            .chain(std::env::args().skip(1))
            .collect::<Vec<_>>()
            .join(" "),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.jobs.unwrap_or(0))
        .build()
        .context("cannot start the worker threads")?;
    let pb = progress_bar(trials as u64, "reproduce");
    let outcome = pool
        .install(|| reproduce(&opts, &|| pb.inc(1)))
        .map_err(anyhow::Error::msg)?;
    pb.finish_and_clear();
    println!("{} trials in {:.1} s; wrote {}/report.md, conditions.csv, stats.json, anova.csv, ttests.csv, frequencies.csv and the figures", trials, outcome.wall_s, a.out.display());
    let mut last = String::new();
    for (plant, n, v) in &outcome.verdicts {
        if *plant != last {
            print!("\n{plant}:");
            last = plant.clone();
        }
        print!(" {n}:{v};");
    }
    println!();
    if !outcome.failed.is_empty() {
        for f in &outcome.failed {
            eprintln!("failed: {f}");
        }
        bail!(
            "{} condition(s) failed; the report lists them",
            outcome.failed.len()
        );
    }
    Ok(())
}
