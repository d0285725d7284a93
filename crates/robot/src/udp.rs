//! The UDP client backend: connects to a robot speaking the wire protocol, says which arm its
//! controller is for (the robot refuses another), and exchanges one command per state of its
//! session. Preallocated buffers; `read` and `write` allocate nothing.

use crate::protocol::{self, Command, Hello, Key, Kind, State, MAX_LEN};
use crate::robot::{RobotError, TorqueRobot};
use serde::Serialize;
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

/// Datagrams the client dropped, by why.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Dropped {
    /// A length not its kind's.
    pub length: u64,
    /// Not the protocol's magic.
    pub magic: u64,
    /// Another protocol version.
    pub version: u64,
    /// An unknown kind, or not a state.
    pub kind: u64,
    /// A CRC-32 that does not match.
    pub checksum: u64,
    /// Another joint count.
    pub joints: u64,
    /// A session, quality or mode byte out of range.
    pub field: u64,
    /// A state without the session's token.
    pub token: u64,
    /// A datagram that did not authenticate (keyed link).
    pub mac: u64,
}

impl Dropped {
    /// All of them.
    pub fn total(&self) -> u64 {
        self.length
            + self.magic
            + self.version
            + self.kind
            + self.checksum
            + self.joints
            + self.field
            + self.token
            + self.mac
    }

    /// "1001 checksum, 3 length" (the non-zero counts, largest first).
    pub fn describe(&self) -> String {
        let mut v = [
            (self.length, "length"),
            (self.magic, "magic"),
            (self.version, "version"),
            (self.kind, "kind"),
            (self.checksum, "checksum"),
            (self.joints, "joint count"),
            (self.field, "field out of range"),
            (self.token, "wrong session token"),
            (self.mac, "failed authentication"),
        ];
        v.sort_by_key(|x| std::cmp::Reverse(x.0));
        crate::stats::counts(&v)
    }

    fn count(&mut self, e: protocol::DecodeError) {
        use protocol::DecodeError as E;
        *match e {
            E::Length(_) => &mut self.length,
            E::Magic => &mut self.magic,
            E::Version(_) => &mut self.version,
            E::Kind(_) => &mut self.kind,
            E::Checksum => &mut self.checksum,
            E::Joints(_) => &mut self.joints,
            E::Field(_) => &mut self.field,
            E::Mac => &mut self.mac,
        } += 1;
    }
}

/// A robot at a UDP address.
pub struct UdpRobot {
    socket: UdpSocket,
    joints: usize,
    joint_names: Vec<String>,
    token: u64,
    key: Option<Key>,
    buf: [u8; MAX_LEN + 1],
    out: [u8; MAX_LEN],
    command: Command,
    dropped: Dropped,
}

impl UdpRobot {
    /// Connects to the robot at `addr` (e.g. `127.0.0.1:30200`) for a controller of `model`
    /// and asks it to stream (a hello with the model's joints, which the robot checks); with
    /// `key`, every datagram either way is authenticated under it.
    pub fn connect(
        addr: SocketAddr,
        model: &rbd::Model,
        key: Option<Key>,
    ) -> Result<Self, RobotError> {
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
            joints: model.nv(),
            joint_names: model.joints.iter().map(|j| j.name.clone()).collect(),
            token: 0,
            key,
            buf: [0; MAX_LEN + 1],
            out: [0; MAX_LEN],
            command: Command::default(),
            dropped: Dropped::default(),
        };
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_millis() as u64);
        let hello = Hello {
            time_ms: now,
            ..Hello::of(model)
        };
        let len = protocol::encode_hello(&hello, &mut r.out);
        let len = protocol::seal(&mut r.out, len, r.key.as_ref());
        r.socket.send(&r.out[..len])?;
        Ok(r)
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
            let buf = match protocol::open(&self.buf[..len], self.key.as_ref()) {
                Ok(b) => b,
                Err(e) => {
                    self.dropped.count(e);
                    continue;
                }
            };
            if let Ok(h) = protocol::peek(buf) {
                if h.kind == Kind::Bye && self.token != 0 && h.token == self.token {
                    return Err(RobotError::Closed);
                }
                if h.kind == Kind::Refusal {
                    let r = protocol::decode_refusal(buf)
                        .map_err(|e| RobotError::Robot(format!("a malformed refusal: {e}")))?;
                    return Err(RobotError::Refused(r.describe(&self.joint_names)));
                }
            }
            match protocol::decode_state(buf, state) {
                Ok(()) if state.joints != self.joints => self.dropped.joints += 1,
                // The first state's token is the session's; a state without it is not ours.
                Ok(()) if self.token != 0 && state.token != self.token => self.dropped.token += 1,
                Ok(()) => {
                    self.token = state.token;
                    return Ok(true);
                }
                Err(e) => self.dropped.count(e),
            }
        }
    }

    fn write(&mut self, command: &Command) -> Result<(), RobotError> {
        self.command = *command;
        self.command.token = self.token;
        let len = protocol::encode_command(&self.command, &mut self.out);
        let len = protocol::seal(&mut self.out, len, self.key.as_ref());
        match self.socket.send(&self.out[..len]) {
            Ok(_) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => Ok(()),
            Err(e) => Err(e.into()),
        }
    }

    fn dropped(&self) -> Dropped {
        self.dropped
    }
}

impl Drop for UdpRobot {
    fn drop(&mut self) {
        let len = protocol::encode_bye(self.joints, self.token, &mut self.out);
        let len = protocol::seal(&mut self.out, len, self.key.as_ref());
        let _ = self.socket.send(&self.out[..len]);
    }
}
