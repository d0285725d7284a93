//! `redundancy study FILE.toml`: a grid of trials declared by config path; `study merge`
//! joins the shards of a cluster run.

use crate::run::progress_bar;
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use hermus2021::figures::{self, Bar, BarPanel, Group, Panel};
use hermus2021::study::{self, Study};
use std::path::PathBuf;

/// Options of `study`.
#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct StudyArgs {
    #[command(subcommand)]
    command: Option<StudyCommand>,
    /// The study file (TOML; see the `hermus2021::study` docs for its keys).
    file: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "out/study")]
    out: PathBuf,
    /// Run only shard i of N (every N-th trial from the i-th), e.g. 0/3.
    #[arg(long)]
    shard: Option<String>,
    /// Print the grid (trial, levels) and exit.
    #[arg(long)]
    list: bool,
}

#[derive(Subcommand, Debug)]
enum StudyCommand {
    /// Join shard directories into what one run writes.
    Merge {
        /// The shards' output directories.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// Output directory.
        #[arg(long, default_value = "out/study")]
        out: PathBuf,
    },
}

fn parse_shard(s: &str) -> Result<(usize, usize)> {
    let (i, n) = s
        .split_once('/')
        .with_context(|| format!("--shard: \"{s}\" is not i/N"))?;
    let (i, n): (usize, usize) = (
        i.trim()
            .parse()
            .with_context(|| format!("--shard: \"{i}\" is not a number"))?,
        n.trim()
            .parse()
            .with_context(|| format!("--shard: \"{n}\" is not a number"))?,
    );
    if n == 0 || i >= n {
        bail!("--shard: {i}/{n} needs 0 ≤ i < N");
    }
    Ok((i, n))
}

/// Runs `study`.
pub fn run(a: &StudyArgs) -> Result<()> {
    if let Some(StudyCommand::Merge { shards, out }) = &a.command {
        let n = study::merge(shards, out).map_err(anyhow::Error::msg)?;
        println!(
            "merged {n} trials from {} shards into {}/study.csv",
            shards.len(),
            out.display()
        );
        return Ok(());
    }
    let Some(file) = &a.file else {
        bail!("give a study file (redundancy study FILE.toml) or `study merge`");
    };
    let text =
        std::fs::read_to_string(file).with_context(|| format!("cannot read {}", file.display()))?;
    let s = Study::from_toml(&text).map_err(|e| anyhow::anyhow!("{}: {e}", file.display()))?;
    let mut points = s.points().map_err(anyhow::Error::msg)?;
    if a.list {
        println!("trial,replicate,{}", s.factors.join(","));
        for p in &points {
            println!("{},{},{}", p.index, p.replicate, p.levels.join(","));
        }
        return Ok(());
    }
    let total = points.len();
    if let Some(sh) = &a.shard {
        let (i, n) = parse_shard(sh)?;
        points = study::shard(points, i, n);
    }
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("--out: cannot create {}", a.out.display()))?;
    let pb = progress_bar(points.len() as u64, "study");
    let start = std::time::Instant::now();
    let runs = study::run(&points, &|| pb.inc(1));
    pb.finish_and_clear();
    let header = study::header(&s.factors);
    study::write_csv(
        &a.out.join("study.csv"),
        &header,
        &study::rows(&points, &runs),
    )
    .map_err(anyhow::Error::msg)?;
    let anova = if a.shard.is_none() {
        study::anova(&s, &points, &runs)
    } else {
        None
    };
    let json = serde_json::json!({
        "factors": s.factors,
        "replicates": s.file.replicates,
        "trials": points.iter().zip(&runs).map(|(p, r)| serde_json::json!({
            "trial": p.index, "replicate": p.replicate, "levels": p.levels,
            "summary": r.summary, "error": r.error,
        })).collect::<Vec<_>>(),
        "anova": anova.as_ref().map(|x| match x { Ok(t) => serde_json::json!({"factors": s.file.anova, "table": t}), Err(e) => serde_json::json!({"error": e}) }),
    });
    std::fs::write(
        a.out.join("study.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    if a.shard.is_none() {
        plots(&a.out, &s, &points, &runs).map_err(anyhow::Error::msg)?;
    }
    let failed = runs.iter().filter(|r| r.error.is_some()).count();
    println!(
        "{} of {total} trials in {:.1} s ({failed} failed); wrote {}/study.csv and study.json",
        points.len(),
        start.elapsed().as_secs_f64(),
        a.out.display()
    );
    if let Some(Ok(t)) = &anova {
        for (name, x) in [
            (&s.file.anova[0], t.a),
            (&s.file.anova[1], t.b),
            (&"interaction".to_string(), t.interaction),
        ] {
            println!(
                "ANOVA {name}: F({}, {}) = {:.2}, p = {:.2e}, partial η² = {:.3}",
                x.df, x.df_error, x.f, x.p, x.partial_eta_squared
            );
        }
    } else if let Some(Err(e)) = &anova {
        eprintln!("no ANOVA: {e}");
    }
    Ok(())
}

/// One figure per factor: the mean RMSE at each level, position and force apart.
fn plots(
    dir: &std::path::Path,
    s: &Study,
    points: &[study::Point],
    runs: &[hermus2021::sweep::Run],
) -> Result<(), String> {
    for (fi, factor) in s.factors.iter().enumerate() {
        let mut panels = Vec::new();
        for (measure, unit, k) in [
            (hermus2021::crank::Measure::PositionM, "mm", 1e3),
            (hermus2021::crank::Measure::ForceN, "N", 1.0),
        ] {
            let groups: Vec<Group> = s.levels[fi]
                .iter()
                .map(|lv| {
                    let level = match lv {
                        toml::Value::String(x) => x.clone(),
                        other => other.to_string(),
                    };
                    let v: Vec<f64> = points
                        .iter()
                        .zip(runs)
                        .filter(|(p, _)| p.levels[fi] == level)
                        .filter_map(|(_, r)| r.summary.as_ref())
                        .filter(|x| x.measure == measure)
                        .map(|x| x.rmse_mean * k)
                        .collect();
                    let m = v.iter().sum::<f64>() / v.len().max(1) as f64;
                    Group {
                        label: level.clone(),
                        bars: vec![Bar {
                            label: format!("mean RMSE [{unit}]"),
                            value: if v.is_empty() { f64::NAN } else { m },
                            err: 0.0,
                            mark: None,
                            color: 1,
                        }],
                    }
                })
                .collect();
            if groups.iter().any(|g| g.bars[0].value.is_finite()) {
                panels.push(Panel::Bars(BarPanel {
                    title: format!(
                        "{} trials",
                        if k == 1.0 {
                            "constrained"
                        } else {
                            "unconstrained"
                        }
                    ),
                    y_label: format!("RMSE [{unit}]"),
                    groups,
                }));
            }
        }
        if !panels.is_empty() {
            let cols = panels.len();
            figures::save(
                dir,
                &format!("study_{}", factor.replace('.', "_")),
                &format!("Mean RMSE against {factor}"),
                &panels,
                cols,
            )?;
        }
    }
    Ok(())
}
