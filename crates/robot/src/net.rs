//! Waiting on a socket with microsecond precision: socket timeouts (`SO_RCVTIMEO`) count in
//! kernel ticks (4 ms at 250 Hz, measured here: a 1.8 ms timeout returned after 6 ms), far
//! coarser than a 1 ms period; `ppoll` takes a high-resolution timer.

use std::net::UdpSocket;
use std::os::fd::AsRawFd;
use std::time::Duration;

/// Waits until `socket` has a datagram or `timeout` passes; whether one came.
pub fn wait_readable(socket: &UdpSocket, timeout: Duration) -> std::io::Result<bool> {
    let mut fd = libc::pollfd {
        fd: socket.as_raw_fd(),
        events: libc::POLLIN,
        revents: 0,
    };
    let ts = libc::timespec {
        tv_sec: timeout.as_secs() as libc::time_t,
        tv_nsec: timeout.subsec_nanos() as libc::c_long,
    };
    // SAFETY: one valid pollfd, a valid timespec, no signal mask.
    let r = unsafe { libc::ppoll(&mut fd, 1, &ts, std::ptr::null()) };
    if r < 0 {
        let e = std::io::Error::last_os_error();
        return match e.kind() {
            std::io::ErrorKind::Interrupted => Ok(false),
            _ => Err(e),
        };
    }
    Ok(r > 0)
}
