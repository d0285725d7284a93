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

use super::engine::{self, Protocol, Stepper};
use super::measures::{Accumulator, ExpectedForce, TaskMeasures};
use super::{Head, TrialConfig, TrialError, TrialResult};
use crate::client::Client;
use crate::plant::Plant;
use crate::simulator::Simulator;
use nalgebra::DVector;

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
    // A friction table in the controller's config is what runs; without one, the plant's
    // compensated fraction of its nominal friction.
    if controller.friction.is_none() {
        controller.friction = plant.friction_compensation();
    }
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
    let mut head = Head::new(
        &nominal,
        &controller,
        cfg.environment.name(),
        params.kind.name(),
    );
    let conditioning = task_conditioning(&controller, &rest);
    if conditioning < SINGULAR_REST {
        head.warnings.push(format!(
            "the rest pose is singular for the task (σ_min/σ_max of its Jacobian {conditioning:.1e} < {SINGULAR_REST:.0e}): the projector falls back to its damped form and the task cannot move in every direction it names; give robot.home_deg (or controller.joint.rest_deg) away from the singularity"
        ));
    }
    let sim = Simulator::new(plant, env, frame, cfg.physics_dt, &rest, cfg.seed ^ 0x5eed);
    let client = Client::new(&cfg.client, n, params.command_delay, cfg.control_dt);
    let measures = TaskMeasures {
        accumulator: Accumulator::new(&controller, cfg.control_dt),
        expected,
        settle: cfg.settle,
    };
    Ok(TrialSetup {
        stepper: Stepper::new(controller, sim, client, cfg.control_dt),
        measures,
        protocol: Protocol {
            motions: 1,
            steps: (cfg.duration / cfg.control_dt).round() as usize,
            record_every: cfg.record_every,
            start: None,
            nan_state_every: 0,
            max_fault_share: 1.0,
        },
        head,
        nominal,
    })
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
