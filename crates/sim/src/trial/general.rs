//! The general trial ([`TrialConfig`]): the arm starts at rest at the controller's rest pose,
//! the target moves along the controller's trajectory, the plant and its environment are
//! integrated, and the task measures ([`TaskMeasures`]) are taken at every control step after
//! `settle`:
//! - task error: RMS and peak of x₀ − x over the controlled translations [m], RMS of the
//!   rotation error over the controlled rotations [rad];
//! - force error: the environment's force against what the task spring alone would give in
//!   series with the environment, on the controlled translations: a spring to a point,
//!   F = −k k_x /(k + k_x) (x₀ − a) per axis; a plane, f_n = k k_n /(k + k_n) max(0, (p − x₀)·n)
//!   with k_n = Σ n_i² k_x,i; the constrained handle, f_n = k_x k_c /(k_x + k_c)
//!   (r₀ − R);
//! - the joint impedance's own error, RMS of |q − q_rest| [rad];
//! - the conflict power P_conf = ẋᵀ Λ J M⁻¹ τ₂ of the joint level's (projected) torque through
//!   the task ([`control::conflict_power`]), integrated: ∫ |P_conf| dt and ∫ P_conf dt [J].

use super::config::{PerPeriod, StartAt};
use super::energy::EnergyLedger;
use super::engine::{self, Protocol, Start, Stepper};
use super::equilibrium::equilibrium;
use super::measures::{Accumulator, ExpectedForce, TaskMeasures};
use super::periods::{PeriodTally, PeriodWindow, Quantity, Sensors};
use super::stability::StabilityTally;
use super::{Head, TrialConfig, TrialError, TrialResult};
use crate::client::Client;
use crate::plant::Plant;
use crate::simulator::Simulator;
use nalgebra::DVector;

use super::rest::{task_conditioning, SINGULAR_REST};

/// The task rows above the joint impedance: Task 1's, and those of every intermediate level.
fn task_rows(controller: &control::Controller) -> usize {
    match &controller.stack {
        Some(stack) => stack
            .levels()
            .iter()
            .map(|l| match l {
                control::Level::Task(t, _) => t.directions.len(),
                control::Level::Joint(_) => 0,
            })
            .sum(),
        None => controller.task.directions.len(),
    }
}

impl Head {
    /// What a trial of `controller` on `nominal` in `environment` on a `plant` plant runs.
    pub fn new(
        nominal: &rbd::Model,
        controller: &control::Controller,
        environment: &str,
        plant: &str,
    ) -> Self {
        Self {
            model: nominal.name.clone(),
            joints: nominal.joints.iter().map(|j| j.name.clone()).collect(),
            frame: nominal.frames[controller.task.frame].name.clone(),
            environment: environment.into(),
            plant: plant.into(),
            weighting: controller.projector.weighting.symbol().into(),
            nullspace_dimension: nominal.nv().saturating_sub(task_rows(controller)),
            warnings: Vec::new(),
            locked: nominal
                .locked
                .iter()
                .map(|l| match l.prismatic {
                    true => format!("{} at {} m", l.name, l.position),
                    false => format!("{} at {:.2}°", l.name, l.position.to_degrees()),
                })
                .collect(),
        }
    }
}

/// Everything a general trial runs, built from its configuration: the stepper (controller
/// with the plant's friction compensation, simulator with its environment, client), its
/// measures, its protocol and the summary's head (with its warnings). Shared by
/// [`run_trial`] and by loops that put a wire between the controller and the plant.
pub struct TrialSetup {
    /// Controller, plant at the rest pose at rest, client.
    pub stepper: Stepper,
    /// The task measures.
    pub measures: TaskMeasures,
    /// One motion of the configured duration.
    pub protocol: Protocol,
    /// What runs.
    pub head: Head,
    /// The robot's nominal model.
    pub nominal: rbd::Model,
}

/// Builds a trial's [`TrialSetup`] (checks the configuration).
///
/// The plant starts at rest where its encoders read the controller's rest pose (its zero
/// offsets and, under gravity, its elastic deflection between), and the environment is
/// placed about where that puts the real task frame, as an experimenter places a fixture
/// under the real arm; the controller's path is about where its model puts it.
pub fn setup(cfg: &TrialConfig) -> Result<TrialSetup, TrialError> {
    let bad = TrialError::Config;
    cfg.validate_timing().map_err(bad)?;
    let nominal = cfg.robot.load().map_err(bad)?;
    let n = nominal.nv();
    let params = cfg.plant_params(&nominal).map_err(bad)?;
    let ccfg = cfg.controller_config(&nominal);
    let (noise_seed, trial_seed) = seeds(cfg);
    let plant = Plant::new(&nominal, &params, cfg.seed, trial_seed);
    let mut controller = ccfg
        .build(&cfg.client.controller_model(&plant.nominal))
        .map_err(|e| TrialError::Config(format!("controller.{e}")))?;
    // A friction table in the controller's config is what runs; without one, the plant's
    // compensated fraction of its nominal friction.
    if controller.friction.is_none() {
        controller.friction = plant.friction_compensation();
    }
    let frame = controller.task.frame;
    let rest = controller.joint.rest.clone();
    start_within_range(controller.model(), &rest).map_err(bad)?;
    let at_rest = rbd::frame_pose_at(controller.model(), frame, &rest).translation;
    // The true arm cannot start beyond a stop: a rest at a limit, moved out of it by this
    // robot's zero offsets, starts at the stop.
    let q_true = registered_pose(&plant, &rest)
        .zip_map(&plant.stops.lower, f64::max)
        .zip_map(&plant.stops.upper, f64::min);
    let real = rbd::frame_pose_at(&plant.model, frame, &q_true).translation;
    let circle = match &controller.target {
        control::TargetSource::Trajectory(t) => match t.path {
            control::Path::Circle {
                center,
                radius,
                period,
                ..
            } => Some((center, radius, period)),
            _ => None,
        },
        control::TargetSource::Fixed(_) => None,
    };
    let center = circle.map(|(c, ..)| real + (c - at_rest));
    let handle = cfg.environment.handle(real, center).map_err(bad)?;
    let env: Box<dyn crate::Environment> = match &handle {
        Some(h) => Box::new(h.clone()),
        None => cfg.environment.build(real, center).map_err(bad)?,
    };
    let expected = ExpectedForce::new(&cfg.environment, &controller, real, center);
    let mut head = Head::new(
        &nominal,
        &controller,
        cfg.environment.name(),
        params.kind.name(),
    );
    let rows: Vec<usize> = controller.task.directions.rows().collect();
    let conditioning = task_conditioning(controller.model(), frame, &rows, &rest);
    if conditioning < SINGULAR_REST {
        head.warnings.push(format!(
            "the rest pose is singular for the task (σ_min/σ_max of its Jacobian {conditioning:.1e} < {SINGULAR_REST:.0e}): the projector falls back to its damped form and the task cannot move in every direction it names; give robot.home_deg (or controller.joint.rest_deg) away from the singularity"
        ));
    }
    let periods = match &cfg.measures.per_period {
        None => None,
        Some(w) => Some(per_period(cfg, w, &controller, circle, handle.as_ref()).map_err(bad)?),
    };
    let (integrator, step) = cfg.integration();
    let mut sim = Simulator::new(plant, env, frame, step, &q_true, noise_seed);
    sim.integrator = integrator;
    if let Some(e) = cfg.max_kinetic_energy {
        sim.max_kinetic_energy = e;
    }
    let start = match cfg.start {
        StartAt::Equilibrium => {
            let (q, s) = equilibrium(&mut sim, &mut controller, handle.as_ref())
                .map_err(TrialError::Equilibrium)?;
            // The plant is left there, for a loop that steps it itself.
            sim.s.copy_from_slice(&s);
            Some(Start { q, s })
        }
        StartAt::Rest if cfg.motions > 1 => Some(Start {
            q: sim.q.clone(),
            s: sim.s.clone(),
        }),
        StartAt::Rest => None,
    };
    let client = Client::new(&cfg.client, n, params.command_delay, cfg.control_dt);
    let measures = TaskMeasures {
        accumulator: Accumulator::new(&controller, cfg.control_dt),
        expected,
        settle: cfg.settle,
        sensors: handle.is_some().then(|| Sensors(cfg.environment.sensors())),
        periods,
        energy: EnergyLedger::new(&controller),
        stability: StabilityTally::new(cfg.settle, cfg.duration, cfg.control_dt),
    };
    Ok(TrialSetup {
        stepper: Stepper::new(controller, sim, client, cfg.control_dt),
        measures,
        protocol: Protocol {
            motions: cfg.motions,
            steps: (cfg.duration / cfg.control_dt).round() as usize,
            record_every: cfg.record_every,
            start,
            nan_state_every: cfg.faults.nan_state_every,
            max_fault_share: cfg.max_fault_share,
        },
        head,
        nominal,
    })
}

/// The seeds of a trial's noise stream and of its per-trial draws (friction level, sensor
/// offsets): from the robot seed, the label and the repetition, so that every trial of a
/// design is a run of its own and the same inputs give the same numbers.
fn seeds(cfg: &TrialConfig) -> (u64, u64) {
    let name = if cfg.replicate > 0 {
        format!("{} #{}", cfg.label, cfg.replicate)
    } else {
        cfg.label.clone()
    };
    let base = cfg.seed ^ fnv1a(&name);
    (base, base.rotate_left(17) ^ 0x9e37_79b9_7f4a_7c15)
}

/// FNV-1a of a text.
fn fnv1a(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The true joint angles at rest where the encoders read `q_measured`: q + offset + g(q)/K =
/// q_measured, by fixed-point iteration (the deflection is a few mrad: it converges at once).
/// `Err` naming the first joint of `rest` (where a trial starts) outside `model`'s range.
fn start_within_range(model: &rbd::Model, rest: &DVector<f64>) -> Result<(), String> {
    for (j, joint) in model.joints.iter().enumerate() {
        let (lo, hi, x) = (joint.limits.lower, joint.limits.upper, rest[j]);
        if !(x >= lo && x <= hi) {
            let deg = |v: f64| match joint.joint_type {
                rbd::JointType::Prismatic => format!("{v} m"),
                _ => format!("{:.2}°", v.to_degrees()),
            };
            return Err(format!(
                "the trial starts at the controller's rest pose (controller.joint.rest_deg, else robot.home_deg), and it puts joint {} ({}) at {}, outside its range [{}, {}]",
                j + 1,
                joint.name,
                deg(x),
                deg(lo),
                deg(hi)
            ));
        }
    }
    Ok(())
}

fn registered_pose(plant: &Plant, q_measured: &DVector<f64>) -> DVector<f64> {
    let mut data = rbd::Data::new(&plant.model);
    let mut q = q_measured - &plant.joint_offset;
    if plant.joint_compliance.iter().all(|c| *c == 0.0) {
        return q;
    }
    for _ in 0..5 {
        let g = rbd::gravity(&plant.model, &mut data, &q).clone();
        q = q_measured - &plant.joint_offset - g.component_mul(&plant.joint_compliance);
    }
    q
}

/// The per-period sums of `measures.per_period`: a circular path, a handle, whole periods.
fn per_period(
    cfg: &TrialConfig,
    window: &PerPeriod,
    controller: &control::Controller,
    circle: Option<(nalgebra::Vector3<f64>, f64, f64)>,
    handle: Option<&crate::PlanarHandle>,
) -> Result<PeriodTally, String> {
    let (Some((_, radius, period)), Some(handle)) = (circle, handle) else {
        return Err(
            "measures.per_period measures a circle against a handle: it needs controller.trajectory.kind = \"circle\" and environment.kind = \"handle\"".into(),
        );
    };
    let periods = cfg.duration / period;
    if (periods - periods.round()).abs() > 1e-9 {
        return Err(format!(
            "measures.per_period: duration = {} s is not a whole number of periods of {period} s",
            cfg.duration
        ));
    }
    let periods = periods.round() as usize;
    if window.discard >= periods {
        return Err(format!(
            "measures.per_period.discard = {} leaves no period of {periods}",
            window.discard
        ));
    }
    let p = &handle.params;
    let (kx, kc) = (controller.task.stiffness[0], p.constraint_stiffness);
    let f_expected = (radius - p.constraint_radius) * kx * kc / (kx + kc);
    let measure = if p.constrained {
        Quantity::ForceN
    } else {
        Quantity::PositionM
    };
    Ok(PeriodTally::new(
        controller,
        PeriodWindow {
            measure,
            f_expected,
            radius,
            period,
            periods,
            discard: window.discard,
            motions: cfg.motions,
        },
    ))
}

/// Runs one trial; `progress(fraction)` is called now and then.
pub fn run_trial(
    cfg: &TrialConfig,
    progress: &mut dyn FnMut(f64),
) -> Result<TrialResult, TrialError> {
    let TrialSetup {
        mut stepper,
        mut measures,
        protocol,
        head,
        ..
    } = setup(cfg)?;
    engine::run(&mut stepper, &protocol, &mut measures, head, progress)
}
