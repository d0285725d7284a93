//! `redundancy run`: one trial of the crank experiment.

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use sim::{Condition, ControllerKind, Nullspace, PlantKind, TrialConfig, TrialError, TrialResult};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// Options of `run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// Weighting matrix: 0 (superposition), I, M, B or K. Default I.
    #[arg(long)]
    weighting: Option<String>,
    /// Nullspace dimension: 1d (6D task) or 4d (translation only). Default 1d.
    #[arg(long)]
    nullspace: Option<String>,
    /// Controller: standard (Kq, 13 s/rev), fast (Kq, 4 s/rev), low (Kq,low, 13 s/rev).
    #[arg(long)]
    controller: Option<String>,
    /// Render the circular constraint (measure the force instead of the position).
    #[arg(long)]
    constrained: bool,
    /// Plant: ideal or hardware (with its default imperfections, coupling and noise). Default hardware.
    #[arg(long)]
    plant: Option<String>,
    /// Seed of the hardware errors and the noise. Default 1.
    #[arg(long)]
    seed: Option<u64>,
    /// Full trial configuration (TOML, as printed by --print-config); flags override it.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Output directory for series.csv and summary.json.
    #[arg(long, default_value = "out/run")]
    out: PathBuf,
    /// Print the summary as JSON.
    #[arg(long)]
    json: bool,
    /// Print the full default configuration (with the flags applied) and exit.
    #[arg(long)]
    print_config: bool,
}

fn parse_nullspace(s: &str) -> Result<Nullspace> {
    match s {
        "1d" | "1D" => Ok(Nullspace::OneD),
        "4d" | "4D" => Ok(Nullspace::FourD),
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
fn config(a: &RunArgs) -> Result<TrialConfig> {
    let mut cfg = match &a.config {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("--config: cannot read {}", path.display()))?;
            toml::from_str::<TrialConfig>(&text)
                .with_context(|| format!("in {}", path.display()))?
        }
        None => {
            let plant = parse_plant(a.plant.as_deref().unwrap_or("hardware"))?;
            TrialConfig::new(Condition {
                weighting: "I".into(),
                nullspace: Nullspace::OneD,
                controller: ControllerKind::Standard,
                constrained: a.constrained,
                plant,
                seed: 1,
            })
        }
    };
    let c = &mut cfg.condition;
    if let Some(w) = &a.weighting {
        if !["0", "I", "M", "B", "K"].contains(&w.as_str()) {
            bail!("--weighting: \"{w}\" is not 0, I, M, B or K");
        }
        c.weighting = w.clone();
    }
    if let Some(n) = &a.nullspace {
        c.nullspace = parse_nullspace(n)?;
    }
    if let Some(k) = &a.controller {
        c.controller = parse_controller(k)?;
    }
    if let Some(p) = &a.plant {
        let kind = parse_plant(p)?;
        if kind != c.plant {
            // A different plant brings its own imperfections, coupling and sensor noise.
            let fresh = TrialConfig::new(Condition {
                plant: kind,
                ..c.clone()
            });
            cfg.plant = fresh.plant;
            cfg.handle = fresh.handle;
            cfg.handle_noise = fresh.handle_noise;
        }
        cfg.condition.plant = kind;
    }
    let c = &mut cfg.condition;
    if a.constrained {
        c.constrained = true;
    }
    if let Some(s) = a.seed {
        c.seed = s;
    }
    cfg.handle.constrained = cfg.condition.constrained;
    Ok(cfg)
}

/// Writes the time series as CSV.
pub fn write_series(path: &Path, r: &TrialResult) -> Result<()> {
    let mut w =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    let n = r.samples.first().map_or(7, |s| s.q.len());
    let mut head: Vec<String> = vec!["motion".into(), "t".into(), "phi".into()];
    for k in ["q", "qd", "tau"] {
        head.extend((1..=n).map(|j| format!("{k}{j}")));
    }
    head.extend(
        [
            "ee_x", "ee_y", "ee_z", "ee_rx", "ee_ry", "ee_rz", "handle_x", "handle_y", "force_x",
            "force_y", "f_n",
        ]
        .map(String::from),
    );
    w.write_record(&head)?;
    for s in &r.samples {
        let mut row: Vec<String> = vec![
            s.motion.to_string(),
            format!("{}", s.t),
            format!("{}", s.phi),
        ];
        for v in [&s.q, &s.qd, &s.tau] {
            row.extend(v.iter().map(|x| format!("{x}")));
        }
        row.extend(
            s.ee_position
                .iter()
                .chain(&s.ee_rotation)
                .chain(&s.handle)
                .chain(&s.force)
                .map(|x| format!("{x}")),
        );
        row.push(format!("{}", s.normal_force));
        w.write_record(&row)?;
    }
    w.flush()?;
    Ok(())
}

/// A progress bar on a terminal, nothing otherwise.
pub fn progress_bar(len: u64, what: &str) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(len);
    pb.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {percent}% ({elapsed} / ~{duration})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}

/// Runs `run`.
pub fn run(a: &RunArgs) -> Result<()> {
    let cfg = config(a)?;
    if a.print_config {
        print!("{}", toml::to_string(&cfg)?);
        return Ok(());
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("--out: cannot create {}", a.out.display()))?;
    let pb = progress_bar(1000, &cfg.condition.label());
    let outcome = sim::run_trial(&cfg, &mut |f| pb.set_position((f * 1000.0) as u64));
    pb.finish_and_clear();
    let (result, error) = match outcome {
        Ok(r) => (r, None),
        Err(TrialError::Diverged {
            motion,
            reason,
            partial,
        }) => (*partial, Some(format!("motion {motion}: {reason}"))),
        Err(e) => return Err(e.into()),
    };
    write_series(&a.out.join("series.csv"), &result)?;
    let mut summary = serde_json::to_value(&result.summary)?;
    summary["error"] = serde_json::json!(error);
    let text = serde_json::to_string_pretty(&summary)?;
    std::fs::write(a.out.join("summary.json"), &text)?;
    if a.json {
        println!("{text}");
    } else {
        let s = &result.summary;
        let unit = if matches!(s.measure, sim::Measure::PositionM) {
            "m"
        } else {
            "N"
        };
        println!("{}", s.condition.label());
        println!(
            "RMSE per revolution [{unit}]: {:?}",
            s.rmse.iter().map(|x| format!("{x:.5}")).collect::<Vec<_>>()
        );
        println!(
            "RMSE mean: {:.5} {unit}; mean f_n {:.3} N (f_expected {:.3} N); min f_n {:.3} N",
            s.rmse_mean, s.mean_normal_force_n, s.f_expected_n, s.min_normal_force_n
        );
        println!("wrote {}/series.csv and summary.json", a.out.display());
    }
    if let Some(e) = error {
        bail!(
            "the trial diverged: {e} (the record up to then is in {})",
            a.out.display()
        );
    }
    Ok(())
}
