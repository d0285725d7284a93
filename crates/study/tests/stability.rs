//! Named levels and the stability map: a named level sets every path it lists, the map
//! classes trials by the criteria it states, and every key of `[stability]` changes what it
//! names.

use std::collections::BTreeMap;
use study::stability::{Class, StabilitySpec};
use study::trials::Trials;
use study::Study;

const BASE: &str = "[trial]\nduration = 0.5\n[trial.robot]\nmodel = \"planar3r\"\n";

#[test]
fn a_named_level_sets_every_path_it_lists_and_is_labelled_by_its_name() {
    let experiment = Trials::default();
    let text = format!(
        "{BASE}[factors.contact]\n\
         plane = {{ \"environment\" = {{ kind = \"plane\", stiffness = 5e4 }}, \"settle\" = 0.1 }}\n\
         spring = {{ \"environment\" = {{ kind = \"spring\", amplitude = [0.0, 0.0, 0.01], frequency_hz = 2.0 }} }}\n\
         [factors]\n\"environment.damping\" = [1.0, 2.0]\n"
    );
    let study = Study::from_toml(&text, &experiment).unwrap();
    assert_eq!(study.factors, ["contact", "environment.damping"]);
    let points = study.points(&experiment).unwrap();
    assert_eq!(points.len(), 4);
    assert_eq!(points[0].levels, ["plane", "1.0"]);
    assert_eq!(points[3].levels, ["spring", "2.0"]);
    let plane = &points[1].config;
    assert_eq!(plane.settle, 0.1);
    match &plane.environment {
        sim::EnvironmentConfig::Plane {
            stiffness, damping, ..
        } => assert_eq!((*stiffness, *damping), (5e4, 2.0)),
        other => panic!("{other:?}"),
    }
    assert_eq!(
        points[2].config.settle, 0.0,
        "a level sets only its own paths"
    );
    match &points[2].config.environment {
        sim::EnvironmentConfig::Spring {
            frequency_hz,
            damping,
            ..
        } => assert_eq!((*frequency_hz, *damping), (2.0, 1.0)),
        other => panic!("{other:?}"),
    }
    // A bad path inside a named level is refused by name, as is an empty factor.
    let bad = format!("{BASE}[factors.contact]\nplane = {{ \"sead\" = 1 }}\n");
    let e = Study::from_toml(&bad, &experiment).unwrap_err();
    assert!(e.contains("sead"), "{e}");
    let empty = format!("{BASE}[factors.contact]\n");
    let e = Study::from_toml(&empty, &experiment).unwrap_err();
    assert!(e.contains("factors.contact"), "{e}");
}

fn spec(extra: &str) -> Result<StabilitySpec, String> {
    let factors = ["a".to_string(), "b".to_string(), "t".to_string()];
    let level = |l: &str| study::Level::value("t", toml::Value::String(l.into()));
    let levels = vec![vec![], vec![], vec![level("off"), level("on")]];
    let text = format!("x = \"a\"\ny = \"b\"\n{extra}");
    StabilitySpec::from_toml(toml::from_str(&text).unwrap(), &factors, &levels)
}

fn values(pairs: &[(&str, f64)]) -> BTreeMap<String, f64> {
    pairs.iter().map(|(k, v)| (k.to_string(), *v)).collect()
}

#[test]
fn every_stability_key_changes_the_class_it_decides() {
    let d = spec("").unwrap();
    assert_eq!(d.class(true, &values(&[])), Class::Diverged);
    // Kinetic energy tripling above the floor grows at the default growth 2, not at 4.
    let grown = values(&[
        ("kinetic_peak_first_j", 0.01),
        ("kinetic_peak_second_j", 0.03),
    ]);
    assert_eq!(d.class(false, &grown), Class::Growing);
    assert_eq!(
        spec("growth = 4.0").unwrap().class(false, &grown),
        Class::Stable
    );
    assert_eq!(
        spec("floor_j = 0.05").unwrap().class(false, &grown),
        Class::Stable
    );
    // Three losses chatter at the default 2, not at 3.
    let lost = values(&[("contact_losses", 3.0)]);
    assert_eq!(d.class(false, &lost), Class::Chatter);
    assert_eq!(
        spec("losses = 3").unwrap().class(false, &lost),
        Class::Stable
    );
    // compare, baseline and acted are read, and checked.
    let c = spec("compare = \"t\"\nbaseline = \"on\"\nacted = \"tank_valve_steps\"").unwrap();
    assert_eq!(c.compare.as_deref(), Some("t"));
    assert_eq!(c.baseline.as_deref(), Some("on"));
    assert_eq!(c.acted.as_deref(), Some("tank_valve_steps"));
    for (bad, names) in [
        ("compare = \"t\"\nbaseline = \"half\"", "baseline"),
        ("baseline = \"on\"", "baseline"),
        ("compare = \"z\"", "compare"),
        ("compare = \"a\"", "different"),
        ("growth = 0.5", "growth"),
        ("share = 0.9", "share"),
    ] {
        let e = spec(bad).unwrap_err();
        assert!(e.contains(names), "{bad}: {e}");
    }
}

#[test]
fn a_study_writes_its_stability_map_and_what_the_compared_factor_costs() {
    // Superposition on the planar arm pressing a plane as stiff as 1e7 N/m chatters; at
    // 1e4 N/m it holds its contact. The tank on that arm changes nothing it does not act on.
    let experiment = Trials::default();
    let text = "[trial]\nduration = 2.0\nsettle = 0.5\n[trial.robot]\nmodel = \"planar3r\"\n\
                [trial.controller.projector]\nweighting = \"0\"\n\
                [trial.environment]\nkind = \"plane\"\nnormal = [-1.0, 0.0, 0.0]\noffset = [0.01, 0.0, 0.0]\n\
                [trial.controller.trajectory]\nkind = \"minimum_jerk\"\ndisplacement = [0.02, 0.0, 0.0]\nduration = 0.5\n\
                [factors]\n\"environment.stiffness\" = [1e4, 1e7]\n\"environment.damping\" = [10.0]\n\
                [factors.tank]\noff = {}\non = { \"controller.tank\" = {} }\n\
                [stability]\nx = \"environment.stiffness\"\ny = \"environment.damping\"\ncompare = \"tank\"\nbaseline = \"off\"\n";
    let study = Study::from_toml(text, &experiment).unwrap();
    let out = std::env::temp_dir().join(format!("stability-study-{}", std::process::id()));
    let run = study::run::run(&study, &experiment, None, &out, None, &|| {}).unwrap();
    assert_eq!(run.failed, 0);
    let csv = std::fs::read_to_string(out.join("stability.csv")).unwrap();
    let class = |k: &str, t: &str| {
        csv.lines()
            .find(|l| l.contains(&format!(",10.0,{k},{t},")))
            .unwrap_or_else(|| panic!("{k} {t}: {csv}"))
            .rsplit(',')
            .next()
            .unwrap()
            .to_string()
    };
    eprintln!("{csv}");
    assert_eq!(class("10000.0", "off"), "stable");
    assert_eq!(class("10000000.0", "off"), "chatter");
    let md = std::fs::read_to_string(out.join("stability.md")).unwrap();
    assert!(md.contains("## What tank costs"), "{md}");
    assert!(md.contains("| on | 2 | 0 |"), "{md}");
    for f in ["stability.png", "stability.svg"] {
        assert!(std::fs::metadata(out.join(f)).unwrap().len() > 1000, "{f}");
    }
    std::fs::remove_dir_all(&out).ok();
}
