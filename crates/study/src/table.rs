//! The tidy table `study.csv`: one row per trial (and per revolution where the experiment has
//! them), one column per factor and per measure (the merge of shards: [`crate::run::merge`]).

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
