//! What a study writes besides its table: the two-way ANOVA on the two factors asked for, one
//! figure per factor with a panel per measure, and `study.json`.

use crate::figures::{self, Bar, BarPanel, Group, Panel};
use crate::stats::{two_way_anova, TwoWayAnova};
use crate::{Experiment, Point, Study};
use std::path::Path;

/// The measure the ANOVA analyses: the file's, or the first of the experiment's defaults that
/// every trial has.
pub fn measure<E: Experiment>(
    study: &Study,
    experiment: &E,
    outcomes: &[E::Outcome],
) -> Result<String, String> {
    let has = |m: &str| {
        outcomes
            .iter()
            .all(|o| experiment.values(o).iter().any(|(k, _)| k == m))
    };
    match &study.measure {
        Some(m) if has(m) => Ok(m.clone()),
        Some(m) => Err(format!("measure \"{m}\": not every trial has it (a failed trial, or one without that measure)")),
        None => experiment
            .default_measures()
            .into_iter()
            .find(|m| has(m))
            .ok_or_else(|| format!("no measure every trial has among {:?}: name one with `measure = ...` or fix the factor that mixes them", experiment.default_measures())),
    }
}

/// The two-way ANOVA of the trials' `measure` on the study's two `anova` factors, the other
/// factors and the repetitions as replicates (balanced grids only).
pub fn anova<E: Experiment>(
    study: &Study,
    experiment: &E,
    points: &[Point<E::Config>],
    outcomes: &[E::Outcome],
) -> Option<Result<(String, TwoWayAnova), String>> {
    let [a, b] = study.anova.as_slice() else {
        return None;
    };
    let m = match measure(study, experiment, outcomes) {
        Ok(m) => m,
        Err(e) => return Some(Err(e)),
    };
    let index = |f: &str| study.factors.iter().position(|x| x == f).expect("a factor");
    let (ia, ib) = (index(a), index(b));
    let level = |i: usize, p: &Point<E::Config>| {
        study.levels[i]
            .iter()
            .position(|l| l.label == p.levels[i])
            .expect("a level")
    };
    let mut cells: Vec<Vec<Vec<f64>>> =
        vec![vec![Vec::new(); study.levels[ib].len()]; study.levels[ia].len()];
    for (p, o) in points.iter().zip(outcomes) {
        let v = experiment.values(o).into_iter().find(|(k, _)| *k == m);
        cells[level(ia, p)][level(ib, p)].push(v.expect("measure() checked it").1);
    }
    Some(
        two_way_anova(&cells)
            .map(|t| (m, t))
            .map_err(|e| e.to_string()),
    )
}

/// `study.json`: the factors, every trial with its levels, summary and error, the ANOVA.
pub fn json<E: Experiment>(
    study: &Study,
    experiment: &E,
    points: &[Point<E::Config>],
    outcomes: &[E::Outcome],
    anova: Option<&Result<(String, TwoWayAnova), String>>,
) -> serde_json::Value {
    serde_json::json!({
        "source": study.source,
        "dir": experiment.dir().map(|d| d.display().to_string()),
        "factors": study.factors,
        "replicates": study.replicates,
        "trials": points.iter().zip(outcomes).map(|(p, o)| {
            let mut v = serde_json::json!({
                "trial": p.index, "replicate": p.replicate, "levels": p.levels,
            });
            if let (Some(t), serde_json::Value::Object(x)) = (v.as_object_mut(), experiment.json(o)) {
                t.extend(x);
            }
            v
        }).collect::<Vec<_>>(),
        "anova": anova.map(|x| match x {
            Ok((m, t)) => serde_json::json!({"factors": study.anova, "measure": m, "table": t}),
            Err(e) => serde_json::json!({"error": e}),
        }),
    })
}

/// One figure per factor, `study_<factor>.png/.svg`: a panel per measure (every trial-level
/// value the outcomes have), its mean over the trials at each level.
pub fn plots<E: Experiment>(
    dir: &Path,
    study: &Study,
    experiment: &E,
    points: &[Point<E::Config>],
    outcomes: &[E::Outcome],
) -> Result<usize, String> {
    let mut written = 0;
    let mut columns: Vec<String> = Vec::new();
    for o in outcomes {
        // The step counts stay in the table; the plots take the measures.
        for (k, _) in experiment.values(o) {
            if !k.ends_with("_steps") && !columns.contains(&k) {
                columns.push(k);
            }
        }
    }
    for (fi, factor) in study.factors.iter().enumerate() {
        let mut panels = Vec::new();
        for m in &columns {
            let groups: Vec<Group> = study.levels[fi]
                .iter()
                .map(|lv| {
                    let level = lv.label.clone();
                    let v: Vec<f64> = points
                        .iter()
                        .zip(outcomes)
                        .filter(|(p, _)| p.levels[fi] == level)
                        .filter_map(|(_, o)| experiment.values(o).into_iter().find(|(k, _)| k == m))
                        .map(|(_, x)| x)
                        .filter(|x| x.is_finite())
                        .collect();
                    Group {
                        label: level,
                        bars: vec![Bar {
                            label: format!("mean {m}"),
                            value: if v.is_empty() {
                                f64::NAN
                            } else {
                                v.iter().sum::<f64>() / v.len() as f64
                            },
                            err: 0.0,
                            mark: None,
                            color: 1,
                        }],
                    }
                })
                .collect();
            if groups.iter().any(|g| g.bars[0].value.is_finite()) {
                panels.push(Panel::Bars(BarPanel {
                    title: m.clone(),
                    y_label: m.clone(),
                    groups,
                }));
            }
        }
        if !panels.is_empty() {
            let cols = panels.len().min(4);
            figures::save(
                dir,
                &format!("study_{}", factor.replace('.', "_")),
                &format!("Mean of each measure against {factor}"),
                &panels,
                cols,
            )?;
            written += 1;
        }
    }
    Ok(written)
}
