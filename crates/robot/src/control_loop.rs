//! The controller in a real-time loop against any [`TorqueRobot`]: every state is checked
//! before it reaches the controller (sequence, clock, finite, in range), a watchdog trips when
//! no valid state came for `watchdog_periods` periods and ramps the command to a safe one
//! (gravity compensation with joint damping at the last valid state), and recovers after
//! `recover_periods` valid states; every command is rate-limited and saturated. States that do
//! not advance (repeated, older, a sequence or clock jump beyond its window, invalid) never
//! reach the controller; when none advanced for `stall_s` the run ends, and it always ends by
//! its wall-clock deadline. Everything is preallocated in [`ControlLoop::new`]:
//! [`ControlLoop::step`] allocates nothing.

use crate::protocol::{Command, Mode, Session, State};
use crate::robot::{RobotError, TorqueRobot};
use crate::stats::Latency;
use nalgebra::DVector;
use serde::Serialize;
use sim::{Measures, TaskMeasures, TrialConfig};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// The loop's safety settings (every value ours).
#[derive(Clone, Debug, PartialEq)]
pub struct LoopConfig {
    /// Periods without a valid state after which the watchdog trips.
    pub watchdog_periods: u32,
    /// Consecutive valid states after a trip before the controller takes over again.
    pub recover_periods: u32,
    /// Time to ramp between the controller's and the safe command [s].
    pub ramp_s: f64,
    /// Largest change of a joint's torque per second [N·m/s]; default 10 τ̄ per second
    /// (τ̄ in 0.1 s), or the controller's `limits.torque_rate`.
    pub torque_rate: Vec<f64>,
    /// Joint damping of the safe command [N·m·s/rad]; default the generic joint impedance's.
    pub safe_damping: Vec<f64>,
    /// How far outside its limits a measured joint position is still accepted [rad or m].
    pub range_margin: f64,
    /// Largest accepted |q̇| per joint: 2 × the velocity limit.
    pub velocity_bound: Vec<f64>,
    /// Longest time without a valid state that advances before the run ends [s].
    pub stall_s: f64,
    /// Largest accepted step of the state sequence [periods]; a larger one is refused.
    pub sequence_window: u64,
    /// Largest accepted step of the robot's clock between valid states [s].
    pub clock_window_s: f64,
    /// Time past the duration the run may take by the wall clock, whatever arrives [s].
    pub deadline_margin_s: f64,
    /// Share of commands from a faulted controller step above which the run failed.
    pub max_fault_share: f64,
}

impl LoopConfig {
    /// The defaults for `controller`'s model.
    pub fn new(controller: &control::Controller) -> Self {
        let m = controller.model();
        let effort = m.effort_limits();
        let rate = controller
            .torque_rate_limit
            .map(|r| vec![r; m.nv()])
            .unwrap_or_else(|| effort.iter().map(|e| 10.0 * e).collect());
        let mut data = rbd::Data::new(m);
        let mass = rbd::crba(m, &mut data, &controller.joint.rest).clone();
        let (_, damping) = control::sizing::joint(m, &mass);
        Self {
            watchdog_periods: 3,
            recover_periods: 10,
            ramp_s: 0.1,
            torque_rate: rate,
            safe_damping: damping,
            range_margin: 0.2,
            stall_s: 0.5,
            sequence_window: 1000,
            clock_window_s: 1.0,
            deadline_margin_s: 1.0,
            max_fault_share: 0.01,
            velocity_bound: m
                .joints
                .iter()
                .map(|j| {
                    let v = j.limits.velocity;
                    if v.is_finite() && v > 0.0 {
                        2.0 * v
                    } else {
                        100.0
                    }
                })
                .collect(),
        }
    }
}

/// What the loop saw, did and measured.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct LoopSummary {
    /// States received and valid.
    pub states: u64,
    /// Commands sent.
    pub commands: u64,
    /// States missing in the sequence.
    pub lost: u64,
    /// Datagrams dropped as malformed (bad length, magic, version, checksum, joints, token).
    pub malformed: u64,
    /// The same, by why.
    pub dropped: crate::udp::Dropped,
    /// States refused for a sequence step beyond the window.
    pub sequence_jumps: u64,
    /// States refused for a clock step beyond the window.
    pub clock_jumps: u64,
    /// States received twice.
    pub duplicates: u64,
    /// States older than one already received.
    pub reordered: u64,
    /// States with a non-finite value.
    pub rejected_non_finite: u64,
    /// States with a joint position or velocity out of range.
    pub rejected_out_of_range: u64,
    /// States whose clock did not advance.
    pub stale: u64,
    /// Watchdog trips.
    pub watchdog_trips: u64,
    /// Recoveries after a trip.
    pub recoveries: u64,
    /// Longest time from the last valid state to a trip [ms].
    pub max_detection_ms: f64,
    /// Commands sent while the safe command had any weight.
    pub safe_commands: u64,
    /// Commands where the rate limit acted.
    pub rate_limited: u64,
    /// Commands where a joint hit its torque limit.
    pub saturated: u64,
    /// Controller steps that faulted (their safe torque was used).
    pub controller_faults: u64,
    /// Loop latency, state received → command sent.
    pub latency: Latency,
    /// Commands sent later than one period after their state.
    pub deadline_misses: u64,
    /// The control period [s].
    pub period_s: f64,
    /// The robot's clock at the last valid state [s].
    pub robot_time_s: f64,
    /// The robot's session at the last valid state.
    pub session: &'static str,
    /// The trial's measures over the valid states after `settle` (the frame's position from
    /// the measured q; the force from the robot's external-wrench estimate).
    pub measures: Measures,
}

/// How [`ControlLoop::run`] ended, each with its exit status (`redundancy control`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ended {
    /// The robot's clock reached the duration (status 0).
    Duration,
    /// The stop flag was set (Ctrl-C; status 0).
    Stopped,
    /// Nothing came from the robot for the stall time, or no valid state before the give-up
    /// time (status 3).
    Lost,
    /// Datagrams came but no valid state advanced for the stall time: repeated, older,
    /// frozen, non-finite or out of range (status 4).
    Stall,
    /// As a stall, the last refused states having jumped in sequence or clock beyond their
    /// window (status 5).
    Jump,
    /// The wall-clock deadline passed before the robot's clock reached the duration (status 8).
    Deadline,
    /// The robot ended the session (its bye) within the stall time of the duration (status 0).
    Closed,
    /// The robot ended the session earlier (status 9).
    ClosedEarly,
}

impl Ended {
    /// The exit status of `redundancy control` (documented in `crates/robot/PROTOCOL.md`).
    pub fn status(self) -> i32 {
        match self {
            Self::Duration | Self::Stopped | Self::Closed => 0,
            Self::ClosedEarly => 9,
            Self::Lost => 3,
            Self::Stall => 4,
            Self::Jump => 5,
            Self::Deadline => 8,
        }
    }
}

/// The loop: controller, checks, watchdog and log, preallocated.
pub struct ControlLoop {
    controller: control::Controller,
    client: sim::Client,
    measures: TaskMeasures,
    cfg: LoopConfig,
    period: f64,
    n: usize,
    lower: Vec<f64>,
    upper: Vec<f64>,
    limit: Vec<f64>,
    data: rbd::Data,
    state: State,
    command: Command,
    q: DVector<f64>,
    qd: DVector<f64>,
    q_valid: DVector<f64>,
    qd_valid: DVector<f64>,
    /// The client's joint position set point ([`sim::Client::setpoint`]), sent as `q_hold`.
    q_set: DVector<f64>,
    qd_set: DVector<f64>,
    sent: DVector<f64>,
    tau: Vec<f64>,
    last_tau: Vec<f64>,
    sent_any: bool,
    seen: Option<u64>,
    last_time: f64,
    last_valid: Option<Instant>,
    /// When a datagram last came, valid or not (garbage included): the same instant as
    /// `last_valid` for a valid one, so a robot that goes quiet is never judged still heard.
    last_heard: Option<Instant>,
    jumping: bool,
    invalid_streak: u32,
    valid_streak: u32,
    tripped: bool,
    alpha: f64,
    latencies: Vec<f64>,
    log: Vec<f64>,
    width: usize,
    /// The summary so far.
    pub summary: LoopSummary,
}

impl ControlLoop {
    /// The loop of trial `cfg`'s controller (built as [`sim::run_trial`] builds it), for at
    /// most `max_steps` logged steps.
    pub fn new(cfg: &TrialConfig, max_steps: usize) -> Result<Self, String> {
        let s = sim::setup(cfg).map_err(|e| e.to_string())?;
        let controller = s.stepper.controller;
        let loop_cfg = LoopConfig::new(&controller);
        let m = controller.model();
        let n = m.nv();
        if n > crate::protocol::MAX_JOINTS {
            return Err(format!(
                "{n} joints: the wire carries at most {}",
                crate::protocol::MAX_JOINTS
            ));
        }
        let width = sim::series_columns(m).len();
        Ok(Self {
            lower: m.joints.iter().map(|j| j.limits.lower).collect(),
            upper: m.joints.iter().map(|j| j.limits.upper).collect(),
            limit: controller.torque_limit.iter().copied().collect(),
            data: rbd::Data::new(m),
            client: s.stepper.client,
            measures: s.measures,
            cfg: loop_cfg,
            period: cfg.control_dt,
            n,
            state: State::default(),
            command: Command {
                joints: n,
                ..Command::default()
            },
            q: DVector::zeros(n),
            qd: DVector::zeros(n),
            q_valid: controller.joint.rest.clone(),
            qd_valid: DVector::zeros(n),
            q_set: controller.joint.rest.clone(),
            qd_set: DVector::zeros(n),
            sent: DVector::zeros(n),
            tau: vec![0.0; n],
            last_tau: vec![0.0; n],
            sent_any: false,
            seen: None,
            last_time: f64::NEG_INFINITY,
            last_valid: None,
            last_heard: None,
            jumping: false,
            invalid_streak: 0,
            valid_streak: 0,
            tripped: false,
            alpha: 1.0,
            latencies: Vec::with_capacity(max_steps),
            log: Vec::with_capacity(max_steps * width),
            width,
            controller,
            summary: LoopSummary {
                period_s: cfg.control_dt,
                ..LoopSummary::default()
            },
        })
    }

    /// Replaces the safety settings.
    pub fn set_config(&mut self, cfg: LoopConfig) {
        self.cfg = cfg;
    }

    /// The safety settings in force.
    pub fn config(&self) -> &LoopConfig {
        &self.cfg
    }

    /// The controller.
    pub fn controller(&self) -> &control::Controller {
        &self.controller
    }

    /// The last command sent.
    pub fn last_command(&self) -> &Command {
        &self.command
    }

    /// The series logged so far: rows of [`sim::series_columns`] of the controller's model.
    pub fn log(&self) -> impl Iterator<Item = &[f64]> {
        self.log.chunks_exact(self.width)
    }

    fn trip(&mut self) {
        if !self.tripped {
            self.tripped = true;
            self.valid_streak = 0;
            self.summary.watchdog_trips += 1;
            if let Some(t) = self.last_valid {
                let ms = t.elapsed().as_secs_f64() * 1e3;
                self.summary.max_detection_ms = self.summary.max_detection_ms.max(ms);
            }
        }
    }

    /// Whether the received state is valid; counts why not.
    fn check(&mut self) -> bool {
        let s = &self.state;
        let n = self.n;
        let finite = s.q[..n]
            .iter()
            .chain(&s.qd[..n])
            .chain(&s.tau_measured[..n])
            .chain(&s.wrench_external)
            .all(|x| x.is_finite())
            && s.time_s.is_finite();
        if !finite {
            self.summary.rejected_non_finite += 1;
            return false;
        }
        let m = self.cfg.range_margin;
        let in_range = (0..n).all(|j| {
            s.q[j] >= self.lower[j] - m
                && s.q[j] <= self.upper[j] + m
                && s.qd[j].abs() <= self.cfg.velocity_bound[j]
        });
        if !in_range {
            self.summary.rejected_out_of_range += 1;
            return false;
        }
        if s.time_s <= self.last_time {
            self.summary.stale += 1;
            return false;
        }
        if self.last_time.is_finite() && s.time_s - self.last_time > self.cfg.clock_window_s {
            self.summary.clock_jumps += 1;
            self.jumping = true;
            return false;
        }
        true
    }

    /// Trips the watchdog once no valid state came for its periods.
    fn watch(&mut self) {
        let w = self.period * self.cfg.watchdog_periods as f64;
        if self
            .last_valid
            .is_some_and(|t| t.elapsed().as_secs_f64() >= w)
        {
            self.trip();
        }
    }

    /// One iteration: waits up to one period for a state, answers it. Returns whether a state
    /// came. Allocates nothing.
    pub fn step(&mut self, robot: &mut dyn TorqueRobot) -> Result<bool, RobotError> {
        let timeout = Duration::from_secs_f64(self.period);
        let came = robot.read(timeout, &mut self.state)?;
        let received = Instant::now();
        let malformed = self.summary.malformed;
        self.summary.dropped = robot.dropped();
        self.summary.malformed = self.summary.dropped.total();
        // Garbage is something heard: a stall, not a lost robot.
        if came || self.summary.malformed > malformed {
            self.last_heard = Some(received);
        }
        if !came {
            self.watch();
            return Ok(false);
        }
        let seq = self.state.sequence;
        match self.seen {
            Some(last) if seq == last => {
                self.summary.duplicates += 1;
                self.watch();
                return Ok(true);
            }
            Some(last) if seq < last => {
                self.summary.reordered += 1;
                self.summary.lost = self.summary.lost.saturating_sub(1);
                self.watch();
                return Ok(true);
            }
            Some(last) if seq - last > self.cfg.sequence_window => {
                self.summary.sequence_jumps += 1;
                self.jumping = true;
                self.watch();
                return Ok(true);
            }
            Some(last) => self.summary.lost += seq - last - 1,
            None => {}
        }
        self.seen = Some(seq);
        let valid = self.check();
        let n = self.n;
        if valid {
            self.invalid_streak = 0;
            self.jumping = false;
            self.last_time = self.state.time_s;
            self.last_valid = Some(received);
            self.summary.states += 1;
            self.summary.robot_time_s = self.state.time_s;
            self.q.as_mut_slice().copy_from_slice(&self.state.q[..n]);
            self.qd.as_mut_slice().copy_from_slice(&self.state.qd[..n]);
            let k = seq as usize;
            self.client.velocity(k, &self.q, &mut self.qd);
            // The position sent with the torque (the robot's set point and fallback hold).
            self.client
                .setpoint(k, &self.q, &mut self.q_set, &mut self.qd_set);
            self.q_valid.copy_from(&self.q);
            self.qd_valid.copy_from(&self.qd);
            if self.tripped {
                self.valid_streak += 1;
                if self.valid_streak >= self.cfg.recover_periods {
                    self.tripped = false;
                    self.summary.recoveries += 1;
                    self.controller.reset();
                }
            }
            let t = self.state.time_s;
            if self.controller.step(&self.q, &self.qd, t).is_err() {
                self.summary.controller_faults += 1;
            }
            // The FRI-like client's averaging and delay, as in the in-process trial.
            self.client
                .send(k, &self.controller.command().tau, &mut self.sent);
            self.tau.copy_from_slice(self.sent.as_slice());
            self.summary.session = match self.state.session {
                Session::Idle => "idle",
                Session::Monitoring => "monitoring",
                Session::Commanding => "commanding",
            };
        } else {
            self.invalid_streak += 1;
            if self.invalid_streak >= self.cfg.watchdog_periods {
                self.trip();
            }
        }
        // Blend towards the safe command while tripped (or invalid), back when recovered.
        let target = if self.tripped || !valid { 0.0 } else { 1.0 };
        let da = self.period / self.cfg.ramp_s.max(self.period);
        self.alpha = if target > self.alpha {
            (self.alpha + da).min(1.0)
        } else if target < self.alpha {
            (self.alpha - da).max(0.0)
        } else {
            target
        };
        let g = rbd::gravity(self.controller.model(), &mut self.data, &self.q_valid);
        let mut limited = false;
        let mut saturated = false;
        for j in 0..n {
            let safe = g[j] - self.cfg.safe_damping[j] * self.qd_valid[j];
            let ctrl = if valid { self.tau[j] } else { self.last_tau[j] };
            let mut x = self.alpha * ctrl + (1.0 - self.alpha) * safe;
            if !x.is_finite() {
                x = if safe.is_finite() { safe } else { 0.0 };
            }
            if self.sent_any {
                let step = self.cfg.torque_rate[j] * self.period;
                let d = x - self.last_tau[j];
                if d.abs() > step {
                    x = self.last_tau[j] + step.copysign(d);
                    limited = true;
                }
            }
            if x.abs() > self.limit[j] {
                x = self.limit[j].copysign(x);
                saturated = true;
            }
            self.command.tau[j] = x;
            self.command.q_hold[j] = self.q_set[j];
        }
        self.last_tau[..n].copy_from_slice(&self.command.tau[..n]);
        self.command.sequence = seq;
        self.command.joints = n;
        self.command.mode = Mode::Torque;
        robot.write(&self.command)?;
        let latency = received.elapsed().as_secs_f64();
        self.sent_any = true;
        self.summary.commands += 1;
        self.summary.rate_limited += limited as u64;
        self.summary.saturated += saturated as u64;
        self.summary.safe_commands += (self.alpha < 1.0) as u64;
        self.summary.deadline_misses += (latency > self.period) as u64;
        if self.latencies.len() < self.latencies.capacity() {
            self.latencies.push(latency);
        }
        if valid {
            let t = self.state.time_s;
            let pos = self.controller.command().pose.translation;
            let force = nalgebra::Vector3::new(
                self.state.wrench_external[0],
                self.state.wrench_external[1],
                self.state.wrench_external[2],
            );
            let m = &mut self.measures;
            let power = m.accumulator.add(
                t >= m.settle,
                &mut self.controller,
                &pos,
                &force,
                None,
                &m.expected,
                &self.q,
                &self.qd_valid,
                &self.q,
            );
            if self.log.len() + self.width <= self.log.capacity() {
                let cmd = self.controller.command();
                // One motion; the wire carries no environment reading.
                let row = sim::SeriesRow {
                    t,
                    q: &self.state.q[..n],
                    qd: &self.state.qd[..n],
                    tau: &self.command.tau[..n],
                    position: pos.into(),
                    target: cmd.target.position.into(),
                    force: force.into(),
                    conflict_power_w: power,
                    tau_task: cmd.tau_task.as_slice(),
                    tau_null: cmd.tau_joint_projected.as_slice(),
                    damped: cmd.projector.is_damped(),
                    saturated: cmd.saturated,
                    motion: 0,
                    reading: None,
                    tank_energy_j: cmd.tank_energy,
                    tank_valve: cmd.tank_valve,
                };
                self.log.extend(row.values());
            }
        }
        Ok(true)
    }

    /// Runs until the robot's clock reaches `duration` [s], `stop` is set, no valid state came
    /// for `give_up` (from the start) or advanced for `stall_s` (after the first), or the
    /// wall clock passes `duration + deadline_margin_s`, whatever arrives; then
    /// [`finish`](Self::finish) gives the summary.
    pub fn run(
        &mut self,
        robot: &mut dyn TorqueRobot,
        duration: f64,
        give_up: Duration,
        stop: &AtomicBool,
    ) -> Result<Ended, RobotError> {
        let start = Instant::now();
        let deadline = Duration::from_secs_f64(duration.max(0.0) + self.cfg.deadline_margin_s);
        let stall = Duration::from_secs_f64(self.cfg.stall_s);
        loop {
            if self.summary.robot_time_s >= duration - 1.5 * self.period {
                return Ok(Ended::Duration);
            }
            if stop.load(Ordering::Relaxed) {
                return Ok(Ended::Stopped);
            }
            if start.elapsed() > deadline {
                return Ok(match self.last_valid {
                    Some(_) => Ended::Deadline,
                    None => self.silence(self.last_heard.is_some()),
                });
            }
            match self.step(robot) {
                Err(RobotError::Closed) => {
                    let early = self.summary.robot_time_s < duration - self.cfg.stall_s;
                    return Ok(if early {
                        Ended::ClosedEarly
                    } else {
                        Ended::Closed
                    });
                }
                other => other?,
            };
            // One instant for both ages: a robot gone quiet was last heard when its last valid
            // state came, so it is never judged heard lately once that state is too old.
            let now = Instant::now();
            let (since, limit) = match self.last_valid {
                Some(t) => (now - t, stall),
                None => (now - start, give_up),
            };
            if since > limit {
                let lately = self.last_heard.is_some_and(|h| now - h <= stall);
                return Ok(self.silence(lately));
            }
        }
    }

    /// How a run without a valid, advancing state ends: a lost robot if nothing was heard
    /// lately, a jump if the last refusals jumped their window, else a stall.
    fn silence(&self, heard: bool) -> Ended {
        if !heard {
            Ended::Lost
        } else if self.jumping {
            Ended::Jump
        } else {
            Ended::Stall
        }
    }

    /// Whether the controller faulted on more than `max_fault_share` of the commands.
    pub fn too_many_faults(&self) -> bool {
        let s = &self.summary;
        s.controller_faults as f64 > self.cfg.max_fault_share * s.commands.max(1) as f64
    }

    /// The summary with the latency percentiles and the measures.
    pub fn finish(&mut self) -> &LoopSummary {
        let mut l = std::mem::take(&mut self.latencies);
        self.summary.latency = Latency::of(&mut l);
        self.latencies = l;
        self.summary.measures = self.measures.accumulator.finish();
        &self.summary
    }
}
