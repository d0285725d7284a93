//! `redundancy run` as a user runs it.

use serde_json::Value;
mod common;
use common::run;

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("redundancy-run-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_trial_writes_its_series_and_summary() {
    let out = tmp("ok");
    let (ok, stdout, err) = run(&[
        "run",
        "--plant",
        "ideal",
        "--weighting",
        "0",
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    for k in [
        "condition",
        "measure",
        "rmse",
        "rmse_mean",
        "f_expected_n",
        "mean_normal_force_n",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["measure"], "position_m");
    assert_eq!(v["rmse"].as_array().unwrap().len(), 4);
    assert_eq!(v["condition"]["weighting"], "0");
    assert_eq!(v["condition"]["plant"], "ideal");
    let on_disk: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(on_disk, v);
    let csv = std::fs::read_to_string(out.join("series.csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in [
        "t", "phi", "q1", "qd7", "tau3", "ee_x", "handle_y", "force_x", "f_n",
    ] {
        assert!(head.contains(&col), "missing column {col}");
    }
    // two motions of 3 × 13 s at 200 Hz
    assert_eq!(lines.count(), 2 * 3 * 13 * 200);
}

#[test]
fn print_config_round_trips_and_flags_override_it() {
    let (ok, text, _) = run(&[
        "run",
        "--print-config",
        "--plant",
        "ideal",
        "--constrained",
        "--nullspace",
        "4d",
    ]);
    assert!(ok);
    assert!(
        text.contains("[controller.task]")
            && text.contains("[plant]")
            && text.contains("[protocol]"),
        "{text}"
    );
    let dir = tmp("cfg");
    let path = dir.join("trial.toml");
    let short = text.replace("revolutions = 3", "revolutions = 2");
    std::fs::write(&path, short).unwrap();
    let (ok, stdout, err) = run(&[
        "run",
        "--config",
        path.to_str().unwrap(),
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["measure"], "force_n");
    assert_eq!(v["condition"]["nullspace"], "4d");
    assert_eq!(v["rmse"].as_array().unwrap().len(), 2);
}

#[test]
fn bad_input_and_divergence_are_reported() {
    let (ok, _, err) = run(&["run", "--weighting", "Z"]);
    assert!(!ok && err.contains("--weighting: \"Z\""), "{err}");
    let (ok, _, err) = run(&["run", "--nullspace", "2d"]);
    assert!(!ok && err.contains("--nullspace"), "{err}");
    let dir = tmp("bad");
    let path = dir.join("bad.toml");
    std::fs::write(&path, "[condition]\nweighting = \"I\"\n").unwrap();
    let (ok, _, err) = run(&["run", "--config", path.to_str().unwrap()]);
    assert!(!ok && err.contains("missing field"), "{err}");
    let (_, text, _) = run(&["run", "--print-config", "--plant", "ideal"]);
    std::fs::write(
        &path,
        text.replace("physics_dt = 0.001", "physics_dt = 0.005"),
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
