//! The calibration to the paper's F statistics: its criterion, one evaluation on the
//! simulated plant, and its report. The fitting machinery itself is tested on synthetic
//! models with known parameters in `crates/study/tests/fit.rs`.

use hermus2021::analysis::calibration::*;

#[test]
fn the_criterion_follows_the_papers_numbers() {
    assert_eq!(PAPER_F.len(), 16);
    let values = PAPER_F
        .iter()
        .filter(|p| matches!(p.reported, Reported::Value(_)))
        .count();
    assert_eq!(values, 12, "the twelve F values of §III-E");
    // Critical values of F at 5 % (tables: F(1,18) 4.41, F(2,27) 3.35, F(4,27) 2.73).
    for (df, crit) in [((1, 18), 4.414), ((2, 27), 3.354), ((4, 27), 2.728)] {
        let p = PAPER_F.iter().find(|p| p.df == df).unwrap();
        assert!(
            (p.critical() - crit).abs() < 2e-3,
            "{df:?}: {}",
            p.critical()
        );
    }
    let v = &PAPER_F[0];
    assert_eq!(v.reported, Reported::Value(8148.94));
    assert!((v.residual(8148.94)).abs() < 1e-12);
    assert!((v.residual(2.0 * 8148.94) - std::f64::consts::LN_2).abs() < 1e-12);
    assert!(
        v.residual(0.0).is_finite(),
        "a vanishing effect is floored, not -inf"
    );
    let ns = PAPER_F
        .iter()
        .find(|p| p.reported == Reported::NotSignificant)
        .unwrap();
    assert_eq!(ns.residual(0.5 * ns.critical()), 0.0);
    assert!((ns.residual(2.0 * ns.critical()) - std::f64::consts::LN_2).abs() < 1e-12);
    assert!(
        v.label().contains("nullspace dimension, F(1, 18)"),
        "{}",
        v.label()
    );
}

#[test]
fn a_larger_disturbance_lowers_the_gap_fs() {
    // One evaluation at the defaults and at 4 × the slow disturbance (quick protocol): every
    // F is there, and the 0 − I Fs fall as the within-cell spread grows.
    let x0: Vec<f64> = KNOBS.iter().map(|k| k.default).collect();
    let mut x1 = x0.clone();
    x1[0] *= 4.0;
    let out = evaluate(&KNOBS, &[x0, x1], 1, true, &|| {});
    assert_eq!(out.len(), 2);
    for (fs, failed) in &out {
        assert!(failed.is_empty(), "{failed:?}");
        assert_eq!(fs.len(), 16);
        assert!(
            fs.iter()
                .all(|f| f.is_some_and(|f| f.is_finite() && f >= 0.0)),
            "{fs:?}"
        );
        assert!(residuals(fs).is_some());
    }
    let gap = |i: usize| {
        PAPER_F
            .iter()
            .enumerate()
            .filter(|(_, p)| p.anova.contains("0 − I"))
            .map(|(j, _)| out[i].0[j].unwrap().ln())
            .sum::<f64>()
    };
    assert!(
        gap(1) < gap(0) - 1.0,
        "ln F summed: {} → {}",
        gap(0),
        gap(1)
    );
}

#[test]
fn the_report_names_each_f_and_those_not_reached() {
    let n = KNOBS.len();
    let f_fitted: Vec<Option<f64>> = PAPER_F
        .iter()
        .enumerate()
        .map(|(i, p)| match p.reported {
            // The first F at 10 × the paper's, the rest exact.
            Reported::Value(v) => Some(if i == 0 { 10.0 * v } else { v }),
            Reported::NotSignificant => Some(0.5 * p.critical()),
        })
        .collect();
    let c = Calibration {
        knobs: KNOBS.to_vec(),
        fitted: KNOBS.iter().map(|k| k.default).collect(),
        se_log: vec![Some(0.1); n],
        at_bound: vec![false; n],
        f_default: f_fitted.clone(),
        f_fitted,
        sensitivity: vec![vec![0.0, 0.0, 0.5, -1.5]; 16],
        cost: (1.0, 0.5),
        sweeps: 3,
        stop: "the iteration limit",
        failures: Vec::new(),
        findings: Vec::new(),
        post_hoc: vec![PostHoc {
            test: "I − B, unconstrained, fast, 4D vs 0".into(),
            paper: true,
            default: Some(false),
            fitted: Some(true),
        }],
    };
    let mut w = String::new();
    hermus2021::outputs::calibration_report::section(&mut w, &c, &[]);
    assert_eq!(
        w.lines().filter(|l| l.starts_with("| RMSE ")).count(),
        16,
        "{w}"
    );
    assert!(
        w.contains("**1 F(s) the fitted plant does not reach**"),
        "{w}"
    );
    assert!(w.contains("10.0× the paper's"), "{w}");
    // The post-hoc tests named as the analysis names them, 24 of them.
    let tests = post_hoc_tests();
    assert_eq!(tests.len(), 24);
    assert_eq!(tests.iter().filter(|t| t.1).count(), 6, "{tests:?}");
    assert!(tests.contains(&("I − B, unconstrained, fast, 4D vs 0".to_string(), true)));
    assert!(
        w.contains(&format!("most sensitive to {} (-1.50)", KNOBS[3].name)),
        "{w}"
    );
    let dir = std::env::temp_dir().join(format!("calibration-csv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    write_csv(&dir, &c).unwrap();
    let f = std::fs::read_to_string(dir.join("calibration_f.csv")).unwrap();
    assert_eq!(f.lines().count(), 17);
    assert_eq!(
        f.lines().filter(|l| l.ends_with(",false")).count(),
        1,
        "{f}"
    );
    let p = std::fs::read_to_string(dir.join("calibration_parameters.csv")).unwrap();
    assert_eq!(p.lines().count(), 1 + n);
    std::fs::remove_dir_all(&dir).unwrap();
}
