//! The robot interface: read the measured state, write a torque with the position to hold.

use crate::protocol::{Command, State};
use std::time::Duration;

/// A robot that cannot be read or written.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    /// The socket failed.
    #[error("network: {0}")]
    Io(#[from] std::io::Error),
    /// The robot said no, or its session ended.
    #[error("robot: {0}")]
    Robot(String),
    /// The robot refused the session (another client holds it, or its arm differs from the
    /// controller's model).
    #[error("the robot refused the session: {0}")]
    Refused(String),
    /// The robot ended the session (its bye).
    #[error("the robot ended the session")]
    Closed,
    /// The simulated plant diverged.
    #[error("the simulation diverged: {0}")]
    Diverged(String),
}

/// A torque-controlled robot, as FRI, FCI and our wire present one: every period it offers a
/// measured [`State`] (q, q̇, measured and external torque, a timestamp, its session), and
/// takes one [`Command`] per state (a joint torque, gravity included, with the position to
/// hold if commands stop). Implementations allocate nothing in `read` and `write`.
pub trait TorqueRobot {
    /// Joints n.
    fn joints(&self) -> usize;
    /// Waits up to `timeout` for the next state: `Ok(true)` with `state` filled, `Ok(false)` if
    /// none came. Malformed messages are dropped and counted, never returned.
    fn read(&mut self, timeout: Duration, state: &mut State) -> Result<bool, RobotError>;
    /// Sends the command answering the last state read.
    fn write(&mut self, command: &Command) -> Result<(), RobotError>;
    /// Datagrams dropped so far, by why (malformed, wrong token, unauthenticated).
    fn dropped(&self) -> crate::udp::Dropped {
        crate::udp::Dropped::default()
    }
}
