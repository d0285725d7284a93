//! `redundancy run`: one trial of the one schema ([`general`]); without a file its base is the
//! paper's crank condition of the flags ([`crank`]) or the model's generic trial.

pub mod crank;
pub mod general;

use anyhow::{Context, Result};
use clap::Args;
use std::path::{Path, PathBuf};

/// Options of `run`. Each flag overrides the same key of `--config` (or of the defaults).
#[derive(Args, Debug)]
pub struct RunArgs {
    /// Weighting matrix: 0 (superposition), I, M, B or K. Default I.
    #[arg(long)]
    pub(crate) weighting: Option<String>,
    /// Crank condition: nullspace dimension 1d (6D task) or 4d (translation only). Default 1d.
    #[arg(long)]
    pub(crate) nullspace: Option<String>,
    /// Crank condition: standard (Kq, 13 s/rev), fast (Kq, 4 s/rev), low (Kq,low, 13 s/rev).
    #[arg(long)]
    pub(crate) controller: Option<String>,
    /// Render the circular constraint (measure the force instead of the position).
    #[arg(long)]
    pub(crate) constrained: bool,
    /// Plant: ideal or hardware (with its default imperfections, coupling and noise). Default hardware.
    #[arg(long)]
    pub(crate) plant: Option<String>,
    /// Seed of the robot's errors. Default 1.
    #[arg(long)]
    pub(crate) seed: Option<u64>,
    /// Repetition of the trial (draws its friction level, sensor offsets and noise). Default 0.
    #[arg(long)]
    pub(crate) replicate: Option<u32>,
    /// Robot: iiwa7-explicit (the paper's authors' parameters, default) or iiwa7 (lbr-stack)
    /// keep the crank condition as the base; any other built-in or a URDF file runs its
    /// model's generic controller.
    #[arg(long)]
    pub(crate) model: Option<String>,
    /// What the task frame touches: free, handle, plane or spring (without --config: the
    /// model's generic trial, in free space by default).
    #[arg(long)]
    pub(crate) environment: Option<String>,
    /// The target's path: circle, line, minimum_jerk or hold (without --config: the model's
    /// generic trial, a circle by default).
    #[arg(long)]
    pub(crate) trajectory: Option<String>,
    /// Simulated time of a motion [s] (without --config: the model's generic trial, 13 s by
    /// default).
    #[arg(long)]
    pub(crate) duration: Option<f64>,
    /// The task frame (without --config: the model's generic trial, at the tip of the longest
    /// chain by default).
    #[arg(long)]
    pub(crate) frame: Option<String>,
    /// Keep the joints off their limits: a repulsive spring in a zone of this fraction of each
    /// joint's range at both ends (0 < zone < 0.5; 0 off), projected with the joint impedance
    /// (`controller.limit_avoidance.zone`).
    #[arg(long, value_name = "ZONE")]
    pub(crate) limit_avoidance: Option<f64>,
    /// Distance from the flange to the end-effector point [m]. Default 0.06.
    #[arg(long)]
    pub(crate) tool_length: Option<f64>,
    /// Full trial configuration (TOML, as printed by --print-config); flags override it.
    #[arg(long)]
    pub(crate) config: Option<PathBuf>,
    /// Output directory for series.csv and summary.json.
    #[arg(long, default_value = "out/run")]
    pub(crate) out: PathBuf,
    /// Print the summary as JSON.
    #[arg(long)]
    pub(crate) json: bool,
    /// Print the full configuration (with the flags applied, the controller resolved) and exit.
    #[arg(long)]
    pub(crate) print_config: bool,
    /// Also write replay.html: the arm in 3D with synchronized plots, one file that opens from
    /// disk (the crank trial: its first motion).
    #[arg(long)]
    pub(crate) html: bool,
    /// With --html: where `package://NAME/…` mesh files are looked for (DIR/NAME/… or DIR/…
    /// if DIR is NAME), before ROS_PACKAGE_PATH and the URDF's own directories; repeatable.
    #[arg(long, value_name = "DIR", requires = "html")]
    pub(crate) package_path: Vec<PathBuf>,
    /// With --html: a second trial with this weighting matrix (0, I, M, B, K), side by side.
    #[arg(long, requires = "html")]
    pub(crate) compare: Option<String>,
}

/// Writes `summary.json` (the summary and the error, null if none) into `dir`; returns its text.
pub fn write_summary(
    dir: &Path,
    summary: &impl serde::Serialize,
    error: Option<&str>,
) -> Result<String> {
    let mut v = serde_json::to_value(summary)?;
    v["error"] = serde_json::json!(error);
    let text = serde_json::to_string_pretty(&v)?;
    std::fs::write(dir.join("summary.json"), &text)
        .with_context(|| format!("cannot write {}/summary.json", dir.display()))?;
    Ok(text)
}

/// A run's end: Err with the failure, if any, and where the record up to it is.
fn outcome(out: &Path, error: Option<String>) -> Result<()> {
    match error {
        Some(e) => anyhow::bail!(
            "the trial failed: {e} (the record up to then is in {})",
            out.display()
        ),
        None => Ok(()),
    }
}

pub use general::run;
