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

#[test]
fn a_grid_runs_in_shards_that_merge_into_exactly_one_run() {
    let one = tmp("one");
    let (ok, out, err) = run(&["study", FILE, "--out", one.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.contains("12 of 12 trials"), "{out}");
    assert!(
        err.contains("mix position"),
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
    let mut a = vec!["study", "merge", "--out", merged.to_str().unwrap()];
    let names: Vec<String> = dirs
        .iter()
        .map(|d| d.to_str().unwrap().to_string())
        .collect();
    a.extend(names.iter().map(String::as_str));
    let (ok, _, err) = run(&a);
    assert!(ok, "{err}");
    assert_eq!(
        std::fs::read(merged.join("study.csv")).unwrap(),
        std::fs::read(one.join("study.csv")).unwrap(),
        "byte for byte"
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
    assert!(!ok && err.contains("exactly once"), "{err}");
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
        let c = hermus2021::crank::Condition {
            weighting: w.parse().unwrap(),
            nullspace: hermus2021::crank::Nullspace::FourD,
            controller: hermus2021::crank::ControllerKind::Fast,
            constrained: true,
            plant: sim::PlantKind::Hardware,
            seed: 1,
            replicate: 0,
        };
        let cfg = hermus2021::sweep::SweepConfig::new(vec![c.plant], 1);
        let want =
            hermus2021::crank::run_trial(&hermus2021::sweep::trial_config(&c, &cfg), &mut |_| {})
                .unwrap()
                .summary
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
