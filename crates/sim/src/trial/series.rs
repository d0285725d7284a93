//! The recorded series as a table: one column per joint and axis, named with its unit.

use super::Sample;
use crate::environment::Reading;
use rbd::{JointType, Model};
use std::fmt::Write as _;

/// The series' column names: `t_s`, then `q_<joint>_rad` (`_m` for a prismatic joint),
/// `qd_<joint>_rad_s`, `tau_<joint>_nm` (`_n`), the frame, target and force along x, y, z,
/// `conflict_power_w`, then the torque's parts `tau_task_<joint>_nm` (Jᵀf) and
/// `tau_null_<joint>_nm` (N τ_q), the flags `damped` and `saturated` (0 or 1), the motion, and
/// the environment's reading as its sensors gave it (position x, y, force x, y, normal force;
/// NaN without one), and the energy tank's content and valve (`tank_energy_j`, NaN without a
/// tank; `tank_valve`, 1 when open) — the order of [`Sample::values`].
pub fn series_columns(model: &Model) -> Vec<String> {
    let mut head: Vec<String> = vec!["t_s".into()];
    for (k, rev, pri) in [
        ("q", "rad", "m"),
        ("qd", "rad_s", "m_s"),
        ("tau", "nm", "n"),
    ] {
        head.extend(model.joints.iter().map(|j| {
            let unit = if j.joint_type == JointType::Prismatic {
                pri
            } else {
                rev
            };
            format!("{k}_{}_{unit}", j.name)
        }));
    }
    for (prefix, u) in [("frame", "m"), ("target", "m"), ("force", "n")] {
        for axis in ["x", "y", "z"] {
            head.push(format!("{prefix}_{axis}_{u}"));
        }
    }
    head.push("conflict_power_w".into());
    for k in ["tau_task", "tau_null"] {
        head.extend(model.joints.iter().map(|j| {
            let unit = if j.joint_type == JointType::Prismatic {
                "n"
            } else {
                "nm"
            };
            format!("{k}_{}_{unit}", j.name)
        }));
    }
    head.extend(
        [
            "damped",
            "saturated",
            "motion",
            "reading_x_m",
            "reading_y_m",
            "reading_force_x_n",
            "reading_force_y_n",
            "reading_normal_force_n",
            "tank_energy_j",
            "tank_valve",
        ]
        .map(String::from),
    );
    head
}

/// One row of the series, borrowed from wherever its values live (a [`Sample`], or the
/// real-time loop's own buffers): the one layout of [`series_columns`].
pub struct SeriesRow<'a> {
    /// Time [s].
    pub t: f64,
    /// Joint positions.
    pub q: &'a [f64],
    /// Joint velocities.
    pub qd: &'a [f64],
    /// Commanded torque.
    pub tau: &'a [f64],
    /// The task frame's position [m].
    pub position: [f64; 3],
    /// The target's position [m].
    pub target: [f64; 3],
    /// The environment's force on the arm [N].
    pub force: [f64; 3],
    /// Conflict power [W].
    pub conflict_power_w: f64,
    /// The command's task part.
    pub tau_task: &'a [f64],
    /// Its part below Task 1 as applied.
    pub tau_null: &'a [f64],
    /// The projector's damped fallback.
    pub damped: bool,
    /// A torque limit hit.
    pub saturated: bool,
    /// The motion (0-based).
    pub motion: usize,
    /// The environment's reading, if any.
    pub reading: Option<&'a Reading>,
    /// The tank's content [J], if any.
    pub tank_energy_j: Option<f64>,
    /// The tank's valve.
    pub tank_valve: f64,
}

impl<'a> SeriesRow<'a> {
    /// The row's values in the order of [`series_columns`].
    pub fn values(self) -> impl Iterator<Item = f64> + 'a {
        let reading = match self.reading {
            Some(r) => [
                r.position.x,
                r.position.y,
                r.force.x,
                r.force.y,
                r.normal_force.unwrap_or(f64::NAN),
            ],
            None => [f64::NAN; 5],
        };
        std::iter::once(self.t)
            .chain(self.q.iter().copied())
            .chain(self.qd.iter().copied())
            .chain(self.tau.iter().copied())
            .chain(self.position)
            .chain(self.target)
            .chain(self.force)
            .chain(std::iter::once(self.conflict_power_w))
            .chain(self.tau_task.iter().copied())
            .chain(self.tau_null.iter().copied())
            .chain([self.damped as u8 as f64, self.saturated as u8 as f64])
            .chain(std::iter::once(self.motion as f64))
            .chain(reading)
            .chain([self.tank_energy_j.unwrap_or(f64::NAN), self.tank_valve])
    }
}

impl Sample {
    /// The sample as a [`SeriesRow`].
    pub fn row(&self) -> SeriesRow<'_> {
        SeriesRow {
            t: self.t,
            q: &self.q,
            qd: &self.qd,
            tau: &self.tau,
            position: self.position,
            target: self.target,
            force: self.force,
            conflict_power_w: self.conflict_power_w,
            tau_task: &self.tau_task,
            tau_null: &self.tau_null,
            damped: self.damped,
            saturated: self.saturated,
            motion: self.motion,
            reading: self.reading.as_ref(),
            tank_energy_j: self.tank_energy_j,
            tank_valve: self.tank_valve,
        }
    }

    /// The sample's values in the order of [`series_columns`].
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.row().values()
    }
}

/// Writes a series as CSV: `columns` (e.g. [`series_columns`]), then one row per item of
/// `rows`, each value as Rust prints an f64 (shortest round-trip). The one writer of
/// `series.csv` for the in-process trial and the real-time loop alike.
pub fn write_series<R: IntoIterator<Item = f64>>(
    path: &std::path::Path,
    columns: &[String],
    rows: impl IntoIterator<Item = R>,
) -> Result<(), String> {
    let at = |e: csv::Error| format!("cannot write {}: {e}", path.display());
    let mut w = csv::Writer::from_path(path).map_err(at)?;
    w.write_record(columns).map_err(at)?;
    // One buffer for every field (as `to_string` formats it), not a string per value.
    let mut field = String::new();
    for r in rows {
        for x in r {
            field.clear();
            let _ = write!(field, "{x}");
            w.write_field(&field).map_err(at)?;
        }
        w.write_record(None::<&[u8]>).map_err(at)?;
    }
    w.flush()
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}
