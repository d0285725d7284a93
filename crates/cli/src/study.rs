//! `redundancy study FILE.toml`: a grid of trials declared by config path; `study merge`
//! joins the shards of a cluster run.

use crate::progress::progress_bar;
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use hermus2021::experiment::study::Crank;
use std::path::{Path, PathBuf};
use study::trials::Trials;
use study::{Experiment, Study};

/// Options of `study`.
#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct StudyArgs {
    #[command(subcommand)]
    command: Option<StudyCommand>,
    /// The study file (TOML: a `[trial]` base for any arm, see `study::grid`; a `[condition]`
    /// base for the paper's crank trial, see `hermus2021::experiment::study`).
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
    /// Also write every trial's replay page and their index, in OUT/replays.
    #[arg(long)]
    html: bool,
    /// With --html: where `package://NAME/…` mesh files are looked for (DIR/NAME/… or DIR/…
    /// if DIR is NAME), before ROS_PACKAGE_PATH and the URDF's own directories; repeatable.
    #[arg(long, value_name = "DIR", requires = "html")]
    package_path: Vec<PathBuf>,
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

/// Runs `study`: a file with a `[condition]` base studies the paper's crank trial, one with a
/// `[trial]` base the general trial of any arm.
pub fn run(a: &StudyArgs) -> Result<()> {
    if let Some(StudyCommand::Merge { shards, out }) = &a.command {
        let first = shards.first().context("give the shards' directories")?;
        let (text, dir) = study::run::source(first).map_err(anyhow::Error::msg)?;
        let r = if is_crank(&text)? {
            merge_with(&text, shards, out, &Crank::default())?
        } else {
            let dir = dir.unwrap_or_else(|| PathBuf::from("."));
            merge_with(&text, shards, out, &Trials { dir })?
        };
        println!(
            "merged {} trials from {} shards into {}/study.csv and study.json (with the ANOVA and figures of the whole grid)",
            r.trials,
            shards.len(),
            out.display()
        );
        return Ok(());
    }
    let Some(file) = &a.file else {
        bail!("give a study file (redundancy study FILE.toml) or `study merge`");
    };
    let text = rbd::read_text(file, sim::MAX_CONFIG_BYTES, "a study file")
        .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", file.display()))?;
    if is_crank(&text).with_context(|| format!("in {}", file.display()))? {
        run_with(a, file, &text, &Crank::default())
    } else {
        run_with(a, file, &text, &Trials { dir: dir_of(file) })
    }
}

/// Whether a study file's base is the paper's crank (`[condition]`) rather than a general
/// trial (`[trial]`).
fn is_crank(text: &str) -> Result<bool> {
    let table: toml::Table = toml::from_str(text)?;
    Ok(table.contains_key("condition"))
}

/// The directory of a study file, absolute (it is recorded in study.json for the merge).
fn dir_of(file: &Path) -> PathBuf {
    let dir = file.parent().unwrap_or(Path::new("."));
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    dir.canonicalize().unwrap_or_else(|_| dir.to_path_buf())
}

fn merge_with<E: Experiment>(
    text: &str,
    shards: &[PathBuf],
    out: &Path,
    e: &E,
) -> Result<study::run::StudyRun> {
    let s = Study::from_toml(text, e).map_err(anyhow::Error::msg)?;
    study::run::merge(&s, e, shards, out).map_err(anyhow::Error::msg)
}

fn run_with<E: Experiment>(a: &StudyArgs, file: &Path, text: &str, e: &E) -> Result<()> {
    let s = Study::from_toml(text, e).map_err(|x| anyhow::anyhow!("{}: {x}", file.display()))?;
    if a.list {
        let points = s.points(e).map_err(anyhow::Error::msg)?;
        println!("trial,replicate,{}", s.factors.join(","));
        for p in &points {
            println!("{},{},{}", p.index, p.replicate, p.levels.join(","));
        }
        return Ok(());
    }
    let shard = a.shard.as_deref().map(parse_shard).transpose()?;
    let points = study::run::points(&s, e, shard).map_err(anyhow::Error::msg)?;
    let pb = progress_bar(points.0.len() as u64, "study");
    let r = study::run::run_points(
        &s,
        e,
        points,
        shard.is_none(),
        &a.out,
        a.html.then_some(&a.package_path[..]),
        &|| pb.inc(1),
    )
    .map_err(anyhow::Error::msg)?;
    pb.finish_and_clear();
    println!(
        "{} of {} trials in {:.1} s ({:.1} trials/s; {} failed); wrote {}/study.csv and study.json{}",
        r.trials,
        r.total,
        r.wall_s,
        r.trials as f64 / r.wall_s.max(1e-9),
        r.failed,
        a.out.display(),
        if a.html {
            format!(
                ", and the replays in {}/replays/index.html",
                a.out.display()
            )
        } else {
            String::new()
        }
    );
    match &r.anova {
        Some(Ok((m, t))) => {
            for (name, x) in [
                (&s.anova[0], t.a),
                (&s.anova[1], t.b),
                (&"interaction".to_string(), t.interaction),
            ] {
                println!(
                    "ANOVA of {m}, {name}: F({}, {}) = {:.2}, p = {:.2e}, partial η² = {:.3}",
                    x.df, x.df_error, x.f, x.p, x.partial_eta_squared
                );
            }
        }
        Some(Err(x)) => eprintln!("no ANOVA: {x}"),
        None => {}
    }
    Ok(())
}
