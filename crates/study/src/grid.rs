//! A study file and its grid: a base configuration, fixed changes by path, factors by path
//! and their levels, replicates.
//!
//! ```toml
//! replicates = 2                   # replicate = 0, 1 (dropped where repeats cannot differ)
//! anova = ["controller.projector.weighting", "plant.kind"]
//! measure = "task_rmse_mm"         # what the ANOVA analyses (default: the experiment's)
//! [trial]                          # the base (its section name is the experiment's)
//! duration = 13.0
//! [trial.robot]
//! model = "examples/panda/panda.urdf"
//! [set]                            # fixed changes, by path
//! "duration" = 6.5
//! [factors]                        # the grid, by path (sorted by path, the last fastest)
//! "controller.projector.weighting" = ["0", "I", "M"]
//! "seed" = "1..3"                  # the integers 1 to 3
//! [factors.contact]                # named levels (in name order), each setting several paths
//!                                  # (in path order)
//! plane = { "environment" = { kind = "plane" }, "duration" = 9.0 }
//! spring = { "environment" = { kind = "spring" } }
//! ```

use crate::Experiment;
use std::collections::BTreeMap;

/// The most trials a study may declare.
pub const MAX_TRIALS: usize = 100_000;

/// A study's grid, resolved against an experiment.
#[derive(Clone, Debug)]
pub struct Study {
    /// Repetitions of every grid point.
    pub replicates: u32,
    /// The two factors of the ANOVA (or none).
    pub anova: Vec<String>,
    /// The measure the ANOVA analyses, if the file names one.
    pub measure: Option<String>,
    /// The base section.
    pub base: toml::Value,
    /// Fixed changes, by path.
    pub set: Vec<(String, toml::Value)>,
    /// Factor paths (or names, for a factor of named levels), in grid order.
    pub factors: Vec<String>,
    /// Their levels.
    pub levels: Vec<Vec<Level>>,
    /// The stability map, if the file asks for one (`[stability]`).
    pub stability: Option<crate::stability::StabilitySpec>,
    /// The study file's text (recorded in `study.json`, so that shards can be merged).
    pub source: String,
}

/// A level of a factor: its label in the table and the settings it makes.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// As the table writes it: the value ([`text`]) or the level's name.
    pub label: String,
    /// (path, value), applied in order.
    pub settings: Vec<(String, toml::Value)>,
}

impl Level {
    /// The level of factor `path` that sets it to `value`.
    pub fn value(path: &str, value: toml::Value) -> Self {
        Self {
            label: text(&value),
            settings: vec![(path.to_string(), value)],
        }
    }
}

/// One trial of the grid.
#[derive(Clone, Debug)]
pub struct Point<C> {
    /// Index in the grid (the order of the rows).
    pub index: usize,
    /// The level of each factor, as text.
    pub levels: Vec<String>,
    /// Repetition.
    pub replicate: u32,
    /// The trial's configuration.
    pub config: C,
}

/// A level as it is written in the table: a string without quotes, anything else as TOML.
pub fn text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// Sets `path` (dotted) in a TOML table to `value`. The key must exist, unless its top-level
/// section or the whole path is one of `optional` (what a configuration may leave out).
pub fn set_path(
    root: &mut toml::Value,
    path: &str,
    value: &toml::Value,
    optional: &[&str],
) -> Result<(), String> {
    let mut node = root;
    let parts: Vec<&str> = path.split('.').collect();
    for (i, key) in parts.iter().enumerate() {
        let table = node
            .as_table_mut()
            .ok_or_else(|| format!("{path}: \"{}\" is not a section", parts[..i].join(".")))?;
        if i + 1 == parts.len() {
            if !table.contains_key(*key)
                && !optional.contains(&parts[0])
                && !optional.contains(&path)
            {
                return Err(format!(
                    "{path}: no such key (the section has: {})",
                    table.keys().cloned().collect::<Vec<_>>().join(", ")
                ));
            }
            table.insert(key.to_string(), value.clone());
            return Ok(());
        }
        if !table.contains_key(*key) && optional.contains(&parts[0]) {
            table.insert(key.to_string(), toml::Value::Table(Default::default()));
        }
        node = table
            .get_mut(*key)
            .ok_or_else(|| format!("{path}: no section \"{}\"", parts[..=i].join(".")))?;
    }
    Ok(())
}

/// `base` with every key of `C`'s schema written out (its defaults too), so that a study
/// can set any of them; `base` as it is where it is not a valid `C` yet (the error is
/// reported once the study's settings are applied).
pub fn expanded<C: serde::Serialize + serde::de::DeserializeOwned>(
    base: &toml::Value,
) -> toml::Value {
    base.clone()
        .try_into::<C>()
        .ok()
        .and_then(|c| toml::Value::try_from(&c).ok())
        .unwrap_or_else(|| base.clone())
}

fn levels_of(path: &str, v: &toml::Value) -> Result<Vec<Level>, String> {
    if let toml::Value::Table(named) = v {
        if named.is_empty() {
            return Err(format!(
                "factors.{path}: a factor of named levels needs one at least"
            ));
        }
        return named
            .iter()
            .map(|(name, settings)| match settings {
                toml::Value::Table(t) => Ok(Level {
                    label: name.clone(),
                    settings: t.iter().map(|(p, v)| (p.clone(), v.clone())).collect(),
                }),
                other => Err(format!(
                    "factors.{path}.{name} = {other}: a named level is a table of paths and values"
                )),
            })
            .collect();
    }
    Ok(values_of(path, v)?
        .into_iter()
        .map(|x| Level::value(path, x))
        .collect())
}

fn values_of(path: &str, v: &toml::Value) -> Result<Vec<toml::Value>, String> {
    match v {
        toml::Value::Array(a) if !a.is_empty() => Ok(a.clone()),
        toml::Value::String(s) if s.contains("..") => {
            let bad = || format!("factors.\"{path}\" = \"{s}\": not a range a..b");
            let (a, b) = s.split_once("..").ok_or_else(bad)?;
            let a: i64 = a.trim().parse().map_err(|_| bad())?;
            let b: i64 = b.trim().parse().map_err(|_| bad())?;
            if b < a {
                return Err(format!("factors.\"{path}\" = \"{s}\": empty range"));
            }
            // Counted before collected: a range is at most the trial limit.
            let n = (b as i128 - a as i128 + 1) as u128;
            if n > MAX_TRIALS as u128 {
                return Err(format!(
                    "factors.\"{path}\" = \"{s}\": {n} levels, more than the limit of {MAX_TRIALS} trials"
                ));
            }
            Ok((a..=b).map(toml::Value::Integer).collect())
        }
        other => Err(format!(
            "factors.\"{path}\" = {other}: expected a non-empty list of levels, \"a..b\" or a table of named levels"
        )),
    }
}

impl Study {
    /// Reads a study file for `experiment`; every point is built once, so that a bad path or
    /// value is reported before anything runs.
    pub fn from_toml<E: Experiment>(text: &str, experiment: &E) -> Result<Self, String> {
        let mut file: toml::Table = toml::from_str(text).map_err(|e| e.to_string())?;
        let section = experiment.section();
        let base = file
            .remove(section)
            .ok_or_else(|| format!("no [{section}] section: the base of the study"))?;
        let replicates = match file.remove("replicates") {
            None => 1,
            Some(toml::Value::Integer(r)) if (1..=1000).contains(&r) => r as u32,
            Some(v) => return Err(format!("replicates = {v}: must be 1 to 1000")),
        };
        let strings = |key: &str, v: toml::Value| -> Result<Vec<String>, String> {
            v.try_into()
                .map_err(|_| format!("{key}: expected a list of factor paths"))
        };
        let anova = match file.remove("anova") {
            None => Vec::new(),
            Some(v) => strings("anova", v)?,
        };
        let measure = match file.remove("measure") {
            None => None,
            Some(toml::Value::String(s)) => Some(s),
            Some(v) => return Err(format!("measure = {v}: expected a column name")),
        };
        let table =
            |key: &str, file: &mut toml::Table| -> Result<BTreeMap<String, toml::Value>, String> {
                match file.remove(key) {
                    None => Ok(BTreeMap::new()),
                    Some(toml::Value::Table(t)) => Ok(t.into_iter().collect()),
                    Some(v) => Err(format!("{key} = {v}: expected a table of paths")),
                }
            };
        let set: Vec<(String, toml::Value)> = table("set", &mut file)?.into_iter().collect();
        let factor_table = table("factors", &mut file)?;
        let stability = file.remove("stability");
        if let Some(k) = file.keys().next() {
            return Err(format!(
                "{k}: unknown key (a study has replicates, anova, measure, [{section}], [set], [factors], [stability])"
            ));
        }
        let mut factors = Vec::new();
        let mut levels = Vec::new();
        for (path, v) in &factor_table {
            factors.push(path.clone());
            levels.push(levels_of(path, v)?);
        }
        let stability = stability
            .map(|v| crate::stability::StabilitySpec::from_toml(v, &factors, &levels))
            .transpose()?;
        for a in &anova {
            if !factors.contains(a) {
                return Err(format!(
                    "anova: \"{a}\" is not a factor (factors: {})",
                    factors.join(", ")
                ));
            }
        }
        if !(anova.is_empty() || anova.len() == 2) {
            return Err(format!(
                "anova: {} factors given; the ANOVA takes two",
                anova.len()
            ));
        }
        let study = Study {
            replicates,
            anova,
            measure,
            base,
            set,
            factors,
            levels,
            stability,
            source: text.to_string(),
        };
        // Checked: 64 two-level factors would wrap a plain product to 0.
        let total = study
            .levels
            .iter()
            .map(Vec::len)
            .chain([replicates as usize])
            .try_fold(1usize, usize::checked_mul)
            .filter(|&t| t <= MAX_TRIALS);
        if total.is_none() {
            let sizes: Vec<String> = study.levels.iter().map(|l| l.len().to_string()).collect();
            return Err(format!(
                "the grid has {} levels × {replicates} replicate(s), more than the limit of {MAX_TRIALS} trials",
                sizes.join(" × ")
            ));
        }
        study.points(experiment)?;
        Ok(study)
    }

    /// Every trial of the grid, in order: factors by path, the last fastest, replicates
    /// fastest of all; a replicate r > 0 of a configuration whose repetitions cannot differ
    /// (a deterministic plant) is left out.
    pub fn points<E: Experiment>(&self, experiment: &E) -> Result<Vec<Point<E::Config>>, String> {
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
            let choice: Vec<&Level> = idx
                .iter()
                .enumerate()
                .map(|(k, &i)| &self.levels[k][i])
                .collect();
            let settings: Vec<(&str, &toml::Value)> = self
                .set
                .iter()
                .chain(choice.iter().flat_map(|l| &l.settings))
                .map(|(p, v)| (p.as_str(), v))
                .collect();
            for r in 0..self.replicates {
                let config = experiment.config(&self.base, &settings, r)?;
                if r > 0 && !experiment.varies(&config) {
                    continue;
                }
                out.push(Point {
                    index: out.len(),
                    levels: choice.iter().map(|l| l.label.clone()).collect(),
                    replicate: r,
                    config,
                });
            }
        }
        Ok(out)
    }
}

/// The points of shard `i` of `n` (every n-th trial from the i-th): deterministic.
pub fn shard<C>(points: Vec<Point<C>>, i: usize, n: usize) -> Vec<Point<C>> {
    points.into_iter().filter(|p| p.index % n == i).collect()
}
