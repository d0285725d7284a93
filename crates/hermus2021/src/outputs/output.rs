//! The reproduction's CSV files, written with the `csv` crate (quoted where needed, every row
//! with the header's column count) and units in every column name.

use crate::analysis::findings::Finding;
use crate::analysis::statistics::PlantStats;
use crate::experiment::crank::Measure;
use crate::experiment::crank::Revolutions;
use crate::experiment::sweep::Run;
use std::path::Path;

fn writer(path: &Path) -> Result<csv::Writer<std::fs::File>, String> {
    csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn done(w: csv::Writer<std::fs::File>, path: &Path) -> Result<(), String> {
    w.into_inner()
        .map_err(|e| format!("{}: {e}", path.display()))?
        .sync_all()
        .map_err(|e| format!("{}: {e}", path.display()))
}

fn e(path: &Path) -> impl Fn(csv::Error) -> String + '_ {
    move |x| format!("{}: {x}", path.display())
}

/// The measure columns of `conditions.csv` and `study.csv`, after the factors.
pub const MEASURE_COLUMNS: [&str; 8] = [
    "revolution",
    "rmse_position_mm",
    "rmse_force_n",
    "peak_error_position_mm",
    "peak_error_force_n",
    "min_normal_force_n",
    "fault_steps",
    "error",
];

/// The measure cells of a run: one row per kept revolution, position in mm or force in N, or
/// one row with the error of a failed trial.
pub fn measure_rows(r: &Run) -> Vec<Vec<String>> {
    let Some(s) = &r.summary else {
        let mut row = vec![String::new(); MEASURE_COLUMNS.len() - 1];
        row.push(r.error.clone().unwrap_or_default());
        return vec![row];
    };
    let split = |v: f64| match s.crank().measure {
        Measure::PositionM => [(v * 1e3).to_string(), String::new()],
        Measure::ForceN => [String::new(), v.to_string()],
    };
    s.crank()
        .rmse
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let mut row = vec![i.to_string()];
            row.extend(split(*v));
            row.extend(split(s.crank().peak_error));
            row.extend([
                s.crank().min_normal_force_n.to_string(),
                s.counts.fault_steps.to_string(),
                String::new(),
            ]);
            row
        })
        .collect()
}

/// One row per kept revolution of every trial: position RMSE in mm or force RMSE in N.
pub fn write_conditions(path: &Path, runs: &[Run]) -> Result<(), String> {
    let mut w = writer(path)?;
    let mut head: Vec<&str> = vec![
        "plant",
        "weighting",
        "nullspace",
        "controller",
        "constrained",
        "robot_seed",
        "replicate",
    ];
    head.extend(MEASURE_COLUMNS);
    w.write_record(&head).map_err(e(path))?;
    for r in runs {
        let c = &r.condition;
        let factors = [
            c.plant.name().to_string(),
            c.weighting.to_string(),
            c.nullspace.name().to_string(),
            c.controller.name().to_string(),
            c.constrained.to_string(),
            c.seed.to_string(),
            c.replicate.to_string(),
        ];
        for cells in measure_rows(r) {
            let mut row = factors.to_vec();
            row.extend(cells);
            w.write_record(&row).map_err(e(path))?;
        }
    }
    done(w, path)
}

/// Whether an analysis or test is of position (unconstrained) rather than force.
fn is_position(name: &str) -> bool {
    name.contains("unconstrained")
}

/// (position, force) cells of a quantity in mm (mm² with `squared`) or N (N²).
fn split(name: &str, v: f64, squared: bool) -> [String; 2] {
    if is_position(name) {
        let k = if squared { 1e6 } else { 1e3 };
        [(v * k).to_string(), String::new()]
    } else {
        [String::new(), v.to_string()]
    }
}

/// Every ANOVA effect of every plant and design.
pub fn write_anova(path: &Path, stats: &[(String, PlantStats)]) -> Result<(), String> {
    let mut w = writer(path)?;
    w.write_record([
        "plant",
        "design",
        "analysis",
        "effect",
        "df",
        "df_error",
        "ss_position_mm2",
        "ss_force_n2",
        "f",
        "p",
        "partial_eta_squared",
    ])
    .map_err(e(path))?;
    for (plant, s) in stats {
        for a in &s.anovas {
            for (effect, x) in [
                (a.factor_a.as_str(), a.table.a),
                (a.factor_b.as_str(), a.table.b),
                ("interaction", a.table.interaction),
            ] {
                let [sp, sf] = split(&a.name, x.ss, true);
                w.write_record([
                    plant.clone(),
                    s.design.name().into(),
                    a.name.clone(),
                    effect.into(),
                    x.df.to_string(),
                    x.df_error.to_string(),
                    sp,
                    sf,
                    x.f.to_string(),
                    x.p.to_string(),
                    x.partial_eta_squared.to_string(),
                ])
                .map_err(e(path))?;
            }
        }
    }
    done(w, path)
}

/// Every t test; means and 95 % confidence limits in mm (position) or N (force).
pub fn write_ttests(path: &Path, stats: &[(String, PlantStats)]) -> Result<(), String> {
    let mut w = writer(path)?;
    w.write_record([
        "plant",
        "design",
        "test",
        "mean_position_mm",
        "ci95_low_position_mm",
        "ci95_high_position_mm",
        "mean_force_n",
        "ci95_low_force_n",
        "ci95_high_force_n",
        "t",
        "df",
        "p",
    ])
    .map_err(e(path))?;
    for (plant, s) in stats {
        for t in &s.ttests {
            let [mp, mf] = split(&t.name, t.test.mean, false);
            let [lp, lf] = split(&t.name, t.test.ci95[0], false);
            let [hp, hf] = split(&t.name, t.test.ci95[1], false);
            w.write_record([
                plant.clone(),
                s.design.name().into(),
                t.name.clone(),
                mp,
                lp,
                hp,
                mf,
                lf,
                hf,
                t.test.t.to_string(),
                t.test.df.to_string(),
                t.test.p.to_string(),
            ])
            .map_err(e(path))?;
        }
    }
    done(w, path)
}

/// Appendix A: per source (model at q₀, along the path, per plant's trials) and mode.
pub fn write_frequencies(path: &Path, rows: &[(String, Vec<f64>)]) -> Result<(), String> {
    let mut w = writer(path)?;
    w.write_record(["source", "mode", "frequency_hz", "paper_hz"])
        .map_err(e(path))?;
    for (source, f) in rows {
        for (i, x) in f.iter().enumerate() {
            w.write_record([
                source.clone(),
                (i + 1).to_string(),
                x.to_string(),
                crate::analysis::appendix_a::PAPER_FREQUENCIES
                    .get(i)
                    .map_or(String::new(), |p| p.to_string()),
            ])
            .map_err(e(path))?;
        }
    }
    done(w, path)
}

/// Every check of every finding: the deciding quantities and margins.
pub fn write_findings(path: &Path, findings: &[(String, Vec<Finding>)]) -> Result<(), String> {
    let mut w = writer(path)?;
    w.write_record([
        "plant",
        "finding",
        "verdict",
        "check",
        "unit_si",
        "value_si",
        "op",
        "threshold_si",
        "threshold_source",
        "margin_fraction",
        "passes",
    ])
    .map_err(e(path))?;
    for (plant, fs) in findings {
        for f in fs {
            for c in &f.checks {
                w.write_record([
                    plant.clone(),
                    f.number.to_string(),
                    f.verdict.text().into(),
                    c.what.clone(),
                    match c.unit {
                        "mm" => "m",
                        "N" => "N",
                        _ => "1",
                    }
                    .into(),
                    c.value.map_or(String::new(), |v| v.to_string()),
                    format!("{:?}", c.op).to_lowercase(),
                    c.threshold.to_string(),
                    format!("{:?}", c.source).to_lowercase(),
                    c.margin().map_or(String::new(), |m| m.to_string()),
                    c.passes().map_or(String::new(), |p| p.to_string()),
                ])
                .map_err(e(path))?;
            }
        }
    }
    done(w, path)
}

/// The error budget, position in mm and force in N.
pub fn write_budget(path: &Path, b: &crate::analysis::budget::Budget) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let err = |e: csv::Error| e.to_string();
    let mut head = vec!["constrained".to_string(), "imperfection".to_string()];
    for q in ["alone", "all_but", "none", "all"] {
        head.push(format!("rmse_{q}_position_mm"));
        head.push(format!("rmse_{q}_force_n"));
    }
    w.write_record(&head).map_err(err)?;
    for row in &b.rows {
        let tot = b.totals.iter().find(|t| t.0 == row.constrained);
        let mut rec = vec![row.constrained.to_string(), row.imperfection.clone()];
        for v in [
            row.alone,
            row.all_but,
            tot.and_then(|t| t.1),
            tot.and_then(|t| t.2),
        ] {
            let v = v.map_or(String::new(), |x| {
                if row.constrained { x } else { x * 1e3 }.to_string()
            });
            if row.constrained {
                rec.extend([String::new(), v]);
            } else {
                rec.extend([v, String::new()]);
            }
        }
        w.write_record(&rec).map_err(err)?;
    }
    w.flush().map_err(|e| e.to_string())
}
