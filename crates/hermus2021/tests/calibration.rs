//! The calibration to the paper's F statistics: its criterion, one evaluation on the
//! simulated plant, and its report. The fitting machinery itself is tested on synthetic
//! models with known parameters in `crates/study/tests/fit.rs`.

use hermus2021::analysis::calibration::*;

mod common;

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
    assert!(ns.reached(0.5 * ns.critical()) && !ns.reached(1.2 * ns.critical()));
    assert!(v.reached(1.9 * 8148.94) && !v.reached(2.1 * 8148.94) && !v.reached(0.45 * 8148.94));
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
        assert!(residuals(&PAPER_F, fs).is_some());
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
            // The first F at 10 × the paper's, the rest exact; the first effect the paper
            // calls not significant (index 6) significant here.
            Reported::Value(v) => Some(if i == 0 { 10.0 * v } else { v }),
            Reported::NotSignificant if i == 6 => Some(2.0 * p.critical()),
            Reported::NotSignificant => Some(0.5 * p.critical()),
        })
        .collect();
    let c = Calibration {
        targets: PAPER_F.to_vec(),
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
        w.contains("**2 F(s) the fitted plant does not reach**"),
        "{w}"
    );
    assert!(
        w.contains("F = 6.71, significant (F_crit 3.35) where the paper found no effect"),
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
        2,
        "{f}"
    );
    let p = std::fs::read_to_string(dir.join("calibration_parameters.csv")).unwrap();
    assert_eq!(p.lines().count(), 1 + n);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A synthetic plant: each cell's four revolutions are a mean set by its factors plus noise
/// σ z, z drawn once per `seed` (common random numbers, as the simulator's seeds). `e` scales
/// every weighting effect. θ = (σ, e).
fn synthetic_table(sigma: f64, e: f64, seed: u64) -> hermus2021::outputs::table::Table {
    use hermus2021::experiment::crank::Weighting;
    use hermus2021::experiment::sweep::{CONTROLLERS, NULLSPACES, WEIGHTINGS};
    use hermus2021::outputs::table::{Cell, Key, Table};
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut normal = move || {
        let (u1, u2): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random::<f64>());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    };
    let mut t = Table::default();
    for k in [false, true] {
        for (ci, &c) in CONTROLLERS.iter().enumerate() {
            for (ni, &n) in NULLSPACES.iter().enumerate() {
                for (wi, &w) in WEIGHTINGS.iter().enumerate() {
                    let base = 1.0 + 0.1 * ci as f64;
                    let mu = match w {
                        Weighting::Zero => base + [4.0, 1.0][ni] * [1.0, 1.6, 0.3][ci],
                        Weighting::Identity => base,
                        _ => {
                            base - e
                                * [0.0, 0.0, 1.0, 0.4, 0.2][wi]
                                * [1.0, 2.5, 0.5][ci]
                                * [0.5, 1.0][ni]
                        }
                    };
                    let revolutions: Vec<f64> = (0..4).map(|_| mu + sigma * normal()).collect();
                    let mean = revolutions.iter().sum::<f64>() / 4.0;
                    t.insert(
                        Key::new(w, n, c, k),
                        Cell {
                            revolutions,
                            trials: vec![mean],
                            ..Cell::default()
                        },
                    );
                }
            }
        }
    }
    t
}

fn synthetic_fs(targets: &[PaperF], sigma: f64, e: f64, seed: u64) -> Vec<Option<f64>> {
    use hermus2021::analysis::statistics::{analyse, Design};
    simulated(
        targets,
        &analyse(&synthetic_table(sigma, e, seed), Design::Revolutions),
    )
}

#[test]
fn the_fit_recovers_a_synthetic_plants_parameters_within_its_uncertainty() {
    // The "experiment": the synthetic plant at θ* = (0.05, 0.3) with its own noise draws;
    // the fit's model draws other noise (seed 2), as the simulation's seeds are not the
    // robot's. Every F of the experiment is a target.
    let truth = [0.05, 0.3];
    let experiment = synthetic_fs(&PAPER_F, truth[0], truth[1], 1);
    let targets: Vec<PaperF> = PAPER_F
        .iter()
        .zip(&experiment)
        .map(|(p, f)| PaperF {
            reported: Reported::Value(f.unwrap()),
            ..*p
        })
        .collect();
    let knobs = [
        Knob::new("noise", 0.1, 0.001, 10.0, |_, _| {}),
        Knob::new("weighting effect", 1.0, 0.01, 10.0, |_, _| {}),
    ];
    let mut asked = 0;
    let mut evaluate = |xs: &[Vec<f64>]| {
        asked += xs.len();
        xs.iter()
            .map(|x| (synthetic_fs(&targets, x[0], x[1], 2), Vec::new()))
            .collect()
    };
    let opts = study::fit::Options {
        step: 0.05,
        max_iterations: 30,
        rel_tolerance: 1e-6,
        ..options()
    };
    let c = fit(&knobs, &targets, &mut evaluate, &opts).unwrap();
    eprintln!(
        "fitted {:?}, se(ln) {:?}, cost {:?}, {} sweeps",
        c.fitted, c.se_log, c.cost, c.sweeps
    );
    assert_eq!(c.sweeps, asked, "each point evaluated once");
    assert!(c.cost.1 < c.cost.0, "{:?}", c.cost);
    for (j, t) in truth.iter().enumerate() {
        let se = c.se_log[j].expect("both knobs move the Fs");
        assert!(se > 0.0 && se < 0.5, "knob {j}: se {se}");
        let off = (c.fitted[j].ln() - t.ln()).abs();
        assert!(
            off < 3.0 * se,
            "knob {j}: fitted {} vs {t} (ln off {off}, se {se})",
            c.fitted[j]
        );
        assert!(!c.at_bound[j]);
    }
}

/// A knob's default is the plant's: the fit starts from the reproduction's own trials, and a
/// changed plant default cannot leave a knob starting somewhere else. Each knob moved alone
/// changes every trial.
#[test]
fn every_knob_starts_at_the_plants_default_and_moves_it() {
    let base = common::sweep_configs(sim::PlantKind::Hardware, None);
    let x0: Vec<f64> = KNOBS.iter().map(|k| k.default).collect();
    assert_eq!(
        common::sweep_configs(sim::PlantKind::Hardware, Some(apply(&KNOBS, &x0))),
        base
    );
    for i in 0..KNOBS.len() {
        let mut x = x0.clone();
        x[i] *= 2.0;
        let moved = common::sweep_configs(sim::PlantKind::Hardware, Some(apply(&KNOBS, &x)));
        for (b, m) in base.iter().zip(&moved) {
            assert!(
                b != m,
                "{} at twice its default changes nothing",
                KNOBS[i].name
            );
        }
    }
}
