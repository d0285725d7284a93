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
        data.articulated[i] = inertia.to_matrix();
        data.v[i] = v;
    }
    for i in (0..model.nv()).rev() {
        let s = data.motion_subspace[i].to_vector();
        let ia = data.articulated[i];
        let u_vec = ia * s;
        let d = s.dot(&u_vec) + model.armature[i];
        let u = tau[i] - data.motion_subspace[i].dot(&data.bias[i]);
        data.u_force[i] = Force::from_vector(&u_vec);
        data.d[i] = d;
        data.u[i] = u;
        if let Some(p) = model.joints[i].parent {
            let inv_d = 1.0 / d;
            let ia_child = ia - u_vec * (u_vec.transpose() * inv_d);
            let pa =
                data.bias[i].to_vector() + ia_child * data.c[i].to_vector() + u_vec * (u * inv_d);
            data.articulated[p] += ia_child;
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
