//! The tidy table `study.csv`: one row per trial (and per revolution where the experiment has
//! them), one column per factor and per measure; and the merge of shards into exactly what one
//! run writes.

use crate::{Experiment, Point};
use std::path::Path;

/// The header: trial, replicate, the factors, the experiment's measures.
pub fn header<E: Experiment>(experiment: &E, factors: &[String]) -> Vec<String> {
    let mut h = vec!["trial".to_string(), "replicate".to_string()];
    h.extend(factors.iter().cloned());
    h.extend(experiment.columns());
    h
}

/// The rows for the points and their outcomes, in trial order.
pub fn rows<E: Experiment>(
    experiment: &E,
    points: &[Point<E::Config>],
    outcomes: &[E::Outcome],
) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for (p, o) in points.iter().zip(outcomes) {
        let mut head = vec![p.index.to_string(), p.replicate.to_string()];
        head.extend(p.levels.iter().cloned());
        for cells in experiment.rows(o) {
            let mut row = head.clone();
            row.extend(cells);
            out.push(row);
        }
    }
    out
}

/// Writes a table.
pub fn write_csv(path: &Path, header: &[String], rows: &[Vec<String>]) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    w.write_record(header).map_err(|e| e.to_string())?;
    for r in rows {
        w.write_record(r).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}

/// Joins shard directories' `study.csv` into what one run writes: every row, in trial order;
/// refused unless the shards cover the trials exactly once with the same columns.
pub fn merge(shards: &[std::path::PathBuf], out: &Path) -> Result<usize, String> {
    let mut header: Option<Vec<String>> = None;
    let mut rows: Vec<(usize, usize, Vec<String>)> = Vec::new();
    let mut owner = std::collections::BTreeMap::new();
    for (s, dir) in shards.iter().enumerate() {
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
            if *owner.entry(trial).or_insert(s) != s {
                return Err(format!(
                    "trial {trial} is in two shards ({} and {})",
                    shards[owner[&trial]].display(),
                    dir.display()
                ));
            }
            rows.push((trial, k, rec.iter().map(String::from).collect()));
        }
    }
    let header = header.ok_or("no shard given")?;
    rows.sort_by_key(|(t, k, _)| (*t, *k));
    let mut trials: Vec<usize> = rows.iter().map(|r| r.0).collect();
    trials.dedup();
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
