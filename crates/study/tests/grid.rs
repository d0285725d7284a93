//! A study may set or vary any key of the trial's schema, those the base leaves at their
//! defaults too.

use study::trials::Trials;
use study::Study;

const BASE: &str = "[trial]\nduration = 0.5\n[trial.robot]\nmodel = \"planar3r\"\n";

#[test]
fn keys_left_at_their_defaults_can_be_factors_and_set() {
    let experiment = Trials::default();
    let text = format!("{BASE}[set]\n\"physics_dt\" = 0.0005\n[factors]\n\"seed\" = \"1..8\"\n");
    let study = Study::from_toml(&text, &experiment).unwrap();
    let points = study.points(&experiment).unwrap();
    let seeds: Vec<u64> = points.iter().map(|p| p.config.seed).collect();
    assert_eq!(seeds, (1..=8).collect::<Vec<_>>());
    assert!(points.iter().all(|p| p.config.physics_dt == 0.0005));
    let text =
        format!("{BASE}[factors]\n\"settle\" = [0.0, 0.25]\n\"control_dt\" = [0.001, 0.002]\n");
    let points = Study::from_toml(&text, &experiment)
        .unwrap()
        .points(&experiment)
        .unwrap();
    assert_eq!(points.len(), 4);
    assert_eq!(points[3].config.settle, 0.25);
    assert_eq!(points[3].config.control_dt, 0.002);
}

#[test]
fn a_key_the_schema_does_not_have_is_still_refused() {
    let experiment = Trials::default();
    let text = format!("{BASE}[factors]\n\"sead\" = \"1..2\"\n");
    let e = Study::from_toml(&text, &experiment).unwrap_err();
    assert!(e.contains("sead"), "{e}");
    // Keys the study itself sets are refused rather than overwritten.
    for key in ["record_every", "replicate"] {
        let text = format!("{BASE}[set]\n\"{key}\" = 3\n");
        let e = Study::from_toml(&text, &experiment).unwrap_err();
        assert!(e.contains(&format!("{key}: not a study path")), "{e}");
    }
}

#[test]
fn ranges_and_grids_are_counted_before_anything_is_allocated() {
    let experiment = Trials::default();
    for range in [
        "1..1000000000",
        "-9223372036854775808..9223372036854775807",
        "0..9223372036854775807",
    ] {
        let text = format!("{BASE}[factors]\n\"seed\" = \"{range}\"\n");
        let t = std::time::Instant::now();
        let e = Study::from_toml(&text, &experiment).unwrap_err();
        assert!(e.contains("levels, more than the limit"), "{range}: {e}");
        assert!(e.contains(range), "{e}");
        assert!(
            t.elapsed().as_secs_f64() < 1.0,
            "{range} took {:?}",
            t.elapsed()
        );
    }
    // 64 two-level factors: 2^64 trials, which a wrapping product would call 0.
    let mut text = format!("{BASE}[factors]\n");
    for k in 0..64 {
        text.push_str(&format!("\"x{k}\" = [1, 2]\n"));
    }
    let e = Study::from_toml(&text, &experiment).unwrap_err();
    assert!(e.contains("more than the limit"), "{e}");
}

#[test]
fn a_study_sets_an_optional_key_a_file_leaves_out_and_refuses_a_misspelt_one() {
    let mut root: toml::Value = toml::from_str("[robot]\nmodel = \"iiwa7\"\n").unwrap();
    let optional = sim::TrialConfig::OPTIONAL;
    let lock = toml::Value::Array(vec![]);
    study::grid::set_path(&mut root, "robot.lock", &lock, optional).unwrap();
    assert_eq!(root["robot"]["lock"], lock);
    let e = study::grid::set_path(&mut root, "robot.lok", &lock, optional).unwrap_err();
    assert!(e.contains("robot.lok: no such key"), "{e}");
}
