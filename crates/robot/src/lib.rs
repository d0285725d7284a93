//! # robot — a torque-controlled robot behind a trait, and the real-time loop that drives it
//!
//! [`TorqueRobot`] reads a measured [`State`] and writes a [`Command`] once per period. Its
//! backends: the in-process simulator ([`SimRobot`]), a UDP client for this crate's own wire
//! protocol ([`UdpRobot`], spec in `PROTOCOL.md`) with a simulated robot behind the same wire
//! ([`RobotSim`], fault injection from TOML: [`faults`]), and the Franka FCI through franka-rs
//! (feature `franka`). [`ControlLoop`] runs a trial's controller against any of them: checks
//! each state, a watchdog with a ramp to a safe command, torque-rate limiting and saturation,
//! latency statistics and a log in `run`'s series format, all preallocated. A KUKA arm needs
//! KUKA's FRI SDK, which is not open: a user who holds it writes a `TorqueRobot` over its
//! `LBRClient` (`monitor`/`command` map to `read`/`write`; its torque mode adds the robot's
//! own gravity compensation, so send τ − g(q)).

#![warn(missing_docs)]

mod arm;
pub mod control_loop;
pub mod faults;
#[cfg(feature = "franka")]
pub mod franka;
mod net;
pub mod protocol;
pub mod realtime;
mod robot;
pub mod scripted;
pub mod server;
mod sim_robot;
pub mod stats;
mod udp;

pub use arm::SimulatedArm;
pub use control_loop::{ControlLoop, Ended, LoopConfig, LoopSummary};
pub use faults::{Fault, FaultKind, Faults, Injector};
pub use protocol::{Command, Mode, Quality, Session, State, MAX_JOINTS};
pub use robot::{RobotError, TorqueRobot};
pub use server::{spawn_local, RobotSim, ServerConfig, ServerSummary};
pub use sim_robot::SimRobot;
pub use udp::{Dropped, UdpRobot};
