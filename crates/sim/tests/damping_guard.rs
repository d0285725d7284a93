//! The damping guard in a trial: example-robot-data's SO-100 (`fixtures/rbd/so100.urdf`), whose
//! default frame is its 20 g jaw, diverges under the generic controller on the ideal plant with
//! W = 0 when its damping is held as sized (the jaw turns into the task's direction and the
//! damping rate passes 2 / T); with the guard on, as by default, it runs.

use sim::{run_trial, TrialConfig};

fn trial(limits: &str) -> Result<sim::TrialSummary, String> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let text = format!(
        "duration = 6.0\n[robot]\nmodel = \"{root}/fixtures/rbd/so100.urdf\"\n[controller.projector]\nweighting = \"0\"\n{limits}"
    );
    let cfg = TrialConfig::from_toml(&text).map_err(|e| e.to_string())?;
    run_trial(&cfg, &mut |_| {})
        .map(|r| r.summary)
        .map_err(|e| e.to_string())
}

#[test]
fn the_guard_keeps_a_light_jaw_stable_and_without_it_the_trial_diverges() {
    let guarded = trial("").unwrap();
    assert_eq!(guarded.head.frame, "jaw");
    let c = &guarded.counts;
    assert!(
        c.damping_guarded_steps > 0 && c.damping_scale_min < 0.5,
        "{c:?}"
    );
    assert!(guarded.measures.task_rmse_m.unwrap() < 0.05);
    let e = trial("[controller.limits]\ndamping_rate = 0.0\n").unwrap_err();
    // The jaw's speed runs away from t ≈ 3.4 s: the run ends at an energy blow-up, or where
    // its drive brakes at the velocity limit, at a period whose steps exceed the budget
    // (measured 4.30 s; 3.39 s before the adaptive step stopped spending a rejection at each
    // period's start).
    let at: f64 = e
        .split("at t = ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|t| t.parse().ok())
        .unwrap_or(f64::NAN);
    assert!(
        (e.contains("energy blow-up") || e.contains("too stiff")) && (4.2..4.4).contains(&at),
        "{e}"
    );
}
