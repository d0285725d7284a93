//! `robot-sim`: a [`SimulatedArm`] behind the wire protocol on a UDP socket, stepping in real
//! time, with fault injection. Each period k it sends state k, waits for the command that
//! echoes k until its deadline, applies it (or, while commands are missing, the last one for
//! `hold_after` periods, then its own hold), and integrates one period.
//!
//! The session is bound to the sender of the first hello whose model matches the arm's (a
//! mismatch is refused, naming the difference) and to a random token sent in every state:
//! hellos, commands and byes from any other address, and commands or byes without the token,
//! are refused and counted, never acted on. Commands pass the arm's safety layer
//! ([`SimulatedArm::apply`]). With a key every datagram carries an HMAC-SHA256 tag and a
//! hello must be fresh (its timestamp within [`protocol::HELLO_WINDOW_MS`] and later than the
//! last one accepted); without one only loopback is served.

use crate::arm::{Applied, SimulatedArm};
use crate::faults::{Direction, FaultKind, Injector};
use crate::protocol::{
    self, Command, Hello, Key, Kind, Quality, Refusal, RefusalReason, Session, State, MAX_LEN,
};
use std::collections::{BTreeMap, VecDeque};
use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How the simulated robot runs.
#[derive(Clone, Debug)]
pub struct ServerConfig {
    /// How long after sending state k the robot waits for command k (ours: 90 % of the
    /// period, so that it stays in real time).
    pub command_timeout: Duration,
    /// Periods the robot keeps applying the last command while commands are missing, before it
    /// holds its position with its own joint impedance (ours: 3).
    pub hold_after: u32,
    /// Stop after this much robot time [s] once a client connected (None: until stopped).
    pub duration: Option<f64>,
    /// The link's key: every datagram authenticated (HMAC-SHA256); None: loopback only.
    pub key: Option<Key>,
}

impl ServerConfig {
    /// The defaults for a control period.
    pub fn new(period: Duration) -> Self {
        Self {
            command_timeout: period.mul_f64(0.9),
            hold_after: 3,
            duration: None,
            key: None,
        }
    }
}

/// What the simulated robot saw and did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ServerSummary {
    /// Periods stepped.
    pub periods: u64,
    /// States sent (duplicates included, dropped ones not).
    pub states_sent: u64,
    /// Periods whose command arrived in time.
    pub commands_applied: u64,
    /// Commands that arrived after their period.
    pub commands_late: u64,
    /// Periods without their command.
    pub commands_missing: u64,
    /// Commands received twice.
    pub commands_duplicated: u64,
    /// Datagrams dropped as malformed.
    pub malformed: u64,
    /// Hellos refused because the client's model differs from the arm's.
    pub refused_hellos: u64,
    /// Datagrams from a sender other than the session's (hellos, commands, byes): refused.
    pub foreign: u64,
    /// Commands and byes from the session's address without its token: refused.
    pub bad_token: u64,
    /// Commands with a non-finite torque or position to hold, or a torque beyond twice the
    /// effort limit: refused, the robot held.
    pub commands_refused: u64,
    /// Commands with a torque beyond the effort limits: clamped.
    pub commands_clamped: u64,
    /// Commands whose torque step the robot limited.
    pub commands_rate_limited: u64,
    /// Commands refused by the joint-range reflex (the robot held).
    pub reflexes: u64,
    /// Datagrams whose authentication failed (keyed link: a bad or missing tag).
    pub unauthenticated: u64,
    /// Keyed hellos refused as replayed or stale.
    pub replayed_hellos: u64,
    /// Periods in the robot's own hold.
    pub hold_periods: u64,
    /// Faults injected, by kind (and `command_` for the command direction).
    pub injected: BTreeMap<String, u64>,
    /// Mean round trip, state sent → its command received [µs].
    pub mean_round_trip_us: f64,
}

struct Pending {
    due: Instant,
    len: usize,
    buf: [u8; MAX_LEN],
}

/// The simulated robot on its socket.
pub struct RobotSim {
    socket: UdpSocket,
    arm: SimulatedArm,
    cfg: ServerConfig,
    injector: Injector,
    client: Option<SocketAddr>,
    token: u64,
    last_hello_ms: u64,
    hello: Hello,
    out: [u8; MAX_LEN],
    buf: [u8; MAX_LEN + 1],
    queue: VecDeque<Pending>,
    held: Option<Pending>,
    last: Option<Command>,
    /// The summary so far.
    pub summary: ServerSummary,
}

impl RobotSim {
    /// Binds `addr` (e.g. `127.0.0.1:30200`, port 0 for any) with `arm`, `cfg` and
    /// `injector`; an address off loopback only with `cfg.key`.
    pub fn bind(
        addr: SocketAddr,
        arm: SimulatedArm,
        cfg: ServerConfig,
        injector: Injector,
    ) -> std::io::Result<Self> {
        if !addr.ip().is_loopback() && cfg.key.is_none() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::PermissionDenied,
                format!("{addr} is not a loopback address, and no key was given: off loopback every datagram must be authenticated (a key file on both sides)"),
            ));
        }
        let socket = UdpSocket::bind(addr)?;
        socket.set_nonblocking(true)?;
        let hello = Hello::of(arm.model());
        Ok(Self {
            socket,
            arm,
            cfg,
            injector,
            client: None,
            token: 0,
            last_hello_ms: 0,
            hello,
            out: [0; MAX_LEN],
            buf: [0; MAX_LEN + 1],
            queue: VecDeque::new(),
            held: None,
            last: None,
            summary: ServerSummary::default(),
        })
    }

    /// The bound address.
    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.socket.local_addr()
    }

    fn count(&mut self, kind: FaultKind, direction: Direction) {
        let key = match direction {
            Direction::State => kind.name().to_string(),
            Direction::Command => format!("command_{}", kind.name()),
        };
        *self.summary.injected.entry(key).or_default() += 1;
    }

    fn send_raw(&self, to: SocketAddr, buf: &[u8]) {
        let _ = self.socket.send_to(buf, to);
    }

    /// Sends `refusal` to `to`.
    fn refuse(&mut self, to: SocketAddr, refusal: &Refusal) {
        let len = protocol::encode_refusal(refusal, self.hello.joints, &mut self.out);
        let len = protocol::seal(&mut self.out, len, self.cfg.key.as_ref());
        let _ = self.socket.send_to(&self.out[..len], to);
    }

    /// The message inside the datagram of `len` bytes in the buffer (its tag checked on a keyed
    /// link), counted when it does not authenticate.
    fn opened(&mut self, len: usize) -> Option<usize> {
        match protocol::open(&self.buf[..len], self.cfg.key.as_ref()) {
            Ok(m) => Some(m.len()),
            Err(_) => {
                self.summary.unauthenticated += 1;
                None
            }
        }
    }

    /// A hello from `from`: binds the session if none is bound and the model matches (a fresh
    /// token), refuses it otherwise. Whether it bound the session.
    fn hello(&mut self, len: usize, from: SocketAddr) -> bool {
        if let Some(client) = self.client {
            if client != from {
                self.summary.foreign += 1;
                let busy = Refusal {
                    reason: RefusalReason::Busy,
                    joint: 0,
                    robot: 0.0,
                    client: 0.0,
                };
                self.refuse(from, &busy);
            }
            return false;
        }
        let mut h = self.hello;
        if protocol::decode_hello(&self.buf[..len], &mut h).is_err() {
            self.summary.malformed += 1;
            return false;
        }
        if self.cfg.key.is_some() {
            // Fresh: within the window of the robot's clock and later than the last accepted.
            let stamp = h.time_ms;
            let now = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_millis() as u64);
            if stamp.abs_diff(now) > protocol::HELLO_WINDOW_MS || stamp <= self.last_hello_ms {
                self.summary.replayed_hellos += 1;
                return false;
            }
            self.last_hello_ms = stamp;
        }
        if let Some(r) = h.differs(&self.hello) {
            self.summary.refused_hellos += 1;
            self.refuse(from, &r);
            return false;
        }
        self.client = Some(from);
        self.token = loop {
            let t: u64 = rand::random();
            if t != 0 {
                break t;
            }
        };
        true
    }

    /// Waits for a client's hello (until `stop`); false if stopped first.
    fn wait_for_client(&mut self, stop: &AtomicBool) -> std::io::Result<bool> {
        while !stop.load(Ordering::Relaxed) {
            crate::net::wait_readable(&self.socket, Duration::from_millis(50))?;
            if let Ok((len, from)) = self.socket.recv_from(&mut self.buf) {
                let Some(len) = self.opened(len) else {
                    continue;
                };
                match protocol::peek(&self.buf[..len]) {
                    Ok(h) if h.kind == Kind::Hello => {
                        if self.hello(len, from) {
                            return Ok(true);
                        }
                    }
                    Ok(_) => self.summary.foreign += 1,
                    Err(_) => self.summary.malformed += 1,
                }
            }
        }
        Ok(false)
    }

    /// Counts what the arm's safety layer did.
    fn applied(&mut self, a: Applied) {
        self.summary.commands_refused += a.refused as u64;
        self.summary.commands_clamped += a.clamped as u64;
        self.summary.commands_rate_limited += a.rate_limited as u64;
        self.summary.reflexes += a.reflex as u64;
    }

    /// Runs until `cfg.duration` of robot time after the client's hello, a bye, or `stop`.
    pub fn run(&mut self, stop: &AtomicBool) -> Result<ServerSummary, String> {
        if !self.wait_for_client(stop).map_err(|e| e.to_string())? {
            return Ok(self.summary.clone());
        }
        let period = Duration::from_secs_f64(self.arm.period());
        let start = Instant::now();
        let mut state = State::default();
        let mut frozen: Option<f64> = None;
        let mut missing_streak = 0u32;
        let mut recent: VecDeque<(bool, f64)> = VecDeque::with_capacity(101);
        let mut rtt_sum = 0.0;
        let mut rtt_n = 0u64;
        let mut session = Session::Monitoring;
        let mut command = Command::default();
        while !stop.load(Ordering::Relaxed) {
            let k = self.arm.periods();
            let t = k as f64 * self.arm.period();
            if self.cfg.duration.is_some_and(|d| t >= d - 1e-9) {
                break;
            }
            let tick = start + period * k as u32;
            if let Some(wait) = tick.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
            let Some(client) = self.client else { break };
            // The state, with the state faults.
            self.arm.state(session, &mut state);
            state.token = self.token;
            let (misses, rtt) = recent
                .iter()
                .fold((0u32, 0.0), |(m, r), (ok, x)| (m + !ok as u32, r + x));
            state.missed = misses;
            state.round_trip_us = (rtt / recent.len().max(1) as f64) as u32;
            state.quality = quality(
                misses,
                recent.len(),
                rtt / recent.len().max(1) as f64,
                self.arm.period(),
            );
            let inj = |s: &mut Self, kind| {
                let hit = s.injector.hits(kind, Direction::State, t);
                if hit.is_some() {
                    s.count(kind, Direction::State);
                }
                hit
            };
            if inj(self, FaultKind::FreezeClock).is_some() {
                state.time_s = *frozen.get_or_insert(state.time_s);
            } else {
                frozen = None;
            }
            if inj(self, FaultKind::NanState).is_some() {
                state.q[0] = f64::NAN;
            }
            if inj(self, FaultKind::OutOfRangeState).is_some() {
                state.q[0] = 1e3;
            }
            let stopped = inj(self, FaultKind::Stop).is_some();
            let dropped = inj(self, FaultKind::Drop).is_some();
            let delay = inj(self, FaultKind::Delay);
            let duplicate = inj(self, FaultKind::Duplicate).is_some();
            let reorder = self.held.is_none() && inj(self, FaultKind::Reorder).is_some();
            let corrupt = inj(self, FaultKind::Corrupt).is_some();
            let sent_at = Instant::now();
            if !stopped && !dropped {
                let mut p = Pending {
                    due: sent_at + Duration::from_secs_f64(delay.unwrap_or(0.0)),
                    len: 0,
                    buf: [0; MAX_LEN],
                };
                p.len = protocol::encode_state(&state, &mut p.buf);
                p.len = protocol::seal(&mut p.buf, p.len, self.cfg.key.as_ref());
                if corrupt {
                    let i = (k as usize * 7919) % (p.len - 4);
                    p.buf[i] ^= 0x5a;
                }
                let copies = 1 + duplicate as usize;
                for _ in 0..copies {
                    if reorder && self.held.is_none() {
                        self.held = Some(Pending { ..p });
                        break;
                    }
                    self.queue.push_back(Pending { ..p });
                    if let Some(h) = self.held.take() {
                        self.queue.push_back(h);
                    }
                }
            }
            self.flush(client);
            // The command for state k, until its deadline.
            let deadline = sent_at + self.cfg.command_timeout;
            let got = self.receive(k, deadline, &mut command, client)?;
            match got {
                true => {
                    let rtt = sent_at.elapsed().as_secs_f64() * 1e6;
                    rtt_sum += rtt;
                    rtt_n += 1;
                    recent.push_back((true, rtt));
                    missing_streak = 0;
                    self.summary.commands_applied += 1;
                    let a = self.arm.apply(Some(&command));
                    self.applied(a);
                    if a.refused || a.reflex {
                        command.mode = protocol::Mode::Hold;
                        self.summary.hold_periods += 1;
                        session = Session::Monitoring;
                    } else {
                        session = Session::Commanding;
                    }
                    self.last = Some(command);
                }
                false => {
                    recent.push_back((false, 0.0));
                    missing_streak += 1;
                    self.summary.commands_missing += 1;
                    if missing_streak <= self.cfg.hold_after && self.last.is_some() {
                        let last = self.last;
                        let a = self.arm.apply(last.as_ref());
                        // A repeat of a command refused when it came is not refused again.
                        self.applied(Applied {
                            refused: false,
                            ..a
                        });
                    } else {
                        let hold = self.last.map(|mut c| {
                            c.mode = protocol::Mode::Hold;
                            c
                        });
                        self.arm.apply(hold.as_ref());
                        self.summary.hold_periods += 1;
                        session = Session::Monitoring;
                    }
                }
            }
            if recent.len() > 100 {
                recent.pop_front();
            }
            self.arm.advance()?;
            self.summary.periods += 1;
            if self.client.is_none() {
                break;
            }
        }
        // The session's end, said to the client (which then ends without waiting).
        if let Some(client) = self.client {
            let len = protocol::encode_bye(self.hello.joints, self.token, &mut self.out);
            let len = protocol::seal(&mut self.out, len, self.cfg.key.as_ref());
            let _ = self.socket.send_to(&self.out[..len], client);
        }
        self.summary.mean_round_trip_us = if rtt_n > 0 {
            rtt_sum / rtt_n as f64
        } else {
            0.0
        };
        Ok(self.summary.clone())
    }

    fn flush(&mut self, client: SocketAddr) {
        let now = Instant::now();
        while self.queue.front().is_some_and(|p| p.due <= now) {
            let p = self.queue.pop_front().expect("a front");
            self.send_raw(client, &p.buf[..p.len]);
            self.summary.states_sent += 1;
        }
    }

    /// Receives until command k arrives or `deadline`; handles hellos, byes and late,
    /// duplicated or malformed datagrams.
    fn receive(
        &mut self,
        k: u64,
        deadline: Instant,
        command: &mut Command,
        client: SocketAddr,
    ) -> Result<bool, String> {
        let mut got = false;
        loop {
            self.flush(client);
            let now = Instant::now();
            let next_due = self.queue.front().map(|p| p.due);
            let until = match next_due {
                Some(d) if d < deadline => d,
                _ => deadline,
            };
            if now >= deadline && got {
                return Ok(true);
            }
            if now >= deadline {
                return Ok(false);
            }
            let (len, from) = match self.socket.recv_from(&mut self.buf) {
                Ok(x) => x,
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
                    crate::net::wait_readable(&self.socket, until.saturating_duration_since(now))
                        .map_err(|e| e.to_string())?;
                    continue;
                }
                Err(_) => continue,
            };
            let t = k as f64 * self.arm.period();
            let Some(len) = self.opened(len) else {
                continue;
            };
            let header = match protocol::peek(&self.buf[..len]) {
                Ok(h) => h,
                Err(_) => {
                    self.summary.malformed += 1;
                    continue;
                }
            };
            if header.kind == Kind::Hello {
                self.hello(len, from);
                continue;
            }
            if from != client {
                self.summary.foreign += 1;
                continue;
            }
            match header.kind {
                Kind::Bye | Kind::Command if header.token != self.token => {
                    self.summary.bad_token += 1;
                }
                Kind::Bye => {
                    self.client = None;
                    return Ok(got);
                }
                Kind::Command => {
                    let seq = header.sequence;
                    if self
                        .injector
                        .hits(FaultKind::Drop, Direction::Command, t)
                        .is_some()
                    {
                        self.count(FaultKind::Drop, Direction::Command);
                        continue;
                    }
                    if self
                        .injector
                        .hits(FaultKind::Corrupt, Direction::Command, t)
                        .is_some()
                    {
                        self.count(FaultKind::Corrupt, Direction::Command);
                        self.summary.malformed += 1;
                        continue;
                    }
                    let copies = 1 + self
                        .injector
                        .hits(FaultKind::Duplicate, Direction::Command, t)
                        .is_some() as usize;
                    if copies > 1 {
                        self.count(FaultKind::Duplicate, Direction::Command);
                    }
                    for _ in 0..copies {
                        if seq < k || (seq == k && got) {
                            if seq == k {
                                self.summary.commands_duplicated += 1;
                            } else {
                                self.summary.commands_late += 1;
                            }
                        } else if seq == k {
                            match protocol::decode_command(&self.buf[..len], command) {
                                Ok(()) if command.joints == self.arm.joints() => {
                                    got = true;
                                }
                                _ => self.summary.malformed += 1,
                            }
                        }
                    }
                    if got {
                        return Ok(true);
                    }
                }
                _ => self.summary.malformed += 1,
            }
        }
    }
}

/// A simulated robot for trial `cfg` on a free loopback port, in its own thread, running until
/// `server.duration` after its client's hello: its address and the thread, which returns the
/// summary.
pub fn spawn_local(
    cfg: &sim::TrialConfig,
    faults: crate::Faults,
    server: ServerConfig,
) -> Result<
    (
        SocketAddr,
        std::thread::JoinHandle<Result<ServerSummary, String>>,
    ),
    String,
> {
    let arm = SimulatedArm::new(cfg)?;
    let mut robot = RobotSim::bind(
        ([127, 0, 0, 1], 0).into(),
        arm,
        server,
        Injector::new(faults),
    )
    .map_err(|e| e.to_string())?;
    let addr = robot.local_addr().map_err(|e| e.to_string())?;
    let stop = AtomicBool::new(false);
    Ok((addr, std::thread::spawn(move || robot.run(&stop))))
}

/// The reported quality from the last periods' misses and mean round trip.
fn quality(misses: u32, of: usize, rtt_us: f64, period_s: f64) -> Quality {
    let miss = misses as f64 / of.max(1) as f64;
    let rtt = rtt_us * 1e-6 / period_s;
    if miss > 0.10 || rtt > 0.8 {
        Quality::Poor
    } else if miss > 0.02 || rtt > 0.5 {
        Quality::Fair
    } else if misses > 0 || rtt > 0.2 {
        Quality::Good
    } else {
        Quality::Excellent
    }
}
