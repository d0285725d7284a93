//! Kinetic and potential energy, and the task-space inertia.

use crate::data::Data;
use crate::kinematics::{body_velocities, forward_kinematics};
use crate::linalg::{
    backward_substitute, cholesky_in_place, cholesky_inverse, forward_substitute,
    NotPositiveDefinite,
};
use crate::model::Model;
use crate::spatial::SpatialInertia;
use nalgebra::{DMatrix, DMatrixView, DVector, Vector6};

/// Kinetic energy T = ½ Σᵢ vᵢᵀ Iᵢ vᵢ + ½ Σᵢ Iₐᵢ q̇ᵢ² = ½ q̇ᵀ M(q) q̇.
pub fn kinetic_energy(model: &Model, data: &mut Data, q: &DVector<f64>, qd: &DVector<f64>) -> f64 {
    forward_kinematics(model, data, q);
    kinetic_energy_from_kinematics(model, data, qd)
}

/// [`kinetic_energy`] from the body poses already in `data` (after [`forward_kinematics`] at
/// this q); leaves the body velocities vᵢ in `data.v`.
pub fn kinetic_energy_from_kinematics(model: &Model, data: &mut Data, qd: &DVector<f64>) -> f64 {
    body_velocities(model, data, qd);
    (0..model.nv())
        .map(|i| {
            let inertia = SpatialInertia::from_body(&model.inertias[i], &data.body_poses[i]);
            0.5 * data.v[i].dot(&inertia.apply(&data.v[i]))
                + 0.5 * model.armature[i] * qd[i] * qd[i]
        })
        .sum()
}

/// Potential energy of gravity V = −Σᵢ mᵢ gᵀ cᵢ(q), zero at the base origin.
pub fn potential_energy(model: &Model, data: &mut Data, q: &DVector<f64>) -> f64 {
    forward_kinematics(model, data, q);
    potential_energy_from_kinematics(model, data)
}

/// [`potential_energy`] from the body poses already in `data` (after [`forward_kinematics`]
/// or [`kinetic_energy`] at this q).
pub fn potential_energy_from_kinematics(model: &Model, data: &Data) -> f64 {
    (0..model.nv())
        .map(|i| {
            let inertia = &model.inertias[i];
            -inertia.mass * model.gravity.dot(&data.body_poses[i].act(&inertia.com))
        })
        .sum()
}

/// A set of rows of a 6-row frame Jacobian (v_x, v_y, v_z, ω_x, ω_y, ω_z), as a bit mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Directions(u8);

impl Directions {
    /// All six directions.
    pub const ALL: Directions = Directions(0b11_1111);
    /// The three translations.
    pub const TRANSLATION: Directions = Directions(0b00_0111);
    /// The three rotations.
    pub const ROTATION: Directions = Directions(0b11_1000);

    /// From row indices 0..6; `None` for an index out of range or an empty set.
    pub fn from_rows(rows: &[usize]) -> Option<Self> {
        let mut bits = 0u8;
        for &r in rows {
            if r >= 6 {
                return None;
            }
            bits |= 1 << r;
        }
        (bits != 0).then_some(Directions(bits))
    }

    /// The number of directions m.
    pub fn len(&self) -> usize {
        self.0.count_ones() as usize
    }

    /// Never true for a valid set; provided for clippy's sake.
    pub fn is_empty(&self) -> bool {
        self.0 == 0
    }

    /// Whether row `r` is in the set.
    pub fn contains(&self, r: usize) -> bool {
        r < 6 && self.0 & (1 << r) != 0
    }

    /// The rows, ascending.
    pub fn rows(&self) -> impl Iterator<Item = usize> + '_ {
        (0..6).filter(|&r| self.contains(r))
    }
}

/// The task-space inertia Λ = (J M⁻¹ Jᵀ)⁻¹ of the rows `dirs` of `jacobian` (6 × n, e.g.
/// `data.jacobian` after [`frame_jacobian`](crate::frame_jacobian)), from the Cholesky factor of
/// M in `data.mass_cholesky` (after [`crba`](crate::crba) and
/// [`factor_mass_matrix`](crate::factor_mass_matrix)). Result: the top-left m × m block of
/// `data.task_inertia`. Fails when J M⁻¹ Jᵀ is singular (J loses rank in those directions).
pub fn task_inertia<'d>(
    data: &'d mut Data,
    jacobian: &DMatrix<f64>,
    dirs: Directions,
) -> Result<DMatrixView<'d, f64>, NotPositiveDefinite> {
    task_factor(data, jacobian, dirs)?;
    let (n, m) = (data.mass_cholesky.nrows(), dirs.len());
    // M⁻¹ Jᵀ = L⁻ᵀ X, Λ = A⁻¹.
    backward_substitute(&data.mass_cholesky, n, &mut data.minv_jt, m);
    cholesky_inverse(&data.task_cholesky, m, &mut data.task_inertia);
    Ok(data.task_inertia.view((0, 0), (m, m)))
}

/// The task force F = Λ J M⁻¹ τ = J̄ᵀ τ of the joint torque `tau` (J̄ = M⁻¹ Jᵀ Λ, the
/// dynamically consistent inverse of J) on the rows `dirs` of `jacobian`, from the Cholesky
/// factor of M in `data` as for [`task_inertia`]: with X = L⁻¹ Jᵀ and A = Xᵀ X = J M⁻¹ Jᵀ,
/// F = A⁻¹ Xᵀ (L⁻¹ τ), without forming Λ or M⁻¹ Jᵀ. Its first m entries, the rest zero.
/// Overwrites the task buffers of `data`; allocates nothing.
pub fn task_force(
    data: &mut Data,
    jacobian: &DMatrix<f64>,
    dirs: Directions,
    tau: &DVector<f64>,
) -> Result<Vector6<f64>, NotPositiveDefinite> {
    task_factor(data, jacobian, dirs)?;
    let (n, m) = (data.mass_cholesky.nrows(), dirs.len());
    data.task_torque.as_mut_slice()[..n].copy_from_slice(tau.as_slice());
    forward_substitute(&data.mass_cholesky, n, &mut data.task_torque, 1);
    let (x, ldx) = (data.minv_jt.as_slice(), data.minv_jt.nrows());
    let w = data.task_torque.as_mut_slice();
    let mut xw = [0.0; 6];
    for (c, out) in xw.iter_mut().enumerate().take(m) {
        *out = x[c * ldx..c * ldx + n]
            .iter()
            .zip(&w[..n])
            .map(|(p, q)| p * q)
            .sum();
    }
    // A⁻¹ (Xᵀ w) = Lₐ⁻ᵀ Lₐ⁻¹ (Xᵀ w), in the same buffer (of at least 6 rows).
    w[..m].copy_from_slice(&xw[..m]);
    forward_substitute(&data.task_cholesky, m, &mut data.task_torque, 1);
    backward_substitute(&data.task_cholesky, m, &mut data.task_torque, 1);
    let mut f = Vector6::zeros();
    f.as_mut_slice()[..m].copy_from_slice(&data.task_torque.as_slice()[..m]);
    Ok(f)
}

/// X = L⁻¹ Jᵀ on the rows `dirs` into the first m columns of `data.minv_jt`, and the Cholesky
/// factor of A = Xᵀ X = J M⁻¹ Jᵀ into `data.task_cholesky`.
fn task_factor(
    data: &mut Data,
    jacobian: &DMatrix<f64>,
    dirs: Directions,
) -> Result<(), NotPositiveDefinite> {
    let n = data.mass_cholesky.nrows();
    let m = dirs.len();
    let (jac, ld) = (jacobian.as_slice(), jacobian.nrows());
    let ldx = data.minv_jt.nrows();
    for (c, r) in dirs.rows().enumerate() {
        let col = &mut data.minv_jt.as_mut_slice()[c * ldx..c * ldx + n];
        for (j, x) in col.iter_mut().enumerate() {
            *x = jac[j * ld + r];
        }
    }
    forward_substitute(&data.mass_cholesky, n, &mut data.minv_jt, m);
    let mut a = nalgebra::Matrix6::<f64>::zeros();
    let x = data.minv_jt.as_slice();
    for ci in 0..m {
        for cj in 0..=ci {
            let s: f64 = x[ci * ldx..ci * ldx + n]
                .iter()
                .zip(&x[cj * ldx..cj * ldx + n])
                .map(|(p, q)| p * q)
                .sum();
            a[(ci, cj)] = s;
            a[(cj, ci)] = s;
        }
    }
    data.task_cholesky.copy_from(&a);
    cholesky_in_place(&mut data.task_cholesky, m)
}

/// An upper bound on the largest eigenvalue of M(q) over every configuration:
/// λ_max(M) ≤ tr M = Σⱼ Mⱼⱼ, and Mⱼⱼ ≤ Iₐ,ⱼ + Σ_{b in j's subtree} (m_b r_jb² + tr I_b) for a
/// revolute joint j (r_jb bounds the distance of b's centre of mass from j's axis by the
/// lengths along the chain and the prismatic travels), Iₐ,ⱼ + Σ m_b for a prismatic one.
/// Infinite when a prismatic joint on the way has no finite travel. A cheap kinetic-energy
/// test: T = ½ q̇ᵀ M q̇ ≤ ½ bound |q̇|².
pub fn inertia_bound(model: &Model) -> f64 {
    let n = model.nv();
    let travel = |i: usize| {
        let j = &model.joints[i];
        match j.joint_type {
            crate::model::JointType::Prismatic => j.limits.lower.abs().max(j.limits.upper.abs()),
            crate::model::JointType::Revolute => 0.0,
        }
    };
    let mut total = 0.0;
    for j in 0..n {
        let mut diag = model.armature.get(j).copied().unwrap_or(0.0);
        for b in j..n {
            // Is b in j's subtree? Walk up from b, summing the lengths on the way.
            let (mut i, mut reach, mut inside) = (b, 0.0, false);
            loop {
                if i == j {
                    inside = true;
                    break;
                }
                reach += model.joints[i].placement.translation.norm() + travel(i);
                match model.joints[i].parent {
                    Some(p) if p >= j => i = p,
                    _ => break,
                }
            }
            if !inside {
                continue;
            }
            let inertia = &model.inertias[b];
            diag += match model.joints[j].joint_type {
                crate::model::JointType::Prismatic => inertia.mass,
                crate::model::JointType::Revolute => {
                    let r = reach + inertia.com.norm();
                    inertia.mass * r * r + inertia.inertia_com.trace()
                }
            };
        }
        total += diag;
    }
    total
}
