//! The stream-fault matrix: `redundancy control`'s loop against a scripted robot that misbehaves
//! from t = 0.2 s (`robot::scripted::STREAM_FAULTS`), 1 s runs at 2 ms: how and when it ended.
//! `cargo run --release -p robot --example stream_faults` prints a Markdown table.

use robot::{ControlLoop, UdpRobot};
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

fn main() {
    let mut cfg = sim::TrialConfig::new("iiwa7", 1.0);
    cfg.control_dt = 0.002;
    let rest = rbd::builtin::iiwa7(0.06).home;
    println!("| the robot | ended | exit status | after [s] | valid states | refused as |");
    println!("|---|---|---|---|---|---|");
    for (what, script, _) in robot::scripted::STREAM_FAULTS {
        let (addr, robot) = robot::scripted::spawn(&rest, 0.002, 3.0, script).unwrap();
        let mut lp = ControlLoop::new(&cfg, 1000).unwrap();
        let mut udp = UdpRobot::connect(addr, lp.controller().model(), None).unwrap();
        let start = Instant::now();
        let ended = lp
            .run(
                &mut udp,
                1.0,
                Duration::from_secs(5),
                &AtomicBool::new(false),
            )
            .unwrap();
        let took = start.elapsed().as_secs_f64();
        drop(udp);
        robot.join().unwrap();
        let s = &lp.summary;
        let refused = robot::stats::counts(&[
            (s.duplicates, "repeated"),
            (s.reordered, "older"),
            (s.stale, "stale clock"),
            (s.sequence_jumps, "sequence jump"),
            (s.clock_jumps, "clock jump"),
            (s.rejected_non_finite, "non-finite"),
        ]);
        println!(
            "| {what} | {ended:?} | {} | {took:.2} | {} | {} |",
            ended.status(),
            s.states,
            if refused.is_empty() { "—" } else { &refused }
        );
    }
}
