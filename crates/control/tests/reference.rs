//! The paper's torques for every W and both nullspace dimensions agree with an independent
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
            let mut cfg = ControllerConfig::preset(preset).unwrap();
            cfg.projector.weighting = WeightingSpec::Name(w.into());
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
