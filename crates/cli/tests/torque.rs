//! `redundancy torque` as a user runs it.

use serde_json::Value;
mod common;
use common::run;

fn vec(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn json_has_the_parts_and_they_add_up() {
    for w in ["0", "I", "M", "B", "K"] {
        let (ok, out, err) = run(&[
            "torque",
            "--json",
            "--weighting",
            w,
            "--q",
            "-50,-40,80,80,-40,-70,30",
            "--qd",
            "1,2,3,4,5,6,7",
            "--t",
            "0.5",
        ]);
        assert!(ok, "{err}");
        let v: Value = serde_json::from_str(&out).unwrap();
        let (tau, task, proj, g) = (
            vec(&v["tau"]),
            vec(&v["tau_task"]),
            vec(&v["tau_joint_projected"]),
            vec(&v["tau_gravity"]),
        );
        let limits = [176.0, 176.0, 110.0, 110.0, 110.0, 40.0, 40.0];
        for j in 0..7 {
            let sum: f64 = task[j] + proj[j] + g[j];
            assert!(
                (tau[j] - sum.clamp(-limits[j], limits[j])).abs() < 1e-9,
                "τ = clamp(Jᵀf + Nτq + g)"
            );
        }
        let n = v["nullspace_projector"].as_array().unwrap();
        assert_eq!(n.len(), 7);
        let tq = vec(&v["tau_joint"]);
        for i in 0..7 {
            let row = vec(&n[i]);
            let ni: f64 = row.iter().zip(&tq).map(|(a, b)| a * b).sum();
            assert!((ni - proj[i]).abs() < 1e-9, "N τq = tau_joint_projected");
        }
        if w == "0" {
            assert_eq!(proj, tq);
        }
    }
}

#[test]
fn presets_configs_and_errors() {
    let dir = std::env::temp_dir().join(format!("redundancy-torque-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.toml");
    std::fs::write(&good, "duration = 1.0\n[robot]\nmodel = \"iiwa7\"\n[controller.task]\ndirections = [\"x\", \"y\", \"z\"]\nstiffness = [1800, 1800, 2000]\ndamping = [43.3, 31.68, 37.19]\n[controller.joint]\nstiffness = [3, 3, 3, 3, 1.5, 1.5, 0.3]\ndamping_ratio = 0.4\n[controller.projector]\nweighting = \"M\"\n").unwrap();
    let (ok, _, err) = run(&["torque", "--config", good.to_str().unwrap()]);
    assert!(ok, "{err}");
    // The arm is the file's: --model alongside --config is refused rather than ignored.
    let (ok, _, err) = run(&[
        "torque",
        "--config",
        good.to_str().unwrap(),
        "--model",
        "planar3r",
    ]);
    assert!(!ok && err.contains("--model"), "{err}");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "duration = 1.0\n[robot]\nmodel = \"iiwa7\"\n[controller.task]\ndirections = [\"x\"]\nstiffness = [0]\ndamping = [1]\n[controller.joint]\nstiffness = [1,1,1,1,1,1,1]\ndamping = [1,1,1,1,1,1,1]\n").unwrap();
    let (ok, _, err) = run(&["torque", "--config", bad.to_str().unwrap()]);
    assert!(
        !ok && err.contains("task.stiffness[0] = 0: must be positive"),
        "{err}"
    );
    for p in ["paper-1d", "paper-4d", "paper-1d-low", "paper-4d-low"] {
        assert!(run(&["torque", "--preset", p]).0);
    }
    let (ok, _, err) = run(&["torque", "--preset", "paper-9d"]);
    assert!(!ok && err.contains("unknown preset"), "{err}");
    let (ok, _, err) = run(&["torque", "--weighting", "X"]);
    assert!(
        !ok && err.contains("--weighting: \"X\" is not 0, I, M, B or K"),
        "{err}"
    );
    let (ok, _, err) = run(&["torque", "--q", "0,0"]);
    assert!(!ok && err.contains("expected 7 values"), "{err}");
    // at the singular stretched pose the fallback is reported
    let (ok, out, _) = run(&["torque", "--json", "--q", "0,0,0,0,0,0,0"]);
    assert!(ok);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert!(v["projector_damping"].as_f64().unwrap() > 0.0);
    assert!(vec(&v["tau"]).iter().all(|x| x.is_finite()));
}

#[test]
fn any_arm_gets_a_controller_sized_from_its_model() {
    let tree = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../rbd/tests/models/branched.urdf"
    );
    for (model, n) in [("planar3r", 3), (tree, 7)] {
        for w in ["0", "I", "M"] {
            let (ok, out, err) = run(&[
                "torque",
                "--model",
                model,
                "--weighting",
                w,
                "--q",
                &vec!["10"; n].join(","),
                "--json",
            ]);
            assert!(ok, "{model}: {err}");
            assert!(
                err.contains("generic controller sized from the model"),
                "{err}"
            );
            let v: Value = serde_json::from_str(&out).unwrap();
            let tau = vec(&v["tau"]);
            assert_eq!(tau.len(), n);
            assert!(tau.iter().all(|x| x.is_finite()), "{model}: {tau:?}");
        }
    }
    // The paper's presets still apply to the built-in iiwa7 by default, and name their limits.
    let (ok, _, err) = run(&["torque", "--model", "planar3r", "--preset", "paper-1d"]);
    assert!(
        !ok && err.contains("the model planar3r has 3 joints"),
        "{err}"
    );
}

/// A Table II preset carries the paper's q₀ as its rest pose and its circle's anchor: the
/// same controller, at the same default state, whether the iiwa7 is the built-in model or
/// its URDF (whose own home is all zeros); on an arm with another joint count it is refused
/// naming both.
#[test]
fn a_preset_means_the_same_controller_however_the_arm_was_loaded() {
    let urdf = concat!(env!("CARGO_MANIFEST_DIR"), "/../rbd/models/iiwa7.urdf");
    for preset in ["paper-1d", "paper-4d-low"] {
        let json = |model: &str| {
            let (ok, out, err) = run(&["torque", "--model", model, "--preset", preset, "--json"]);
            assert!(ok, "{model}: {err}");
            serde_json::from_str::<serde_json::Value>(&out).unwrap()
        };
        let (a, b) = (json("iiwa7"), json(urdf));
        for key in [
            "q",
            "tau",
            "tau_task",
            "tau_joint_projected",
            "target_position",
        ] {
            assert_eq!(a.get(key), b.get(key), "{preset}: {key}");
        }
        let q = a["q"].as_array().unwrap();
        let want = hermus2021::experiment::table2::q0();
        for (x, w) in q.iter().zip(want.iter()) {
            assert!((x.as_f64().unwrap() - w).abs() < 1e-12, "{preset}: {q:?}");
        }
    }
    let ur5 = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/ur5/ur5.urdf");
    let (ok, _, err) = run(&["torque", "--model", ur5, "--preset", "paper-1d"]);
    assert!(!ok);
    assert!(
        err.contains("paper-1d") && err.contains("7-joint") && err.contains("ur5 has 6 joints"),
        "{err}"
    );
}

/// The series' first control sample of `run --config cfg`: t, q, qd and τ (columns named
/// `q_*_rad`, `qd_*`, `tau_*_nm` in either trial's series).
fn first_sample(cfg: &str, out: &std::path::Path) -> (f64, Vec<f64>, Vec<f64>, Vec<f64>) {
    // A 0.05 s run: the crank file's per-revolution measures (whole revolutions) left out;
    // they measure, they do not change the command. Written beside the run, its paths
    // resolved.
    let mut short_cfg = sim::TrialConfig::from_file(std::path::Path::new(cfg)).unwrap();
    short_cfg.measures.per_period = None;
    std::fs::create_dir_all(out).unwrap();
    let short = out.join("short.toml");
    std::fs::write(&short, toml::to_string(&short_cfg).unwrap()).unwrap();
    let (ok, _, err) = run(&[
        "run",
        "--config",
        short.to_str().unwrap(),
        "--duration",
        "0.05",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let mut r = csv::Reader::from_path(out.join("series.csv")).unwrap();
    let head = r.headers().unwrap().clone();
    let row = r.records().next().unwrap().unwrap();
    let cols = |pre: &str, post: &str| -> Vec<f64> {
        head.iter()
            .zip(row.iter())
            .filter(|(h, _)| h.starts_with(pre) && h.ends_with(post))
            .map(|(_, v)| v.parse().unwrap())
            .collect()
    };
    let t: f64 = row[head.iter().position(|h| h == "t_s").unwrap()]
        .parse()
        .unwrap();
    (
        t,
        cols("q_", "_rad"),
        cols("qd_", "_rad_s"),
        cols("tau_", "_nm").into_iter().take(7).collect(),
    )
}

#[test]
fn a_trial_file_is_the_same_controller_in_run_and_in_torque() {
    let dir = std::env::temp_dir().join(format!("redundancy-torque-file-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A URDF arm's file as written, and the crank's file as `run --print-config` prints it.
    let panda = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/panda/panda.toml"
    );
    let (ok, crank, err) = run(&["run", "--plant", "ideal", "--print-config"]);
    assert!(ok, "{err}");
    let crank_file = dir.join("crank.toml");
    std::fs::write(&crank_file, crank).unwrap();
    for cfg in [panda, crank_file.to_str().unwrap()] {
        let (t, q, qd, tau_run) = first_sample(cfg, &dir.join("run"));
        assert_eq!(q.len(), 7, "{cfg}");
        let list = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:e}"))
                .collect::<Vec<_>>()
                .join(",")
        };
        let (ok, out, err) = run(&[
            "torque",
            "--config",
            cfg,
            "--json",
            "--rad",
            "--q",
            &list(&q),
            "--qd",
            &list(&qd),
            "--t",
            &t.to_string(),
        ]);
        assert!(ok, "{cfg}: {err}");
        let v: Value = serde_json::from_str(&out).unwrap();
        let tau = vec(&v["tau"]);
        for j in 0..7 {
            assert!(
                (tau[j] - tau_run[j]).abs() < 1e-9 * (1.0 + tau_run[j].abs()),
                "{cfg}: joint {j}: torque {} vs run {}",
                tau[j],
                tau_run[j]
            );
        }
    }
    // Both files on both sides of the wire, unchanged: control's first command against
    // robot-sim (lockstep) is run's first sample too.
    for (cfg, port) in [(panda, "30981"), (crank_file.to_str().unwrap(), "30982")] {
        let (_, _, _, tau_run) = first_sample(cfg, &dir.join("run"));
        let mut robot = std::process::Command::new(env!("CARGO_BIN_EXE_redundancy"))
            .args(["robot-sim", "--config", cfg, "--port", port])
            .args(["--duration", "0.3", "--command-timeout-ms", "40"])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(300));
        let out = dir.join("control");
        let url = format!("udp://127.0.0.1:{port}");
        let (ok, _, err) = run(&[
            "control",
            "--robot",
            &url,
            "--config",
            cfg,
            "--duration",
            "0.3",
            "--no-realtime",
            "--watchdog-periods",
            "25",
            "--out",
            out.to_str().unwrap(),
        ]);
        let _ = robot.wait();
        assert!(ok, "{cfg}: {err}");
        let mut r = csv::Reader::from_path(out.join("series.csv")).unwrap();
        let head = r.headers().unwrap().clone();
        let row = r.records().next().unwrap().unwrap();
        let tau_wire: Vec<f64> = head
            .iter()
            .zip(row.iter())
            .filter(|(h, _)| h.starts_with("tau_") && h.ends_with("_nm"))
            .map(|(_, v)| v.parse().unwrap())
            .take(7)
            .collect();
        assert_eq!(tau_wire.len(), 7);
        for j in 0..7 {
            assert!(
                (tau_wire[j] - tau_run[j]).abs() < 1e-9 * (1.0 + tau_run[j].abs()),
                "{cfg}: joint {j}: over the wire {} vs run {}",
                tau_wire[j],
                tau_run[j]
            );
        }
    }
}
