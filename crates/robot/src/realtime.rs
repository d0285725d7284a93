//! Real-time settings for the control loop: lock the memory and run at `SCHED_FIFO` priority
//! when the process is permitted to (root, `CAP_SYS_NICE`/`CAP_IPC_LOCK`, or rtprio limits),
//! and say so when it is not.

/// What [`enable`] achieved.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RealtimeStatus {
    /// `mlockall(MCL_CURRENT | MCL_FUTURE)`: Ok, or why not.
    pub memory_locked: Result<(), String>,
    /// `SCHED_FIFO` at the priority asked: Ok, or why not.
    pub fifo: Result<(), String>,
}

impl RealtimeStatus {
    /// A one-line note for the user.
    pub fn note(&self) -> String {
        let part = |what: &str, r: &Result<(), String>| match r {
            Ok(()) => format!("{what}: yes"),
            Err(e) => format!("{what}: no ({e})"),
        };
        format!(
            "{}; {}",
            part("memory locked", &self.memory_locked),
            part("SCHED_FIFO", &self.fifo)
        )
    }
}

fn last_error() -> String {
    let e = std::io::Error::last_os_error();
    match e.raw_os_error() {
        Some(libc::EPERM) => format!("{e}: not permitted; run as root or grant CAP_SYS_NICE / CAP_IPC_LOCK or an rtprio limit"),
        _ => e.to_string(),
    }
}

/// Locks the process's memory and raises the calling thread to `SCHED_FIFO` at `priority`
/// (1–99).
pub fn enable(priority: i32) -> RealtimeStatus {
    // SAFETY: plain system calls with valid arguments; failure is reported, not assumed.
    let memory_locked = match unsafe { libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE) } {
        0 => Ok(()),
        _ => Err(last_error()),
    };
    let param = libc::sched_param {
        sched_priority: priority.clamp(1, 99),
    };
    // SAFETY: as above; `param` outlives the call.
    let fifo = match unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) } {
        0 => Ok(()),
        _ => Err(last_error()),
    };
    RealtimeStatus {
        memory_locked,
        fifo,
    }
}
