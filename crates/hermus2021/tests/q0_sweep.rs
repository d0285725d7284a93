//! Finding 8 over random q₀: the draw is seeded and within the limits, and the sweep's ratios
//! are the single runs' ratios.

use hermus2021::analysis::appendix_b::{self, Q0Sweep};

#[test]
fn the_q0_sweep_is_seeded_within_the_limits_and_agrees_with_single_runs() {
    let t = std::time::Instant::now();
    let a = Q0Sweep::run(8, 7).unwrap();
    eprintln!("8 q0 in {:?}", t.elapsed());
    let b = Q0Sweep::run(8, 7).unwrap();
    assert_eq!(a.ratios, b.ratios, "same seed, same draw and results");
    let c = Q0Sweep::run(8, 8).unwrap();
    assert_ne!(a.ratios[0].0, c.ratios[0].0);
    for (q0, ratio) in &a.ratios {
        assert!(q0.iter().all(|d| d.abs() <= 180.0), "{q0:?}");
        assert!(ratio.is_finite() && *ratio > 0.0, "{q0:?}: {ratio}");
    }
    let (q0, ratio) = a.ratios[3];
    let r = appendix_b::run(q0);
    assert_eq!(ratio, r[0].rmse_x / r[1].rmse_x);
    let share = a.share_above(1.0);
    let n = a.ratios.iter().filter(|x| x.1 > 1.0).count();
    assert_eq!(share, n as f64 / 8.0);
    for bad in [0, appendix_b::MAX_SWEEP + 1] {
        assert!(Q0Sweep::run(bad, 1).unwrap_err().contains(&bad.to_string()));
    }
}

#[test]
fn finding_8_over_the_sweep_follows_the_share_of_q0_where_it_holds() {
    let th = hermus2021::analysis::findings::Thresholds::default();
    let sweep = |r: &[f64]| Q0Sweep {
        seed: 0,
        ratios: r.iter().map(|x| ([0.0; 3], *x)).collect(),
    };
    let verdict = |r: &[f64]| {
        hermus2021::analysis::findings::appendix_b_sweep_finding(&sweep(r), &th)
            .verdict
            .text()
    };
    // > 2 at three of four: holds; > 1 at three but > 2 at one: the direction only; at one
    // of four: does not hold.
    assert_eq!(verdict(&[3.0, 3.0, 3.0, 0.5]), "holds");
    let partly = verdict(&[3.0, 1.5, 1.5, 0.5]);
    assert!(partly != "holds" && partly != "does not hold", "{partly}");
    assert_eq!(verdict(&[3.0, 0.5, 0.5, 0.5]), "does not hold");
    let s = sweep(&[3.0, 0.5, 0.9, 1.5]);
    assert_eq!(s.share_above(1.0), 0.5);
    assert_eq!(s.median(), 1.5);
}
