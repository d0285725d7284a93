//! `redundancy torque`: the commanded torque and its parts at one state.

use crate::args::{RobotArgs, StateArgs};
use anyhow::{Context, Result};
use clap::Args;
use control::{ControllerConfig, StepReport, WeightingSpec};
use nalgebra::DVector;
use std::path::Path;

/// Options of `torque`.
#[derive(Args, Debug)]
pub struct TorqueArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Controlled frame (overrides the config's task.frame).
    #[arg(long)]
    frame: Option<String>,
    /// A trial file (as `run --print-config` writes, of either trial): its arm and its
    /// controller (the default one where it has no [controller]); see `--preset` for the
    /// built-in controllers.
    #[arg(long, conflicts_with_all = ["preset", "model", "tool_length"])]
    config: Option<String>,
    /// Built-in controller: paper-1d, paper-4d, paper-1d-low, paper-4d-low (Table II, for the
    /// iiwa7), or generic (sized from any model). Default: paper-1d on the built-in iiwa7
    /// models, generic otherwise.
    #[arg(long)]
    preset: Option<String>,
    /// Weighting matrix: 0 (superposition), I, M, B or K (overrides the config).
    #[arg(long)]
    weighting: Option<String>,
    #[command(flatten)]
    state: StateArgs,
    /// Time on the crank trajectory [s].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    t: f64,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

/// The arm and controller of `--config` (a trial file, as `run --print-config` writes, of
/// either trial) or of `--model` and `--preset`.
fn arm_and_controller(a: &TorqueArgs) -> Result<(rbd::Model, ControllerConfig)> {
    if let Some(path) = &a.config {
        return crate::run::general::arm_and_controller(Path::new(path));
    }
    let model = a.robot.load()?;
    if a.preset.is_none() && !a.robot.model.starts_with("iiwa7") {
        eprintln!("note: no --preset or --config given; using the generic controller sized from the model");
    }
    let cfg =
        hermus2021::experiment::table2::for_model(a.preset.as_deref(), &a.robot.model, &model)
            .context("--preset")?;
    Ok((model, cfg))
}

fn fmt(v: &DVector<f64>) -> String {
    let r: Vec<String> = v.iter().map(|x| format!("{x:9.4}")).collect();
    format!("[{}]", r.join(" "))
}

/// Runs `torque`.
pub fn run(a: &TorqueArgs) -> Result<()> {
    let (model, mut cfg) = arm_and_controller(a)?;
    if let Some(f) = &a.frame {
        cfg.task.frame = Some(f.clone());
    }
    if let Some(w) = &a.weighting {
        cfg.projector.weighting = WeightingSpec::Name(
            w.parse()
                .map_err(|e: String| anyhow::anyhow!("--weighting: {e}"))?,
        );
    }
    if !a.t.is_finite() {
        anyhow::bail!("--t: {} is not a finite time", a.t);
    }
    let mut controller = cfg.build(&model)?;
    let (q, qd) = a.state.state_or(&model, controller.joint.rest.clone())?;
    controller.step(&q, &qd, a.t)?;
    if a.json {
        let out = StepReport::new(&mut controller, &q, &qd, a.t);
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    let c = controller.command().clone();
    let weighting = controller.projector.weighting.symbol();
    println!(
        "W = {weighting}, t = {} s, target x0 = {:?} m",
        a.t,
        c.target.position.as_slice()
    );
    println!(
        "tau (saturated)      = {}{}",
        fmt(&c.tau),
        if c.saturated { "  (saturated)" } else { "" }
    );
    println!("tau_task  Jᵀf        = {}", fmt(&c.tau_task));
    println!("tau_joint τq         = {}", fmt(&c.tau_joint));
    println!("N τq                 = {}", fmt(&c.tau_joint_projected));
    println!("tau_gravity g(q)     = {}", fmt(&c.tau_gravity));
    println!(
        "projector: ρ = {:.3e}{}",
        c.projector.reciprocal_condition,
        if c.projector.is_damped() {
            format!(
                ", DAMPED (δ = {:.3e}): near a singularity",
                c.projector.damping
            )
        } else {
            String::new()
        }
    );
    Ok(())
}
