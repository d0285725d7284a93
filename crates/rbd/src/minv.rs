//! M(q)⁻¹ in O(n²) by the articulated-body algorithm run on all n unit torques at once
//! (the algorithm of Pinocchio's `computeMinverse`: Carpentier & Mansard, "Analytical
//! derivatives of rigid body dynamics algorithms", RSS 2018), here in base coordinates, where
//! no spatial transform is needed between a body and its parent.

use crate::data::Data;
use crate::model::Model;
use crate::spatial::SpatialInertia;

/// M⁻¹ after [`forward_kinematics`](crate::forward_kinematics), into `data.mass_inverse`.
/// With zero velocity and gravity, the ABA of τ = eⱼ gives column j of M⁻¹; for all j at once,
/// leaves to root: Uᵢ = IᴬᵢSᵢ, Dᵢ = SᵢᵀUᵢ + Iₐᵢ, uᵢⱼ = δᵢⱼ − SᵢᵀPᵢ[:, j] for j in i's subtree,
/// and the parent gets Iᴬᵢ − UᵢUᵢᵀ/Dᵢ and, in the columns of i's subtree, Pᵢ + Uᵢuᵢ/Dᵢ (P the
/// bias forces, 6 × n per body);
/// root to leaves, for j ≥ i only (M⁻¹ is symmetric): M⁻¹ᵢⱼ = (uᵢⱼ − UᵢᵀA_λ[:, j])/Dᵢ and
/// Aᵢ[:, j] = A_λ[:, j] + Sᵢ M⁻¹ᵢⱼ. Needs the joints in depth-first order (subtrees
/// contiguous), as every URDF loads; `None` otherwise, or when a pivot Dᵢ is not positive
/// (M is then not positive definite).
pub fn minv_articulated(model: &Model, data: &mut Data) -> Option<()> {
    let n = model.nv();
    if !data.depth_first {
        return None;
    }
    for i in 0..n {
        let inertia = SpatialInertia::from_body(&model.inertias[i], &data.body_poses[i]);
        inertia.write_matrix(&mut data.articulated[i]);
    }
    let end = &data.subtree_end;
    let (pf, af) = (&mut data.minv_force, &mut data.minv_accel);
    let stride = 6 * n;
    let minv = data.mass_inverse.as_mut_slice();
    for i in (0..n).rev() {
        let s = data.motion_subspace[i].to_vector();
        let (head, tail) = data.articulated.split_at_mut(i);
        let ia = tail[0].as_slice();
        let mut u = [0.0; 6];
        for (col, sj) in ia.chunks_exact(6).zip(s.iter()) {
            for (ui, aij) in u.iter_mut().zip(col) {
                *ui += aij * sj;
            }
        }
        let d = s.iter().zip(&u).map(|(a, b)| a * b).sum::<f64>() + model.armature[i];
        if !(d > 0.0 && d.is_finite()) {
            return None;
        }
        let inv_d = 1.0 / d;
        data.d[i] = inv_d;
        data.u_force[i] = crate::spatial::Force::from_vector(&nalgebra::Vector6::from(u));
        // uᵢⱼ / Dᵢ for j in the subtree, kept in row i of M⁻¹ until the forward pass; Pᵢ[:, i]
        // is zero (no descendant feels τᵢ), the other columns were set by the children.
        minv[i * n + i] = inv_d;
        let own = pf[stride * i + 6 * (i + 1)..stride * i + 6 * end[i]].chunks_exact(6);
        for (j, p) in (i + 1..end[i]).zip(own) {
            let sp =
                s[0] * p[0] + s[1] * p[1] + s[2] * p[2] + s[3] * p[3] + s[4] * p[4] + s[5] * p[5];
            minv[j * n + i] = -sp * inv_d;
        }
        if let Some(par) = model.joints[i].parent {
            let pa = head[par].as_mut_slice();
            for c in 0..6 {
                let uc = u[c] * inv_d;
                for r in 0..6 {
                    pa[6 * c + r] += ia[6 * c + r] - u[r] * uc;
                }
            }
            // The subtrees of a body's children are disjoint: each column of the parent's P is
            // set by one child alone, so no zeroing is needed.
            let (lo, hi) = pf.split_at_mut(stride * i);
            let child = &hi[..stride];
            let parent = &mut lo[stride * par..stride * par + stride];
            let k = minv[i * n + i];
            for r in 0..6 {
                parent[6 * i + r] = u[r] * k;
            }
            let rows = parent[6 * (i + 1)..6 * end[i]].chunks_exact_mut(6);
            let from = child[6 * (i + 1)..6 * end[i]].chunks_exact(6);
            for ((j, out), c) in (i + 1..end[i]).zip(rows).zip(from) {
                let k = minv[j * n + i];
                for r in 0..6 {
                    out[r] = c[r] + u[r] * k;
                }
            }
        }
    }
    for i in 0..n {
        let s = data.motion_subspace[i].to_vector();
        let u = data.u_force[i].to_vector();
        let inv_d = data.d[i];
        let (lo, hi) = af.split_at_mut(stride * i);
        // Columns j ≥ i of Aᵢ, zipped with the parent's: no bounds checks, no branch per j.
        let a_i = hi[6 * i..stride].chunks_exact_mut(6);
        match model.joints[i].parent {
            Some(p) => {
                let a_p = lo[stride * p + 6 * i..stride * p + stride].chunks_exact(6);
                for ((j, out), ap) in (i..n).zip(a_i).zip(a_p) {
                    let own = if j < end[i] { minv[j * n + i] } else { 0.0 };
                    let ua = u[0] * ap[0]
                        + u[1] * ap[1]
                        + u[2] * ap[2]
                        + u[3] * ap[3]
                        + u[4] * ap[4]
                        + u[5] * ap[5];
                    let x = own - ua * inv_d;
                    minv[j * n + i] = x;
                    minv[i * n + j] = x;
                    for r in 0..6 {
                        out[r] = ap[r] + s[r] * x;
                    }
                }
            }
            None => {
                for (j, out) in (i..n).zip(a_i) {
                    let x = if j < end[i] { minv[j * n + i] } else { 0.0 };
                    minv[j * n + i] = x;
                    minv[i * n + j] = x;
                    for r in 0..6 {
                        out[r] = s[r] * x;
                    }
                }
            }
        }
    }
    Some(())
}

/// For each joint the end of its subtree (exclusive), and whether every subtree is the
/// contiguous range [i, end): each joint's parent is its predecessor or one of its ancestors.
pub(crate) fn subtrees(model: &Model) -> (Vec<usize>, bool) {
    let n = model.nv();
    let mut end: Vec<usize> = (1..=n).collect();
    for i in (0..n).rev() {
        if let Some(p) = model.joints[i].parent {
            end[p] = end[p].max(end[i]);
        }
    }
    let depth_first = (1..n).all(|j| match model.joints[j].parent {
        None => true,
        Some(p) => {
            let mut k = Some(j - 1);
            while let Some(x) = k {
                if x == p {
                    return true;
                }
                k = model.joints[x].parent;
            }
            false
        }
    });
    (end, depth_first)
}
