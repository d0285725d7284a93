//! Fault injection for `robot-sim`, declared in TOML:
//!
//! ```toml
//! seed = 7
//! [[fault]]
//! kind = "drop"          # drop, delay, duplicate, reorder, corrupt (packets), freeze_clock,
//!                        # nan_state, out_of_range_state, stop (stop answering)
//! direction = "state"    # packet faults: the robot's states (default) or the client's commands
//! rate = 0.05            # probability per packet in the window (default 1: every packet)
//! start_s = 2.0          # the window on the robot's clock (default: from 0)
//! duration_s = 0.5       # (default: to the end)
//! delay_ms = 8.0         # delay only
//! ```
//!
//! Seeded: the same file and seed inject the same faults at the same periods.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;

/// What a fault does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum FaultKind {
    /// The packet is not sent (or a command not received).
    Drop,
    /// The packet leaves `delay_ms` late.
    Delay,
    /// The packet is sent twice.
    Duplicate,
    /// The packet is swapped with the next one.
    Reorder,
    /// One byte of the packet is flipped (its checksum no longer matches).
    Corrupt,
    /// The state's clock stops advancing (its sequence goes on).
    FreezeClock,
    /// The state carries a NaN joint position.
    NanState,
    /// The state carries a joint position far outside the joint's range.
    OutOfRangeState,
    /// The robot stops sending states.
    Stop,
}

impl FaultKind {
    /// Every kind, in order.
    pub const ALL: [FaultKind; 9] = [
        FaultKind::Drop,
        FaultKind::Delay,
        FaultKind::Duplicate,
        FaultKind::Reorder,
        FaultKind::Corrupt,
        FaultKind::FreezeClock,
        FaultKind::NanState,
        FaultKind::OutOfRangeState,
        FaultKind::Stop,
    ];

    /// Its name in the TOML.
    pub fn name(self) -> &'static str {
        match self {
            FaultKind::Drop => "drop",
            FaultKind::Delay => "delay",
            FaultKind::Duplicate => "duplicate",
            FaultKind::Reorder => "reorder",
            FaultKind::Corrupt => "corrupt",
            FaultKind::FreezeClock => "freeze_clock",
            FaultKind::NanState => "nan_state",
            FaultKind::OutOfRangeState => "out_of_range_state",
            FaultKind::Stop => "stop",
        }
    }
}

/// Which packets a fault acts on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Robot → client.
    #[default]
    State,
    /// Client → robot.
    Command,
}

/// One declared fault.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fault {
    /// What it does.
    pub kind: FaultKind,
    /// Packet faults: which direction.
    #[serde(default)]
    pub direction: Direction,
    /// Probability per packet in the window.
    #[serde(default = "one")]
    pub rate: f64,
    /// Window start on the robot's clock [s].
    #[serde(default)]
    pub start_s: f64,
    /// Window length [s] (default: to the end).
    pub duration_s: Option<f64>,
    /// The delay of `delay` [ms].
    pub delay_ms: Option<f64>,
}

fn one() -> f64 {
    1.0
}

/// A fault file.
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Faults {
    /// The injector's seed.
    #[serde(default)]
    pub seed: u64,
    /// The faults.
    #[serde(default)]
    pub fault: Vec<Fault>,
}

impl Faults {
    /// Parses and checks a fault file's text; errors name the fault and the field.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        let f: Faults = toml::from_str(text).map_err(|e| e.to_string())?;
        for (i, x) in f.fault.iter().enumerate() {
            let at = format!("fault[{i}] ({})", x.kind.name());
            if !(0.0..=1.0).contains(&x.rate) {
                return Err(format!("{at}: rate = {} must be in [0, 1]", x.rate));
            }
            if !(x.start_s.is_finite() && x.start_s >= 0.0) {
                return Err(format!("{at}: start_s = {} must be ≥ 0", x.start_s));
            }
            if let Some(d) = x.duration_s {
                if !(d.is_finite() && d > 0.0) {
                    return Err(format!("{at}: duration_s = {d} must be > 0"));
                }
            }
            match (x.kind, x.delay_ms) {
                (FaultKind::Delay, Some(d)) if d.is_finite() && d > 0.0 && d <= 1000.0 => {}
                (FaultKind::Delay, d) => {
                    return Err(format!("{at}: delay_ms = {d:?} must be in (0, 1000]"))
                }
                (_, Some(_)) => return Err(format!("{at}: delay_ms applies to delay only")),
                _ => {}
            }
            if x.direction == Direction::Command
                && !matches!(
                    x.kind,
                    FaultKind::Drop | FaultKind::Corrupt | FaultKind::Duplicate
                )
            {
                return Err(format!(
                    "{at}: direction = \"command\" applies to drop, corrupt and duplicate"
                ));
            }
        }
        Ok(f)
    }

    /// Checks that every fault's window starts inside a run of `duration` [s] (a fault that
    /// would never act is an error, not a silent no-op).
    pub fn check_windows(&self, duration: f64) -> Result<(), String> {
        for (i, x) in self.fault.iter().enumerate() {
            if x.start_s >= duration {
                return Err(format!(
                    "fault[{i}] ({}): start_s = {} is not inside the run of {duration} s: it would never act",
                    x.kind.name(),
                    x.start_s
                ));
            }
        }
        Ok(())
    }

    /// Reads a fault file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, String> {
        let text = rbd::read_text(path, sim::MAX_CONFIG_BYTES, "a fault file")
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::from_toml(&text).map_err(|e| format!("{}: {e}", path.display()))
    }
}

/// Draws which faults act on each packet.
pub struct Injector {
    faults: Faults,
    rng: ChaCha8Rng,
}

impl Injector {
    /// An injector for `faults`.
    pub fn new(faults: Faults) -> Self {
        let rng = ChaCha8Rng::seed_from_u64(faults.seed);
        Self { faults, rng }
    }

    /// Whether a fault of `kind` on `direction` acts on the packet at robot time `t`; the delay
    /// [s] for a delay.
    pub fn hits(&mut self, kind: FaultKind, direction: Direction, t: f64) -> Option<f64> {
        let mut hit = None;
        for f in &self.faults.fault {
            if f.kind != kind || f.direction != direction {
                continue;
            }
            let inside = t >= f.start_s && f.duration_s.is_none_or(|d| t < f.start_s + d);
            if inside && (f.rate >= 1.0 || self.rng.random::<f64>() < f.rate) {
                hit = Some(f.delay_ms.unwrap_or(0.0) * 1e-3);
            }
        }
        hit
    }

    /// Whether any fault is declared.
    pub fn is_empty(&self) -> bool {
        self.faults.fault.is_empty()
    }
}
