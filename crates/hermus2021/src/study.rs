//! Studies: a grid of trials declared by config path. Any key of the trial configuration is a
//! factor (`"condition.weighting" = ["0", "I", "M"]`, `"robot.tool_length" = [0.0, 0.15]`,
//! `"condition.seed" = "1..8"`); the grid runs in parallel, in shards for a cluster, and writes
//! a tidy CSV (one row per trial and revolution), `study.json` and an ANOVA when asked.
//!
//! ```toml
//! replicates = 2                  # condition.replicate = 0, 1
//! anova = ["condition.weighting", "condition.controller"]
//! [condition]                     # the base condition (crate::crank::Condition)
//! weighting = "I"
//! nullspace = "1d"
//! controller = "standard"
//! constrained = false
//! plant = "hardware"
//! seed = 1
//! [set]                           # fixed changes to the defaults, by path
//! "protocol.revolutions" = 2
//! [factors]                       # the grid, by path (sorted by path; the last varies fastest)
//! "condition.weighting" = ["0", "I"]
//! "condition.controller" = ["standard", "fast"]
//! ```

use crate::crank::{Condition, Measure, TrialConfig};
use crate::stats::{two_way_anova, TwoWayAnova};
use crate::sweep::{run_jobs, Run};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// The most trials a study may declare.
pub const MAX_TRIALS: usize = 100_000;

/// A study file.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// Repetitions of every grid point (condition.replicate = 0 … R − 1).
    #[serde(default = "one")]
    pub replicates: u32,
    /// Two factors to analyse by a two-way ANOVA of the trials' mean RMSE.
    #[serde(default)]
    pub anova: Vec<String>,
    /// The base condition.
    pub condition: Condition,
    /// Fixed changes to the condition's default configuration, by path.
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
    /// The factors, by path: a list of levels, or "a..b" for the integers a to b.
    #[serde(default)]
    pub factors: BTreeMap<String, toml::Value>,
}

fn one() -> u32 {
    1
}

/// A study's grid, resolved.
#[derive(Clone, Debug)]
pub struct Study {
    /// The file.
    pub file: StudyFile,
    /// Factor paths, in grid order.
    pub factors: Vec<String>,
    /// Their levels.
    pub levels: Vec<Vec<toml::Value>>,
}

/// One trial of the grid: its index, its levels, its configuration.
#[derive(Clone, Debug)]
pub struct Point {
    /// Index in the grid (the order of the rows).
    pub index: usize,
    /// The level of each factor, as text.
    pub levels: Vec<String>,
    /// Repetition.
    pub replicate: u32,
    /// The trial.
    pub config: TrialConfig,
}

fn text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// Sets `path` (dotted) in a TOML table to `value`; the key must exist unless it is in an
/// optional section.
fn set_path(root: &mut toml::Value, path: &str, value: &toml::Value) -> Result<(), String> {
    let mut node = root;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, key) in parts.iter().enumerate() {
        let table = node
            .as_table_mut()
            .ok_or_else(|| format!("{path}: \"{}\" is not a section", parts[..i].join(".")))?;
        if i + 1 == parts.len() {
            if !table.contains_key(*key) && !matches!(parts[0], "controller" | "client" | "faults")
            {
                return Err(format!(
                    "{path}: no such key (the section has: {})",
                    table.keys().cloned().collect::<Vec<_>>().join(", ")
                ));
            }
            table.insert(key.to_string(), value.clone());
            return Ok(());
        }
        node = table
            .get_mut(*key)
            .ok_or_else(|| format!("{path}: no section \"{}\"", parts[..=i].join(".")))?;
    }
    Ok(())
}

impl Study {
    /// Reads and resolves a study file.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        let file: StudyFile = toml::from_str(text).map_err(|e| e.to_string())?;
        if file.replicates == 0 || file.replicates > 1000 {
            return Err(format!(
                "replicates = {}: must be 1 to 1000",
                file.replicates
            ));
        }
        let mut factors = Vec::new();
        let mut levels = Vec::new();
        for (path, v) in &file.factors {
            let lv: Vec<toml::Value> = match v {
                toml::Value::Array(a) if !a.is_empty() => a.clone(),
                toml::Value::String(s) if s.contains("..") => {
                    let (a, b) = s.split_once("..").unwrap();
                    let (a, b): (i64, i64) = (
                        a.trim().parse().map_err(|_| {
                            format!("factors.\"{path}\" = \"{s}\": not a range a..b")
                        })?,
                        b.trim().parse().map_err(|_| {
                            format!("factors.\"{path}\" = \"{s}\": not a range a..b")
                        })?,
                    );
                    if b < a {
                        return Err(format!("factors.\"{path}\" = \"{s}\": empty range"));
                    }
                    (a..=b).map(toml::Value::Integer).collect()
                }
                other => {
                    return Err(format!(
                    "factors.\"{path}\" = {other}: expected a non-empty list of levels or \"a..b\""
                ))
                }
            };
            factors.push(path.clone());
            levels.push(lv);
        }
        for a in &file.anova {
            if !factors.contains(a) {
                return Err(format!(
                    "anova: \"{a}\" is not a factor (factors: {})",
                    factors.join(", ")
                ));
            }
        }
        if !(file.anova.is_empty() || file.anova.len() == 2) {
            return Err(format!(
                "anova: {} factors given; the ANOVA takes two",
                file.anova.len()
            ));
        }
        let study = Study {
            file,
            factors,
            levels,
        };
        let total =
            study.levels.iter().map(Vec::len).product::<usize>() * study.file.replicates as usize;
        if total > MAX_TRIALS {
            return Err(format!(
                "the grid has {total} trials, more than the limit of {MAX_TRIALS}"
            ));
        }
        // Build every point once now: a bad path or value is reported before anything runs.
        study.points()?;
        Ok(study)
    }

    /// Every trial of the grid, in order (factors by path, the last fastest; replicates
    /// fastest of all).
    pub fn points(&self) -> Result<Vec<Point>, String> {
        let sizes: Vec<usize> = self.levels.iter().map(Vec::len).collect();
        let cells: usize = sizes.iter().product();
        let mut out = Vec::new();
        for cell in 0..cells {
            let mut idx = vec![0; sizes.len()];
            let mut rest = cell;
            for (k, s) in sizes.iter().enumerate().rev() {
                idx[k] = rest % s;
                rest /= s;
            }
            for r in 0..self.file.replicates {
                let choice: Vec<(&String, &toml::Value)> = self
                    .factors
                    .iter()
                    .zip(&idx)
                    .enumerate()
                    .map(|(k, (f, &i))| (f, &self.levels[k][i]))
                    .collect();
                let config = self.config(&choice, r)?;
                out.push(Point {
                    index: out.len(),
                    levels: choice.iter().map(|(_, v)| text(v)).collect(),
                    replicate: r,
                    config,
                });
            }
        }
        Ok(out)
    }

    /// The configuration of one grid point: the condition (with its factors) and its plant's
    /// defaults, then the fixed changes, then the other factors; validated.
    fn config(
        &self,
        choice: &[(&String, &toml::Value)],
        replicate: u32,
    ) -> Result<TrialConfig, String> {
        let mut cond = toml::Value::try_from(&self.file.condition).map_err(|e| e.to_string())?;
        let wrap = |path: &str| path.strip_prefix("condition.").map(str::to_string);
        let settings: Vec<(&String, &toml::Value)> =
            self.file.set.iter().chain(choice.iter().copied()).collect();
        for (path, v) in &settings {
            if let Some(p) = wrap(path) {
                set_path(&mut cond, &p, v).map_err(|e| format!("condition.{e}"))?;
            }
        }
        let mut condition: Condition = cond
            .try_into()
            .map_err(|e: toml::de::Error| format!("condition: {e}"))?;
        condition.replicate = replicate;
        let mut t = TrialConfig::new(condition);
        t.protocol.record_every = 0;
        let mut root = toml::Value::try_from(&t).map_err(|e| e.to_string())?;
        for (path, v) in &settings {
            if path.starts_with("condition.") {
                continue;
            }
            if path.starts_with("controller.") && root.get("controller").is_none() {
                let c = toml::Value::try_from(t.condition.controller_config())
                    .map_err(|e| e.to_string())?;
                root.as_table_mut()
                    .expect("table")
                    .insert("controller".into(), c);
            }
            set_path(&mut root, path, v)?;
        }
        let mut t: TrialConfig = root
            .try_into()
            .map_err(|e: toml::de::Error| e.to_string())?;
        t.handle.constrained = t.condition.constrained;
        let n = t.robot.model()?.nv();
        t.validate(n)?;
        Ok(t)
    }
}

fn f_index(factors: &[String], f: &str) -> usize {
    factors.iter().position(|x| x == f).expect("a factor")
}

/// The points of shard `i` of `n` (every n-th trial from the i-th): deterministic.
pub fn shard(points: Vec<Point>, i: usize, n: usize) -> Vec<Point> {
    points.into_iter().filter(|p| p.index % n == i).collect()
}

/// Runs the points in parallel.
pub fn run(points: &[Point], tick: &(dyn Fn() + Sync)) -> Vec<Run> {
    run_jobs(points.iter().map(|p| p.config.clone()).collect(), tick)
}

/// The header of `study.csv` for these factors.
pub fn header(factors: &[String]) -> Vec<String> {
    let mut h = vec!["trial".to_string(), "replicate".to_string()];
    h.extend(factors.iter().cloned());
    h.extend(crate::output::MEASURE_COLUMNS.map(String::from));
    h
}

/// The rows of `study.csv` for the points and their runs, in trial order.
pub fn rows(points: &[Point], runs: &[Run]) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for (p, r) in points.iter().zip(runs) {
        let mut head = vec![p.index.to_string(), p.replicate.to_string()];
        head.extend(p.levels.iter().cloned());
        for cells in crate::output::measure_rows(r) {
            let mut row = head.clone();
            row.extend(cells);
            out.push(row);
        }
    }
    out
}

/// Writes `study.csv`.
pub fn write_csv(path: &Path, header: &[String], rows: &[Vec<String>]) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    w.write_record(header).map_err(|e| e.to_string())?;
    for r in rows {
        w.write_record(r).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}

/// Joins shard CSVs into what one run writes: the rows of every shard, in trial order.
pub fn merge(shards: &[std::path::PathBuf], out: &Path) -> Result<usize, String> {
    let mut header: Option<Vec<String>> = None;
    let mut rows: Vec<(usize, usize, Vec<String>)> = Vec::new();
    for dir in shards {
        let path = dir.join("study.csv");
        let mut r =
            csv::Reader::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let h: Vec<String> = r
            .headers()
            .map_err(|e| e.to_string())?
            .iter()
            .map(String::from)
            .collect();
        match &header {
            None => header = Some(h),
            Some(x) if *x != h => {
                return Err(format!(
                    "{}: its columns differ from the first shard's",
                    path.display()
                ))
            }
            _ => {}
        }
        for (k, rec) in r.records().enumerate() {
            let rec = rec.map_err(|e| format!("{}: {e}", path.display()))?;
            let trial: usize = rec[0].parse().map_err(|_| {
                format!(
                    "{}: row {}: trial \"{}\" is not a number",
                    path.display(),
                    k + 2,
                    &rec[0]
                )
            })?;
            rows.push((trial, k, rec.iter().map(String::from).collect()));
        }
    }
    let header = header.ok_or("no shard given")?;
    rows.sort_by_key(|(t, k, _)| (*t, *k));
    let trials = {
        let mut t: Vec<usize> = rows.iter().map(|r| r.0).collect();
        t.dedup();
        t
    };
    if trials.iter().enumerate().any(|(i, t)| i != *t) {
        return Err(format!(
            "the shards do not cover the trials 0 … {} exactly once",
            trials.len().saturating_sub(1)
        ));
    }
    std::fs::create_dir_all(out).map_err(|e| e.to_string())?;
    write_csv(
        &out.join("study.csv"),
        &header,
        &rows.into_iter().map(|r| r.2).collect::<Vec<_>>(),
    )?;
    Ok(trials.len())
}

/// The two-way ANOVA of the trials' mean RMSE on the study's two `anova` factors, the other
/// factors and the repetitions as replicates (balanced grids only).
pub fn anova(study: &Study, points: &[Point], runs: &[Run]) -> Option<Result<TwoWayAnova, String>> {
    let [a, b] = study.file.anova.as_slice() else {
        return None;
    };
    let (ia, ib) = (f_index(&study.factors, a), f_index(&study.factors, b));
    let mut cells: Vec<Vec<Vec<f64>>> =
        vec![vec![Vec::new(); study.levels[ib].len()]; study.levels[ia].len()];
    let measures: Vec<Measure> = runs
        .iter()
        .filter_map(|r| r.summary.as_ref().map(|s| s.measure))
        .collect();
    if measures.windows(2).any(|w| w[0] != w[1]) {
        return Some(Err("the trials mix position (unconstrained) and force (constrained) RMSEs: fix condition.constrained to analyse them".into()));
    }
    for (p, r) in points.iter().zip(runs) {
        let la = study.levels[ia]
            .iter()
            .position(|v| text(v) == p.levels[ia])
            .expect("level");
        let lb = study.levels[ib]
            .iter()
            .position(|v| text(v) == p.levels[ib])
            .expect("level");
        match &r.summary {
            Some(s) => cells[la][lb].push(s.rmse_mean),
            None => {
                return Some(Err(format!(
                    "trial {} failed: the ANOVA needs every cell",
                    p.index
                )))
            }
        }
    }
    Some(two_way_anova(&cells).map_err(|e| e.to_string()))
}
