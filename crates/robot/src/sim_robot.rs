//! The in-process backend: the simulated arm stepped in virtual time, one period per read.

use crate::arm::SimulatedArm;
use crate::protocol::{Command, Session, State};
use crate::robot::{RobotError, TorqueRobot};
use std::time::Duration;

/// A [`SimulatedArm`] as a [`TorqueRobot`]: `read` applies the last command (or the robot's
/// hold), integrates one period and returns the new state; no clock, no network.
pub struct SimRobot {
    arm: SimulatedArm,
    last: Option<Command>,
    first: bool,
}

impl SimRobot {
    /// A robot over `arm`.
    pub fn new(arm: SimulatedArm) -> Self {
        Self {
            arm,
            last: None,
            first: true,
        }
    }
}

impl TorqueRobot for SimRobot {
    fn joints(&self) -> usize {
        self.arm.joints()
    }

    fn read(&mut self, _timeout: Duration, state: &mut State) -> Result<bool, RobotError> {
        if !self.first {
            self.arm.apply(self.last.as_ref());
            self.arm.advance().map_err(RobotError::Diverged)?;
        }
        self.first = false;
        self.last = None;
        let session = if self.arm.commanded {
            Session::Commanding
        } else {
            Session::Monitoring
        };
        self.arm.state(session, state);
        Ok(true)
    }

    fn write(&mut self, command: &Command) -> Result<(), RobotError> {
        self.last = Some(*command);
        Ok(())
    }
}
