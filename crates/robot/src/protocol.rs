//! The wire protocol (spec: `crates/robot/PROTOCOL.md`): fixed-size little-endian messages with
//! a magic, a version, a kind, a sequence counter, a session token and a CRC-32 over
//! everything before it. A client's [`Hello`] describes its model; the robot binds the session
//! to it (or sends a [`Refusal`] naming why not) and sends a [`State`] every period with the
//! session's token; the client answers each with a [`Command`] that echoes its sequence and the
//! token. Encoding and decoding allocate nothing.

/// The most joints a message carries (unused slots are zero).
pub const MAX_JOINTS: usize = 16;
/// The four bytes every message starts with.
pub const MAGIC: [u8; 4] = *b"RDNT";
/// The protocol version this crate speaks.
pub const VERSION: u16 = 2;
/// Bytes of the header: magic, version, kind, sequence, joints, flags, reserved, token.
pub const HEADER_LEN: usize = 32;
/// Bytes of a hello (client → robot: its model's joints, to be matched).
pub const HELLO_LEN: usize = HEADER_LEN + 3 * 8 * MAX_JOINTS + 4 * MAX_JOINTS + 4;
/// Bytes of a bye (client → robot: end the session).
pub const BYE_LEN: usize = HEADER_LEN + 4;
/// Bytes of a refusal (robot → a client it will not serve).
pub const REFUSAL_LEN: usize = HEADER_LEN + 24 + 4;
/// Bytes of a state message.
pub const STATE_LEN: usize = HEADER_LEN + 24 + 4 * 8 * MAX_JOINTS + 6 * 8 + 4;
/// Bytes of a command message.
pub const COMMAND_LEN: usize = HEADER_LEN + 8 + 2 * 8 * MAX_JOINTS + 4;
/// Bytes of the HMAC-SHA256 tag a keyed message carries after its CRC.
pub const MAC_LEN: usize = 32;
/// The largest message (a keyed state).
pub const MAX_LEN: usize = STATE_LEN + MAC_LEN;
/// The header flag of a keyed message (an HMAC-SHA256 tag follows the CRC).
pub const FLAG_MAC: u16 = 1;
/// The offset of the flags in the header.
const FLAGS_AT: usize = 18;
/// How far a keyed hello's timestamp may be from the robot's clock [ms] (ours).
pub const HELLO_WINDOW_MS: u64 = 5_000;

/// A shared key: both sides of a keyed link hold it; every datagram carries an HMAC-SHA256 tag
/// under it.
#[derive(Clone)]
pub struct Key(hmac::Hmac<sha2::Sha256>);

impl std::fmt::Debug for Key {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Key(…)")
    }
}

impl Key {
    /// A key of 32 bytes or more.
    pub fn new(bytes: &[u8]) -> Result<Self, String> {
        use hmac::Mac;
        if bytes.len() < 32 {
            return Err(format!("{} bytes: a key has at least 32", bytes.len()));
        }
        Ok(Self(
            hmac::Hmac::<sha2::Sha256>::new_from_slice(bytes).map_err(|e| e.to_string())?,
        ))
    }

    /// The key in a file of 64 or more hex digits (`openssl rand -hex 32 > link.key`), at most
    /// 4 KiB; errors name the file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, String> {
        let at = |e: String| format!("{}: {e}", path.display());
        let text = rbd::read_text(path, 4096, "a key file").map_err(at)?;
        let hex = text.trim();
        if hex.len() % 2 != 0 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
            return Err(at(format!(
                "not a key: expected hex digits (64 or more), got {} characters",
                hex.len()
            )));
        }
        let bytes: Vec<u8> = (0..hex.len())
            .step_by(2)
            .map(|i| u8::from_str_radix(&hex[i..i + 2], 16).expect("hex digits"))
            .collect();
        Self::new(&bytes).map_err(at)
    }

    fn tag(&self, bytes: &[u8]) -> [u8; MAC_LEN] {
        use hmac::Mac;
        let mut m = self.0.clone();
        m.update(bytes);
        m.finalize().into_bytes().into()
    }
}

/// Seals the message of `len` bytes in `buf` under `key` (sets [`FLAG_MAC`], renews the CRC,
/// appends the tag); returns its new length. Without a key, the message as it is.
pub fn seal(buf: &mut [u8; MAX_LEN], len: usize, key: Option<&Key>) -> usize {
    let Some(key) = key else {
        return len;
    };
    let flags = u16::from_le_bytes([buf[FLAGS_AT], buf[FLAGS_AT + 1]]) | FLAG_MAC;
    buf[FLAGS_AT..FLAGS_AT + 2].copy_from_slice(&flags.to_le_bytes());
    let crc = crc32fast::hash(&buf[..len - 4]);
    buf[len - 4..len].copy_from_slice(&crc.to_le_bytes());
    let tag = key.tag(&buf[..len]);
    buf[len..len + MAC_LEN].copy_from_slice(&tag);
    len + MAC_LEN
}

/// The message inside a received datagram: with a key, its tag checked (in constant time) and
/// removed; without one, a keyed datagram is refused (it cannot be checked).
pub fn open<'a>(buf: &'a [u8], key: Option<&Key>) -> Result<&'a [u8], DecodeError> {
    if buf.len() < BYE_LEN {
        return Err(DecodeError::Length(buf.len()));
    }
    let keyed = u16::from_le_bytes([buf[FLAGS_AT], buf[FLAGS_AT + 1]]) & FLAG_MAC != 0;
    match key {
        None if keyed => Err(DecodeError::Mac),
        None => Ok(buf),
        Some(_) if !keyed || buf.len() < BYE_LEN + MAC_LEN => Err(DecodeError::Mac),
        Some(key) => {
            use hmac::Mac;
            let (body, tag) = buf.split_at(buf.len() - MAC_LEN);
            let mut m = key.0.clone();
            m.update(body);
            m.verify_slice(tag).map_err(|_| DecodeError::Mac)?;
            Ok(body)
        }
    }
}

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
    /// Robot → client: the session is refused, and why.
    Refusal = 5,
}

/// A client's hello: its model's joints, which the robot compares with its own before it
/// binds the session (a controller for another arm is refused at the door).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hello {
    /// Joints n.
    pub joints: usize,
    /// The client's clock when it sent the hello [ms since the Unix epoch] (the header's
    /// sequence field): a keyed robot refuses an old or replayed one.
    pub time_ms: u64,
    /// Lower position limits [rad or m].
    pub lower: [f64; MAX_JOINTS],
    /// Upper position limits [rad or m].
    pub upper: [f64; MAX_JOINTS],
    /// Effort limits [N·m or N].
    pub effort: [f64; MAX_JOINTS],
    /// FNV-1a hashes of the joint names ([`name_hash`]).
    pub names: [u32; MAX_JOINTS],
}

impl Hello {
    /// The hello of a controller for `model` (at most [`MAX_JOINTS`] joints), unstamped.
    pub fn of(model: &rbd::Model) -> Self {
        let mut h = Self {
            joints: model.nv().min(MAX_JOINTS),
            time_ms: 0,
            lower: [0.0; MAX_JOINTS],
            upper: [0.0; MAX_JOINTS],
            effort: [0.0; MAX_JOINTS],
            names: [0; MAX_JOINTS],
        };
        for (j, joint) in model.joints.iter().take(MAX_JOINTS).enumerate() {
            h.lower[j] = joint.limits.lower;
            h.upper[j] = joint.limits.upper;
            h.effort[j] = joint.limits.effort;
            h.names[j] = name_hash(&joint.name);
        }
        h
    }

    /// The first difference from the robot's own hello `robot`, as a refusal; None if they
    /// describe the same arm (limits equal to 1e-9 relative).
    pub fn differs(&self, robot: &Hello) -> Option<Refusal> {
        let refusal = |reason, joint: usize, r: f64, c: f64| Refusal {
            reason,
            joint,
            robot: r,
            client: c,
        };
        if self.joints != robot.joints {
            return Some(refusal(
                RefusalReason::Joints,
                0,
                robot.joints as f64,
                self.joints as f64,
            ));
        }
        let same = |a: f64, b: f64| a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0);
        for j in 0..self.joints {
            if self.names[j] != robot.names[j] {
                return Some(refusal(RefusalReason::Name, j, 0.0, 0.0));
            }
            for (reason, r, c) in [
                (RefusalReason::Lower, robot.lower[j], self.lower[j]),
                (RefusalReason::Upper, robot.upper[j], self.upper[j]),
                (RefusalReason::Effort, robot.effort[j], self.effort[j]),
            ] {
                if !same(r, c) {
                    return Some(refusal(reason, j, r, c));
                }
            }
        }
        None
    }
}

/// The FNV-1a hash of a joint name, as a hello carries it.
pub fn name_hash(name: &str) -> u32 {
    name.bytes().fold(0x811c_9dc5, |h: u32, b| {
        (h ^ b as u32).wrapping_mul(0x0100_0193)
    })
}

/// Why a robot refused a session.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RefusalReason {
    /// Another client holds the session.
    Busy = 1,
    /// The joint counts differ (values: the robot's, the client's).
    Joints = 2,
    /// A joint's name differs.
    Name = 3,
    /// A joint's lower limit differs.
    Lower = 4,
    /// A joint's upper limit differs.
    Upper = 5,
    /// A joint's effort limit differs.
    Effort = 6,
}

/// A robot's refusal of a session: why, at which joint, the robot's value and the client's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refusal {
    /// Why.
    pub reason: RefusalReason,
    /// The joint (index), where a joint differs.
    pub joint: usize,
    /// The robot's value.
    pub robot: f64,
    /// The client's value.
    pub client: f64,
}

impl Refusal {
    /// What the refusal says, with the client's joint names.
    pub fn describe(&self, joint_names: &[String]) -> String {
        let j = self.joint;
        let name = joint_names.get(j).map_or("?", String::as_str);
        let what = match self.reason {
            RefusalReason::Busy => return "another client holds the robot's session".into(),
            RefusalReason::Joints => {
                return format!(
                    "the robot has {} joints, this controller's model {}",
                    self.robot, self.client
                )
            }
            RefusalReason::Name => {
                return format!("joint {j} ({name}) has another name at the robot")
            }
            RefusalReason::Lower => "lower limit",
            RefusalReason::Upper => "upper limit",
            RefusalReason::Effort => "effort limit",
        };
        format!(
            "joint {j} ({name}): {what} {} at the robot, {} in this controller's model",
            self.robot, self.client
        )
    }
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
    /// The session's token, drawn by the robot when it binds the session.
    pub token: u64,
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
            token: 0,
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
    /// The session's token, echoed from the states.
    pub token: u64,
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
            token: 0,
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
    /// A keyed message whose tag does not verify, one without a tag on a keyed link, or a keyed
    /// one on a link without a key.
    #[error("message authentication failed")]
    Mac,
}

impl DecodeError {
    /// The kind of malformation, for counts by reason.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Length(_) => "length",
            Self::Magic => "magic",
            Self::Version(_) => "version",
            Self::Kind(_) => "kind",
            Self::Checksum => "checksum",
            Self::Joints(_) => "joints",
            Self::Field(_) => "field",
            Self::Mac => "mac",
        }
    }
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
    fn header(&mut self, kind: Kind, sequence: u64, joints: usize, token: u64) {
        self.bytes(&MAGIC);
        self.u16(VERSION);
        self.u16(kind as u16);
        self.u64(sequence);
        self.u16(joints as u16);
        self.u16(0);
        self.u32(0);
        self.u64(token);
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

/// A datagram's header, checked (length for its kind, magic, version, CRC, joints).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Header {
    /// What it is.
    pub kind: Kind,
    /// Its sequence.
    pub sequence: u64,
    /// Joints n.
    pub joints: usize,
    /// The session token (0 in a hello).
    pub token: u64,
}

/// The header of a datagram, checked (length for its kind, magic, version, CRC, joints).
pub fn peek(buf: &[u8]) -> Result<Header, DecodeError> {
    if buf.len() < BYE_LEN {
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
        4 => (Kind::Bye, BYE_LEN),
        5 => (Kind::Refusal, REFUSAL_LEN),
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
    if r.u16() & !FLAG_MAC != 0 {
        return Err(DecodeError::Field("flags"));
    }
    r.u32();
    let token = r.u64();
    Ok(Header {
        kind,
        sequence,
        joints,
        token,
    })
}

/// Writes a hello into `buf` (its stamp in the sequence field); returns its length
/// ([`HELLO_LEN`]).
pub fn encode_hello(h: &Hello, buf: &mut [u8; MAX_LEN]) -> usize {
    let mut w = Writer { buf, at: 0 };
    w.header(Kind::Hello, h.time_ms, h.joints, 0);
    w.f64s(&h.lower);
    w.f64s(&h.upper);
    w.f64s(&h.effort);
    for x in h.names {
        w.u32(x);
    }
    w.finish()
}

/// Reads a hello.
pub fn decode_hello(buf: &[u8], out: &mut Hello) -> Result<(), DecodeError> {
    let h = peek(buf)?;
    if h.kind != Kind::Hello {
        return Err(DecodeError::Kind(h.kind as u16));
    }
    let mut r = Reader {
        buf,
        at: HEADER_LEN,
    };
    out.joints = h.joints;
    out.time_ms = h.sequence;
    r.f64s(&mut out.lower);
    r.f64s(&mut out.upper);
    r.f64s(&mut out.effort);
    for x in &mut out.names {
        *x = r.u32();
    }
    Ok(())
}

/// Writes a bye of session `token` into `buf`; returns its length ([`BYE_LEN`]).
pub fn encode_bye(joints: usize, token: u64, buf: &mut [u8; MAX_LEN]) -> usize {
    let mut w = Writer { buf, at: 0 };
    w.header(Kind::Bye, 0, joints, token);
    w.finish()
}

/// Writes a refusal into `buf`; returns its length ([`REFUSAL_LEN`]).
pub fn encode_refusal(f: &Refusal, joints: usize, buf: &mut [u8; MAX_LEN]) -> usize {
    let mut w = Writer { buf, at: 0 };
    w.header(Kind::Refusal, 0, joints, 0);
    w.u16(f.reason as u16);
    w.u16(f.joint as u16);
    w.u32(0);
    w.f64s(&[f.robot, f.client]);
    w.finish()
}

/// Reads a refusal.
pub fn decode_refusal(buf: &[u8]) -> Result<Refusal, DecodeError> {
    let h = peek(buf)?;
    if h.kind != Kind::Refusal {
        return Err(DecodeError::Kind(h.kind as u16));
    }
    let mut r = Reader {
        buf,
        at: HEADER_LEN,
    };
    let reason = match r.u16() {
        1 => RefusalReason::Busy,
        2 => RefusalReason::Joints,
        3 => RefusalReason::Name,
        4 => RefusalReason::Lower,
        5 => RefusalReason::Upper,
        6 => RefusalReason::Effort,
        _ => return Err(DecodeError::Field("reason")),
    };
    let joint = r.u16() as usize;
    r.u32();
    let mut v = [0.0; 2];
    r.f64s(&mut v);
    Ok(Refusal {
        reason,
        joint,
        robot: v[0],
        client: v[1],
    })
}

/// Writes `s` into `buf`; returns its length ([`STATE_LEN`]).
pub fn encode_state(s: &State, buf: &mut [u8; MAX_LEN]) -> usize {
    let mut w = Writer { buf, at: 0 };
    w.header(Kind::State, s.sequence, s.joints, s.token);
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
    let Header {
        kind,
        sequence,
        joints,
        token,
    } = peek(buf)?;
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
    out.token = token;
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
    w.header(Kind::Command, c.sequence, c.joints, c.token);
    w.u8(c.mode as u8);
    w.bytes(&[0; 7]);
    w.f64s(&c.tau);
    w.f64s(&c.q_hold);
    w.finish()
}

/// Reads a command message into `out`.
pub fn decode_command(buf: &[u8], out: &mut Command) -> Result<(), DecodeError> {
    let Header {
        kind,
        sequence,
        joints,
        token,
    } = peek(buf)?;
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
    out.token = token;
    out.mode = mode;
    r.f64s(&mut out.tau);
    r.f64s(&mut out.q_hold);
    Ok(())
}
