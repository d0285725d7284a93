//! How a run ends when its robot falls silent, judged on one clock: a robot whose last state
//! was answered slowly and then sent nothing is lost, not stalled, however long the answer took.

use robot::{Command, ControlLoop, Ended, RobotError, State, TorqueRobot};
use sim::TrialConfig;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

/// Streams `states` valid states at rest, takes `slow_write` to accept the answer to the last
/// one (a loaded machine), then sends nothing.
struct FallsSilent {
    home: Vec<f64>,
    sent: u64,
    states: u64,
    slow_write: Duration,
}

impl TorqueRobot for FallsSilent {
    fn joints(&self) -> usize {
        self.home.len()
    }

    fn read(&mut self, timeout: Duration, state: &mut State) -> Result<bool, RobotError> {
        if self.sent == self.states {
            std::thread::sleep(timeout);
            return Ok(false);
        }
        self.sent += 1;
        *state = State::default();
        state.sequence = self.sent;
        state.joints = self.home.len();
        state.time_s = self.sent as f64 * 0.002;
        state.q[..self.home.len()].copy_from_slice(&self.home);
        Ok(true)
    }

    fn write(&mut self, _: &Command) -> Result<(), RobotError> {
        if self.sent == self.states {
            std::thread::sleep(self.slow_write);
        }
        Ok(())
    }
}

#[test]
fn a_robot_that_falls_silent_after_a_slow_answer_is_lost_not_stalled() {
    let mut cfg = TrialConfig::new("iiwa7", 1.0);
    cfg.control_dt = 0.002;
    let mut lp = ControlLoop::new(&cfg, 0).unwrap();
    // Longer than the loop's period, so the silence is checked at least once between the
    // slow answer's end and the last state's age reaching the stall limit plus the answer.
    let mut robot = FallsSilent {
        home: rbd::builtin::iiwa7(0.06).home.as_slice().to_vec(),
        sent: 0,
        states: 50,
        slow_write: Duration::from_millis(20),
    };
    let ended = lp
        .run(
            &mut robot,
            1.0,
            Duration::from_secs(5),
            &AtomicBool::new(false),
        )
        .unwrap();
    assert_eq!(ended, Ended::Lost, "{:?}", lp.summary);
    assert_eq!(lp.summary.states, 50, "{:?}", lp.summary);
}
