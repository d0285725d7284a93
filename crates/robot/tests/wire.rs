//! The loop over the wire on loopback (127.0.0.1, bounded, self-stopping): a fault-free run
//! equals the in-process trial, and every injected fault is detected, counted and survived
//! with finite torques within the torque and rate limits.

use robot::faults::{Direction, Fault, FaultKind, Faults};
use robot::{ControlLoop, ServerConfig, ServerSummary, TorqueRobot, UdpRobot};
use sim::TrialConfig;
use std::time::Duration;

fn trial(duration: f64, period: f64) -> TrialConfig {
    let mut cfg = TrialConfig::new("iiwa7", duration);
    cfg.control_dt = period;
    cfg
}

/// A robot-sim on a free port in its own thread: (address, its join handle).
fn spawn_robot(
    cfg: &TrialConfig,
    faults: Faults,
    timeout: Option<Duration>,
) -> (std::net::SocketAddr, std::thread::JoinHandle<ServerSummary>) {
    let mut scfg = ServerConfig::new(Duration::from_secs_f64(cfg.control_dt));
    scfg.duration = Some(cfg.duration);
    if let Some(t) = timeout {
        scfg.command_timeout = t;
    }
    let (addr, handle) = robot::spawn_local(cfg, faults, scfg).unwrap();
    (
        addr,
        std::thread::spawn(move || handle.join().unwrap().unwrap()),
    )
}

/// The watchdog's periods in these tests: 25 (50 ms at 2 ms). The default is 3, but the
/// virtual machines that run CI here stall a process now and then for 20–25 ms (measured: 1 ms
/// sleeps overshoot by up to 6 ms at the 99.9th percentile, fault-free loops saw gaps of 24 and
/// 25 ms). At 25 periods only the injected faults (0.1 s and longer) trip it; the code path is
/// the same at any count.
const WATCHDOG_PERIODS: u32 = 25;

/// Runs the loop against the robot, checking every command; returns the loop.
fn drive(cfg: &TrialConfig, addr: std::net::SocketAddr) -> ControlLoop {
    let steps = (cfg.duration / cfg.control_dt) as usize + 10;
    let mut lp = ControlLoop::new(cfg, steps).unwrap();
    let mut safety = robot::LoopConfig::new(lp.controller());
    safety.watchdog_periods = WATCHDOG_PERIODS;
    lp.set_config(safety);
    let model = lp.controller().model().clone();
    let limits = model.effort_limits();
    let rate = robot::LoopConfig::new(lp.controller()).torque_rate;
    let mut robot = UdpRobot::connect(addr, &model, None).unwrap();
    let mut last: Option<Vec<f64>> = None;
    let mut idle = 0;
    let start = std::time::Instant::now();
    while lp.summary.robot_time_s < cfg.duration - 1.5 * cfg.control_dt
        && start.elapsed() < Duration::from_secs_f64(cfg.duration + 10.0)
    {
        let came = match lp.step(&mut robot) {
            // The robot ends its run at cfg.duration and says so.
            Err(robot::RobotError::Closed) => break,
            other => other.unwrap(),
        };
        if came {
            idle = 0;
            let c = lp.last_command();
            let tau = &c.tau[..model.nv()];
            for j in 0..model.nv() {
                assert!(tau[j].is_finite(), "a non-finite torque");
                assert!(
                    tau[j].abs() <= limits[j] + 1e-9,
                    "joint {j}: {} over {}",
                    tau[j],
                    limits[j]
                );
                if let Some(prev) = &last {
                    let step = rate[j] * cfg.control_dt;
                    assert!(
                        (tau[j] - prev[j]).abs() <= step + 1e-9,
                        "joint {j}: rate limit"
                    );
                }
            }
            last = Some(tau.to_vec());
        } else {
            idle += 1;
            // The robot ends its run at cfg.duration; a long silence after that ends ours.
            if idle > 200 {
                break;
            }
        }
    }
    drop(robot);
    lp.finish();
    lp
}

#[test]
fn a_fault_free_run_over_the_wire_equals_the_in_process_trial() {
    // 10 s of the general iiwa7 trial at 5 ms; the robot waits up to 20 periods for each
    // command so that a stalled CI machine cannot make a command miss its period (at 0.9
    // periods, the default, a late command would be the robot's decision, not the wire's).
    let cfg = trial(10.0, 0.005);
    let (addr, robot) = spawn_robot(&cfg, Faults::default(), Some(Duration::from_millis(100)));
    let mut lp = drive(&cfg, addr);
    let server = robot.join().unwrap();
    let wire = lp.finish().clone();
    let inproc = sim::run_trial(&cfg, &mut |_| {}).unwrap().summary;
    assert_eq!(server.commands_missing, 0, "{server:?}");
    assert_eq!(
        wire.lost + wire.malformed + wire.watchdog_trips,
        0,
        "{wire:?}"
    );
    let (a, b) = (
        wire.measures.task_rmse_m.unwrap(),
        inproc.measures.task_rmse_m.unwrap(),
    );
    // Stated tolerance: 1 µm (the same arithmetic on both sides: equal to the last bit here).
    assert!(
        (a - b).abs() <= 1e-6,
        "over the wire {a} m, in process {b} m"
    );
    assert!((wire.measures.joint_rmse_rad - inproc.measures.joint_rmse_rad).abs() <= 1e-6);
    assert!(wire.latency.p99_us < 5000.0, "{:?}", wire.latency);
    // One log row per valid state, in `run`'s columns (the 0/1 flags, the motion 0, no
    // environment reading over the wire, no tank).
    assert_eq!(lp.log().count() as u64, wire.states);
    assert!(lp.log().all(|row| {
        let k = row.len() - 10;
        row[k..k + 2].iter().all(|f| *f == 0.0 || *f == 1.0)
            && row[k + 2] == 0.0
            && row[k + 3..k + 9].iter().all(|f| f.is_nan())
            && row[k + 9] == 1.0
    }));
}

fn fault(kind: FaultKind, rate: f64, start_s: f64, duration_s: Option<f64>) -> Faults {
    Faults {
        seed: 3,
        fault: vec![Fault {
            kind,
            direction: Direction::State,
            rate,
            start_s,
            duration_s,
            delay_ms: (kind == FaultKind::Delay).then_some(100.0),
        }],
    }
}

fn run_fault(faults: Faults) -> (robot::LoopSummary, ServerSummary) {
    let cfg = trial(3.0, 0.002);
    let (addr, robot) = spawn_robot(&cfg, faults, None);
    let mut lp = drive(&cfg, addr);
    let server = robot.join().unwrap();
    (lp.finish().clone(), server)
}

fn injected(s: &ServerSummary, key: &str) -> u64 {
    s.injected.get(key).copied().unwrap_or(0)
}

/// Watchdog: [`WATCHDOG_PERIODS`] at 2 ms; a trip is detected within them (+1 period and 2 ms
/// of scheduling slack).
const DETECT_MS: f64 = (WATCHDOG_PERIODS as f64 + 1.0) * 2.0 + 2.0;

#[test]
fn dropped_duplicated_and_corrupted_states_are_counted() {
    let (c, s) = run_fault(fault(FaultKind::Drop, 0.05, 0.5, None));
    assert!(injected(&s, "drop") > 20);
    // (A state dropped at the very end shows no gap: nothing comes after it.)
    let dropped = injected(&s, "drop");
    assert!(c.lost <= dropped && dropped - c.lost <= 2, "{c:?} {s:?}");
    let (c, s) = run_fault(fault(FaultKind::Duplicate, 0.05, 0.5, None));
    assert!(injected(&s, "duplicate") > 20);
    assert_eq!(c.duplicates, injected(&s, "duplicate"));
    let (c, s) = run_fault(fault(FaultKind::Corrupt, 0.05, 0.5, None));
    assert!(injected(&s, "corrupt") > 20);
    assert_eq!(c.malformed, injected(&s, "corrupt"));
    // A corrupted state is also a gap in the sequence (but the last).
    assert!(c.lost <= injected(&s, "corrupt") && injected(&s, "corrupt") - c.lost <= 2);
    assert_eq!(
        c.watchdog_trips, 0,
        "sparse faults must not trip the watchdog: {c:?}"
    );
}

#[test]
fn reordered_states_are_counted_and_not_answered() {
    let (c, s) = run_fault(fault(FaultKind::Reorder, 0.05, 0.5, None));
    assert!(injected(&s, "reorder") > 20);
    assert_eq!(c.reordered, injected(&s, "reorder"), "{c:?} {s:?}");
    assert_eq!(c.lost, 0);
}

#[test]
fn a_stall_trips_the_watchdog_within_its_periods_and_recovers() {
    // The robot stops sending for 0.2 s (100 periods), then comes back.
    let (c, s) = run_fault(fault(FaultKind::Stop, 1.0, 1.0, Some(0.2)));
    assert!(injected(&s, "stop") >= 99);
    assert_eq!(c.watchdog_trips, 1, "{c:?}");
    assert!(
        c.max_detection_ms <= DETECT_MS,
        "detected after {} ms",
        c.max_detection_ms
    );
    assert_eq!(c.recoveries, 1);
    assert_eq!(c.session, "commanding");
    assert!(
        s.hold_periods > 0,
        "the robot held its position while commands stopped"
    );
}

#[test]
fn a_late_stream_trips_and_recovers() {
    // Every state of 0.3 s leaves 100 ms (50 periods) late.
    let (c, s) = run_fault(fault(FaultKind::Delay, 1.0, 1.0, Some(0.3)));
    assert!(injected(&s, "delay") > 100);
    assert!(c.watchdog_trips >= 1, "{c:?}");
    assert!(
        c.max_detection_ms <= DETECT_MS,
        "detected after {} ms",
        c.max_detection_ms
    );
    assert_eq!(c.recoveries, c.watchdog_trips, "{c:?} {s:?}");
    assert!(s.commands_late > 0);
}

#[test]
fn bad_states_are_rejected_before_the_controller() {
    for (kind, count) in [
        (FaultKind::NanState, "rejected_non_finite"),
        (FaultKind::OutOfRangeState, "rejected_out_of_range"),
        (FaultKind::FreezeClock, "stale"),
    ] {
        let (c, s) = run_fault(fault(kind, 1.0, 1.0, Some(0.1)));
        let n = injected(&s, kind.name());
        let got = match count {
            "rejected_non_finite" => c.rejected_non_finite,
            "rejected_out_of_range" => c.rejected_out_of_range,
            _ => c.stale,
        };
        assert!(n >= 49, "{kind:?}: {n} injected");
        // A frozen clock's first state is still new; every later one is stale.
        assert!(got + 1 >= n && got <= n, "{kind:?}: {got} rejected of {n}");
        assert_eq!(c.watchdog_trips, 1, "{kind:?}: {c:?}");
        assert!(
            c.max_detection_ms <= DETECT_MS,
            "{kind:?}: {} ms",
            c.max_detection_ms
        );
        assert_eq!(c.recoveries, 1, "{kind:?}");
        assert_eq!(
            c.controller_faults, 0,
            "{kind:?}: a bad state reached the controller"
        );
    }
}

#[test]
fn faulty_commands_are_counted_by_the_robot() {
    let mut f = fault(FaultKind::Drop, 0.05, 0.5, None);
    f.fault[0].direction = Direction::Command;
    f.fault.push(Fault {
        kind: FaultKind::Corrupt,
        direction: Direction::Command,
        rate: 0.05,
        start_s: 0.5,
        duration_s: None,
        delay_ms: None,
    });
    let (c, s) = run_fault(f);
    let lost = injected(&s, "command_drop") + injected(&s, "command_corrupt");
    assert!(lost > 20);
    // Missing: the injected ones, and any that a loaded machine made miss their period.
    assert_eq!(s.commands_missing, lost + s.commands_late, "{s:?}");
    assert_eq!(s.malformed, injected(&s, "command_corrupt"));
    assert_eq!(c.watchdog_trips, 0);
}

#[test]
fn the_loop_allocates_nothing_after_setup() {
    #[global_allocator]
    static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;
    let cfg = trial(2.0, 0.002);
    let (addr, robot) = spawn_robot(&cfg, fault(FaultKind::Drop, 0.05, 0.2, None), None);
    let mut lp = ControlLoop::new(&cfg, 2000).unwrap();
    let mut udp = UdpRobot::connect(addr, lp.controller().model(), None).unwrap();
    for _ in 0..50 {
        lp.step(&mut udp).unwrap();
    }
    let before = alloc_counter::allocations();
    for _ in 0..500 {
        lp.step(&mut udp).unwrap();
    }
    assert_eq!(alloc_counter::allocations() - before, 0);
    assert!(udp.dropped().total() == 0);
    drop(udp);
    robot.join().unwrap();
}
