//! `redundancy inspect` as a user runs it.

use serde_json::Value;
mod common;
use common::run;

#[test]
fn json_output_has_the_documented_keys_and_the_data_sheet_values() {
    // At the paper's q₀ (the built-in iiwa7's home is its own).
    let q0 = "-56.16,-47.4,87.7,83.2,-42.1,-71.9,28.8";
    let (ok, out, err) = run(&["inspect", "--json", "--q", q0]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    for key in [
        "q",
        "frame",
        "position",
        "rotation",
        "jacobian",
        "mass_matrix",
        "gravity",
        "coriolis",
        "natural_frequencies_hz",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["frame"], "tool");
    assert_eq!(v["jacobian"].as_array().unwrap().len(), 6);
    // docs/models.md: R at q0 and the natural frequencies of M(q0)⁻¹Kq.
    let r22 = v["rotation"][2][2].as_f64().unwrap();
    assert!((r22 + 0.9294).abs() < 1e-4, "{r22}");
    let f: Vec<f64> = v["natural_frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let want = [0.302, 0.409, 0.777, 1.066, 3.061, 3.693, 9.220];
    for (a, b) in f.iter().zip(want) {
        assert!((a - b).abs() < 1e-3, "{f:?}");
    }
    // flange frame at q0: (-0.5541, 0.0309, 0.5140)
    let (ok, out, _) = run(&["inspect", "--json", "--frame", "flange", "--q", q0]);
    assert!(ok);
    let v: Value = serde_json::from_str(&out).unwrap();
    let p: Vec<f64> = v["position"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    for (a, b) in p.iter().zip([-0.5541, 0.0309, 0.5140]) {
        assert!((a - b).abs() < 1e-4, "{p:?}");
    }
}

#[test]
fn radians_and_degrees_agree() {
    let (_, deg, _) = run(&[
        "inspect",
        "--json",
        "--q",
        "90,0,0,0,0,0,0",
        "--qd",
        "10,0,0,0,0,0,0",
    ]);
    let (_, rad, _) = run(&[
        "inspect",
        "--json",
        "--rad",
        "--q",
        "1.5707963267948966,0,0,0,0,0,0",
        "--qd",
        "0.17453292519943295,0,0,0,0,0,0",
    ]);
    let (a, b): (Value, Value) = (
        serde_json::from_str(&deg).unwrap(),
        serde_json::from_str(&rad).unwrap(),
    );
    assert_eq!(a["position"], b["position"]);
    assert_eq!(a["coriolis"], b["coriolis"]);
}

#[test]
fn planar3r_and_urdf_files_load() {
    let (ok, out, err) = run(&["inspect", "--model", "planar3r", "--json"]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["frame"], "tip");
    assert!((v["position"][0].as_f64().unwrap() - 1.0).abs() < 1e-12);
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../rbd/tests/models/awkward.urdf"
    );
    let (ok, _, err) = run(&["inspect", "--model", path]);
    assert!(ok, "{err}");
    // A tree: joints named in Pinocchio's order, the default frame said, the warning shown.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../rbd/tests/models/branched.urdf"
    );
    let (ok, out, err) = run(&["inspect", "--model", path, "--json"]);
    assert!(ok, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let joints: Vec<&str> = v["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j.as_str().unwrap())
        .collect();
    assert_eq!(
        joints,
        [
            "torso_lift",
            "head_pan",
            "l_shoulder",
            "l_elbow",
            "l_wrist",
            "r_shoulder",
            "r_elbow"
        ]
    );
    assert_eq!(v["frame"], "l_hand");
    assert!(
        err.contains("using \"l_hand\", the tip of the longest chain"),
        "{err}"
    );
    assert!(err.contains("warning:") && err.contains("antenna"), "{err}");
    assert_eq!(v["warnings"].as_array().unwrap().len(), 1);
    let (ok, _, err) = run(&["inspect", "--model", "/dev/zero"]);
    assert!(!ok && err.contains("larger than the limit"), "{err}");
}

#[test]
fn bad_arguments_get_clear_errors() {
    let cases: &[(&[&str], &str)] = &[
        (&["inspect", "--q", "1,2,3"], "--q: expected 7 values"),
        (
            &["inspect", "--q", "1,2,x,4,5,6,7"],
            "\"x\" is not a number",
        ),
        (&["inspect", "--qd", "1,2,3,4,5,6,inf"], "not finite"),
        (&["inspect", "--frame", "hand"], "unknown frame \"hand\""),
        (
            &["inspect", "--model", "/nope/arm.urdf"],
            "neither a built-in model",
        ),
        (&["inspect", "--kq", "1,1,1,1,1,1,-1"], "must be positive"),
        // A tool length names a built-in's tool frame: for a URDF it is refused, not ignored.
        (
            &[
                "inspect",
                "--model",
                concat!(
                    env!("CARGO_MANIFEST_DIR"),
                    "/../../examples/panda/panda.urdf"
                ),
                "--tool-length",
                "0.1",
            ],
            "--tool-length: tool length 0.1 m: only built-in models take a tool length",
        ),
        (
            &["inspect", "--tool-length", "-1"],
            "--tool-length: tool length -1 m: must be a finite length in [0, 0.5] m",
        ),
    ];
    for (args, want) in cases {
        let (ok, _, err) = run(args);
        assert!(!ok, "{args:?} succeeded");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}
