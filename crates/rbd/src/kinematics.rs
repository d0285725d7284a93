//! Forward kinematics, frame Jacobians and J̇ q̇.

use crate::data::Data;
use crate::model::{Joint, JointType, Model};
use crate::spatial::{axis_angle_to_matrix_sc, Motion, Pose};
use nalgebra::{DVector, Matrix3, Vector3, Vector6};

/// The frame in which a frame Jacobian is expressed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reference {
    /// Velocity of the frame origin and angular velocity, in base coordinates
    /// (Pinocchio's `LOCAL_WORLD_ALIGNED`).
    Base,
    /// The same two vectors in the frame's own coordinates (Pinocchio's `LOCAL`).
    Local,
}

/// The joint's transform λXᵢ(q) = X_T · X_J(q): placement, then the joint motion.
#[inline]
pub fn joint_transform(joint: &Joint, q: f64) -> Pose {
    let p = &joint.placement;
    match joint.joint_type {
        JointType::Revolute => {
            let (s, c) = crate::trig::sin_cos(q);
            let r = &p.rotation;
            let rotation = match joint.aligned {
                // R_T · R_k(q) only mixes two columns of R_T.
                Some(k) => {
                    let (a, b) = ((k + 1) % 3, (k + 2) % 3);
                    let mut out = *r;
                    let ca = r.column(a);
                    let cb = r.column(b);
                    out.set_column(a, &(ca * c + cb * s));
                    out.set_column(b, &(cb * c - ca * s));
                    out
                }
                None => r * axis_angle_to_matrix_sc(&joint.axis, s, c),
            };
            Pose {
                rotation,
                translation: p.translation,
            }
        }
        JointType::Prismatic => Pose {
            rotation: p.rotation,
            translation: p.translation + p.rotation * (joint.axis * q),
        },
    }
}

/// Forward kinematics: body poses ⁰Xᵢ = ⁰X_λ(i) · X_T · X_J(qᵢ), into `data.body_poses`, and
/// the joints' motion subspaces Sᵢ in base coordinates (every algorithm after it needs them),
/// into `data.motion_subspace`.
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &DVector<f64>) {
    assert_eq!(q.len(), model.nv(), "q has the wrong length");
    let identity = Pose::identity();
    for (i, joint) in model.joints.iter().enumerate() {
        let parent = match joint.parent {
            Some(p) => &data.body_poses[p],
            None => &identity,
        };
        let xt = &joint.placement;
        let mut p = parent.rotation * xt.translation + parent.translation;
        // (R_λ R_T) R_J(q), skipping R_T when it is the identity (the common case).
        let r_base = if joint.placement_is_translation {
            parent.rotation
        } else {
            parent.rotation * xt.rotation
        };
        let rotation = match joint.joint_type {
            JointType::Revolute => {
                let (s, c) = crate::trig::sin_cos(q[i]);
                match joint.aligned {
                    Some(k) => {
                        // R_k(q) only mixes the two other columns.
                        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
                        let mut r = r_base;
                        let ca = r_base.column(a);
                        let cb = r_base.column(b);
                        r.set_column(a, &(ca * c + cb * s));
                        r.set_column(b, &(cb * c - ca * s));
                        r
                    }
                    None => r_base * axis_angle_to_matrix_sc(&joint.axis, s, c),
                }
            }
            JointType::Prismatic => {
                p += r_base * (joint.axis * q[i]);
                r_base
            }
        };
        data.body_poses[i] = Pose {
            rotation,
            translation: p,
        };
        data.motion_subspace[i] = motion_subspace(joint, &rotation, &p);
    }
}

/// The joint's motion subspace in base coordinates at body pose (`r`, `p`): Sᵢ = (pᵢ × zᵢ, zᵢ)
/// for a revolute joint with world axis zᵢ through pᵢ, (zᵢ, 0) for a prismatic one.
#[inline(always)]
fn motion_subspace(joint: &Joint, r: &Matrix3<f64>, p: &Vector3<f64>) -> Motion {
    let z = match joint.aligned {
        Some(k) => r.column(k).into_owned(),
        None => r * joint.axis,
    };
    match joint.joint_type {
        JointType::Revolute => Motion {
            lin: p.cross(&z),
            ang: z,
        },
        JointType::Prismatic => Motion {
            lin: z,
            ang: Vector3::zeros(),
        },
    }
}

/// The pose ⁰X_f = ⁰X_body · X_placement of frame `frame` (after [`forward_kinematics`]).
#[inline]
pub fn frame_pose(model: &Model, data: &Data, frame: usize) -> Pose {
    let f = &model.frames[frame];
    match f.body {
        Some(b) => data.body_poses[b].compose(&f.placement),
        None => f.placement,
    }
}

/// The pose of frame `frame` at configuration q, on a throw-away workspace (allocates; for
/// recording and set-up, not hot paths).
pub fn frame_pose_at(model: &Model, frame: usize, q: &DVector<f64>) -> Pose {
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q);
    frame_pose(model, &data, frame)
}

/// Writes the pose of every frame into `data.frame_poses` (after [`forward_kinematics`]).
pub fn update_frame_poses(model: &Model, data: &mut Data) {
    for k in 0..model.frames.len() {
        data.frame_poses[k] = frame_pose(model, data, k);
    }
}

/// The geometric Jacobian of frame `frame`, 6 × n, into `data.jacobian` (from the body poses
/// and motion subspaces of [`forward_kinematics`]): column j is (zⱼ × (p_f − pⱼ), zⱼ) for a revolute joint that supports
/// the frame, (zⱼ, 0) for a prismatic one, zero otherwise; rows (v, ω) of the frame origin.
/// With [`Reference::Local`] both halves are rotated into the frame: (Rᵀ v, Rᵀ ω).
/// Returns the frame's pose.
pub fn frame_jacobian(model: &Model, data: &mut Data, frame: usize, reference: Reference) -> Pose {
    let pose = frame_pose(model, data, frame);
    let p = pose.translation;
    // Column-major 6 × n: column j is the slice [6j, 6j + 6).
    let jac = data.jacobian.as_mut_slice();
    jac.fill(0.0);
    let mut k = model.frames[frame].body;
    while let Some(j) = k {
        let joint = &model.joints[j];
        let body = &data.body_poses[j];
        // The world axis zⱼ as forward kinematics left it in Sⱼ.
        let s = &data.motion_subspace[j];
        let (v, w) = match joint.joint_type {
            JointType::Revolute => (s.ang.cross(&(p - body.translation)), s.ang),
            JointType::Prismatic => (s.lin, Vector3::zeros()),
        };
        let (v, w) = match reference {
            Reference::Base => (v, w),
            Reference::Local => (pose.rotation.tr_mul(&v), pose.rotation.tr_mul(&w)),
        };
        let col = &mut jac[6 * j..6 * j + 6];
        col[..3].copy_from_slice(v.as_slice());
        col[3..].copy_from_slice(w.as_slice());
        k = model.joints[j].parent;
    }
    pose
}

/// Forward kinematics followed by [`frame_jacobian`].
pub fn compute_frame_jacobian(
    model: &Model,
    data: &mut Data,
    q: &DVector<f64>,
    frame: usize,
    reference: Reference,
) -> Pose {
    forward_kinematics(model, data, q);
    frame_jacobian(model, data, frame, reference)
}

/// Body velocities vᵢ = v_λ(i) + Sᵢ q̇ᵢ (after [`forward_kinematics`]).
pub fn body_velocities(model: &Model, data: &mut Data, qd: &DVector<f64>) {
    assert_eq!(qd.len(), model.nv(), "q̇ has the wrong length");
    for (i, joint) in model.joints.iter().enumerate() {
        let vj = data.motion_subspace[i].scale(qd[i]);
        data.v[i] = match joint.parent {
            Some(p) => data.v[p].add(&vj),
            None => vj,
        };
    }
}

/// J̇(q, q̇) q̇ of frame `frame` in base coordinates: the classical acceleration (linear, then
/// angular) of the frame origin when q̈ = 0 and gravity is ignored. With spatial accelerations
/// aᵢ = a_λ + vᵢ × Sᵢ q̇ᵢ, the origin point p accelerates at a_lin + a_ang × p + ω × ṗ.
pub fn frame_jdot_qdot(
    model: &Model,
    data: &mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    frame: usize,
) -> Vector6<f64> {
    forward_kinematics(model, data, q);
    body_velocities(model, data, qd);
    for (i, joint) in model.joints.iter().enumerate() {
        let c = data.v[i].cross(&data.motion_subspace[i].scale(qd[i]));
        data.a[i] = match joint.parent {
            Some(p) => data.a[p].add(&c),
            None => c,
        };
    }
    let Some(b) = model.frames[frame].body else {
        return Vector6::zeros();
    };
    let p = frame_pose(model, data, frame).translation;
    let (a, v) = (&data.a[b], &data.v[b]);
    let pd = v.velocity_at(&p);
    let lin = a.velocity_at(&p) + v.ang.cross(&pd);
    Vector6::new(lin.x, lin.y, lin.z, a.ang.x, a.ang.y, a.ang.z)
}
