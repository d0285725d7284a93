//! The wire protocol (spec: `crates/robot/PROTOCOL.md`): fixed-size little-endian messages with
//! a magic, a version, a kind, a sequence counter and a CRC-32 over everything before it.
//! The robot sends a [`State`] every period; the client answers each with a [`Command`] that
//! echoes its sequence. Encoding and decoding allocate nothing.

/// The most joints a message carries (unused slots are zero).
pub const MAX_JOINTS: usize = 16;
/// The four bytes every message starts with.
pub const MAGIC: [u8; 4] = *b"RDNT";
/// The protocol version this crate speaks.
pub const VERSION: u16 = 1;
/// Bytes of the header: magic, version, kind, sequence, joints, flags, reserved.
pub const HEADER_LEN: usize = 24;
/// Bytes of a hello (client → robot: connect) or bye (disconnect).
pub const HELLO_LEN: usize = HEADER_LEN + 4;
/// Bytes of a state message.
pub const STATE_LEN: usize = HEADER_LEN + 24 + 4 * 8 * MAX_JOINTS + 6 * 8 + 4;
/// Bytes of a command message.
pub const COMMAND_LEN: usize = HEADER_LEN + 8 + 2 * 8 * MAX_JOINTS + 4;
/// The largest message.
pub const MAX_LEN: usize = STATE_LEN;

/// What a message is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Client → robot: start streaming states to me.
    Hello = 1,
    /// Robot → client, every period.
    State = 2,
    /// Client → robot, one per state.
    Command = 3,
    /// Client → robot: stop streaming.
    Bye = 4,
}

/// The robot's session, as it reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Session {
    /// No client.
    #[default]
    Idle = 0,
    /// A client receives states; the robot holds its position with its own joint impedance
    /// (no commands yet, or they stopped).
    Monitoring = 1,
    /// The client's torques are applied.
    Commanding = 2,
}

/// The connection quality the robot reports from its recent round-trip times and losses
/// (as KUKA FRI's EXCELLENT … POOR).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum Quality {
    /// Over 10 % of recent commands missing or late, or round trips over 80 % of the period.
    #[default]
    Poor = 0,
    /// Over 2 % missing, or round trips over 50 % of the period.
    Fair = 1,
    /// Some missing, or round trips over 20 % of the period.
    Good = 2,
    /// Nothing missing, round trips under 20 % of the period.
    Excellent = 3,
}

/// A robot's state message.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Sequence counter, +1 per period.
    pub sequence: u64,
    /// Joints n (≤ [`MAX_JOINTS`]).
    pub joints: usize,
    /// The robot's clock [s].
    pub time_s: f64,
    /// Its session.
    pub session: Session,
    /// Its connection quality.
    pub quality: Quality,
    /// Mean recent round trip, state sent → command received [µs].
    pub round_trip_us: u32,
    /// Commands missing or late over the last 100 periods.
    pub missed: u32,
    /// Measured joint positions [rad or m].
    pub q: [f64; MAX_JOINTS],
    /// Measured joint velocities.
    pub qd: [f64; MAX_JOINTS],
    /// Measured joint torques (the torque applied) [N·m].
    pub tau_measured: [f64; MAX_JOINTS],
    /// Estimated external joint torques [N·m].
    pub tau_external: [f64; MAX_JOINTS],
    /// Estimated external wrench at the task frame (f, n) in base axes [N, N·m].
    pub wrench_external: [f64; 6],
}

impl Default for State {
    fn default() -> Self {
        Self {
            sequence: 0,
            joints: 0,
            time_s: 0.0,
            session: Session::Idle,
            quality: Quality::Poor,
            round_trip_us: 0,
            missed: 0,
            q: [0.0; MAX_JOINTS],
            qd: [0.0; MAX_JOINTS],
            tau_measured: [0.0; MAX_JOINTS],
            tau_external: [0.0; MAX_JOINTS],
            wrench_external: [0.0; 6],
        }
    }
}

/// How the robot is to use a command.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Mode {
    /// Hold `q_hold` with the robot's own joint impedance.
    #[default]
    Hold = 0,
    /// Apply `tau`.
    Torque = 1,
}

/// A client's command message.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// The sequence of the state it answers.
    pub sequence: u64,
    /// Joints n.
    pub joints: usize,
    /// Torque or hold.
    pub mode: Mode,
    /// Joint torques to apply, gravity included [N·m].
    pub tau: [f64; MAX_JOINTS],
    /// The position to hold if the robot falls back to its own impedance [rad or m].
    pub q_hold: [f64; MAX_JOINTS],
}

impl Default for Command {
    fn default() -> Self {
        Self {
            sequence: 0,
            joints: 0,
            mode: Mode::Hold,
            tau: [0.0; MAX_JOINTS],
            q_hold: [0.0; MAX_JOINTS],
        }
    }
}

/// Why a datagram was dropped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    /// Its length is not that of its kind.
    #[error("length {0} does not match its kind")]
    Length(usize),
    /// It does not start with [`MAGIC`].
    #[error("bad magic")]
    Magic,
    /// Another protocol version.
    #[error("version {0}, expected {VERSION}")]
    Version(u16),
    /// An unknown kind, or not the kind expected.
    #[error("unexpected kind {0}")]
    Kind(u16),
    /// The CRC-32 does not match.
    #[error("checksum mismatch")]
    Checksum,
    /// More joints than [`MAX_JOINTS`], or not the number expected.
    #[error("{0} joints")]
    Joints(usize),
    /// A field out of its range (session, quality, mode).
    #[error("field {0} out of range")]
    Field(&'static str),
}

struct Writer<'a> {
    buf: &'a mut [u8],
    at: usize,
}

impl Writer<'_> {
    fn bytes(&mut self, b: &[u8]) {
        self.buf[self.at..self.at + b.len()].copy_from_slice(b);
        self.at += b.len();
    }
    fn u8(&mut self, v: u8) {
        self.bytes(&[v]);
    }
    fn u16(&mut self, v: u16) {
        self.bytes(&v.to_le_bytes());
    }
    fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }
    fn f64s(&mut self, v: &[f64]) {
        for x in v {
            self.bytes(&x.to_le_bytes());
        }
    }
    fn header(&mut self, kind: Kind, sequence: u64, joints: usize) {
        self.bytes(&MAGIC);
        self.u16(VERSION);
        self.u16(kind as u16);
        self.u64(sequence);
        self.u16(joints as u16);
        self.u16(0);
        self.u32(0);
    }
    fn finish(mut self) -> usize {
        let crc = crc32fast::hash(&self.buf[..self.at]);
        self.u32(crc);
        self.at
    }
}

struct Reader<'a> {
    buf: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        out.copy_from_slice(&self.buf[self.at..self.at + N]);
        self.at += N;
        out
    }
    fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.take())
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn f64s(&mut self, out: &mut [f64]) {
        for x in out {
            *x = f64::from_le_bytes(self.take());
        }
    }
}

/// The header of a datagram, checked (length for its kind, magic, version, CRC, joints):
/// (kind, sequence, joints).
pub fn peek(buf: &[u8]) -> Result<(Kind, u64, usize), DecodeError> {
    if buf.len() < HELLO_LEN {
        return Err(DecodeError::Length(buf.len()));
    }
    if buf[..4] != MAGIC {
        return Err(DecodeError::Magic);
    }
    let mut r = Reader { buf, at: 4 };
    let version = r.u16();
    if version != VERSION {
        return Err(DecodeError::Version(version));
    }
    let raw = r.u16();
    let (kind, len) = match raw {
        1 => (Kind::Hello, HELLO_LEN),
        2 => (Kind::State, STATE_LEN),
        3 => (Kind::Command, COMMAND_LEN),
        4 => (Kind::Bye, HELLO_LEN),
        k => return Err(DecodeError::Kind(k)),
    };
    if buf.len() != len {
        return Err(DecodeError::Length(buf.len()));
    }
    let (body, tail) = buf.split_at(len - 4);
    if crc32fast::hash(body) != u32::from_le_bytes([tail[0], tail[1], tail[2], tail[3]]) {
        return Err(DecodeError::Checksum);
    }
    let sequence = r.u64();
    let joints = r.u16() as usize;
    if joints > MAX_JOINTS {
        return Err(DecodeError::Joints(joints));
    }
    Ok((kind, sequence, joints))
}

/// Writes a hello (or bye) into `buf`; returns its length.
pub fn encode_hello(kind: Kind, joints: usize, buf: &mut [u8; MAX_LEN]) -> usize {
    let mut w = Writer { buf, at: 0 };
    w.header(kind, 0, joints);
    w.finish()
}

/// Writes `s` into `buf`; returns its length ([`STATE_LEN`]).
pub fn encode_state(s: &State, buf: &mut [u8; MAX_LEN]) -> usize {
    let mut w = Writer { buf, at: 0 };
    w.header(Kind::State, s.sequence, s.joints);
    w.bytes(&s.time_s.to_le_bytes());
    w.u8(s.session as u8);
    w.u8(s.quality as u8);
    w.u16(0);
    w.u32(s.round_trip_us);
    w.u32(s.missed);
    w.u32(0);
    w.f64s(&s.q);
    w.f64s(&s.qd);
    w.f64s(&s.tau_measured);
    w.f64s(&s.tau_external);
    w.f64s(&s.wrench_external);
    w.finish()
}

/// Reads a state message into `out`.
pub fn decode_state(buf: &[u8], out: &mut State) -> Result<(), DecodeError> {
    let (kind, sequence, joints) = peek(buf)?;
    if kind != Kind::State {
        return Err(DecodeError::Kind(kind as u16));
    }
    let mut r = Reader {
        buf,
        at: HEADER_LEN,
    };
    let time_s = f64::from_le_bytes(r.take());
    let session = match r.u8() {
        0 => Session::Idle,
        1 => Session::Monitoring,
        2 => Session::Commanding,
        _ => return Err(DecodeError::Field("session")),
    };
    let quality = match r.u8() {
        0 => Quality::Poor,
        1 => Quality::Fair,
        2 => Quality::Good,
        3 => Quality::Excellent,
        _ => return Err(DecodeError::Field("quality")),
    };
    r.u16();
    out.sequence = sequence;
    out.joints = joints;
    out.time_s = time_s;
    out.session = session;
    out.quality = quality;
    out.round_trip_us = r.u32();
    out.missed = r.u32();
    r.u32();
    r.f64s(&mut out.q);
    r.f64s(&mut out.qd);
    r.f64s(&mut out.tau_measured);
    r.f64s(&mut out.tau_external);
    r.f64s(&mut out.wrench_external);
    Ok(())
}

/// Writes `c` into `buf`; returns its length ([`COMMAND_LEN`]).
pub fn encode_command(c: &Command, buf: &mut [u8; MAX_LEN]) -> usize {
    let mut w = Writer { buf, at: 0 };
    w.header(Kind::Command, c.sequence, c.joints);
    w.u8(c.mode as u8);
    w.bytes(&[0; 7]);
    w.f64s(&c.tau);
    w.f64s(&c.q_hold);
    w.finish()
}

/// Reads a command message into `out`.
pub fn decode_command(buf: &[u8], out: &mut Command) -> Result<(), DecodeError> {
    let (kind, sequence, joints) = peek(buf)?;
    if kind != Kind::Command {
        return Err(DecodeError::Kind(kind as u16));
    }
    let mut r = Reader {
        buf,
        at: HEADER_LEN,
    };
    let mode = match r.u8() {
        0 => Mode::Hold,
        1 => Mode::Torque,
        _ => return Err(DecodeError::Field("mode")),
    };
    r.take::<7>();
    out.sequence = sequence;
    out.joints = joints;
    out.mode = mode;
    r.f64s(&mut out.tau);
    r.f64s(&mut out.q_hold);
    Ok(())
}
