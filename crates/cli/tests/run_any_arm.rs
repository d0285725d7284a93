//! `redundancy run`, `inspect` and `torque` on URDF arms as a new user tries them: every general
//! flag against the equivalent config, bit for bit; joints named in every output; flags of the
//! other trial refused.

use serde_json::Value;
mod common;
use common::run;

const PANDA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/panda/panda.urdf"
);
const UR5: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/ur5/ur5.urdf");
const DUAL: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/dual_panda/dual_panda.urdf"
);

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("redundancy-any-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn summary(args: &[&str], out: &std::path::Path) -> Value {
    let mut a = vec!["run", "--json", "--out", out.to_str().unwrap()];
    a.extend_from_slice(args);
    let (ok, stdout, err) = run(&a);
    assert!(ok, "{args:?}: {err}");
    let mut v: Value = serde_json::from_str(&stdout).unwrap();
    v.as_object_mut().unwrap().remove("error");
    v
}

#[test]
fn run_takes_any_urdf_and_names_its_joints() {
    for (model, joints) in [(PANDA, 7), (UR5, 6), (DUAL, 15)] {
        let out = tmp(&format!("urdf{joints}"));
        let s = summary(&["--model", model, "--duration", "0.5"], &out);
        assert_eq!(s["joints"].as_array().unwrap().len(), joints, "{model}");
        assert!(s["task_rmse_m"].as_f64().unwrap().is_finite());
        let series = std::fs::read_to_string(out.join("series.csv")).unwrap();
        let head = series.lines().next().unwrap();
        let first = s["joints"][0].as_str().unwrap();
        assert!(head.contains(&format!("q_{first}_rad")), "{head}");
        assert!(
            head.contains("frame_x_m") && head.contains("conflict_power_w"),
            "{head}"
        );
        let (ok, stdout, err) = run(&["inspect", "--model", model, "--json"]);
        assert!(ok, "{err}");
        let v: Value = serde_json::from_str(&stdout).unwrap();
        assert_eq!(v["joints"].as_array().unwrap().len(), joints);
        let (ok, stdout, err) = run(&["torque", "--model", model, "--json"]);
        assert!(ok, "{err}");
        let v: Value = serde_json::from_str(&stdout).unwrap();
        assert_eq!(v["tau"].as_array().unwrap().len(), joints);
    }
}

#[test]
fn every_general_flag_equals_its_config_key() {
    let out = tmp("flags");
    let flags = [
        "--model",
        PANDA,
        "--weighting",
        "0",
        "--environment",
        "handle",
        "--constrained",
        "--trajectory",
        "line",
        "--plant",
        "hardware",
        "--seed",
        "3",
        "--replicate",
        "1",
        "--duration",
        "0.6",
        "--frame",
        "panda_link7",
        "--limit-avoidance",
        "0.2",
    ];
    let by_flags = summary(&flags, &out);
    let mut print = vec!["run", "--print-config"];
    print.extend_from_slice(&flags);
    let (ok, toml_text, err) = run(&print);
    assert!(ok, "{err}");
    for key in [
        "weighting = \"0\"",
        "kind = \"handle\"",
        "constrained = true",
        "kind = \"line\"",
        "kind = \"hardware\"",
        "seed = 3",
        "replicate = 1",
        "duration = 0.6",
        "frame = \"panda_link7\"",
        "[controller.limit_avoidance]\nzone = 0.2",
    ] {
        assert!(toml_text.contains(key), "{key} missing from\n{toml_text}");
    }
    let file = out.join("printed.toml");
    std::fs::write(&file, &toml_text).unwrap();
    let by_file = summary(&["--config", file.to_str().unwrap()], &out);
    assert_eq!(by_flags, by_file, "flags and their printed config differ");
    // And each flag changes the trial.
    let base = summary(&["--config", file.to_str().unwrap()], &out);
    for (flag, value) in [
        ("--weighting", "I"),
        ("--plant", "ideal"),
        ("--seed", "4"),
        ("--replicate", "0"),
        ("--duration", "0.5"),
        ("--trajectory", "circle"),
        ("--environment", "spring"),
    ] {
        let s = summary(&["--config", file.to_str().unwrap(), flag, value], &out);
        assert_ne!(s, base, "{flag} {value} changed nothing");
    }
}

#[test]
fn limit_avoidance_keeps_the_elbow_off_its_stop() {
    // The Panda-like arm 16° off its elbow limit (examples/studies/limit-avoidance.toml).
    let out = tmp("avoid");
    let file = out.join("near_limit.toml");
    let text = format!(
        "duration = 13.0\n[robot]\nmodel = \"{PANDA}\"\nhome_deg = [0.0, 0.0, 0.0, -160.0, 0.0, 120.0, 0.0]\n\
         [controller.task]\ndirections = [\"x\", \"y\", \"z\"]\n\
         [controller.trajectory]\nkind = \"circle\"\nradius = 0.15\n"
    );
    std::fs::write(&file, text).unwrap();
    let f = file.to_str().unwrap();
    let off = summary(&["--config", f], &out);
    let on = summary(&["--config", f, "--limit-avoidance", "0.1"], &out);
    // The joints that spent time beyond a position limit (a joint can also be listed for
    // its velocity limit).
    let stopped = |s: &serde_json::Value| -> Vec<String> {
        s["joint_limits"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|l| l["time_s"].as_f64().unwrap() > 0.0)
            .map(|l| l["name"].as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(stopped(&off), ["panda_joint4"], "{off}");
    assert!(stopped(&on).is_empty(), "{on}");
    let (ok, _, err) = run(&["run", "--model", PANDA, "--limit-avoidance", "0.5"]);
    assert!(!ok);
    assert!(
        err.contains("controller.limit_avoidance.zone = 0.5: must be in [0, 0.5)"),
        "{err}"
    );
}

#[test]
fn flags_of_the_other_trial_are_refused_by_name() {
    for (args, want) in [
        (vec!["--model", PANDA, "--nullspace", "4d"], "--nullspace"),
        (
            vec!["--model", PANDA, "--controller", "fast"],
            "--controller",
        ),
        (vec!["--model", PANDA, "--constrained"], "--constrained"),
        (
            vec!["--model", PANDA, "--environment", "wall"],
            "--environment",
        ),
        (
            vec!["--model", PANDA, "--trajectory", "zigzag"],
            "--trajectory",
        ),
        (vec!["--model", PANDA, "--frame", "hand"], "hand"),
        (
            vec!["--model", PANDA, "--tool-length", "0.1"],
            "tool_length",
        ),
    ] {
        let mut a = vec!["run", "--out", "/tmp/redundancy-any-refused"];
        a.extend_from_slice(&args);
        let (ok, _, err) = run(&a);
        assert!(!ok && err.contains(want), "{args:?}: {err}");
    }
}

#[test]
fn html_writes_the_replay_and_compare_adds_the_other_weighting() {
    let out = std::env::temp_dir().join(format!("redundancy-html-{}", std::process::id()));
    let o = out.to_str().unwrap();
    let (ok, _, err) = common::run(&[
        "run",
        "--model",
        "planar3r",
        "--duration",
        "2",
        "--html",
        "--compare",
        "0",
        "--out",
        o,
    ]);
    assert!(ok, "{err}");
    let page = std::fs::read_to_string(out.join("replay.html")).unwrap();
    assert!(page.contains("\"name\":\"W = I\"") && page.contains("\"name\":\"W = 0\""));
    let (ok, _, _) = common::run(&["run", "--model", "planar3r", "--duration", "2", "--out", o]);
    assert!(ok);
    let (ok, _, err) = common::run(&[
        "run",
        "--model",
        "planar3r",
        "--duration",
        "2",
        "--html",
        "--compare",
        "Q",
        "--out",
        o,
    ]);
    assert!(!ok && err.contains("--compare"), "{err}");
    let (ok, _, err) = common::run(&["run", "--model", "planar3r", "--compare", "0", "--out", o]);
    assert!(!ok && err.contains("--html"), "{err}");
    // The crank trial: its first motion, f_n against f_expected, the constraint's circle.
    let (ok, _, err) = common::run(&[
        "run",
        "--constrained",
        "--html",
        "--compare",
        "M",
        "--out",
        o,
    ]);
    assert!(ok, "{err}");
    let page = std::fs::read_to_string(out.join("replay.html")).unwrap();
    for want in [
        "\"name\":\"W = I\"",
        "\"name\":\"W = M\"",
        "\"force_label\":\"f_n [N]\"",
        "\"constraint\":{\"center\"",
    ] {
        assert!(page.contains(want), "{want}");
    }
    assert!(!page.contains("\"expected_n\":null"), "f_expected drawn");
    let _ = std::fs::remove_dir_all(&out);
}
