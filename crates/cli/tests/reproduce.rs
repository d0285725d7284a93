//! `redundancy reproduce --quick` end to end: the files exist, parse, and hold every condition.

use serde_json::Value;
use std::process::Command;

#[test]
fn quick_reproduction_writes_every_file_and_condition() {
    let out = std::env::temp_dir().join(format!("redundancy-reproduce-{}", std::process::id()));
    let status = Command::new(env!("CARGO_BIN_EXE_redundancy"))
        .args([
            "reproduce",
            "--quick",
            "--plant",
            "ideal",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let csv = std::fs::read_to_string(out.join("conditions.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    // 60 conditions × 1 kept revolution per motion × 2 motions
    assert_eq!(rows.len(), 120, "{csv}");
    let mut seen = std::collections::BTreeSet::new();
    for r in &rows {
        assert_eq!(r[0], "ideal");
        assert!(r[9].parse::<f64>().unwrap().is_finite());
        seen.insert((r[2], r[3], r[4], r[5]));
    }
    assert_eq!(seen.len(), 60, "every condition of Table III");
    for w in ["0", "I", "M", "B", "K"] {
        assert!(seen.iter().any(|s| s.0 == w));
    }
    let stats: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("stats.json")).unwrap()).unwrap();
    let plant = &stats["plants"][0];
    assert_eq!(plant["plant"], "ideal");
    // 2 ANOVAs of 0 − I and 4 of I − W, with the design's degrees of freedom (n = 2 here)
    let anovas = plant["stats"]["anovas"].as_array().unwrap();
    assert_eq!(anovas.len(), 6);
    assert_eq!(anovas[0]["table"]["a"]["df"], 1);
    assert_eq!(anovas[0]["table"]["df_error"], 6);
    assert_eq!(plant["findings"].as_array().unwrap().len(), 7);
    assert_eq!(plant["natural_frequencies_hz"].as_array().unwrap().len(), 7);
    for f in ["anova.csv", "ttests.csv", "frequencies.csv"] {
        assert!(
            std::fs::read_to_string(out.join(f))
                .unwrap()
                .lines()
                .count()
                > 2,
            "{f}"
        );
    }
    for fig in [
        "fig3_trajectories_ideal",
        "fig4_normal_force_ideal",
        "fig5_rmse_unconstrained_ideal",
        "fig6_rmse_constrained_ideal",
        "fig7_diff_0_minus_I_ideal",
        "fig8_diff_I_minus_W_ideal",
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
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("QUICK RUN"));
    assert!(report.contains("## Verdicts"));
    assert!(report.contains("(fig3_trajectories_ideal.png)"));
    assert!(report.contains("--quick"), "the exact command");
}
