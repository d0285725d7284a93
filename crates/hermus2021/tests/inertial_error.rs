//! The inertial-model-error sweep of finding 6: where the M-beats-I gain crosses a threshold,
//! and a small sweep end to end.

use hermus2021::analysis::findings::Thresholds;
use hermus2021::analysis::inertial_error::{crossing, Crossing, InertialSweep, AXES};

#[test]
fn crossings_are_read_between_levels() {
    let s = |g: &[Option<f64>]| -> Vec<(f64, Option<f64>)> {
        g.iter().enumerate().map(|(i, g)| (i as f64, *g)).collect()
    };
    // 0.3 → 0.1 between levels 1 and 2: 0.2 falls at 1.5.
    assert_eq!(
        crossing(&s(&[Some(0.4), Some(0.3), Some(0.1)]), 0.2),
        Crossing::At(1.5)
    );
    assert_eq!(crossing(&s(&[Some(0.1), Some(0.3)]), 0.2), Crossing::Never);
    assert_eq!(
        crossing(&s(&[Some(0.4), Some(0.3)]), 0.2),
        Crossing::Beyond(1.0)
    );
    assert_eq!(
        crossing(&s(&[Some(0.4), None, Some(0.1)]), 0.2),
        Crossing::Undetermined
    );
    // The first fall counts, not a later rise.
    assert_eq!(
        crossing(&s(&[Some(0.4), Some(0.0), Some(0.5)]), 0.2),
        Crossing::At(0.5)
    );
}

#[test]
fn a_small_sweep_runs_and_its_error_matters() {
    // The base level and the centres of mass at 2 cm, quick protocol, one replicate: 16 trials.
    let com = AXES
        .iter()
        .find(|a| a.name.starts_with("centres of mass"))
        .unwrap();
    let axis = com.with_levels(&[0.02]);
    let s = InertialSweep::run(&[axis], 1, true, 1, &|| {});
    assert_eq!(s.points.len(), 2);
    assert!(s.failures.is_empty(), "{:?}", s.failures);
    for p in &s.points {
        // Unconstrained in m, constrained in N: both of the size of the main run's gaps.
        for (g, bound) in p.gain.iter().zip([5e-3, 5.0]) {
            let g = g.expect("every fast cell finished");
            assert!(g.is_finite() && g.abs() < bound, "gain {g}");
        }
    }
    assert_ne!(
        s.points[0].gain, s.points[1].gain,
        "a 2 cm CoM error changed nothing"
    );
    let th = Thresholds::default();
    let rows = s.rows(&th);
    assert_eq!(rows.len(), 2);
    assert!(rows.iter().all(|r| r.finding == 6 && r.margin.is_some()));
    assert_eq!(rows[1].value, "20 mm");
    // The crossing the report prints is the one of the sweep's own series.
    let series = s.series(0, false);
    assert_eq!(series.len(), 2);
    assert_eq!(
        s.crossings(0, false, &th)[0],
        crossing(&series, th.resolution_m)
    );
    // The report prints every level and, per axis, where the gain crosses.
    let mut text = String::new();
    hermus2021::outputs::report::inertial_error(&mut text, &s, &th);
    assert!(text.contains("| none (exact inertial model) |"), "{text}");
    assert!(text.contains("| 20 mm |"), "{text}");
    assert!(text.contains("No trial of this sweep failed."), "{text}");
    let crossings = text
        .lines()
        .filter(|l| l.starts_with(&format!("| {} |", com.name)));
    assert_eq!(
        crossings.count(),
        2,
        "a level row and a crossing row: {text}"
    );
}
