//! The same question under the dynamics, where W = I and W = M differ: the iiwa7 (its reflected
//! rotor inertia as armature, known to the controller, as the crank's ideal plant has it) at the
//! study's rest poses, task subsets of 6 … 1 directions with Table II's gains, following a
//! 0.1 m circle through the rest position in 13 s, simulated (general trials run as a study's points, ideal plant,
//! free space) for two revolutions, the second measured; W = 0, I and M.

use super::{arm, Case, SMALL_M};
use crate::experiment::table2::{BQ, BX, KQ, KX};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;
use study::Experiment;

/// The weightings simulated.
pub const WEIGHTINGS: [&str; 3] = ["0", "I", "M"];

/// One simulated trial.
#[derive(Clone, Debug, Serialize)]
pub struct DynamicRow {
    /// Task directions.
    pub task_dims: usize,
    /// 7 − task directions.
    pub nullspace_dim: usize,
    /// Rest pose.
    pub pose: usize,
    /// W.
    pub weighting: &'static str,
    /// Task RMSE over the controlled translations, second revolution [m].
    pub task_rmse_m: Option<f64>,
    /// ∫ |P_conf| dt over the second revolution [J].
    pub conflict_energy_j: Option<f64>,
    /// Why the trial failed, if it did.
    pub error: Option<String>,
}

fn trial(case: &Case, weighting: &str, seed: u64) -> Result<sim::TrialConfig, String> {
    let names = ["x", "y", "z", "rx", "ry", "rz"];
    let rest: Vec<f64> = arm(case, seed)
        .joint
        .rest
        .iter()
        .map(|x| x.to_degrees())
        .collect();
    let s = case.kq_scale;
    let controller = format!(
        "[task]\nframe = \"tool\"\ndirections = {:?}\nstiffness = {:?}\ndamping = {:?}\n\
         [joint]\nstiffness = {:?}\ndamping = {:?}\nrest_deg = {:?}\n\
         [projector]\nweighting = \"{weighting}\"\n\
         [trajectory]\nkind = \"circle\"\nradius = 0.1\nperiod = 13.0\n",
        case.rows.iter().map(|&r| names[r]).collect::<Vec<_>>(),
        case.rows.iter().map(|&r| KX[r]).collect::<Vec<_>>(),
        case.rows.iter().map(|&r| BX[r]).collect::<Vec<_>>(),
        KQ.iter().map(|k| k * s).collect::<Vec<_>>(),
        BQ.iter().map(|b| b * s.sqrt()).collect::<Vec<_>>(),
        rest,
    );
    let mut cfg = sim::TrialConfig::new("iiwa7-explicit", 26.0);
    cfg.settle = 13.0;
    cfg.record_every = 0;
    cfg.controller =
        Some(control::ControllerConfig::from_toml(&controller).map_err(|e| e.to_string())?);
    cfg.plant = toml::Table::try_from(crate::experiment::crank::plant::ideal())
        .map_err(|e| e.to_string())?;
    Ok(cfg)
}

/// The iiwa7 cases of `cases` (K_q × 1), each with W = 0, I, M; rows in case order. The
/// trials run as a study's points of general trials ([`study::trials::Trials`]), in parallel.
pub fn run(cases: &[Case], seed: u64) -> Vec<DynamicRow> {
    let jobs: Vec<(&Case, &'static str)> = cases
        .iter()
        .filter(|c| c.family.starts_with("iiwa7") && c.kq_scale == 1.0)
        .flat_map(|c| WEIGHTINGS.iter().map(move |w| (c, *w)))
        .collect();
    let configs: Vec<Result<sim::TrialConfig, String>> =
        jobs.iter().map(|(c, w)| trial(c, w, seed)).collect();
    let points: Vec<study::Point<sim::TrialConfig>> = configs
        .iter()
        .enumerate()
        .filter_map(|(index, c)| {
            c.as_ref().ok().map(|config| study::Point {
                index,
                levels: Vec::new(),
                replicate: 0,
                config: config.clone(),
            })
        })
        .collect();
    let outcomes = study::trials::Trials::default()
        .run(&points, None, &|| {})
        .expect("no pages are written");
    let mut outcomes = points.iter().map(|p| p.index).zip(outcomes);
    jobs.iter()
        .zip(&configs)
        .enumerate()
        .map(|(i, ((c, w), config))| {
            let row = |task_rmse_m, conflict_energy_j, error| DynamicRow {
                task_dims: c.rows.len(),
                nullspace_dim: 7 - c.rows.len(),
                pose: c.pose,
                weighting: w,
                task_rmse_m,
                conflict_energy_j,
                error,
            };
            if let Err(e) = config {
                return row(None, None, Some(e.clone()));
            }
            let (_, o) = outcomes.next().filter(|(k, _)| *k == i).expect("in order");
            match (o.summary, o.error) {
                (Some(s), None) => row(
                    s.measures.task_rmse_m,
                    Some(s.measures.conflict_energy_j),
                    None,
                ),
                (_, e) => row(None, None, e),
            }
        })
        .collect()
}

/// `nullspace_dynamic.csv` and the section of `nullspace.md` (appended).
pub fn write(dir: &Path, rows: &[DynamicRow]) -> Result<(), String> {
    let path = dir.join("nullspace_dynamic.csv");
    let mut w = csv::Writer::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    w.write_record([
        "task_dims",
        "nullspace_dim",
        "pose",
        "weighting",
        "task_rmse_mm",
        "conflict_energy_j",
        "error",
    ])
    .map_err(|e| e.to_string())?;
    let f = |x: Option<f64>, k: f64| x.map_or(String::new(), |v| (v * k).to_string());
    for r in rows {
        w.write_record([
            r.task_dims.to_string(),
            r.nullspace_dim.to_string(),
            r.pose.to_string(),
            r.weighting.to_string(),
            f(r.task_rmse_m, 1e3),
            f(r.conflict_energy_j, 1.0),
            r.error.clone().unwrap_or_default(),
        ])
        .map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())?;
    let mut md = String::from(
        "\n## Under the dynamics: the iiwa7, W = 0, I and M\n\n\
         Simulated (`sim::run_trial`, ideal plant with the iiwa7's armature known to the controller, free space, Table II's gains, K_q × 1): a 0.1 m circle through each rest pose in 13 s, two revolutions, the second measured (`nullspace_dynamic.csv`). Quasi-statically W = I and W = M coincide; here they differ by what the dynamics add. Task RMSE [mm], mean (min–max) over the poses; ∫|P_conf| [J], mean:\n\n\
         | nullspace dim | W = 0 | W = I | W = M | ∫\\|P\\| W = 0 | W = I | W = M |\n|---|---|---|---|---|---|---|\n",
    );
    let mut dims: Vec<usize> = rows.iter().map(|r| r.nullspace_dim).collect();
    dims.sort_unstable();
    dims.dedup();
    let stat = |d: usize, w: &str, pick: fn(&DynamicRow) -> Option<f64>| {
        // Over the poses where every W finished, so that the columns compare the same poses.
        let ok = |pose: usize| {
            rows.iter()
                .filter(|r| r.nullspace_dim == d && r.pose == pose)
                .all(|r| r.error.is_none())
        };
        let v: Vec<f64> = rows
            .iter()
            .filter(|r| r.nullspace_dim == d && r.weighting == w && ok(r.pose))
            .filter_map(pick)
            .collect();
        if v.is_empty() {
            return None;
        }
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(*x), b.max(*x))
            });
        Some((mean, lo, hi))
    };
    let mut within: Vec<(usize, bool)> = Vec::new();
    for &d in &dims {
        let cell = |w| {
            stat(d, w, |r| r.task_rmse_m).map_or("failed".into(), |(m, lo, hi)| {
                format!("{:.2} ({:.2}–{:.2})", 1e3 * m, 1e3 * lo, 1e3 * hi)
            })
        };
        let energy = |w| {
            stat(d, w, |r| r.conflict_energy_j)
                .map_or("failed".into(), |(m, _, _)| format!("{m:.4}"))
        };
        let _ = writeln!(
            md,
            "| {d} | {} | {} | {} | {} | {} | {} |",
            cell("0"),
            cell("I"),
            cell("M"),
            energy("0"),
            energy("I"),
            energy("M")
        );
        let gap = |w| Some(stat(d, "0", |r| r.task_rmse_m)?.0 - stat(d, w, |r| r.task_rmse_m)?.0);
        within.push((
            d,
            gap("I").is_some_and(|g| g < SMALL_M) && gap("M").is_some_and(|g| g < SMALL_M),
        ));
    }
    let from = (0..within.len())
        .find(|&i| within[i..].iter().all(|(_, ok)| *ok))
        .map(|i| within[i].0);
    let _ = writeln!(
        md,
        "\nUnder the dynamics superposition's mean task RMSE is within the paper's 1.5 mm of both W = I's and W = M's from nullspace dimension **{}** on (of 1 … 6 on this arm).",
        from.map_or("— (not within 1 … 6)".to_string(), |d| d.to_string())
    );
    let failed: Vec<&DynamicRow> = rows.iter().filter(|r| r.error.is_some()).collect();
    if !failed.is_empty() {
        let _ = writeln!(
            md,
            "\n{} of {} trials failed and their poses are left out of every column of their row (the dynamic path is not the quasi-static one and can reach a joint limit): {}.",
            failed.len(),
            rows.len(),
            failed
                .iter()
                .map(|r| format!("nullspace {}, pose {}, W = {}: {}", r.nullspace_dim, r.pose, r.weighting, r.error.as_deref().unwrap_or("")))
                .collect::<Vec<_>>()
                .join("; ")
        );
    }
    let md_path = dir.join("nullspace.md");
    let mut text =
        std::fs::read_to_string(&md_path).map_err(|e| format!("{}: {e}", md_path.display()))?;
    text.push_str(&md);
    std::fs::write(&md_path, text).map_err(|e| format!("{}: {e}", md_path.display()))
}
