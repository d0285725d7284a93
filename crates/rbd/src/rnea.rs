//! Recursive Newton–Euler: inverse dynamics, gravity and nonlinear effects.

use crate::data::Data;
use crate::kinematics::forward_kinematics;
use crate::model::Model;
use crate::spatial::{Force, Motion, SpatialInertia};
use nalgebra::DVector;

/// Inverse dynamics τ = M(q) q̈ + C(q, q̇) q̇ + g(q), armature included in M (Featherstone's
/// RNEA, Table 5.1, in base
/// coordinates): forward, vᵢ = v_λ + Sᵢq̇ᵢ and aᵢ = a_λ + Sᵢq̈ᵢ + vᵢ × Sᵢq̇ᵢ with a₀ = −g;
/// fᵢ = Iᵢaᵢ + vᵢ ×* Iᵢvᵢ; backward, τᵢ = Sᵢᵀfᵢ and f_λ += fᵢ. Result in `data.tau`.
pub fn rnea<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: &DVector<f64>,
) -> &'d DVector<f64> {
    newton_euler(model, data, q, qd, Some(qdd), true);
    &data.tau
}

/// The nonlinear effects C(q, q̇) q̇ + g(q) = RNEA(q, q̇, 0), in `data.tau`.
pub fn nonlinear_effects<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
) -> &'d DVector<f64> {
    newton_euler(model, data, q, qd, None, true);
    &data.tau
}

/// The Coriolis and centrifugal torque C(q, q̇) q̇ = RNEA(q, q̇, 0) without gravity, in `data.tau`.
pub fn coriolis_torque<'d>(
    model: &Model,
    data: &'d mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
) -> &'d DVector<f64> {
    newton_euler(model, data, q, qd, None, false);
    &data.tau
}

fn newton_euler(
    model: &Model,
    data: &mut Data,
    q: &DVector<f64>,
    qd: &DVector<f64>,
    qdd: Option<&DVector<f64>>,
    with_gravity: bool,
) {
    assert_eq!(qd.len(), model.nv(), "q̇ has the wrong length");
    forward_kinematics(model, data, q);
    let a0 = Motion {
        lin: if with_gravity {
            -model.gravity
        } else {
            Default::default()
        },
        ang: Default::default(),
    };
    for (i, joint) in model.joints.iter().enumerate() {
        let s = data.motion_subspace[i];
        let vj = s.scale(qd[i]);
        let (vp, ap) = match joint.parent {
            Some(p) => (data.v[p], data.a[p]),
            None => (Motion::zeros(), a0),
        };
        let v = vp.add(&vj);
        let mut a = ap.add(&v.cross(&vj));
        if let Some(qdd) = qdd {
            a = a.add(&s.scale(qdd[i]));
        }
        let inertia = SpatialInertia::from_body(&model.inertias[i], &data.body_poses[i]);
        data.f[i] = inertia.apply(&a).add(&v.cross_force(&inertia.apply(&v)));
        data.v[i] = v;
        data.a[i] = a;
    }
    for i in (0..model.nv()).rev() {
        data.tau[i] = data.motion_subspace[i].dot(&data.f[i]);
        if let Some(qdd) = qdd {
            data.tau[i] += model.armature[i] * qdd[i];
        }
        if let Some(p) = model.joints[i].parent {
            let fi = data.f[i];
            data.f[p] = data.f[p].add(&fi);
        }
    }
}

/// The generalized gravity g(q) = −Σ Sᵢᵀ (m_sub g, h_sub × g), with m_sub and h_sub = Σ m c the
/// mass and first moment of the subtree that joint i carries. Result in `data.gravity_torque`.
pub fn gravity<'d>(model: &Model, data: &'d mut Data, q: &DVector<f64>) -> &'d DVector<f64> {
    forward_kinematics(model, data, q);
    gravity_from_kinematics(model, data)
}

/// [`gravity`] reusing the kinematics already in `data` (after [`forward_kinematics`] at this q).
pub fn gravity_from_kinematics<'d>(model: &Model, data: &'d mut Data) -> &'d DVector<f64> {
    let g = model.gravity;
    // Reuse `f` as the subtree's gravity wrench (m g, h × g).
    for i in 0..model.nv() {
        let inertia = &model.inertias[i];
        let c = data.body_poses[i].act(&inertia.com);
        data.f[i] = Force::at_point(&(g * inertia.mass), &c);
    }
    for i in (0..model.nv()).rev() {
        data.gravity_torque[i] = -data.motion_subspace[i].dot(&data.f[i]);
        if let Some(p) = model.joints[i].parent {
            let fi = data.f[i];
            data.f[p] = data.f[p].add(&fi);
        }
    }
    &data.gravity_torque
}
