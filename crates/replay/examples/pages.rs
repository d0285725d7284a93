//! The pages the browser test opens: a 4 s trial of the Panda-like example with W = I and
//! W = 0 side by side, and the same with no samples. `cargo run -p replay --example pages DIR`.

fn main() {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).expect("an output directory"));
    std::fs::create_dir_all(&dir).unwrap();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/panda/panda.toml"
    );
    let mut cfg = sim::TrialConfig::from_file(std::path::Path::new(path)).unwrap();
    cfg.duration = 4.0;
    let model = cfg.robot.load().unwrap();
    let frame = model.frame_id("panda_link8").unwrap();
    let mut runs = Vec::new();
    for w in ["I", "0"] {
        let mut c = cfg.clone();
        let mut ctl = c.controller_config(&model);
        ctl.projector.weighting = control::WeightingSpec::Name(w.parse().unwrap());
        c.controller = Some(ctl);
        runs.push((w, sim::run_trial(&c, &mut |_| {}).unwrap()));
    }
    fn trace<'a>(
        (w, r): &'a (&str, sim::TrialResult),
        model: &'a rbd::Model,
        frame: usize,
        empty: bool,
    ) -> replay::Trace<'a> {
        replay::Trace {
            name: format!("W = {w}"),
            caption: format!(
                "task RMSE {:.2} mm",
                1e3 * r.summary.measures.task_rmse_m.unwrap()
            ),
            samples: if empty { &[] } else { &r.samples },
            model,
            frame,
            circle: None,
            expected_normal_force: None,
            meshes: None,
        }
    }
    let full: Vec<_> = runs
        .iter()
        .map(|r| trace(r, &model, frame, false))
        .collect();
    std::fs::write(
        dir.join("replay.html"),
        replay::page("Panda-like arm, W = I and W = 0", &full),
    )
    .unwrap();
    let empty: Vec<_> = runs
        .iter()
        .take(1)
        .map(|r| trace(r, &model, frame, true))
        .collect();
    std::fs::write(dir.join("empty.html"), replay::page("no samples", &empty)).unwrap();
}
