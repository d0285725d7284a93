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

/// A series of the page as numbers: a packed one (`{"step", "stride", "d"}`: integers of
/// step, each the change from the value stride places before) decoded, a plain one as it is.
fn unpacked(v: &serde_json::Value) -> Vec<f64> {
    if let Some(a) = v.as_array() {
        return a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect();
    }
    let (step, stride) = (
        v["step"].as_f64().unwrap(),
        v["stride"].as_u64().unwrap() as usize,
    );
    let d: Vec<i64> = v["d"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_i64().unwrap())
        .collect();
    let mut k = vec![0i64; d.len()];
    for i in 0..d.len() {
        k[i] = d[i] + if i >= stride { k[i - stride] } else { 0 };
    }
    k.iter().map(|&x| x as f64 * step).collect()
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
        meshes: None,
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
    let t = unpacked(&tr["t"]);
    let frames = t.len();
    // 25 frames per second of 78 s, and 50 plot samples per second.
    assert!((1949..=1952).contains(&frames), "{frames}");
    assert_eq!(unpacked(&tr["positions"]).len(), frames * 9 * 3);
    assert_eq!(unpacked(&tr["plots"]["t"]).len(), 3900);
    // The tool position drawn is the trial's, within the 0.1 mm rounding, after 1950 frames
    // of deltas.
    let last = r
        .samples
        .iter()
        .rev()
        .find(|s| (s.t - t[frames - 1]).abs() < 1e-6)
        .unwrap();
    let tool = unpacked(&tr["tool"]);
    for i in 0..3 {
        let x = tool[3 * (frames - 1) + i];
        assert!((x - last.position[i]).abs() <= 5e-5 + 1e-12);
    }
    // Every torque the plots show is the trial's within 1e-3 of its limit.
    let limits = model.effort_limits();
    let plot_t = unpacked(&tr["plots"]["t"]);
    for j in 0..7 {
        let tau = unpacked(&tr["plots"]["tau"][j]);
        for (k, tk) in plot_t.iter().enumerate().step_by(97) {
            let s = r.samples.iter().find(|s| (s.t - tk).abs() < 1e-6).unwrap();
            assert!((tau[k] - s.tau[j]).abs() <= 0.5e-3 * limits[j] + 1e-9);
        }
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
        meshes: None,
    };
    let d = data(&replay::page("empty", &[trace]));
    assert_eq!(unpacked(&d["traces"][0]["t"]).len(), 0);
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
        meshes: None,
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
    let n = unpacked(&tr["t"]).len();
    let rotations = unpacked(&tr["rotations"]);
    assert_eq!(rotations.len(), n * 6 * 4);
    // The rotation drawn is the body's (unit quaternion, within the rounding).
    let mut work = rbd::Data::new(&model);
    let q = nalgebra::DVector::from_column_slice(&frames[0].q);
    rbd::forward_kinematics(&model, &mut work, &q);
    let want = nalgebra::UnitQuaternion::from_matrix(&work.body_poses[5].rotation);
    let got: Vec<f64> = (0..4).map(|k| rotations[20 + k]).collect();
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
    assert_eq!(unpacked(&d["traces"][0]["rotations"]).len(), 0);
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
