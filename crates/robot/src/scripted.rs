//! A scripted robot on loopback, to try a controller against what a robot may stream: it
//! waits for a hello, then every period sends state k as a script makes it (or nothing), and
//! reads and discards whatever comes back. Tests and the stream-fault matrix use it.

use crate::protocol::{self, State, MAX_LEN};
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

/// Makes state k (prefilled: sequence k, clock k · period, `q` at `rest`, token 42); false: send
/// nothing this period.
pub type Script = fn(u64, &mut State) -> bool;

/// A robot of `rest.len()` joints at `rest` on a free loopback port streaming `script` every
/// `period` for at most `seconds` after the first hello: its address and thread.
pub fn spawn(
    rest: &[f64],
    period: f64,
    seconds: f64,
    script: Script,
) -> std::io::Result<(SocketAddr, std::thread::JoinHandle<()>)> {
    let socket = UdpSocket::bind("127.0.0.1:0")?;
    let addr = socket.local_addr()?;
    socket.set_read_timeout(Some(Duration::from_secs(2)))?;
    let n = rest.len().min(protocol::MAX_JOINTS);
    let mut q = [0.0; protocol::MAX_JOINTS];
    q[..n].copy_from_slice(&rest[..n]);
    let handle = std::thread::spawn(move || {
        let mut buf = [0u8; MAX_LEN];
        let Ok((_, client)) = socket.recv_from(&mut buf) else {
            return;
        };
        if socket.set_nonblocking(true).is_err() {
            return;
        }
        let start = Instant::now();
        let mut k = 0u64;
        while start.elapsed().as_secs_f64() < seconds {
            let mut s = State {
                sequence: k,
                joints: n,
                token: 42,
                time_s: k as f64 * period,
                q,
                ..State::default()
            };
            if script(k, &mut s) {
                let len = protocol::encode_state(&s, &mut buf);
                let _ = socket.send_to(&buf[..len], client);
            }
            while socket.recv_from(&mut buf).is_ok() {}
            k += 1;
            let next = Duration::from_secs_f64(k as f64 * period);
            if let Some(w) = next.checked_sub(start.elapsed()) {
                std::thread::sleep(w);
            }
        }
    });
    Ok((addr, handle))
}

/// The stream faults a controller must end on, each with the script that makes it from period
/// 100 on (200 ms at 2 ms) and how [`crate::ControlLoop::run`] must end.
pub const STREAM_FAULTS: [(&str, Script, crate::Ended); 9] = {
    use crate::Ended as E;
    [
        ("none", |_, _| true, E::Duration),
        (
            "replays one state",
            |k, s| {
                if k > 100 {
                    s.sequence = 100;
                    s.time_s = 100.0 * 0.002;
                }
                true
            },
            E::Stall,
        ),
        (
            "freezes its clock",
            |_, s| {
                s.time_s = s.time_s.min(100.0 * 0.002);
                true
            },
            E::Stall,
        ),
        (
            "counts its sequence down",
            |k, s| {
                if k > 100 {
                    s.sequence = 200 - k.min(200);
                }
                true
            },
            E::Stall,
        ),
        (
            "sends one state of sequence 2^64 - 1",
            |k, s| {
                if k == 100 {
                    s.sequence = u64::MAX;
                }
                true
            },
            E::Duration,
        ),
        (
            "sends one state stamped t = 1e9 s",
            |k, s| {
                if k == 100 {
                    s.time_s = 1e9;
                }
                true
            },
            E::Duration,
        ),
        (
            "jumps its clock by 1e9 s for good",
            |k, s| {
                if k >= 100 {
                    s.time_s += 1e9;
                }
                true
            },
            E::Jump,
        ),
        (
            "sends NaN",
            |k, s| {
                if k > 100 {
                    s.q[0] = f64::NAN;
                }
                true
            },
            E::Stall,
        ),
        ("goes quiet", |k, _| k < 100, E::Lost),
    ]
};
