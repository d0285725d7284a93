//! One trial of any controller on any arm ([`TrialConfig`]): the arm starts at rest at the
//! controller's rest pose, the target moves along the controller's trajectory, the plant and
//! its environment are integrated, and the measures are taken at every control step after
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

mod config;
mod measures;
mod series;

pub use config::{EnvironmentConfig, RobotConfig, TrialConfig, MAX_DURATION};
pub use measures::{Accumulator, ExpectedForce, Measures};
pub use series::series_columns;

use crate::client::Client;
use crate::plant::Plant;
use crate::simulator::{Divergence, Simulator};
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// The most control samples a trial may record.
pub const MAX_SAMPLES: usize = 2_000_000;

/// One recorded control sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time [s].
    pub t: f64,
    /// True joint positions [rad or m].
    pub q: Vec<f64>,
    /// True joint velocities.
    pub qd: Vec<f64>,
    /// Commanded torque [N·m].
    pub tau: Vec<f64>,
    /// Its task part Jᵀf [N·m].
    pub tau_task: Vec<f64>,
    /// Its joint-impedance part as applied, N τ_q (τ_q itself under superposition) [N·m].
    pub tau_null: Vec<f64>,
    /// Whether the projector used its damped fallback.
    pub damped: bool,
    /// Whether a torque limit was hit.
    pub saturated: bool,
    /// Task frame position [m] (true model).
    pub position: [f64; 3],
    /// Target position [m].
    pub target: [f64; 3],
    /// Environment force on the arm [N].
    pub force: [f64; 3],
    /// Conflict power [W].
    pub conflict_power_w: f64,
}

/// The outcome of a trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialSummary {
    /// The model's name.
    pub model: String,
    /// Its joints, in the order of q.
    pub joints: Vec<String>,
    /// The task frame.
    pub frame: String,
    /// The environment: free, handle, plane or spring.
    pub environment: String,
    /// ideal or hardware.
    pub plant: String,
    /// The weighting matrix (its symbol).
    pub weighting: String,
    /// Nullspace dimension left to the joint impedance: n minus the rows of every task level.
    pub nullspace_dimension: usize,
    /// The measures.
    #[serde(flatten)]
    pub measures: Measures,
    /// Control steps where the projector used its damped fallback.
    pub damped_steps: usize,
    /// Control steps where a torque limit was hit.
    pub saturated_steps: usize,
    /// Control steps where the controller faulted and sent its safe torque.
    pub fault_steps: usize,
    /// Control steps in all.
    pub control_steps: usize,
    /// The first fault, if any.
    pub first_fault: Option<String>,
    /// Simulated time [s].
    pub simulated_s: f64,
    /// What the trial noticed before it ran (e.g. a rest pose where the task is singular).
    pub warnings: Vec<String>,
}

/// The reciprocal condition number of the task Jacobian at the rest pose below which a trial
/// warns that its rest pose is (near) singular for the task (ours).
pub const SINGULAR_REST: f64 = 1e-3;

/// σ_min / σ_max of the task rows of the controller's Jacobian at q.
fn task_conditioning(controller: &control::Controller, q: &DVector<f64>) -> f64 {
    let model = controller.model();
    let mut data = rbd::Data::new(model);
    rbd::forward_kinematics(model, &mut data, q);
    rbd::frame_jacobian(
        model,
        &mut data,
        controller.task.frame,
        rbd::Reference::Base,
    );
    let rows: Vec<usize> = controller.task.directions.rows().collect();
    let j = nalgebra::DMatrix::from_fn(rows.len(), model.nv(), |i, k| data.jacobian[(rows[i], k)]);
    let sv = j.singular_values();
    let max = sv.max();
    if max > 0.0 {
        sv.min() / max
    } else {
        0.0
    }
}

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

/// The result: summary and samples.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialResult {
    /// Summary.
    pub summary: TrialSummary,
    /// Every `record_every`-th control sample.
    pub samples: Vec<Sample>,
}

/// A trial that could not run or finish.
#[derive(Debug, thiserror::Error)]
pub enum TrialError {
    /// The configuration is invalid.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// A stop was requested ([`crate::interrupt`]).
    #[error("interrupted at t = {0:.3} s")]
    Interrupted(f64),
    /// The simulation diverged.
    #[error("{reason}")]
    Diverged {
        /// Why, and when.
        reason: Divergence,
        /// What was recorded until then.
        partial: Box<TrialResult>,
    },
}

/// Everything a trial runs, built from its configuration: the controller (with the plant's
/// friction compensation), the simulator with its environment, the FRI-like client, the
/// expected force and the summary's head (with its warnings). Shared by [`run_trial`] and by
/// loops that put a wire between the controller and the plant.
pub struct TrialSetup {
    /// The controller, on the client's model of the robot.
    pub controller: control::Controller,
    /// The plant and its environment, at the rest pose, at rest.
    pub sim: Simulator,
    /// The robot-side client (velocity filter, torque averaging, command delay).
    pub client: Client,
    /// What the environment's force should be.
    pub expected: ExpectedForce,
    /// The summary without measures and counts.
    pub head: TrialSummary,
    /// Physics steps per control step.
    pub substeps: usize,
    /// Control steps in the trial.
    pub steps: usize,
    /// The robot's nominal model.
    pub nominal: rbd::Model,
}

/// Builds a trial's [`TrialSetup`] (checks the configuration).
pub fn setup(cfg: &TrialConfig) -> Result<TrialSetup, TrialError> {
    let bad = TrialError::Config;
    cfg.validate_timing().map_err(bad)?;
    let nominal = cfg.robot.load().map_err(bad)?;
    let n = nominal.nv();
    let params = cfg.plant_params(&nominal).map_err(bad)?;
    let ccfg = cfg.controller_config(&nominal);
    let trial_seed = cfg.seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ cfg.replicate as u64;
    let plant = Plant::new(&nominal, &params, cfg.seed, trial_seed);
    let mut controller = ccfg
        .build(&cfg.client.controller_model(&plant.nominal))
        .map_err(|e| TrialError::Config(format!("controller.{e}")))?;
    controller.friction = plant.friction_compensation();
    let frame = controller.task.frame;
    let rest = controller.joint.rest.clone();
    let at_rest = rbd::frame_pose_at(controller.model(), frame, &rest).translation;
    let center = match &controller.target {
        control::TargetSource::Trajectory(t) => match t.path {
            control::Path::Circle { center, .. } => Some(center),
            _ => None,
        },
        control::TargetSource::Fixed(_) => None,
    };
    let env = cfg.environment.build(at_rest, center).map_err(bad)?;
    let expected = ExpectedForce::new(&cfg.environment, &controller, at_rest, center);
    let mut head = TrialSummary {
        model: nominal.name.clone(),
        joints: nominal.joints.iter().map(|j| j.name.clone()).collect(),
        frame: nominal.frames[frame].name.clone(),
        environment: cfg.environment.name().into(),
        plant: params.kind.name().into(),
        weighting: controller.projector.weighting.symbol().into(),
        nullspace_dimension: n.saturating_sub(task_rows(&controller)),
        measures: Measures::default(),
        damped_steps: 0,
        saturated_steps: 0,
        fault_steps: 0,
        control_steps: 0,
        first_fault: None,
        simulated_s: 0.0,
        warnings: Vec::new(),
    };
    let conditioning = task_conditioning(&controller, &rest);
    if conditioning < SINGULAR_REST {
        head.warnings.push(format!(
            "the rest pose is singular for the task (σ_min/σ_max of its Jacobian {conditioning:.1e} < {SINGULAR_REST:.0e}): the projector falls back to its damped form and the task cannot move in every direction it names; give robot.home_deg (or controller.joint.rest_deg) away from the singularity"
        ));
    }
    let sim = Simulator::new(plant, env, frame, cfg.physics_dt, &rest, cfg.seed ^ 0x5eed);
    let client = Client::new(&cfg.client, n, params.command_delay, cfg.control_dt);
    Ok(TrialSetup {
        controller,
        sim,
        client,
        expected,
        head,
        substeps: (cfg.control_dt / cfg.physics_dt).round() as usize,
        steps: (cfg.duration / cfg.control_dt).round() as usize,
        nominal,
    })
}

/// Runs one trial; `progress(fraction)` is called now and then.
pub fn run_trial(
    cfg: &TrialConfig,
    progress: &mut dyn FnMut(f64),
) -> Result<TrialResult, TrialError> {
    let TrialSetup {
        mut controller,
        mut sim,
        mut client,
        expected,
        mut head,
        substeps,
        steps,
        nominal,
    } = setup(cfg)?;
    let n = nominal.nv();
    let recorded = steps.checked_div(cfg.record_every).map_or(0, |c| c + 1);
    if recorded > MAX_SAMPLES {
        return Err(TrialError::Config(format!(
            "duration / control_dt / record_every = {recorded} samples: more than {MAX_SAMPLES}; raise record_every"
        )));
    }
    let mut samples = Vec::with_capacity(recorded);
    let mut measures = measures::Accumulator::new(&controller, cfg.control_dt);
    let (mut qm, mut qdm) = (DVector::zeros(n), DVector::zeros(n));
    for k in 0..steps {
        let t = k as f64 * cfg.control_dt;
        sim.measure_joints(&mut qm, &mut qdm);
        client.velocity(k, &qm, &mut qdm);
        if let Err(e) = controller.step(&qm, &qdm, t) {
            head.fault_steps += 1;
            head.first_fault
                .get_or_insert_with(|| format!("t = {t:.3} s: {e}"));
        }
        head.control_steps += 1;
        let cmd = controller.command();
        client.send(k, &cmd.tau, &mut sim.tau_command);
        if k == 0 {
            sim.settle_actuators();
        }
        head.damped_steps += cmd.projector.is_damped() as usize;
        head.saturated_steps += cmd.saturated as usize;
        let ee = sim.end_effector();
        let wrench = sim.wrench();
        let reading = sim.reading();
        let sample = measures.add(
            t >= cfg.settle,
            &mut controller,
            &ee.position,
            &wrench.force,
            reading.as_ref(),
            &expected,
            &qm,
            &qdm,
            &sim.q,
        );
        if cfg.record_every > 0 && k % cfg.record_every == 0 {
            let cmd = controller.command();
            let target = cmd.target.position;
            samples.push(Sample {
                t,
                q: sim.q.iter().copied().collect(),
                qd: sim.qd.iter().copied().collect(),
                tau: sim.tau_command.iter().copied().collect(),
                tau_task: cmd.tau_task.iter().copied().collect(),
                tau_null: cmd.tau_joint_projected.iter().copied().collect(),
                damped: cmd.projector.is_damped(),
                saturated: cmd.saturated,
                position: ee.position.into(),
                target: target.into(),
                force: wrench.force.into(),
                conflict_power_w: sample,
            });
        }
        for _ in 0..substeps {
            if let Err(reason) = sim.step() {
                head.measures = measures.finish();
                head.simulated_s = sim.t;
                return Err(TrialError::Diverged {
                    reason,
                    partial: Box::new(TrialResult {
                        summary: head,
                        samples,
                    }),
                });
            }
        }
        if k % 200 == 0 {
            if crate::interrupt::requested() {
                return Err(TrialError::Interrupted(t));
            }
            progress(k as f64 / steps as f64);
        }
    }
    progress(1.0);
    head.measures = measures.finish();
    head.simulated_s = sim.t;
    Ok(TrialResult {
        summary: head,
        samples,
    })
}
