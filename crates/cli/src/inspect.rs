//! `redundancy inspect`: a frame's pose and Jacobian, M(q), g(q), C(q, q̇) q̇ and the natural
//! frequencies of the joint stiffness.

use crate::args::{default_frame, numbers, rows, RobotArgs, StateArgs};
use anyhow::{bail, Result};
use clap::Args;
use nalgebra::{DMatrix, DVector};
use rbd::{Data, Model, Reference};
use serde_json::json;

/// Options of `inspect`.
#[derive(Args, Debug)]
pub struct InspectArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Frame to report (default: `tool`, or the model's last frame).
    #[arg(long)]
    frame: Option<String>,
    #[command(flatten)]
    state: StateArgs,
    /// Joint stiffness diagonal Kq [N·m/rad] for the natural frequencies. Default: that of the
    /// controller `torque` builds for the model without --preset or --config (Table II's for
    /// an iiwa7, the generic controller's sized from the model otherwise).
    #[arg(long, allow_hyphen_values = true)]
    kq: Option<String>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

/// The joint stiffness of the controller `torque` builds for `model` (named `spec`) by default.
pub fn default_kq(spec: &str, model: &Model) -> Result<Vec<f64>> {
    Ok(
        hermus2021::experiment::table2::for_model(None, spec, model)?
            .joint
            .stiffness,
    )
}

fn fmt_matrix(m: &DMatrix<f64>) -> String {
    (0..m.nrows())
        .map(|i| {
            let r: Vec<String> = m.row(i).iter().map(|x| format!("{x:>11.5}")).collect();
            format!("  [{}]", r.join(" "))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn fmt_vector(v: &DVector<f64>) -> String {
    let r: Vec<String> = v.iter().map(|x| format!("{x:.5}")).collect();
    format!("[{}]", r.join(", "))
}

/// Runs `inspect`.
pub fn run(a: &InspectArgs) -> Result<()> {
    let model = a.robot.load()?;
    let frame_name = a.frame.clone().unwrap_or_else(|| default_frame(&model));
    let frame = model.frame_id(&frame_name)?;
    let (q, qd) = a.state.state(&model)?;
    let kq = match &a.kq {
        Some(t) => numbers("--kq", t, model.nv())?,
        None => default_kq(&a.robot.model, &model)?,
    };
    if let Some(k) = kq.iter().find(|k| **k <= 0.0) {
        bail!("--kq: stiffness {k} must be positive");
    }
    let mut data = Data::new(&model);
    let pose = rbd::compute_frame_jacobian(&model, &mut data, &q, frame, Reference::Base);
    let jacobian = data.jacobian.clone();
    let mass = rbd::crba(&model, &mut data, &q).clone();
    let gravity = rbd::gravity(&model, &mut data, &q).clone();
    let coriolis = rbd::coriolis_torque(&model, &mut data, &q, &qd).clone();
    let freqs = rbd::natural_frequencies(&mass, &DMatrix::from_diagonal(&DVector::from_vec(kq)))
        .ok_or_else(|| anyhow::anyhow!("the mass matrix is not positive definite"))?;
    let rot = DMatrix::from_column_slice(3, 3, pose.rotation.as_slice());
    if a.json {
        let out = json!({
            "model": model.name,
            "joints": model.joints.iter().map(|j| j.name.as_str()).collect::<Vec<_>>(),
            "warnings": model.warnings,
            "q": q.as_slice(),
            "qd": qd.as_slice(),
            "frame": frame_name,
            "position": pose.translation.as_slice(),
            "rotation": rows(&rot),
            "jacobian": rows(&jacobian),
            "mass_matrix": rows(&mass),
            "gravity": gravity.as_slice(),
            "coriolis": coriolis.as_slice(),
            "natural_frequencies_hz": freqs,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    println!(
        "model {} ({} joints), frame \"{}\"",
        model.name,
        model.nv(),
        frame_name
    );
    println!("q [rad] = {}", fmt_vector(&q));
    println!("q̇ [rad/s] = {}", fmt_vector(&qd));
    println!(
        "position [m] = {}",
        fmt_vector(&DVector::from_column_slice(pose.translation.as_slice()))
    );
    println!("rotation =\n{}", fmt_matrix(&rot));
    println!(
        "Jacobian (rows v, ω; base frame) =\n{}",
        fmt_matrix(&jacobian)
    );
    println!("M(q) [kg·m²] =\n{}", fmt_matrix(&mass));
    println!("g(q) [N·m] = {}", fmt_vector(&gravity));
    println!("C(q,q̇)q̇ [N·m] = {}", fmt_vector(&coriolis));
    println!(
        "natural frequencies of M⁻¹Kq [Hz] = {}",
        fmt_vector(&DVector::from_vec(freqs))
    );
    Ok(())
}
