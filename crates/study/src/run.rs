//! A study run end to end: the grid (or one shard of it) through the experiment, then
//! everything a run writes into one directory.

use crate::pages::Pages;
use crate::stats::TwoWayAnova;
use crate::{analysis, table, Experiment, Point, Study};
use std::path::{Path, PathBuf};

/// The directory of a run's replay pages, in its output directory.
pub const REPLAYS: &str = "replays";

/// Writes `dir/index.html`: one row per trial (its levels, trial-level values, error), linked to
/// its page where `dir` has one.
fn index<E: Experiment>(
    study: &Study,
    experiment: &E,
    points: &[Point<E::Config>],
    outcomes: &[E::Outcome],
    dir: &Path,
) -> Result<(), String> {
    let mut names: Vec<String> = Vec::new();
    for o in outcomes {
        for (k, _) in experiment.values(o) {
            if !names.contains(&k) {
                names.push(k);
            }
        }
    }
    let mut header = vec!["trial".to_string(), "replicate".to_string()];
    header.extend(study.factors.iter().cloned());
    header.extend(names.iter().cloned());
    header.push("failed".into());
    let rows = points
        .iter()
        .zip(outcomes)
        .map(|(p, o)| {
            let values = experiment.values(o);
            let mut cells = vec![p.index.to_string(), p.replicate.to_string()];
            cells.extend(p.levels.iter().cloned());
            cells.extend(names.iter().map(|n| {
                values
                    .iter()
                    .find(|(k, _)| k == n)
                    .map_or(String::new(), |(_, v)| format!("{v:.4}"))
            }));
            cells.push(if experiment.failed(o) { "yes" } else { "" }.into());
            let file = Pages::file(p.index);
            (cells, dir.join(&file).exists().then_some(file))
        })
        .collect();
    crate::pages::index(
        dir,
        "A study's trials",
        &format!(
            "{} trials; each row opens its replay (the arm in 3D, its paths, forces and torques against time). Values as in study.csv.",
            points.len()
        ),
        &[("Trials".into(), header, rows)],
    )
}

/// Copies the replay pages of shard directories into `out/replays`; whether there were any.
fn copy_pages(shards: &[std::path::PathBuf], out: &Path) -> Result<bool, String> {
    let dest = out.join(REPLAYS);
    let mut any = false;
    for dir in shards {
        let Ok(entries) = std::fs::read_dir(dir.join(REPLAYS)) else {
            continue;
        };
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            if name.starts_with("trial-") && name.ends_with(".html") {
                if !any {
                    Pages::new(&dest, &[])?;
                    any = true;
                }
                std::fs::copy(e.path(), dest.join(&name))
                    .map_err(|x| format!("cannot copy {}: {x}", e.path().display()))?;
            }
        }
        // The pages' shared data and meshes (a mesh is named by its content: the same in every
        // shard that draws it).
        for sub in ["data", "meshes"] {
            let Ok(entries) = std::fs::read_dir(dir.join(REPLAYS).join(sub)) else {
                continue;
            };
            std::fs::create_dir_all(dest.join(sub))
                .map_err(|x| format!("cannot create {}/{sub}: {x}", dest.display()))?;
            for e in entries.flatten() {
                std::fs::copy(e.path(), dest.join(sub).join(e.file_name()))
                    .map_err(|x| format!("cannot copy {}: {x}", e.path().display()))?;
            }
        }
    }
    Ok(any)
}

/// What a run wrote and found.
#[derive(Debug)]
pub struct StudyRun {
    /// Trials run (those of the shard).
    pub trials: usize,
    /// Trials in the whole grid.
    pub total: usize,
    /// Trials that failed.
    pub failed: usize,
    /// Wall time of the trials [s].
    pub wall_s: f64,
    /// `study.csv`'s header.
    pub header: Vec<String>,
    /// `study.csv`'s rows.
    pub rows: Vec<Vec<String>>,
    /// `study.json`.
    pub json: serde_json::Value,
    /// The ANOVA (whole grids with two `anova` factors only).
    pub anova: Option<Result<(String, TwoWayAnova), String>>,
}

/// Runs `study` of `experiment` — shard `i` of `n` when given (every n-th trial from the
/// i-th) — and writes `study.csv` and `study.json` into `out`, and for a whole grid the
/// figures; with `html` also every trial's replay page and their index in `out/replays`
/// (`package://` meshes looked for in its directories, then `ROS_PACKAGE_PATH`'s); `tick`
/// once per finished trial.
pub fn run<E: Experiment>(
    study: &Study,
    experiment: &E,
    shard: Option<(usize, usize)>,
    out: &Path,
    html: Option<&[PathBuf]>,
    tick: &(dyn Fn() + Sync),
) -> Result<StudyRun, String> {
    let points = points(study, experiment, shard)?;
    run_points(study, experiment, points, shard.is_none(), out, html, tick)
}

/// Points of a grid, and the whole grid's size.
pub type Points<C> = (Vec<Point<C>>, usize);

/// The points of the grid, or of shard `i` of `n`, and the grid's size.
pub fn points<E: Experiment>(
    study: &Study,
    experiment: &E,
    shard: Option<(usize, usize)>,
) -> Result<Points<E::Config>, String> {
    let points = study.points(experiment)?;
    let total = points.len();
    match shard {
        Some((i, n)) if n == 0 || i >= n => Err(format!("shard {i}/{n}: needs 0 ≤ i < N")),
        Some((i, n)) => Ok((crate::shard(points, i, n), total)),
        None => Ok((points, total)),
    }
}

/// [`run`] on given points (of a grid of `total`); `whole` when they are the whole grid.
pub fn run_points<E: Experiment>(
    study: &Study,
    experiment: &E,
    (points, total): Points<E::Config>,
    whole: bool,
    out: &Path,
    html: Option<&[PathBuf]>,
    tick: &(dyn Fn() + Sync),
) -> Result<StudyRun, String> {
    let start = std::time::Instant::now();
    let pages = match html {
        Some(dirs) => Some(Pages::new(&out.join(REPLAYS), &study.factors)?.package_path(dirs)),
        None => None,
    };
    let outcomes = experiment.run(&points, pages.as_ref(), tick)?;
    let wall_s = start.elapsed().as_secs_f64();
    if let Some(pages) = &pages {
        index(study, experiment, &points, &outcomes, &pages.dir)?;
    }
    write(
        study,
        experiment,
        (&points, total),
        &outcomes,
        whole,
        out,
        wall_s,
    )
}

/// Writes what a run of `points` (of a grid of `total`) with `outcomes` writes into `out`:
/// `study.csv`, `study.json` and, for the whole grid, the ANOVA and the figures.
fn write<E: Experiment>(
    study: &Study,
    experiment: &E,
    (points, total): (&[Point<E::Config>], usize),
    outcomes: &[E::Outcome],
    whole: bool,
    out: &Path,
    wall_s: f64,
) -> Result<StudyRun, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let header = table::header(experiment, &study.factors);
    let rows = table::rows(experiment, points, outcomes);
    table::write_csv(&out.join("study.csv"), &header, &rows)?;
    // A shard is a slice: its ANOVA and plots would describe part of the grid.
    let anova = if whole {
        analysis::anova(study, experiment, points, outcomes)
    } else {
        None
    };
    let json = analysis::json(study, experiment, points, outcomes, anova.as_ref());
    let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    std::fs::write(out.join("study.json"), text)
        .map_err(|e| format!("cannot write {}/study.json: {e}", out.display()))?;
    if whole {
        analysis::plots(out, study, experiment, points, outcomes)?;
        if let Some(spec) = &study.stability {
            crate::stability::write(out, spec, study, experiment, points, outcomes)?;
        }
    }
    Ok(StudyRun {
        trials: points.len(),
        total,
        failed: outcomes.iter().filter(|o| experiment.failed(o)).count(),
        wall_s,
        header,
        rows,
        json,
        anova,
    })
}

/// The largest shard `study.json` read [bytes]: 256 MiB (about 2 kB per trial).
pub const MAX_SHARD_BYTES: u64 = 256 << 20;

/// The study file text and directory recorded in a shard's `study.json`.
pub fn source(shard: &Path) -> Result<(String, Option<std::path::PathBuf>), String> {
    let path = shard.join("study.json");
    let text = rbd::read_text(&path, MAX_SHARD_BYTES, "a shard's study.json")
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let source = v["source"].as_str().ok_or_else(|| {
        format!(
            "{}: no \"source\" (a study.json of an older version?)",
            path.display()
        )
    })?;
    Ok((source.to_string(), v["dir"].as_str().map(Into::into)))
}

/// Merges shard directories of `study` into exactly what one run of the whole grid writes
/// (`study.csv`, `study.json` with the ANOVA, the figures, and where the shards have replay
/// pages, those pages and their index): each shard's `study.json` gives its trials' outcomes
/// back ([`Experiment::outcome`]). Refused unless the shards are of this study and cover its
/// grid exactly once.
pub fn merge<E: Experiment>(
    study: &Study,
    experiment: &E,
    shards: &[std::path::PathBuf],
    out: &Path,
) -> Result<StudyRun, String> {
    let same = |a: &Path, b: &Path| matches!((a.canonicalize(), b.canonicalize()), (Ok(x), Ok(y)) if x == y);
    if let Some(s) = shards.iter().find(|s| same(s, out)) {
        return Err(format!(
            "the merge's output {} is its input shard {}: merge into another directory",
            out.display(),
            s.display()
        ));
    }
    let points = study.points(experiment)?;
    let mut outcomes: Vec<Option<E::Outcome>> = points.iter().map(|_| None).collect();
    for dir in shards {
        let path = dir.join("study.json");
        let text = rbd::read_text(&path, MAX_SHARD_BYTES, "a shard's study.json")
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let v: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        if v["source"].as_str() != Some(study.source.as_str()) {
            return Err(format!("{}: a shard of another study", path.display()));
        }
        for t in v["trials"]
            .as_array()
            .map(Vec::as_slice)
            .unwrap_or_default()
        {
            let i = t["trial"].as_u64().unwrap_or(u64::MAX) as usize;
            let Some(p) = points.get(i) else {
                return Err(format!("{}: trial {i} is not in the grid", path.display()));
            };
            if t["replicate"].as_u64() != Some(p.replicate as u64) {
                return Err(format!(
                    "{}: trial {i}'s replicate differs from the grid's",
                    path.display()
                ));
            }
            if outcomes[i].is_some() {
                return Err(format!(
                    "trial {i} is in two shards (again in {})",
                    dir.display()
                ));
            }
            outcomes[i] = Some(
                crate::checked_outcome(experiment, &p.config, t)
                    .map_err(|e| format!("{}: trial {i}: {e}", path.display()))?,
            );
        }
    }
    let missing: Vec<usize> = (0..points.len())
        .filter(|i| outcomes[*i].is_none())
        .collect();
    if let Some(first) = missing.first() {
        return Err(format!(
            "the shards do not cover the grid: {} of {} trials missing (the first: {first})",
            missing.len(),
            points.len()
        ));
    }
    let outcomes: Vec<E::Outcome> = outcomes.into_iter().flatten().collect();
    if copy_pages(shards, out)? {
        index(study, experiment, &points, &outcomes, &out.join(REPLAYS))?;
    }
    write(
        study,
        experiment,
        (&points, points.len()),
        &outcomes,
        true,
        out,
        0.0,
    )
}

/// `f` of every item in parallel, the costliest first (`cost`, e.g. a trial's physics steps) so
/// that no core is left with a long trial at the end; results in the order of `items`.
pub fn largest_first<T: Sync, R: Send>(
    items: &[T],
    cost: impl Fn(&T) -> f64 + Sync,
    f: impl Fn(usize, &T) -> R + Sync + Send,
) -> Vec<R> {
    use rayon::prelude::*;
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by(|&a, &b| cost(&items[b]).total_cmp(&cost(&items[a])));
    let mut done: Vec<(usize, R)> = order
        .into_par_iter()
        .with_max_len(1)
        .map(|i| (i, f(i, &items[i])))
        .collect();
    done.sort_by_key(|(i, _)| *i);
    done.into_iter().map(|(_, r)| r).collect()
}

#[cfg(test)]
mod tests {
    use super::largest_first;

    #[test]
    fn the_costliest_start_first_and_the_results_keep_their_order() {
        let costs = [3.0, 10.0, 1.0, 7.0, 7.5];
        let started = std::sync::Mutex::new(Vec::new());
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let out = pool.install(|| {
            largest_first(
                &costs,
                |c| *c,
                |i, c| {
                    started.lock().unwrap().push(*c);
                    (i, *c * 2.0)
                },
            )
        });
        assert_eq!(started.into_inner().unwrap(), [10.0, 7.5, 7.0, 3.0, 1.0]);
        assert_eq!(
            out,
            [(0, 6.0), (1, 20.0), (2, 2.0), (3, 14.0), (4, 15.0)],
            "in the items' order"
        );
    }
}
