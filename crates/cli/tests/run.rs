//! `redundancy run` as a user runs it: every flag against the equivalent TOML key and against
//! the sweep's cell, bit for bit; the printed config reads back; bad input is refused.

use serde_json::Value;
mod common;
use common::run;

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("redundancy-run-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn rmse(v: &Value) -> Vec<f64> {
    v["periods"]["rmse"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// `run ARGS --json`, its summary.
fn summary(args: &[&str], out: &std::path::Path) -> Value {
    let mut a = vec!["run", "--json", "--out", out.to_str().unwrap()];
    a.extend_from_slice(args);
    let (ok, stdout, err) = run(&a);
    assert!(ok, "{args:?}: {err}");
    serde_json::from_str(&stdout).unwrap()
}

/// The sweep's own trial of a condition, with an optional change: its per-revolution RMSE.
fn sweep_cell(
    c: hermus2021::experiment::crank::Condition,
    edit: impl Fn(&mut sim::TrialConfig),
) -> Vec<f64> {
    let cfg = hermus2021::experiment::sweep::SweepConfig::new(vec![c.plant], 1);
    let mut t = hermus2021::experiment::sweep::trial_config(&c, &cfg);
    edit(&mut t.config);
    let r = hermus2021::experiment::crank::run_trial(&t, &mut |_| {}).unwrap();
    r.summary.measures.periods.unwrap().rmse
}

fn condition(
    w: &str,
    n: hermus2021::experiment::crank::Nullspace,
    c: hermus2021::experiment::crank::ControllerKind,
    k: bool,
    p: sim::PlantKind,
) -> hermus2021::experiment::crank::Condition {
    hermus2021::experiment::crank::Condition {
        weighting: w.parse().unwrap(),
        nullspace: n,
        controller: c,
        constrained: k,
        plant: p,
        seed: 1,
        replicate: 0,
    }
}

#[test]
fn every_flag_equals_its_toml_key_and_the_sweeps_cell() {
    use hermus2021::experiment::crank::ControllerKind::*;
    use hermus2021::experiment::crank::Nullspace::*;
    use sim::PlantKind::*;
    let dir = tmp("flags");
    let (ok, defaults, _) = run(&["run", "--print-config"]);
    assert!(ok);
    type Edit = fn(&mut sim::TrialConfig);
    let none: Edit = |_| {};
    // (flags, the same as a TOML edit of the defaults, the sweep's condition and change)
    type Case<'a> = (
        Vec<&'a str>,
        Vec<(&'a str, &'a str)>,
        hermus2021::experiment::crank::Condition,
        Edit,
    );
    let cases: Vec<Case> = vec![
        (
            vec!["--plant", "ideal", "--weighting", "0", "--nullspace", "4d"],
            vec![],
            condition("0", FourD, Standard, false, Ideal),
            none,
        ),
        (
            vec!["--weighting", "M", "--controller", "fast"],
            vec![],
            condition("M", OneD, Fast, false, Hardware),
            none,
        ),
        (
            vec!["--controller", "low"],
            vec![],
            condition("I", OneD, Low, false, Hardware),
            none,
        ),
        (
            vec!["--constrained", "--controller", "fast"],
            vec![],
            condition("I", OneD, Fast, true, Hardware),
            none,
        ),
        (
            vec!["--seed", "3", "--controller", "fast"],
            vec![("seed = 1", "seed = 3")],
            hermus2021::experiment::crank::Condition {
                seed: 3,
                ..condition("I", OneD, Fast, false, Hardware)
            },
            none,
        ),
        (
            vec!["--replicate", "2", "--controller", "fast"],
            vec![("replicate = 0", "replicate = 2")],
            hermus2021::experiment::crank::Condition {
                replicate: 2,
                ..condition("I", OneD, Fast, false, Hardware)
            },
            none,
        ),
        (
            vec!["--model", "iiwa7", "--controller", "fast"],
            vec![("model = \"iiwa7-explicit\"", "model = \"iiwa7\"")],
            condition("I", OneD, Fast, false, Hardware),
            |t| t.robot.model = "iiwa7".into(),
        ),
        (
            vec!["--tool-length", "0.1", "--controller", "fast"],
            vec![("tool_length = 0.06", "tool_length = 0.1")],
            condition("I", OneD, Fast, false, Hardware),
            |t| t.robot.tool_length = Some(0.1),
        ),
    ];
    for (flags, edits, cond, edit) in cases {
        let by_flag = rmse(&summary(&flags, &dir));
        let sweep = sweep_cell(cond.clone(), edit);
        assert_eq!(by_flag, sweep, "{flags:?}: flag vs the sweep's cell");
        // The same through a config file: the printed config of the flags, and (where the key
        // is a plain value) the defaults edited by hand.
        let mut a = vec!["run", "--print-config"];
        a.extend_from_slice(&flags);
        let (_, printed, _) = run(&a);
        let path = dir.join("printed.toml");
        std::fs::write(&path, &printed).unwrap();
        assert_eq!(
            rmse(&summary(&["--config", path.to_str().unwrap()], &dir)),
            sweep,
            "{flags:?} printed"
        );
        if !edits.is_empty() {
            let mut text = defaults.clone();
            for (from, to) in &edits {
                assert!(text.contains(from), "{from}");
                text = text.replacen(from, to, 1);
            }
            if flags.contains(&"fast") {
                text = text
                    .replace(" standard ", " fast ")
                    .replace("period = 13.0", "period = 4.0")
                    .replace("duration = 39.0", "duration = 12.0");
            }
            std::fs::write(&path, text).unwrap();
            assert_eq!(
                rmse(&summary(&["--config", path.to_str().unwrap()], &dir)),
                sweep,
                "{flags:?} by hand"
            );
        }
    }
    // The measured bug of issue 11: the 4D superposition is 3.5 mm, not the 1D 11 mm.
    let v = summary(
        &["--plant", "ideal", "--weighting", "0", "--nullspace", "4d"],
        &dir,
    );
    let m = v["periods"]["rmse_mean"].as_f64().unwrap();
    assert!(m > 2e-3 && m < 5e-3, "4D superposition {m}");
}

#[test]
fn the_printed_config_agrees_with_itself_and_its_keys_are_honoured() {
    let (ok, text, _) = run(&[
        "run",
        "--print-config",
        "--controller",
        "fast",
        "--nullspace",
        "4d",
        "--weighting",
        "B",
    ]);
    assert!(ok);
    assert!(
        text.contains("label = \"W=B 4d fast") && text.contains("period = 4.0"),
        "{text}"
    );
    assert!(
        text.contains("weighting = \"B\"") && text.contains("directions = [\"x\", \"y\", \"z\"]"),
        "{text}"
    );
    assert!(!text.contains("constrained = true\nconstraint_radius"));
    let dir = tmp("keys");
    let path = dir.join("c.toml");
    // The file is what runs: a period that no longer fits the duration's whole revolutions
    // is refused by the measures that count them, naming both.
    std::fs::write(&path, text.replace("period = 4.0", "period = 13.0")).unwrap();
    let (ok, _, err) = run(&["run", "--config", path.to_str().unwrap()]);
    assert!(
        !ok && err.contains("duration = 12 s is not a whole number of periods of 13 s"),
        "{err}"
    );
    // Under a handle, a key it does not have is refused.
    std::fs::write(
        &path,
        text.replace(
            "[environment.sensors]\n",
            "[environment.sensors]\nstifness = 1.0\n",
        ),
    )
    .unwrap();
    let (ok, _, err) = run(&["run", "--config", path.to_str().unwrap()]);
    assert!(!ok && err.contains("unknown field `stifness`"), "{err}");
    // A flag that picks a preset cannot silently replace the file's controller.
    std::fs::write(&path, &text).unwrap();
    let (ok, _, err) = run(&[
        "run",
        "--config",
        path.to_str().unwrap(),
        "--nullspace",
        "1d",
    ]);
    assert!(!ok && err.contains("[controller]"), "{err}");
    // A controller gain in the file is used.
    std::fs::write(&path, &text).unwrap();
    let a = rmse(&summary(&["--config", path.to_str().unwrap()], &dir));
    std::fs::write(
        &path,
        text.replacen("stiffness = [1800.0", "stiffness = [1500.0", 1),
    )
    .unwrap();
    let b = rmse(&summary(&["--config", path.to_str().unwrap()], &dir));
    assert_ne!(a, b);
}

#[test]
fn a_trial_writes_its_series_and_summary() {
    let out = tmp("ok");
    let v = summary(&["--plant", "ideal", "--weighting", "0"], &out);
    for k in ["measure", "rmse", "rmse_mean", "f_expected_n", "peak_error"] {
        assert!(v["periods"].get(k).is_some(), "missing {k}");
    }
    for k in ["fault_steps", "control_steps", "task_rmse_m"] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["periods"]["measure"], "position_m");
    // Free of the constraint, there is no force to expect.
    assert!(v["periods"]["f_expected_n"].is_null(), "{}", v["periods"]);
    assert_eq!(v["periods"]["rmse"].as_array().unwrap().len(), 4);
    assert_eq!(v["fault_steps"], 0);
    let on_disk: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(on_disk, v);
    let mut r = csv::Reader::from_path(out.join("series.csv")).unwrap();
    let head: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    for col in [
        "t_s",
        "motion",
        "q_A1_rad",
        "qd_A7_rad_s",
        "tau_A3_nm",
        "frame_x_m",
        "reading_y_m",
        "reading_force_x_n",
        "reading_normal_force_n",
    ] {
        assert!(
            head.iter().any(|h| h == col),
            "missing column {col}: {head:?}"
        );
    }
    // two motions of 3 × 13 s at 200 Hz, every row as long as the header
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(rows.len(), 2 * 3 * 13 * 200);
    assert!(rows.iter().all(|x| x.len() == head.len()));
}

#[test]
fn bad_input_and_divergence_are_reported() {
    let (ok, _, err) = run(&["run", "--weighting", "Z"]);
    assert!(!ok && err.contains("--weighting: \"Z\""), "{err}");
    let (ok, _, err) = run(&["run", "--nullspace", "2d"]);
    assert!(!ok && err.contains("--nullspace"), "{err}");
    let (ok, _, err) = run(&["run", "--tool-length", "nan"]);
    assert!(
        !ok && err.contains("robot.tool_length: tool length NaN"),
        "{err}"
    );
    let (ok, _, err) = run(&["inspect", "--tool-length", "nan"]);
    assert!(!ok && err.contains("--tool-length"), "{err}");
    let (ok, _, err) = run(&["run", "--model", "ur5"]);
    assert!(!ok && err.contains("robot.model = \"ur5\""), "{err}");
    let dir = tmp("bad");
    let path = dir.join("bad.toml");
    std::fs::write(&path, "[condition]\nweighting = \"I\"\n").unwrap();
    let (ok, _, err) = run(&["run", "--config", path.to_str().unwrap()]);
    assert!(
        !ok && (err.contains("missing field") || err.contains("unknown field `condition`")),
        "{err}"
    );
    let (_, text, _) = run(&["run", "--print-config", "--plant", "ideal"]);
    for (from, to, msg) in [
        (
            "joint_offset_std = 0.0",
            "joint_offset_std = inf",
            "plant.joint_offset_std = inf",
        ),
        (
            "motions = 2",
            "motions = 0",
            "motions = 0: must be 1 to 1000",
        ),
        (
            "motions = 2",
            "motions = 100000",
            "motions = 100000: must be 1 to 1000",
        ),
        (
            "free_play = 0.0",
            "free_play = -1.0",
            "handle.free_play = -1",
        ),
        (
            "force_std = 0.0",
            "force_std = -0.5",
            "environment.sensors.force_std = -0.5",
        ),
        (
            "coulomb = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]",
            "coulomb = [0.0, 0.0]",
            "plant.coulomb has 2 values",
        ),
        (
            "record_every = 1",
            "record_every = 0",
            "record_every = 0 would record nothing",
        ),
    ] {
        assert!(text.contains(from), "{from}");
        std::fs::write(&path, text.replace(from, to)).unwrap();
        let (ok, _, err) = run(&[
            "run",
            "--config",
            path.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert!(!ok && err.contains(msg), "{to}: {err}");
    }
    std::fs::write(
        &path,
        // A fixed RK4 step beyond its stability for the handle's coupling (the ideal plant's
        // period, which its linearly implicit integrator takes in one step).
        text.replace("integrator = \"rosenbrock\"", "integrator = \"rk4\""),
    )
    .unwrap();
    let (ok, _, err) = run(&[
        "run",
        "--config",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("diverged") && err.contains("t = "),
        "{err}"
    );
    let v: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!(v["error"].as_str().unwrap().contains("t = "));
    assert!(
        std::fs::read_to_string(dir.join("series.csv"))
            .unwrap()
            .lines()
            .count()
            > 1
    );
}

#[test]
fn faults_fail_the_trial_and_are_reported() {
    let dir = tmp("faults");
    let (_, text, _) = run(&[
        "run",
        "--print-config",
        "--plant",
        "ideal",
        "--controller",
        "fast",
    ]);
    let path = dir.join("f.toml");
    std::fs::write(
        &path,
        text.replace("nan_state_every = 0", "nan_state_every = 20"),
    )
    .unwrap();
    let (ok, _, err) = run(&[
        "run",
        "--config",
        path.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("faulted on") && err.contains("more than 1 %"),
        "{err}"
    );
    let v: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(v["fault_steps"], 2 * 3 * 4 * 200 / 20);
}
