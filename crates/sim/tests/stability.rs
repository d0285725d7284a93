//! The moving contact (a spring whose anchor oscillates) and the trial's stability measures:
//! the anchor moves as stated, the arm follows it, and a plane too stiff for the 200 Hz loop
//! loses its contact again and again where a soft one holds it.

use nalgebra::Vector3;
use sim::{run_trial, Environment, Spring, TrialConfig};

#[test]
fn the_oscillating_anchor_moves_as_stated_and_pulls_the_arm_along() {
    let s = Spring {
        amplitude: Vector3::new(0.0, 0.0, 0.01),
        angular_frequency: 4.0,
        ..Spring::fixed(Vector3::new(1.0, 0.0, 0.0), 100.0, 2.0)
    };
    assert_eq!(s.state_len(), 1);
    assert_eq!(Spring::fixed(Vector3::zeros(), 1.0, 0.0).state_len(), 0);
    let ee = sim::EndEffector {
        position: Vector3::new(1.0, 0.0, 0.0),
        velocity: Vector3::zeros(),
        angular_velocity: Vector3::zeros(),
    };
    let phi: f64 = 0.7;
    let mut ds = [0.0];
    let w = s.evaluate(&ee, &[phi], &mut ds);
    assert_eq!(ds[0], 4.0);
    // F = −k (x − a₀ − A sin φ) − b (ẋ − A ω cos φ).
    let want = 100.0 * 0.01 * phi.sin() + 2.0 * 0.01 * 4.0 * phi.cos();
    assert!(
        (w.force.z - want).abs() < 1e-12 && w.force.x == 0.0,
        "{w:?}"
    );
    assert!((s.energy(&ee, &[phi]) - 0.5 * 100.0 * (0.01 * phi.sin()).powi(2)).abs() < 1e-15);

    // A stiff spring moving 1 cm at 2 Hz: in the second half the task frame swings about as
    // far as the anchor, less what Task 1's spring in series takes.
    let text = "duration = 4.0\nsettle = 1.0\nrecord_every = 1\n[robot]\nmodel = \"iiwa7\"\n\
                [environment]\nkind = \"spring\"\nstiffness = 1e5\ndamping = 10.0\n\
                amplitude = [0.0, 0.0, 0.01]\nfrequency_hz = 2.0\n\
                [controller.trajectory]\nkind = \"hold\"\n";
    let r = run_trial(&TrialConfig::from_toml(text).unwrap(), &mut |_| {}).unwrap();
    let z: Vec<f64> = r
        .samples
        .iter()
        .filter(|x| x.t >= 2.0)
        .map(|x| x.position[2])
        .collect();
    let swing =
        z.iter().cloned().fold(f64::MIN, f64::max) - z.iter().cloned().fold(f64::MAX, f64::min);
    assert!(swing > 0.018 && swing < 0.0202, "{swing}");
    let st = r.summary.measures.stability.clone().unwrap();
    assert_eq!(st.contact_losses, None, "a spring cannot be left");
    let ratio = st.kinetic_peak_second_j / st.kinetic_peak_first_j;
    assert!(
        (0.8..1.25).contains(&ratio),
        "a forced, steady swing: {st:?}"
    );
    assert_eq!(
        r.summary.measures.force_rmse_n, None,
        "no quasi-static expectation"
    );

    // An amplitude without a frequency (or the other way round) does nothing: refused.
    for bad in [
        "amplitude = [0.0, 0.0, 0.01]",
        "frequency_hz = 2.0",
        "amplitude = [0.0, 0.0, 0.01]\nfrequency_hz = 60.0",
    ] {
        let text = format!(
            "duration = 1.0\n[robot]\nmodel = \"iiwa7\"\n[environment]\nkind = \"spring\"\n{bad}\n"
        );
        let e = match run_trial(&TrialConfig::from_toml(&text).unwrap(), &mut |_| {}) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("{bad}: accepted"),
        };
        assert!(e.contains("environment.frequency_hz"), "{bad}: {e}");
    }
}

#[test]
fn a_plane_too_stiff_for_the_loop_chatters_where_a_soft_one_holds_its_contact() {
    let trial = |k: f64| {
        let text = format!(
            "duration = 3.0\nsettle = 1.0\n[robot]\nmodel = \"iiwa7\"\n\
             [environment]\nkind = \"plane\"\noffset = [0.0, 0.0, -0.01]\nstiffness = {k}\ndamping = 10.0\n\
             [controller.projector]\nweighting = \"0\"\n\
             [controller.trajectory]\nkind = \"minimum_jerk\"\ndisplacement = [0.0, 0.0, -0.02]\nduration = 0.8\n"
        );
        run_trial(&TrialConfig::from_toml(&text).unwrap(), &mut |_| {})
            .unwrap()
            .summary
            .measures
            .stability
            .unwrap()
    };
    let (soft, stiff) = (trial(1e4), trial(1e7));
    eprintln!("1e4 N/m: {soft:?}\n1e7 N/m: {stiff:?}");
    assert_eq!(soft.contact_losses, Some(0));
    assert!(soft.contact_share.unwrap() > 0.999, "{soft:?}");
    assert!(stiff.contact_losses.unwrap() > 100, "{stiff:?}");
    assert!(stiff.contact_share.unwrap() < 0.5, "{stiff:?}");
}
