//! The preallocated [`Data`] workspace: everything an algorithm writes, sized once per model.

use crate::model::Model;
use crate::spatial::{Force, Motion, Pose, SpatialInertia};
use nalgebra::{DMatrix, DVector, Matrix6};

/// Workspace of the algorithms, Pinocchio-style: built once from a [`Model`]; after that no
/// algorithm allocates. All spatial quantities are in base coordinates at the base origin.
#[derive(Clone, Debug)]
pub struct Data {
    /// Body poses ⁰Xᵢ (forward kinematics).
    pub body_poses: Vec<Pose>,
    /// Frame poses, written by [`update_frame_poses`](crate::update_frame_poses).
    pub frame_poses: Vec<Pose>,
    /// Joint motion subspaces Sᵢ in base coordinates (written by forward kinematics).
    pub motion_subspace: Vec<Motion>,
    /// Body spatial velocities vᵢ.
    pub v: Vec<Motion>,
    /// Body spatial accelerations aᵢ.
    pub a: Vec<Motion>,
    /// Body forces fᵢ (RNEA).
    pub f: Vec<Force>,
    /// Composite inertias Iᶜᵢ (CRBA).
    pub composite: Vec<SpatialInertia>,
    /// The joints supporting each joint (its ancestors, nearest first), flattened: those of
    /// joint i are `support[support_start[i]..support_start[i + 1]]`. A flat list read in order
    /// instead of chasing parent links (a dependent load per step) in CRBA's O(n²) loop.
    pub(crate) support: Vec<usize>,
    pub(crate) support_start: Vec<usize>,
    /// Articulated-body inertias Iᴬᵢ (ABA).
    pub articulated: Vec<Matrix6<f64>>,
    /// Articulated bias forces pᴬᵢ (ABA).
    pub bias: Vec<Force>,
    /// Uᵢ = Iᴬᵢ Sᵢ (ABA).
    pub u_force: Vec<Force>,
    /// Dᵢ = Sᵢᵀ Uᵢ (ABA).
    pub d: Vec<f64>,
    /// uᵢ = τᵢ − Sᵢᵀ pᴬᵢ (ABA).
    pub u: Vec<f64>,
    /// Velocity-product accelerations cᵢ = vᵢ × Sᵢ q̇ᵢ.
    pub c: Vec<Motion>,
    /// Joint torques τ (RNEA output).
    pub tau: DVector<f64>,
    /// Joint accelerations q̈ (ABA output).
    pub ddq: DVector<f64>,
    /// Generalized gravity g(q).
    pub gravity_torque: DVector<f64>,
    /// Joint-space inertia matrix M(q) (CRBA output, both triangles).
    pub mass_matrix: DMatrix<f64>,
    /// Cholesky factor L of M, M = L Lᵀ, in the lower triangle.
    pub mass_cholesky: DMatrix<f64>,
    /// M(q)⁻¹.
    pub mass_inverse: DMatrix<f64>,
    /// Coriolis matrix C(q, q̇).
    pub coriolis: DMatrix<f64>,
    /// Frame Jacobian, 6 × n, rows (v, ω).
    pub jacobian: DMatrix<f64>,
    /// Task-space inertia Λ (top-left m × m block).
    pub task_inertia: DMatrix<f64>,
    /// Workspace: the Cholesky factor of J M⁻¹ Jᵀ.
    pub(crate) task_cholesky: DMatrix<f64>,
    /// M⁻¹ Jᵀ on the task rows (first m columns), left by [`crate::task_inertia`].
    pub minv_jt: DMatrix<f64>,
    /// Workspace of [`crate::task_force`]: L⁻¹ τ, then A⁻¹ Xᵀ L⁻¹ τ (max(n, 6) × 1).
    pub(crate) task_torque: DMatrix<f64>,
    /// Workspace of the O(n²) M⁻¹: the bias forces of all unit torques, 6 × n per body.
    pub(crate) minv_force: Vec<f64>,
    /// … and the accelerations, 6 × n per body.
    pub(crate) minv_accel: Vec<f64>,
    /// The end (exclusive) of each joint's subtree.
    pub(crate) subtree_end: Vec<usize>,
    /// Whether every subtree is contiguous (depth-first joint order).
    pub(crate) depth_first: bool,
}

impl Data {
    /// Allocates a workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        let nf = model.frames.len();
        let (subtree_end, depth_first) = crate::minv::subtrees(model);
        let mut support = Vec::new();
        let mut support_start = vec![0];
        for i in 0..n {
            let mut k = model.joints[i].parent;
            while let Some(j) = k {
                support.push(j);
                k = model.joints[j].parent;
            }
            support_start.push(support.len());
        }
        Self {
            support,
            support_start,
            body_poses: vec![Pose::identity(); n],
            frame_poses: vec![Pose::identity(); nf],
            motion_subspace: vec![Motion::zeros(); n],
            v: vec![Motion::zeros(); n],
            a: vec![Motion::zeros(); n],
            f: vec![Force::zeros(); n],
            composite: vec![SpatialInertia::zeros(); n],
            articulated: vec![Matrix6::zeros(); n],
            bias: vec![Force::zeros(); n],
            u_force: vec![Force::zeros(); n],
            d: vec![0.0; n],
            u: vec![0.0; n],
            c: vec![Motion::zeros(); n],
            tau: DVector::zeros(n),
            ddq: DVector::zeros(n),
            gravity_torque: DVector::zeros(n),
            mass_matrix: DMatrix::zeros(n, n),
            mass_cholesky: DMatrix::zeros(n, n),
            mass_inverse: DMatrix::zeros(n, n),
            coriolis: DMatrix::zeros(n, n),
            jacobian: DMatrix::zeros(6, n),
            task_inertia: DMatrix::zeros(6, 6),
            task_cholesky: DMatrix::zeros(6, 6),
            minv_jt: DMatrix::zeros(n, 6),
            task_torque: DMatrix::zeros(n.max(6), 1),
            minv_force: vec![0.0; 6 * n * n],
            minv_accel: vec![0.0; 6 * n * n],
            subtree_end,
            depth_first,
        }
    }
}
