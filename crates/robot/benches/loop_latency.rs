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
        cfg.integrator = sim::IntegratorKind::Rk4;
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

/// A keyed link's cost per datagram: sealing a state and opening it (HMAC-SHA256 each way).
fn keyed(c: &mut Criterion) {
    use robot::protocol::{self, Key, MAX_LEN};
    let key = Key::new(&[7; 32]).unwrap();
    let state = State {
        joints: 7,
        ..State::default()
    };
    let mut buf = [0u8; MAX_LEN];
    let mut out = State::default();
    c.bench_function("state encode + decode, unkeyed", |b| {
        b.iter(|| {
            let len = protocol::encode_state(&state, &mut buf);
            protocol::decode_state(&buf[..len], &mut out).unwrap();
        })
    });
    c.bench_function("state encode + seal + open + decode, keyed", |b| {
        b.iter(|| {
            let len = protocol::encode_state(&state, &mut buf);
            let len = protocol::seal(&mut buf, len, Some(&key));
            let m = protocol::open(&buf[..len], Some(&key)).unwrap();
            protocol::decode_state(m, &mut out).unwrap();
        })
    });
}

criterion_group!(benches, bench, keyed);
criterion_main!(benches);
