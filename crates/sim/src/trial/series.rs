//! The recorded series as a table: one column per joint and axis, named with its unit.

use super::Sample;
use rbd::{JointType, Model};

/// The series' column names: `t_s`, then `q_<joint>_rad` (`_m` for a prismatic joint),
/// `qd_<joint>_rad_s`, `tau_<joint>_nm`, the frame, target and force along x, y, z, and
/// `conflict_power_w` — the order of [`Sample::values`].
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
    head
}

impl Sample {
    /// The sample's values in the order of [`series_columns`].
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        std::iter::once(self.t)
            .chain(self.q.iter().copied())
            .chain(self.qd.iter().copied())
            .chain(self.tau.iter().copied())
            .chain(self.position)
            .chain(self.target)
            .chain(self.force)
            .chain(std::iter::once(self.conflict_power_w))
    }
}
