//! The UDP client backend: connects to a robot speaking the wire protocol and exchanges one
//! command per state. Preallocated buffers; `read` and `write` allocate nothing.

use crate::protocol::{self, Command, Kind, State, MAX_LEN};
use crate::robot::{RobotError, TorqueRobot};
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

/// A robot at a UDP address.
pub struct UdpRobot {
    socket: UdpSocket,
    joints: usize,
    buf: [u8; MAX_LEN + 1],
    out: [u8; MAX_LEN],
    malformed: u64,
}

impl UdpRobot {
    /// Connects to the robot at `addr` (e.g. `127.0.0.1:30200`) for `joints` joints and asks
    /// it to stream (hello).
    pub fn connect(addr: SocketAddr, joints: usize) -> Result<Self, RobotError> {
        let local: SocketAddr = if addr.is_ipv4() {
            "0.0.0.0:0".parse().expect("an address")
        } else {
            "[::]:0".parse().expect("an address")
        };
        let socket = UdpSocket::bind(local)?;
        socket.connect(addr)?;
        socket.set_nonblocking(true)?;
        let mut r = Self {
            socket,
            joints,
            buf: [0; MAX_LEN + 1],
            out: [0; MAX_LEN],
            malformed: 0,
        };
        r.hello(Kind::Hello)?;
        Ok(r)
    }

    /// Sends a hello (start streaming) or a bye (stop).
    pub fn hello(&mut self, kind: Kind) -> Result<(), RobotError> {
        let len = protocol::encode_hello(kind, self.joints, &mut self.out);
        self.socket.send(&self.out[..len])?;
        Ok(())
    }
}

impl TorqueRobot for UdpRobot {
    fn joints(&self) -> usize {
        self.joints
    }

    fn read(&mut self, timeout: Duration, state: &mut State) -> Result<bool, RobotError> {
        let until = Instant::now() + timeout;
        loop {
            let left = until.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Ok(false);
            }
            let len = match self.socket.recv(&mut self.buf) {
                Ok(len) => len,
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
                    crate::net::wait_readable(&self.socket, left)?;
                    continue;
                }
                // A robot not (yet) listening: ICMP port unreachable on loopback.
                Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => continue,
                Err(e) => return Err(e.into()),
            };
            match protocol::decode_state(&self.buf[..len], state) {
                Ok(()) if state.joints == self.joints => return Ok(true),
                _ => self.malformed += 1,
            }
        }
    }

    fn write(&mut self, command: &Command) -> Result<(), RobotError> {
        let len = protocol::encode_command(command, &mut self.out);
        match self.socket.send(&self.out[..len]) {
            Ok(_) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => Ok(()),
            Err(e) => Err(e.into()),
        }
    }

    fn malformed(&self) -> u64 {
        self.malformed
    }
}

impl Drop for UdpRobot {
    fn drop(&mut self) {
        let _ = self.hello(Kind::Bye);
    }
}
