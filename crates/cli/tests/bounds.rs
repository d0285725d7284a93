//! Every bounded input refused fast and cheaply: the time to refuse and the peak heap of the
//! refusing thread, measured here (and printed with `--nocapture`), against bounds that say
//! how small they stay.

use std::time::Instant;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

const MIB: usize = 1 << 20;

/// (error, seconds, peak MiB) of refusing with `f`.
fn refused<T: std::fmt::Debug>(f: impl FnOnce() -> Result<T, String>) -> (String, f64, f64) {
    alloc_counter::reset_peak();
    let t = Instant::now();
    let e = f().expect_err("refused");
    let s = t.elapsed().as_secs_f64();
    (e, s, alloc_counter::peak_bytes() as f64 / MIB as f64)
}

#[test]
fn endless_files_cost_at_most_twice_their_limit() {
    let zero = std::path::Path::new("/dev/zero");
    for (what, limit, read) in [
        (
            "a trial config",
            sim::MAX_CONFIG_BYTES,
            Box::new(|| sim::TrialConfig::from_file(zero).map(|_| ()))
                as Box<dyn FnOnce() -> Result<(), String>>,
        ),
        (
            "a waypoint file",
            control::MAX_WAYPOINT_BYTES,
            Box::new(|| {
                let t = control::TrajectoryConfig {
                    kind: control::TrajectoryKind::Waypoints,
                    file: Some("/dev/zero".into()),
                    ..Default::default()
                };
                t.build(&rbd::spatial::Pose::identity())
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            }),
        ),
        (
            "a URDF",
            rbd::urdf_text::MAX_URDF_BYTES,
            Box::new(|| {
                rbd::load_urdf_file(zero)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            }),
        ),
    ] {
        let (e, s, peak) = refused(read);
        println!(
            "{what} from /dev/zero: refused in {s:.3} s, peak {peak:.1} MiB (limit {} MiB)",
            limit >> 20
        );
        assert!(e.contains("larger than the limit"), "{what}: {e}");
        assert!(
            peak <= 2.0 * (limit as f64 / MIB as f64) + 1.0,
            "{what}: {peak:.1} MiB"
        );
        assert!(s < 2.0, "{what}: {s} s");
    }
}

#[test]
fn ranges_grids_and_joint_counts_are_refused_before_anything_is_allocated() {
    let experiment = study::trials::Trials::default();
    let base = "[trial]\nduration = 0.5\n[trial.robot]\nmodel = \"planar3r\"\n";
    let mut grid = format!("{base}[factors]\n");
    for k in 0..64 {
        grid.push_str(&format!("\"x{k}\" = [1, 2]\n"));
    }
    for (what, text) in [
        (
            "a range of 1e9 levels",
            format!("{base}[factors]\n\"seed\" = \"1..1000000000\"\n"),
        ),
        (
            "the whole i64 range",
            format!("{base}[factors]\n\"seed\" = \"-9223372036854775808..9223372036854775807\"\n"),
        ),
        ("64 two-level factors", grid),
    ] {
        let (e, s, peak) = refused(|| study::Study::from_toml(&text, &experiment).map(|_| ()));
        println!("{what}: refused in {s:.4} s, peak {peak:.3} MiB");
        assert!(e.contains("more than the limit"), "{what}: {e}");
        assert!(peak < 1.0, "{what}: {peak} MiB");
    }
    // 100 000 joints: refused while the text is scanned, before it is parsed.
    let mut urdf = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..=100_000 {
        urdf.push_str(&format!(
            "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{i}\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
            i - 1
        ));
    }
    let text_mib = urdf.len() as f64 / MIB as f64;
    let (e, s, peak) = refused(|| {
        rbd::load_urdf_str(&urdf, "chain.urdf")
            .map(|_| ())
            .map_err(|e| e.to_string())
    });
    println!(
        "a URDF of 100 000 joints ({text_mib:.1} MiB): refused in {s:.4} s, peak {peak:.1} MiB"
    );
    assert!(e.contains("more than 64 moving joints"), "{e}");
    assert!(s < 0.5, "{s} s");
    assert!(peak < 1.0, "{peak} MiB");
}
