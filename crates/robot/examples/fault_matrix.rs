//! The fault matrix: each fault kind injected by a robot-sim on loopback against the control
//! loop (the general iiwa7 trial, 2 ms period, 3 s, faults from t = 1 s), and what the loop
//! made of it. `cargo run --release -p robot --example fault_matrix` prints a Markdown table.

use robot::faults::{Direction, Fault, FaultKind, Faults};
use robot::{ControlLoop, LoopConfig, ServerConfig, UdpRobot};
use std::time::{Duration, Instant};

fn main() {
    println!("| fault | injected | counted by the loop as | watchdog trips | detected within [ms] | recovered | finite | max \\|τ\\|/τ̄ | max \\|Δτ\\| / rate limit |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for kind in FaultKind::ALL {
        let (rate, window) = match kind {
            FaultKind::Drop | FaultKind::Duplicate | FaultKind::Reorder | FaultKind::Corrupt => {
                (0.05, None)
            }
            FaultKind::Stop => (1.0, Some(0.2)),
            FaultKind::Delay => (1.0, Some(0.3)),
            _ => (1.0, Some(0.1)),
        };
        let faults = Faults {
            seed: 3,
            fault: vec![Fault {
                kind,
                direction: Direction::State,
                rate,
                start_s: 1.0,
                duration_s: window,
                delay_ms: (kind == FaultKind::Delay).then_some(20.0),
            }],
        };
        let mut cfg = sim::TrialConfig::new("iiwa7", 3.0);
        cfg.control_dt = 0.002;
        let mut scfg = ServerConfig::new(Duration::from_millis(2));
        scfg.duration = Some(cfg.duration);
        let (addr, handle) = robot::spawn_local(&cfg, faults, scfg).unwrap();
        let mut lp = ControlLoop::new(&cfg, 2000).unwrap();
        let limits = lp.controller().model().effort_limits();
        let rate_limit = LoopConfig::new(lp.controller()).torque_rate;
        let mut robot = UdpRobot::connect(addr, lp.controller().model(), None).unwrap();
        let (mut finite, mut peak, mut peak_rate) = (true, 0.0f64, 0.0f64);
        let mut last: Option<[f64; 7]> = None;
        let start = Instant::now();
        while lp.summary.robot_time_s < cfg.duration - 1.5 * cfg.control_dt
            && start.elapsed() < Duration::from_secs(10)
        {
            if lp.step(&mut robot).unwrap() {
                let mut tau = [0.0; 7];
                tau.copy_from_slice(&lp.last_command().tau[..7]);
                for j in 0..7 {
                    finite &= tau[j].is_finite();
                    peak = peak.max(tau[j].abs() / limits[j]);
                    if let Some(p) = last {
                        peak_rate =
                            peak_rate.max((tau[j] - p[j]).abs() / (rate_limit[j] * cfg.control_dt));
                    }
                }
                last = Some(tau);
            }
        }
        drop(robot);
        let s = handle.join().unwrap().unwrap();
        let c = lp.finish().clone();
        let injected = s.injected.get(kind.name()).copied().unwrap_or(0);
        let counted = match kind {
            FaultKind::Drop => format!("{} lost", c.lost),
            FaultKind::Duplicate => format!("{} duplicates", c.duplicates),
            FaultKind::Reorder => format!("{} reordered", c.reordered),
            FaultKind::Corrupt => format!("{} malformed", c.malformed),
            FaultKind::FreezeClock => format!("{} stale", c.stale),
            FaultKind::NanState => format!("{} non-finite", c.rejected_non_finite),
            FaultKind::OutOfRangeState => format!("{} out of range", c.rejected_out_of_range),
            FaultKind::Delay | FaultKind::Stop => "a stall (watchdog)".to_string(),
        };
        let detected = if c.watchdog_trips > 0 {
            format!("{:.1}", c.max_detection_ms)
        } else {
            "at once (no trip)".into()
        };
        println!(
            "| {} | {injected} | {counted} | {} | {detected} | {} | {} | {peak:.2} | {peak_rate:.2} |",
            kind.name(),
            c.watchdog_trips,
            if c.recoveries == c.watchdog_trips { "yes" } else { "no" },
            if finite { "yes" } else { "no" },
        );
    }
}
