//! `redundancy reproduce`: the project's main job.

use crate::run::progress_bar;
use anyhow::{bail, Context, Result};
use clap::Args;
use hermus2021::findings::Thresholds;
use hermus2021::reproduce::{reproduce, Options};
use hermus2021::sweep::SweepConfig;
use sim::PlantKind;
use std::path::PathBuf;

/// The most worker threads `--jobs` may ask for.
pub const MAX_JOBS: usize = 256;
/// The most trials per condition `--replicates` may ask for.
pub const MAX_REPLICATES: u32 = 50;

/// Options of `reproduce`.
#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// Plant(s): ideal, hardware or both.
    #[arg(long, default_value = "both")]
    plant: String,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    /// Worker threads (default: one per core; at most 256).
    #[arg(long)]
    jobs: Option<usize>,
    /// Seed of the hardware robot's errors.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Trials per condition on the hardware-like plant (the ideal plant is deterministic and
    /// runs one): with 2 or more the report adds the between-trial analysis.
    #[arg(long, default_value_t = 2)]
    replicates: u32,
    /// Also run the error budget and the sensitivity sweep (several minutes).
    #[arg(long)]
    sensitivity: bool,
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
    match a.jobs {
        Some(0) => bail!("--jobs: must be at least 1"),
        Some(j) if j > MAX_JOBS => {
            bail!("--jobs: {j} is more than the limit of {MAX_JOBS} threads")
        }
        _ => {}
    }
    if a.replicates == 0 || a.replicates > MAX_REPLICATES {
        bail!(
            "--replicates: {} must be between 1 and {MAX_REPLICATES}",
            a.replicates
        );
    }
    let planar_q0_deg = match &a.planar_q0 {
        Some(t) => {
            let v = crate::args::numbers("--planar-q0", t, 3)?;
            [v[0], v[1], v[2]]
        }
        None => hermus2021::appendix_b::Q0_DEG,
    };
    let sweep = SweepConfig {
        seed: a.seed,
        quick: a.quick,
        ..SweepConfig::new(plants, a.replicates)
    };
    let trials = hermus2021::sweep::jobs(&sweep).len();
    let opts = Options {
        planar_q0_deg,
        sweep,
        out: a.out.clone(),
        command: std::iter::once("redundancy".to_string())
            .chain(std::env::args().skip(1))
            .collect::<Vec<_>>()
            .join(" "),
        thresholds: Thresholds::default(),
        sensitivity: a.sensitivity,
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
    println!(
        "{trials} trials (plus the sensitivity runs, if asked) in {:.1} s; wrote {}/report.md and its tables and figures",
        outcome.wall_s,
        a.out.display()
    );
    let mut last = String::new();
    for (plant, n, v, edge) in &outcome.verdicts {
        if *plant != last {
            print!("\n{plant}:");
            last = plant.clone();
        }
        print!(" {n}: {v}{};", if *edge { " (knife-edge)" } else { "" });
    }
    println!();
    if !outcome.failed.is_empty() {
        for f in &outcome.failed {
            eprintln!("failed: {f}");
        }
        bail!(
            "{} trial(s) failed; the report lists them",
            outcome.failed.len()
        );
    }
    Ok(())
}
