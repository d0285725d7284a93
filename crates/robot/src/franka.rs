//! The Franka FCI backend (feature `franka`), through franka-rs (Apache-2.0, a pure-Rust
//! libfranka client for the FR3 and the FER). It compiles and is linted in CI but has never
//! run here: it needs a Franka arm on the network, FCI enabled, and a `PREEMPT_RT` kernel.
//!
//! ```no_run
//! # #[cfg(feature = "franka")] {
//! let arm = franka::Robot::new("172.16.0.2", franka::RealtimeConfig::Enforce).unwrap();
//! let model = rbd::load_urdf_file("fr3.urdf").unwrap();  // the controller's model of it
//! let mut robot = robot::franka::FrankaRobot::new(&arm, model).unwrap();
//! // then: ControlLoop::step(&mut robot) every period, as `redundancy control` does.
//! # }
//! ```
//!
//! The FCI adds its own gravity compensation to the torque it receives, so [`FrankaRobot`]
//! subtracts g(q) of the controller's model from each command (our commands include it).
//! `read` blocks until the arm's next state (1 kHz); its timeout is not used.

use crate::protocol::{Command, Quality, Session, State};
use crate::robot::{RobotError, TorqueRobot};
use nalgebra::DVector;
use std::time::Duration;

/// A Franka arm under torque control.
pub struct FrankaRobot<'r> {
    active: franka::ActiveTorqueControl<'r>,
    model: rbd::Model,
    data: rbd::Data,
    q: DVector<f64>,
    sequence: u64,
}

impl<'r> FrankaRobot<'r> {
    /// Starts torque control on `arm`; `model` is the controller's 7-joint model of it.
    pub fn new(arm: &'r franka::Robot, model: rbd::Model) -> Result<Self, RobotError> {
        if model.nv() != 7 {
            return Err(RobotError::Robot(format!(
                "{} has {} joints; a Franka arm has 7",
                model.name,
                model.nv()
            )));
        }
        let active = arm
            .start_torque_control()
            .map_err(|e| RobotError::Robot(e.to_string()))?;
        Ok(Self {
            active,
            data: rbd::Data::new(&model),
            model,
            q: DVector::zeros(7),
            sequence: 0,
        })
    }
}

impl TorqueRobot for FrankaRobot<'_> {
    fn joints(&self) -> usize {
        7
    }

    fn read(&mut self, _timeout: Duration, state: &mut State) -> Result<bool, RobotError> {
        let (s, _) = self
            .active
            .read_once()
            .map_err(|e| RobotError::Robot(e.to_string()))?;
        self.sequence += 1;
        state.sequence = self.sequence;
        state.joints = 7;
        state.time_s = s.time.as_secs_f64();
        state.session = match s.robot_mode {
            franka::RobotMode::Move => Session::Commanding,
            franka::RobotMode::Idle => Session::Monitoring,
            _ => Session::Idle,
        };
        state.quality = match s.control_command_success_rate {
            r if r >= 0.99 => Quality::Excellent,
            r if r >= 0.95 => Quality::Good,
            r if r >= 0.9 => Quality::Fair,
            _ => Quality::Poor,
        };
        state.q[..7].copy_from_slice(&s.q);
        state.qd[..7].copy_from_slice(&s.dq);
        state.tau_measured[..7].copy_from_slice(&s.tau_J);
        state.tau_external[..7].copy_from_slice(&s.tau_ext_hat_filtered);
        state.wrench_external.copy_from_slice(&s.O_F_ext_hat_K);
        self.q.as_mut_slice().copy_from_slice(&s.q);
        Ok(true)
    }

    fn write(&mut self, command: &Command) -> Result<(), RobotError> {
        let g = rbd::gravity(&self.model, &mut self.data, &self.q);
        let mut tau = [0.0; 7];
        for j in 0..7 {
            tau[j] = command.tau[j] - g[j];
        }
        self.active
            .write_once(&franka::Torques::new(tau))
            .map_err(|e| RobotError::Robot(e.to_string()))
    }
}
