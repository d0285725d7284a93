//! The reproduction's CSV files, written with the `csv` crate (quoted where needed, every row
//! with the header's column count) and units in every column name.

use crate::findings::Finding;
use crate::statistics::PlantStats;
use crate::sweep::Run;
use sim::Measure;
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

/// One row per kept revolution of every trial: position RMSE in mm or force RMSE in N.
pub fn write_conditions(path: &Path, runs: &[Run]) -> Result<(), String> {
    let mut w = writer(path)?;
    w.write_record([
        "plant",
        "weighting",
        "nullspace",
        "controller",
        "constrained",
        "robot_seed",
        "replicate",
        "revolution",
        "rmse_position_mm",
        "rmse_force_n",
        "peak_error_position_mm",
        "peak_error_force_n",
        "min_normal_force_n",
        "fault_steps",
        "error",
    ])
    .map_err(e(path))?;
    for r in runs {
        let c = &r.condition;
        let head = [
            c.plant.name().to_string(),
            c.weighting.clone(),
            c.nullspace.name().to_string(),
            c.controller.name().to_string(),
            c.constrained.to_string(),
            c.seed.to_string(),
            c.replicate.to_string(),
        ];
        match &r.summary {
            Some(s) => {
                let position = s.measure == Measure::PositionM;
                let (k, peak) = if position {
                    (1e3, [format!("{}", s.peak_error * 1e3), String::new()])
                } else {
                    (1.0, [String::new(), format!("{}", s.peak_error)])
                };
                for (i, v) in s.rmse.iter().enumerate() {
                    let (p, f) = if position {
                        (format!("{}", v * k), String::new())
                    } else {
                        (String::new(), format!("{v}"))
                    };
                    let mut row: Vec<String> = head.to_vec();
                    row.extend([i.to_string(), p, f]);
                    row.extend(peak.clone());
                    row.extend([
                        format!("{}", s.min_normal_force_n),
                        s.fault_steps.to_string(),
                        String::new(),
                    ]);
                    w.write_record(&row).map_err(e(path))?;
                }
            }
            None => {
                let mut row: Vec<String> = head.to_vec();
                row.extend(vec![String::new(); 7]);
                row.push(r.error.clone().unwrap_or_default());
                w.write_record(&row).map_err(e(path))?;
            }
        }
    }
    done(w, path)
}

fn scale(analysis: &str) -> (f64, &'static str) {
    if analysis.contains("unconstrained") {
        (1e3, "mm")
    } else {
        (1.0, "n")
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
        "ss_si_units_squared",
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
                w.write_record([
                    plant.clone(),
                    s.design.name().into(),
                    a.name.clone(),
                    effect.into(),
                    x.df.to_string(),
                    x.df_error.to_string(),
                    x.ss.to_string(),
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

/// Every t test; means and confidence limits in mm (position) or N (force).
pub fn write_ttests(path: &Path, stats: &[(String, PlantStats)]) -> Result<(), String> {
    let mut w = writer(path)?;
    w.write_record([
        "plant",
        "design",
        "test",
        "unit",
        "mean",
        "ci95_low",
        "ci95_high",
        "t",
        "df",
        "p",
    ])
    .map_err(e(path))?;
    for (plant, s) in stats {
        for t in &s.ttests {
            let (k, unit) = scale(&t.name);
            w.write_record([
                plant.clone(),
                s.design.name().into(),
                t.name.clone(),
                unit.into(),
                (t.test.mean * k).to_string(),
                (t.test.ci95[0] * k).to_string(),
                (t.test.ci95[1] * k).to_string(),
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
                crate::appendix_a::PAPER_FREQUENCIES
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
