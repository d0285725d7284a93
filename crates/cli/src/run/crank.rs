//! `redundancy run` of the paper's crank trial (a config with a `[condition]`, or the crank's
//! flags).

use super::{write_summary, RunArgs};
use crate::progress::progress_bar;
use anyhow::{bail, Context, Result};
use hermus2021::experiment::crank::{
    Condition, ControllerKind, Nullspace, TrialConfig, TrialError, TrialResult,
};
use sim::PlantKind;
use std::path::Path;

fn parse_nullspace(s: &str) -> Result<Nullspace> {
    match s {
        "1d" => Ok(Nullspace::OneD),
        "4d" => Ok(Nullspace::FourD),
        _ => bail!("--nullspace: \"{s}\" is not 1d or 4d"),
    }
}

fn parse_controller(s: &str) -> Result<ControllerKind> {
    match s {
        "standard" => Ok(ControllerKind::Standard),
        "fast" => Ok(ControllerKind::Fast),
        "low" => Ok(ControllerKind::Low),
        _ => bail!("--controller: \"{s}\" is not standard, fast or low"),
    }
}

fn parse_plant(s: &str) -> Result<PlantKind> {
    match s {
        "ideal" => Ok(PlantKind::Ideal),
        "hardware" => Ok(PlantKind::Hardware),
        _ => bail!("--plant: \"{s}\" is not ideal or hardware"),
    }
}

/// The trial configuration from the file (if any) and the flags.
pub fn config(a: &RunArgs) -> Result<TrialConfig> {
    let mut cfg = match &a.config {
        Some(path) => {
            let text = rbd::read_text(path, sim::MAX_CONFIG_BYTES, "a configuration file")
                .map_err(|e| anyhow::anyhow!("--config: cannot read {}: {e}", path.display()))?;
            toml::from_str::<TrialConfig>(&text)
                .with_context(|| format!("in {}", path.display()))?
        }
        None => TrialConfig::new(Condition {
            weighting: hermus2021::experiment::crank::Weighting::Identity,
            nullspace: Nullspace::OneD,
            controller: ControllerKind::Standard,
            constrained: false,
            plant: PlantKind::Hardware,
            seed: 1,
            replicate: 0,
        }),
    };
    if cfg.controller.is_some() && (a.nullspace.is_some() || a.controller.is_some()) {
        bail!("--nullspace and --controller choose the condition's preset, but the config has its own [controller]: edit that section, or remove it to use the preset");
    }
    if let Some(w) = &a.weighting {
        let w: hermus2021::experiment::crank::Weighting =
            w.parse().map_err(|e| anyhow::anyhow!("--weighting: {e}"))?;
        cfg.condition.weighting = w;
        if let Some(c) = &mut cfg.controller {
            c.projector.weighting = control::WeightingSpec::Name(w);
        }
    }
    if let Some(n) = &a.nullspace {
        cfg.condition.nullspace = parse_nullspace(n)?;
    }
    if let Some(k) = &a.controller {
        cfg.condition.controller = parse_controller(k)?;
    }
    if let Some(p) = &a.plant {
        let kind = parse_plant(p)?;
        if kind != cfg.plant.kind {
            // A different plant brings its own imperfections, coupling and sensor noise.
            let fresh = TrialConfig::new(Condition {
                plant: kind,
                ..cfg.condition.clone()
            });
            cfg.plant = fresh.plant;
            cfg.handle = fresh.handle;
            cfg.handle_noise = fresh.handle_noise;
        }
        cfg.condition.plant = kind;
    }
    if a.constrained {
        cfg.condition.constrained = true;
    }
    if let Some(s) = a.seed {
        cfg.condition.seed = s;
    }
    if let Some(r) = a.replicate {
        cfg.condition.replicate = r;
    }
    if let Some(m) = &a.model {
        cfg.robot.model = m.clone();
    }
    if let Some(l) = a.tool_length {
        cfg.robot.tool_length = l;
    }
    cfg.handle.constrained = cfg.condition.constrained;
    if cfg.protocol.record_every == 0 {
        bail!("protocol.record_every = 0 would record nothing, and run writes series.csv: use 1 or more");
    }
    let n = cfg.robot.model().map_err(anyhow::Error::msg)?.nv();
    cfg.validate(n).map_err(anyhow::Error::msg)?;
    Ok(cfg)
}

/// Writes the time series as CSV, joint columns named by joint, units in every name.
pub fn write_series(path: &Path, r: &TrialResult, joints: &[String]) -> Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut head: Vec<String> = vec!["motion".into(), "t_s".into(), "phi_rad".into()];
    for (k, unit) in [("q", "rad"), ("qd", "rad_s"), ("tau", "nm")] {
        head.extend(joints.iter().map(|j| format!("{k}_{j}_{unit}")));
    }
    head.extend(
        [
            "ee_x_m",
            "ee_y_m",
            "ee_z_m",
            "ee_rx_rad",
            "ee_ry_rad",
            "ee_rz_rad",
            "handle_x_m",
            "handle_y_m",
            "force_x_n",
            "force_y_n",
            "f_n_n",
        ]
        .map(String::from),
    );
    w.write_record(&head)?;
    let mut row: Vec<String> = Vec::with_capacity(head.len());
    let period = r.summary.measures.condition.controller.period();
    for s in &r.samples {
        row.clear();
        let phi = hermus2021::experiment::crank::crank_angle(s.t, period);
        row.extend([s.motion.to_string(), s.t.to_string(), phi.to_string()]);
        for v in [&s.q, &s.qd, &s.tau] {
            row.extend(v.iter().map(|x| x.to_string()));
        }
        let (handle, f_n) = hermus2021::experiment::crank::handle_reading(s);
        let force = s.reading.map_or([f64::NAN; 2], |r| [r.force.x, r.force.y]);
        row.extend(
            s.position
                .iter()
                .chain(&s.rotation)
                .chain(&handle)
                .chain(&force)
                .chain(std::iter::once(&f_n))
                .map(|x| x.to_string()),
        );
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}

/// Writes `replay.html` of the crank trial's first motion (and, with --compare, of the same
/// condition with another W): f_n against f_expected, the constraint when it is rendered.
fn write_replay(a: &RunArgs, cfg: &TrialConfig, r: &TrialResult) -> Result<()> {
    let mut runs = vec![(cfg.clone(), r.clone())];
    if let Some(w) = &a.compare {
        let mut other = cfg.clone();
        let w: hermus2021::experiment::crank::Weighting =
            w.parse().map_err(|e| anyhow::anyhow!("--compare: {e}"))?;
        other.condition.weighting = w;
        if let Some(c) = &mut other.controller {
            c.projector.weighting = control::WeightingSpec::Name(w);
        }
        let o = match hermus2021::experiment::crank::run_trial(&other, &mut |_| {}) {
            Ok(o) => o,
            Err(TrialError::Diverged { partial, .. } | TrialError::Faults { partial, .. }) => {
                *partial
            }
            Err(e) => return Err(e.into()),
        };
        runs.push((other, o));
    }
    let model = cfg.robot.model().map_err(anyhow::Error::msg)?;
    let traces = runs
        .iter()
        .map(|(c, r)| {
            hermus2021::outputs::replays::trace(
                format!("W = {}", c.condition.weighting),
                c,
                Some(&r.summary),
                None,
                hermus2021::outputs::replays::first_motion(&r.samples),
                &model,
            )
        })
        .collect::<Result<Vec<_>, String>>()
        .map_err(anyhow::Error::msg)?;
    let path = a.out.join("replay.html");
    std::fs::write(
        &path,
        replay::page(&format!("The crank, {}", cfg.condition.label()), &traces),
    )
    .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// Runs `run` of the crank trial.
pub fn run(a: &RunArgs) -> Result<()> {
    let mut cfg = config(a)?;
    if a.print_config {
        cfg.controller = Some(cfg.controller_config());
        print!("{}", toml::to_string(&cfg)?);
        return Ok(());
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("--out: cannot create {}", a.out.display()))?;
    let pb = progress_bar(1000, &cfg.condition.label());
    let outcome = hermus2021::experiment::crank::run_trial(&cfg, &mut |f| {
        pb.set_position((f * 1000.0) as u64)
    });
    pb.finish_and_clear();
    let (result, error) = match outcome {
        Ok(r) => (r, None),
        Err(TrialError::Diverged {
            motion,
            reason,
            partial,
        }) => (
            *partial,
            Some(format!("diverged: motion {motion}: {reason}")),
        ),
        Err(e @ TrialError::Faults { .. }) => {
            let msg = e.to_string();
            match e {
                TrialError::Faults { partial, .. } => (*partial, Some(msg)),
                _ => unreachable!(),
            }
        }
        Err(e) => return Err(e.into()),
    };
    let joints: Vec<String> = cfg
        .robot
        .model()
        .map_err(anyhow::Error::msg)?
        .joints
        .iter()
        .map(|j| j.name.clone())
        .collect();
    write_series(&a.out.join("series.csv"), &result, &joints)?;
    let text = write_summary(&a.out, &result.summary, error.as_deref())?;
    if a.html {
        write_replay(a, &cfg, &result)?;
    }
    if a.json {
        println!("{text}");
    } else {
        let s = &result.summary;
        let unit = if matches!(
            s.measures.measure,
            hermus2021::experiment::crank::Measure::PositionM
        ) {
            "m"
        } else {
            "N"
        };
        println!("{}", s.measures.condition.label());
        println!(
            "RMSE per revolution [{unit}]: {:?}",
            s.measures
                .rmse
                .iter()
                .map(|x| format!("{x:.5}"))
                .collect::<Vec<_>>()
        );
        println!(
            "RMSE mean: {:.5} {unit}; mean f_n {:.3} N (f_expected {:.3} N); min f_n {:.3} N",
            s.measures.rmse_mean,
            s.measures.mean_normal_force_n,
            s.measures.f_expected_n,
            s.measures.min_normal_force_n
        );
        println!("wrote {}/series.csv and summary.json", a.out.display());
    }
    super::outcome(&a.out, error)
}
