//! One iteration of the control loop (checks, controller, watchdog, limits, measures, log)
//! against a robot that answers at once, so that only the loop's own work is timed; the
//! latency over a real socket is measured by `bench/robot_loop.sh`.

use criterion::{criterion_group, criterion_main, Criterion};
use robot::{Command, ControlLoop, RobotError, State, TorqueRobot};
use std::time::Duration;

/// A robot whose next state is always ready: the last one, one period later.
struct Instant {
    state: State,
}

impl TorqueRobot for Instant {
    fn joints(&self) -> usize {
        self.state.joints
    }
    fn read(&mut self, _: Duration, state: &mut State) -> Result<bool, RobotError> {
        self.state.sequence += 1;
        self.state.time_s += 0.001;
        *state = self.state;
        Ok(true)
    }
    fn write(&mut self, _: &Command) -> Result<(), RobotError> {
        Ok(())
    }
}

fn bench(c: &mut Criterion) {
    for (name, w) in [("W=I", "I"), ("W=M", "M")] {
        let mut cfg = sim::TrialConfig::new("iiwa7", 1000.0);
        cfg.control_dt = 0.001;
        cfg.physics_dt = 0.001;
        let mut controller = cfg.controller_config(&cfg.robot.load().unwrap());
        controller.projector.weighting = control::WeightingSpec::Name(w.parse().unwrap());
        cfg.controller = Some(controller);
        let mut lp = ControlLoop::new(&cfg, 0).unwrap();
        let rest = lp.controller().joint.rest.clone();
        let mut state = State {
            joints: 7,
            ..State::default()
        };
        state.q[..7].copy_from_slice(rest.as_slice());
        let mut robot = Instant { state };
        c.bench_function(&format!("control loop step, iiwa7, {name}"), |b| {
            b.iter(|| lp.step(&mut robot).unwrap())
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
