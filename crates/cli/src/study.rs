//! `redundancy study FILE.toml`: a grid of trials declared by config path; `study merge`
//! joins the shards of a cluster run.

use crate::run::progress_bar;
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use hermus2021::study::Crank;
use std::path::{Path, PathBuf};
use study::trials::Trials;
use study::{analysis, Experiment, Study};

/// Options of `study`.
#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct StudyArgs {
    #[command(subcommand)]
    command: Option<StudyCommand>,
    /// The study file (TOML: a `[trial]` base for any arm, see `study::grid`; a `[condition]`
    /// base for the paper's crank trial, see `hermus2021::study`).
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

/// Runs `study`: a file with a `[condition]` base studies the paper's crank trial, one with a
/// `[trial]` base the general trial of any arm.
pub fn run(a: &StudyArgs) -> Result<()> {
    if let Some(StudyCommand::Merge { shards, out }) = &a.command {
        let n = study::table::merge(shards, out).map_err(anyhow::Error::msg)?;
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
    let table: toml::Table =
        toml::from_str(&text).with_context(|| format!("in {}", file.display()))?;
    if table.contains_key("condition") {
        run_with(a, file, &text, &Crank::default())
    } else {
        let dir = file.parent().unwrap_or(Path::new(".")).to_path_buf();
        run_with(a, file, &text, &Trials { dir })
    }
}

fn run_with<E: Experiment>(a: &StudyArgs, file: &Path, text: &str, e: &E) -> Result<()> {
    let s = Study::from_toml(text, e).map_err(|x| anyhow::anyhow!("{}: {x}", file.display()))?;
    let mut points = s.points(e).map_err(anyhow::Error::msg)?;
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
    let outcomes = e.run(points.iter().map(|p| p.config.clone()).collect(), &|| {
        pb.inc(1)
    });
    pb.finish_and_clear();
    let header = study::table::header(e, &s.factors);
    study::table::write_csv(
        &a.out.join("study.csv"),
        &header,
        &study::table::rows(e, &points, &outcomes),
    )
    .map_err(anyhow::Error::msg)?;
    // A shard is a slice: its ANOVA and plots would describe part of the grid.
    let whole = a.shard.is_none();
    let anova = if whole {
        analysis::anova(&s, e, &points, &outcomes)
    } else {
        None
    };
    let json = analysis::json(&s, e, &points, &outcomes, anova.as_ref());
    std::fs::write(
        a.out.join("study.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    if whole {
        analysis::plots(&a.out, &s, e, &points, &outcomes).map_err(anyhow::Error::msg)?;
    }
    let failed = outcomes.iter().filter(|o| e.failed(o)).count();
    println!(
        "{} of {total} trials in {:.1} s ({failed} failed); wrote {}/study.csv and study.json",
        points.len(),
        start.elapsed().as_secs_f64(),
        a.out.display()
    );
    match &anova {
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
