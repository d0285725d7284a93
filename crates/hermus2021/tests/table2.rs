//! Table II's presets: their torques for every W and both nullspace dimensions agree with an independent
//! implementation on Pinocchio (fixtures/control/iiwa7_torques.json).

use control::*;
use nalgebra::DVector;
use serde_json::Value;

fn vector(v: &Value) -> DVector<f64> {
    let a = v.as_array().unwrap();
    DVector::from_iterator(a.len(), a.iter().map(|x| x.as_f64().unwrap()))
}

#[test]
fn torques_agree_with_pinocchio_reference() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/control/iiwa7_torques.json"
    );
    let fx: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let model = rbd::builtin::iiwa7(0.06);
    let cases = fx["cases"].as_array().unwrap();
    assert!(cases.len() >= 20);
    let mut checked = 0;
    for (preset, dim) in [("paper-1d", "1d"), ("paper-4d", "4d")] {
        for w in ["0", "I", "M", "B", "K"] {
            let mut cfg = hermus2021::experiment::table2::preset(preset).unwrap();
            cfg.projector.weighting = WeightingSpec::Name(w.parse().unwrap());
            let mut c = cfg.build(&model).unwrap();
            for (k, case) in cases.iter().enumerate() {
                c.step(
                    &vector(&case["q"]),
                    &vector(&case["qd"]),
                    case["t"].as_f64().unwrap(),
                )
                .unwrap();
                let want = &case["torques"][format!("{dim}_{w}")];
                for (name, got) in [
                    ("tau", &c.command().tau),
                    ("tau_task", &c.command().tau_task),
                    ("tau_joint_projected", &c.command().tau_joint_projected),
                ] {
                    let want = vector(&want[name]);
                    let err = (got - &want).abs().max();
                    assert!(
                        err < 1e-9 * (1.0 + want.abs().max()),
                        "case {k}, {dim} W={w}: {name} off by {err:e}\n{got}\n{want}"
                    );
                }
                assert!(!c.command().projector.is_damped());
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 10 * cases.len());
}

#[test]
fn presets_round_trip_through_toml_and_damping_ratios_are_physical() {
    for p in hermus2021::experiment::table2::PRESETS {
        let cfg = hermus2021::experiment::table2::preset(p).unwrap();
        let text = toml::to_string(&cfg).unwrap();
        assert_eq!(ControllerConfig::from_toml(&text).unwrap(), cfg);
    }
    // The paper chose Table II's B_q for ζ ≈ 0.32–0.42 and B_θ for ζ ≈ 0.4 (12), (13): with
    // damping_ratio the builder lands in the same range on this model's M(q0) and Λ.
    let model = rbd::builtin::iiwa7(0.06);
    let mut cfg = hermus2021::experiment::table2::preset("paper-1d").unwrap();
    cfg.task.damping = None;
    cfg.task.damping_ratio = Some(0.4);
    cfg.joint.damping = None;
    cfg.joint.damping_ratio = Some(0.37);
    let c = cfg.build(&model).unwrap();
    assert!(c.task.damping.iter().all(|b| b.is_finite() && *b > 0.0));
    let bq = &c.joint.damping;
    for j in 0..7 {
        assert!(bq[j] > 0.0 && bq[j] < 10.0, "b_q[{j}] = {}", bq[j]);
    }
}

#[test]
fn an_unknown_preset_is_named_with_the_known_ones() {
    let e = hermus2021::experiment::table2::preset("paper-2d")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("unknown preset") && e.contains("paper-4d-low"),
        "{e}"
    );
}

/// The Exp[licit] iiwa7 at q₀ under Table II's K_q: the natural frequencies its data file states
/// (`docs/models.md`, computed there with Pinocchio from the toolbox's parameters).
#[test]
fn explicit_iiwa7_natural_frequencies_at_q0_match_the_data_file() {
    let model = rbd::builtin::iiwa7_explicit(0.06);
    let mut data = rbd::Data::new(&model);
    let m = rbd::crba(&model, &mut data, &hermus2021::experiment::table2::q0()).clone();
    let kq = nalgebra::DMatrix::from_diagonal(&DVector::from_row_slice(
        &hermus2021::experiment::table2::KQ,
    ));
    let f = rbd::natural_frequencies(&m, &kq).expect("M is SPD");
    let expected = [0.292, 0.399, 0.743, 1.004, 2.483, 3.690, 7.133];
    for (a, b) in f.iter().zip(expected) {
        assert!((a - b).abs() < 6e-4, "{f:?} vs {expected:?}");
    }
}

#[test]
fn every_preset_rests_at_q0_and_refuses_another_joint_count() {
    let iiwa = rbd::builtin::iiwa7(0.06);
    for p in hermus2021::experiment::table2::PRESETS {
        let c = hermus2021::experiment::table2::for_model(Some(p), "iiwa7", &iiwa).unwrap();
        assert_eq!(
            c.joint.rest_deg.as_deref(),
            Some(&hermus2021::experiment::table2::Q0_DEG[..])
        );
        let built = c.build(&iiwa).unwrap();
        assert!(
            (&built.joint.rest - hermus2021::experiment::table2::q0())
                .abs()
                .max()
                < 1e-15
        );
        let planar = rbd::builtin::planar3r();
        let e =
            hermus2021::experiment::table2::for_model(Some(p), "planar3r", &planar).unwrap_err();
        assert!(e.to_string().contains("has 3 joints"), "{e}");
    }
}
