//! Articulated-body algorithm: forward dynamics.

use crate::data::Data;
use crate::kinematics::forward_kinematics;
use crate::model::Model;
use crate::spatial::{Force, Motion, SpatialInertia};
use nalgebra::DVector;

/// Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)) by the articulated-body algorithm
/// (Featherstone, Table 7.1, in base coordinates). Pass 1: vᵢ, cᵢ = vᵢ × Sᵢq̇ᵢ, Iᴬᵢ = Iᵢ,
/// pᴬᵢ = vᵢ ×* Iᵢvᵢ. Pass 2 (leaves to root): Uᵢ = IᴬᵢSᵢ, Dᵢ = SᵢᵀUᵢ + Iₐᵢ (armature), uᵢ = τᵢ − Sᵢᵀpᴬᵢ, and the
/// parent gets Iᴬᵢ − UᵢUᵢᵀ/Dᵢ and pᴬᵢ + Iᵃᵢcᵢ + Uᵢuᵢ/Dᵢ. Pass 3: a′ = a_λ + cᵢ (a₀ = −g),
/// q̈ᵢ = (uᵢ − Uᵢᵀa′)/Dᵢ, aᵢ = a′ + Sᵢq̈ᵢ. Result in `data.ddq`.
pub fn aba<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    tau: &DVector<f64>,
) -> &'d DVector<f64> {
    forward_kinematics(model, data, q);
    aba_from_kinematics(model, data, qd, tau)
}

/// [`aba`] reusing the kinematics already in `data` (after [`forward_kinematics`] at this q).
pub fn aba_from_kinematics<'d>(
    model: &Model,
    data: &'d mut Data,
    qd: &DVector<f64>,
    tau: &DVector<f64>,
) -> &'d DVector<f64> {
    assert_eq!(qd.len(), model.nv(), "q̇ has the wrong length");
    assert_eq!(tau.len(), model.nv(), "τ has the wrong length");
    for (i, joint) in model.joints.iter().enumerate() {
        let vj = data.motion_subspace[i].scale(qd[i]);
        let v = match joint.parent {
            Some(p) => data.v[p].add(&vj),
            None => vj,
        };
        data.c[i] = v.cross(&vj);
        let inertia = SpatialInertia::from_body(&model.inertias[i], &data.body_poses[i]);
        data.bias[i] = v.cross_force(&inertia.apply(&v));
        inertia.write_matrix(&mut data.articulated[i]);
        data.v[i] = v;
    }
    for i in (0..model.nv()).rev() {
        let s = data.motion_subspace[i].to_vector();
        // The parent's articulated inertia is updated in place: no 6 × 6 copies.
        let (head, tail) = data.articulated.split_at_mut(i);
        let ia = tail[0].as_slice();
        let c = data.c[i].to_vector();
        // U = Iᴬ S and Iᴬ c in one pass over Iᴬ.
        let (u_vec, ia_c) = mat6_vec2(ia, s.as_slice(), c.as_slice());
        let d = s.dot(&u_vec) + model.armature[i];
        let u = tau[i] - data.motion_subspace[i].dot(&data.bias[i]);
        data.u_force[i] = Force::from_vector(&u_vec);
        data.d[i] = d;
        data.u[i] = u;
        if let Some(p) = model.joints[i].parent {
            let inv_d = 1.0 / d;
            // Iᵃ = Iᴬ − U Uᵀ/D; pᵃ = pᴬ + Iᵃ c + U u/D = pᴬ + Iᴬ c + U (u − Uᵀc)/D.
            let pa = data.bias[i].to_vector() + ia_c + u_vec * ((u - u_vec.dot(&c)) * inv_d);
            add_articulated(head[p].as_mut_slice(), ia, u_vec.as_slice(), inv_d);
            data.bias[p] = data.bias[p].add(&Force::from_vector(&pa));
        }
    }
    let a0 = Motion {
        lin: -model.gravity,
        ang: Default::default(),
    };
    for (i, joint) in model.joints.iter().enumerate() {
        let ap = match joint.parent {
            Some(p) => data.a[p],
            None => a0,
        };
        let a = ap.add(&data.c[i]);
        let qdd = (data.u[i] - a.dot(&data.u_force[i])) / data.d[i];
        data.ddq[i] = qdd;
        data.a[i] = a.add(&data.motion_subspace[i].scale(qdd));
    }
    &data.ddq
}

/// (A x, A y) for a column-major 6 × 6 matrix.
#[inline]
fn mat6_vec2(a: &[f64], x: &[f64], y: &[f64]) -> (nalgebra::Vector6<f64>, nalgebra::Vector6<f64>) {
    let (mut ax, mut ay) = ([0.0; 6], [0.0; 6]);
    for ((col, xj), yj) in a.chunks_exact(6).zip(x).zip(y) {
        for ((p, q), aij) in ax.iter_mut().zip(ay.iter_mut()).zip(col) {
            *p += aij * xj;
            *q += aij * yj;
        }
    }
    (nalgebra::Vector6::from(ax), nalgebra::Vector6::from(ay))
}

/// P += A − s u uᵀ (column-major 6 × 6).
#[inline]
fn add_articulated(p: &mut [f64], a: &[f64], u: &[f64], s: f64) {
    for j in 0..6 {
        let uj = u[j] * s;
        let (pc, ac) = (&mut p[6 * j..6 * j + 6], &a[6 * j..6 * j + 6]);
        for i in 0..6 {
            pc[i] += ac[i] - u[i] * uj;
        }
    }
}
