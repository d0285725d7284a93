//! The constant robot [`Model`]: joints, body inertias, frames and limits.

use crate::error::ModelError;
use crate::spatial::{Inertia, Pose};
use nalgebra::{DVector, Vector3};

/// The kind of a one-degree-of-freedom joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointType {
    /// Rotation about the axis (URDF `revolute` and `continuous`).
    Revolute,
    /// Translation along the axis (URDF `prismatic`).
    Prismatic,
}

/// Position, velocity and effort limits of one joint (±∞ where the URDF gives none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Lower position limit [rad or m].
    pub lower: f64,
    /// Upper position limit [rad or m].
    pub upper: f64,
    /// Velocity limit [rad/s or m/s].
    pub velocity: f64,
    /// Effort limit [N·m or N].
    pub effort: f64,
}

impl JointLimits {
    /// No limits at all.
    pub fn unlimited() -> Self {
        Self {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity: f64::INFINITY,
            effort: f64::INFINITY,
        }
    }
}

/// One moving joint; joint `i` moves body `i`.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The URDF joint name.
    pub name: String,
    /// Revolute or prismatic.
    pub joint_type: JointType,
    /// Unit axis in the joint frame.
    pub axis: Vector3<f64>,
    /// `Some(k)` when the axis is exactly +e_k: the rotation is then built from one sine/cosine pair.
    pub aligned: Option<usize>,
    /// The parent body, `None` for the fixed base.
    pub parent: Option<usize>,
    /// Placement of the joint frame in the parent body frame at q = 0 (Featherstone's X_T).
    pub placement: Pose,
    /// Whether `placement` has the identity rotation (lets kinematics skip a product).
    pub placement_is_translation: bool,
    /// Limits.
    pub limits: JointLimits,
    /// Viscous damping coefficient from URDF `<dynamics damping>` [N·m·s/rad].
    pub damping: f64,
    /// Coulomb friction from URDF `<dynamics friction>` [N·m].
    pub friction: f64,
    /// URDF `<mimic>`: this joint follows another one (a gripper's coupled fingers).
    pub mimic: Option<Mimic>,
    /// The links that move with the URDF joints (moving or fixed) whose `<mimic>` follows
    /// this one, and the links below them: a gripper's fingers.
    pub followers: Vec<String>,
}

/// A URDF `<mimic>`: q = multiplier · q_joint + offset.
#[derive(Clone, Debug, PartialEq)]
pub struct Mimic {
    /// The joint it follows.
    pub joint: String,
    /// The multiplier (URDF default 1).
    pub multiplier: f64,
    /// The offset [rad or m] (URDF default 0).
    pub offset: f64,
}

/// A joint locked by [`lock_joints`](crate::lock_joints): where, and the frames that moved
/// with its body (which [`Model::tip_frame`] passes over).
#[derive(Clone, Debug, PartialEq)]
pub struct Locked {
    /// The joint's name.
    pub name: String,
    /// Its position [rad or m].
    pub position: f64,
    /// Whether it is prismatic (the position in m).
    pub prismatic: bool,
    /// The frames it carried (its bodies' and its `<mimic>` followers' links), now on the body
    /// it was locked to.
    pub frames: Vec<String>,
}

/// A named frame rigidly attached to a body (or to the base).
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// The frame name (a URDF link name, or one added with [`Model::add_frame`]).
    pub name: String,
    /// The body it is attached to; `None` for the base.
    pub body: Option<usize>,
    /// Its placement in that body's frame.
    pub placement: Pose,
    /// The frame of its parent link (of the frame it was added to); `None` for the root.
    pub parent: Option<usize>,
    /// Its link's own mass [kg] (0 for an added frame), merged into `body`'s inertia.
    pub mass: f64,
}

/// A fixed-base kinematic tree with one-degree-of-freedom joints. Constant after loading;
/// every algorithm reads it and writes only to a [`Data`](crate::Data).
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Robot name.
    pub name: String,
    /// Where the model came from (a path or `<built-in NAME>`), used in messages.
    pub source: String,
    /// Moving joints in Pinocchio's order: depth first from the root, the children of a link
    /// sorted by joint name; so `joints[i].parent < Some(i)`.
    pub joints: Vec<Joint>,
    /// Body inertias in body frames (links merged across fixed joints).
    pub inertias: Vec<Inertia>,
    /// Named frames.
    pub frames: Vec<Frame>,
    /// Gravity in the base frame [m/s²].
    pub gravity: Vector3<f64>,
    /// Joint armature Iₐ [kg·m² or kg] (reflected rotor inertia), added to the diagonal of M as
    /// Pinocchio's `armature`; zero when loaded from URDF.
    pub armature: Vec<f64>,
    /// What the loader accepted but a user should know (e.g. a slightly negative inertia).
    pub warnings: Vec<String>,
    /// The configuration the model's maker calls home [rad or m] (Pinocchio keeps it among
    /// its reference configurations). From a URDF: zero for each joint where zero is inside
    /// its limits by a tenth of its range, the middle of its range otherwise; a built-in model
    /// may set its own.
    pub home: Vec<f64>,
    /// The links' shapes for drawing (from a URDF's visual or collision elements; none for the
    /// built-in models).
    pub geometry: Vec<crate::geometry::Geometry>,
    /// The joints locked out of this model, in the loaded model's order (none as loaded).
    pub locked: Vec<Locked>,
}

impl Model {
    /// Number of degrees of freedom n (= dim q = dim q̇).
    #[inline]
    pub fn nv(&self) -> usize {
        self.joints.len()
    }

    /// The joints' names, comma separated (for messages).
    pub fn joint_names(&self) -> String {
        let names: Vec<&str> = self.joints.iter().map(|j| j.name.as_str()).collect();
        names.join(", ")
    }

    /// The index of the frame called `name`.
    pub fn frame_id(&self, name: &str) -> Result<usize, ModelError> {
        self.frames
            .iter()
            .position(|f| f.name == name)
            .ok_or_else(|| ModelError::UnknownFrame {
                name: name.to_string(),
                available: self
                    .frames
                    .iter()
                    .map(|f| f.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// The tip of the longest chain: of the bodies with the most revolute joints between them
    /// and the base, the one with the fewest prismatic joints (so a gripper's fingers do not
    /// win over its hand), and of the frames on it the last one defined (the most distal
    /// frame a URDF usually adds: flange, tool0, TCP) that was on it before any locked joint's
    /// bodies were merged in and is not on a rigid finger (a branch with mass beside another
    /// at a fork): a gripper's fingertips are not the arm's tip.
    pub fn tip_frame(&self) -> usize {
        let count = |mut b: Option<usize>, ty: JointType| {
            let mut k = 0;
            while let Some(i) = b {
                k += (self.joints[i].joint_type == ty) as usize;
                b = self.joints[i].parent;
            }
            k
        };
        let key = |b: Option<usize>| {
            (
                count(b, JointType::Revolute),
                std::cmp::Reverse(count(b, JointType::Prismatic)),
            )
        };
        let body = (0..self.nv()).map(Some).max_by_key(|&b| key(b)).flatten();
        let carried = |f: &Frame| self.locked.iter().any(|l| l.frames.contains(&f.name));
        let fingers = self.finger_frames(body);
        self.frames
            .iter()
            .enumerate()
            .rposition(|(i, f)| f.body == body && !carried(f) && !fingers[i])
            .or_else(|| self.frames.iter().rposition(|f| f.body == body))
            .unwrap_or(self.frames.len() - 1)
    }

    /// The frames on `body` that belong to a fork's massive branches: where a frame of the body
    /// has two or more child branches of fixed links that carry mass (a hand's rigid fingers),
    /// every frame of those branches.
    fn finger_frames(&self, body: Option<usize>) -> Vec<bool> {
        let nf = self.frames.len();
        let on = |i: usize| self.frames[i].body == body;
        // Each frame's subtree mass on the body; children come after their parents.
        let mut mass: Vec<f64> = self.frames.iter().map(|f| f.mass).collect();
        for i in (0..nf).rev() {
            if let Some(p) = self.frames[i].parent.filter(|&p| on(i) && on(p)) {
                mass[p] += mass[i];
            }
        }
        let mut finger = vec![false; nf];
        for i in 0..nf {
            let Some(p) = self.frames[i].parent.filter(|&p| on(i) && on(p)) else {
                continue;
            };
            let massive_siblings = (0..nf)
                .filter(|&k| on(k) && self.frames[k].parent == Some(p) && mass[k] > 0.0)
                .count();
            finger[i] = finger[p] || (massive_siblings >= 2 && mass[i] > 0.0);
        }
        finger
    }

    /// The joints that move no mass: nothing with mass on their body or below it (a
    /// kinematics-only URDF without `<inertial>` elements gives all of them). Their M(q) is
    /// singular, so no dynamics, M⁻¹ or W = M is possible on them.
    pub fn massless_joints(&self) -> Vec<&str> {
        let n = self.nv();
        let mut mass: Vec<f64> = self.inertias.iter().map(|i| i.mass).collect();
        for i in (0..n).rev() {
            if let Some(p) = self.joints[i].parent {
                mass[p] += mass[i];
            }
        }
        (0..n)
            .filter(|&i| (mass[i] <= 0.0 || mass[i].is_nan()) && self.armature[i] <= 0.0)
            .map(|i| self.joints[i].name.as_str())
            .collect()
    }

    /// Adds (or, if the name exists, moves) a frame at `placement` in the frame `parent`.
    pub fn add_frame(
        &mut self,
        name: &str,
        parent: &str,
        placement: Pose,
    ) -> Result<usize, ModelError> {
        let parent = self.frame_id(parent)?;
        let p = &self.frames[parent];
        let frame = Frame {
            name: name.to_string(),
            body: p.body,
            placement: p.placement.compose(&placement),
            parent: Some(parent),
            mass: 0.0,
        };
        match self.frames.iter().position(|f| f.name == name) {
            Some(i) => {
                self.frames[i] = frame;
                Ok(i)
            }
            None => {
                self.frames.push(frame);
                Ok(self.frames.len() - 1)
            }
        }
    }

    /// Whether body `j` is body `i` or one of its ancestors (joint j moves body i).
    #[inline]
    pub fn supports(&self, j: usize, i: usize) -> bool {
        let mut k = Some(i);
        while let Some(b) = k {
            if b == j {
                return true;
            }
            if b < j {
                return false;
            }
            k = self.joints[b].parent;
        }
        false
    }

    /// Effort limits as a vector [N·m or N].
    pub fn effort_limits(&self) -> DVector<f64> {
        DVector::from_iterator(self.nv(), self.joints.iter().map(|j| j.limits.effort))
    }

    /// Lower position limits.
    pub fn lower_limits(&self) -> DVector<f64> {
        DVector::from_iterator(self.nv(), self.joints.iter().map(|j| j.limits.lower))
    }

    /// Upper position limits.
    pub fn upper_limits(&self) -> DVector<f64> {
        DVector::from_iterator(self.nv(), self.joints.iter().map(|j| j.limits.upper))
    }

    /// Total mass of the moving bodies.
    pub fn mass(&self) -> f64 {
        self.inertias.iter().map(|i| i.mass).sum()
    }
}
