//! The keys of a repeated protocol in the one trial schema — `label`, `motions`, `start`,
//! `max_kinetic_energy`, `max_fault_share`, `faults`, `measures.per_period`, `robot.tool_mass`,
//! the handle's `sensors` — each change what they name, or are refused naming themselves.

use sim::*;

/// The iiwa7's generic controller turning a 0.1 m circle in 0.5 s against the free handle on
/// the hardware-like plant, one period.
fn base() -> TrialConfig {
    let mut c = TrialConfig::new("iiwa7", 0.5);
    let model = c.robot.load().unwrap();
    let mut ctl = control::ControllerConfig::generic(&model);
    ctl.trajectory.period = Some(0.5);
    ctl.trajectory.centered_at_rest = Some(true);
    c.controller = Some(ctl);
    c.environment = EnvironmentConfig::Handle {
        constrained: false,
        params: None,
        sensors: SensorNoise::default(),
    };
    c.plant.insert("kind".into(), "hardware".into());
    c
}

fn run(c: &TrialConfig) -> TrialResult {
    run_trial(c, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"))
}

fn taus(r: &TrialResult) -> Vec<f64> {
    r.samples.iter().flat_map(|s| s.tau.clone()).collect()
}

#[test]
fn each_protocol_key_changes_what_it_names() {
    let plain = run(&base());
    assert!(plain.summary.measures.periods.is_none());

    let mut c = base();
    c.label = "another trial".into();
    assert_ne!(taus(&run(&c)), taus(&plain), "label: another noise stream");

    let mut c = base();
    c.motions = 2;
    let two = run(&c);
    assert_eq!(
        two.summary.counts.control_steps,
        2 * plain.summary.counts.control_steps
    );
    assert_eq!(two.samples.last().unwrap().motion, 1);
    let second = two.samples.iter().find(|s| s.motion == 1).unwrap();
    assert_eq!(second.t, 0.0, "each motion's clock starts at 0");
    assert_eq!(second.q, two.samples[0].q, "from the same start");

    let mut c = base();
    c.start = StartAt::Equilibrium;
    let eq = run(&c);
    assert_ne!(
        eq.samples[0].q, plain.samples[0].q,
        "start: the equilibrium"
    );
    assert!(eq.samples[0].qd.iter().all(|v| *v == 0.0), "at rest");

    let mut c = base();
    c.max_kinetic_energy = Some(1e-6);
    assert!(matches!(
        run_trial(&c, &mut |_| {}),
        Err(TrialError::Diverged { .. })
    ));

    let mut c = base();
    c.faults.nan_state_every = 10;
    let faulted = run(&c);
    assert_eq!(faulted.summary.counts.fault_steps, 10, "every 10th of 100");
    c.max_fault_share = 0.05;
    assert!(matches!(
        run_trial(&c, &mut |_| {}),
        Err(TrialError::Faults { .. })
    ));

    let mut c = base();
    c.robot.tool_mass = 2.0;
    assert_ne!(taus(&run(&c)), taus(&plain), "robot.tool_mass");

    let mut c = base();
    *c.sensors_mut().unwrap() = SensorNoise {
        position_std: 1e-3,
        force_std: 0.0,
        position_quantum: 0.0,
    };
    let noisy = run(&c);
    let reading = |r: &TrialResult| r.samples[5].reading.unwrap().position;
    assert_ne!(reading(&noisy), reading(&plain), "environment.sensors");
    c.sensors_mut().unwrap().position_quantum = 1e-2;
    let q = reading(&run(&c));
    assert!(
        (q.x / 1e-2 - (q.x / 1e-2).round()).abs() < 1e-9,
        "quantised: {q:?}"
    );
}

#[test]
fn per_period_measures_count_whole_periods_of_a_circle_against_a_handle() {
    let mut c = base();
    c.duration = 1.5;
    c.motions = 2;
    c.measures.per_period = Some(PerPeriod { discard: 1 });
    let p = run(&c).summary.measures.periods.unwrap();
    assert_eq!(p.measure, Quantity::PositionM);
    assert_eq!(p.rmse.len(), 2 * 2, "2 motions × (3 − 1) periods");
    assert!(p.rmse.iter().all(|x| x.is_finite() && *x > 0.0));
    c.measures.per_period = Some(PerPeriod { discard: 0 });
    assert_eq!(run(&c).summary.measures.periods.unwrap().rmse.len(), 6);
    for (edit, msg) in [
        (
            (|c: &mut TrialConfig| c.duration = 1.2) as fn(&mut TrialConfig),
            "not a whole number of periods",
        ),
        (
            |c| c.measures.per_period = Some(PerPeriod { discard: 3 }),
            "leaves no period of 3",
        ),
        (
            |c| c.environment = EnvironmentConfig::Free {},
            "needs controller.trajectory.kind = \"circle\" and environment.kind = \"handle\"",
        ),
        (|c| c.motions = 0, "motions = 0"),
        (|c| c.max_fault_share = 2.0, "max_fault_share = 2"),
    ] {
        let mut x = c.clone();
        edit(&mut x);
        let e = run_trial(&x, &mut |_| {}).unwrap_err().to_string();
        assert!(e.contains(msg), "{e} (wanted {msg})");
    }
}

#[test]
fn a_wire_leaves_out_the_in_process_protocol_and_says_so() {
    let mut c = base();
    c.motions = 2;
    c.faults.nan_state_every = 7;
    c.measures.per_period = Some(PerPeriod { discard: 0 });
    let notes = c.for_a_wire();
    assert_eq!(notes.len(), 3, "{notes:?}");
    assert_eq!(c.motions, 1);
    assert_eq!(c.faults.nan_state_every, 0);
    assert!(c.measures.per_period.is_none());
    assert!(c.clone().for_a_wire().is_empty());
}
