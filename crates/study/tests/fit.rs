//! Levenberg–Marquardt on synthetic models whose parameters are known.

use study::fit::{levenberg_marquardt, Options};

/// F-like statistics of a synthetic plant: effects over a within-cell variance, in logs.
/// θ = (noise, friction, model error) = e^u.
fn log_f(u: &[f64]) -> Vec<f64> {
    let t: Vec<f64> = u.iter().map(|x| x.exp()).collect();
    let within = t[0] * t[0] + 0.3 * t[1] * t[1];
    let effects = [
        9.0,
        4.0 + t[2],
        1.0 + 2.0 * t[1] * t[2],
        0.5 + t[2] * t[2],
        3.0 * t[1],
        2.0 + 0.5 * t[1] + t[2],
        0.2 + t[0],
    ];
    effects.iter().map(|e| (e / within).ln()).collect()
}

fn fit_to(target: &[f64], u0: &[f64]) -> study::fit::Fit {
    let mut calls = 0;
    let mut model = |batch: &[Vec<f64>]| {
        calls += 1;
        batch
            .iter()
            .map(|u| Some(log_f(u).iter().zip(target).map(|(a, b)| a - b).collect()))
            .collect()
    };
    let fit = levenberg_marquardt(
        &mut model,
        u0,
        &[-5.0; 3],
        &[5.0; 3],
        &Options {
            step: 1e-4,
            max_iterations: 50,
            rel_tolerance: 1e-12,
            ..Options::default()
        },
    )
    .unwrap();
    assert!(calls >= 2);
    fit
}

#[test]
fn recovers_known_parameters_from_exact_statistics() {
    let truth = [-0.7, 0.4, 1.1];
    let fit = fit_to(&log_f(&truth), &[0.0; 3]);
    for (a, b) in fit.u.iter().zip(truth) {
        assert!(
            (a - b).abs() < 1e-4,
            "{:?} vs {truth:?} ({})",
            fit.u,
            fit.stop
        );
    }
    assert!(fit.cost < 1e-10);
    assert!(
        fit.history.windows(2).all(|w| w[1] <= w[0]),
        "{:?}",
        fit.history
    );
}

#[test]
fn recovers_them_within_the_stated_uncertainty_from_noisy_statistics() {
    // Each statistic off by a fixed few per cent, as a finite experiment's would be.
    let truth = [-0.7, 0.4, 1.1];
    let noise = [0.04, -0.03, 0.05, -0.02, 0.03, -0.05, 0.01];
    let target: Vec<f64> = log_f(&truth)
        .iter()
        .zip(noise)
        .map(|(a, e)| a + e)
        .collect();
    let fit = fit_to(&target, &[0.0; 3]);
    for (j, t) in truth.iter().enumerate() {
        let se = fit.se[j].expect("identified");
        assert!(se > 0.0 && se < 0.5, "se {se}");
        let off = (fit.u[j] - t).abs();
        assert!(
            off < 3.0 * se,
            "parameter {j}: {} vs {t} (se {se})",
            fit.u[j]
        );
    }
    // The misfit is the noise's size, not more.
    let rms = (2.0 * fit.cost / 7.0).sqrt();
    assert!(rms < 0.05, "rms residual {rms}");
}

#[test]
fn a_parameter_that_moves_nothing_has_no_standard_error() {
    let target = log_f(&[0.0, 0.0, 0.0]);
    let model = |batch: &[Vec<f64>]| {
        batch
            .iter()
            .map(|u| {
                let v = log_f(&[u[0], 0.0, u[1]]);
                Some(v.iter().zip(&target).map(|(a, b)| a - b).collect())
            })
            .collect()
    };
    // Three parameters, the model reads two: the third (index 2 of u) is u[2], unread.
    let mut wrapped = |batch: &[Vec<f64>]| {
        let inner: Vec<Vec<f64>> = batch.iter().map(|u| vec![u[0], u[1]]).collect();
        model(&inner)
    };
    let fit = levenberg_marquardt(
        &mut wrapped,
        &[0.3, 0.2, 0.1],
        &[-2.0; 3],
        &[2.0; 3],
        &Options::default(),
    )
    .unwrap();
    assert!(fit.se.iter().all(Option::is_none), "{:?}", fit.se);
}

#[test]
fn bad_bounds_and_failed_points_are_errors() {
    let mut model = |batch: &[Vec<f64>]| batch.iter().map(|u| Some(u.clone())).collect();
    let e =
        levenberg_marquardt(&mut model, &[0.0], &[1.0], &[1.0], &Options::default()).unwrap_err();
    assert!(e.contains("parameter 0: bounds [1, 1]"), "{e}");
    let e = levenberg_marquardt(&mut model, &[0.0, 0.0], &[0.0], &[1.0], &Options::default())
        .unwrap_err();
    assert!(e.contains("2 parameters, 1 lower"), "{e}");
    let mut failing = |batch: &[Vec<f64>]| batch.iter().map(|_| None).collect();
    let e =
        levenberg_marquardt(&mut failing, &[0.5], &[0.0], &[1.0], &Options::default()).unwrap_err();
    assert!(e.contains("cannot be evaluated at [0.5]"), "{e}");
}
