//! `redundancy reproduce --quick` end to end: the files exist, every CSV parses with its
//! header's column count and units in the names, the report shows per finding the paper's
//! quote, the rule, the numbers, the margins and the verdicts of both plants.

use serde_json::Value;
mod common;
use common::run;

#[test]
fn quick_reproduction_writes_every_file_and_condition() {
    let out = std::env::temp_dir().join(format!("redundancy-reproduce-{}", std::process::id()));
    let (ok, stdout, err) = run(&[
        "reproduce",
        "--quick",
        "--replicates",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("ideal:") && stdout.contains("hardware:"),
        "{stdout}"
    );
    // Every CSV: strict parse, every row as long as the header.
    for f in [
        "conditions.csv",
        "anova.csv",
        "ttests.csv",
        "frequencies.csv",
        "findings.csv",
    ] {
        let mut r = csv::ReaderBuilder::new()
            .flexible(false)
            .from_path(out.join(f))
            .unwrap();
        let n = r.headers().unwrap().len();
        let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
        assert!(!rows.is_empty(), "{f}");
        assert!(rows.iter().all(|x| x.len() == n), "{f}");
    }
    let mut r = csv::Reader::from_path(out.join("conditions.csv")).unwrap();
    let head = r.headers().unwrap().clone();
    for col in [
        "rmse_position_mm",
        "rmse_force_n",
        "min_normal_force_n",
        "replicate",
    ] {
        assert!(head.iter().any(|h| h == col), "{col}");
    }
    let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
    // ideal: 60 trials; hardware: 60 × 2; one kept revolution per motion, two motions.
    assert_eq!(rows.len(), (60 + 120) * 2);
    let mut seen = std::collections::BTreeSet::new();
    for x in &rows {
        let v = if &x[4] == "true" { &x[9] } else { &x[8] };
        assert!(v.parse::<f64>().unwrap().is_finite());
        seen.insert((
            x[0].to_string(),
            x[1].to_string(),
            x[2].to_string(),
            x[3].to_string(),
            x[4].to_string(),
            x[6].to_string(),
        ));
    }
    assert_eq!(
        seen.len(),
        180,
        "every condition of Table III, every repetition"
    );
    let stats: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("stats.json")).unwrap()).unwrap();
    let ideal = &stats["plants"][0];
    assert_eq!(ideal["plant"], "ideal");
    assert_eq!(
        ideal["statistics"].as_array().unwrap().len(),
        0,
        "no ANOVA on a deterministic plant"
    );
    assert_eq!(ideal["findings"].as_array().unwrap().len(), 8);
    let hw = &stats["plants"][1];
    let designs = hw["statistics"].as_array().unwrap();
    assert_eq!(designs.len(), 2, "revolutions and trials");
    // The paper's design with n = 2 revolutions here: F(1, 6); between trials n = 2 too.
    for d in designs {
        let a = &d["anovas"][0]["table"];
        assert_eq!(a["a"]["df"], 1);
        assert_eq!(a["df_error"], 6);
        assert!(a["a"]["partial_eta_squared"].as_f64().unwrap() > 0.0);
    }
    assert_eq!(
        stats["appendix_a"].as_array().unwrap().len(),
        2,
        "both models"
    );
    for fig in [
        "fig3_standard_unconstrained_ideal",
        "fig4_standard_constrained_hardware",
        "fig5_fast_ideal",
        "fig6_low_stiffness_hardware",
        "fig7_rmse_0_minus_I_ideal",
        "fig8_rmse_I_minus_W_hardware",
        "fig9_planar_3r",
    ] {
        for ext in ["svg", "png"] {
            let p = out.join(format!("{fig}.{ext}"));
            assert!(
                std::fs::metadata(&p)
                    .map(|m| m.len() > 1000)
                    .unwrap_or(false),
                "{}",
                p.display()
            );
        }
        let png = std::fs::read(out.join(format!("{fig}.png"))).unwrap();
        let width = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
        assert!(width >= 1600, "{fig}: {width} px");
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("QUICK RUN"));
    assert!(report.contains("## Verdicts"));
    // How each plant was integrated, as its trials ran.
    assert!(report.contains(
        "ideal plant the Rosenbrock-W method ROS34PW2 (linearly implicit in the handle's coupling and the joints' friction), tolerance 1e-4, steps of at most 5 ms; hardware-like plant Dormand–Prince 5(4), tolerance 3e-5, steps of at most 2.5 ms"
    ));
    assert!(report.contains("| # | finding | ideal | hardware |"));
    assert!(
        report.contains("> “The disruption of the task was sufficient"),
        "the paper's quote"
    );
    assert!(report.contains("Rule: the smallest normal force"));
    assert!(
        report.contains("| margin |")
            && report.contains("paper's number")
            && report.contains("**ours**")
    );
    assert!(report.contains("No ANOVA or t test: this plant is deterministic"));
    assert!(report.contains("(fig4_standard_constrained_hardware.png)"));
    assert!(
        report.contains("| `fig5_fast_ideal.png` | Fig. 5 |"),
        "file-to-figure table"
    );
    assert!(
        report.contains("iiwa7-explicit at q₀"),
        "Appendix A for both models"
    );
    assert!(report.contains("--quick"), "the exact command");
}

#[test]
fn bad_options_are_refused_at_once() {
    let (ok, _, err) = run(&["reproduce", "--jobs", "100000"]);
    assert!(
        !ok && err.contains("--jobs: 100000 is more than the limit of 256"),
        "{err}"
    );
    let (ok, _, err) = run(&["reproduce", "--replicates", "0"]);
    assert!(!ok && err.contains("--replicates"), "{err}");
    let (ok, _, err) = run(&["reproduce", "--plant", "real"]);
    assert!(!ok && err.contains("--plant"), "{err}");
}

#[test]
fn a_closed_stdout_ends_quietly() {
    use std::io::Read;
    for _ in 0..8 {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_redundancy"))
            .args(["torque"])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let mut first = [0u8; 1];
        child
            .stdout
            .as_mut()
            .unwrap()
            .read_exact(&mut first)
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{err}");
        use std::os::unix::process::ExitStatusExt;
        assert!(
            out.status.success() || out.status.signal() == Some(13),
            "{:?}",
            out.status
        );
    }
}

#[test]
fn html_writes_the_replays_the_report_links_and_changes_no_result() {
    let base =
        std::env::temp_dir().join(format!("redundancy-reproduce-html-{}", std::process::id()));
    let dirs = [base.join("plain"), base.join("html")];
    for (d, html) in dirs.iter().zip([false, true]) {
        let mut a = vec![
            "reproduce",
            "--quick",
            "--plant",
            "ideal",
            "--out",
            d.to_str().unwrap(),
        ];
        if html {
            a.push("--html");
        }
        let (ok, _, err) = run(&a);
        assert!(ok, "{err}");
    }
    // The figures draw series the pages record more finely: they are the same.
    for f in [
        "conditions.csv",
        "findings.csv",
        "stats.json",
        "frequencies.csv",
        "fig3_standard_unconstrained_ideal.png",
        "fig4_standard_constrained_ideal.png",
        "fig5_fast_ideal.png",
    ] {
        assert_eq!(
            std::fs::read(dirs[0].join(f)).unwrap(),
            std::fs::read(dirs[1].join(f)).unwrap(),
            "{f}"
        );
    }
    assert!(!dirs[0].join("replays").exists());
    let plain = std::fs::read_to_string(dirs[0].join("report.md")).unwrap();
    assert!(!plain.contains("](replays/") && plain.contains("replays: not written"));
    let report = std::fs::read_to_string(dirs[1].join("report.md")).unwrap();
    let linked: std::collections::BTreeSet<&str> = report
        .split("](replays/")
        .skip(1)
        .map(|x| &x[..x.find(')').unwrap()])
        .collect();
    // Findings 1–6 link their cells' comparisons (finding 7 needs both plants).
    assert!(linked.len() >= 12, "{linked:?}");
    for f in &linked {
        assert!(dirs[1].join("replays").join(f).exists(), "{f}");
    }
    assert!(report.contains(
        "[ideal, 1D standard constrained](replays/compare-ideal-1d-standard-constrained.html)"
    ));
    // A comparison page loads its three trials' data files, each written once beside it.
    let page =
        std::fs::read_to_string(dirs[1].join("replays/compare-ideal-1d-standard-constrained.html"))
            .unwrap();
    let sources: Vec<&str> = page
        .split("<script src=\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .filter(|s| s.starts_with("data/"))
        .collect();
    assert_eq!(sources.len(), 3, "{sources:?}");
    let shown: String = sources
        .iter()
        .map(|s| std::fs::read_to_string(dirs[1].join("replays").join(s)).unwrap())
        .collect();
    for w in [
        "W = 0 (ideal plant)",
        "W = I (ideal plant)",
        "W = M (ideal plant)",
    ] {
        assert!(shown.contains(w), "{w}");
    }
    let files = std::fs::read_dir(dirs[1].join("replays/data"))
        .unwrap()
        .count();
    assert_eq!(
        files, 60,
        "one data file a trial, shared by the pages that show it"
    );
    // Every trial has its page, linked from the index.
    let index = std::fs::read_to_string(dirs[1].join("replays/index.html")).unwrap();
    let trials = index.matches("href=\"trial-").count();
    assert_eq!(trials, 60);
    let _ = std::fs::remove_dir_all(&base);
}
