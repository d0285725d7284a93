//! `robot-sim` and `control` as a user runs them, on loopback: every flag changes what it
//! names (checked against the equivalent config), faults are counted on both sides, and the
//! series has `run`'s columns.

mod common;
use std::process::{Command, Stdio};

const TRIAL: &str = r#"
duration = 1.0
control_dt = 0.002
[robot]
model = "iiwa7"
[environment]
kind = "spring"
[plant]
kind = "hardware"
"#;

/// robot-sim ARGS in the background on `port`, then control ARGS against it; (robot JSON,
/// control JSON).
fn pair(port: u16, robot: &[&str], control: &[&str]) -> (serde_json::Value, serde_json::Value) {
    let p = port.to_string();
    let child = Command::new(env!("CARGO_BIN_EXE_redundancy"))
        .args(["robot-sim", "--port", &p, "--duration", "1"])
        .args(robot)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(300));
    let url = format!("udp://127.0.0.1:{p}");
    let mut args = vec!["control", "--robot", &url, "--json"];
    args.extend_from_slice(control);
    let (ok, out, err) = common::run(&args);
    assert!(ok, "{err}");
    let r = child.wait_with_output().unwrap();
    assert!(r.status.success());
    (
        serde_json::from_slice(&r.stdout).unwrap(),
        serde_json::from_str(&out).unwrap(),
    )
}

#[test]
fn robot_sim_flags_equal_their_config_and_faults_are_counted() {
    let dir = std::env::temp_dir().join(format!("redundancy-robot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = dir.join("trial.toml");
    std::fs::write(&cfg, TRIAL).unwrap();
    let cfg = cfg.to_str().unwrap();
    let out = |s: &str| dir.join(s).to_str().unwrap().to_string();
    // The plant, environment and period by flags on the robot's side, by the file on the
    // controller's: the same trial as the file on both sides.
    let (o1, o2) = (out("a"), out("b"));
    // Lockstep (the robot waits up to 40 ms for each command, the watchdog 25 periods): a
    // virtual machine that stalls a process now and then costs no command, so the two runs
    // are the same trial to the bit.
    let lockstep = ["--command-timeout-ms", "40"];
    let patient = ["--watchdog-periods", "25"];
    let (r1, by_flags) = pair(
        30931,
        &[
            &[
                "--plant",
                "hardware",
                "--environment",
                "spring",
                "--period",
                "2ms",
            ][..],
            &lockstep,
        ]
        .concat(),
        &[
            &["--config", cfg, "--out", &o1, "--no-realtime"][..],
            &patient,
        ]
        .concat(),
    );
    let (r2, by_file) = pair(
        30932,
        &[&["--config", cfg][..], &lockstep].concat(),
        &[
            &["--config", cfg, "--out", &o2, "--no-realtime"][..],
            &patient,
        ]
        .concat(),
    );
    for r in [&r1, &r2] {
        assert_eq!(r["commands_missing"], 0, "{r}");
    }
    let m = |v: &serde_json::Value, k: &str| v["measures"][k].as_f64().unwrap();
    for k in ["task_rmse_m", "force_rmse_n", "joint_rmse_rad"] {
        assert_eq!(m(&by_flags, k), m(&by_file, k), "{k}");
    }
    assert_eq!(by_file["states"], 500);
    assert_eq!(by_file["period_s"], 0.002);
    assert!(by_file["realtime"]
        .as_str()
        .unwrap()
        .contains("--no-realtime"));
    // The free environment and the ideal plant instead: other numbers.
    let (_, other) = pair(
        30933,
        &["--period", "2ms"],
        &[
            "--period",
            "2ms",
            "--duration",
            "1",
            "--out",
            &out("c"),
            "--no-realtime",
        ],
    );
    assert!(other["measures"]["force_rmse_n"].is_null());
    assert!((m(&other, "task_rmse_m") - m(&by_file, "task_rmse_m")).abs() > 1e-6);
    // Faults from a file: the robot's count of dropped states is the controller's count of lost.
    let faults = dir.join("faults.toml");
    std::fs::write(
        &faults,
        "seed = 2\n[[fault]]\nkind = \"drop\"\nrate = 0.1\n",
    )
    .unwrap();
    let (robot, ctl) = pair(
        30934,
        &["--config", cfg, "--faults", faults.to_str().unwrap()],
        &[
            "--config",
            cfg,
            "--out",
            &out("d"),
            "--no-realtime",
            "--watchdog-periods",
            "25",
        ],
    );
    let dropped = robot["injected"]["drop"].as_u64().unwrap();
    assert!(dropped > 20);
    // (A state dropped at the very end shows no gap: nothing comes after it.)
    let lost = ctl["lost"].as_u64().unwrap();
    assert!(
        lost <= dropped && dropped - lost <= 2,
        "lost {lost}, dropped {dropped}"
    );
    // The series has `run`'s columns.
    let (ok, _, err) = common::run(&["run", "--config", cfg, "--out", &out("run")]);
    assert!(ok, "{err}");
    let header = |p: &str| {
        std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(
        header(&format!("{}/series.csv", out("a"))),
        header(&format!("{}/series.csv", out("run")))
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_robot_arguments_are_named() {
    for (args, words) in [
        (
            vec!["control", "--robot", "tcp://x"],
            "is not udp://HOST:PORT or sim",
        ),
        (
            vec!["control", "--robot", "udp://nowhere"],
            "is not HOST:PORT",
        ),
        (
            vec!["control", "--robot", "sim", "--period", "3ms"],
            "is not 1ms, 2ms or 5ms",
        ),
        (
            vec!["robot-sim", "--plant", "perfect"],
            "is not ideal or hardware",
        ),
        (
            vec!["robot-sim", "--environment", "lava"],
            "is not free, handle, plane or spring",
        ),
        (
            vec!["robot-sim", "--faults", "/no/such.toml"],
            "--faults: cannot read",
        ),
        (
            vec!["robot-sim", "--duration", "-1"],
            "--duration: -1 must be in (0, 3600] s",
        ),
        (
            vec!["robot-sim", "--command-timeout-ms", "0"],
            "--command-timeout-ms: 0 must be in (0, 1000] ms",
        ),
        (
            vec!["control", "--robot", "sim", "--watchdog-periods", "0"],
            "--watchdog-periods: 0 must be 1 to 1000",
        ),
        (
            vec!["control", "--robot", "sim", "--key", "/dev/null"],
            "--key authenticates a robot over udp://",
        ),
        (
            vec![
                "robot-sim",
                "--listen",
                "0.0.0.0",
                "--port",
                "0",
                "--duration",
                "1",
            ],
            "no key was given",
        ),
        (
            vec!["control", "--robot", "sim", "--duration", "nan"],
            "--duration: NaN must be in (0, 3600] s",
        ),
        (
            vec![
                "control",
                "--robot",
                "udp://127.0.0.1:9",
                "--duration",
                "0.5",
                "--no-realtime",
                "--out",
                "/tmp/redundancy-no-robot",
            ],
            "no valid state came from udp://127.0.0.1:9",
        ),
    ] {
        let (ok, _, err) = common::run(&args);
        assert!(!ok && err.contains(words), "{args:?}: {err}");
    }
}

#[test]
fn control_exits_with_the_status_that_says_why() {
    let bin = env!("CARGO_BIN_EXE_redundancy");
    let dir = std::env::temp_dir().join(format!("redundancy-exit-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    // Nobody there: robot lost (3), within the deadline.
    let t = std::time::Instant::now();
    let r = Command::new(bin)
        .args([
            "control",
            "--robot",
            "udp://127.0.0.1:9",
            "--duration",
            "0.5",
        ])
        .args(["--no-realtime", "--out", out])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(3), "{err}");
    assert!(
        err.contains("robot lost: no valid state came from udp://127.0.0.1:9"),
        "{err}"
    );
    assert!(
        t.elapsed().as_secs_f64() < 0.5 + 1.0 + 1.0,
        "{:?}",
        t.elapsed()
    );
    // A controller for another arm (the Panda's file against the iiwa7): refused (6), named.
    let port = "30971";
    let child = Command::new(bin)
        .args(["robot-sim", "--port", port, "--duration", "1"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(300));
    let panda = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/panda/panda.toml"
    );
    let url = format!("udp://127.0.0.1:{port}");
    let r = Command::new(bin)
        .args([
            "control",
            "--robot",
            &url,
            "--config",
            panda,
            "--duration",
            "1",
        ])
        .args(["--no-realtime", "--out", out])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(6), "{err}");
    assert!(
        err.contains("refused the session: the robot has")
            || err.contains("joint 0 (panda_joint1)"),
        "{err}"
    );
    // The robot-sim's --model is refused with a --config rather than ignored.
    let r = Command::new(bin)
        .args([
            "robot-sim",
            "--config",
            panda,
            "--model",
            "iiwa7",
            "--duration",
            "1",
        ])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("--model"));
    // A fault window after the end of the run is refused.
    let faults = dir.join("late.toml");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(&faults, "[[fault]]\nkind = \"drop\"\nstart_s = 5.0\n").unwrap();
    let r = Command::new(bin)
        .args([
            "robot-sim",
            "--faults",
            faults.to_str().unwrap(),
            "--duration",
            "1",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        !r.status.success() && err.contains("start_s = 5 is not inside the run of 1 s"),
        "{err}"
    );
    let mut child = child;
    let _ = child.kill();
    let _ = child.wait();
}
