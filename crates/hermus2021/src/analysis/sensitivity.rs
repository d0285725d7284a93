//! Sensitivity: the parameters the paper does not give, swept one at a time around the
//! defaults, each level a full sweep of the plants it affects (one trial per condition), and
//! the verdicts recomputed; the project's own verdict thresholds and Appendix B's q₀ too.

use crate::analysis::appendix_b;
use crate::analysis::findings::{self, Finding, Thresholds};
use crate::experiment::crank::plant::{
    robot_joint_impedance, scale_friction, SETPOINT_DAMPING_RATIO, SETPOINT_STIFFNESS,
};
use crate::experiment::crank::{handle, plant, sensors, Trial};
use crate::experiment::sweep::{jobs, run_jobs, Adjust, SweepConfig};
use crate::outputs::table::Table;
use serde::Serialize;
use sim::PlantKind;
use std::sync::Arc;

/// One level of one parameter.
pub struct Level {
    /// The parameter.
    pub parameter: &'static str,
    /// Its value, as text with unit.
    pub value: String,
    /// The plants it changes.
    pub plants: Vec<PlantKind>,
    /// The change.
    pub adjust: Adjust,
}

fn level(
    parameter: &'static str,
    value: impl Into<String>,
    plants: &[PlantKind],
    f: impl Fn(&mut sim::TrialConfig) + Send + Sync + 'static,
) -> Level {
    Level {
        parameter,
        value: value.into(),
        plants: plants.to_vec(),
        adjust: Arc::new(f),
    }
}

/// Every level swept by `reproduce --sensitivity` (the defaults are the baseline, not listed).
pub fn levels() -> Vec<Level> {
    use PlantKind::{Hardware as H, Ideal as I};
    let both = [I, H];
    let hw = [H];
    let mut v = Vec::new();
    for l in [0.0, 0.03, 0.10, 0.15] {
        v.push(level("tool length", format!("{l} m"), &both, move |c| {
            c.robot.tool_length = Some(l)
        }));
    }
    v.push(level("robot model", "iiwa7 (lbr-stack)", &both, |c| {
        c.robot.model = "iiwa7".into()
    }));
    for m in [0.5, 1.0] {
        v.push(level("tool mass", format!("{m} kg"), &both, move |c| {
            c.robot.tool_mass = m
        }));
    }
    for e in [0.001, 0.002] {
        v.push(level(
            "registration error (x)",
            format!("{} mm", e * 1e3),
            &both,
            move |c| handle(c).registration_error = [e, 0.0],
        ));
    }
    for s in [0.0, 0.5, 1.5, 2.0] {
        v.push(level(
            "friction level",
            format!("{s} × default"),
            &hw,
            move |c| scale_friction(c, s),
        ));
    }
    for f in [0.0, 0.3, 0.9] {
        v.push(level(
            "friction compensated",
            format!("{f}"),
            &hw,
            move |c| plant(c).friction_compensated = f,
        ));
    }
    v.push(level("command delay", "0 periods", &hw, |c| {
        plant(c).command_delay = 0
    }));
    for t in [0.0, 0.005] {
        v.push(level(
            "torque-loop time constant",
            format!("{} ms", t * 1e3),
            &hw,
            move |c| plant(c).torque_loop_time_constant = t,
        ));
    }
    v.push(level("joint elasticity", "rigid", &hw, |c| {
        plant(c).joint_stiffness.clear()
    }));
    for r in [1.0, 2.0] {
        v.push(level("stiction ratio", format!("{r}"), &hw, move |c| {
            plant(c).stiction_ratio = r
        }));
    }
    v.push(level("InMotion quantisation", "none", &hw, |c| {
        sensors(c).position_quantum = 0.0
    }));
    for s in [0.0, 0.3] {
        v.push(level(
            "torque-sensor offset std",
            format!("{s} N·m"),
            &hw,
            move |c| plant(c).torque_sensor_offset_std = s,
        ));
    }
    // Off and doubled: the default is 0.15 N·m.
    for s in [0.0, 0.3] {
        v.push(level(
            "slow disturbance std",
            format!("{s} N·m"),
            &hw,
            move |c| plant(c).disturbance_std = s,
        ));
    }
    v.push(level("client: q̇ by finite difference", "on", &hw, |c| {
        c.client.finite_difference_velocity = true
    }));
    v.push(level("client: torque filter", "3-sample mean", &hw, |c| {
        c.client.torque_filter = vec![1.0 / 3.0; 3]
    }));
    v.push(level(
        "client: torque filter",
        "(τₖ + 2τₖ₋₁)/3, as MyLBRClient runs",
        &hw,
        |c| c.client.torque_filter = sim::ClientConfig::explicit_fri_filter(),
    ));
    v.push(level("client: last M entry scaled", "× 45", &hw, |c| {
        c.client.last_inertia_scale = 45.0
    }));
    v.push(level(
        "client: as MyLBRClient runs",
        "q̇ by finite difference, (τₖ + 2τₖ₋₁)/3, M₇₇ × 45",
        &hw,
        |c| c.client = sim::ClientConfig::explicit_fri(),
    ));
    for k in SETPOINT_STIFFNESS {
        v.push(level(
            "robot: joint impedance under the torque, about MyLBRClient's set point",
            format!("K = {k} N·m/rad, ζ = {SETPOINT_DAMPING_RATIO}"),
            &hw,
            move |c| robot_joint_impedance(c, k),
        ));
    }
    for k in SETPOINT_STIFFNESS {
        v.push(level(
            "client: as MyLBRClient runs, on the robot's joint impedance",
            format!("K = {k} N·m/rad, ζ = {SETPOINT_DAMPING_RATIO}"),
            &hw,
            move |c| {
                c.client = sim::ClientConfig::explicit_fri();
                robot_joint_impedance(c, k);
            },
        ));
    }
    for seed in [2u64, 3] {
        v.push(level("robot seed", format!("{seed}"), &hw, move |c| {
            c.seed = seed
        }));
    }
    v
}

/// One row of `sensitivity.csv`.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The parameter.
    pub parameter: String,
    /// Its value.
    pub value: String,
    /// Finding number.
    pub finding: usize,
    /// Plant.
    pub plant: String,
    /// Verdict.
    pub verdict: String,
    /// The deciding check (smallest margin).
    pub deciding: String,
    /// Its value and threshold in display units.
    pub quantity: String,
    /// Its margin (fraction of the threshold; positive passes).
    pub margin: Option<f64>,
    /// Trials of this level and plant that failed (their cells are missing).
    pub failed_trials: usize,
}

/// The rows of one set of findings.
pub fn rows(parameter: &str, value: &str, plant: &str, fs: &[Finding]) -> Vec<Row> {
    fs.iter()
        .map(|f| {
            let d = f.deciding();
            Row {
                parameter: parameter.into(),
                value: value.into(),
                finding: f.number,
                plant: plant.into(),
                verdict: f.verdict.text().into(),
                deciding: d.map_or(String::new(), |c| c.what.clone()),
                quantity: d.map_or(String::new(), |c| c.display()),
                margin: d.and_then(|c| c.margin()),
                failed_trials: 0,
            }
        })
        .collect()
}

/// Findings 1–7 for an (ideal, hardware) pair of tables, per plant present.
pub fn evaluate(
    ideal: Option<&Table>,
    hardware: Option<&Table>,
    th: &Thresholds,
) -> Vec<(PlantKind, Vec<Finding>)> {
    let seven = ideal
        .zip(hardware)
        .map(|(i, h)| findings::practice_finding(i, h, th));
    [(PlantKind::Ideal, ideal), (PlantKind::Hardware, hardware)]
        .into_iter()
        .filter_map(|(p, t)| {
            let mut fs = findings::findings(t?, th);
            fs.extend(seven.clone());
            Some((p, fs))
        })
        .collect()
}

/// Runs every level, all their trials in one parallel batch; the baseline tables stand in for
/// the plant a level does not change. Also returns every failed trial: its level, plant, cell
/// and error.
pub fn run(
    levels: &[Level],
    baseline: (&Table, &Table),
    th: &Thresholds,
    seed: u64,
    quick: bool,
    tick: &(dyn Fn() + Sync),
) -> (Vec<Row>, Vec<String>) {
    let configs: Vec<SweepConfig> = levels
        .iter()
        .map(|l| SweepConfig {
            plants: l.plants.clone(),
            seed,
            quick,
            replicates: 1,
            keep_series: false,
            adjust: Some(l.adjust.clone()),
        })
        .collect();
    let batches: Vec<Vec<Trial>> = configs.iter().map(jobs).collect();
    let sizes: Vec<usize> = batches.iter().map(Vec::len).collect();
    let mut all =
        run_jobs(batches.into_iter().flatten().collect(), &|_, _, _| {}, tick).into_iter();
    let (mut out, mut failures) = (Vec::new(), Vec::new());
    for (l, size) in levels.iter().zip(sizes) {
        let runs: Vec<_> = all.by_ref().take(size).collect();
        for r in &runs {
            if let Some(e) = &r.error {
                failures.push(format!(
                    "{} = {}, {} plant: {}: {e}",
                    l.parameter,
                    l.value,
                    r.condition.plant.name(),
                    r.condition.label()
                ));
            }
        }
        let table = |p: PlantKind| l.plants.contains(&p).then(|| Table::new(&runs, p));
        let (ideal, hw) = (table(PlantKind::Ideal), table(PlantKind::Hardware));
        let pair = (
            ideal.as_ref().unwrap_or(baseline.0),
            hw.as_ref().unwrap_or(baseline.1),
        );
        for (plant, fs) in evaluate(Some(pair.0), Some(pair.1), th) {
            if l.plants.contains(&plant) {
                let failed = runs
                    .iter()
                    .filter(|r| r.condition.plant == plant && r.error.is_some())
                    .count();
                out.extend(
                    rows(l.parameter, &l.value, plant.name(), &fs)
                        .into_iter()
                        .map(|mut r| {
                            r.failed_trials = failed;
                            r
                        }),
                );
            }
        }
    }
    (out, failures)
}

/// The project's own thresholds halved and doubled, on the baseline tables (no simulation).
pub fn threshold_rows(baseline: (&Table, &Table), planar: (f64, f64), th: &Thresholds) -> Vec<Row> {
    type Set = fn(&mut Thresholds, f64);
    let ours: [(&str, Set); 6] = [
        ("threshold: reduction ('dramatically')", |t, s| {
            t.reduction *= s
        }),
        ("threshold: lesser ('much lesser')", |t, s| t.lesser *= s),
        ("threshold: resolution ('not superior')", |t, s| {
            t.resolution_m *= s;
            t.resolution_n *= s;
        }),
        ("threshold: measurable", |t, s| {
            t.measurable_m *= s;
            t.measurable_n *= s;
        }),
        ("threshold: small ('comparable', 'negligible')", |t, s| {
            t.small_m *= s;
            t.small_n *= s;
        }),
        ("threshold: much larger (App. B)", |t, s| t.much_larger *= s),
    ];
    let mut out = Vec::new();
    for (name, set) in ours {
        for s in [0.5, 2.0] {
            let mut t = th.clone();
            set(&mut t, s);
            for (plant, mut fs) in evaluate(Some(baseline.0), Some(baseline.1), &t) {
                fs.push(findings::appendix_b_finding(planar.0, planar.1, &t));
                out.extend(rows(name, &format!("{s} × default"), plant.name(), &fs));
            }
        }
    }
    out
}

/// Appendix B's q₀ over a grid (q₁ = 0; q₂, q₃ ∈ {15°, 45°, 75°}, and the negative elbow).
pub fn q0_rows(th: &Thresholds) -> Vec<Row> {
    let mut out = Vec::new();
    for q2 in [15.0, 45.0, 75.0] {
        for q3 in [-45.0, 15.0, 45.0, 75.0] {
            let q0 = [0.0, q2, q3];
            let r = appendix_b::run(q0);
            let f = findings::appendix_b_finding(r[0].rmse_x, r[1].rmse_x, th);
            out.extend(rows("Appendix B q₀", &format!("{q0:?}°"), "planar", &[f]));
        }
    }
    out
}

/// Finding 8 over [`appendix_b::SWEEP_COUNT`] q₀ drawn with `seed` (the verdict follows the
/// sweep), and the shares and median the report prints.
pub fn q0_sweep_rows(
    seed: u64,
    th: &Thresholds,
) -> Result<(Vec<Row>, appendix_b::Q0Sweep), String> {
    let sweep = appendix_b::Q0Sweep::run(appendix_b::SWEEP_COUNT, seed)?;
    let f = findings::appendix_b_sweep_finding(&sweep, th);
    let value = format!(
        "{} random (seed {seed}): ratio > 1 at {:.1} %, > {} at {:.1} %, median {:.2}",
        sweep.ratios.len(),
        100.0 * sweep.share_above(1.0),
        th.much_larger,
        100.0 * sweep.share_above(th.much_larger),
        sweep.median()
    );
    Ok((rows("Appendix B q₀ sweep", &value, "planar", &[f]), sweep))
}

/// `sensitivity.csv`.
pub fn write_csv(path: &std::path::Path, rows: &[Row]) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("{}: {e}", path.display()))?;
    w.write_record([
        "parameter",
        "value",
        "finding",
        "plant",
        "verdict",
        "deciding_check",
        "deciding_quantity",
        "margin_fraction",
        "failed_trials",
    ])
    .map_err(|e| e.to_string())?;
    for r in rows {
        w.write_record([
            r.parameter.clone(),
            r.value.clone(),
            r.finding.to_string(),
            r.plant.clone(),
            r.verdict.clone(),
            r.deciding.clone(),
            r.quantity.clone(),
            r.margin.map_or(String::new(), |m| m.to_string()),
            r.failed_trials.to_string(),
        ])
        .map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}
