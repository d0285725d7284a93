//! Composite-rigid-body algorithm, the Coriolis matrix and M(q)⁻¹.

use crate::data::Data;
use crate::kinematics::{body_velocities, forward_kinematics};
use crate::linalg::{cholesky_in_place, cholesky_inverse, NotPositiveDefinite};
use crate::model::Model;
use crate::spatial::{Force, Motion, SpatialInertia};
use nalgebra::{DMatrix, DVector, Matrix6, Vector6};

/// The joint-space inertia matrix M(q) by the composite-rigid-body algorithm (Featherstone,
/// Table 6.2): Iᶜᵢ = Iᵢ + Σ_children Iᶜ, then Mᵢⱼ = Mⱼᵢ = Sⱼᵀ Iᶜᵢ Sᵢ for every j that supports i.
/// In base coordinates no transform is needed between bodies; the armature adds to Mᵢᵢ.
/// Result (both triangles) in
/// `data.mass_matrix`.
pub fn crba<'d>(model: &Model, data: &'d mut Data, q: &DVector<f64>) -> &'d DMatrix<f64> {
    forward_kinematics(model, data, q);
    crba_from_kinematics(model, data)
}

/// [`crba`] reusing the kinematics already in `data` (after [`forward_kinematics`] at this q).
pub fn crba_from_kinematics<'d>(model: &Model, data: &'d mut Data) -> &'d DMatrix<f64> {
    composite_inertias(model, data);
    let n = model.nv();
    let m = data.mass_matrix.as_mut_slice();
    for i in 0..n {
        let f = data.composite[i].apply(&data.motion_subspace[i]);
        m[i * n + i] = data.motion_subspace[i].dot(&f) + model.armature[i];
        for &j in &data.support[data.support_start[i]..data.support_start[i + 1]] {
            let mij = data.motion_subspace[j].dot(&f);
            m[j * n + i] = mij;
            m[i * n + j] = mij;
        }
    }
    &data.mass_matrix
}

fn composite_inertias(model: &Model, data: &mut Data) {
    for i in 0..model.nv() {
        data.composite[i] = SpatialInertia::from_body(&model.inertias[i], &data.body_poses[i]);
    }
    for i in (0..model.nv()).rev() {
        if let Some(p) = model.joints[i].parent {
            // p < i (parents come first): split to borrow both without a copy.
            let (head, tail) = data.composite.split_at_mut(i);
            head[p].add_assign(&tail[0]);
        }
    }
}

/// The most joints for which [`minv`] inverts M through its Cholesky factor (fixed-size code
/// up to 8 joints beats the O(n²) algorithm); above, it runs [`minv_articulated`](crate::minv_articulated).
pub const MINV_CHOLESKY_MAX_JOINTS: usize = 8;

/// M(q)⁻¹, into `data.mass_inverse`: for up to [`MINV_CHOLESKY_MAX_JOINTS`] joints by CRBA and
/// the Cholesky factor M = L Lᵀ (M⁻¹ = L⁻ᵀ L⁻¹), above (and a depth-first joint order, as every
/// URDF loads) in O(n²) by [`minv_articulated`](crate::minv_articulated). Use
/// [`factor_mass_matrix`] when the factor itself is wanted. Fails only for a model with a
/// massless chain.
pub fn minv<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &DVector<f64>,
) -> Result<&'d DMatrix<f64>, NotPositiveDefinite> {
    if model.nv() > MINV_CHOLESKY_MAX_JOINTS {
        crate::forward_kinematics(model, data, q);
        // A non-positive articulated pivot falls through to the factor, which names it.
        if crate::minv_articulated(model, data).is_some() {
            return Ok(&data.mass_inverse);
        }
    }
    crba(model, data, q);
    factor_mass_matrix(data)?;
    cholesky_inverse(&data.mass_cholesky, model.nv(), &mut data.mass_inverse);
    Ok(&data.mass_inverse)
}

/// Factors `data.mass_matrix` (as left by [`crba`]) into `data.mass_cholesky`.
pub fn factor_mass_matrix(data: &mut Data) -> Result<(), NotPositiveDefinite> {
    let n = data.mass_matrix.nrows();
    data.mass_cholesky
        .as_mut_slice()
        .copy_from_slice(data.mass_matrix.as_slice());
    cholesky_in_place(&mut data.mass_cholesky, n)
}

/// ×* as a 6 × 6 matrix on (f, n): v ×* = [[ω×, 0], [v×, ω×]].
fn cross_force_matrix(v: &Motion) -> Matrix6<f64> {
    let mut out = Matrix6::zeros();
    let w = crate::spatial::skew(&v.ang);
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    out.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&crate::spatial::skew(&v.lin));
    out
}

/// The Coriolis matrix C(q, q̇) with C q̇ the Coriolis and centrifugal torque and Ṁ − 2C
/// skew-symmetric: C = Σᵢ Jᵢᵀ (Iᵢ J̇ᵢ + (vᵢ ×* Iᵢ) Jᵢ), with body Jacobian columns Sⱼ and their
/// rates Ṡⱼ = vⱼ × Sⱼ. Summed over subtrees, Cⱼₖ = Sⱼᵀ (Iᶜₘ Ṡₖ + Bᶜₘ Sₖ) where m is the deeper of j
/// and k and Bᶜₘ = Σ_{i ∈ subtree(m)} vᵢ ×* Iᵢ (zero when neither supports the other).
/// Result in `data.coriolis`.
pub fn coriolis_matrix<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
) -> &'d DMatrix<f64> {
    let n = model.nv();
    forward_kinematics(model, data, q);
    body_velocities(model, data, qd);
    composite_inertias(model, data);
    // Bᶜ in `articulated` (the ABA workspace), as 6 × 6 matrices acting on (v, ω).
    for i in 0..n {
        let inertia = SpatialInertia::from_body(&model.inertias[i], &data.body_poses[i]);
        data.articulated[i] = cross_force_matrix(&data.v[i]) * inertia.to_matrix();
    }
    for i in (0..n).rev() {
        if let Some(p) = model.joints[i].parent {
            let bi = data.articulated[i];
            data.articulated[p] += bi;
        }
    }
    data.coriolis.fill(0.0);
    for m in 0..n {
        // Pairs (j, k) with one of them m and the other m or an ancestor of m.
        let ic = data.composite[m];
        let bc = data.articulated[m];
        let sm = data.motion_subspace[m];
        let fm: Vector6<f64> = ic.apply(&data.v[m].cross(&sm)).to_vector() + bc * sm.to_vector();
        let mut k = Some(m);
        while let Some(kk) = k {
            let s = data.motion_subspace[kk];
            let sdot = data.v[kk].cross(&s);
            let fk = ic
                .apply(&sdot)
                .add(&Force::from_vector(&(bc * s.to_vector())));
            // C[m, kk] = S_mᵀ F_k
            data.coriolis[(m, kk)] = data.motion_subspace[m].dot(&fk);
            if kk != m {
                // C[kk, m] = S_kᵀ (Iᶜₘ Ṡₘ + Bᶜₘ Sₘ)
                data.coriolis[(kk, m)] = s.to_vector().dot(&fm);
            }
            k = model.joints[kk].parent;
        }
    }
    &data.coriolis
}
