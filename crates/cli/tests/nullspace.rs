//! `redundancy nullspace-dimension --quick` as a user runs it.

mod common;
use common::run;

#[test]
fn the_quick_study_writes_its_table_report_and_figure() {
    let out = std::env::temp_dir().join(format!("redundancy-nullspace-{}", std::process::id()));
    let (ok, stdout, err) = run(&[
        "nullspace-dimension",
        "--quick",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(
        stdout.contains("planar, 2D task: superposition within 1.5 mm"),
        "{stdout}"
    );
    let mut r = csv::ReaderBuilder::new()
        .flexible(false)
        .from_path(out.join("nullspace.csv"))
        .unwrap();
    let head = r.headers().unwrap().clone();
    for col in [
        "nullspace_dim",
        "method",
        "task_rmse_mm",
        "joint_rmse_rad",
        "conflict_energy_j",
    ] {
        assert!(head.iter().any(|h| h == col), "{col}");
    }
    assert_eq!(r.records().count(), 48);
    let md = std::fs::read_to_string(out.join("nullspace.md")).unwrap();
    assert!(md.contains("## The answer") && md.contains("damped pinv RMSE"));
    let png = std::fs::read(out.join("fig_nullspace_dimension.png")).unwrap();
    assert!(u32::from_be_bytes([png[16], png[17], png[18], png[19]]) >= 1600);
    let (ok, _, err) = run(&["nullspace-dimension", "--poses", "0"]);
    assert!(!ok && err.contains("--poses"), "{err}");
}
