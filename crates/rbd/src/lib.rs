//! # rbd — rigid-body kinematics and dynamics of fixed-base arms
//!
//! A constant [`Model`] (from URDF, or built in: the KUKA LBR iiwa 7 R800 and a planar 3R arm,
//! `docs/models.md`) and a preallocated [`Data`] workspace; the algorithms are plain
//! functions `algorithm(&model, &mut data, q, ...)` named as in Featherstone's *Rigid Body
//! Dynamics Algorithms*: [`forward_kinematics`], [`frame_jacobian`], [`rnea`], [`gravity`],
//! [`crba`], [`coriolis_matrix`], [`aba`], [`minv`], [`task_inertia`]. After [`Data::new`] none
//! of them allocates.
//!
//! Conventions: spatial vectors in base coordinates at the base origin, motion (v, ω), force
//! (f, n); Jacobian rows (v, ω) of the frame origin, as Pinocchio's `LOCAL_WORLD_ALIGNED`.

#![warn(missing_docs)]

mod aba;
pub mod builtin;
mod crba;
mod data;
mod energy;
mod error;
pub mod geometry;
mod kinematics;
pub mod linalg;
mod minv;
mod modal;
mod model;
mod newton;
mod reduce;
mod rnea;
pub mod spatial;
mod trig;
mod urdf;
pub mod urdf_text;
pub use urdf_text::{read_text, MAX_DOF};

pub use aba::{aba, aba_from_kinematics};
pub use crba::{coriolis_matrix, crba, crba_from_kinematics, factor_mass_matrix, minv};
pub use data::Data;
pub use energy::{
    inertia_bound, kinetic_energy, kinetic_energy_from_kinematics, potential_energy,
    potential_energy_from_kinematics, task_force, task_inertia, Directions,
};
pub use error::{Location, ModelError};
pub use geometry::{Geometry, Shape};
pub use kinematics::{
    body_velocities, compute_frame_jacobian, forward_kinematics, frame_jacobian, frame_jdot_qdot,
    frame_pose, frame_pose_at, joint_transform, update_frame_poses, Reference,
};
pub use linalg::NotPositiveDefinite;
pub use minv::minv_articulated;
pub use modal::natural_frequencies;
pub use model::{Frame, Joint, JointLimits, JointType, Locked, Mimic, Model};
pub use newton::damped_newton;
pub use reduce::{end_effector_joints, lock_joints, END_EFFECTOR_BRANCH_MASS};
pub use rnea::{coriolis_torque, gravity, gravity_from_kinematics, nonlinear_effects, rnea};
pub use spatial::{Force, Inertia, Motion, Pose, SpatialInertia};
pub use urdf::{load_urdf_file, load_urdf_str};
