//! The energy account and the energy tank in a trial. The tank: the iiwa7's generic controller pressing on a stiff plane with
//! W = M, where the projected joint level keeps putting energy into the arm, and a tank that
//! starts at its floor. The series books exactly the joint level's work per period, the valve
//! keeps the tank at its floor, and Task 1 is left alone.

use sim::{run_trial, TrialConfig, TrialResult};

fn trial(w: &str, tank: &str) -> TrialResult {
    let text = format!(
        "duration = 13.0\n[robot]\nmodel = \"iiwa7\"\n[environment]\nkind = \"plane\"\noffset = [0.0, 0.0, 0.01]\n\
         [controller.projector]\nweighting = \"{w}\"\n{tank}"
    );
    run_trial(&TrialConfig::from_toml(&text).unwrap(), &mut |_| {}).unwrap()
}

#[test]
fn the_tank_books_the_joint_levels_work_and_its_valve_holds_the_floor() {
    let tanked = trial("M", "[controller.tank]\ninitial = 0.1\nfloor = 0.1\n");
    let s = &tanked.samples;
    assert!(s.len() > 2000);
    // T_{k+1} = T_k − τ₂,ₖᵀ (q_{k+1} − q_k): the ideal plant's controller reads the true q.
    let mut worst: f64 = 0.0;
    for w in s.windows(2) {
        let work: f64 = (0..7)
            .map(|j| w[0].tau_null[j] * (w[1].q[j] - w[0].q[j]))
            .sum();
        worst =
            worst.max((w[1].tank_energy_j.unwrap() - (w[0].tank_energy_j.unwrap() - work)).abs());
    }
    assert!(worst < 1e-12, "booking off by {worst:e} J");
    let c = &tanked.summary.counts;
    assert!(c.tank_valve_steps > 500, "{c:?}");
    let least = c.tank_energy_min_j.unwrap();
    assert!(least > 0.1 - 1e-4 && least <= 0.1, "{least}");
    // Without a tank the same level gives the arm more energy than its spring released (its
    // damper's dissipation included): not passive. Superposition, for contrast, gives less.
    let plain = trial("M", "");
    assert!(plain
        .samples
        .iter()
        .all(|x| x.tank_energy_j.is_none() && x.tank_valve == 1.0));
    assert_eq!(plain.summary.counts.tank_energy_min_j, None);
    let model = rbd::builtin::iiwa7(0.06);
    let joint = control::ControllerConfig::generic(&model)
        .build(&model)
        .unwrap()
        .joint;
    let excess = |r: &TrialResult| {
        let v = |x: &sim::Sample| joint.potential(&nalgebra::DVector::from_column_slice(&x.q));
        let s = &r.samples;
        let given: f64 = s
            .windows(2)
            .map(|w| {
                (0..7)
                    .map(|j| w[0].tau_null[j] * (w[1].q[j] - w[0].q[j]))
                    .sum::<f64>()
            })
            .sum();
        given - (v(&s[0]) - v(s.last().unwrap()))
    };
    let superposition = trial("0", "");
    let (projected, superposed) = (excess(&plain), excess(&superposition));
    // The summary's energy account books the same (its own sums, per period).
    let account = |r: &TrialResult| r.summary.measures.energy.clone().unwrap();
    assert!((account(&plain).lower_excess_j - projected).abs() < 1e-9);
    assert!((account(&superposition).lower_excess_j - superposed).abs() < 1e-9);
    assert!(account(&plain).lower_excess_peak_j >= projected);
    // The tank's own balance closes to rounding; without one there is none to close.
    assert!(account(&tanked).tank_residual_j.unwrap() < 1e-12);
    assert_eq!(account(&plain).tank_residual_j, None);
    eprintln!(
        "W = M: the joint level gave {projected:.5} J beyond its spring's release; W = 0: {superposed:.5} J; \
         the tank at its floor closed its valve in {} of {} steps",
        tanked.summary.counts.tank_valve_steps, tanked.summary.counts.control_steps
    );
    assert!(projected > 1e-3, "{projected}");
    assert!(superposed < 0.0, "{superposed}");
    // What the valve costs: the nullspace, not Task 1.
    let rmse = |r: &TrialResult| r.summary.measures.task_rmse_m.unwrap();
    assert!((rmse(&tanked) - rmse(&plain)).abs() < 0.01 * rmse(&plain));
}

#[test]
fn the_plants_energy_changes_by_the_commands_work_and_what_the_environment_takes() {
    // In free space on the ideal plant nothing else does work: the account closes to the
    // integration error. On the constrained handle its damping takes energy out, never in.
    let run = |env: &str| {
        let text = format!(
            "duration = 13.0\n[robot]\nmodel = \"iiwa7\"\n[environment]\n{env}\n[controller.projector]\nweighting = \"I\"\n"
        );
        let r = run_trial(&TrialConfig::from_toml(&text).unwrap(), &mut |_| {}).unwrap();
        r.summary.measures.energy.unwrap()
    };
    let free = run("kind = \"free\"");
    eprintln!("free space: {free:?}");
    assert!(free.other_work_j.abs() < 1e-9, "{free:?}");
    assert!(
        free.command_work_j.abs() > 1e-3,
        "the command did work: {free:?}"
    );
    let handle = run("kind = \"handle\"\nconstrained = true");
    eprintln!("constrained handle: {handle:?}");
    assert!(handle.other_work_j < -1e-3, "{handle:?}");
}
