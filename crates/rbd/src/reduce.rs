//! Locking joints out of a model, as Pinocchio's `buildReducedModel` does: a locked joint
//! becomes a fixed one at its stated position, its body's inertia merged into the body it is
//! now fixed to, its frames and shapes moved with it.

use crate::model::{Locked, Model};
use crate::spatial::Pose;
use crate::{kinematics::joint_transform, ModelError};

/// `model` with the joints `lock` (index, position [rad or m]) fixed at those positions: the
/// same kinematics and dynamics on the remaining joints as the full model with the locked ones
/// held there (M, g, frames — `crates/rbd/tests/reduce.rs` against Pinocchio's
/// `buildReducedModel`). The remaining joints keep their order; what was locked is recorded
/// in [`Model::locked`]. Refuses a position outside its joint's range, an index out of range,
/// or locking every joint.
pub fn lock_joints(model: &Model, lock: &[(usize, f64)]) -> Result<Model, ModelError> {
    let n = model.nv();
    let mut position = vec![None; n];
    for &(j, q) in lock {
        let joint = model.joints.get(j).ok_or_else(|| ModelError::Reduce {
            message: format!("no joint {j} to lock: the model has {n}"),
        })?;
        if !(q >= joint.limits.lower && q <= joint.limits.upper) {
            return Err(ModelError::Reduce {
                message: format!(
                    "joint {} locked at {q}, outside its range [{}, {}]",
                    joint.name, joint.limits.lower, joint.limits.upper
                ),
            });
        }
        position[j] = Some(q);
    }
    if position.iter().all(Option::is_some) {
        return Err(ModelError::Reduce {
            message: "every joint would be locked: nothing would move".into(),
        });
    }
    let mut out = model.clone();
    out.joints.clear();
    out.inertias.clear();
    out.armature.clear();
    out.home.clear();
    // Where each old body now sits: the new body (None: the base) and its pose in it.
    let mut anchor: Vec<(Option<usize>, Pose)> = Vec::with_capacity(n);
    for (i, joint) in model.joints.iter().enumerate() {
        let (body, at) = match joint.parent {
            Some(p) => anchor[p],
            None => (None, Pose::identity()),
        };
        match position[i] {
            Some(q) => {
                let pose = at.compose(&joint_transform(joint, q));
                if let Some(b) = body {
                    out.inertias[b] = out.inertias[b].merged(&model.inertias[i].transformed(&pose));
                }
                anchor.push((body, pose));
            }
            None => {
                let mut kept = joint.clone();
                kept.parent = body;
                kept.placement = at.compose(&joint.placement);
                kept.placement_is_translation =
                    kept.placement.rotation == nalgebra::Matrix3::identity();
                anchor.push((Some(out.joints.len()), Pose::identity()));
                out.joints.push(kept);
                out.inertias.push(model.inertias[i]);
                out.armature.push(model.armature[i]);
                out.home.push(model.home[i]);
            }
        }
    }
    let moved = |body: Option<usize>, placement: &Pose| match body {
        Some(b) => (anchor[b].0, anchor[b].1.compose(placement)),
        None => (None, *placement),
    };
    for f in out.frames.iter_mut() {
        (f.body, f.placement) = moved(f.body, &f.placement);
    }
    for g in out.geometry.iter_mut() {
        (g.body, g.placement) = moved(g.body, &g.placement);
    }
    // The frames each locked joint carried: on its body and those below it (up to the next
    // joint that stays), and its followers' links.
    let carried_by = |i: usize| -> Vec<String> {
        let mut below = vec![false; n];
        below[i] = true;
        for k in i + 1..n {
            if let Some(p) = model.joints[k].parent {
                below[k] = below[p] && position[k].is_some();
            }
        }
        let follows = &model.joints[i].followers;
        model
            .frames
            .iter()
            .filter(|f| f.body.is_some_and(|b| below[b]) || follows.contains(&f.name))
            .map(|f| f.name.clone())
            .collect()
    };
    out.locked = model.locked.clone();
    out.locked.extend((0..n).filter_map(|i| {
        position[i].map(|q| Locked {
            name: model.joints[i].name.clone(),
            position: q,
            prismatic: model.joints[i].joint_type == crate::JointType::Prismatic,
            frames: carried_by(i),
        })
    }));
    Ok(out)
}

/// The most mass a branch of an end effector carries, as a share of the model's moving mass
/// (ours: a hand's fingers weigh well under 1 % of an arm; an arm of a two-armed robot, half).
pub const END_EFFECTOR_BRANCH_MASS: f64 = 0.05;

/// The joints of an end effector, which a model of the arm locks by default: every joint in a
/// URDF `<mimic>` relation (a gripper's coupled fingers and the joint they follow, a fixed
/// joint's mimic included), the joints of a fork of two or more light branches below a moving
/// body (fingers without `<mimic>`: each branch under [`END_EFFECTOR_BRANCH_MASS`] of the
/// moving mass), and every joint below one. Empty for an arm without a gripper.
pub fn end_effector_joints(model: &Model) -> Vec<usize> {
    let n = model.nv();
    // Each joint's subtree mass: its body and every body below (children follow parents).
    let mut below: Vec<f64> = model.inertias.iter().map(|i| i.mass).collect();
    for i in (0..n).rev() {
        if let Some(p) = model.joints[i].parent {
            below[p] += below[i];
        }
    }
    let moving: f64 = model.inertias.iter().map(|i| i.mass).sum();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, joint) in model.joints.iter().enumerate() {
        if let Some(p) = joint.parent {
            children[p].push(i);
        }
    }
    let light_fork = |p: usize| {
        children[p].len() >= 2
            && children[p]
                .iter()
                .all(|&c| below[c] < END_EFFECTOR_BRANCH_MASS * moving)
    };
    let mut gripper = vec![false; n];
    // A joint another follows carries that follower in `followers` (the URDF loader records
    // every <mimic>, a moving joint's too).
    for (i, joint) in model.joints.iter().enumerate() {
        gripper[i] = joint.mimic.is_some() || !joint.followers.is_empty();
        if let Some(p) = joint.parent {
            gripper[i] |= gripper[p] || light_fork(p);
        }
    }
    (0..n).filter(|&i| gripper[i]).collect()
}
