//! `redundancy robot-sim` (a simulated robot behind the wire protocol) and `redundancy
//! control` (the controller in a real-time loop against a robot).

use anyhow::{bail, Context, Result};
use clap::Args;
use robot::{
    ControlLoop, Faults, Injector, RobotSim, ServerConfig, SimRobot, TorqueRobot, UdpRobot,
};
use sim::{EnvironmentConfig, TrialConfig};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// The trial options both commands share: the same file on both sides gives the same trial.
#[derive(Args, Debug)]
pub struct TrialArgs {
    /// A trial config (as `run --config`): robot, plant and environment for robot-sim, the
    /// controller for control. Give both commands the same file.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Robot (built-in or URDF) when no --config is given (default iiwa7); with --config the
    /// arm is the file's.
    #[arg(long, conflicts_with = "config")]
    model: Option<String>,
    /// Control period: 1ms, 2ms or 5ms (default: the config's control_dt, else 5ms).
    #[arg(long)]
    period: Option<String>,
    /// The link's key file (64 or more hex digits, e.g. `openssl rand -hex 32`): every
    /// datagram authenticated by HMAC-SHA256. Give both sides the same file; required off
    /// loopback.
    #[arg(long)]
    key: Option<PathBuf>,
}

impl TrialArgs {
    fn key(&self) -> Result<Option<robot::protocol::Key>> {
        self.key
            .as_deref()
            .map(robot::protocol::Key::from_file)
            .transpose()
            .map_err(|e| anyhow::anyhow!("--key: {e}"))
    }

    fn config(&self, duration: f64) -> Result<TrialConfig> {
        let mut cfg = match &self.config {
            Some(p) => TrialConfig::from_file(p).map_err(|e| anyhow::anyhow!("--config: {e}"))?,
            None => TrialConfig::new(self.model.as_deref().unwrap_or("iiwa7"), duration),
        };
        for note in cfg.for_a_wire() {
            eprintln!("note: {note}");
        }
        if let Some(p) = &self.period {
            cfg.control_dt = match p.as_str() {
                "1ms" => 0.001,
                "2ms" => 0.002,
                "5ms" => 0.005,
                other => bail!("--period: \"{other}\" is not 1ms, 2ms or 5ms"),
            };
        }
        if ![0.001, 0.002, 0.005].contains(&cfg.control_dt) {
            bail!(
                "control_dt = {} s: the wire runs at 1, 2 or 5 ms (--period)",
                cfg.control_dt
            );
        }
        cfg.validate_timing().map_err(anyhow::Error::msg)?;
        Ok(cfg)
    }
}

fn stop_on_ctrl_c() -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    STOP.get_or_init(|| stop.clone());
    extern "C" fn on_signal(_: libc::c_int) {
        if let Some(s) = STOP.get() {
            s.store(true, Ordering::SeqCst);
        }
    }
    // SAFETY: the handler only stores to an atomic.
    unsafe {
        libc::signal(libc::SIGINT, on_signal as *const () as libc::sighandler_t);
        libc::signal(libc::SIGTERM, on_signal as *const () as libc::sighandler_t);
    }
    stop
}

static STOP: std::sync::OnceLock<Arc<AtomicBool>> = std::sync::OnceLock::new();

/// Options of `robot-sim`.
#[derive(Args, Debug)]
pub struct RobotSimArgs {
    #[command(flatten)]
    trial: TrialArgs,
    /// UDP port (0: any, printed).
    #[arg(long, default_value_t = 30200)]
    port: u16,
    /// The address to listen on; off loopback only with --key.
    #[arg(long, default_value = "127.0.0.1")]
    listen: std::net::IpAddr,
    /// Fault injection file (TOML; see `robot::faults`).
    #[arg(long)]
    faults: Option<PathBuf>,
    /// Plant: ideal or hardware (overrides the config).
    #[arg(long)]
    plant: Option<String>,
    /// Environment: free, handle (with its circular constraint), plane or spring.
    #[arg(long)]
    environment: Option<String>,
    /// Stop after this much robot time once a client connected [s] (default: at Ctrl-C).
    #[arg(long, allow_hyphen_values = true)]
    duration: Option<f64>,
    /// How long the robot waits for each command [ms] (default 90 % of the period, real time;
    /// longer makes the robot wait for a slow client, lockstep).
    #[arg(long, allow_hyphen_values = true)]
    command_timeout_ms: Option<f64>,
}

/// A run that ended in a failure with its own exit status (`crates/robot/PROTOCOL.md`).
#[derive(Debug)]
pub struct Exit {
    /// The exit status.
    pub code: i32,
    /// What happened.
    pub message: String,
}

impl std::fmt::Display for Exit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Exit {}

fn duration_flag(d: Option<f64>) -> Result<Option<f64>> {
    match d {
        Some(d) if !(d.is_finite() && d > 0.0 && d <= sim::MAX_DURATION) => {
            bail!("--duration: {d} must be in (0, {}] s", sim::MAX_DURATION)
        }
        d => Ok(d),
    }
}

/// Runs `robot-sim`.
pub fn robot_sim(a: &RobotSimArgs) -> Result<()> {
    let duration = duration_flag(a.duration)?;
    let mut cfg = a.trial.config(duration.unwrap_or(sim::MAX_DURATION))?;
    if let Some(p) = &a.plant {
        if !matches!(p.as_str(), "ideal" | "hardware") {
            bail!("--plant: \"{p}\" is not ideal or hardware");
        }
        cfg.plant
            .insert("kind".into(), toml::Value::String(p.clone()));
    }
    if let Some(e) = &a.environment {
        let (kind, constrained) = match e.as_str() {
            "handle" => ("handle", true),
            k => (k, false),
        };
        let text = format!("kind = \"{kind}\"");
        cfg.environment = toml::from_str(&text).map_err(|_| {
            anyhow::anyhow!("--environment: \"{e}\" is not free, handle, plane or spring")
        })?;
        if let EnvironmentConfig::Handle { constrained: c, .. } = &mut cfg.environment {
            *c = constrained;
        }
    }
    let faults = match &a.faults {
        Some(p) => Faults::from_file(p).map_err(|e| anyhow::anyhow!("--faults: {e}"))?,
        None => Faults::default(),
    };
    if let Some(d) = duration {
        faults
            .check_windows(d)
            .map_err(|e| anyhow::anyhow!("--faults: {e} (--duration {d})"))?;
    }
    let arm = robot::SimulatedArm::new(&cfg).map_err(anyhow::Error::msg)?;
    let period = Duration::from_secs_f64(cfg.control_dt);
    let mut scfg = ServerConfig::new(period);
    scfg.duration = a.duration;
    if let Some(t) = a.command_timeout_ms {
        if !(t.is_finite() && t > 0.0 && t <= 1000.0) {
            bail!("--command-timeout-ms: {t} must be in (0, 1000] ms");
        }
        scfg.command_timeout = Duration::from_secs_f64(t * 1e-3);
    }
    scfg.key = a.trial.key()?;
    let addr = SocketAddr::new(a.listen, a.port);
    let mut server = RobotSim::bind(addr, arm, scfg, Injector::new(faults))
        .with_context(|| format!("--listen, --port: cannot serve {addr}"))?;
    eprintln!(
        "robot-sim: {} on udp://{} every {} ms; waiting for a client (Ctrl-C stops)",
        cfg.robot.model,
        server.local_addr()?,
        1e3 * cfg.control_dt
    );
    let stop = stop_on_ctrl_c();
    let s = server.run(&stop).map_err(anyhow::Error::msg)?;
    println!(
        "{}",
        serde_json::to_string_pretty(&serde_json::json!({
            "periods": s.periods, "states_sent": s.states_sent, "commands_applied": s.commands_applied,
            "commands_late": s.commands_late, "commands_missing": s.commands_missing,
            "commands_duplicated": s.commands_duplicated, "malformed": s.malformed,
            "refused_hellos": s.refused_hellos, "foreign": s.foreign, "bad_token": s.bad_token,
            "commands_refused": s.commands_refused, "commands_clamped": s.commands_clamped,
            "commands_rate_limited": s.commands_rate_limited, "reflexes": s.reflexes,
            "unauthenticated": s.unauthenticated, "replayed_hellos": s.replayed_hellos,
            "hold_periods": s.hold_periods, "injected": s.injected,
            "mean_round_trip_us": s.mean_round_trip_us,
        }))?
    );
    Ok(())
}

/// Options of `control`.
#[derive(Args, Debug)]
pub struct ControlArgs {
    /// The robot: udp://HOST:PORT (a robot-sim or a robot speaking the protocol) or sim (the
    /// in-process simulator, no clock).
    #[arg(long)]
    robot: String,
    #[command(flatten)]
    trial: TrialArgs,
    /// Robot time to run [s] (default: the config's duration, else 10 s).
    #[arg(long, allow_hyphen_values = true)]
    duration: Option<f64>,
    /// Periods without a valid state before the watchdog trips (1 to 1000; default 3).
    #[arg(long)]
    watchdog_periods: Option<u32>,
    /// Output directory for series.csv and summary.json.
    #[arg(long, default_value = "out/control")]
    out: PathBuf,
    /// Do not ask for mlockall and SCHED_FIFO.
    #[arg(long)]
    no_realtime: bool,
    /// Print the summary as JSON.
    #[arg(long)]
    json: bool,
}

/// Runs `control`.
pub fn control(a: &ControlArgs) -> Result<()> {
    let duration = duration_flag(a.duration)?;
    let mut cfg = a.trial.config(duration.unwrap_or(10.0))?;
    if let Some(d) = duration {
        cfg.duration = d;
    }
    let steps = (cfg.duration / cfg.control_dt).round() as usize + 2;
    let mut lp = ControlLoop::new(&cfg, steps).map_err(anyhow::Error::msg)?;
    if let Some(w) = a.watchdog_periods {
        if !(1..=1000).contains(&w) {
            bail!("--watchdog-periods: {w} must be 1 to 1000");
        }
        let mut safety = lp.config().clone();
        safety.watchdog_periods = w;
        lp.set_config(safety);
    }
    let n = lp.controller().model().nv();
    if a.robot == "sim" && a.trial.key.is_some() {
        bail!("--key authenticates a robot over udp://; --robot sim is in this process");
    }
    let mut robot: Box<dyn TorqueRobot> = if a.robot == "sim" {
        Box::new(SimRobot::new(
            robot::SimulatedArm::new(&cfg).map_err(anyhow::Error::msg)?,
        ))
    } else if let Some(addr) = a.robot.strip_prefix("udp://") {
        let addr: SocketAddr = addr
            .parse()
            .with_context(|| format!("--robot: \"{addr}\" is not HOST:PORT"))?;
        Box::new(UdpRobot::connect(
            addr,
            lp.controller().model(),
            a.trial.key()?,
        )?)
    } else {
        bail!("--robot: \"{}\" is not udp://HOST:PORT or sim", a.robot);
    };
    let note = if a.no_realtime {
        "real-time not asked (--no-realtime)".to_string()
    } else {
        robot::realtime::enable(80).note()
    };
    eprintln!(
        "control: {} joints, {} ms period; {note}",
        n,
        1e3 * cfg.control_dt
    );
    let stop = stop_on_ctrl_c();
    let ended = lp.run(robot.as_mut(), cfg.duration, Duration::from_secs(5), &stop);
    drop(robot);
    let ended = match ended {
        Ok(e) => e,
        Err(robot::RobotError::Refused(why)) => {
            return Err(Exit {
                code: 6,
                message: format!("the robot at {} refused the session: {why}", a.robot),
            }
            .into())
        }
        Err(e) => return Err(e.into()),
    };
    let summary = lp.finish().clone();
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("--out: cannot create {}", a.out.display()))?;
    let columns = sim::series_columns(lp.controller().model());
    let rows = lp.log().map(|r| r.iter().copied());
    sim::write_series(&a.out.join("series.csv"), &columns, rows).map_err(anyhow::Error::msg)?;
    let mut v = serde_json::to_value(&summary)?;
    v["realtime"] = serde_json::json!(note);
    v["ended"] = serde_json::json!(format!("{ended:?}").to_lowercase());
    let text = serde_json::to_string_pretty(&v)?;
    std::fs::write(a.out.join("summary.json"), &text)?;
    if let Some(e) = failure(&summary, ended, cfg.duration, &lp, &a.robot) {
        return Err(Exit {
            code: e.0,
            message: format!("{}; wrote {}/summary.json", e.1, a.out.display()),
        }
        .into());
    }
    if a.json {
        println!("{text}");
    } else {
        let l = &summary.latency;
        println!(
            "{} states, {} commands; latency p50 {:.0} µs, p99 {:.0} µs, p99.9 {:.0} µs, max {:.0} µs ({} over the {} ms period)",
            summary.states, summary.commands, l.p50_us, l.p99_us, l.p999_us, l.max_us,
            summary.deadline_misses, 1e3 * summary.period_s
        );
        println!(
            "lost {}, malformed {}, duplicates {}, reordered {}, rejected {} non-finite / {} out of range / {} stale; watchdog trips {}, recoveries {}",
            summary.lost, summary.malformed, summary.duplicates, summary.reordered,
            summary.rejected_non_finite, summary.rejected_out_of_range, summary.stale,
            summary.watchdog_trips, summary.recoveries
        );
        let mm = |x: Option<f64>| x.map_or("—".into(), |x| format!("{:.3} mm", 1e3 * x));
        println!(
            "task error RMSE {}; wrote {}/series.csv and summary.json",
            mm(summary.measures.task_rmse_m),
            a.out.display()
        );
    }
    Ok(())
}

/// What was received, for a message: the refused states by why and the dropped datagrams.
fn received(s: &robot::LoopSummary) -> String {
    let refused = robot::stats::counts(&[
        (s.duplicates, "repeated"),
        (s.reordered, "older than one received"),
        (s.sequence_jumps, "jumped in sequence beyond the window"),
        (s.clock_jumps, "jumped in clock beyond the window"),
        (s.stale, "with a clock that did not advance"),
        (s.rejected_non_finite, "non-finite"),
        (s.rejected_out_of_range, "out of range"),
    ]);
    let mut text = format!("{} valid states", s.states);
    if !refused.is_empty() {
        text += &format!(", {refused}");
    }
    if s.malformed > 0 {
        text += &format!(", {} malformed ({})", s.malformed, s.dropped.describe());
    }
    text
}

/// The exit status and message of a run that failed, if it did.
fn failure(
    s: &robot::LoopSummary,
    ended: robot::Ended,
    duration: f64,
    lp: &ControlLoop,
    from: &str,
) -> Option<(i32, String)> {
    use robot::Ended as E;
    let what = received(s);
    let stall = 1e3 * lp.config().stall_s;
    let message = match ended {
        E::Duration | E::Stopped if lp.too_many_faults() => {
            return Some((
                7,
                format!(
                    "the controller faulted on {} of {} commands, over the limit of {} %",
                    s.controller_faults,
                    s.commands,
                    100.0 * lp.config().max_fault_share
                ),
            ))
        }
        E::Duration | E::Stopped | E::Closed => return None,
        E::Lost if s.states == 0 => format!(
            "robot lost: no valid state came from {from} (is robot-sim running there, for this arm?): {what}"
        ),
        E::ClosedEarly => format!(
            "the robot ended the session at robot time {:.3} s of {duration} s: {what}",
            s.robot_time_s
        ),
        E::Lost => format!(
            "robot lost: nothing came from {from} for {stall:.0} ms at robot time {:.3} s: {what}",
            s.robot_time_s
        ),
        E::Stall => format!(
            "stalled: no valid state advanced for {stall:.0} ms at robot time {:.3} s: {what}",
            s.robot_time_s
        ),
        E::Jump => format!(
            "refused a jump: no state advanced within the sequence and clock windows for {stall:.0} ms at robot time {:.3} s: {what}",
            s.robot_time_s
        ),
        E::Deadline => format!(
            "deadline: the robot's clock reached {:.3} s of {duration} s by the wall-clock deadline: {what}",
            s.robot_time_s
        ),
    };
    Some((ended.status(), message))
}
