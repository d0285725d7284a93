//! The page: self-contained, its data consistent with the trial, small enough for a 78 s
//! trial, safe against a "</script>" in a name.

fn trial(duration: f64) -> (sim::TrialResult, rbd::Model, usize) {
    let mut cfg = sim::TrialConfig::new("iiwa7", duration);
    cfg.environment = toml::from_str("kind = \"handle\"\nconstrained = true").unwrap();
    let model = cfg.robot.load().unwrap();
    let r = sim::run_trial(&cfg, &mut |_| {}).unwrap();
    let frame = model.frame_id(&r.summary.head.frame).unwrap();
    (r, model, frame)
}

fn data(page: &str) -> serde_json::Value {
    let start = page.find(r#"id="replay-data">"#).unwrap() + r#"id="replay-data">"#.len();
    let end = start + page[start..].find("</script>").unwrap();
    serde_json::from_str(&page[start..end].replace("<\\/", "</")).unwrap()
}

#[test]
fn a_78_s_trial_makes_a_page_under_5_mb_that_needs_no_network() {
    let (r, model, frame) = trial(78.0);
    let frames = r.samples.clone();
    let trace = replay::Trace {
        name: "W = I </script><b>".into(),
        caption: "a caption".into(),
        samples: &frames,
        model: &model,
        frame,
        circle: Some(([0.5, 0.0, 0.4], 0.08)),
        expected_normal_force: None,
    };
    let page = replay::page("a 78 s trial", &[trace]);
    assert!(page.len() < 5_000_000, "{} bytes", page.len());
    for remote in ["http://", "https://", "src=\"//"] {
        let n = page.matches(remote).count();
        // The bundled libraries' comments name their home pages; nothing is loaded from one.
        assert!(
            !page.contains(&format!("<script src=\"{remote}")),
            "{remote}"
        );
        assert!(n < 20, "{remote}: {n}");
    }
    assert_eq!(
        page.matches("</script>").count(),
        2,
        "the name cannot close a script"
    );
    let d = data(&page);
    let tr = &d["traces"][0];
    assert_eq!(tr["name"], "W = I </script><b>");
    let frames = tr["t"].as_array().unwrap().len();
    // 25 frames per second of 78 s, and 50 plot samples per second.
    assert!((1949..=1952).contains(&frames), "{frames}");
    assert_eq!(tr["positions"].as_array().unwrap().len(), frames * 9 * 3);
    assert_eq!(tr["plots"]["t"].as_array().unwrap().len(), 3900);
    // The tool position drawn is the trial's, within the 0.1 mm rounding.
    let last = r
        .samples
        .iter()
        .rev()
        .find(|s| (s.t - tr["t"][frames - 1].as_f64().unwrap()).abs() < 1e-6)
        .unwrap();
    for i in 0..3 {
        let x = tr["tool"][3 * (frames - 1) + i].as_f64().unwrap();
        assert!((x - last.position[i]).abs() <= 5e-5);
    }
    assert_eq!(tr["constraint"]["radius"], 0.08);
}

#[test]
fn a_trial_without_samples_makes_a_page_that_says_so() {
    let (_, model, frame) = trial(0.5);
    let trace = replay::Trace {
        name: "empty".into(),
        caption: String::new(),
        samples: &[],
        model: &model,
        frame,
        circle: None,
        expected_normal_force: None,
    };
    let d = data(&replay::page("empty", &[trace]));
    assert_eq!(d["traces"][0]["t"].as_array().unwrap().len(), 0);
}

/// A trace with no caption, constraint or expected force.
fn plain<'a>(
    name: &str,
    samples: &'a [sim::Sample],
    model: &'a rbd::Model,
    frame: usize,
) -> replay::Trace<'a> {
    replay::Trace {
        name: name.into(),
        caption: String::new(),
        samples,
        model,
        frame,
        circle: None,
        expected_normal_force: None,
    }
}

#[test]
fn a_urdf_arm_is_drawn_by_its_shapes_posed_by_each_body() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/ur5/ur5.urdf");
    let mut cfg = sim::TrialConfig::new(path, 0.5);
    cfg.record_every = 5;
    let model = cfg.robot.load().unwrap();
    let r = sim::run_trial(&cfg, &mut |_| {}).unwrap();
    let frames = r.samples.clone();
    let frame = model.frame_id(&r.summary.head.frame).unwrap();
    let d = data(&replay::page(
        "ur5",
        &[plain("ur5", &frames, &model, frame)],
    ));
    let tr = &d["traces"][0];
    let shapes = tr["shapes"].as_array().unwrap();
    assert_eq!(shapes.len(), model.geometry.len(), "every primitive");
    let kinds: std::collections::BTreeSet<&str> =
        shapes.iter().map(|s| s["kind"].as_str().unwrap()).collect();
    assert_eq!(
        kinds,
        ["box", "cylinder", "sphere"].into_iter().collect(),
        "the UR5 example's base box, shoulder sphere and link cylinders"
    );
    // Every body has a shape: no capsule; each frame carries each body's rotation.
    assert_eq!(tr["segments"].as_array().unwrap().len(), 0);
    let n = tr["t"].as_array().unwrap().len();
    assert_eq!(tr["rotations"].as_array().unwrap().len(), n * 6 * 4);
    // The rotation drawn is the body's (unit quaternion, within the rounding).
    let mut work = rbd::Data::new(&model);
    let q = nalgebra::DVector::from_column_slice(&frames[0].q);
    rbd::forward_kinematics(&model, &mut work, &q);
    let want = nalgebra::UnitQuaternion::from_matrix(&work.body_poses[5].rotation);
    let got: Vec<f64> = (0..4)
        .map(|k| tr["rotations"][20 + k].as_f64().unwrap())
        .collect();
    let dot = got[0] * want.i + got[1] * want.j + got[2] * want.k + got[3] * want.w;
    assert!(dot.abs() > 1.0 - 1e-6, "{got:?} vs {want:?}");
    // The built-in iiwa7 has no shapes: capsules for all seven bodies and the tool.
    let (r, model, frame) = trial(0.5);
    let frames = r.samples.clone();
    let d = data(&replay::page(
        "iiwa7",
        &[plain("iiwa7", &frames, &model, frame)],
    ));
    assert_eq!(d["traces"][0]["segments"].as_array().unwrap().len(), 8);
    assert_eq!(d["traces"][0]["rotations"].as_array().unwrap().len(), 0);
}

#[test]
fn pages_of_one_directory_share_the_script() {
    let (r, model, frame) = trial(0.5);
    let frames = r.samples.clone();
    let trace = plain("a", &frames, &model, frame);
    let e = replay::encode(&trace);
    let inline = replay::html("t", std::slice::from_ref(&e), replay::Script::Inline);
    let shared = replay::html("t", &[e.clone(), e], replay::Script::File("replay.js"));
    assert!(shared.contains("<script src=\"replay.js\""));
    assert!(inline.len() > 500_000 && shared.len() < inline.len() - 500_000);
    assert_eq!(data(&shared)["traces"].as_array().unwrap().len(), 2);
    assert_eq!(data(&inline)["traces"][0], data(&shared)["traces"][1]);
    assert_eq!(data(&inline), data(&replay::page("t", &[trace])));
}
