//! The error budget and the sensitivity machinery on short protocols.

use hermus2021::analysis::budget::{error_budget, IMPERFECTIONS};
use hermus2021::analysis::findings::Thresholds;
use hermus2021::analysis::sensitivity::{self, Level};
use hermus2021::experiment::crank::{Condition, ControllerKind, Nullspace, Revolutions, Weighting};
use hermus2021::experiment::sweep::{run_sweep, SweepConfig};
use hermus2021::outputs::table::Table;
use sim::PlantKind;
use std::sync::Arc;

mod common;

/// Parses a CSV strictly: `rows` records, each as long as the header.
fn strict_csv(path: &std::path::Path, rows: usize) {
    let mut r = csv::ReaderBuilder::new()
        .flexible(false)
        .from_path(path)
        .unwrap();
    let n = r.headers().unwrap().len();
    let recs: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(recs.len(), rows, "{}", path.display());
    assert!(recs.iter().all(|x| x.len() == n));
}

/// The ideal plant's trial, at its own integration or at the hardware-like preset's.
fn ideal_trial(constrained: bool, hardware_integration: bool) -> f64 {
    let mut c = Condition {
        weighting: hermus2021::experiment::crank::Weighting::Identity,
        nullspace: Nullspace::OneD,
        controller: ControllerKind::Standard,
        constrained,
        plant: PlantKind::Ideal,
        seed: 1,
        replicate: 0,
    }
    .job();
    c.config.record_every = 0;
    if hardware_integration {
        c.config.integrator = sim::IntegratorKind::Dopri5;
        c.config.physics_dt = sim::DEFAULT_STEP;
    }
    hermus2021::experiment::crank::set_revolutions(&mut c.config, 2);
    hermus2021::experiment::crank::run_trial(&c, &mut |_| {})
        .unwrap()
        .summary
        .crank()
        .rmse_mean
}

#[test]
fn the_budget_with_every_imperfection_off_is_the_ideal_plant() {
    let b = error_budget(1, true, &|| {});
    assert_eq!(b.rows.len(), 2 * IMPERFECTIONS.len());
    assert!(b.failures.is_empty(), "{:?}", b.failures);
    for (k, none, all) in &b.totals {
        let (none, all) = (none.unwrap(), all.unwrap());
        // The same physics at the same integration (the hardware-like preset's, one across
        // the budget's rows); at the ideal plant's own (ROS34PW2) within the integration's
        // tolerance (BENCHMARKS.md), measured 9e-5 of the RMSE.
        let ideal = ideal_trial(*k, true);
        assert!(
            (none - ideal).abs() < 1e-9 * ideal,
            "constrained {k}: none {none} vs ideal {ideal}"
        );
        let ideal = ideal_trial(*k, false);
        assert!(
            (none - ideal).abs() < 1e-3 * ideal,
            "constrained {k}: none {none} vs ideal at its integration {ideal}"
        );
        assert!(
            all > 3.0 * none,
            "the hardware-like plant conflicts: {all} vs {none}"
        );
        for row in b.rows.iter().filter(|r| r.constrained == *k) {
            let (alone, all_but) = (row.alone.unwrap(), row.all_but.unwrap());
            assert!(
                alone.is_finite() && all_but.is_finite(),
                "{}",
                row.imperfection
            );
        }
    }
    let dir = std::env::temp_dir().join(format!("redundancy-budget-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    hermus2021::outputs::output::write_budget(&dir.join("budget.csv"), &b).unwrap();
    strict_csv(&dir.join("budget.csv"), 2 * IMPERFECTIONS.len());
    // Friction alone is a large part of projection's conflict in this plant.
    let friction = b
        .rows
        .iter()
        .find(|r| !r.constrained && r.imperfection.starts_with("friction"))
        .unwrap();
    assert!(friction.alone.unwrap() > 2.0 * b.totals[0].1.unwrap());
}

#[test]
fn a_level_reruns_the_sweep_and_reports_every_finding() {
    let th = Thresholds::default();
    let cfg = SweepConfig {
        quick: true,
        keep_series: false,
        ..SweepConfig::new(vec![PlantKind::Ideal], 1)
    };
    let runs = run_sweep(&cfg, &|| {});
    let ideal = Table::new(&runs, PlantKind::Ideal);
    assert_eq!(ideal.len(), 60);
    let hardware = Table::default();
    let levels = vec![Level {
        parameter: "tool length",
        value: "0.15 m".into(),
        plants: vec![PlantKind::Ideal],
        adjust: Arc::new(|c: &mut sim::TrialConfig| c.robot.tool_length = Some(0.15)),
    }];
    let (rows, failed) = sensitivity::run(&levels, (&ideal, &hardware), &th, 1, true, &|| {});
    assert!(failed.is_empty(), "{failed:?}");
    // A level whose every trial fails: each is listed with its level, plant, cell and error.
    let broken = vec![Level {
        parameter: "energy bound",
        value: "1e-12 J".into(),
        plants: vec![PlantKind::Ideal],
        adjust: Arc::new(|c: &mut sim::TrialConfig| c.max_kinetic_energy = Some(1e-12)),
    }];
    let (_, failed) = sensitivity::run(&broken, (&ideal, &hardware), &th, 1, true, &|| {});
    assert_eq!(failed.len(), 60, "{failed:?}");
    assert!(
        failed
            .iter()
            .all(|f| f.starts_with("energy bound = 1e-12 J, ideal plant: ")
                && f.to_lowercase().contains("energy")),
        "{}",
        failed[0]
    );
    // Findings 1–7 on the ideal plant; 7 is undetermined without the hardware table.
    assert_eq!(rows.len(), 7);
    assert!(rows
        .iter()
        .all(|r| r.parameter == "tool length" && r.plant == "ideal"));
    assert_eq!(rows[6].verdict, "undetermined");
    assert!(rows[..6]
        .iter()
        .all(|r| r.margin.is_some() && !r.quantity.is_empty()));
    // The thresholds' sweep needs no simulation and moves verdicts: halving 'small' turns
    // finding 6's first check (max |W − I| < 1.5 mm) knife-edge or failing somewhere.
    let t = sensitivity::threshold_rows((&ideal, &ideal), (2.5, 1.0), &th);
    assert!(t.iter().any(|r| r.parameter.contains("much larger")
        && r.finding == 8
        && r.value == "2 × default"
        && r.verdict == "partly"));
    assert!(t.iter().any(|r| r.parameter.contains("much larger")
        && r.value == "0.5 × default"
        && r.verdict == "holds"));
    let dir = std::env::temp_dir().join(format!("redundancy-sens-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    sensitivity::write_csv(&dir.join("sensitivity.csv"), &rows).unwrap();
    strict_csv(&dir.join("sensitivity.csv"), 7);
    let q = sensitivity::q0_rows(&th);
    assert_eq!(q.len(), 12);
    assert!(q.iter().all(|r| r.finding == 8 && r.margin.is_some()));
}

#[test]
fn the_authors_client_runs_every_hardware_condition() {
    // MyLBRClient's whole configuration on the hardware-like plant, quick protocol: no trial
    // fails, as a pure torque overlay or on the robot's joint impedance about its set point
    // (the full runs are reproduce --sensitivity's "client: as MyLBRClient runs" levels). As a
    // pure overlay the constrained 1D cells ring; on the joint impedance they do not.
    let sweep = |adjust: Option<hermus2021::experiment::sweep::Adjust>| {
        let cfg = SweepConfig {
            quick: true,
            keep_series: false,
            adjust,
            ..SweepConfig::new(vec![PlantKind::Hardware], 1)
        };
        let runs = run_sweep(&cfg, &|| {});
        assert_eq!(runs.len(), 60);
        let failed: Vec<String> = runs
            .iter()
            .filter_map(|r| Some(format!("{}: {}", r.condition.label(), r.error.as_ref()?)))
            .collect();
        assert!(failed.is_empty(), "{failed:?}");
        assert_eq!(Table::new(&runs, PlantKind::Hardware).len(), 60);
        // The mean force RMSE of the constrained 1D cells with a projection.
        let f: Vec<f64> = runs
            .iter()
            .filter(|r| {
                r.condition.constrained
                    && r.condition.nullspace == Nullspace::OneD
                    && r.condition.weighting != Weighting::Zero
            })
            .flat_map(|r| r.summary.as_ref().unwrap().crank().rmse.clone())
            .collect();
        f.iter().sum::<f64>() / f.len() as f64
    };
    let plain = sweep(None);
    let overlay = sweep(Some(Arc::new(|c: &mut sim::TrialConfig| {
        c.client = sim::ClientConfig::explicit_fri()
    })));
    let impedance = sweep(Some(Arc::new(|c: &mut sim::TrialConfig| {
        c.client = sim::ClientConfig::explicit_fri();
        hermus2021::experiment::crank::plant::robot_joint_impedance(c, 20.0);
    })));
    assert!(overlay > 3.0 * plain, "{overlay} vs {plain} N");
    assert!(impedance < 1.5 * plain, "{impedance} vs {plain} N");
}

/// Every level changes every trial of each plant it lists: a level at the default would rerun
/// the baseline under another name (and spend a sweep on it).
#[test]
fn every_level_changes_every_trial_it_reruns() {
    let sweep = common::sweep_configs;
    for l in sensitivity::levels() {
        for &plant in &l.plants {
            let (base, level) = (sweep(plant, None), sweep(plant, Some(l.adjust.clone())));
            assert_eq!(base.len(), level.len());
            for (b, v) in base.iter().zip(&level) {
                assert!(
                    b != v,
                    "{} = {} leaves a {} trial at the default",
                    l.parameter,
                    l.value,
                    plant.name()
                );
            }
        }
    }
}

/// Every imperfection the error budget switches off is on by default: its rows compare the
/// plant with and without it, not the plant with itself.
#[test]
fn every_budget_switch_changes_the_hardware_plant() {
    let base = Condition {
        weighting: Weighting::Identity,
        nullspace: Nullspace::OneD,
        controller: ControllerKind::Standard,
        constrained: true,
        plant: PlantKind::Hardware,
        seed: 1,
        replicate: 0,
    }
    .job()
    .config;
    let text = |c: &sim::TrialConfig| toml::to_string(c).unwrap();
    for (name, off) in IMPERFECTIONS {
        let mut c = base.clone();
        off(&mut c);
        assert!(
            text(&c) != text(&base),
            "switching off {name} changes nothing"
        );
    }
}
