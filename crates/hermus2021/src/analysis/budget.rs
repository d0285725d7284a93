//! The error budget of projection's practical conflict (W = I, 1D, standard, both constraint
//! conditions): each imperfection of the hardware-like plant alone, and all but that one.
//! RMSE is not additive, so neither column is a share of the total; both are what they are.

use crate::experiment::crank::Weighting::Identity as WI;
use crate::experiment::crank::{
    handle, plant, sensors, set_revolutions, Condition, ControllerKind, Nullspace, Revolutions,
    Trial,
};
use crate::experiment::sweep::run_jobs;
use serde::Serialize;
use sim::{HandleParams, PlantKind};

/// Switches one imperfection off in a trial's configuration.
pub type SwitchOff = fn(&mut sim::TrialConfig);

/// The imperfections of the hardware-like plant, by group: (name, switch it off).
pub const IMPERFECTIONS: [(&str, SwitchOff); 13] = [
    ("kinematic errors (joint offsets, link lengths)", |c| {
        plant(c).joint_offset_std = 0.0;
        plant(c).link_length_std = 0.0;
    }),
    ("inertial errors (masses, COMs)", |c| {
        plant(c).mass_rel_std = 0.0;
        plant(c).com_std = 0.0;
    }),
    ("rotor inertia unknown to the controller", |c| {
        plant(c).controller_knows_rotor = true
    }),
    (
        "friction (uncompensated part, Stribeck, trial variation)",
        |c| {
            plant(c).coulomb.iter_mut().for_each(|x| *x = 0.0);
            plant(c).viscous.iter_mut().for_each(|x| *x = 0.0);
            plant(c).stiction_ratio = 1.0;
            plant(c).friction_trial_rel_std = 0.0;
        },
    ),
    ("torque noise and slow disturbance", |c| {
        plant(c).torque_noise_std = 0.0;
        plant(c).disturbance_std = 0.0;
    }),
    ("torque-sensor offset", |c| {
        plant(c).torque_sensor_offset_std = 0.0
    }),
    ("command delay (one period)", |c| plant(c).command_delay = 0),
    ("inner torque-loop lag", |c| {
        plant(c).torque_loop_time_constant = 0.0
    }),
    ("joint elasticity", |c| plant(c).joint_stiffness.clear()),
    ("joint sensor noise", |c| {
        plant(c).position_noise_std = 0.0;
        plant(c).velocity_noise_std = 0.0;
    }),
    ("free play of the coupling", |c| handle(c).free_play = 0.0),
    ("coupling compliance (1e5 instead of 1e6 N/m)", |c| {
        let ideal = HandleParams::ideal();
        handle(c).coupling_stiffness = ideal.coupling_stiffness;
        handle(c).coupling_damping = ideal.coupling_damping;
    }),
    ("InMotion sensor noise and quantisation", |c| {
        sensors(c).position_std = 0.0;
        sensors(c).force_std = 0.0;
        sensors(c).position_quantum = 0.0;
    }),
];

/// One row of the budget [m unconstrained, N constrained].
#[derive(Clone, Debug, Serialize)]
pub struct BudgetRow {
    /// Constrained.
    pub constrained: bool,
    /// The imperfection.
    pub imperfection: String,
    /// RMSE with this imperfection alone.
    pub alone: Option<f64>,
    /// RMSE with every imperfection but this one.
    pub all_but: Option<f64>,
}

/// The budget: (RMSE with none, RMSE with all, rows).
#[derive(Clone, Debug, Serialize)]
pub struct Budget {
    /// Per constraint condition: (constrained, none, all).
    pub totals: Vec<(bool, Option<f64>, Option<f64>)>,
    /// Per imperfection.
    pub rows: Vec<BudgetRow>,
    /// Every failed trial: which, and its error.
    pub failures: Vec<String>,
}

fn base(constrained: bool, seed: u64, quick: bool) -> Trial {
    let mut c = Condition {
        weighting: WI,
        nullspace: Nullspace::OneD,
        controller: ControllerKind::Standard,
        constrained,
        plant: PlantKind::Hardware,
        seed,
        replicate: 0,
    }
    .job();
    c.config.record_every = 0;
    if quick {
        set_revolutions(&mut c.config, 2);
    }
    c
}

/// Runs the budget on robot `seed`.
pub fn error_budget(seed: u64, quick: bool, tick: &(dyn Fn() + Sync)) -> Budget {
    let mut jobs = Vec::new();
    let mut names = Vec::new();
    for k in [false, true] {
        let cn = crate::analysis::statistics::constraint_name(k);
        let all = base(k, seed, quick);
        let mut none = all.clone();
        IMPERFECTIONS
            .iter()
            .for_each(|(_, off)| off(&mut none.config));
        jobs.push(none.clone());
        jobs.push(all.clone());
        names.extend([format!("{cn}, no imperfection"), format!("{cn}, all")]);
        for (i, (name, _)) in IMPERFECTIONS.iter().enumerate() {
            let mut alone = all.clone();
            for (j, (_, off)) in IMPERFECTIONS.iter().enumerate() {
                if j != i {
                    off(&mut alone.config);
                }
            }
            let mut all_but = all.clone();
            (IMPERFECTIONS[i].1)(&mut all_but.config);
            jobs.push(alone);
            jobs.push(all_but);
            names.extend([
                format!("{cn}, {name} alone"),
                format!("{cn}, all but {name}"),
            ]);
        }
    }
    let runs = run_jobs(jobs, &|_, _, _| {}, tick);
    let failures = runs
        .iter()
        .zip(&names)
        .filter_map(|(r, n)| Some(format!("{n}: {}", r.error.as_ref()?)))
        .collect();
    let rmse = |i: usize| runs[i].summary.as_ref().map(|s| s.crank().rmse_mean);
    let per = 2 + 2 * IMPERFECTIONS.len();
    let mut totals = Vec::new();
    let mut rows = Vec::new();
    for (ki, k) in [false, true].into_iter().enumerate() {
        let o = ki * per;
        totals.push((k, rmse(o), rmse(o + 1)));
        for (i, (name, _)) in IMPERFECTIONS.iter().enumerate() {
            rows.push(BudgetRow {
                constrained: k,
                imperfection: name.to_string(),
                alone: rmse(o + 2 + 2 * i),
                all_but: rmse(o + 3 + 2 * i),
            });
        }
    }
    Budget {
        totals,
        rows,
        failures,
    }
}
