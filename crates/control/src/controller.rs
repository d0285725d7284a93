//! The [`Controller`]: measured (q, q̇, t) → commanded torque, Task 1 + N · Task 2 (15a/b),
//! plus gravity and friction compensation from the controller's own model, saturated.

use crate::guard::DampingGuard;
use crate::impedance::{JointImpedance, Target, TaskImpedance};
use crate::projector::{Projector, ProjectorStatus};
use crate::stack::Stack;
use crate::tank::EnergyTank;
use crate::trajectory::Trajectory;
use nalgebra::{DMatrix, DVector, Vector6};
use rbd::{Data, Model, Pose, Reference};

/// Friction compensation τ_f = f_c tanh(q̇ / v_s) + f_v q̇ per joint.
#[derive(Clone, Debug, PartialEq)]
pub struct FrictionCompensation {
    /// Coulomb friction f_c [N·m].
    pub coulomb: DVector<f64>,
    /// Viscous friction f_v [N·m·s/rad].
    pub viscous: DVector<f64>,
    /// Smoothing velocity v_s [rad/s].
    pub velocity_scale: f64,
}

impl FrictionCompensation {
    /// τ_f into `out`.
    pub fn torque(&self, qd: &DVector<f64>, out: &mut DVector<f64>) {
        for j in 0..qd.len() {
            out[j] =
                self.coulomb[j] * (qd[j] / self.velocity_scale).tanh() + self.viscous[j] * qd[j];
        }
    }
}

/// Where the task's target comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum TargetSource {
    /// A constant target.
    Fixed(Target),
    /// A trajectory.
    Trajectory(Trajectory),
}

impl TargetSource {
    /// The target at time t.
    pub fn at(&self, t: f64) -> Target {
        match self {
            Self::Fixed(x) => *x,
            Self::Trajectory(c) => c.target(t),
        }
    }
}

/// A controller fault: a non-finite input or result. The command is then the safe torque.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ControlError {
    /// An input is NaN or infinite.
    #[error("non-finite input: {what}[{index}] = {value}")]
    NonFiniteInput {
        /// The input or result.
        what: &'static str,
        /// The row or entry.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A computed torque was not finite.
    #[error("non-finite torque in {what}[{index}]")]
    NonFiniteResult {
        /// The input or result.
        what: &'static str,
        /// The row or entry.
        index: usize,
    },
}

/// The command and its parts from the last step [N·m].
#[derive(Clone, Debug)]
pub struct Command {
    /// Commanded torque after saturation.
    pub tau: DVector<f64>,
    /// Task 1: Jᵀ f.
    pub tau_task: DVector<f64>,
    /// Task 2 before projection: τ_q.
    pub tau_joint: DVector<f64>,
    /// Task 2 projected: N τ_q.
    pub tau_joint_projected: DVector<f64>,
    /// Gravity compensation g(q) of the controller's model (zero if off).
    pub tau_gravity: DVector<f64>,
    /// Friction compensation (zero if off).
    pub tau_friction: DVector<f64>,
    /// The task wrench (f, m) in the controlled directions.
    pub wrench: Vector6<f64>,
    /// The frame's pose.
    pub pose: Pose,
    /// The target used.
    pub target: Target,
    /// The projector's status.
    pub projector: ProjectorStatus,
    /// Whether any joint hit its torque (or torque-rate) limit.
    pub saturated: bool,
    /// The factor the damping guard applied to the task's and the joint impedance's damping
    /// (1 when it did not act, or is off).
    pub damping_scale: f64,
    /// The guard's λ_max(M⁻¹ D) [1/s] at this step (0 when off).
    pub damping_rate: f64,
    /// The energy tank's content after this step [J] (None without a tank).
    pub tank_energy: Option<f64>,
    /// The tank's valve on the torque below Task 1 (1: open, or no tank).
    pub tank_valve: f64,
}

/// Task 1 (a task impedance) + N · Task 2 (a joint impedance), with compensation and limits.
/// Owns its robot model, which may differ from the plant's. `step` allocates nothing.
#[derive(Clone, Debug)]
pub struct Controller {
    model: Model,
    data: Data,
    /// Task 1.
    pub task: TaskImpedance,
    /// Task 2.
    pub joint: JointImpedance,
    /// The target of Task 1.
    pub target: TargetSource,
    /// The nullspace projector of Task 1's Jacobian.
    pub projector: Projector,
    /// Add g(q) of the controller's model.
    pub gravity_compensation: bool,
    /// Optional friction compensation.
    pub friction: Option<FrictionCompensation>,
    /// Per-joint torque limits [N·m] (the model's effort limits by default).
    pub torque_limit: DVector<f64>,
    /// Optional torque-rate limit [N·m/s], applied between steps.
    pub torque_rate_limit: Option<f64>,
    /// Task levels between Task 1 and the joint impedance, if any: then the torque is the
    /// stack's, Task 1, these levels and the joint impedance each projected into the nullspace
    /// of all levels above it (augmented, with the projector's W), see [`Stack`].
    pub stack: Option<Stack>,
    /// Scales the task's and the joint impedance's damping down where, held for the period
    /// since the last step, it would pass its bound ([`DampingGuard`]); off with a stack.
    pub damping_guard: Option<DampingGuard>,
    /// Routes the torque below Task 1 (the projected joint impedance, or a stack's lower
    /// levels together) through an energy tank ([`EnergyTank`]).
    pub tank: Option<EnergyTank>,
    command: Command,
    saved_joint_damping: DVector<f64>,
    /// M(q) is factored in `data` at the last step's q.
    factored: bool,
    jt: DMatrix<f64>,
    /// The task frame's 6 × n Jacobian of the last step (for the conflict power).
    jacobian: DMatrix<f64>,
    last_t: Option<f64>,
    last_tau: DVector<f64>,
    safe_gravity: DVector<f64>,
}

impl Controller {
    /// A controller on `model` (its own model of the robot).
    pub fn new(
        model: Model,
        task: TaskImpedance,
        joint: JointImpedance,
        target: TargetSource,
        projector: Projector,
    ) -> Self {
        let n = model.nv();
        let data = Data::new(&model);
        let z = || DVector::zeros(n);
        Self {
            torque_limit: model.effort_limits(),
            data,
            task,
            joint,
            target,
            projector,
            gravity_compensation: true,
            friction: None,
            torque_rate_limit: None,
            stack: None,
            damping_guard: None,
            tank: None,
            saved_joint_damping: z(),
            factored: false,
            command: Command {
                tau: z(),
                tau_task: z(),
                tau_joint: z(),
                tau_joint_projected: z(),
                tau_gravity: z(),
                tau_friction: z(),
                wrench: Vector6::zeros(),
                pose: Pose::identity(),
                target: Target::fixed(Default::default(), nalgebra::Matrix3::identity()),
                projector: ProjectorStatus::default(),
                saturated: false,
                damping_scale: 1.0,
                damping_rate: 0.0,
                tank_energy: None,
                tank_valve: 1.0,
            },
            jt: DMatrix::zeros(6, n),
            jacobian: DMatrix::zeros(6, n),
            last_t: None,
            last_tau: z(),
            safe_gravity: z(),
            model,
        }
    }

    /// The controller's robot model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The last command (the safe torque after an error).
    pub fn command(&self) -> &Command {
        &self.command
    }

    /// The nullspace projector N of the last step.
    pub fn nullspace_projector(&mut self) -> &DMatrix<f64> {
        self.projector.matrix()
    }

    /// Forgets the previous command (for the torque-rate limit) and refills the tank, e.g.
    /// before a new motion.
    pub fn reset(&mut self) {
        self.last_t = None;
        if let Some(tank) = &mut self.tank {
            tank.reset();
        }
        if let Some(g) = &mut self.damping_guard {
            g.reset();
        }
    }

    /// One control step at measured (q, q̇) and time t: τ = Jᵀf + N τ_q + g(q) + τ_f, each joint
    /// saturated at its limit. On a non-finite input or result returns the error and leaves the
    /// safe torque in [`command`](Self::command): gravity compensation at the last valid q,
    /// nothing else.
    pub fn step(
        &mut self,
        q: &DVector<f64>,
        qd: &DVector<f64>,
        t: f64,
    ) -> Result<(), ControlError> {
        if let Err(e) = check_finite("q", q)
            .and(check_finite("qd", qd))
            .and(if t.is_finite() {
                Ok(())
            } else {
                Err(ControlError::NonFiniteInput {
                    what: "t",
                    index: 0,
                    value: t,
                })
            })
        {
            self.fail();
            return Err(e);
        }
        let n = self.model.nv();
        let model = &self.model;
        let data = &mut self.data;
        let cmd = &mut self.command;
        rbd::forward_kinematics(model, data, q);
        let pose = rbd::frame_jacobian(model, data, self.task.frame, Reference::Base);
        // How long this step's command will be held: the last period (0 at the first step).
        let period = self.last_t.map_or(0.0, |t0| t - t0);
        let guard = self.damping_guard.as_mut().filter(|_| self.stack.is_none());
        self.factored = false;
        if guard.is_some()
            || (self.stack.is_none()
                && self.projector.weighting == crate::WeightingMatrix::MassMatrix)
        {
            rbd::crba_from_kinematics(model, data);
            if rbd::factor_mass_matrix(data).is_err() {
                self.fail();
                return Err(ControlError::NonFiniteResult {
                    what: "mass matrix",
                    index: 0,
                });
            }
            self.factored = true;
        }
        (cmd.damping_rate, cmd.damping_scale) = match guard {
            Some(g) => {
                let rate = g.rate(
                    &data.mass_cholesky,
                    &data.jacobian,
                    self.task.directions,
                    &self.task.damping,
                    &self.joint.damping,
                );
                (rate, g.scale(period, rate))
            }
            None => (0.0, 1.0),
        };
        let scaled = cmd.damping_scale < 1.0;
        let task_damping = self.task.damping;
        if scaled {
            self.task.damping *= cmd.damping_scale;
            self.saved_joint_damping.copy_from(&self.joint.damping);
            self.joint.damping *= cmd.damping_scale;
        }
        let target = self.target.at(t);
        cmd.wrench = self
            .task
            .torque(&data.jacobian, &pose, qd, &target, &mut cmd.tau_task);
        cmd.pose = pose;
        cmd.target = target;
        self.joint.torque(q, qd, &mut cmd.tau_joint);
        if scaled {
            self.task.damping = task_damping;
            self.joint.damping.copy_from(&self.saved_joint_damping);
        }
        if let Some(stack) = &mut self.stack {
            // Task 1, the intermediate levels and the joint impedance, each in the nullspace
            // of those above: everything below Task 1, as applied, is `tau_joint_projected`.
            stack.torque(model, data, q, qd, t, &mut cmd.tau_joint_projected);
            cmd.tau_joint_projected -= &cmd.tau_task;
            cmd.projector = stack
                .status()
                .iter()
                .copied()
                .find(|s| s.is_damped())
                .or_else(|| stack.status().first().copied())
                .unwrap_or_default();
        } else if self.projector.weighting != crate::WeightingMatrix::Superposition {
            let m = self.task.directions.len();
            // The controlled rows of the 6 × n Jacobian, as the first m rows of `jt`.
            let (src, dst) = (data.jacobian.as_slice(), self.jt.as_mut_slice());
            if m == 6 {
                dst[..6 * n].copy_from_slice(&src[..6 * n]);
            } else {
                let mut rows = [0; 6];
                for (k, r) in self.task.directions.rows().enumerate() {
                    rows[k] = r;
                }
                for j in 0..n {
                    for (k, &r) in rows[..m].iter().enumerate() {
                        dst[j * 6 + k] = src[j * 6 + r];
                    }
                }
            }
            cmd.projector = self.projector.update(
                &self.jt,
                m,
                &data.mass_cholesky,
                &self.joint.stiffness,
                &self.joint.damping,
            );
        }
        if self.stack.is_none() {
            self.projector
                .project(&cmd.tau_joint, &mut cmd.tau_joint_projected);
        }
        if let Some(tank) = &mut self.tank {
            cmd.tank_valve = tank.step(q, qd, period, &mut cmd.tau_joint_projected);
            cmd.tank_energy = Some(tank.energy());
        }
        if self.gravity_compensation {
            cmd.tau_gravity
                .copy_from(rbd::gravity_from_kinematics(model, data));
        }
        match &self.friction {
            Some(f) => f.torque(qd, &mut cmd.tau_friction),
            None => cmd.tau_friction.fill(0.0),
        }
        let mut saturated = false;
        for j in 0..n {
            let mut tau = cmd.tau_task[j]
                + cmd.tau_joint_projected[j]
                + cmd.tau_gravity[j]
                + cmd.tau_friction[j];
            if let (Some(rate), Some(t_prev)) = (self.torque_rate_limit, self.last_t) {
                let d = rate * (t - t_prev).max(0.0);
                let prev = self.last_tau[j];
                let clamped = tau.clamp(prev - d, prev + d);
                saturated |= clamped != tau;
                tau = clamped;
            }
            let lim = self.torque_limit[j];
            let clamped = tau.clamp(-lim, lim);
            saturated |= clamped != tau;
            cmd.tau[j] = clamped;
        }
        cmd.saturated = saturated;
        if let Some(index) = cmd.tau.iter().position(|x| !x.is_finite()) {
            self.fail();
            return Err(ControlError::NonFiniteResult { what: "tau", index });
        }
        self.safe_gravity.copy_from(&cmd.tau_gravity);
        self.last_t = Some(t);
        self.last_tau.copy_from(&cmd.tau);
        Ok(())
    }

    /// The last step's conflict power P = ẋᵀ Λ J M⁻¹ τ₂ ([`crate::conflict_power`]), τ₂ its
    /// projected joint torque, from the kinematics the step computed at its q (M(q) factored
    /// here unless the step did, for W = M or the damping guard). `qd` must be the velocity the step was given. Its
    /// task frame's Jacobian is taken again only after a stack, whose levels overwrite it.
    /// Allocates nothing.
    pub fn conflict_power(&mut self, qd: &DVector<f64>) -> Result<f64, rbd::NotPositiveDefinite> {
        let (model, data) = (&self.model, &mut self.data);
        if self.stack.is_some() {
            rbd::frame_jacobian(model, data, self.task.frame, Reference::Base);
        }
        self.jacobian.copy_from(&data.jacobian);
        if !self.factored {
            rbd::crba_from_kinematics(model, data);
            rbd::factor_mass_matrix(data)?;
        }
        crate::conflict_power(
            data,
            &self.jacobian,
            self.task.directions,
            qd,
            &self.command.tau_joint_projected,
        )
    }

    fn fail(&mut self) {
        if let Some(tank) = &mut self.tank {
            tank.hold_nothing();
        }
        let cmd = &mut self.command;
        for v in [
            &mut cmd.tau_task,
            &mut cmd.tau_joint,
            &mut cmd.tau_joint_projected,
            &mut cmd.tau_friction,
        ] {
            v.fill(0.0);
        }
        cmd.tau_gravity.copy_from(&self.safe_gravity);
        for j in 0..cmd.tau.len() {
            let lim = self.torque_limit[j];
            cmd.tau[j] = self.safe_gravity[j].clamp(-lim, lim);
        }
        cmd.saturated = false;
    }
}

fn check_finite(what: &'static str, v: &DVector<f64>) -> Result<(), ControlError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(ControlError::NonFiniteInput {
            what,
            index,
            value: v[index],
        }),
        None => Ok(()),
    }
}
