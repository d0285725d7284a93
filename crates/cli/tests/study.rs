//! `redundancy study`: a 2 × 3 × 2 grid, its shards merged byte for byte, its cells equal to the
//! sweep's, bad study files refused.

mod common;
use common::run;

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("redundancy-study-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

const FILE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/studies/weighting-by-speed.toml"
);

/// `study merge --out OUT SHARDS…`, the merged table's bytes.
fn merge(shards: &[String], out: &std::path::Path) -> Vec<u8> {
    let mut a = vec!["study", "merge", "--out", out.to_str().unwrap()];
    a.extend(shards.iter().map(String::as_str));
    let (ok, _, err) = run(&a);
    assert!(ok, "{err}");
    std::fs::read(out.join("study.csv")).unwrap()
}

#[test]
fn a_grid_runs_in_shards_that_merge_into_exactly_one_run() {
    let one = tmp("one");
    let (ok, out, err) = run(&["study", FILE, "--out", one.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.contains("12 of 12 trials"), "{out}");
    assert!(
        err.contains("no measure every trial has"),
        "no ANOVA over mixed measures: {err}"
    );
    let mut r = csv::ReaderBuilder::new()
        .flexible(false)
        .from_path(one.join("study.csv"))
        .unwrap();
    let head = r.headers().unwrap().clone();
    assert_eq!(&head[2], "condition.constrained");
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(rows.len(), 12 * 2, "12 trials × 2 kept revolutions");
    let trials: std::collections::BTreeSet<&str> = rows.iter().map(|x| x.get(0).unwrap()).collect();
    assert_eq!(trials.len(), 12);
    let mut dirs = Vec::new();
    for i in 0..3 {
        let d = tmp(&format!("shard{i}"));
        let (ok, _, err) = run(&[
            "study",
            FILE,
            "--shard",
            &format!("{i}/3"),
            "--out",
            d.to_str().unwrap(),
        ]);
        assert!(ok, "{err}");
        dirs.push(d);
    }
    let merged = tmp("merged");
    let names: Vec<String> = dirs
        .iter()
        .map(|d| d.to_str().unwrap().to_string())
        .collect();
    assert_eq!(
        merge(&names, &merged),
        std::fs::read(one.join("study.csv")).unwrap(),
        "byte for byte"
    );
    assert_eq!(
        std::fs::read(merged.join("study.json")).unwrap(),
        std::fs::read(one.join("study.json")).unwrap(),
        "study.json too: every summary back from the shards"
    );
    // Two shards of three do not make the study.
    let (ok, _, err) = run(&[
        "study",
        "merge",
        "--out",
        merged.to_str().unwrap(),
        &names[0],
        &names[1],
    ]);
    assert!(
        !ok && err.contains("the shards do not cover the grid: 4 of 12 trials missing"),
        "{err}"
    );
}

#[test]
fn a_study_cell_is_the_sweeps_cell_bit_for_bit() {
    let dir = tmp("cell");
    let file = dir.join("s.toml");
    std::fs::write(
        &file,
        "anova = []\n[condition]\nweighting = \"I\"\nnullspace = \"4d\"\ncontroller = \"fast\"\nconstrained = true\nplant = \"hardware\"\nseed = 1\n[factors]\n\"condition.weighting\" = [\"0\", \"M\"]\n",
    )
    .unwrap();
    let (ok, _, err) = run(&[
        "study",
        file.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let mut r = csv::Reader::from_path(dir.join("study.csv")).unwrap();
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    for w in ["0", "M"] {
        let c = hermus2021::experiment::crank::Condition {
            weighting: w.parse().unwrap(),
            nullspace: hermus2021::experiment::crank::Nullspace::FourD,
            controller: hermus2021::experiment::crank::ControllerKind::Fast,
            constrained: true,
            plant: sim::PlantKind::Hardware,
            seed: 1,
            replicate: 0,
        };
        let cfg = hermus2021::experiment::sweep::SweepConfig::new(vec![c.plant], 1);
        let want = hermus2021::experiment::crank::run_trial(
            &hermus2021::experiment::sweep::trial_config(&c, &cfg),
            &mut |_| {},
        )
        .unwrap()
        .summary
        .measures
        .periods
        .unwrap()
        .rmse;
        let got: Vec<f64> = rows
            .iter()
            .filter(|x| &x[2] == w)
            .map(|x| x[5].parse().unwrap())
            .collect();
        assert_eq!(got, want, "W = {w}");
    }
}

#[test]
fn bad_study_files_are_refused_naming_the_problem() {
    let dir = tmp("bad");
    let file = dir.join("s.toml");
    let base = "[condition]\nweighting = \"I\"\nnullspace = \"1d\"\ncontroller = \"fast\"\nconstrained = false\nplant = \"ideal\"\nseed = 1\n";
    for (extra, msg) in [
        (
            "[factors]\n\"robot.tool_lenght\" = [0.1]\n",
            "robot.tool_lenght: no such key",
        ),
        ("[factors]\n\"plant.coulomb\" = [-1.0]\n", "plant"),
        (
            "[factors]\n\"condition.weighting\" = [\"Z\"]\n",
            "unknown variant `Z`, expected one of `0`, `I`, `M`, `B`, `K`",
        ),
        ("[factors]\n\"condition.seed\" = \"5..2\"\n", "empty range"),
        ("[factors]\n\"condition.seed\" = []\n", "non-empty list"),
        (
            "anova = [\"condition.seed\"]\n[factors]\n\"condition.seed\" = \"1..2\"\n",
            "the ANOVA takes two",
        ),
        ("[factors]\n\"robot.tool_length\" = [\"long\"]\n", "robot"),
    ] {
        let text = if extra.starts_with("anova") {
            format!("{extra}{base}")
        } else {
            format!("{base}{extra}")
        };
        std::fs::write(&file, text).unwrap();
        let (ok, _, err) = run(&[
            "study",
            file.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert!(!ok && err.contains(msg), "{extra}: {err}");
    }
    let (ok, _, err) = run(&["study", FILE, "--shard", "3/3"]);
    assert!(!ok && err.contains("--shard"), "{err}");
}

const PANDA_STUDY: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/studies/panda-weighting.toml"
);

/// `study FILE --out DIR [extra]`, its stdout.
fn study(file: &str, out: &std::path::Path, extra: &[&str]) -> String {
    let mut a = vec!["study", file, "--out", out.to_str().unwrap()];
    a.extend_from_slice(extra);
    let (ok, stdout, err) = run(&a);
    assert!(ok, "{err}");
    stdout
}

#[test]
fn a_study_of_general_trials_on_a_urdf_arm_shards_merges_and_equals_run() {
    let one = tmp("panda-one");
    let out = study(PANDA_STUDY, &one, &[]);
    assert!(
        out.contains("12 of 12 trials") && out.contains("ANOVA of task_rmse_mm"),
        "{out}"
    );
    let mut r = csv::Reader::from_path(one.join("study.csv")).unwrap();
    let head = r.headers().unwrap().clone();
    assert_eq!(&head[2], "controller.projector.weighting");
    assert!(head.iter().any(|h| h == "conflict_energy_j"));
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    assert_eq!(rows.len(), 12, "one row per trial");
    assert!(one.join("study_environment_kind.png").exists());
    let names: Vec<String> = (0..3)
        .map(|i| {
            let d = tmp(&format!("panda-shard{i}"));
            study(PANDA_STUDY, &d, &["--shard", &format!("{i}/3")]);
            d.to_str().unwrap().to_string()
        })
        .collect();
    let merged = tmp("panda-merged");
    assert_eq!(
        merge(&names, &merged),
        std::fs::read(one.join("study.csv")).unwrap(),
        "byte for byte"
    );
    // The merge is the whole run's: study.json with its ANOVA, and the figures.
    for name in [
        "study.json",
        "study_environment_kind.png",
        "study_plant_kind.png",
    ] {
        assert_eq!(
            std::fs::read(merged.join(name)).unwrap(),
            std::fs::read(one.join(name)).unwrap(),
            "{name}"
        );
    }
    // A shard is validated before it is merged as data; the output cannot be an input.
    let json0 = names[0].clone() + "/study.json";
    let good = std::fs::read_to_string(&json0).unwrap();
    let refused = |forge: &dyn Fn(&mut serde_json::Value), out: &str, want: &str| {
        let mut v: serde_json::Value = serde_json::from_str(&good).unwrap();
        forge(&mut v);
        std::fs::write(&json0, serde_json::to_string(&v).unwrap()).unwrap();
        let csv = std::fs::read(names[0].clone() + "/study.csv").unwrap();
        let mut a = vec!["study", "merge", "--out", out];
        a.extend(names.iter().map(String::as_str));
        let (ok, _, err) = run(&a);
        assert!(!ok && err.contains(want), "{want}: {err}");
        assert_eq!(std::fs::read(names[0].clone() + "/study.csv").unwrap(), csv);
        std::fs::write(&json0, &good).unwrap();
    };
    let bad = "/tmp/redundancy-forged-merge";
    refused(
        &|v| v["trials"][0]["summary"]["task_rmse_m"] = (-1e9).into(),
        bad,
        "trial 0: task_rmse_mm = -1000000000000: not a value a trial gives",
    );
    refused(
        &|v| v["trials"][0]["summary"] = serde_json::Value::Null,
        bad,
        "trial 0: summary = null, error = null",
    );
    refused(
        &|v| v["trials"][0]["summary"]["conflict_energy_j"] = "NaN".into(),
        bad,
        "trial 0:",
    );
    refused(
        &|v| v["trials"][0]["summary"]["task_rmse_mm"] = 1.0.into(),
        bad,
        "trial 0: not the study's schema: summary",
    );
    refused(&|_| {}, &names[0], "is its input shard");
    // A shard of another study is refused.
    let json = names[1].clone() + "/study.json";
    let text = std::fs::read_to_string(&json).unwrap();
    std::fs::write(&json, text.replacen("replicates = 1", "replicates = 2", 1)).unwrap();
    let mut a = vec!["study", "merge", "--out", "/tmp/redundancy-bad-merge"];
    a.extend(names.iter().map(String::as_str));
    let (ok, _, err) = run(&a);
    assert!(!ok && err.contains("a shard of another study"), "{err}");
    // Trial 0 (W = 0, free, ideal) is `run` of the same configuration.
    let cfg = one.join("trial0.toml");
    let urdf = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/panda/panda.urdf"
    );
    std::fs::write(
        &cfg,
        format!("duration = 3.0\n[robot]\nmodel = \"{urdf}\"\nhome_deg = [0.0, -45.0, 0.0, -135.0, 0.0, 90.0, 45.0]\n[environment]\nkind = \"free\"\n[plant]\nkind = \"ideal\"\n"),
    )
    .unwrap();
    let (ok, stdout, err) = run(&[
        "run",
        "--json",
        "--config",
        cfg.to_str().unwrap(),
        "--weighting",
        "0",
        "--out",
        one.join("run").to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(&rows[0][2], "0");
    assert_eq!(&rows[0][3], "free");
    assert_eq!(&rows[0][4], "ideal");
    let got: f64 = rows[0][6].parse().unwrap();
    assert_eq!(got, v["task_rmse_m"].as_f64().unwrap() * 1e3, "bit for bit");
}

#[test]
fn the_reproduction_is_one_study_file() {
    // The grid reproduce runs is studies/hermus2021.toml: 60 conditions × (1 ideal + 2
    // hardware repetitions), the ideal plant's second repetition left out (deterministic).
    let (ok, out, err) = run(&[
        "study",
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../studies/hermus2021.toml"),
        "--list",
    ]);
    assert!(ok, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 1 + 180, "{}", lines[0]);
    assert_eq!(lines.iter().filter(|l| l.contains(",ideal,")).count(), 60);
    assert_eq!(
        hermus2021::experiment::study::REPRODUCTION,
        std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../studies/hermus2021.toml"
        ))
        .unwrap()
    );
}

/// The links of an index page.
fn links(index: &std::path::Path) -> Vec<String> {
    let text = std::fs::read_to_string(index).unwrap();
    text.split("href=\"")
        .skip(1)
        .map(|x| x[..x.find('"').unwrap()].to_string())
        .collect()
}

#[test]
fn html_writes_every_trials_page_and_their_index_and_changes_nothing_else() {
    let plain = tmp("html-plain");
    study(PANDA_STUDY, &plain, &[]);
    let one = tmp("html-one");
    // A page of an earlier run in the same place is not kept (nor linked).
    std::fs::create_dir_all(one.join("replays")).unwrap();
    std::fs::write(one.join("replays/trial-00099.html"), "stale").unwrap();
    let out = study(PANDA_STUDY, &one, &["--html"]);
    assert!(!one.join("replays/trial-00099.html").exists());
    assert!(out.contains("replays/index.html"), "{out}");
    for name in ["study.csv", "study.json", "study_plant_kind.png"] {
        assert_eq!(
            std::fs::read(one.join(name)).unwrap(),
            std::fs::read(plain.join(name)).unwrap(),
            "{name}"
        );
    }
    assert!(!plain.join("replays").exists());
    let dir = one.join("replays");
    let hrefs = links(&dir.join("index.html"));
    let want: Vec<String> = (0..12).map(|i| format!("trial-{i:05}.html")).collect();
    assert_eq!(hrefs, want, "one link per trial, in the table's order");
    let page = std::fs::read_to_string(dir.join(&want[0])).unwrap();
    assert!(
        page.contains("<script src=\"replay.js\""),
        "the shared script"
    );
    assert!(
        page.len() < 300_000,
        "no copy of the libraries: {} bytes",
        page.len()
    );
    assert!(std::fs::read(dir.join("replay.js")).unwrap().len() > 100_000);
    assert!(
        page.contains("Trial 0 (replicate 0): controller.projector.weighting = 0, environment.kind = free, plant.kind = ideal"),
        "titled by its levels"
    );
    // The trial's data, once, in the directory's data file the page loads.
    assert!(page.contains("<script src=\"data/trial-00000-0.js\">"));
    let data = std::fs::read_to_string(dir.join("data/trial-00000-0.js")).unwrap();
    assert!(data.contains("\"shapes\":[{"), "the URDF's cylinders");
    assert_eq!(std::fs::read_dir(dir.join("data")).unwrap().count(), 12);
    // Shards with pages merge into the same pages and index.
    let names: Vec<String> = (0..2)
        .map(|i| {
            let d = tmp(&format!("html-shard{i}"));
            study(PANDA_STUDY, &d, &["--shard", &format!("{i}/2"), "--html"]);
            d.to_str().unwrap().to_string()
        })
        .collect();
    let merged = tmp("html-merged");
    merge(&names, &merged);
    let data: Vec<String> = (0..12).map(|i| format!("data/trial-{i:05}-0.js")).collect();
    for f in want
        .iter()
        .chain(&data)
        .map(String::as_str)
        .chain(["index.html", "replay.js"])
    {
        assert_eq!(
            std::fs::read(merged.join("replays").join(f)).unwrap(),
            std::fs::read(dir.join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn a_trial_file_is_a_one_point_study_that_equals_run() {
    let dir = std::env::temp_dir().join(format!("redundancy-one-point-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (ok, crank, err) = run(&[
        "run",
        "--plant",
        "ideal",
        "--controller",
        "fast",
        "--print-config",
    ]);
    assert!(ok, "{err}");
    // The Panda's file as written, its URDF named where it is.
    let examples = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/panda");
    let panda = std::fs::read_to_string(format!("{examples}/panda.toml"))
        .unwrap()
        .replace("\"panda.urdf\"", &format!("\"{examples}/panda.urdf\""));
    for (name, text) in [("crank", crank), ("panda", panda)] {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, &text).unwrap();
        // The file unchanged under [trial]: its top-level keys, then its tables as [trial.…].
        let mut study = String::from("replicates = 1\nanova = []\n[trial]\n");
        for line in text.lines() {
            match line.strip_prefix('[') {
                Some(rest) => study.push_str(&format!("[trial.{rest}\n")),
                None => study.push_str(&format!("{line}\n")),
            }
        }
        study.push_str("[factors]\n\"seed\" = [1]\n");
        let study_file = dir.join(format!("{name}-study.toml"));
        std::fs::write(&study_file, study).unwrap();
        let out = dir.join(format!("{name}-study"));
        let (ok, _, err) = run(&[
            "study",
            study_file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(ok, "{name}: {err}");
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("study.json")).unwrap())
                .unwrap();
        let (ok, stdout, err) = run(&[
            "run",
            "--config",
            file.to_str().unwrap(),
            "--json",
            "--out",
            dir.join(format!("{name}-run")).to_str().unwrap(),
        ]);
        assert!(ok, "{name}: {err}");
        let mut from_run: serde_json::Value = serde_json::from_str(&stdout).unwrap();
        from_run.as_object_mut().unwrap().remove("error");
        assert_eq!(json["trials"][0]["summary"], from_run, "{name}");
        if name == "crank" {
            assert_eq!(from_run["periods"]["rmse"].as_array().unwrap().len(), 4);
        }
    }
}

#[test]
fn the_limit_avoidance_study_shows_time_at_the_stops_saved() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/studies/limit-avoidance.toml"
    );
    let d = tmp("avoid");
    let out = study(file, &d, &[]);
    assert!(out.contains("24 of 24 trials"), "{out}");
    let mut r = csv::Reader::from_path(d.join("study.csv")).unwrap();
    let head = r.headers().unwrap().clone();
    let col = |name: &str| head.iter().position(|h| h == name).unwrap();
    let (zone, w, at) = (
        col("controller.limit_avoidance.zone"),
        col("controller.projector.weighting"),
        col("time_at_limits_s"),
    );
    for row in r.records().map(|x| x.unwrap()) {
        let t: f64 = row[at].parse().unwrap();
        match &row[zone] {
            // Off, the elbow rests on its stop for a second or more under every W.
            "0.0" => assert!(t > 0.5, "{row:?}"),
            // A zone of a fifth of the range keeps it off under every W.
            "0.2" => assert_eq!(t, 0.0, "{row:?}"),
            _ if &row[w] == "M" => assert!(t < 1.2, "{row:?}"),
            _ => {}
        }
    }
    assert!(d.join("study_controller_limit_avoidance_zone.png").exists());
}
