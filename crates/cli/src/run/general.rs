//! `redundancy run`: one trial ([`sim::TrialConfig`]) of a config file, of the paper's crank
//! condition (the default base, from its flags) or of a model's generic controller.

use super::{write_summary, RunArgs};
use crate::progress::progress_bar;
use anyhow::{bail, Context, Result};
use control::{ControllerConfig, TrajectoryConfig, TrajectoryKind, WeightingSpec};
use sim::{EnvironmentConfig, TrialConfig, TrialError, TrialResult};
use std::path::Path;

/// Whether, without a config file, the base is the paper's crank condition (the default)
/// rather than a model's generic trial: a crank model (or none), and none of the flags that
/// describe another trial.
fn crank_base(a: &RunArgs) -> bool {
    let crank_model = a
        .model
        .as_deref()
        .is_none_or(|m| hermus2021::experiment::crank::TRIAL_MODELS.contains(&m));
    crank_model
        && a.environment.is_none()
        && a.trajectory.is_none()
        && a.duration.is_none()
        && a.frame.is_none()
}

/// The arm and the controller of a trial file as `run` would build them: what
/// `torque --config` takes from it.
pub fn arm_and_controller(path: &Path) -> Result<(rbd::Model, ControllerConfig)> {
    let cfg = TrialConfig::from_file(path).map_err(|e| anyhow::anyhow!("--config: {e}"))?;
    let model = cfg.robot.load().map_err(anyhow::Error::msg)?;
    for w in &model.warnings {
        eprintln!("warning: {w}");
    }
    let controller = cfg.controller_config(&model);
    Ok((model, controller))
}

/// The general trial from the file (if any) and the flags, and its robot's model.
pub fn config(a: &RunArgs) -> Result<(TrialConfig, rbd::Model)> {
    let crank = a.config.is_none() && crank_base(a);
    for (given, flag) in [
        (a.nullspace.is_some(), "--nullspace"),
        (a.controller.is_some(), "--controller"),
    ] {
        if given && !crank {
            bail!("{flag} chooses a condition of the paper's crank trial (Table III) as the trial's base; with --config, --model of another arm, --environment, --trajectory, --duration or --frame there is none: set the controller in the [controller] section instead");
        }
    }
    let mut cfg = match &a.config {
        Some(path) => TrialConfig::from_file(path).map_err(|e| anyhow::anyhow!("--config: {e}"))?,
        None if crank => super::crank::condition(a)?.trial(),
        None => TrialConfig::new(
            a.model
                .as_deref()
                .unwrap_or(hermus2021::experiment::crank::DEFAULT_MODEL),
            13.0,
        ),
    };
    if let Some(m) = &a.model {
        cfg.robot.model = m.clone();
    }
    if let Some(l) = a.tool_length {
        cfg.robot.tool_length = Some(l);
    }
    let model = cfg.robot.load().map_err(anyhow::Error::msg)?;
    for w in &model.warnings {
        eprintln!("warning: {w}");
    }
    // Flags that change the controller need it written out: the model's generic one.
    if a.weighting.is_some()
        || a.trajectory.is_some()
        || a.frame.is_some()
        || a.limit_avoidance.is_some()
    {
        let c = match (&a.frame, cfg.controller.take()) {
            (Some(f), None) => {
                ControllerConfig::generic_at(&model, model.frame_id(f).context("--frame")?)
            }
            (Some(f), Some(mut c)) => {
                model.frame_id(f).context("--frame")?;
                c.task.frame = Some(f.clone());
                c
            }
            (None, c) => c.unwrap_or_else(|| ControllerConfig::generic(&model)),
        };
        cfg.controller = Some(c);
    }
    let c = cfg.controller.as_mut();
    if let (Some(w), Some(c)) = (&a.weighting, c) {
        c.projector.weighting = WeightingSpec::Name(
            w.parse()
                .map_err(|e: String| anyhow::anyhow!("--weighting: {e}"))?,
        );
    }
    if let (Some(zone), Some(c)) = (a.limit_avoidance, cfg.controller.as_mut()) {
        c.limit_avoidance.get_or_insert_with(Default::default).zone = zone;
    }
    if let (Some(kind), Some(c)) = (&a.trajectory, cfg.controller.as_mut()) {
        c.trajectory = trajectory(kind)?;
    }
    if let Some(e) = &a.environment {
        cfg.environment = environment(e)?;
    }
    if a.constrained {
        match &mut cfg.environment {
            EnvironmentConfig::Handle { constrained, .. } => *constrained = true,
            other => bail!(
                "--constrained renders the handle's circular constraint, but the environment is {}: use --environment handle",
                other.name()
            ),
        }
    }
    if let Some(p) = &a.plant {
        if !matches!(p.as_str(), "ideal" | "hardware") {
            bail!("--plant: \"{p}\" is not ideal or hardware");
        }
        cfg.plant
            .insert("kind".into(), toml::Value::String(p.clone()));
    }
    if let Some(s) = a.seed {
        cfg.seed = s;
    }
    if let Some(r) = a.replicate {
        cfg.replicate = r;
    }
    if let Some(d) = a.duration {
        cfg.duration = d;
    }
    if cfg.record_every == 0 {
        bail!("record_every = 0 would record nothing, and run writes series.csv: use 1 or more");
    }
    cfg.validate_timing().map_err(anyhow::Error::msg)?;
    cfg.plant_params(&model).map_err(anyhow::Error::msg)?;
    cfg.controller_config(&model)
        .build(&model)
        .map_err(|e| anyhow::anyhow!("controller.{e}"))?;
    Ok((cfg, model))
}

/// `--trajectory KIND` with its defaults (ours): a 0.1 m circle in 13 s, a 0.1 m line along x
/// out and back in 4 s, a 0.1 m minimum-jerk reach along x in 2 s, or holding still.
fn trajectory(kind: &str) -> Result<TrajectoryConfig> {
    let d = Some([0.1, 0.0, 0.0]);
    Ok(match kind {
        "circle" => TrajectoryConfig::default(),
        "line" => TrajectoryConfig {
            kind: TrajectoryKind::Line,
            displacement: d,
            period: Some(4.0),
            ..Default::default()
        },
        "minimum_jerk" => TrajectoryConfig {
            kind: TrajectoryKind::MinimumJerk,
            displacement: d,
            duration: Some(2.0),
            ..Default::default()
        },
        "hold" => TrajectoryConfig {
            kind: TrajectoryKind::Hold,
            ..Default::default()
        },
        "waypoints" => bail!("--trajectory waypoints needs its points: give them in a config's [controller.trajectory] (file or points)"),
        other => bail!("--trajectory: \"{other}\" is not circle, line, minimum_jerk or hold"),
    })
}

/// `--environment KIND` with its defaults.
fn environment(kind: &str) -> Result<EnvironmentConfig> {
    let text = format!("kind = \"{kind}\"");
    toml::from_str(&text).map_err(|_| {
        anyhow::anyhow!("--environment: \"{kind}\" is not free, handle, plane or spring")
    })
}

/// Writes the series, one column per joint named by the joint, units in every name
/// ([`sim::series_columns`]).
pub fn write_series(path: &Path, r: &TrialResult, model: &rbd::Model) -> Result<()> {
    let columns = sim::series_columns(model);
    sim::write_series(path, &columns, r.samples.iter().map(|s| s.values()))
        .map_err(anyhow::Error::msg)
}

/// Writes `replay.html` of the trial (and, with --compare, of the same trial with another W).
fn write_replay(a: &RunArgs, cfg: &TrialConfig, model: &rbd::Model, r: &TrialResult) -> Result<()> {
    let mut results = vec![r.clone()];
    if let Some(w) = &a.compare {
        let mut other = cfg.clone();
        let mut c = other.controller_config(model);
        c.projector.weighting = WeightingSpec::Name(
            w.parse()
                .map_err(|e: String| anyhow::anyhow!("--compare: {e}"))?,
        );
        other.controller = Some(c);
        results.push(match sim::run_trial(&other, &mut |_| {}) {
            Ok(r) => r,
            Err(TrialError::Diverged { partial, .. }) => *partial,
            Err(e) => return Err(e.into()),
        });
    }
    let frame = model.frame_id(&r.summary.head.frame)?;
    let circle = replay::trial::circle(cfg).map_err(anyhow::Error::msg)?;
    let meshes = replay::mesh::MeshLibrary::new(replay::mesh::PackagePath::with_environment(
        &a.package_path,
    ));
    let traces: Vec<replay::Trace> = results
        .iter()
        .map(|x| replay::Trace {
            name: format!("W = {}", x.summary.head.weighting),
            caption: replay::trial::caption(&x.summary),
            samples: &x.samples,
            model,
            frame,
            circle,
            expected_normal_force: x
                .summary
                .measures
                .periods
                .as_ref()
                .and_then(|p| p.f_expected_n),
            meshes: Some(&meshes),
        })
        .collect();
    let encoded: Vec<replay::Encoded> = traces.iter().map(replay::encode).collect();
    crate::print_mesh_failures(&meshes);
    let title = format!(
        "{}: {} trial",
        r.summary.head.model, r.summary.head.environment
    );
    let path = a.out.join("replay.html");
    std::fs::write(
        &path,
        replay::html(&title, &encoded, replay::Script::Inline),
    )
    .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// Runs `run`: the trial of the file, of the crank condition or of the model's generic
/// controller.
pub fn run(a: &RunArgs) -> Result<()> {
    let (mut cfg, model) = config(a)?;
    if a.print_config {
        cfg.controller = Some(cfg.controller_config(&model));
        print!("{}", toml::to_string(&cfg)?);
        return Ok(());
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("--out: cannot create {}", a.out.display()))?;
    let pb = progress_bar(1000, &model.name);
    let outcome = sim::run_trial(&cfg, &mut |f| pb.set_position((f * 1000.0) as u64));
    pb.finish_and_clear();
    let (result, error) = match outcome {
        Ok(r) => (r, None),
        Err(TrialError::Diverged {
            reason, partial, ..
        }) => (*partial, Some(format!("diverged: {reason}"))),
        Err(e @ TrialError::Faults { .. }) => {
            let msg = e.to_string();
            match e {
                TrialError::Faults { partial, .. } => (*partial, Some(msg)),
                _ => unreachable!("matched above"),
            }
        }
        Err(e) => return Err(e.into()),
    };
    for w in &result.summary.head.warnings {
        eprintln!("warning: {w}");
    }
    write_series(&a.out.join("series.csv"), &result, &model)?;
    let text = write_summary(&a.out, &result.summary, error.as_deref())?;
    if a.html {
        write_replay(a, &cfg, &model, &result)?;
    }
    if a.json {
        println!("{text}");
    } else {
        let s = &result.summary;
        let m = &s.measures;
        let mm = |x: Option<f64>| x.map_or("—".into(), |x| format!("{:.3} mm", 1e3 * x));
        println!(
            "{} ({} joints), frame {}, {} environment, {} plant, W = {}, nullspace {}",
            s.head.model,
            s.head.joints.len(),
            s.head.frame,
            s.head.environment,
            s.head.plant,
            s.head.weighting,
            s.head.nullspace_dimension
        );
        if !s.head.locked.is_empty() {
            println!(
                "locked (robot.lock; by default the end effector's joints): {}",
                s.head.locked.join(", ")
            );
        }
        println!(
            "task error RMSE {} (peak {}); force error RMSE {}; joint error RMSE {:.3}°",
            mm(m.task_rmse_m),
            mm(m.task_peak_m),
            m.force_rmse_n.map_or("—".into(), |x| format!("{x:.3} N")),
            m.joint_rmse_rad.to_degrees()
        );
        println!(
            "conflict ∫|P| {:.4} J, ∫P {:.4} J; peak |τ|/τ̄ {:.2}; damped {} / saturated {} / faults {} of {} steps; {} integration steps ({} rejected)",
            m.conflict_energy_j,
            m.conflict_work_j,
            m.peak_torque_ratio,
            s.counts.damped_steps,
            s.counts.saturated_steps,
            s.counts.fault_steps,
            s.counts.control_steps,
            s.counts.physics_steps,
            s.counts.rejected_steps
        );
        if let Some(e) = &m.energy {
            println!(
                "energy [J]: the command's work {:.4} (Task 1 {:.4}, below it {:.4}), the plant's ΔE {:.4}, other work {:.2e}; below Task 1, beyond its spring's release {:.4} (its largest rise {:.4})",
                e.command_work_j,
                e.task_work_j,
                e.lower_work_j,
                e.plant_energy_change_j,
                e.other_work_j,
                e.lower_excess_j,
                e.lower_excess_peak_j
            );
        }
        if let Some(e) = s.counts.tank_energy_min_j {
            println!(
                "energy tank (controller.tank): at least {e:.4} J held; the valve closed in {} of {} steps",
                s.counts.tank_valve_steps, s.counts.control_steps
            );
        }
        if s.counts.damping_guarded_steps > 0 {
            println!(
                "damping guard (limits.damping_rate; ours): the damping scaled down in {} of {} steps, to {:.2} of itself at least",
                s.counts.damping_guarded_steps, s.counts.control_steps, s.counts.damping_scale_min
            );
        }
        if !s.counts.joint_limits.is_empty() {
            let touched: Vec<String> = s
                .counts
                .joint_limits
                .iter()
                .map(|l| {
                    let mut text = format!(
                        "joint {} ({}) {:.3} s, peak stop torque {:.2}, {:.3}° deep",
                        l.joint,
                        l.name,
                        l.time_s,
                        l.peak_stop_torque,
                        l.peak_penetration.to_degrees()
                    );
                    if l.speed_time_s > 0.0 {
                        text += &format!(
                            ", {:.3} s at its velocity limit (up to {:.3} of it)",
                            l.speed_time_s, l.peak_speed_ratio
                        );
                    }
                    text
                })
                .collect();
            println!("at a joint limit: {}", touched.join("; "));
        }
        if let Some(p) = &m.periods {
            let (unit, k) = match p.measure {
                sim::Quantity::PositionM => ("mm", 1e3),
                sim::Quantity::ForceN => ("N", 1.0),
            };
            let expected = p
                .f_expected_n
                .map_or(String::new(), |f| format!(" (f_expected {f:.3} N)"));
            println!(
                "per period: RMSE [{unit}] {:?}, mean {:.3} {unit}; mean f_n {:.3} N{expected}, min f_n {:.3} N",
                p.rmse
                    .iter()
                    .map(|x| format!("{:.3}", x * k))
                    .collect::<Vec<_>>(),
                p.rmse_mean * k,
                p.mean_normal_force_n,
                p.min_normal_force_n
            );
        }
        println!("wrote {}/series.csv and summary.json", a.out.display());
    }
    super::outcome(&a.out, error)
}
