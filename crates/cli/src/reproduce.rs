//! `redundancy reproduce`: the project's main job.

use crate::progress::progress_bar;
use anyhow::{bail, Context, Result};
use clap::Args;
use hermus2021::reproduce::{reproduce, Options};
use std::path::PathBuf;

/// The most worker threads `--jobs` may ask for.
pub const MAX_JOBS: usize = 256;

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
    /// Also fit the hardware-like plant's noise, friction and inertial model error to the
    /// paper's F statistics and rerun its verdicts there (about six minutes).
    #[arg(long)]
    calibrate: bool,
    /// Shortened protocol for smoke tests (said so in the report).
    #[arg(long)]
    quick: bool,
    /// Also write every trial's replay page, the comparisons the report links (W = 0, I, M of
    /// each cell side by side) and their index, in OUT/replays.
    #[arg(long)]
    html: bool,
    /// q₀ of the Appendix B planar 3R arm, degrees, comma-separated (default 0,45,45).
    #[arg(long, allow_hyphen_values = true)]
    planar_q0: Option<String>,
}

/// Runs `reproduce`.
pub fn run(a: &ReproduceArgs) -> Result<()> {
    match a.jobs {
        Some(0) => bail!("--jobs: must be at least 1"),
        Some(j) if j > MAX_JOBS => {
            bail!("--jobs: {j} is more than the limit of {MAX_JOBS} threads")
        }
        _ => {}
    }
    let command = std::iter::once("redundancy".to_string())
        .chain(std::env::args().skip(1))
        .collect::<Vec<_>>()
        .join(" ");
    let mut opts = Options::new(
        &a.plant,
        a.replicates,
        a.seed,
        a.quick,
        a.sensitivity,
        a.out.clone(),
        command,
    )
    .map_err(|e| anyhow::anyhow!("--{e}"))?;
    opts.html = a.html;
    opts.calibrate = a.calibrate;
    if let Some(t) = &a.planar_q0 {
        let v = crate::args::numbers("--planar-q0", t, 3)?;
        opts.planar_q0_deg = [v[0], v[1], v[2]];
    }
    let trials = opts.trials();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.jobs.unwrap_or(0))
        .build()
        .context("cannot start the worker threads")?;
    let pb = progress_bar(trials as u64, "reproduce");
    let ran = std::sync::atomic::AtomicUsize::new(0);
    let outcome = pool
        .install(|| {
            reproduce(&opts, &|| {
                ran.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                pb.inc(1)
            })
        })
        .map_err(anyhow::Error::msg)?;
    pb.finish_and_clear();
    let ran = ran.into_inner();
    let extra = match ran.saturating_sub(trials) {
        0 => String::new(),
        k => format!(
            " ({trials} of the reproduction, {k} of its sensitivity, budget and calibration)"
        ),
    };
    println!(
        "{ran} trials{extra} in {:.1} s, {:.1} trials/s on {} threads; wrote {}/report.md and its tables and figures",
        outcome.wall_s,
        ran as f64 / outcome.wall_s.max(1e-9),
        pool.current_num_threads(),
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
