//! The arm of a trial ([`RobotConfig`]): a built-in model or a URDF file, its home and tool.

use crate::plant::in_range;
use rbd::Model;
use serde::{Deserialize, Serialize};

/// The arm: a built-in model (`rbd::builtin::NAMES`) or a URDF file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    /// Built-in name or URDF path.
    pub model: String,
    /// Tool length of a built-in model with a tool frame [m]; default
    /// [`rbd::builtin::DEFAULT_TOOL_LENGTH`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool_length: Option<f64>,
    /// The model's home configuration [deg, or m for prismatic joints]: the rest pose of the
    /// generic controller and where it is sized; default the model's own (`rbd::Model::home`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub home_deg: Option<Vec<f64>>,
    /// Joints to lock at their home position (names or globs such as `"gripper_*"`; as
    /// Pinocchio's `buildReducedModel`: the model is reduced, the locked bodies' inertia
    /// merged). Default: the end effector's joints (`rbd::end_effector_joints`: a gripper's
    /// `<mimic>`-coupled joints and those below them); `[]` locks none. A `<mimic>` joint must
    /// be locked with the joint it follows (the coupling is not simulated): a list that leaves
    /// one free is refused by name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lock: Option<Vec<String>>,
    /// Mass of a tool as a point at the model's tip frame ([`rbd::Model::tip_frame`]) [kg];
    /// the controller knows it, as a user who enters the load data would.
    #[serde(default)]
    pub tool_mass: f64,
}

impl RobotConfig {
    /// The model (its load warnings in `Model::warnings`).
    pub fn load(&self) -> Result<Model, String> {
        let mut model = self.named()?;
        if let Some(home) = &self.home_deg {
            if home.len() != model.nv() {
                return Err(format!(
                    "robot.home_deg has {} values: expected {} (one per joint: {})",
                    home.len(),
                    model.nv(),
                    model.joint_names()
                ));
            }
            for (j, (v, joint)) in home.iter().zip(&model.joints).enumerate() {
                let x = if joint.joint_type == rbd::JointType::Prismatic {
                    *v
                } else {
                    v.to_radians()
                };
                let (lo, hi) = (joint.limits.lower, joint.limits.upper);
                if !(x.is_finite() && x >= lo && x <= hi) {
                    return Err(format!(
                        "robot.home_deg[{j}] = {v}: joint {} must stay within its limits [{lo:.4}, {hi:.4}] (rad or m)",
                        joint.name
                    ));
                }
                model.home[j] = x;
            }
        }
        let mut model = self.locked(model)?;
        if self.home_deg.is_none() {
            if let Some((rest, c, c0)) = super::rest::nonsingular_rest(&model) {
                let moved: Vec<String> = (0..model.nv())
                    .filter(|&j| rest[j] != model.home[j])
                    .map(|j| {
                        format!(
                            "joint {} ({}) {:.1}° → {:.1}°",
                            j + 1,
                            model.joints[j].name,
                            model.home[j].to_degrees(),
                            rest[j].to_degrees()
                        )
                    })
                    .collect();
                model.warnings.push(format!(
                    "the model's home is singular for its task (σ_min/σ_max {c0:.1e}): the default rest moves {} (σ_min/σ_max {c:.2}); give robot.home_deg to choose another",
                    moved.join(", ")
                ));
                model.home = rest.iter().copied().collect();
            }
        }
        in_range("robot.tool_mass", self.tool_mass, 0.0, 100.0)?;
        if self.tool_mass > 0.0 {
            let tool = &model.frames[model.tip_frame()];
            let Some(body) = tool.body else {
                return Err(format!(
                    "robot.tool_mass = {}: the tip frame {} is not on a moving link",
                    self.tool_mass, tool.name
                ));
            };
            let point = rbd::spatial::Inertia {
                mass: self.tool_mass,
                com: tool.placement.translation,
                inertia_com: nalgebra::Matrix3::zeros(),
            };
            model.inertias[body] = model.inertias[body].merged(&point);
        }
        Ok(model)
    }

    /// `model` with the joints of `lock` (or its end effector's) locked at home.
    fn locked(&self, model: Model) -> Result<Model, String> {
        let joints: Vec<usize> = match &self.lock {
            None => rbd::end_effector_joints(&model),
            Some(patterns) => {
                let mut joints = Vec::new();
                for (k, p) in patterns.iter().enumerate() {
                    let pattern = glob::Pattern::new(p)
                        .map_err(|e| format!("robot.lock[{k}] = {p:?}: not a glob: {e}"))?;
                    let hits: Vec<usize> = (0..model.nv())
                        .filter(|&j| pattern.matches(&model.joints[j].name))
                        .collect();
                    if hits.is_empty() {
                        return Err(format!(
                            "robot.lock[{k}] = {p:?} names no joint of {} (its joints: {})",
                            model.name,
                            model.joint_names()
                        ));
                    }
                    joints.extend(hits);
                }
                joints.sort_unstable();
                joints.dedup();
                joints
            }
        };
        let reduced = if joints.is_empty() {
            model
        } else {
            let lock: Vec<(usize, f64)> = joints.iter().map(|&j| (j, model.home[j])).collect();
            rbd::lock_joints(&model, &lock).map_err(|e| format!("robot.lock: {e}"))?
        };
        // A <mimic> joint left free would move on its own: the coupling is not simulated.
        if let Some(j) = reduced.joints.iter().find(|j| j.mimic.is_some()) {
            let master = &j.mimic.as_ref().expect("found by its mimic").joint;
            let free = reduced.joints.iter().any(|k| &k.name == master);
            return Err(format!(
                "robot.lock: joint {} follows {master} by <mimic>, which {}, and the coupling is not simulated: lock both (robot.lock = [\"{master}\", \"{}\", …]; the default locks an end effector's coupled joints)",
                j.name,
                if free { "stays free" } else { "is locked" },
                j.name
            ));
        }
        Ok(reduced)
    }

    fn named(&self) -> Result<Model, String> {
        rbd::builtin::resolve(&self.model, self.tool_length).map_err(|e| match e {
            rbd::ModelError::UnknownModel { .. } => format!("robot.model = {e}"),
            rbd::ModelError::BadToolLength { .. } => format!("robot.tool_length: {e}"),
            e => format!("robot.model: {e}"),
        })
    }
}
