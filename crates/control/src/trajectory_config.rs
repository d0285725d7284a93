//! The trajectory as data: [`TrajectoryConfig`], its kinds and their keys, waypoints from CSV.

use crate::config::{bad, ConfigError};
use crate::trajectory::{downward_orientation, Path, Trajectory};
use nalgebra::Vector3;
use rbd::Pose;
use serde::{Deserialize, Serialize};

/// The target's trajectory ([`Trajectory`]): a `kind` and the keys of that kind, each
/// offset from the task frame's position at the rest pose. A key of another kind is refused.
///
/// ```toml
/// [trajectory]
/// kind = "circle"        # circle (default) | line | minimum_jerk | hold | waypoints
/// radius = 0.1           # circle [m]
/// period = 13.0          # circle: one revolution; line: out and back [s]
/// plane = "xy"           # circle: xy (default), yz or zx of the base frame
/// ```
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectoryConfig {
    /// The kind of path; default circle.
    #[serde(default)]
    pub kind: TrajectoryKind,
    /// circle: radius [m]; default 0.1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// circle: period of a revolution; line: of an out-and-back [s]; default 13.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period: Option<f64>,
    /// circle: the plane, `xy` (default), `yz` or `zx` of the base frame, turning from its first
    /// axis towards its second.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plane: Option<String>,
    /// circle: centred at the frame's rest position, starting a radius away along the plane's
    /// first axis, instead of passing through it; default false.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centered_at_rest: Option<bool>,
    /// line, minimum_jerk: the far end's offset from the rest position [m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub displacement: Option<[f64; 3]>,
    /// minimum_jerk: duration [s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
    /// waypoints: a CSV file with the header `t_s,dx_m,dy_m,dz_m` (offsets from the rest
    /// position; t from 0, increasing).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// waypoints: the same rows inline, `[[t_s, dx_m, dy_m, dz_m], …]`, instead of a file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<[f64; 4]>>,
    /// Orientation target: `initial` (the frame's at the rest pose; default) or `down` (z axis
    /// straight down, x the horizontal projection of the frame's x axis).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<String>,
}

/// The fewest control periods a circle's or line's period, or a minimum-jerk move's
/// duration, may span (ours: 20 samples of a revolution keep its path within 1.2 % of its
/// radius, 1 − cos(π/20)).
pub const MIN_STEPS_PER_MOTION: usize = 20;

/// The kinds of [`TrajectoryConfig`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrajectoryKind {
    /// [`Path::Circle`].
    #[default]
    Circle,
    /// [`Path::Line`].
    Line,
    /// [`Path::MinimumJerk`].
    MinimumJerk,
    /// [`Path::Hold`].
    Hold,
    /// [`Path::Waypoints`].
    Waypoints,
}

impl TrajectoryConfig {
    /// The circle's radius [m].
    pub fn radius(&self) -> f64 {
        self.radius.unwrap_or(0.1)
    }

    /// The circle's or line's period [s].
    pub fn period(&self) -> f64 {
        self.period.unwrap_or(13.0)
    }

    /// Checks that a controller sampling every `control_dt` seconds follows this path: its
    /// period (circle, line) or duration (minimum jerk) spans at least
    /// [`MIN_STEPS_PER_MOTION`] control periods (a 1 ms circle sampled at 5 ms is a point).
    pub fn check_sampling(&self, control_dt: f64) -> Result<(), ConfigError> {
        let (key, t) = match self.kind {
            TrajectoryKind::Circle | TrajectoryKind::Line => ("period", self.period()),
            TrajectoryKind::MinimumJerk => ("duration", self.duration.unwrap_or(f64::INFINITY)),
            TrajectoryKind::Hold | TrajectoryKind::Waypoints => return Ok(()),
        };
        let least = MIN_STEPS_PER_MOTION as f64 * control_dt;
        if t < least {
            return Err(bad(
                format!("trajectory.{key}"),
                t,
                format!(
                    "shorter than {MIN_STEPS_PER_MOTION} control periods of {control_dt} s ({least} s): the controller would not follow it"
                ),
            ));
        }
        Ok(())
    }

    /// The trajectory from the frame's pose at the rest pose; errors name the key.
    pub fn build(&self, at_rest: &Pose) -> Result<Trajectory, ConfigError> {
        use TrajectoryKind as K;
        let kind = self.kind;
        let allowed: &[&str] = match kind {
            K::Circle => &["radius", "period", "plane", "centered_at_rest"],
            K::Line => &["displacement", "period"],
            K::MinimumJerk => &["displacement", "duration"],
            K::Hold => &[],
            K::Waypoints => &["file", "points"],
        };
        let given = [
            ("radius", self.radius.is_some()),
            ("period", self.period.is_some()),
            ("plane", self.plane.is_some()),
            ("centered_at_rest", self.centered_at_rest.is_some()),
            ("displacement", self.displacement.is_some()),
            ("duration", self.duration.is_some()),
            ("file", self.file.is_some()),
            ("points", self.points.is_some()),
        ];
        if let Some((key, _)) = given.iter().find(|(k, g)| *g && !allowed.contains(k)) {
            return Err(bad(
                format!("trajectory.{key}"),
                "(given)",
                format!(
                    "not a key of kind {kind:?}; its keys are: {}",
                    if allowed.is_empty() {
                        "none".to_string()
                    } else {
                        allowed.join(", ")
                    }
                ),
            ));
        }
        let orientation = match self.orientation.as_deref() {
            None | Some("initial") => at_rest.rotation,
            Some("down") => downward_orientation(&at_rest.rotation),
            Some(other) => {
                return Err(bad(
                    "trajectory.orientation",
                    format!("\"{other}\""),
                    "expected initial or down",
                ))
            }
        };
        let p0 = at_rest.translation;
        let positive = |key: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(bad(format!("trajectory.{key}"), v, "must be positive"))
            }
        };
        let displacement = || -> Result<Vector3<f64>, ConfigError> {
            let d = self.displacement.ok_or_else(|| {
                bad(
                    "trajectory.displacement",
                    "(missing)",
                    "give [dx, dy, dz] in m",
                )
            })?;
            if d.iter().any(|x| !x.is_finite() || x.abs() > 10.0) {
                return Err(bad(
                    "trajectory.displacement",
                    format!("{d:?}"),
                    "must be finite, at most 10 m",
                ));
            }
            Ok(Vector3::from(d))
        };
        let path = match kind {
            K::Hold => Path::Hold { point: p0 },
            K::Circle => {
                let radius = self.radius();
                if !(radius.is_finite() && (0.0..=10.0).contains(&radius)) {
                    return Err(bad("trajectory.radius", radius, "must be in [0, 10] m"));
                }
                let period = positive("period", self.period())?;
                let (u, v) = match self.plane.as_deref() {
                    None | Some("xy") => (Vector3::x(), Vector3::y()),
                    Some("yz") => (Vector3::y(), Vector3::z()),
                    Some("zx") => (Vector3::z(), Vector3::x()),
                    Some(other) => {
                        return Err(bad(
                            "trajectory.plane",
                            format!("\"{other}\""),
                            "expected xy, yz or zx",
                        ))
                    }
                };
                let center = if self.centered_at_rest.unwrap_or(false) {
                    p0
                } else {
                    p0 - u * radius
                };
                Path::Circle {
                    center,
                    radius,
                    period,
                    u,
                    v,
                }
            }
            K::Line => Path::Line {
                start: p0,
                displacement: displacement()?,
                period: positive("period", self.period())?,
            },
            K::MinimumJerk => Path::MinimumJerk {
                start: p0,
                displacement: displacement()?,
                duration: positive(
                    "duration",
                    self.duration.ok_or_else(|| {
                        bad("trajectory.duration", "(missing)", "give the duration in s")
                    })?,
                )?,
            },
            K::Waypoints => {
                let rows = match (&self.file, &self.points) {
                    (Some(f), None) => read_waypoints(f)?,
                    (None, Some(p)) => p.clone(),
                    _ => {
                        return Err(bad(
                            "trajectory.file",
                            "(missing or doubled)",
                            "give exactly one of trajectory.file and trajectory.points",
                        ))
                    }
                };
                waypoints(
                    p0,
                    &rows,
                    self.file.as_deref().unwrap_or("trajectory.points"),
                )?
            }
        };
        Ok(Trajectory { path, orientation })
    }
}

/// The most waypoints a trajectory may have.
pub const MAX_WAYPOINTS: usize = 1_000_000;
/// The largest waypoint file read [bytes]: 64 MiB (a million rows of four numbers).
pub const MAX_WAYPOINT_BYTES: u64 = 64 << 20;

fn read_waypoints(path: &str) -> Result<Vec<[f64; 4]>, ConfigError> {
    let field = "trajectory.file";
    let text = rbd::read_text(
        std::path::Path::new(path),
        MAX_WAYPOINT_BYTES,
        "a waypoint file",
    )
    .map_err(|e| bad(field, format!("\"{path}\""), format!("cannot read: {e}")))?;
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| bad(field, format!("\"{path}\""), e.to_string()))?
        .clone();
    let expected = ["t_s", "dx_m", "dy_m", "dz_m"];
    if header.iter().map(str::trim).ne(expected) {
        return Err(bad(
            field,
            format!("\"{path}\""),
            format!(
                "line 1: header is \"{}\", expected \"{}\"",
                header.iter().collect::<Vec<_>>().join(","),
                expected.join(",")
            ),
        ));
    }
    let mut rows = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let line = i + 2;
        let record =
            record.map_err(|e| bad(field, format!("\"{path}\""), format!("line {line}: {e}")))?;
        if rows.len() >= MAX_WAYPOINTS {
            return Err(bad(
                field,
                format!("\"{path}\""),
                format!("more than {MAX_WAYPOINTS} waypoints"),
            ));
        }
        let mut row = [0.0; 4];
        for (k, cell) in record.iter().enumerate() {
            if k >= 4 {
                return Err(bad(
                    field,
                    format!("\"{path}\""),
                    format!("line {line}: more than 4 columns"),
                ));
            }
            row[k] = cell.trim().parse().map_err(|_| {
                bad(
                    field,
                    format!("\"{path}\""),
                    format!(
                        "line {line}, column {}: \"{cell}\" is not a number",
                        expected[k]
                    ),
                )
            })?;
        }
        if record.len() < 4 {
            return Err(bad(
                field,
                format!("\"{path}\""),
                format!("line {line}: fewer than 4 columns"),
            ));
        }
        rows.push(row);
    }
    Ok(rows)
}

fn waypoints(p0: Vector3<f64>, rows: &[[f64; 4]], source: &str) -> Result<Path, ConfigError> {
    let field = "trajectory.waypoints";
    if rows.len() < 2 {
        return Err(bad(field, source, "needs at least two waypoints"));
    }
    for (i, r) in rows.iter().enumerate() {
        if r.iter().any(|x| !x.is_finite()) {
            return Err(bad(
                field,
                source,
                format!("waypoint {i}: {r:?} is not finite"),
            ));
        }
        if i == 0 && r[0] != 0.0 {
            return Err(bad(
                field,
                source,
                format!("waypoint 0: t = {} s, must be 0", r[0]),
            ));
        }
        if i > 0 && r[0] <= rows[i - 1][0] {
            return Err(bad(
                field,
                source,
                format!("waypoint {i}: t = {} s does not increase", r[0]),
            ));
        }
    }
    Ok(Path::Waypoints {
        start: p0,
        times: rows.iter().map(|r| r[0]).collect(),
        offsets: rows
            .iter()
            .map(|r| Vector3::new(r[1], r[2], r[3]))
            .collect(),
    })
}
